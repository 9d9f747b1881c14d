#!/usr/bin/env python3
"""Function-based paths against GeometryPaths (issue 18; docs/fit-paths.md): what the polynomial
surrogates save where musco evaluates paths.

  inverse   Moco 4.5's exampleMocoInverse (examples/rajagopal80_fbp_inverse.toml): the
            precompute (every path evaluated once per grid point) and the solve, with Moco's
            FunctionBasedPathSet and with the model's GeometryPaths.
  track     full dynamics, where the paths are evaluated at every iteration:
            - rajagopal80_fbp on 0.48–0.58 s (5 intervals; the inverse example's muscles and
              reserves), at most --track-iterations Ipopt iterations (the time per iteration is
              the measure; a converged solve of the 80-muscle model takes minutes);
            - gait10dof18musc's half cycle start (examples/gait10dof18musc_track.toml, 0.62–0.82
              s) with paths fitted by `musco fit-paths` around 0.62–1.24 s at bench time.

Runs every case --runs times (default 3), interleaved, and prints medians of the wall and CPU
(user + system) time, musco's precompute and solve times and time per iteration, and the
iterations. Not a test: timings depend on the machine and its load, reported alongside.

Usage: tools/bench/paths_bench.py [--runs N] [--exe build/musco] [--track-iterations N]
"""
import argparse
import os
import re
import statistics
import sys
import tempfile

from bench_common import add_run_arguments, ROOT, print_machine, run_timed, summary_times

R80 = os.path.join(ROOT, "models", "rajagopal80_fbp", "subject_walk_scaled.osim")
R80_DATA = os.path.join(ROOT, "data", "rajagopal80_fbp")
MOCO_PATHS = os.path.join(R80_DATA, "subject_walk_scaled_FunctionBasedPathSet.xml")
G18 = os.path.join(ROOT, "models", "gait10dof18musc", "subject01.osim")
G18_IK = os.path.join(ROOT, "data", "gait10dof18musc", "subject01_walk_IK.mot")


def cases(tmp, track_iterations):
    inverse = ["inverse", os.path.join(ROOT, "examples", "rajagopal80_fbp_inverse.toml")]
    track80 = ["track", "--model", R80, "--states-reference",
               os.path.join(R80_DATA, "coordinates.sto"), "--external-loads",
               os.path.join(R80_DATA, "grf_walk.xml"), "--allow-extra-columns", "--weld",
               "mtp_r,mtp_l", "--tendon", "rigid", "--active-width-scale", "1.5",
               "--ignore-passive", "--reserves", "1", "--t0", "0.48", "--t1", "0.58",
               "--max-iterations", str(track_iterations)]
    track18 = ["track", os.path.join(ROOT, "examples", "gait10dof18musc_track.toml"),
               "--t1", "0.82"]
    fitted = os.path.join(tmp, "gait10dof18musc_FunctionBasedPathSet.xml")
    return [("inverse rajagopal80 (Moco example)", inverse, MOCO_PATHS),
            (f"track rajagopal80, 5 intervals, ≤{track_iterations} it", track80, MOCO_PATHS),
            ("track gait10dof18musc 0.62-0.82 s", track18, fitted)], fitted


def main():
    ap = argparse.ArgumentParser()
    add_run_arguments(ap, runs=3)
    ap.add_argument("--track-iterations", type=int, default=8)
    args = ap.parse_args()
    print_machine()
    loads = []
    with tempfile.TemporaryDirectory() as tmp:
        configs, fitted = cases(tmp, args.track_iterations)
        fit = run_timed(args.exe, ["fit-paths", "--model", G18, "--kinematics", G18_IK, "--t0",
                                   "0.62", "--t1", "1.24", "--quiet", "--output", fitted])
        if fit[0].returncode != 0:
            sys.exit(f"fit-paths failed:\n{fit[0].stdout}\n{fit[0].stderr}")
        runs = {(name, kind): [] for name, _, _ in configs for kind in ("function", "geometry")}
        for _ in range(args.runs):
            for name, arguments, paths in configs:
                for kind in ("function", "geometry"):
                    loads.append(os.getloadavg()[0])
                    extra = ["--function-based-paths", paths if kind == "function" else "",
                             "--output", os.path.join(tmp, "sol.sto"), "--quiet"]
                    p, wall, cpu, _ = run_timed(args.exe, arguments + extra)
                    if p.returncode not in (0, 1):
                        sys.exit(f"musco failed on {name}:\n{p.stdout}\n{p.stderr}")
                    it = int(re.search(r"ipopt: \S+ \(\w+\), (\d+) iterations", p.stdout).group(1))
                    runs[(name, kind)].append(dict(wall=wall, cpu=cpu, iterations=it,
                                                   **summary_times(p.stdout)))
    print(f"medians of {args.runs} runs; load average (1 min) during the runs: median "
          f"{statistics.median(loads):.2f}, range {min(loads):.2f}-{max(loads):.2f}")
    print(f"{'case':<40}{'paths':<10}{'wall':>8}{'cpu':>8}{'pre':>8}{'solve':>8}{'iter':>6}"
          f"{'ms/it':>9}{'cpu ms/it':>10}")
    for (name, kind), rs in runs.items():
        med = {k: statistics.median(r[k] for r in rs) for k in rs[0]}
        # The whole run's CPU time per iteration (load and precompute included): under load the
        # wall-clock phases are inflated and cannot be subtracted from it.
        cpu_per_it = statistics.median(1e3 * r["cpu"] / max(r["iterations"], 1) for r in rs)
        print(f"{name:<40}{kind:<10}{med['wall']:8.2f}{med['cpu']:8.2f}{med['precompute']:8.3f}"
              f"{med['solve']:8.2f}{med['iterations']:6.0f}{med['per_iteration_ms']:9.1f}"
              f"{cpu_per_it:10.1f}")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
