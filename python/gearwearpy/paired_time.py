#!/usr/bin/env python3
"""Paired whole-process timing of two commands (a benchmark helper, not a test).

Runs command A and the baseline B in turn, A B A B ..., after one unrecorded warm-up run of each,
and prints for each the minimum, median and maximum of its CPU seconds (user + system, from GNU
time), wall seconds and peak resident memory,
then the same statistics of the ratio A/B taken pair by pair. Pairing keeps the ratio meaningful
when the machine's speed drifts; quote the median ratio. The commands' output is discarded.

Usage: .venv/bin/python -m gearwearpy.paired_time [-n 5] --vs 'B ARGS' -- A ARGS
"""

import argparse
import shlex
import statistics
import subprocess
import sys
import tempfile


def run_once(cmd):
    """(cpu s, wall s, peak MiB) of one run of `cmd` (a list of words), measured by GNU time
    (/usr/bin/time, Debian package `time`): a small parent, so the peak is the command's own."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as f:
        timed = ["/usr/bin/time", "-f", "%U %S %e %M", "-o", f.name, "--"] + cmd
        code = subprocess.call(timed, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
        if code != 0:
            raise SystemExit(f"paired_time: {shlex.join(cmd)} exited with {code}")
        user, system, wall, peak_kib = f.read().split()[-4:]
    return float(user) + float(system), float(wall), float(peak_kib) / 1024.0


def stats(values):
    return min(values), statistics.median(values), max(values)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-n", "--runs", type=int, default=5, help="pairs (default 5)")
    ap.add_argument("--vs", required=True, help="the baseline command B, one string")
    ap.add_argument("command", nargs=argparse.REMAINDER, help="-- command A and its arguments")
    a = ap.parse_args(argv)
    cmd_a = a.command[1:] if a.command[:1] == ["--"] else a.command
    if not cmd_a or a.runs < 1:
        ap.error("give -n ≥ 1 and a command after --")
    cmd_b = shlex.split(a.vs)
    run_once(cmd_a)
    run_once(cmd_b)
    ra, rb = [], []
    for _ in range(a.runs):
        ra.append(run_once(cmd_a))
        rb.append(run_once(cmd_b))
    print(f"{'':12s} {'min':>10s} {'median':>10s} {'max':>10s}")
    for name, rows in (("A", ra), ("B", rb)):
        for i, label in enumerate(("cpu s", "wall s", "peak MiB")):
            lo, med, hi = stats([r[i] for r in rows])
            print(f"{name} {label:10s} {lo:10.3f} {med:10.3f} {hi:10.3f}")
    for i, label in enumerate(("cpu", "wall")):
        lo, med, hi = stats([x[i] / y[i] if y[i] > 0 else float("nan") for x, y in zip(ra, rb)])
        print(f"A/B {label:8s} {lo:10.4f} {med:10.4f} {hi:10.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
