"""Solves every cycle of a controller problem dump (stride-sim --dump-problems) offline and checks it.

    check_dump.py --tool build/bin/stride-hqp --dump out/run/problems.lexls --workdir DIR
                  [--cascade-every K] [--keep N --keep-dir DIR2] [--jobs J]

Each cycle is written to DIR/cycle_<index>.dat and solved by stride-hqp cold and warm (from the guesses the
controller handed the solver). A cycle passes when both runs end Solved with no held wrong-sign row
(held_wrong_sign = 0), their reported level norms match those recomputed from their x, and the two runs agree
lexicographically; every K-th cycle (and every cycle where the two runs disagree) is also compared with the
cascade of QPs (cascade.py), as run_oracle.py does. Prints the largest iteration counts, cold and warm, and
the cycles that reached them; --keep N copies the N cycles with the most cold iterations to --keep-dir (the
compact regression set, tests/hqp/oracle/regressions). Exit 1 when a cycle fails.
"""
import argparse
import json
import multiprocessing
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cascade  # noqa: E402
import lexls_dat  # noqa: E402
from run_oracle import check, run_tool  # noqa: E402

TOL = 1e-8


def split_dump(path, workdir):
    """Writes each '# stride cycle K ...' section to workdir/cycle_K.dat; returns [(K, file)]."""
    files, out = [], None
    with open(path) as f:
        for line in f:
            if line.startswith('# stride cycle '):
                if out:
                    out.close()
                index = int(line.split()[3])
                name = os.path.join(workdir, 'cycle_%06d.dat' % index)
                out = open(name, 'w')
                files.append((index, name))
            if out:
                out.write(line)
    if out:
        out.close()
    return files


def solve_cycle(args):
    index, path, tool, with_cascade = args
    h = lexls_dat.read(path)
    runs, problems = {}, []
    for mode in ('cold', 'warm'):
        result, err = run_tool(tool, path, mode == 'cold')
        if err:
            problems.append('%s: %s' % (mode, err))
            continue
        runs[mode] = result
        if result.get('held_wrong_sign', 0):
            problems.append('%s: %d held rows with a wrong-sign multiplier' % (mode, result['held_wrong_sign']))
    disagree = len(runs) == 2 and cascade.lex_compare(runs['cold']['level_norms_sq'], runs['warm']['level_norms_sq'],
                                                      TOL) is not None
    if with_cascade or disagree or problems:
        oracle = cascade.solve(h)
        for mode, result in runs.items():
            why = check(h, result, oracle, TOL, 0.0, False)
            if why:
                problems.append('%s: %s' % (mode, why))
    else:
        for mode, result in runs.items():
            if result['status'] != 'Solved':
                problems.append('%s: status %s (%s)' % (mode, result['status'], result.get('reason', '')))
    iters = {m: r['iterations'] for m, r in runs.items()}
    return index, path, iters, problems, with_cascade or disagree


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--tool', required=True)
    ap.add_argument('--dump', required=True)
    ap.add_argument('--workdir', required=True)
    ap.add_argument('--cascade-every', type=int, default=10)
    ap.add_argument('--keep', type=int, default=0)
    ap.add_argument('--keep-dir')
    ap.add_argument('--jobs', type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    os.makedirs(a.workdir, exist_ok=True)
    files = split_dump(a.dump, a.workdir)
    if not files:
        print('check_dump: no "# stride cycle" section in %s' % a.dump)
        return 1
    tasks = [(k, p, a.tool, a.cascade_every > 0 and i % a.cascade_every == 0) for i, (k, p) in enumerate(files)]
    failures, results, compared = [], [], 0
    with multiprocessing.Pool(a.jobs) as pool:
        for done, (index, path, iters, problems, oracle) in enumerate(pool.imap_unordered(solve_cycle, tasks), 1):
            results.append((index, path, iters))
            compared += oracle
            if problems:
                failures.append((index, problems))
                print('cycle %d: %s' % (index, '; '.join(problems)), flush=True)
            if done % 500 == 0:
                print('check_dump: %d / %d cycles' % (done, len(tasks)), flush=True)
    for mode in ('cold', 'warm'):
        ranked = sorted((r for r in results if mode in r[2]), key=lambda r: -r[2][mode])
        if ranked:
            print('%s: largest iterations %d (cycles %s)' % (
                mode, ranked[0][2][mode], ', '.join(str(r[0]) for r in ranked[:5])))
    if a.keep and a.keep_dir:
        os.makedirs(a.keep_dir, exist_ok=True)
        for index, path, _ in sorted(results, key=lambda r: -r[2].get('cold', 0))[:a.keep]:
            shutil.copy(path, a.keep_dir)
    print(json.dumps({'dump': a.dump, 'cycles': len(results), 'compared_with_cascade': compared,
                      'failed': len(failures),
                      'max_iterations_cold': max((r[2].get('cold', 0) for r in results), default=0),
                      'max_iterations_warm': max((r[2].get('warm', 0) for r in results), default=0)}))
    print('%d passed, %d failed' % (len(results) - len(failures), len(failures)))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
