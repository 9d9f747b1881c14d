#!/usr/bin/env python3
"""Benchmark of the Python package (issue 14). Not a test: timings depend on the machine and
its load (the load average is printed alongside).

Two figures:
1. thread-pool speed-up: 4 trials of the rajagopal18 preset (examples/rajagopal18_inverse.toml)
   run one after another, then from a ThreadPoolExecutor of --workers threads (default: the
   cores); speed-up = serial wall time / pool wall time (near the worker count if the GIL is
   released and the solves scale), and the same from a ProcessPoolExecutor.
2. calling overhead: the wall time of `musco.inverse(**preset)` (model and data loading
   included, the interpreter already running and musco imported) against the wall time of the
   command `musco inverse examples/rajagopal18_inverse.toml --output ... --quiet` (process
   start included); medians of --runs interleaved runs.

Usage: PYTHONPATH=build/python /usr/bin/python3 tools/bench/python_bench.py [--runs N]
         [--exe build/musco] [--workers W]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

from bench_common import ROOT, add_run_arguments
sys.path.insert(0, os.path.join(ROOT, "build", "python"))
import musco  # noqa: E402

PRESET = os.path.join(ROOT, "examples", "rajagopal18_inverse.toml")


def solve_python():
    start = time.perf_counter()
    solution = musco.inverse(**musco.read_setup(PRESET))
    assert solution.success
    return time.perf_counter() - start


def solve_in_process(_):
    solution = musco.inverse(**musco.read_setup(PRESET))
    assert solution.success
    return solution


def solve_cli(exe):
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        subprocess.run([exe, "inverse", PRESET, "--output", os.path.join(tmp, "sol.sto"),
                        "--quiet"], check=True, capture_output=True)
        return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_run_arguments(parser, runs=5)
    parser.add_argument("--workers", type=int, default=os.cpu_count())
    args = parser.parse_args()
    print(f"cores {os.cpu_count()}, load average before {os.getloadavg()[0]:.2f}")

    solve_python()  # warm-up: first-touch of the solver heap, file cache
    serial, pooled, serial_cpu, pooled_cpu = [], [], [], []
    for _ in range(args.runs):
        start, cpu = time.perf_counter(), time.process_time()
        for _ in range(4):
            solve_python()
        serial.append(time.perf_counter() - start)
        serial_cpu.append((time.process_time() - cpu) / serial[-1])
        start, cpu = time.perf_counter(), time.process_time()
        with ThreadPoolExecutor(max_workers=args.workers) as pool:
            list(pool.map(lambda _: solve_python(), range(4)))
        pooled.append(time.perf_counter() - start)
        pooled_cpu.append((time.process_time() - cpu) / pooled[-1])
    s, p = statistics.median(serial), statistics.median(pooled)
    print(f"4 trials: serial {s:.3f} s, thread pool of {args.workers} {p:.3f} s: "
          f"speed-up {s / p:.2f}x (medians of {args.runs}); cores busy on average (process CPU "
          f"time / wall time): serial {statistics.median(serial_cpu):.2f}, pool "
          f"{statistics.median(pooled_cpu):.2f}")
    processes = []
    with ProcessPoolExecutor(max_workers=args.workers) as pool:
        list(pool.map(solve_in_process, range(args.workers)))  # start and warm the workers
        for _ in range(args.runs):
            start = time.perf_counter()
            list(pool.map(solve_in_process, range(4)))
            processes.append(time.perf_counter() - start)
    r = statistics.median(processes)
    print(f"4 trials: process pool of {args.workers} {r:.3f} s: speed-up {s / r:.2f}x "
          f"(solutions returned pickled)")

    py, cli = [], []
    for _ in range(args.runs):
        cli.append(solve_cli(args.exe))
        py.append(solve_python())
    c, q = statistics.median(cli), statistics.median(py)
    print(f"rajagopal18 preset: CLI {c:.3f} s, musco.inverse {q:.3f} s: "
          f"overhead {100 * (q / c - 1):+.1f} % (medians of {args.runs}, interleaved)")
    print(f"load average after {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
