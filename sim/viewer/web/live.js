// The live page (stride-sim --live): the replay page's drawing bound to a log that grows with the states
// the session streams, and the controls that drive the run (live_panel.js). window.strideViewer is its face
// for scripts and tests: ready, live, hello, state(), send(message), sendRaw(text), replies, events,
// targetScreen(), bodyScreen(name), reloadText(), fps().
import * as THREE from 'three';
import { createScene } from './scene.js';
import { loadRobot, robotPoser } from './robot.js';
import { Overlays } from './overlays.js';
import { PairLines } from './pairs.js';
import { legend, describe } from './hud.js';
import { Plots } from './plots.js';
import { connect } from './live_connection.js';
import { createLiveLog } from './live_log.js';
import { TargetGizmo } from './live_gizmo.js';
import { LivePanel, cartesianTargets } from './live_panel.js';

// The link of the robot a ray from the pointer hits first (null: none).
function linkAt(view, robot, event) {
  const rect = view.canvas.getBoundingClientRect();
  const pointer = new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1, -((event.clientY - rect.top) / rect.height) * 2 + 1);
  const ray = new THREE.Raycaster();
  ray.setFromCamera(pointer, view.camera);
  for (const hit of ray.intersectObject(robot, true)) {
    for (let o = hit.object; o; o = o.parent) if (o.isURDFLink) return o.urdfName ?? o.name;
  }
  return null;
}

// Where a world point is drawn on the page (CSS pixels).
function screenOf(view, point) {
  const rect = view.canvas.getBoundingClientRect();
  const p = point.clone().project(view.camera);
  return { x: rect.left + ((p.x + 1) / 2) * rect.width, y: rect.top + ((1 - p.y) / 2) * rect.height };
}

export async function liveMain(config, params, started, { renderer, quality }) {
  document.body.classList.add('live');
  const connection = connect(params.get('token'));
  const replies = [];
  const events = [];
  connection.on('reply', (m) => replies.push(m));
  const hello = await new Promise((resolve, reject) => {
    connection.on('hello', resolve);
    connection.on('closed', () => reject(new Error('the live session refused the connection or ended (a wrong or missing ?token=?)')));
  });
  const robot = await loadRobot(config.urdf, quality);
  document.title = `${hello.scenario} (live) — Stride viewer`;
  const log = createLiveLog(hello);
  const summary = { soles: hello.soles, obstacles: hello.obstacles, pushes: [] };
  const view = createScene(document.getElementById('view'), quality);
  view.scene.add(robot);
  const poser = robotPoser(robot, log);
  const overlays = new Overlays(view.scene, robot, log, summary, null);
  const pairs = new PairLines(overlays.groups.pairs, log, document.getElementById('pairs'), 8);
  const following = legend(document.getElementById('legend'), overlays, robot);
  const hud = document.getElementById('hud');
  const send = (message) => connection.send(message);
  const panel = new LivePanel(document.getElementById('timeline'), document.getElementById('control'), send);
  const gizmo = new TargetGizmo(view, (m) => send(m).then((r) => { panel.remember(m, r); panel.note(r); }));
  let targets = [];
  const describeSession = (h) => {
    targets = cartesianTargets(h);
    panel.describe(h, targets, (t) => gizmo.select(t, t?.value));
  };
  describeSession(hello);
  connection.on('hello', (h) => { window.strideViewer.hello = h; describeSession(h); });

  let state = null;
  let connected = true;
  let row = -1;
  // The plots (the run bar's button) of the rows received, drawn again at most 4 times a second.
  let plots = null;
  let plotted = 0;
  const plotNow = () => {
    if (!document.body.classList.contains('live-plots') || log.rows < 2) return;
    plots ??= new Plots(document.getElementById('plots'), log, () => {});
    plots.refresh(log, log.rows);
    plots.setTime(log.column('time')[row], row);
    plotted = performance.now();
  };
  panel.onPlots = plotNow;
  connection.on('state', (s) => {
    state = s;
    row = log.append(s.row, s.text);
    poser.pose(row);
    overlays.update(row);
    pairs.update(row);
    hud.innerHTML = describe(log, summary, row, false);
    if (following()) view.follow(log.column('q_base_x')[row], log.column('q_base_y')[row]);
    // The scenario's target is in the row; another is where the page last put it.
    const t = gizmo.selected;
    if (t && `${t.object}.${t.parameter}` === hello.target && log.has('target_x'))
      gizmo.place(['x', 'y', 'z'].map((c) => log.column(`target_${c}`)[row]));
    panel.status(s, connected);
    if (performance.now() - plotted > 250) plotNow();
  });
  connection.on('event', (e) => {
    events.push(e);
    if (e.command === 'reload') panel.reload(e);
    panel.note(e);
  });
  connection.on('closed', () => { connected = false; panel.status(state, false); });

  // A click (not the end of an orbit drag, not on the gizmo) on the robot chooses the body to push.
  let down = null;
  view.canvas.addEventListener('pointerdown', (e) => { down = { x: e.clientX, y: e.clientY }; });
  view.canvas.addEventListener('pointerup', (e) => {
    if (!down || Math.hypot(e.clientX - down.x, e.clientY - down.y) > 4 || gizmo.dragging || gizmo.controls.axis) return;
    const link = linkAt(view, robot, e);
    if (link) panel.selectBody(link);
  });
  // Pushes sent: drawn at their time once taken.
  const sendPush = panel.push.bind(panel);
  panel.push = async () => {
    const reply = await sendPush();
    if (reply?.ok && reply.command === 'push') {
      const dir = panel.panel.querySelector('[data-field=dir]').value.split(/[\s,]+/).filter(Boolean).map(Number);
      const size = Number(panel.panel.querySelector('[data-field=impulse]').value);
      const norm = Math.hypot(...dir);
      overlays.addPush({ time_s: reply.time, body: panel.body, impulse_Ns: dir.map((x) => (x / norm) * size),
        duration_s: Number(panel.panel.querySelector('[data-field=duration]').value) });
    }
    return reply;
  };

  const frames = [];
  const animate = (now) => {
    frames.push(now);
    if (frames.length > 120) frames.shift();
    view.render();
    pairs.declutter();
    requestAnimationFrame(animate);
  };
  requestAnimationFrame(animate);

  window.strideViewer = {
    ready: true,
    live: true,
    loadMs: performance.now() - started,
    renderer,
    quality,
    drawn: () => view.drawn(),
    hello,
    replies,
    events,
    fps: () => (frames.length < 2 ? 0 : (1000 * (frames.length - 1)) / (frames[frames.length - 1] - frames[0])),
    state: () => (state && { cycle: state.cycle, time: state.time, paused: state.paused, ended: state.ended, row, received: log.rows, ...poser.state() }),
    logRow: (r = row) => log.row(r),
    send,
    sendRaw: (text) => connection.sendRaw(text),
    targetScreen: () => screenOf(view, gizmo.proxy.position),
    targetPosition: () => gizmo.proxy.position.toArray(),
    gizmoSent: () => gizmo.sent,
    // Where a click hits the link: the middle of its own shapes (not of the links it carries).
    bodyScreen: (name) => {
      const link = robot.links[name];
      if (!link) return null;
      const box = new THREE.Box3();
      for (const child of link.children) if (child.isURDFVisual) box.expandByObject(child);
      return screenOf(view, box.isEmpty() ? link.getWorldPosition(new THREE.Vector3()) : box.getCenter(new THREE.Vector3()));
    },
    selectedBody: () => panel.body,
    // The pushes the page draws now (body, and whether its arrow is shown).
    // Each plot's values at its last drawn row, with that row's time.
    plotValues: () => plots && { time: log.column('time')[plots.rows - 1], values: plots.valuesAt(plots.rows - 1) },
    pushes: () => overlays.pushes.map(({ push, arrow }) => ({ body: push.body, time: push.time_s, shown: arrow.visible })),
    reloadText: () => document.getElementById('reload')?.textContent ?? '',
    setVisible: (key, visible) => (key === 'robot' ? (robot.visible = visible) : overlays.setVisible(key, visible)),
  };
  document.body.dataset.ready = 'true';
}
