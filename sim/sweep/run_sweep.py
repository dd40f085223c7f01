#!/usr/bin/python3
"""Entry point of `./stride sweep` (docs/sweeps.md); run with Debian's /usr/bin/python3."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from stride_sweep.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
