#!/usr/bin/env python3
"""Benchmark of `musco static-optimization` (issue 5): time per frame on the rajagopal80 study
window (80 muscles, 46 wraps, reserves of 1, 0.81-1.79 s at 1000 Hz: 981 frames) and on OpenSim's
gait10dof18musc reference setup (84 frames). Medians of several runs; the time per frame is
what musco reports (inverse dynamics, path geometry and the per-frame solve) with --threads N
(default: musco's own default). Not a test. OpenSim's Static Optimization needs 9.8 s for the
gait10dof18musc setup on this kind of machine (problem.md §5).

Usage: tools/bench/so_bench.py [--runs N] [--exe build/musco] [--threads N]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

from bench_common import ROOT, add_run_arguments
SO = "data/gait10dof18musc/reference/static_optimization/"
CASES = {
    "rajagopal80-study": ["--model", "models/rajagopal80/subject_walk_armless.osim",
                          "--kinematics", "data/rajagopal80/coordinates.sto",
                          "--external-loads", "data/rajagopal80/grf_walk.xml", "--reserves", "1",
                          "--allow-extra-columns", "--filter", "6", "--t0", "0.81", "--t1", "1.79"],
    "gait10dof18musc-reference": ["--model", SO + "subject01_adjusted_spring.osim",
                                  "--actuators", SO + "gait10dof_Actuators_weak.xml",
                                  "--kinematics", SO + "walk_subject01_Kinematics_q.sto",
                                  "--external-loads", SO + "externalForces.xml",
                                  "--t0", "0.5", "--t1", "1.3", "--step-interval", "10"],
}


def run_once(exe, args, threads):
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [exe, "static-optimization"] + [
            os.path.join(ROOT, a) if ("/" in a and not a.startswith("-")) else a for a in args
        ] + ["--output-prefix", os.path.join(tmp, "so")] + (
            ["--threads", str(threads)] if threads else [])
        p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"musco failed:\n{p.stdout}\n{p.stderr}")
    per_frame = float(re.search(r"([\d.]+) ms per frame", p.stdout).group(1))
    used = int(re.search(r"ms per frame \((\d+) threads\)", p.stdout).group(1))
    total = float(re.search(r"time:\s+([\d.]+) s", p.stdout).group(1))
    frames = int(re.search(r"frames:\s+(\d+)", p.stdout).group(1))
    return per_frame, total, frames, used


def main():
    ap = argparse.ArgumentParser()
    add_run_arguments(ap, runs=5)
    ap.add_argument("--threads", type=int, default=0, help="0: musco's default")
    args = ap.parse_args()
    print(f"machine: {os.cpu_count()} cores; load average "
          f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}; medians of {args.runs} runs")
    for name, case in CASES.items():
        runs = [run_once(args.exe, case, args.threads) for _ in range(args.runs)]
        print(f"{name:<28} {runs[0][2]:5d} frames  {statistics.median(r[0] for r in runs):7.3f} "
              f"ms/frame  {statistics.median(r[1] for r in runs):7.3f} s total  "
              f"({runs[0][3]} threads)")


if __name__ == "__main__":
    main()
