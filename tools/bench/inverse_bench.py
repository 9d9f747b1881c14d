#!/usr/bin/env python3
"""Benchmark of `musco inverse` on the reference cases (issue 4) and Moco's exampleMocoInverse
with function-based and geometry paths (issue 18).

Runs each case N times (default 5) and prints medians of the wall time of every phase (load,
precompute, solve, write; as musco reports them), the end-to-end wall time and peak resident
memory (from /usr/bin/time), Ipopt iterations and time per iteration, and the ratio to OpenSim
Moco's wall time on this kind of machine (../shared/docs/problem.md §5). Not a test: timings
depend on the machine and its load, which this script reports alongside.

Usage: tools/bench/inverse_bench.py [--runs N] [--exe build/musco] [--case NAME ...]
                                    [--option=--objective-scaling=1 ...]
(--option adds a musco option to every case: a before/after comparison in one batch.)
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

from bench_common import ROOT, add_run_arguments, print_machine
CASES = {
    # name: (setup file, extra options, Moco wall time in s or None)
    "rajagopal18-preset": ("examples/rajagopal18_inverse.toml", [], 18.7),
    "rajagopal80-study": ("examples/rajagopal80_inverse.toml", [], 225.9),
    "gait10dof18musc-cycle": ("examples/gait10dof18musc_inverse.toml", [], None),
    # Moco 4.5's exampleMocoInverse (data/README.md: Moco 4.5.1 on this machine kind).
    "rajagopal80-moco-fbp": ("examples/rajagopal80_fbp_inverse.toml", [], 35.8),
    "rajagopal80-moco-geometry": ("examples/rajagopal80_fbp_inverse.toml",
                                  ["--function-based-paths", ""], 120.0),
}


def run_once(exe, setup, extra):
    with tempfile.TemporaryDirectory() as tmp:
        cmd = ["/usr/bin/time", "-v", exe, "inverse", os.path.join(ROOT, setup),
               "--output", os.path.join(tmp, "sol.sto"), "--quiet"] + extra
        p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"musco failed on {setup}:\n{p.stdout}\n{p.stderr}")
    out, err = p.stdout, p.stderr
    phases = re.search(r"time: load ([\d.]+) s, precompute ([\d.]+) s, solve ([\d.]+) s "
                       r"\(([\d.]+) ms/iteration\), write ([\d.]+) s", out)
    iterations = int(re.search(r"ipopt: \S+ \(\w+\), (\d+) iterations", out).group(1))
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)",
                     err)
    seconds = (int(wall.group(1) or 0) * 3600 + int(wall.group(2)) * 60 + float(wall.group(3)))
    rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", err).group(1))
    load, pre, solve, per_iter, write = (float(x) for x in phases.groups())
    return dict(load=load, precompute=pre, solve=solve, per_iteration_ms=per_iter, write=write,
                wall=seconds, iterations=iterations, rss_mb=rss_kb / 1024)


def main():
    ap = argparse.ArgumentParser()
    add_run_arguments(ap, runs=5)
    ap.add_argument("--case", action="append", choices=sorted(CASES))
    ap.add_argument("--option", action="append", default=[],
                    help="extra musco option for every case, e.g. --option=--objective-scaling=1")
    args = ap.parse_args()
    print_machine()
    print(f"medians of {args.runs} runs; times in seconds, memory in MB; extra options "
          f"{' '.join(args.option) or 'none'}")
    header = (f"{'case':<24}{'wall':>7}{'load':>7}{'pre':>7}{'solve':>7}{'write':>7}"
              f"{'iter':>6}{'ms/it':>8}{'MB':>7}{'vs Moco':>9}")
    print(header)
    for name in args.case or list(CASES):
        setup, extra, moco = CASES[name]
        runs = [run_once(args.exe, setup, extra + args.option) for _ in range(args.runs)]
        med = {k: statistics.median(r[k] for r in runs) for k in runs[0]}
        ratio = f"{moco / med['wall']:.0f}x" if moco else "-"
        print(f"{name:<24}{med['wall']:7.3f}{med['load']:7.3f}{med['precompute']:7.3f}"
              f"{med['solve']:7.3f}{med['write']:7.3f}{med['iterations']:6.0f}"
              f"{med['per_iteration_ms']:8.1f}{med['rss_mb']:7.0f}{ratio:>9}")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
