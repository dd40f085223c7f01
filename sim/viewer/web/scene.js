// The 3D view: renderer, a z-up camera orbiting a target, lights and the ground grid; text labels placed
// in the scene (CSS2DObject) are drawn over it.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';

/// quality: 'high' multisamples the edges, 'fast' does not (quality.js).
export function createScene(container, quality = 'high') {
  const renderer = new THREE.WebGLRenderer({ antialias: quality === 'high' });
  renderer.setPixelRatio(window.devicePixelRatio);
  container.appendChild(renderer.domElement);
  const labels = new CSS2DRenderer();
  labels.domElement.className = 'labels';
  container.appendChild(labels.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf3f5f8);
  const camera = new THREE.PerspectiveCamera(38, 1, 0.05, 200);
  camera.up.set(0, 0, 1);  // the robot's world is z-up
  camera.position.set(1.9, -2.1, 1.6);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(0.1, 0, 0.6);
  controls.update();

  const sky = new THREE.HemisphereLight(0xffffff, 0x8d8f94, 1.6);
  sky.position.set(0, 0, 1);
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(3, -2, 5);
  scene.add(sky, sun);

  const grid = new THREE.GridHelper(20, 80, 0x9aa3ad, 0xd3d8de);
  grid.rotation.x = Math.PI / 2;  // GridHelper lies in x-z; the ground is x-y
  scene.add(grid);
  scene.add(new THREE.AxesHelper(0.25));

  const resize = () => {
    const { clientWidth: w, clientHeight: h } = container;
    renderer.setSize(w, h, false);
    labels.setSize(w, h);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
  };
  new ResizeObserver(resize).observe(container);
  resize();

  // Moves camera and orbit target together, so following the robot keeps the user's view angle.
  const follow = (x, y) => {
    const shift = new THREE.Vector3(x - controls.target.x, y - controls.target.y, 0);
    controls.target.add(shift);
    camera.position.add(shift);
  };

  return {
    scene,
    camera,
    controls,
    canvas: renderer.domElement,
    follow,
    // What the last render drew: draw calls and triangles (three.js's own count).
    drawn: () => ({ calls: renderer.info.render.calls, triangles: renderer.info.render.triangles }),
    render() {
      controls.update();
      renderer.render(scene, camera);
      labels.render(scene, camera);
    },
  };
}
