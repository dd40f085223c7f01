// A form for an object's live parameters, generated from its declared schema (the session's description):
// a number field with the declared range and unit, a check box for a boolean, a list for a choice, one
// field per element of a 3-vector or vector, a text field otherwise. read() gives the typed value.
const escape = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));

function range(spec) {
  const min = spec.min === null ? '' : ` min="${spec.min}"`;
  const max = spec.max === null ? '' : ` max="${spec.max}"`;
  return min + max;
}

function number(spec, value, step) {
  return `<input type="number" step="${step}"${range(spec)} value="${value ?? ''}">`;
}

function input(spec) {
  switch (spec.type) {
    case 'real': return number(spec, spec.value, 'any');
    case 'int': return number(spec, spec.value, '1');
    case 'bool': return `<input type="checkbox"${spec.value ? ' checked' : ''}>`;
    case 'choice': return `<select>${spec.choices.map((c) => `<option${c === spec.value ? ' selected' : ''}>${escape(c)}</option>`).join('')}</select>`;
    case 'vec3':
    case 'vector': return (spec.value ?? []).map((x) => number(spec, x, 'any')).join('');
    default: return `<input type="text" value="${escape(spec.value ?? '')}">`;
  }
}

function describe(spec) {
  const bounds = [spec.min !== null ? `≥ ${spec.min}` : '', spec.max !== null ? `≤ ${spec.max}` : ''].filter(Boolean).join(', ');
  return [spec.type, bounds, spec.unit].filter(Boolean).join(' · ');
}

// The value of a field row as the command sends it.
function read(spec, row) {
  const inputs = [...row.querySelectorAll('input, select')];
  switch (spec.type) {
    case 'real': return Number(inputs[0].value);
    case 'int': return Math.round(Number(inputs[0].value));
    case 'bool': return inputs[0].checked;
    case 'vec3':
    case 'vector': return inputs.map((i) => Number(i.value));
    default: return inputs[0].value;
  }
}

// Fills `root` with the form of `object`'s live parameters; `send(parameter, value)` returns the reply's
// promise, whose message is shown beside the field.
export function parameterForm(root, object, send) {
  const live = object.parameters.filter((p) => p.live && p.type !== 'path');
  if (live.length === 0) {
    root.innerHTML = `<p class="dim">${escape(object.name)} (${escape(object.type)}) declares no live parameter</p>`;
    return;
  }
  root.innerHTML = live.map((p, i) => `
    <div class="param" data-index="${i}" title="${escape(p.doc)}">
      <label>${escape(p.name)} <span class="dim">${escape(describe(p))}</span></label>
      <div class="fields">${input(p)}<button data-act="set">set</button></div>
      <div class="result"></div>
    </div>`).join('');
  root.querySelectorAll('.param').forEach((row) => {
    const spec = live[Number(row.dataset.index)];
    row.querySelector('[data-act=set]').onclick = async () => {
      const result = row.querySelector('.result');
      result.textContent = '…';
      const reply = await send(spec.name, read(spec, row));
      result.className = `result ${reply.ok ? 'ok' : 'bad'}`;
      result.textContent = reply.message;
    };
  });
}
