"""Reads and writes LexLS hierarchy files, independently of the C++ reader (numpy only).

A hierarchy is returned as a dict:
  n           number of variables
  hier_type   100, 200 or 210
  levels      list, highest priority first, of dicts with
                kind    'bounds' (simple bounds, level 0 only) or 'general'
                A       m x n matrix (a simple bound on variable j is the row e_j)
                lb, ub  length-m bounds
                status  length-m active-set codes (0 inactive, 1 lower, 2 upper, 3 equality)
                index   0-based variable index per row ('bounds' only)
  sol_guess, solution   numpy vectors or None
"""
import numpy as np

_KEYWORDS = ('#HierType', '#nVar', '#nObj', '#nCtr', '#ObjType', '#OBJECTIVE', '#SolGuess', '#Solution')


def read(path):
    with open(path) as f:
        lines = f.read().splitlines()
    blocks = []  # (header words, list of data word lists)
    start = 0
    if lines and lines[0].split() and lines[0].split()[0] not in _KEYWORDS and lines[0].lstrip().startswith('#'):
        start = 1
    current = None
    for raw in lines[start:]:
        words = raw.split()
        if not words:
            current = None
            continue
        if words[0] == '#':  # a comment line ('#' alone as first word), as stride::hqp::readLexls
            continue
        if words[0].startswith('#'):
            current = (words, [])
            blocks.append(current)
        else:
            if current is None:
                raise ValueError('%s: data outside a block: %r' % (path, raw))
            current[1].append(words)
    header = {}
    objectives = []
    vectors = {}
    for words, data in blocks:
        key = words[0]
        if key == '#OBJECTIVE':
            objectives.append((int(words[1]), data))
        elif key in ('#SolGuess', '#Solution'):
            vectors[key] = np.array([float(w) for row in data for w in row])
        else:
            header[key] = [int(w) for row in data for w in row]
    hier_type = header['#HierType'][0]
    n = header['#nVar'][0]
    p = header['#nObj'][0]
    counts = header['#nCtr']
    types = header['#ObjType']
    assert len(counts) == p and len(types) == p and len(objectives) == p, path
    levels = []
    for k, (idx, data) in enumerate(objectives):
        assert idx == k and len(data) == counts[k], path
        simple = types[k] == 100
        m = counts[k]
        A = np.zeros((m, n))
        lb = np.zeros(m)
        ub = np.zeros(m)
        status = np.zeros(m, dtype=int)
        index = np.zeros(m, dtype=int)
        for i, row in enumerate(data):
            vals = row
            ncoef = 1 if simple else n
            if simple:
                index[i] = int(vals[0]) - 1
                A[i, index[i]] = 1.0
            else:
                A[i, :] = [float(v) for v in vals[:n]]
            if hier_type == 100:
                lb[i] = ub[i] = float(vals[ncoef])
            else:
                lb[i] = float(vals[ncoef])
                ub[i] = float(vals[ncoef + 1])
            if hier_type == 210:
                status[i] = int(vals[-1])
            else:
                status[i] = 3 if lb[i] == ub[i] else 0
        levels.append(dict(kind='bounds' if simple else 'general', A=A, lb=lb, ub=ub, status=status, index=index))
    return dict(n=n, hier_type=hier_type, levels=levels,
                sol_guess=vectors.get('#SolGuess'), solution=vectors.get('#Solution'))


def write(path, h, sol_guess=None, solution=None, comment='written by the oracle driver'):
    """Writes hierarchy h (as returned by read); HierType 210 with h's statuses."""
    with open(path, 'w') as f:
        f.write(text(h, sol_guess, solution, comment))


def write_cycles(path, hierarchies, comment='written by the oracle driver'):
    """Writes a multi-cycle file (cycle k = hierarchies[k], as Controller::setProblemDump does), no guesses."""
    with open(path, 'w') as f:
        for k, h in enumerate(hierarchies):
            f.write('# stride cycle %d t=%d\n' % (k, k) + text(h, comment=comment))


def text(h, sol_guess=None, solution=None, comment='written by the oracle driver'):
    """Hierarchy h in the LexLS text format (HierType 210 with h's statuses)."""
    n = h['n']
    out = ['# ' + comment, '', '#HierType', '210', '', '#nVar', str(n), '', '#nObj', str(len(h['levels'])), '',
           '#nCtr', ' '.join(str(len(l['lb'])) for l in h['levels']), '',
           '#ObjType', ' '.join('100' if l['kind'] == 'bounds' else '200' for l in h['levels'])]
    for k, l in enumerate(h['levels']):
        out += ['', '#OBJECTIVE %d' % k]
        for i in range(len(l['lb'])):
            if l['kind'] == 'bounds':
                coef = [str(int(l['index'][i]) + 1)]
            else:
                coef = [repr(float(v)) for v in l['A'][i]]
            out.append(' '.join(coef + [repr(float(l['lb'][i])), repr(float(l['ub'][i])), str(int(l['status'][i]))]))
    for key, v in (('#SolGuess', sol_guess), ('#Solution', solution)):
        if v is not None:
            out += ['', key] + [repr(float(e)) for e in v]
    return '\n'.join(out) + '\n'


def level_violations(h, x):
    """v_k = A_k x - clamp(A_k x, lb_k, ub_k) for every level."""
    result = []
    for l in h['levels']:
        r = l['A'] @ x
        result.append(r - np.clip(r, l['lb'], l['ub']))
    return result


def level_norms_sq(h, x):
    return [float(v @ v) for v in level_violations(h, x)]
