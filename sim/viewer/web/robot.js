// The robot drawn from the simulation's URDF, posed from a log row: base pose and every joint's q_<name>.
import * as THREE from 'three';
import URDFLoader from 'urdf-loader';
import { FAST_TESSELLATION } from './quality.js';

export async function loadRobot(url, quality = 'high') {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: ${response.status} ${response.statusText} (expected the robot's URDF)`);
  // Relative mesh paths of the URDF resolve against its folder (the HRP-2 model has primitives only).
  const robot = new URDFLoader().parse(await response.text(), url.slice(0, url.lastIndexOf('/') + 1));
  if (quality === 'fast') simplify(robot, FAST_TESSELLATION);
  return robot;
}

// The loader's unit primitives (scaled per visual) divided into fewer segments, one geometry per kind, and
// diffuse shading (Lambert) instead of the loader's specular one (Phong).
function simplify(robot, { sphere, cylinder }) {
  const coarse = { SphereGeometry: new THREE.SphereGeometry(1, ...sphere), CylinderGeometry: new THREE.CylinderGeometry(1, 1, 1, cylinder) };
  robot.traverse((object) => {
    if (!object.isMesh) return;
    const { color } = object.material;
    object.material.dispose();
    object.material = new THREE.MeshLambertMaterial({ color });
    const replacement = coarse[object.geometry.type];
    if (!replacement) return;
    object.geometry.dispose();
    object.geometry = replacement;
  });
}

/// Binds a loaded robot to the log's columns; `pose(row)` applies that row.
export function robotPoser(robot, log) {
  const base = ['x', 'y', 'z', 'qx', 'qy', 'qz', 'qw'].map((c) => log.column(`q_base_${c}`));
  const joints = Object.values(robot.joints)
    .filter((joint) => joint.jointType !== 'fixed' && log.has(`q_${joint.urdfName}`))
    .map((joint) => ({ joint, q: log.column(`q_${joint.urdfName}`) }));
  // The logged angle as it is: a simulated joint can pass its URDF limit a little, the loader would clamp it.
  for (const { joint } of joints) joint.ignoreLimits = true;
  return {
    pose(row) {
      robot.position.set(base[0][row], base[1][row], base[2][row]);
      robot.quaternion.set(base[3][row], base[4][row], base[5][row], base[6][row]);
      for (const { joint, q } of joints) joint.setJointValue(q[row]);
      robot.updateMatrixWorld(true);
    },
    // What the page applied, read back from the model (the tests compare it with the log).
    state() {
      const angles = {};
      for (const { joint } of joints) angles[joint.urdfName] = joint.angle;
      const { x, y, z } = robot.position;
      const q = robot.quaternion;
      return { joints: angles, base: [x, y, z, q.x, q.y, q.z, q.w] };
    },
  };
}
