#!/usr/bin/env python3
"""Where a `musco inverse` solve spends its time inside MUMPS (issue 19: the measured floor of
each phase). Compiles tools/bench/mumps_phase_timer.c, preloads it into musco, and prints per
case the medians over N runs of: the end-to-end wall time, Ipopt's iterations, the analysis
(MUMPS job 1: SCOTCH's ordering and the symbolic factorization, once per solve), the number of
numerical factorizations (one per iteration plus one per inertia correction), the median time of
one, their total, the back-solves, and what MUMPS reports of the last factorization (flops, factor
entries, largest front, delayed pivots). "other" is the rest of the wall time: loading, the
precompute, musco's functions and derivatives, Ipopt itself, writing.

Usage: tools/bench/mumps_phases.py [--runs N] [--exe build/musco] [--case NAME ...]
                                   [--variant LABEL=--option=value,--option=value ...]
Each variant (default: one, musco's defaults) runs every case, interleaved run by run, so a
before/after comparison comes from one batch. Not a test: timings depend on the load, which the
script prints.
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

from bench_common import add_run_arguments, ROOT, print_machine
from inverse_bench import CASES


def build_timer(folder):
    source = os.path.join(ROOT, "tools", "bench", "mumps_phase_timer.c")
    library = os.path.join(folder, "mumps_phase_timer.so")
    subprocess.run(["cc", "-O2", "-shared", "-fPIC", "-I/usr/include/mumps_seq", "-o", library,
                    source, "-ldl"], check=True)
    return library


def run_once(exe, library, folder, setup, extra):
    times = os.path.join(folder, "times.txt")
    env = dict(os.environ, LD_PRELOAD=library, MUSCO_MUMPS_TIMES=times)
    arguments = [exe, "inverse", os.path.join(ROOT, setup), "--output",
                 os.path.join(folder, "sol.sto"), "--quiet"] + extra
    start = time.perf_counter()
    p = subprocess.run(arguments, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - start
    if p.returncode not in (0, 1):
        sys.exit(f"musco failed:\n{p.stdout}\n{p.stderr}")
    iterations = int(p.stdout.split(" iterations, objective")[0].rsplit(" ", 1)[1])
    phases = {}
    for line in open(times):
        name, calls, total, median, front, flops, entries, delayed = line.split()
        phases[name] = dict(calls=int(calls), total=float(total), median=float(median),
                            front=int(front), flops=float(flops), entries=int(entries),
                            delayed=int(delayed))
    mumps = sum(phase["total"] for phase in phases.values())
    return dict(wall=wall, iterations=iterations, analysis=phases["analysis"]["total"],
                factorizations=phases["factorization"]["calls"],
                factorization=phases["factorization"]["median"],
                factorizations_total=phases["factorization"]["total"],
                solves=phases["solve"]["calls"], solves_total=phases["solve"]["total"],
                other=wall - mumps, flops=phases["factorization"]["flops"],
                entries=phases["factorization"]["entries"], front=phases["factorization"]["front"],
                delayed=phases["factorization"]["delayed"])


def main():
    ap = argparse.ArgumentParser()
    add_run_arguments(ap, runs=5)
    ap.add_argument("--case", action="append", choices=sorted(CASES))
    ap.add_argument("--variant", action="append", default=[],
                    help="LABEL=--opt=value,--opt=value: extra musco options of one variant")
    args = ap.parse_args()
    variants = [("default", [])]
    for v in args.variant:
        label, _, options = v.partition("=")
        variants.append((label, [o for o in options.split(",") if o]))
    print_machine()
    print(f"medians of {args.runs} runs; seconds; MUMPS figures of the last factorization")
    print(f"{'case':<26}{'variant':<14}{'wall':>7}{'iter':>5}{'anal':>7}{'LDLT':>5}{'each':>7}"
          f"{'all':>7}{'solves':>7}{'all':>7}{'other':>7}{'Mflop':>7}{'entries':>9}{'front':>6}"
          f"{'delay':>6}")
    with tempfile.TemporaryDirectory() as folder:
        library = build_timer(folder)
        for name in args.case or ["rajagopal80-study"]:
            setup, extra, _ = CASES[name]
            runs = {label: [] for label, _ in variants}
            for _ in range(args.runs):
                for label, options in variants:
                    runs[label].append(run_once(args.exe, library, folder, setup, extra + options))
            for label, _ in variants:
                med = {k: statistics.median(r[k] for r in runs[label]) for k in runs[label][0]}
                print(f"{name:<26}{label:<14}{med['wall']:7.3f}{med['iterations']:5.0f}"
                      f"{med['analysis']:7.3f}{med['factorizations']:5.0f}"
                      f"{med['factorization']:7.4f}{med['factorizations_total']:7.3f}"
                      f"{med['solves']:7.0f}{med['solves_total']:7.3f}{med['other']:7.3f}"
                      f"{med['flops'] / 1e6:7.0f}{med['entries']:9.0f}{med['front']:6.0f}"
                      f"{med['delayed']:6.0f}")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
