// The robot drawn from the simulation's URDF, posed from a log row: base pose and every joint's q_<name>.
import URDFLoader from 'urdf-loader';

export async function loadRobot(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: ${response.status} ${response.statusText} (expected the robot's URDF)`);
  // Relative mesh paths of the URDF resolve against its folder (the HRP-2 model has primitives only).
  return new URDFLoader().parse(await response.text(), url.slice(0, url.lastIndexOf('/') + 1));
}

/// Binds a loaded robot to the log's columns; `pose(row)` applies that row.
export function robotPoser(robot, log) {
  const base = ['x', 'y', 'z', 'qx', 'qy', 'qz', 'qw'].map((c) => log.column(`q_base_${c}`));
  const joints = Object.values(robot.joints)
    .filter((joint) => joint.jointType !== 'fixed' && log.has(`q_${joint.urdfName}`))
    .map((joint) => ({ joint, q: log.column(`q_${joint.urdfName}`) }));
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
