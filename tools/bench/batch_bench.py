#!/usr/bin/env python3
"""Benchmark of `musco batch` (issue 15): every bundled trial (the four inverse examples
examples/*_inverse.toml), a verification of each and a report of each, as one manifest
(examples/bundled_trials_batch.toml) run with `--jobs 2` (two child processes at once).

Runs the batch N times (default 3), each into a fresh results folder (nothing skipped), and
prints the median wall time of the whole batch, trials per minute, the jobs' summed wall time
(what one job at a time would take, roughly) against the batch's, and the memory per job: the
peak resident set of each child process (summary.csv's peak_rss_mb, getrusage of the child),
median over the runs, by job. Not a test: timings depend on the machine and its load, which
this script prints first and last.

Usage: tools/bench/batch_bench.py [--runs N] [--exe build/musco] [--jobs 2]
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile
import time

from bench_common import add_run_arguments, ROOT, print_machine


MANIFEST = os.path.join(ROOT, "examples", "bundled_trials_batch.toml")


def run_once(exe, jobs):
    with tempfile.TemporaryDirectory() as tmp:
        results = os.path.join(tmp, "results")
        start = time.perf_counter()
        p = subprocess.run([exe, "batch", MANIFEST, "--results", results, "--jobs", str(jobs),
                            "--quiet"], capture_output=True, text=True)
        wall = time.perf_counter() - start
        if p.returncode not in (0, 1):
            sys.exit(f"musco batch failed:\n{p.stdout}\n{p.stderr}")
        with open(os.path.join(results, "summary.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
    # A failed verification is a result (its report still runs); a job that did not run is not.
    bad = [r["job"] for r in rows if r["status"] not in ("done", "failed") or
           (r["status"] == "failed" and r["command"] != "verify")]
    if bad:
        sys.exit(f"jobs not run to the end: {bad}\n{p.stdout}")
    trials = [r["job"][: -len("-inverse")] for r in rows if r["command"] == "inverse"]
    return wall, trials, rows


def main():
    ap = argparse.ArgumentParser()
    add_run_arguments(ap, runs=3)
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    print_machine()
    runs = [run_once(args.exe, args.jobs) for _ in range(args.runs)]
    walls = [w for w, _, _ in runs]
    trials = runs[0][1]
    jobs = [r["job"] for r in runs[0][2]]
    per_job = {j: [float(next(r for r in rows if r["job"] == j)[k]) for _, _, rows in runs]
               for j in jobs for k in ("peak_rss_mb",)}
    job_wall = {j: statistics.median(float(next(r for r in rows if r["job"] == j)["wall_time_s"])
                                     for _, _, rows in runs) for j in jobs}
    wall = statistics.median(walls)
    verdicts = ", ".join(f"{r['job']} {r['verify']}" for r in runs[0][2] if r["command"] == "verify")
    print(f"batch of {len(trials)} trials ({', '.join(trials)}): inverse, verify and report of "
          f"each, {len(jobs)} jobs, --jobs {args.jobs}; medians of {args.runs} runs")
    print(f"wall time {wall:.2f} s (runs: {', '.join(f'{w:.2f}' for w in walls)}); "
          f"{60 * len(trials) / wall:.1f} trials per minute")
    print(f"verifications: {verdicts}")
    print(f"sum of the jobs' wall times {sum(job_wall.values()):.2f} s "
          f"({sum(job_wall.values()) / wall:.2f}x the batch's)")
    print(f"{'job':<32}{'wall s':>8}{'peak RSS MB':>13}")
    for j in jobs:
        print(f"{j:<32}{job_wall[j]:8.2f}{statistics.median(per_job[j]):13.1f}")
    rss = [statistics.median(per_job[j]) for j in jobs]
    print(f"memory per job: median {statistics.median(rss):.0f} MB, largest {max(rss):.0f} MB")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
