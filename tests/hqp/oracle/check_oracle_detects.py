"""The oracle driver must reject a solver that is slightly wrong: run it with perturbing_tool.py (x moved by
1e-4) and require that most runs are reported as disagreeing.

    check_oracle_detects.py --python PY --tool stride-hqp --generator stride-hqp-gen --workdir DIR
"""
import argparse
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser()
for a in ('--python', '--tool', '--generator', '--workdir'):
    ap.add_argument(a, required=True)
args = ap.parse_args()
mock = '%s -B %s %s' % (args.python, os.path.join(here, 'perturbing_tool.py'), args.tool)
p = subprocess.run([args.python, '-B', os.path.join(here, 'run_oracle.py'), '--tool', mock, '--generator',
                    args.generator, '--family', 'inequality', '--count', '12', '--seed', '77', '--workdir',
                    args.workdir], capture_output=True, text=True)
print(p.stdout)
m = re.search(r'agree: (\d+) runs; disagree: (\d+) runs', p.stdout)
if p.returncode != 1 or not m:
    print('expected the driver to fail with a summary line (exit code %d): %s' % (p.returncode, p.stderr))
    sys.exit(1)
agree, disagree = int(m.group(1)), int(m.group(2))
print('perturbed solver: %d of %d runs caught' % (disagree, agree + disagree))
sys.exit(0 if disagree >= 0.9 * (agree + disagree) else 1)
