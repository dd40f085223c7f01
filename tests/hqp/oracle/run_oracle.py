"""Compares stride-hqp with the cascade of QPs on random hierarchies of one family.

    run_oracle.py --tool stride-hqp --generator stride-hqp-gen --family F --count N --seed S --workdir DIR
    run_oracle.py --tool stride-hqp --input-dir FILES --family NAME --workdir DIR

For every generated file: the cascade (cascade.py) gives per-level ||v_k||^2; stride-hqp --json is run cold,
warm when the file carries guesses, (every --perturbed-every-th file) warm from a perturbed copy of the
cascade's solution and active set, and (every --path-every-th file) as the second cycle of a sequence whose
first cycle has the file's bounds moved (and, every other time, its matrices), started from the first
cycle's optimum as a control loop does (stride-hqp --cycle 1 --after 0: the parametric warm start). Each run must report status Solved, its reported level norms must match
those recomputed here from its x, and those must equal the cascade's lexicographically (first differing
level decides) to --tol (relative to 1 + |value|); where the cascade could not KKT-certify the deciding
level or one above it, stride-hqp's x must instead pass the first-order test on every level
(first_order.py). For the 'unique' family (last level I x = 0) x itself
must match the cascade's to --x-tol. Failing files are copied to DIR/failures/ with a report; exit 1 then.
"""
import argparse
import json
import os
import shlex
import shutil
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cascade  # noqa: E402
import first_order  # noqa: E402
import lexls_dat  # noqa: E402

ACTIVE_TOL = 1e-9

# Runs that disagreed with a cascade not certified down to the deciding level and were accepted because
# stride-hqp's x passes the first-order test on every level (their deciding levels).
FIRST_ORDER_ACCEPTED = []
# Runs lower than a certified cascade on their deciding level whose x passes the first-order test on every
# level (the cascade's certificate holds to its solver's accuracy only).
BETTER_ACCEPTED = []


def run_tool(tool, path, cold, extra=()):
    cmd = shlex.split(tool) + [path, '--json'] + (['--cold'] if cold else []) + list(extra)
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
    except subprocess.TimeoutExpired:
        return None, 'timed out after 30 s'
    if p.returncode not in (0, 3):
        return None, 'exit code %d: %s' % (p.returncode, p.stderr.strip())
    try:
        return json.loads(p.stdout), None
    except json.JSONDecodeError as e:
        return None, 'bad JSON (%s): %r' % (e, p.stdout[:200])


def check(h, result, oracle, tol, x_tol, unique):
    """Returns None when result agrees with the oracle, else a one-line reason."""
    if result['status'] != 'Solved':
        return 'status %s' % result['status']
    x = np.array([np.nan if v is None else v for v in result['x']], dtype=float)
    if x.shape != (h['n'],) or not np.all(np.isfinite(x)):
        return 'x is not a finite vector of size %d' % h['n']
    mine = lexls_dat.level_norms_sq(h, x)
    reported = result['level_norms_sq']
    if len(reported) != len(mine):
        return 'reported %d level norms for %d levels' % (len(reported), len(mine))
    k = cascade.lex_compare(reported, mine, tol)
    if k is not None:
        return 'level %d: reported |v|^2 = %.17g but its x gives %.17g' % (k, reported[k], mine[k])
    k = cascade.lex_compare(mine, oracle['norms'], tol)
    if k is not None:
        worse = 'worse' if mine[k] > oracle['norms'][k] else 'better'
        reason = 'level %d: |v|^2 = %.17g, cascade %.17g (stride-hqp %s)' % (k, mine[k], oracle['norms'][k], worse)
        if all(oracle['certified'][:k + 1]) and worse == 'worse':
            return reason
        # The cascade cannot vouch for this level or one above it (the levels below rest on those), or
        # stride-hqp is lower than a certified cascade (a KKT certificate to cvxopt's accuracy: 1.6e-8 of a
        # level of 4e5 seen): stride-hqp's point is judged by its own first-order certificate on every
        # level instead (first_order.py).
        failing = first_order.first_failing_level(h, x)
        if failing is not None:
            return reason + ', and its x fails the first-order test on level %d' % failing
        (FIRST_ORDER_ACCEPTED if not all(oracle['certified'][:k + 1]) else BETTER_ACCEPTED).append(k)
    if unique:
        err = np.max(np.abs(x - oracle['x'])) if x.size else 0.0
        if err > x_tol * (1.0 + np.max(np.abs(oracle['x']))):
            return 'x differs from the cascade by %.3g (max abs)' % err
    return None


def perturbed_copy(h, oracle, rng, path):
    """Writes h with the cascade's active set (10 % of it flipped) and a perturbed x as guesses."""
    x = oracle['x']
    g = dict(h)
    g['levels'] = []
    for level in h['levels']:
        r = level['A'] @ x
        lb, ub = level['lb'], level['ub']
        status = np.zeros(len(lb), dtype=int)
        status[r >= ub - ACTIVE_TOL * (1 + np.abs(ub))] = 2
        status[r <= lb + ACTIVE_TOL * (1 + np.abs(lb))] = 1
        flip = rng.random(len(lb)) < 0.1
        for i in np.nonzero(flip)[0]:
            choices = [0] + ([1] if lb[i] > -cascade.INFINITE_BOUND else []) + ([2] if ub[i] < cascade.INFINITE_BOUND else [])
            status[i] = rng.choice(choices)
        status[lb == ub] = 3
        lv = dict(level)
        lv['status'] = status
        g['levels'].append(lv)
    guess = x + 0.1 * rng.standard_normal(x.size)
    lexls_dat.write(path, g, sol_guess=guess, comment='warm-start variant: perturbed cascade solution and active set')


def moved_sequence(h, rng, path, move_matrices):
    """Writes a two-cycle file: cycle 0 is h with every finite bound moved (both sides of a row by the same
    amount, so lb <= ub and equalities stay) and, if move_matrices, the nonzeros of its general rows moved by
    1 %; cycle 1 is h. Neither carries guesses: stride-hqp --after 0 carries cycle 0's optimum into cycle 1."""
    before = dict(h)
    before['levels'] = []
    for level in h['levels']:
        lv = dict(level)
        lb, ub = level['lb'], level['ub']
        finite = lambda b: np.abs(b) < cascade.INFINITE_BOUND
        scale = np.where(finite(lb), np.abs(lb), 0.0) + np.where(finite(ub), np.abs(ub), 0.0)
        d = 0.3 * (1.0 + scale) * rng.standard_normal(len(lb))
        lv['lb'] = np.where(finite(lb), lb + d, lb)
        lv['ub'] = np.where(finite(ub), ub + d, ub)
        lv['status'] = np.where(lb == ub, 3, 0)
        if move_matrices and level['kind'] != 'bounds':
            A = level['A']
            lv['A'] = A + 0.01 * np.abs(A) * rng.standard_normal(A.shape)
        before['levels'].append(lv)
    lexls_dat.write_cycles(path, [before, h], comment='path variant: cycle 0 moved, cycle 1 the original')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--tool', required=True)
    ap.add_argument('--generator', help='stride-hqp-gen (with --family, --count, --seed)')
    ap.add_argument('--family', required=True, help="generator family; 'unique' also compares x")
    ap.add_argument('--count', type=int, default=0)
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--input-dir', help='use the .dat files of this folder instead of generating')
    ap.add_argument('--workdir', required=True)
    ap.add_argument('--tol', type=float, default=1e-8)
    ap.add_argument('--x-tol', type=float, default=1e-6)
    ap.add_argument('--perturbed-every', type=int, default=4)
    ap.add_argument('--path-every', type=int, default=2)
    args = ap.parse_args()

    t0 = time.time()
    files_dir = os.path.join(args.workdir, 'files')
    fail_dir = os.path.join(args.workdir, 'failures')
    for d in (files_dir, fail_dir):
        shutil.rmtree(d, ignore_errors=True)
    os.makedirs(fail_dir)
    if args.input_dir:
        shutil.copytree(args.input_dir, files_dir)
    else:
        gen = subprocess.run([args.generator, '--family', args.family, '--count', str(args.count), '--seed',
                              str(args.seed), '--out', files_dir], capture_output=True, text=True)
        if gen.returncode != 0:
            print('generator failed: %s' % gen.stderr)
            return 1
    files = sorted(f for f in os.listdir(files_dir) if f.endswith('.dat'))
    rng = np.random.default_rng(args.seed)
    unique = args.family == 'unique'
    runs = {'cold': 0, 'warm': 0, 'perturbed': 0, 'path': 0}
    failures = []
    oracle_errors = []
    uncertified = 0
    for i, name in enumerate(files):
        path = os.path.join(files_dir, name)
        h = lexls_dat.read(path)
        try:
            oracle = cascade.solve(h)
        except Exception as e:  # the oracle could not judge this file
            oracle_errors.append((name, str(e)))
            continue
        uncertified += not all(oracle['certified'])
        modes = [('cold', path, True)]
        if h['hier_type'] == 210 or h['sol_guess'] is not None:
            modes.append(('warm', path, False))
        if i % args.perturbed_every == 0:
            variant = path[:-4] + '_perturbed.dat'
            perturbed_copy(h, oracle, rng, variant)
            modes.append(('perturbed', variant, False))
        if i % args.path_every == 0:
            variant = path[:-4] + '_path.dat'
            moved_sequence(h, rng, variant, move_matrices=(i // args.path_every) % 2 == 1)
            modes.append(('path', variant, False))
        for mode, file, cold in modes:
            extra = ['--cycle', '1', '--after', '0'] if mode == 'path' else []
            result, error = run_tool(args.tool, file, cold, extra)
            reason = error if error else check(h, result, oracle, args.tol, args.x_tol,
                                               unique or name.startswith('unique_'))
            runs[mode] += 1
            if reason and not all(oracle['certified']):
                reason += ' [cascade not KKT-certified on levels %s]' % [
                    k for k, c in enumerate(oracle['certified']) if not c]
            if reason:
                failures.append((os.path.basename(file), mode, reason, result, oracle))

    for name, mode, reason, result, oracle in failures:
        shutil.copy(os.path.join(files_dir, name), os.path.join(fail_dir, name))
        with open(os.path.join(fail_dir, name[:-4] + '_%s.txt' % mode), 'w') as f:
            mine = None
            if result and result.get('x') is not None and None not in result['x']:
                original = name.replace('_path.dat', '.dat') if mode == 'path' else name
                mine = lexls_dat.level_norms_sq(lexls_dat.read(os.path.join(files_dir, original)),
                                                np.array(result['x'], dtype=float))
            f.write('mode %s: %s\ncascade level norms: %r\nstride-hqp reported: %r\nstride-hqp from x: %r\n'
                    'stride-hqp result: %s\ncascade x: %r\n' % (
                        mode, reason, oracle['norms'], result and result.get('level_norms_sq'), mine,
                        json.dumps(result), list(oracle['x'])))
    for name, err in oracle_errors:
        shutil.copy(os.path.join(files_dir, name), os.path.join(fail_dir, name))

    total = sum(runs.values())
    print('family %s: %d files, %d runs (cold %d, warm %d, perturbed warm %d, path %d) in %.1f s' % (
        args.family, len(files), total, runs['cold'], runs['warm'], runs['perturbed'], runs['path'], time.time() - t0))
    print('agree: %d runs; disagree: %d runs (%d files); cascade failed: %d files; cascade KKT-certified on '
          'every level: %d of %d files; agreeing by the first-order test where the cascade is not certified: '
          '%d runs; lower than a certified cascade and first-order certified: %d runs' % (
              total - len(failures), len(failures), len(set(f[0] for f in failures)), len(oracle_errors),
              len(files) - len(oracle_errors) - uncertified, len(files), len(FIRST_ORDER_ACCEPTED),
              len(BETTER_ACCEPTED)))
    for name, mode, reason, result, oracle in failures[:50]:
        print('  DISAGREE %s [%s]: %s' % (name, mode, reason))
    for name, err in oracle_errors:
        print('  CASCADE FAILED %s: %s' % (name, err))
    if failures or oracle_errors:
        print('failing files and reports: %s' % fail_dir)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
