"""What the benchmark scripts share: running `musco` once and reading its summary, and the
machine line they print first (timings mean nothing without the load they were taken at)."""
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run_musco_once(exe, arguments, what):
    """Runs `exe arguments` (exit 0 or 1 accepted) and returns wall time, Ipopt's status,
    iterations and objective, and the summary's solve time and time per iteration."""
    start = time.perf_counter()
    p = subprocess.run([exe] + arguments, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if p.returncode not in (0, 1):
        sys.exit(f"musco failed on {what}:\n{p.stdout}\n{p.stderr}")
    it = re.search(r"ipopt: (\S+) \(\w+\), (\d+) iterations, objective (\S+)", p.stdout)
    solve = re.search(r"solve ([\d.]+) s \(([\d.]+) ms/iteration\)", p.stdout)
    return dict(wall=wall, status=it.group(1), iterations=int(it.group(2)),
                objective=float(it.group(3)), solve=float(solve.group(1)),
                per_iteration_ms=float(solve.group(2)))


def run_timed(exe, arguments, timeout=None):
    """Runs `exe arguments` under /usr/bin/time -v; returns (completed process, wall s, CPU s
    (user + system), peak resident MB), or None when `timeout` (s) passed."""
    try:
        p = subprocess.run(["/usr/bin/time", "-v", exe] + arguments, capture_output=True,
                           text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None
    err = p.stderr
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)",
                     err)
    cpu = sum(float(re.search(rf"{w} time \(seconds\): ([\d.]+)", err).group(1))
              for w in ("User", "System"))
    rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", err).group(1))
    return (p, int(wall.group(1) or 0) * 3600 + int(wall.group(2)) * 60 + float(wall.group(3)),
            cpu, rss_kb / 1024)


def summary_times(out):
    """musco's summary line: load, precompute, solve (s) and ms per iteration."""
    m = re.search(r"time: load ([\d.]+) s, precompute ([\d.]+) s, solve ([\d.]+) s "
                  r"\(([\d.]+) ms/iteration\)", out)
    return dict(zip(("load", "precompute", "solve", "per_iteration_ms"),
                    (float(x) for x in m.groups())))


def add_run_arguments(parser, runs):
    """The options every benchmark takes: --runs (repetitions per case, default `runs`) and
    --exe (the musco binary, default build/musco)."""
    parser.add_argument("--runs", type=int, default=runs)
    parser.add_argument("--exe", default=os.path.join(ROOT, "build", "musco"))


def print_machine():
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
                if l.startswith("model name")), "unknown CPU")
    print(f"machine: {os.cpu_count()} cores, {cpu}; load average "
          f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}")
