#!/usr/bin/env python3
"""How the cost of `musco inverse` grows with the work (issue 19; docs/scaling.md).

Two series on the rajagopal80 study (examples/rajagopal80_inverse.toml: rigid tendons, width
×1.5, passive forces ignored, reserves 1, 0.81–1.79 s, mesh 0.02 s) and one on the
gait10dof18musc cycle (examples/gait10dof18musc_inverse.toml), each for both transcriptions
(Hermite–Simpson and trapezoidal):

  muscles    18, 40, 80, 160, 320 muscles at 49 intervals. The models are written at bench time
             into a temporary directory from models/rajagopal80:
               18   the nine muscles per side of Rajagopal's own 18-muscle model
                    (models/rajagopal18: bfsh, gasmed, glmax2, psoas, recfem, semimem, soleus,
                    tibant, vasint) with that model's lumped strengths (Fmax);
               40   every second muscle of rajagopal80 per side (in the file's order), Fmax ×2;
               80   rajagopal80 itself;
               160, 320  every muscle copied 2 and 4 times, each copy with Fmax / 2 and / 4
                    (the same total strength: each copy needs the original's activation).
  mesh       25, 50, 100, 200, 400, 800 intervals on the same 0.98 s window (finer meshes).
  cycles     1, 2, 4, 8 gait cycles of gait10dof18musc at its mesh interval, 0.02 s (62, 123,
             246, 492 intervals: longer windows), the data repeated at bench time
             (repeated_cycles.py: the one whole right gait cycle, 0.62–1.85 s, copied end to
             end, pelvis_tx and the centres of pressure advanced by the cycle's drift). Its
             exponents are taken against the intervals; it is run only when named
             (--only cycles), which also prints each column's jump at the seam.
             --check-cycles runs the original data and the 1- and 2-cycle windows once and
             compares their objectives (the 1-cycle window is the same problem, or exit 1; a
             periodic problem gives twice the objective on two cycles). --cycles-blend S joins
             the seams over S seconds instead of repeating the data as it is (a check).

The rajagopal80 data holds no whole gait cycle: its window repeated end to end with each
column's drift removed made even the single copy a different, harder problem (over 20 s of CPU
against 1.8 s), so the cycles series uses gait10dof18musc.

Each configuration runs --runs times (default 3), all configurations interleaved in every round
so the machine's load drifts through them alike; medians are printed of the end-to-end wall time,
Ipopt's iterations, the solve time and time per iteration (musco's summary), the CPU time
(user + system: less inflated by a loaded machine than the wall time) and the peak
resident memory (/usr/bin/time). A run is stopped after --time-limit seconds (its musco
--max-time; the wall clock kills it at twice that). The exponents are the slopes of log-log
least squares over each series. --json writes every run (after each one); --plot writes the SVG
figure (matplotlib: run the script with /usr/bin/python3, which has it); --from-json FILE
reports a stored batch without running. Not a test: timings depend on the machine and its load, reported alongside.

Usage: tools/bench/scaling.py [--runs N] [--exe build/musco] [--only SERIES ...]
                              [--time-limit S] [--json runs.json] [--plot scaling.svg]
                              [--check-cycles] [--cycles-blend S] [--from-json runs.json]
"""
import argparse
import copy
import json
import math
import os
import re
import statistics
import sys
import tempfile
import xml.etree.ElementTree as ET

import repeated_cycles
from bench_common import add_run_arguments, ROOT, print_machine, run_timed, summary_times

SETUP = os.path.join(ROOT, "examples", "rajagopal80_inverse.toml")
GAIT_SETUP = os.path.join(ROOT, "examples", "gait10dof18musc_inverse.toml")
CYCLES = (1, 2, 4, 8)
GAIT_MESH = 0.02  # the example's mesh interval (musco's default), s
MODEL80 = os.path.join(ROOT, "models", "rajagopal80", "subject_walk_armless.osim")
MODEL18 = os.path.join(ROOT, "models", "rajagopal18", "subject_walk_armless_18musc.osim")
DATA = os.path.join(ROOT, "data", "rajagopal80")
T0, T1 = 0.81, 1.79  # the study's window (s)
# Rajagopal's 18-muscle model's names for the rajagopal80 muscles it keeps.
NAMES18 = {"bifemsh": "bfsh", "med_gas": "gasmed", "glut_max2": "glmax2", "psoas": "psoas",
           "rect_fem": "recfem", "semimem": "semimem", "soleus": "soleus", "tib_ant": "tibant",
           "vas_int": "vasint"}
TRANSCRIPTIONS = ("hermite-simpson", "trapezoidal")


# ---------------------------------------------------------------------------------------------
# Models and data written at bench time.

def muscles_of(root):
    objects = root.find(".//ForceSet/objects")
    return objects, [e for e in objects if e.tag.endswith("Muscle")]


def set_fmax(muscle, value):
    muscle.find("max_isometric_force").text = repr(value)


def write_model(count, path):
    tree = ET.parse(MODEL80)
    objects, muscles = muscles_of(tree.getroot())
    if count == 18:
        _, m18 = muscles_of(ET.parse(MODEL18).getroot())
        fmax = {}
        for m in m18:
            base, side = m.get("name").rsplit("_", 1)
            fmax[f"{NAMES18[base]}_{side}"] = float(m.find("max_isometric_force").text)
        for m in muscles:
            if m.get("name") in fmax:
                set_fmax(m, fmax[m.get("name")])
            else:
                objects.remove(m)
    elif count == 40:
        for side in ("_r", "_l"):
            for i, m in enumerate(x for x in muscles if x.get("name").endswith(side)):
                if i % 2:
                    objects.remove(m)
                else:
                    set_fmax(m, 2 * float(m.find("max_isometric_force").text))
    elif count in (160, 320):
        k = count // 80
        for m in muscles:
            fmax = float(m.find("max_isometric_force").text) / k
            set_fmax(m, fmax)
            at = list(objects).index(m)
            for c in range(1, k):
                dup = copy.deepcopy(m)
                dup.set("name", f"{m.get('name')}_copy{c}")
                at += 1
                objects.insert(at, dup)
    elif count != 80:
        raise ValueError(count)
    _, kept = muscles_of(tree.getroot())
    assert len(kept) == count, (count, len(kept))
    tree.write(path, encoding="UTF-8", xml_declaration=True)


# ---------------------------------------------------------------------------------------------
# Runs.

def cycles_arguments(n, directory, blend):
    """musco arguments after GAIT_SETUP for the window of n repeated cycles."""
    kinematics, loads, t1 = repeated_cycles.build(n, directory, blend)
    return ["--kinematics", kinematics, "--external-loads", loads, "--t1", repr(t1),
            "--mesh-interval", repr(GAIT_MESH)]


def configurations(series, directory, blend):
    """(series, x, transcription, setup file, musco arguments after it)."""
    out = []
    for s in series:
        for tr in TRANSCRIPTIONS:
            if s == "muscles":
                for n in (18, 40, 80, 160, 320):
                    model = os.path.join(directory, f"rajagopal{n}.osim")
                    if not os.path.exists(model):
                        write_model(n, model)
                    out.append((s, n, tr, SETUP, ["--model", model]))
            elif s == "mesh":
                for n in (25, 50, 100, 200, 400, 800):
                    out.append((s, n, tr, SETUP, ["--mesh-interval", repr((T1 - T0) / n)]))
            elif s == "cycles":
                for n in CYCLES:
                    out.append((s, n, tr, GAIT_SETUP, cycles_arguments(n, directory, blend)))
    return out


def run_once(exe, setup, transcription, extra, limit, directory):
    arguments = ["inverse", setup, "--transcription", transcription, "--output",
                 os.path.join(directory, "sol.sto"), "--quiet", "--max-time", repr(limit)] + extra
    timed = run_timed(exe, arguments, timeout=2 * limit + 60)
    if timed is None:
        return None
    p, wall, cpu, rss_mb = timed
    if p.returncode not in (0, 1):
        sys.exit(f"musco failed: {' '.join(arguments)}\n{p.stdout}\n{p.stderr}")
    ipopt = re.search(r"ipopt: (\S+) \((\w+)\), (\d+) iterations, objective (\S+)", p.stdout)
    grid = re.search(r"(\d+) intervals", p.stdout)
    return dict(wall=wall, cpu=cpu, **summary_times(p.stdout), iterations=int(ipopt.group(3)),
                status=ipopt.group(1), success=ipopt.group(2) == "success",
                objective=float(ipopt.group(4)), intervals=int(grid.group(1)) if grid else None,
                rss_mb=rss_mb)


def slope(xs, ys):
    """Least-squares slope of log y against log x."""
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = statistics.fmean(lx), statistics.fmean(ly)
    return (sum((a - mx) * (b - my) for a, b in zip(lx, ly)) /
            sum((a - mx) ** 2 for a in lx))


QUANTITIES = (("wall", "wall time"), ("cpu", "CPU time"),
              ("per_iteration_ms", "time per iteration"),
              ("cpu_per_iteration_ms", "CPU time per iteration"),
              ("iterations", "iterations"), ("rss_mb", "peak memory"))
XLABEL = {"muscles": "muscles", "mesh": "mesh intervals (0.98 s window)",
          "cycles": "mesh intervals (1, 2, 4, 8 gait cycles)"}
SERIES = ("muscles", "mesh", "cycles")


def fit_x(series, median):
    """The work a series' exponents are taken against: the cycles series' is the intervals."""
    return median["intervals"] if series == "cycles" else median["x"]


def plot(medians, path):
    import matplotlib
    matplotlib.use("Agg")
    matplotlib.rcParams["svg.fonttype"] = "none"  # text as text: a smaller file
    import matplotlib.pyplot as plt
    series = sorted({k[0] for k in medians}, key=SERIES.index)
    # CPU time, not wall time: on a loaded machine the wall clock mostly measures the load.
    plotted = [(q, label) for q, label in QUANTITIES if q not in ("wall", "per_iteration_ms")]
    fig, axes = plt.subplots(len(plotted), len(series), figsize=(4.2 * len(series), 10.5),
                             squeeze=False)
    for j, s in enumerate(series):
        for i, (q, label) in enumerate(plotted):
            ax = axes[i][j]
            for tr, marker in zip(TRANSCRIPTIONS, "os"):
                pts = sorted((fit_x(s, m), m[q]) for k, m in medians.items()
                             if k[0] == s and k[2] == tr)
                if len(pts) < 2:
                    continue
                xs, ys = zip(*pts)
                b = slope(xs, ys)
                ax.loglog(xs, ys, marker=marker, label=f"{tr} (slope {b:.2f})")
                if s == "cycles":  # the four windows' intervals, not crowded minor labels
                    ax.set_xticks(xs, [str(x) for x in xs])
                    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
            ax.set_xlabel(XLABEL[s])
            ax.set_ylabel({"wall": "wall time (s)", "per_iteration_ms": "ms per iteration",
                           "iterations": "iterations", "rss_mb": "peak memory (MB)",
                           "cpu": "CPU time, user + system (s)",
                           "cpu_per_iteration_ms": "CPU ms per iteration (whole run)"}[q])
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=7)
    studies = (["rajagopal80 study"] if set(series) - {"cycles"} else []) + \
        (["gait10dof18musc, repeated gait cycles"] if "cycles" in series else [])
    if len(series) > 1:
        fig.suptitle(f"musco inverse, {' and '.join(studies)}: cost against the work (medians)")
    else:  # one column: narrower
        fig.suptitle(f"musco inverse, {studies[0]}:\ncost against the work (medians)",
                     fontsize=10)
    fig.tight_layout()
    fig.savefig(path, format="svg")


def main():
    ap = argparse.ArgumentParser()
    add_run_arguments(ap, runs=3)
    ap.add_argument("--only", action="append", choices=SERIES)
    ap.add_argument("--time-limit", type=float, default=300.0)
    ap.add_argument("--json", default="")
    ap.add_argument("--plot", default="")
    ap.add_argument("--from-json", action="append", default=[],
                    help="no runs: the tables, exponents and plot of --json files (their runs "
                         "pooled)")
    ap.add_argument("--cycles-blend", type=float, default=0.0,
                    help="a check: join the cycles' seams by a half cosine over this many "
                         "seconds (repeated_cycles.py); 0, the default: the data as it is")
    ap.add_argument("--check-cycles", action="store_true",
                    help="no series: the original gait10dof18musc data against its 1- and "
                         "2-cycle windows, once per transcription")
    args = ap.parse_args()
    print_machine()
    if args.check_cycles:
        check_cycles(args)
        return
    series = args.only or ["muscles", "mesh"]
    if args.from_json:
        runs, loads, blends = {}, [], set()
        for path in args.from_json:
            stored = json.load(open(path))
            loads += stored.get("loads", [])
            blends.add(stored.get("cycles_blend", 0.0))
            for key, rs in stored.get("runs", stored).items():
                s, x, tr = key.split()
                if s in series:
                    runs.setdefault((s, int(x), tr), []).extend(rs)
        if "cycles" in series:
            if len(blends) > 1:
                sys.exit(f"--from-json: batches of different --cycles-blend ({blends})")
            print_seams(blends.pop())
        report(runs, loads, series, args)
        return
    if "cycles" in series:
        print_seams(args.cycles_blend)
    with tempfile.TemporaryDirectory() as tmp:
        configs = configurations(series, tmp, args.cycles_blend)
        runs = {c[:3]: [] for c in configs}
        loads = []
        for r in range(args.runs):
            for s, x, tr, setup, extra in configs:
                loads.append(os.getloadavg()[0])
                result = run_once(args.exe, setup, tr, extra, args.time_limit, tmp)
                runs[(s, x, tr)].append(result)
                shown = (f"{result['wall']:.2f} s (CPU {result['cpu']:.2f} s), "
                         f"{result['iterations']} it, objective {result['objective']:.6g}, "
                         f"{result['status']}" if result else "killed")
                print(f"  round {r + 1}: {s} {x} {tr}: {shown}", flush=True)
                if args.json:  # after every run: a stopped batch keeps what it measured
                    with open(args.json, "w") as f:
                        json.dump({"loads": loads, "cycles_blend": args.cycles_blend,
                                   "runs": {f"{k[0]} {k[1]} {k[2]}": v
                                            for k, v in runs.items()}}, f, indent=1)
    report(runs, loads, series, args)


def report(runs, loads, series, args):
    medians = {}
    count = max(len(rs) for rs in runs.values())
    print(f"\nmedians of {count} run(s); load average (1 min) during the runs: " +
          (f"median {statistics.median(loads):.2f}, range {min(loads):.2f}–{max(loads):.2f}"
           if loads else "not stored"))
    print(f"{'series':<8}{'x':>5} {'transcription':<16}{'intervals':>9}{'wall':>8}{'cpu':>8}"
          f"{'pre':>7}"
          f"{'solve':>8}{'iter':>6}{'ms/it':>9}{'cpu/it':>8}{'MB':>7}  status")
    for key, rs in runs.items():
        done = [r for r in rs if r]
        if not done:
            print(f"{key[0]:<8}{key[1]:>5} {key[2]:<16} "
                  f"{'killed at the time limit' if rs else 'not run'}")
            continue
        med = {q: statistics.median(r[q] for r in done)
               for q in ("wall", "cpu", "precompute", "solve", "per_iteration_ms", "iterations",
                         "rss_mb", "objective")}
        med["cpu_per_iteration_ms"] = statistics.median(1e3 * r["cpu"] / r["iterations"]
                                                        for r in done)
        med["x"] = key[1]
        med["intervals"] = done[0]["intervals"]
        status = ",".join(sorted({r["status"] for r in done}))
        if any(not r["success"] for r in done):
            status += " (not converged: left out of the fits)"
        else:
            medians[key] = med
        print(f"{key[0]:<8}{key[1]:>5} {key[2]:<16}{med['intervals'] or 0:>9}{med['wall']:8.2f}"
              f"{med['cpu']:8.2f}"
              f"{med['precompute']:7.3f}{med['solve']:8.2f}{med['iterations']:6.0f}"
              f"{med['per_iteration_ms']:9.1f}{med['cpu_per_iteration_ms']:8.1f}"
              f"{med['rss_mb']:7.0f}  {status}")
    print("\nexponents (log-log least-squares slopes over each series):")
    for s in series:
        for tr in TRANSCRIPTIONS:
            pts = sorted((fit_x(s, m), m) for k, m in medians.items()
                         if k[0] == s and k[2] == tr)
            if len(pts) < 2:
                continue
            xs = [p[0] for p in pts]
            text = ", ".join(f"{label} {slope(xs, [p[1][q] for p in pts]):.2f}"
                             for q, label in QUANTITIES)
            print(f"  {s:<8}{tr:<16}{text}")
    if "cycles" in series:
        print_periodicity(medians)
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    if args.plot:
        plot(medians, args.plot)


# ---------------------------------------------------------------------------------------------
# The repeated cycles: the seams, and whether the problem is periodic.

def print_seams(blend):
    if blend:
        print(f"\nthe seams joined over {blend:g} s (--cycles-blend): the jumps below are "
              "the data's, removed")
    print("\ngait10dof18musc seams (repeated_cycles.py): the next cycle's first value (after "
          "the advance) minus the cycle's last, at 1.85 s, against the column's range over "
          "the cycle")
    for table, column, jump, span in repeated_cycles.seam_jumps():
        share = f"{100 * abs(jump) / span:6.1f} % of the range" if span else "constant"
        print(f"  {table:<12}{column:<20}{jump:12.4g} of {span:10.4g}  {share}")


def print_periodicity(medians):
    print("\ncycles: objective against n × the 1-cycle objective (a periodic problem: 1)")
    for tr in TRANSCRIPTIONS:
        one = medians.get(("cycles", 1, tr))
        if not one:
            continue
        text = ", ".join(f"{n}: {m['objective']:.6g} "
                         f"({m['objective'] / (n * one['objective']):.4f})"
                         for n in CYCLES if (m := medians.get(("cycles", n, tr))))
        print(f"  {tr:<16}{text}")


def check_cycles(args):
    """The original data on [0.62, 1.85] against the built 1- and 2-cycle windows; exits 1
    when the built 1-cycle window is not the original problem (its objective differs)."""
    print_seams(args.cycles_blend)
    same = True
    with tempfile.TemporaryDirectory() as tmp:
        cases = [("original data", ["--mesh-interval", repr(GAIT_MESH)])] + \
            [(f"built, {n} cycle(s)", cycles_arguments(n, tmp, args.cycles_blend))
             for n in (1, 2)]
        print(f"\nload average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
        for tr in TRANSCRIPTIONS:
            objectives = []
            for what, extra in cases:
                r = run_once(args.exe, GAIT_SETUP, tr, extra, args.time_limit, tmp)
                if r is None:
                    sys.exit(f"{tr}, {what}: killed at the time limit")
                objectives.append(r["objective"])
                print(f"  {tr:<16}{what:<20}{r['intervals']:>4} intervals, {r['iterations']:3d} "
                      f"iterations, objective {r['objective']:.10g}, CPU {r['cpu']:.2f} s, "
                      f"{r['status']}")
            print(f"  {tr:<16}built 1 cycle / original − 1 = "
                  f"{objectives[1] / objectives[0] - 1:.2e}; 2 cycles / (2 × 1 cycle) = "
                  f"{objectives[2] / (2 * objectives[1]):.4f}")
            same = same and abs(objectives[1] / objectives[0] - 1) <= 1e-12
        print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    if not same:
        sys.exit("the built 1-cycle window is not the original problem")


if __name__ == "__main__":
    main()
