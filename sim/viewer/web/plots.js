// The log's signals against time (uPlot), with one cursor: the replay's time is a line on every plot, a
// click on a plot jumps there, and zooming one plot's time axis zooms them all.
import uPlot from 'uplot';

const PALETTE = ['#d81b60', '#37474f', '#2e7d32', '#1565c0', '#ef6c00', '#6a1b9a', '#00897b'];

// Each plot: a title and the columns it draws (those missing from the log are left out); `log10` plots draw
// the decimal logarithm (zeros are not drawn; uPlot's own log axis cannot span the 30 decades of the
// violations); `right` columns use a second axis.
export const PLOT_DEFINITIONS = [
  { title: 'x [m]', columns: ['target_x', 'hand_x', 'support_x', 'com_x'] },
  { title: 'y [m]', columns: ['target_y', 'hand_y', 'support_y', 'com_y'] },
  { title: 'CoM velocity [m/s]', columns: ['comv_x', 'comv_y'] },
  { title: 'solve time [ms] · iterations (right)', columns: ['ms_solve'], right: ['iterations'] },
  { title: 'violation per level: log₁₀ ‖v‖²', columns: (log) => log.columns.filter((c) => c.name.startsWith('viol_')).map((c) => c.name), log10: true },
];

// uPlot's gaps are nulls (a NaN would spoil the axis range).
function seriesData(log, name, log10) {
  if (log10) return Array.from(log.column(name), (x) => (x > 0 ? Math.log10(x) : null));
  return Array.from(log.column(name), (x) => (Number.isNaN(x) ? null : x));
}

function legendValue(v, format) {
  if (v == null) return '—';
  if (format === 'integer') return v.toFixed(0);
  return Math.abs(v) < 1e-3 && v !== 0 ? v.toExponential(2) : v.toFixed(3);
}

function definitionColumns(def, log) {
  const names = typeof def.columns === 'function' ? def.columns(log) : def.columns;
  return { left: names.filter((n) => log.has(n)), right: (def.right ?? []).filter((n) => log.has(n)) };
}

export class Plots {
  constructor(container, log, onSeek) {
    this.time = log.column('time');
    this.plots = [];
    this.at = null;  // the replay's time and row (setTime)
    const width = () => container.clientWidth - 16;
    let syncing = false;
    const syncScales = (u) => {
      if (syncing) return;
      syncing = true;
      const { min, max } = u.scales.x;
      for (const other of this.plots) if (other !== u) other.setScale('x', { min, max });
      syncing = false;
    };
    PLOT_DEFINITIONS.forEach((def, p) => {
      const { left, right } = definitionColumns(def, log);
      if (left.length + right.length === 0) return;
      const names = [...left, ...right];
      const series = [{ label: 't [s]', value: (u, v) => (v == null ? '' : v.toFixed(3)) }, ...names.map((name, i) => ({
        label: name,
        stroke: PALETTE[i % PALETTE.length],
        width: 1.25,
        scale: right.includes(name) ? 'right' : 'y',
        value: (u, v) => legendValue(v, log.columns.find((c) => c.name === name).format),
      }))];
      const axes = [
        { stroke: '#555', grid: { stroke: '#eceff1' }, ticks: { stroke: '#cfd8dc' } },
        { stroke: '#555', grid: { stroke: '#eceff1' }, ticks: { stroke: '#cfd8dc' }, size: 56 },
      ];
      if (right.length) axes.push({ scale: 'right', side: 1, stroke: '#777', grid: { show: false }, size: 40 });
      const opts = {
        title: def.title,
        width: width(),
        height: 150,
        series,
        axes,
        scales: { x: { time: false }, y: {}, right: {} },
        cursor: { sync: { key: 'stride' }, drag: { x: true, y: false } },
        legend: { live: true },
        // The replay's time drawn again where the plot's x axis moved: drawn first, resized, zoomed.
        hooks: {
          setScale: [(u, key) => key === 'x' && syncScales(u), (u, key) => key === 'x' && this.showTime(u)],
          ready: [(u) => this.showTime(u)],
          setSize: [(u) => this.showTime(u)],
        },
      };
      const data = [this.time, ...names.map((n) => seriesData(log, n, def.log10))];
      const u = new uPlot(opts, data, container);
      u.definition = def;
      u.names = names;
      const cursorLine = document.createElement('div');
      cursorLine.className = 'time-cursor';
      u.over.appendChild(cursorLine);
      u.timeLine = cursorLine;
      // A click (not the end of a zoom drag) jumps the replay to the time under the pointer.
      let downX = null;
      u.over.addEventListener('mousedown', (e) => { downX = e.clientX; });
      u.over.addEventListener('mouseup', (e) => {
        if (downX !== null && Math.abs(e.clientX - downX) < 3) onSeek(u.posToVal(e.offsetX, 'x'));
        downX = null;
      });
      u.over.addEventListener('dblclick', () => this.plots.forEach((o) => o.setScale('x', { min: this.time[0], max: this.time[this.time.length - 1] })));
      this.plots.push(u);
      this.showTime(u);
    });
    new ResizeObserver(() => this.plots.forEach((u) => u.setSize({ width: width(), height: 150 }))).observe(container);
  }

  // Moves the time line of every plot (a CSS move: the plots are not redrawn) and shows the values at row r
  // in the legends.
  setTime(t, r) {
    this.at = { t, r };
    this.plots.forEach((u) => this.showTime(u));
  }

  showTime(u) {
    if (!this.at || !u.timeLine) return;
    u.setLegend({ idx: this.at.r });
    const x = u.valToPos(this.at.t, 'x');
    u.timeLine.style.display = x >= 0 && x <= u.over.clientWidth ? 'block' : 'none';
    u.timeLine.style.transform = `translateX(${x}px)`;
  }

  // Draws the first `rows` rows of the log again (a live session's log grows; its arrays are longer).
  refresh(log, rows) {
    const head = (a) => a.subarray(0, rows);
    const part = { columns: log.columns, column: (name) => head(log.column(name)) };
    this.time = head(log.column('time'));
    this.rows = rows;
    this.plots.forEach((u) => u.setData([this.time, ...u.names.map((n) => seriesData(part, n, u.definition.log10))]));
  }

  // What each plot draws at row r, by title and series label (read back by the tests).
  valuesAt(r) {
    return Object.fromEntries(this.plots.map((u) => [u.definition.title,
      Object.fromEntries(u.series.slice(1).map((s, i) => [s.label, u.data[i + 1][r]]))]));
  }
}
