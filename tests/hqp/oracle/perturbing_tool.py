"""A deliberately wrong stride-hqp for checking that the oracle driver catches errors.

    perturbing_tool.py STRIDE_HQP FILE.dat --json [--cold]

Runs the real tool, then moves x by 1e-4 along every coordinate and reports the level norms of the moved x,
so its output is self-consistent but no longer optimal.
"""
import json
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lexls_dat  # noqa: E402

tool, args = sys.argv[1], sys.argv[2:]
p = subprocess.run([tool] + args, capture_output=True, text=True)
result = json.loads(p.stdout)
h = lexls_dat.read(args[0])
x = np.array(result['x'], dtype=float) + 1e-4
result['x'] = list(x)
result['level_norms_sq'] = lexls_dat.level_norms_sq(h, x)
print(json.dumps(result))
sys.exit(p.returncode)
