#!/usr/bin/env python3
"""The Python module's speed, in one run beside the C++ benchmark it is held to.

    python3 scripts/bench-python.py [--grasps 10000] [--repetitions 5] [--cli 20]

Prints medians over the repetitions (per grasp, in microseconds) of:
  - the haptic loop's case, BM_TovExactGradientWarm's workload: exp2_T1 (its TOV, no other
    cost), the grasp moving by
    0.1 mm and 0.01 rad between evaluations, warm seeding, no exact sigma_min: evaluate_many on one
    thread against the C++ benchmark run in the same process tree;
  - random grasps about T1's (3 cm, 0.3 rad; continuation from the seed, sigma_min reported):
    evaluate_many on 1 and 2 threads, N calls of evaluate, and `tovsim eval --json` one process a
    grasp (on --cli grasps).
Builds nothing: run after scripts/build.sh release.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BUILD = ROOT / "build" / "release"
sys.path.insert(0, str(BUILD / "python"))
import numpy as np  # noqa: E402

import tovsim  # noqa: E402


def turned(base, axis, angle, shift):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    return tovsim.perturb_grasp(base, np.r_[shift, angle * axis])


def median_us(fn, n, repetitions):
    times = []
    for _ in range(repetitions):
        t0 = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t0) / n * 1e6)
    return statistics.median(times)


def cpp_benchmark(name, repetitions):
    """The median real time (us) of one tovsim_bench benchmark."""
    with tempfile.NamedTemporaryFile(suffix=".json") as f:
        subprocess.run([str(BUILD / "tests" / "tovsim_bench"), "--benchmark_filter=^%s$" % name,
                        "--benchmark_repetitions=%d" % repetitions, "--benchmark_out=" + f.name,
                        "--benchmark_out_format=json"], capture_output=True, check=True)
        runs = json.load(open(f.name))["benchmarks"]
    return next(b["real_time"] for b in runs if b.get("aggregate_name") == "median")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--grasps", type=int, default=10000)
    p.add_argument("--repetitions", type=int, default=5)
    p.add_argument("--cli", type=int, default=20)
    a = p.parse_args()
    n = a.grasps
    scenario = ROOT / "scenarios" / "exp2_T1.yaml"
    sc = tovsim.load(scenario, overrides={"costs": []})  # the TOV alone (the effort's gradient is 100x it)

    # The haptic loop's case, as BM_TovExactGradientWarm: the grasp alternating by the tick's motion.
    moved = turned(sc.grasp, [0, 0, 1], 1e-2, [1e-4, 0, 0])
    ticks = np.array([sc.grasp if k % 2 == 0 else moved for k in range(n)])
    warm = median_us(lambda: sc.evaluate_many(ticks, threads=1, seeding="warm", min_singular_value=False), n,
                     a.repetitions)
    cpp = cpp_benchmark("BM_TovExactGradientWarm", a.repetitions)

    rng = np.random.default_rng(1)
    grasps = np.array([turned(sc.grasp, rng.normal(size=3), rng.uniform(0, 0.3), rng.uniform(-0.03, 0.03, 3))
                       for _ in range(n)])
    many1 = median_us(lambda: sc.evaluate_many(grasps, threads=1), n, a.repetitions)
    many2 = median_us(lambda: sc.evaluate_many(grasps, threads=2), n, a.repetitions)
    single = median_us(lambda: [sc.evaluate(g) for g in grasps], n, a.repetitions)
    exe = str(BUILD / "tovsim")

    def cli():
        for g in grasps[:a.cli]:
            subprocess.run([exe, "eval", str(scenario), "--grasp", " ".join(repr(float(x)) for x in g), "--json"],
                           capture_output=True, check=True)

    per_process = median_us(cli, a.cli, max(1, a.repetitions // 2))
    feasible = int(sc.evaluate_many(grasps)["feasible"].sum())

    print("bench-python: %d grasps, medians of %d runs, %d cores" % (n, a.repetitions, os.cpu_count()))
    print("  haptic-loop case (warm, no sigma_min): evaluate_many 1 thread %.1f us/grasp; "
          "BM_TovExactGradientWarm %.1f us: %.2fx" % (warm, cpp, warm / cpp))
    print("  random grasps (%d feasible; from the seed, sigma_min):" % feasible)
    print("    evaluate_many 1 thread  %8.1f us/grasp" % many1)
    print("    evaluate_many 2 threads %8.1f us/grasp: %.2fx faster than 1" % (many2, many1 / many2))
    print("    evaluate, %d calls   %8.1f us/grasp: %.2fx evaluate_many's 1 thread" % (n, single, single / many1))
    print("    tovsim eval, a process a grasp %8.0f us/grasp: %.0fx evaluate_many's 1 thread (%d processes)" %
          (per_process, per_process / many1, a.cli))


if __name__ == "__main__":
    main()
