"""The LexLS snapshot test_01.dat: stride-hqp (cold and warm) and the cascade reach the level norms of #Solution.

    check_lexls_snapshot.py --tool stride-hqp --default PATH [--tol 1e-6]

The file is $STRIDE_LEXLS_DATA (the file itself or a directory holding test_01.dat) or else --default.
Exits 77 (skipped) when it is absent, 1 on disagreement.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cascade  # noqa: E402
import lexls_dat  # noqa: E402
from run_oracle import run_tool  # noqa: E402

SKIP = 77


def locate(default):
    env = os.environ.get('STRIDE_LEXLS_DATA')
    if env:
        path = os.path.join(env, 'test_01.dat') if os.path.isdir(env) else env
        return path if os.path.isfile(path) else None
    return default if os.path.isfile(default) else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--tool', required=True)
    ap.add_argument('--default', required=True)
    ap.add_argument('--tol', type=float, default=1e-6)
    args = ap.parse_args()
    path = locate(args.default)
    if path is None:
        print('SKIPPED: test_01.dat not found (looked at $STRIDE_LEXLS_DATA=%r, then %s)' %
              (os.environ.get('STRIDE_LEXLS_DATA'), args.default))
        return SKIP
    h = lexls_dat.read(path)
    reference = lexls_dat.level_norms_sq(h, h['solution'])
    print('%s: #Solution level norms %s' % (path, reference))
    bad = 0
    for mode, cold in (('cold', True), ('warm', False)):
        result, error = run_tool(args.tool, path, cold)
        if error:
            print('stride-hqp %s: %s' % (mode, error))
            bad += 1
            continue
        x = np.array(result['x'], dtype=float)
        mine = lexls_dat.level_norms_sq(h, x)
        k = cascade.lex_compare(mine, reference, args.tol)
        k_rep = cascade.lex_compare(result['level_norms_sq'], mine, 1e-8)
        ok = result['status'] == 'Solved' and k is None and k_rep is None
        print('stride-hqp %s: %s, %d iterations, %.0f us, norms %s: %s' % (
            mode, result['status'], result['iterations'], result['time_us'], mine, 'ok' if ok else 'DISAGREE'))
        if k_rep is not None:
            print('  reported norms %s differ from those of its x' % result['level_norms_sq'])
        bad += not ok
    oracle = cascade.solve(h)
    k = cascade.lex_compare(oracle['norms'], reference, args.tol)
    print('cascade: norms %s (KKT-certified levels %s): %s' % (oracle['norms'], oracle['certified'],
                                                          'ok' if k is None else 'DISAGREE at level %d' % k))
    bad += k is not None
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main())
