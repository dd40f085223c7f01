#!/usr/bin/python3
"""A stand-in for stride-jstar's batch form in the sweep's tests: J* = 25 + phase_index N·s per cell."""
import csv
import sys


def main(argv):
    args = {argv[i]: argv[i + 1] for i in range(2, len(argv) - 1) if argv[i].startswith("--")}
    with open(args["--cells"], newline="") as f:
        rows = list(csv.DictReader(f))
    with open(args["--out"], "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]) + ["jstar_Ns"], lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow(dict(r, jstar_Ns=25 + int(r["phase_index"])))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
