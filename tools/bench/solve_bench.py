#!/usr/bin/env python3
"""Benchmark of `musco solve` (the full-dynamics path, issue 12) on the bundled problem files.

For each problem and each variant (dynamics mode explicit/implicit, transcription, Hessian
exact — finite differences through Simbody —, exact-analytic — the exact part only, Simbody's
second differences left out — or limited-memory, Moco's default), runs N times
(default 5) and prints medians of the wall time end to end, Ipopt's iterations, the solve time
and the time per iteration, and the objective (so a variant that stops elsewhere shows). Not a
test: timings depend on the machine and its load, which the script reports alongside.

Usage: tools/bench/solve_bench.py [--runs N] [--exe build/musco] [--threads N]
       [--compare LABEL=EXE[,THREADS] ...] [--only TEXT]
--threads sets the [solver] table's `threads` (the transcription's worker threads; default: the
machine's). --compare (repeatable) runs several executables or thread counts in the same batch,
interleaved run by run so that the machine's load drifts through all of them alike; an
executable older than the `threads` key takes no THREADS. --only keeps the rows whose problem,
mode, scheme or Hessian contain TEXT.
"""
import argparse
import os
import re
import statistics
import tempfile

from bench_common import add_run_arguments, ROOT, print_machine, run_musco_once
PROBLEMS = {"pendulum-swing-up": "examples/pendulum_swing_up_solve.toml",
            "double-pendulum-reach": "examples/double_pendulum_reach_solve.toml",
            "hanging-mass-min-time": "examples/hanging_mass_solve.toml"}
VARIANTS = [(mode, scheme, hessian) for mode in ("explicit", "implicit")
            for scheme in ("hermite-simpson", "trapezoidal")
            for hessian in ("exact", "exact-analytic", "limited-memory")]


def variant_file(path, mode, scheme, hessian, tmp, threads=None):
    """The problem file with its [dynamics], [transcription] and [solver] keys replaced."""
    text = open(path).read()
    if threads is not None:
        text = text.replace("[solver]\n", f"[solver]\nthreads = {threads}\n")
    text = re.sub(r'mode = "\w+"', f'mode = "{mode}"', text)
    text = re.sub(r'scheme = "[\w-]+"', f'scheme = "{scheme}"', text)
    text = re.sub(r'hessian = "[\w-]+"', f'hessian = "{hessian}"', text)
    # Relative paths in the file are relative to it: make the model path absolute.
    text = re.sub(r'file = "(\.\./[^"]+)"',
                  lambda m: f'file = "{os.path.join(os.path.dirname(path), m.group(1))}"', text)
    out = os.path.join(tmp, f"{mode}_{scheme}_{hessian}_{threads}.toml")
    open(out, "w").write(text)
    return out


def run_once(exe, problem, tmp):
    return run_musco_once(exe, ["solve", problem, "--output", os.path.join(tmp, "sol.sto"),
                                "--quiet"], problem)


def main():
    ap = argparse.ArgumentParser()
    add_run_arguments(ap, runs=5)
    ap.add_argument("--threads", type=int)
    ap.add_argument("--compare", action="append", default=[])
    ap.add_argument("--only", default="")
    args = ap.parse_args()
    configs = []  # (label, exe, threads)
    for c in args.compare:
        label, rest = c.split("=", 1)
        exe, _, threads = rest.partition(",")
        configs.append((label, exe, int(threads) if threads else None))
    if not configs:
        configs = [("", args.exe, args.threads)]
    print_machine()
    print(f"medians of {args.runs} runs; times in seconds")
    width = max(len(c[0]) for c in configs) + 2
    print(f"{'problem':<23}{'mode':<10}{'scheme':<17}{'hessian':<16}{'':<{width}}{'wall':>7}"
          f"{'solve':>7}{'iter':>6}{'ms/it':>8}  objective")
    with tempfile.TemporaryDirectory() as tmp:
        for name, path in PROBLEMS.items():
            for mode, scheme, hessian in VARIANTS:
                if not any(args.only in x for x in (name, mode, scheme, hessian)):
                    continue
                problems = [variant_file(os.path.join(ROOT, path), mode, scheme, hessian, tmp,
                                         threads) for _, _, threads in configs]
                runs = [[] for _ in configs]
                for _ in range(args.runs):
                    for c, (_, exe, _) in enumerate(configs):
                        runs[c].append(run_once(exe, problems[c], tmp))
                for (label, _, _), rs in zip(configs, runs):
                    med = {k: statistics.median(r[k] for r in rs)
                           for k in ("wall", "solve", "iterations", "per_iteration_ms")}
                    print(f"{name:<23}{mode:<10}{scheme:<17}{hessian:<16}{label:<{width}}"
                          f"{med['wall']:7.3f}{med['solve']:7.3f}{med['iterations']:6.0f}"
                          f"{med['per_iteration_ms']:8.2f}  {rs[0]['objective']:.10g} "
                          f"({rs[0]['status']})")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
