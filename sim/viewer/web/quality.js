// How finely the page draws. 'high': multisampled edges, finely divided spheres and cylinders and specular
// shading, for a browser with a GPU, where they cost little. 'fast': none of them, for a software renderer
// (SwiftShader, llvmpipe: a remote machine without a GPU), where 'high' needs 3.5 times the CPU of 'fast'
// per frame (docs/viewer.md, "Measured"). The recorder draws 'high' (it waits for every frame).
// ?quality=high|fast overrides the choice.

const QUALITIES = ['high', 'fast'];

/// The renderer's name as WebGL reports it ('' without WebGL).
export function rendererName() {
  const gl = document.createElement('canvas').getContext('webgl2') ?? document.createElement('canvas').getContext('webgl');
  if (!gl) return '';
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  gl.getExtension('WEBGL_lose_context')?.loseContext();  // a probe: its context is not kept
  return name;
}

const isSoftwareRenderer = (name) => /swiftshader|llvmpipe|softpipe|software/i.test(name);

/// 'high' or 'fast' (see above); a ?quality= that is neither is an error naming both.
export function chooseQuality(params, recording, renderer) {
  const asked = params.get('quality');
  if (asked !== null) {
    if (!QUALITIES.includes(asked)) throw new Error(`?quality=${asked}: expected one of ${QUALITIES.join(', ')}`);
    return asked;
  }
  return recording || !isSoftwareRenderer(renderer) ? 'high' : 'fast';
}

/// Segments of the robot's spheres and cylinders at 'fast' (three.js's SphereGeometry / CylinderGeometry
/// arguments; 'high' keeps urdf-loader's 30 × 30 and 30).
export const FAST_TESSELLATION = { sphere: [16, 12], cylinder: 20 };
