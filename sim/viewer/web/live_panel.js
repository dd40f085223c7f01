// The live page's controls: the run bar (pause, step, resume, reload, clock), the reload's verdict, the
// target to drag, the push of a clicked body, the terms on and off, the parameter forms and the last
// replies. Every command goes through `send` (the connection) and its reply is shown.
import { parameterForm } from './live_form.js';

const escape = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));

// The Cartesian targets: live 3-vectors in metres (the scenario's hand target first).
export function cartesianTargets(hello) {
  const all = hello.objects.flatMap((o) => o.parameters.filter((p) => p.live && p.type === 'vec3' && p.unit === 'm')
    .map((p) => ({ object: o.name, parameter: p.name, value: p.value })));
  const first = all.findIndex((t) => `${t.object}.${t.parameter}` === hello.target);
  if (first > 0) all.unshift(...all.splice(first, 1));
  return all;
}

export class LivePanel {
  constructor(bar, panel, send) {
    this.send = send;
    this.bar = bar;
    this.panel = panel;
    this.messages = [];
    this.body = null;
    bar.innerHTML = `
      <button data-act="pause" title="pause the run after this cycle">pause</button>
      <button data-act="step" title="one cycle (paused)">step</button>
      <input data-field="cycles" type="number" min="1" max="10000" value="1" title="cycles a step runs">
      <button data-act="resume" title="run paced again">resume</button>
      <button data-act="reload" title="load the hierarchy file again">reload hierarchy</button>
      <button data-act="plots" title="the plots of the last minute instead of the controls">plots</button>
      <span class="clock"></span><span class="connection"></span>`;
    bar.querySelector('[data-act=pause]').onclick = () => this.command({ type: 'pause' });
    bar.querySelector('[data-act=resume]').onclick = () => this.command({ type: 'resume' });
    bar.querySelector('[data-act=step]').onclick = () => this.command({ type: 'step', cycles: Number(bar.querySelector('[data-field=cycles]').value) });
    bar.querySelector('[data-act=reload]').onclick = () => this.command({ type: 'reload' });
    bar.querySelector('[data-act=plots]').onclick = (e) => {
      const plots = document.body.classList.toggle('live-plots');
      e.target.textContent = plots ? 'controls' : 'plots';
      this.onPlots?.(plots);
    };
    this.clock = bar.querySelector('.clock');
    this.connection = bar.querySelector('.connection');
  }

  // Builds the panel from the session's description (again after a reload).
  describe(hello, targets, onTarget) {
    this.hello = hello;
    const objects = hello.objects.filter((o) => o.parameters.some((p) => p.live));
    this.panel.innerHTML = `
      <section id="reload" class="${this.reloadClass ?? ''}">${this.reloadText ?? `hierarchy <b>${escape(hello.hierarchy)}</b> · save it (or press reload) to take a new one`}</section>
      <section><h3>target</h3><select data-field="target">${targets.map((t, i) => `<option value="${i}">${escape(t.object)}.${escape(t.parameter)}</option>`).join('')}
        <option value="-1">none</option></select> <span class="dim">drag the gizmo in the view</span></section>
      <section><h3>push</h3><div class="push">
        <span>body <b data-field="body">${escape(this.body ?? '(click the robot)')}</b></span>
        <label>direction <input data-field="dir" value="0 1 0" size="8"></label>
        <label>impulse <input data-field="impulse" type="number" min="0" max="200" step="any" value="15"> N·s</label>
        <label>duration <input data-field="duration" type="number" min="0.001" max="1" step="any" value="0.1"> s</label>
        <button data-act="push">push</button></div></section>
      <section><h3>terms</h3><div class="terms">${hello.levels.map((l) => `<div class="level"><span class="dim">${escape(l.name)}</span>
        ${l.terms.map((t) => `<label><input type="checkbox" data-term="${escape(t.name)}"${t.active ? ' checked' : ''}>${escape(t.name)}</label>`).join('')}</div>`).join('')}</div></section>
      <section><h3>parameters</h3><select data-field="object">${objects.map((o, i) => `<option value="${i}">${escape(o.name)} (${escape(o.type)})</option>`).join('')}</select>
        <div class="form"></div></section>
      <section><h3>replies</h3><ol class="messages"></ol></section>`;
    const targetSelect = this.panel.querySelector('[data-field=target]');
    targetSelect.onchange = () => onTarget(targets[Number(targetSelect.value)] ?? null);
    onTarget(targets[0] ?? null);
    this.panel.querySelector('[data-act=push]').onclick = () => this.push();
    this.panel.querySelectorAll('[data-term]').forEach((box) => {
      box.onchange = () => this.command({ type: 'active', term: box.dataset.term, on: box.checked });
    });
    const objectSelect = this.panel.querySelector('[data-field=object]');
    const showForm = () => {
      const object = objects[Number(objectSelect.value)];
      if (object) parameterForm(this.panel.querySelector('.form'), object, (parameter, value) => this.command({ type: 'set', object: object.name, parameter, value }));
    };
    objectSelect.onchange = showForm;
    showForm();
    this.showMessages();
  }

  selectBody(name) {
    this.body = name;
    const shown = this.panel.querySelector('[data-field=body]');
    if (shown) shown.textContent = name;
  }

  push() {
    const dir = this.panel.querySelector('[data-field=dir]').value.split(/[\s,]+/).filter(Boolean).map(Number);
    const size = Number(this.panel.querySelector('[data-field=impulse]').value);
    const norm = Math.hypot(...dir);
    if (!this.body) return this.note({ ok: false, message: 'push: click a body of the robot first' });
    if (dir.length !== 3 || !(norm > 0)) return this.note({ ok: false, message: 'push: the direction needs 3 numbers, not all zero' });
    return this.command({ type: 'push', body: this.body, impulse: dir.map((x) => (x / norm) * size),
      duration: Number(this.panel.querySelector('[data-field=duration]').value) });
  }

  async command(message) {
    const reply = await this.send(message);
    this.remember(message, reply);
    this.note(reply);
    return reply;
  }

  // A value the controller took: the forms built later show it (the description holds the values it had).
  remember(message, reply) {
    if (message.type !== 'set' || !reply.ok) return;
    const object = this.hello?.objects.find((o) => o.name === message.object);
    const spec = object?.parameters.find((p) => p.name === message.parameter);
    if (spec) spec.value = message.value;
  }

  note(reply) {
    this.messages.unshift(reply);
    this.messages.length = Math.min(this.messages.length, 12);
    this.showMessages();
  }

  showMessages() {
    const list = this.panel.querySelector('.messages');
    if (list) list.innerHTML = this.messages.map((m) => `<li class="${m.ok ? 'ok' : 'bad'}">${m.time !== undefined ? `${Number(m.time).toFixed(3)} s ` : ''}${escape(m.command ?? '')} ${escape(m.message)}</li>`).join('');
  }

  // A reload taken or refused: the verdict stays at the top of the panel until the next one.
  reload(event) {
    const step = Number.isFinite(event.torque_step) ? `<br><b>torque step the switch added: ${event.torque_step.toFixed(2)} N·m with the ramp, ${event.torque_jump.toFixed(2)} N·m switched at once</b>` : '';
    this.reloadClass = event.ok ? 'ok' : 'bad';
    this.reloadText = `${event.ok ? 'reload taken' : 'reload refused'} at ${Number(event.time).toFixed(3)} s: ${escape(event.message)}${step}`;
    const box = this.panel.querySelector('#reload');
    if (box) {
      box.className = this.reloadClass;
      box.innerHTML = this.reloadText;
    }
  }

  status(state, connected) {
    this.clock.textContent = `t = ${state ? state.time.toFixed(3) : '—'} s   cycle ${state?.cycle ?? '—'}${state?.paused ? '   paused' : ''}${state?.ended ? '   run over' : ''}`;
    this.connection.textContent = connected ? '' : ' · disconnected';
  }
}
