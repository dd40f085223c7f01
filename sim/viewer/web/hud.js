// The text over the 3D view and the legend's boxes, shared by the replay and the live page.
import { LEGEND } from './overlays.js';

export function legend(root, overlays, robot) {
  const rows = [{ key: 'robot', label: 'robot', colour: '#4059a6' }, ...LEGEND];
  root.innerHTML = rows.map((r) => `<label><input type="checkbox" data-key="${r.key}" checked><i style="background:${r.colour}"></i>${r.label}</label>`).join('')
    + '<label><input type="checkbox" data-key="follow" checked>camera follows the robot</label>';
  root.onchange = (e) => {
    const { key } = e.target.dataset;
    if (key === 'robot') robot.visible = e.target.checked;
    else if (key !== 'follow') overlays.setVisible(key, e.target.checked);
  };
  return () => root.querySelector('[data-key=follow]').checked;
}

// The text over the 3D view; `compact` (a video): the run and the time only, not to hide the robot.
export function describe(log, summary, row, compact) {
  const time = `t = ${log.column('time')[row].toFixed(3)} s`;
  const text = (name) => (log.has(name) ? log.text(name, row) : '');
  const number = (name, digits, unit) => {
    const x = log.has(name) ? log.column(name)[row] : NaN;
    return Number.isFinite(x) ? `${x.toFixed(digits)} ${unit}` : '—';
  };
  const fell = summary?.fell ? ` · <span class="bad">fell at ${summary.fall_time_s} s</span>` : '';
  if (compact) return `<b>${log.meta.scenario ?? 'run'}</b> · ${log.meta.engine ?? ''} · ${time}${fell}`;
  const lines = [
    `<b>${log.meta.scenario ?? 'run'}</b> · ${log.meta.engine ?? ''} · T = ${(Number(log.meta.control_period_s) * 1000).toFixed(0)} ms${fell}`,
    `${time} · status ${text('status')} · solver ${text('solver_status')} · ${number('iterations', 0, 'iterations')}`,
    `hand error ${number('hand_error', 3, 'm')} · solve ${number('ms_solve', 3, 'ms')}`,
  ];
  if (log.has('obstacle_distance')) lines.push(`obstacle distance ${number('obstacle_distance', 3, 'm')}`);
  return lines.join('<br>');
}
