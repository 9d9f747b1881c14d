#!/usr/bin/env python3
"""Benchmark of `musco track` (issue 13) on the bundled cases.

Cases: the torque-driven testMocoTrack setup (examples/gait10dof_torque_track.toml) and the
18-muscle half gait cycle (examples/gait10dof18musc_track.toml), each in explicit and implicit
dynamics with the exact-analytic and limited-memory Hessians. For each, runs N times (default
5), interleaved so the machine's load drifts through all variants alike, and prints medians of
the wall time end to end, Ipopt's iterations, the solve time and the time per iteration, and the
objective (so a variant that stops elsewhere shows). Not a test: timings depend on the machine
and its load, which the script reports alongside.

Usage: tools/bench/track_bench.py [--runs N] [--exe build/musco] [--only TEXT]
"""
import argparse
import os
import statistics
import tempfile

from bench_common import add_run_arguments, ROOT, print_machine, run_musco_once
CASES = {"torque-driven": "examples/gait10dof_torque_track.toml",
         "gait10dof18musc": "examples/gait10dof18musc_track.toml"}
VARIANTS = [(dyn, hess) for dyn in ("explicit", "implicit")
            for hess in ("exact-analytic", "limited-memory")]


def run_once(exe, setup, dynamics, hessian, tmp):
    return run_musco_once(exe, ["track", setup, "--dynamics", dynamics, "--hessian", hessian,
                                "--output", os.path.join(tmp, "sol.sto"), "--quiet"], setup)


def main():
    ap = argparse.ArgumentParser()
    add_run_arguments(ap, runs=5)
    ap.add_argument("--only", default="")
    args = ap.parse_args()
    print_machine()
    print(f"medians of {args.runs} runs; times in seconds")
    print(f"{'case':<18}{'dynamics':<10}{'hessian':<16}{'wall':>7}{'solve':>7}{'iter':>6}"
          f"{'ms/it':>9}  objective")
    rows = [(name, path, dyn, hess) for name, path in CASES.items() for dyn, hess in VARIANTS
            if any(args.only in x for x in (name, dyn, hess))]
    with tempfile.TemporaryDirectory() as tmp:
        runs = {r: [] for r in rows}
        for _ in range(args.runs):
            for r in rows:
                runs[r].append(run_once(args.exe, os.path.join(ROOT, r[1]), r[2], r[3], tmp))
        for (name, _, dyn, hess), rs in runs.items():
            med = {k: statistics.median(x[k] for x in rs)
                   for k in ("wall", "solve", "iterations", "per_iteration_ms")}
            print(f"{name:<18}{dyn:<10}{hess:<16}{med['wall']:7.3f}{med['solve']:7.3f}"
                  f"{med['iterations']:6.0f}{med['per_iteration_ms']:9.2f}  "
                  f"{rs[0]['objective']:.10g} ({rs[0]['status']})")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
