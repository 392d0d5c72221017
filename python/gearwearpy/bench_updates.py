#!/usr/bin/env python3
"""Surface updates through fmpy (a benchmark, not a test): the wall time of every doStep of the
rig FMU at 1000 rpm, 3200 N m, 1 ms communication steps, wear on at a given wear acceleration,
with the surface-update lag, threads and wear sampling parameters set, and the same fmpy loop over a
trivial FMU (fmpy's per-step floor) in the same run: both loops run the same Python code, in
alternating blocks of 50 steps, so that the host's load drifts alike through both.

Prints per run: doSteps, surface updates, wall time, us per step (mean), doStep min / median /
p99 / max, the worst doStep that contains a surface update, and the ratio to the trivial FMU.

Usage: .venv/bin/python -m gearwearpy.bench_updates [--fmu F] [--steps 2000] [--acceleration 1e5]
       [--lag 0 ...] [--threads 1] [--sample-interval 1] [--repeat 1]      (after scripts/build_fmu.sh)
"""

import argparse
import math
import os
import statistics
import subprocess
import tempfile
import time

from .bench_fmu import trivial_fmu
from .paths import FMU, TARGET


def _instance(fmu_path, name, setup):
    from fmpy import extract, read_model_description
    from fmpy.fmi3 import FMU3Slave

    d = extract(fmu_path)
    md = read_model_description(d)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output" and not v.dimensions]
    f = FMU3Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    f.instantiate()
    setup(f, vr)
    f.enterInitializationMode()
    f.exitInitializationMode()
    return f, outs, vr


class _Loop:
    """One FMU's fmpy loop: per step a timed doStep, one get of all scalar outputs and one get of
    the first (the gear FMU's surface_updates). The gear and the trivial FMU run this same code."""

    def __init__(self, f, outs, watched, step):
        self.f, self.outs, self.step = f, outs, step
        self.watched = [watched]
        self.k, self.wall, self.times, self.upd = 0, 0.0, [], []
        self.before = f.getFloat64(self.watched)[0]

    def block(self, n):
        f, outs, watched, step = self.f, self.outs, self.watched, self.step
        times, upd, before = self.times, self.upd, self.before
        k = self.k
        t_all = time.perf_counter()
        for k in range(self.k, self.k + n):
            t0 = time.perf_counter()
            f.doStep(k * step, step)
            times.append(time.perf_counter() - t0)
            f.getFloat64(outs)
            now = f.getFloat64(watched)[0]
            upd.append(now != before)
            before = now
        self.wall += time.perf_counter() - t_all
        self.k, self.before = self.k + n, before

    def close(self):
        self.f.terminate()
        self.f.freeInstance()


def run(fmu_path, trivial_path, steps, step, accel, lag, threads, sample_interval=1, block=50):
    """The gear FMU and the trivial FMU stepped in alternating blocks of `block` steps (the host's
    load drifts alike through both); returns the gear's doStep times, update flags, loop wall
    time and update count, and the trivial loop's wall time."""

    def gear_setup(f, vr):
        f.setFloat64([vr["input_speed"], vr["wear.acceleration"]], [1000.0 * math.pi / 30.0, accel])
        f.setInt32([vr["wear.enabled"]], [1])
        if "wear.update_lag" in vr:
            f.setInt32([vr["wear.update_lag"], vr["threads"]], [lag, threads])
        elif lag:
            raise SystemExit(f"{fmu_path} has no wear.update_lag parameter")
        if "wear.sample_interval" in vr:
            f.setInt32([vr["wear.sample_interval"]], [sample_interval])
        elif sample_interval != 1:
            raise SystemExit(f"{fmu_path} has no wear.sample_interval parameter")

    f, outs, vr = _instance(fmu_path, "bench-updates", gear_setup)
    gear = _Loop(f, outs, vr["surface_updates"], step)
    f, outs, _ = _instance(trivial_path, "trivial", lambda f, vr: None)
    triv = _Loop(f, outs, outs[0], step)
    done = 0
    while done < steps:
        n = min(block, steps - done)
        gear.block(n)
        triv.block(n)
        done += n
    gear.close()
    triv.close()
    return gear.times, gear.upd, gear.wall, gear.before, triv.wall


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fmu", default=FMU)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--step", type=float, default=1e-3)
    ap.add_argument("--acceleration", type=float, default=1e5)
    ap.add_argument("--lag", type=int, nargs="+", default=[0])
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--sample-interval", type=int, default=1,
                    help="wear.sample_interval: every m-th mesh cycle booked with weight m")
    ap.add_argument("--repeat", type=int, default=1)
    a = ap.parse_args()
    lib = os.path.join(TARGET, "release", "libgearwear.so")
    names = [ln.split()[-1] for ln in subprocess.run(["nm", "-D", "--defined-only", lib], check=True,
                                                     capture_output=True, text=True).stdout.splitlines()
             if ln.split()[-1].startswith("fmi3")]
    print(f"{os.path.relpath(a.fmu)}: 1000 rpm, 3200 N m, {a.step * 1e3:g} ms steps, {a.steps} steps, "
          f"wear acceleration {a.acceleration:g}, threads {a.threads}, wear.sample_interval {a.sample_interval}")
    print(f"{'lag':>5s} {'updates':>7s} {'wall s':>7s} {'us/step':>8s} {'min ms':>7s} {'med ms':>7s} "
          f"{'p99 ms':>7s} {'max ms':>7s} {'max upd ms':>10s} {'x trivial':>9s}")
    with tempfile.TemporaryDirectory() as tmp:
        triv = trivial_fmu(tmp, names, 18)
        for _ in range(a.repeat):
            for lag in a.lag:
                times, upd, wall, n, tw = run(a.fmu, triv, a.steps, a.step, a.acceleration, lag, a.threads,
                                              a.sample_interval)
                ms = sorted(1e3 * x for x in times)
                up = [1e3 * x for x, u in zip(times, upd) if u]
                print(f"{lag:5d} {n:7.0f} {wall:7.3f} {1e6 * wall / a.steps:8.1f} {ms[0]:7.3f} "
                      f"{statistics.median(ms):7.3f} {ms[int(0.99 * (len(ms) - 1))]:7.3f} {ms[-1]:7.2f} "
                      f"{max(up) if up else float('nan'):10.2f} {wall / tw:9.2f}")


if __name__ == "__main__":
    main()
