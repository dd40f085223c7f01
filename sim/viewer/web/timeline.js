// The replay's clock: play, pause, speed, scrub, one cycle back or forward. It owns the current row and
// tells `onChange(row)` each time it moves.
const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 4];
// Drawn as SVG: the media-control characters are missing from many fonts.
const ICONS = {
  back: '<path d="M3 2h2v12H3zM14 2v12L6 8z"/>',
  forward: '<path d="M11 2h2v12h-2zM2 2v12l8-6z"/>',
  play: '<path d="M4 2v12l10-6z"/>',
  pause: '<path d="M3 2h4v12H3zM9 2h4v12H9z"/>',
};
const icon = (name) => `<svg viewBox="0 0 16 16" width="14" height="14" fill="currentColor">${ICONS[name]}</svg>`;

export class Timeline {
  constructor(root, time, onChange) {
    this.time = time;
    this.onChange = onChange;
    this.row = 0;
    this.playing = false;
    this.speed = 1;
    root.innerHTML = `
      <button data-act="back" title="one cycle back (←)">${icon('back')}</button>
      <button data-act="play" title="play / pause (space)">${icon('play')}</button>
      <button data-act="forward" title="one cycle forward (→)">${icon('forward')}</button>
      <select title="speed">${SPEEDS.map((s) => `<option value="${s}"${s === 1 ? ' selected' : ''}>${s}×</option>`).join('')}</select>
      <input type="range" min="0" max="${time.length - 1}" step="1" value="0">
      <span class="clock"></span>`;
    this.playButton = root.querySelector('[data-act=play]');
    this.slider = root.querySelector('input');
    this.clock = root.querySelector('.clock');
    root.querySelector('[data-act=back]').onclick = () => this.step(-1);
    root.querySelector('[data-act=forward]').onclick = () => this.step(1);
    this.playButton.onclick = () => this.setPlaying(!this.playing);
    root.querySelector('select').onchange = (e) => { this.speed = Number(e.target.value); };
    this.slider.oninput = () => this.setRow(Number(this.slider.value));
    window.addEventListener('keydown', (e) => {
      if (e.target.tagName === 'SELECT' || e.target.tagName === 'INPUT') return;  // they take their own keys
      if (e.key === ' ') { this.setPlaying(!this.playing); e.preventDefault(); }
      if (e.key === 'ArrowLeft') this.step(e.shiftKey ? -10 : -1);
      if (e.key === 'ArrowRight') this.step(e.shiftKey ? 10 : 1);
    });
  }

  // The last row at or before t.
  rowAt(t) {
    let lo = 0;
    let hi = this.time.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.time[mid] <= t + 1e-9) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  setRow(row) {
    this.row = Math.max(0, Math.min(this.time.length - 1, row));
    this.slider.value = String(this.row);
    const end = this.time[this.time.length - 1];
    this.clock.textContent = `t = ${this.time[this.row].toFixed(3)} s / ${end.toFixed(3)} s   cycle ${this.row}`;
    this.onChange(this.row);
  }

  seek(t) {
    this.setRow(this.rowAt(t));
  }

  step(rows) {
    this.setPlaying(false);
    this.setRow(this.row + rows);
  }

  setPlaying(playing) {
    this.playing = playing;
    this.playButton.innerHTML = icon(playing ? 'pause' : 'play');
    if (playing && this.row === this.time.length - 1) this.setRow(0);
    this.playClock = null;
  }

  // Called once per animation frame: advances the replay by the frame's wall time × speed.
  tick(now) {
    if (!this.playing) return;
    if (this.playClock === null) this.playClock = { wall: now, t: this.time[this.row] };
    const t = this.playClock.t + ((now - this.playClock.wall) / 1000) * this.speed;
    const row = this.rowAt(t);
    if (row !== this.row) this.setRow(row);
    if (row === this.time.length - 1) this.setPlaying(false);
  }
}
