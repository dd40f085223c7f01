// What the controller and the host logged, drawn around the robot: soles and planned footsteps, CoM and its
// ground projection, measured and planned CoP, capture point, contact forces, hand and target, obstacles,
// pushes and the gaze ray (the collision pairs in danger: pairs.js). Each group can be hidden from the legend.
import * as THREE from 'three';
import { NEAR } from './pairs.js';

const GRAVITY = 9.81;
const GROUND = 0.002;  // markers on the ground sit just above the grid
const NEWTONS_PER_METRE = 1500;  // contact force arrows: 600 N is 0.4 m
const NEWTON_SECONDS_PER_METRE = 40;  // push arrows: 15 N·s is 0.375 m
const PUSH_SHOWN_S = 0.4;  // a push arrow stays this long after the push
const DANGER_M = 0.05;  // an obstacle closer than this to the robot is drawn in red
const GAZE_RAY_M = 3;
// The frames of a planned step's foot index: the scenario's `plan_feet` as shipped (docs/sim.md), which
// summary.json does not record.
const PLAN_FEET = ['l_sole', 'r_sole'];

export const COLOURS = {
  sole: 0x2e7d32, soleAir: 0x9e9e9e, plan: 0xef6c00, com: 0x1565c0, cop: 0xc62828, planCop: 0xff8f00,
  capture: 0x6a1b9a, force: 0x00897b, hand: 0x37474f, target: 0xd81b60, obstacle: 0x78909c, danger: 0xe53935,
  push: 0xf50057, gaze: 0xfdd835,
};

const css = (hex) => `#${hex.toString(16).padStart(6, '0')}`;
export const LEGEND = [
  ['soles', 'soles (filled: in contact)', COLOURS.sole], ['plan', 'planned footsteps', COLOURS.plan],
  ['com', 'CoM and ground projection', COLOURS.com], ['cop', 'CoP measured', COLOURS.cop],
  ['planCop', 'CoP planned', COLOURS.planCop], ['capture', 'capture point', COLOURS.capture],
  ['forces', 'contact forces', COLOURS.force], ['hand', 'hand → target', COLOURS.target],
  ['obstacles', 'obstacles (red: < 5 cm)', COLOURS.obstacle], ['pairs', 'collision pairs in danger', NEAR],
  ['pushes', 'pushes', COLOURS.push], ['gaze', 'gaze ray', COLOURS.gaze],
].map(([key, label, colour]) => ({ key, label, colour: css(colour) }));

const basic = (colour, extra = {}) => new THREE.MeshBasicMaterial({ color: colour, ...extra });
// Markers that would hide inside the robot or under a foot (CoM, CoP, capture point) are drawn over it.
const onTop = (mesh) => {
  mesh.material.depthTest = false;
  mesh.renderOrder = 10;
  return mesh;
};

// An arrow of solid shaft and head along +z from its origin, scaled to its length by `setArrow`; drawn over
// the robot, whose legs and arms would hide contact forces and pushes.
function arrow(colour, radius) {
  const group = new THREE.Group();
  const material = new THREE.MeshBasicMaterial({ color: colour, depthTest: false, transparent: true, opacity: 0.9 });
  const shaft = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, 1, 12), material);
  const head = new THREE.Mesh(new THREE.ConeGeometry(2.5 * radius, 6 * radius, 16), material);
  shaft.rotation.x = head.rotation.x = Math.PI / 2;  // cylinders and cones are built along y
  shaft.renderOrder = head.renderOrder = 10;
  group.add(shaft, head);
  group.parts = { shaft, head, headLength: 6 * radius };
  return group;
}

const Z = new THREE.Vector3(0, 0, 1);
function setArrow(group, from, direction, length) {
  const { shaft, head, headLength } = group.parts;
  const body = Math.max(length - headLength, 1e-3);
  group.position.copy(from);
  group.quaternion.setFromUnitVectors(Z, direction);
  shaft.scale.set(1, body, 1);
  shaft.position.z = body / 2;
  head.position.z = body + headLength / 2;
}
const line = (points, colour) =>
  new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), new THREE.LineBasicMaterial({ color: colour }));

function rectangle(sole, colour) {
  const { x_min: x0, x_max: x1, y_min: y0, y_max: y1 } = sole;
  const group = new THREE.Group();
  const outline = [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]].map(([x, y]) => new THREE.Vector3(x, y, 0));
  group.add(line(outline, colour));
  const fill = new THREE.Mesh(new THREE.PlaneGeometry(x1 - x0, y1 - y0), basic(colour, { transparent: true, opacity: 0.35, depthWrite: false }));
  fill.position.set((x0 + x1) / 2, (y0 + y1) / 2, 0);
  group.add(fill);
  group.fill = fill;
  return group;
}

const disc = (radius, colour) => new THREE.Mesh(new THREE.CircleGeometry(radius, 24), basic(colour));
const ring = (radius, colour) => new THREE.Mesh(new THREE.RingGeometry(radius * 0.6, radius, 24), basic(colour, { side: THREE.DoubleSide }));
const ball = (radius, colour, extra) => new THREE.Mesh(new THREE.SphereGeometry(radius, 20, 14), basic(colour, extra));

const diamond = (size, colour) => new THREE.Mesh(new THREE.CircleGeometry(size, 4), basic(colour));

function obstacleMesh(o) {
  // See-through: an obstacle must not hide the robot reaching around it.
  const material = new THREE.MeshPhongMaterial({ color: COLOURS.obstacle, transparent: true, opacity: 0.45, depthWrite: false });
  if (o.kind === 'sphere') {
    const mesh = new THREE.Mesh(new THREE.SphereGeometry(o.radius, 24, 16), material);
    mesh.position.set(...o.center);
    return mesh;
  }
  if (o.kind === 'box') {
    const mesh = new THREE.Mesh(new THREE.BoxGeometry(...o.size), material);
    mesh.position.set(...o.center);
    mesh.rotation.z = o.yaw;
    return mesh;
  }
  const a = new THREE.Vector3(...o.a);
  const b = new THREE.Vector3(...o.b);
  const mesh = new THREE.Mesh(new THREE.CapsuleGeometry(o.radius, a.distanceTo(b), 8, 20), material);
  mesh.position.copy(a).add(b).multiplyScalar(0.5);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), b.clone().sub(a).normalize());
  return mesh;
}

// The rows of footsteps_plan.csv (time, then x, y, foot per planned step), looked up by time.
export function parsePlan(text) {
  const rows = text.split('\n').filter((l) => l).map((l) => l.split(',').map(Number));
  const times = rows.map((r) => r[0]);
  return {
    at(t) {
      let lo = 0;
      let hi = times.length - 1;
      if (hi < 0 || times[0] > t) return [];
      while (lo < hi) {
        const mid = (lo + hi + 1) >> 1;
        if (times[mid] <= t) lo = mid; else hi = mid - 1;
      }
      const steps = [];
      for (let i = 1; i + 2 < rows[lo].length; i += 3) steps.push({ x: rows[lo][i], y: rows[lo][i + 1], foot: rows[lo][i + 2] });
      return steps;
    },
  };
}

export class Overlays {
  constructor(scene, robot, log, summary, plan) {
    this.log = log;
    this.robot = robot;
    this.summary = summary;
    this.plan = plan;
    this.groups = {};
    for (const { key } of LEGEND) {
      this.groups[key] = new THREE.Group();
      scene.add(this.groups[key]);
    }
    const col = (name) => (log.has(name) ? log.column(name) : null);
    this.col = col;
    this.soles = (summary?.soles ?? []).map((sole) => {
      const mesh = rectangle(sole, COLOURS.sole);
      this.groups.soles.add(mesh);
      const force = arrow(COLOURS.force, 0.008);
      this.groups.forces.add(force);
      const c = (s) => col(`${sole.frame}_${s}`);
      return { sole, mesh, force, x: c('x'), y: c('y'), yaw: c('yaw'), contact: c('contact'), fz: c('fz'), copX: c('cop_x'), copY: c('cop_y') };
    });
    this.planMeshes = {};  // per sole frame: the rectangles of its planned steps
    this.com = onTop(ball(0.03, COLOURS.com));
    this.comGround = onTop(disc(0.02, COLOURS.com));
    this.comLine = onTop(line([new THREE.Vector3(), new THREE.Vector3(0, 0, 1)], COLOURS.com));
    this.groups.com.add(this.com, this.comGround, this.comLine);
    this.cop = onTop(disc(0.016, COLOURS.cop));
    this.groups.cop.add(this.cop);
    this.planCop = onTop(ring(0.024, COLOURS.planCop));
    this.groups.planCop.add(this.planCop);
    this.capture = onTop(diamond(0.026, COLOURS.capture));
    this.groups.capture.add(this.capture);
    this.hand = ball(0.018, COLOURS.hand);
    this.target = ball(0.035, COLOURS.target, { wireframe: true });
    this.handLine = line([new THREE.Vector3(), new THREE.Vector3()], COLOURS.target);
    this.groups.hand.add(this.hand, this.target, this.handLine);
    this.obstacles = (summary?.obstacles ?? []).map((o) => obstacleMesh(o));
    this.groups.obstacles.add(...this.obstacles);
    this.pushes = (summary?.pushes ?? []).map((p) => {
      const shown = arrow(COLOURS.push, 0.015);
      this.groups.pushes.add(shown);
      return { push: p, arrow: shown };
    });
    this.gaze = line([new THREE.Vector3(), new THREE.Vector3(GAZE_RAY_M, 0, 0)], COLOURS.gaze);
    this.groups.gaze.add(this.gaze);
  }

  // A push given after the start (a live session's): drawn like the summary's.
  addPush(push) {
    const shown = arrow(COLOURS.push, 0.015);
    this.groups.pushes.add(shown);
    this.pushes.push({ push, arrow: shown });
  }

  setVisible(key, visible) {
    this.groups[key].visible = visible;
  }

  // Places every marker at row `r`; the robot must be posed at that row already (gaze, pushes).
  update(r) {
    const v = (name) => { const c = this.col(name); return c ? c[r] : NaN; };
    const place = (mesh, x, y, z = GROUND) => {
      mesh.visible = Number.isFinite(x) && Number.isFinite(y);
      if (mesh.visible) mesh.position.set(x, y, z);
    };
    for (const s of this.soles) {
      place(s.mesh, s.x?.[r], s.y?.[r]);
      s.mesh.rotation.z = s.yaw?.[r] ?? 0;
      const inContact = s.contact?.[r] > 0.5;
      s.mesh.fill.material.opacity = inContact ? 0.45 : 0.08;
      const fz = s.fz?.[r];
      s.force.visible = Number.isFinite(fz) && fz > 1 && Number.isFinite(s.copX[r]);
      if (s.force.visible) setArrow(s.force, new THREE.Vector3(s.copX[r], s.copY[r], GROUND), Z, fz / NEWTONS_PER_METRE);
    }
    this.updatePlan(v('time'));
    const [cx, cy, cz] = [v('com_x'), v('com_y'), v('com_z')];
    place(this.com, cx, cy, cz);
    place(this.comGround, cx, cy);
    this.comLine.geometry.setFromPoints([new THREE.Vector3(cx, cy, GROUND), new THREE.Vector3(cx, cy, cz)]);
    place(this.cop, v('cop_x'), v('cop_y'), 2 * GROUND);
    place(this.planCop, v('plan_cop_x'), v('plan_cop_y'), 2 * GROUND);
    // Capture point of the linear inverted pendulum at the CoM's height: ξ = c + ċ / ω, ω = √(g / z).
    const omega = Math.sqrt(GRAVITY / cz);
    place(this.capture, cx + v('comv_x') / omega, cy + v('comv_y') / omega, 3 * GROUND);
    const hand = new THREE.Vector3(v('hand_x'), v('hand_y'), v('hand_z'));
    const target = new THREE.Vector3(v('target_x'), v('target_y'), v('target_z'));
    place(this.hand, hand.x, hand.y, hand.z);
    place(this.target, target.x, target.y, target.z);
    this.handLine.visible = this.target.visible && this.hand.visible;
    if (this.handLine.visible) this.handLine.geometry.setFromPoints([hand, target]);
    const danger = v('obstacle_distance') < DANGER_M;
    for (const o of this.obstacles) o.material.color.setHex(danger ? COLOURS.danger : COLOURS.obstacle);
    this.updatePushes(v('time'));
    this.updateGaze();
  }

  // Planned steps drawn as the sole of their foot.
  updatePlan(t) {
    const steps = this.plan ? this.plan.at(t) : [];
    const soles = this.summary?.soles ?? [];
    const used = new Map();
    for (const step of steps) {
      const sole = soles.find((s) => s.frame === PLAN_FEET[step.foot]) ?? soles[0];
      if (!sole || !Number.isFinite(step.x)) continue;
      const pool = this.planMeshes[sole.frame] ??= [];
      const n = used.get(pool) ?? 0;
      if (n === pool.length) {
        pool.push(rectangle(sole, COLOURS.plan));
        this.groups.plan.add(pool[n]);
      }
      pool[n].position.set(step.x, step.y, 1.5 * GROUND);
      used.set(pool, n + 1);
    }
    for (const pool of Object.values(this.planMeshes)) pool.forEach((mesh, k) => { mesh.visible = k < (used.get(pool) ?? 0); });
  }

  updatePushes(t) {
    for (const { push, arrow } of this.pushes) {
      const link = this.robot.links[push.body] ?? this.robot.frames?.[push.body];
      arrow.visible = Boolean(link) && t >= push.time_s && t < push.time_s + push.duration_s + PUSH_SHOWN_S;
      if (!arrow.visible) continue;
      const impulse = new THREE.Vector3(...push.impulse_Ns);
      const length = impulse.length() / NEWTON_SECONDS_PER_METRE;
      const at = link.getWorldPosition(new THREE.Vector3());
      const direction = impulse.normalize();
      setArrow(arrow, at.clone().addScaledVector(direction, -length), direction, length);  // ends at the pushed body
    }
  }

  updateGaze() {
    const frame = this.robot.links.gaze ?? this.robot.frames?.gaze;
    this.gaze.visible = Boolean(frame);
    if (!frame) return;
    this.gaze.matrixAutoUpdate = false;
    this.gaze.matrix.copy(frame.matrixWorld);
  }
}
