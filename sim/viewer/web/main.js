// The replay page: loads the run folder's files and the robot, then draws the run at the timeline's row.
// window.strideViewer is its read-only face for scripts and tests: ready, loadMs, renderer, quality
// (quality.js), span, state(), seek(t), frame(t), plotValues(), pairsInDanger(), logRow(r). `?record` is
// the recorder's page (record.py): no plots, no timeline, and a frame drawn only when frame(t) asks for it.
import 'uplot/dist/uPlot.min.css';
import './viewer.css';
import { readStlog } from './stlog.js';
import { createScene } from './scene.js';
import { chooseQuality, rendererName } from './quality.js';
import { loadRobot, robotPoser } from './robot.js';
import { Overlays, parsePlan } from './overlays.js';
import { legend, describe } from './hud.js';
import { liveMain } from './live.js';
import { PairLines } from './pairs.js';
import { Plots } from './plots.js';
import { Timeline } from './timeline.js';

async function fetchOk(url, what) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: ${response.status} ${response.statusText} (expected ${what})`);
  return response;
}

// Optional files of a run folder: null when the run did not write them.
async function fetchOptional(url, read) {
  const response = await fetch(url);
  return response.ok ? read(response) : null;
}

async function main() {
  const started = performance.now();
  const params = new URLSearchParams(window.location.search);
  const recording = params.has('record');
  document.body.classList.toggle('recording', recording);
  const renderer = rendererName();
  const quality = chooseQuality(params, recording, renderer);
  const config = await (await fetchOk('config.json', 'the viewer configuration')).json();
  if (config.live) return liveMain(config, params, started, { renderer, quality });
  // The log is read as soon as it has arrived, while the other files are still on their way.
  const [log, summary, planText, robot] = await Promise.all([
    fetchOk('run/log.stlog', 'the run\'s log.stlog').then((r) => r.arrayBuffer()).then((b) => readStlog(b, `${config.run}/log.stlog`)),
    fetchOptional('run/summary.json', (r) => r.json()),
    fetchOptional('run/footsteps_plan.csv', (r) => r.text()),
    loadRobot(config.urdf, quality),
  ]);
  document.title = `${log.meta.scenario ?? config.run} — Stride viewer`;

  const view = createScene(document.getElementById('view'), quality);
  view.scene.add(robot);
  const poser = robotPoser(robot, log);
  const overlays = new Overlays(view.scene, robot, log, summary, planText ? parsePlan(planText) : null);
  const pairs = new PairLines(overlays.groups.pairs, log, document.getElementById('pairs'), recording ? 4 : 8);
  const following = legend(document.getElementById('legend'), overlays, robot);
  const hud = document.getElementById('hud');
  const baseX = log.column('q_base_x');
  const baseY = log.column('q_base_y');
  let plots = null;
  const show = (row) => {
    poser.pose(row);
    overlays.update(row);
    pairs.update(row);
    hud.innerHTML = describe(log, summary, row, recording);
    if (following()) view.follow(baseX[row], baseY[row]);
    plots?.setTime(log.column('time')[row], row);
  };
  const timeline = new Timeline(document.getElementById('timeline'), log.column('time'), show);
  if (!recording) plots = new Plots(document.getElementById('plots'), log, (t) => timeline.seek(t));
  // ?t=SECONDS opens the run at that instant (a link to a moment of a run).
  timeline.seek(Number(params.get('t') ?? 0));

  const draw = () => {
    view.render();
    pairs.declutter();
  };
  const frames = [];
  const animate = (now) => {
    frames.push(now);
    if (frames.length > 120) frames.shift();
    timeline.tick(now);
    draw();
    requestAnimationFrame(animate);
  };
  // The recorder draws each frame itself (frame(t)): no render of its own in between to wait for.
  if (!recording) requestAnimationFrame(animate);

  window.strideViewer = {
    ready: true,
    loadMs: performance.now() - started,
    renderer,
    quality,
    drawn: () => view.drawn(),
    rows: log.rows,
    span: [log.column('time')[0], log.column('time')[log.rows - 1]],
    // Frames per second over the last 120 animation frames.
    fps: () => (frames.length < 2 ? 0 : (1000 * (frames.length - 1)) / (frames[frames.length - 1] - frames[0])),
    seek: (t) => timeline.seek(t),
    frame: (t) => { timeline.seek(t); draw(); },
    play: (speed = 1) => { timeline.speed = speed; timeline.setPlaying(true); },
    setVisible: (key, visible) => (key === 'robot' ? (robot.visible = visible) : overlays.setVisible(key, visible)),
    state: () => ({ row: timeline.row, time: log.column('time')[timeline.row], ...poser.state() }),
    plotValues: () => plots.valuesAt(timeline.row),
    pairsInDanger: () => pairs.drawn(),
    // Every column of row r as the page decoded it (text columns as their text).
    logRow: (r) => Object.fromEntries(log.columns.map((c) => [c.name, c.format === 'text' ? log.text(c.name, r) : log.column(c.name)[r]])),
  };
  document.body.dataset.ready = 'true';
}

main().catch((error) => {
  const box = document.getElementById('error');
  box.textContent = error.message;
  box.hidden = false;
  window.strideViewer = { ready: false, error: error.message };
  document.body.dataset.ready = 'error';
});
