#!/usr/bin/env python3
"""Soak test (issue 16 item 6): run musco N times on the bundled examples with randomly varied
inputs, each under a time limit, and report exit codes, crashes, hangs, non-determinism and
peak-RSS growth.

    tools/soak.py [--runs 1000] [--build build] [--seed 1] [--timeout 60] [--cases inverse,solve,so]
                  [--repeat-every 10] [--keep DIR] [--report soak.json]

Each run picks a case (round robin over --cases) with inputs drawn from the seed:
  inverse  the rajagopal18 preset (examples/rajagopal18_inverse.toml) on a random window inside
           0.45-1.0 s (at least 0.15 s), mesh 0.02-0.04 s, either transcription, tolerance 1e-3
           or 1e-4, with Gaussian noise on every kinematics cell (0.05 deg) and every GRF force,
           point and torque cell (0.5 % of the column's RMS); one run in five also gets
           --max-time 0.05, which must end in exit 1 (Maximum_WallTime_Exceeded) or 0;
  solve    the pendulum swing-up (examples/pendulum_swing_up_solve.toml) with 10-60 intervals,
           either scheme, final time 1.5-3 s, either Hessian;
  so       static optimization on the gait10dof18musc reference setup, a random window inside
           0.5-1.3 s, step interval 1-10, 1-2 threads, noise on the kinematics (0.05 deg).
Checks, per run: the exit code is 0 or 1 (2 would mean a valid input was rejected, 3 an internal
error; a signal is a crash; running past --timeout is a hang: the process is killed). Every
--repeat-every-th run is repeated with the same inputs and its outputs must be byte-identical
(the solver_duration header line excepted: it is a wall time), as musco promises. Peak RSS
(os.wait4's ru_maxrss) is recorded per run; the report compares, per case, the median of the
first and last tenth of the runs. (Leaks inside one process are LeakSanitizer's job:
tools/sanitize.sh.) Exit status 0 when every run passed these checks, else 1.
"""
import argparse
import json
import os
import random
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def read_table(path):
    """(header lines up to endheader, labels, rows of floats) of a .sto/.mot file."""
    with open(path) as f:
        lines = f.read().splitlines()
    end = next(i for i, line in enumerate(lines) if line.strip() == "endheader")
    labels = lines[end + 1].split("\t")
    rows = [[float(v) for v in line.split()] for line in lines[end + 2:] if line.strip()]
    return lines[: end + 1], labels, rows


def write_table(path, header, labels, rows):
    with open(path, "w") as f:
        f.write("\n".join(header) + "\n" + "\t".join(labels) + "\n")
        for row in rows:
            f.write("\t".join(repr(v) for v in row) + "\n")


def perturb(rows, sigma_of_column, rng):
    """Gaussian noise on every column but time; sigma_of_column(j) for column j ≥ 1."""
    sigmas = [0.0] + [sigma_of_column(j) for j in range(1, len(rows[0]))]
    # A file's exactly repeated last row is dropped by musco with a warning; with noise it would
    # be a repeated time (an input error), so repeated times are dropped here first.
    rows = [r for k, r in enumerate(rows) if k == 0 or r[0] != rows[k - 1][0]]
    return [[v + (rng.gauss(0.0, s) if s > 0 else 0.0) for v, s in zip(row, sigmas)] for row in rows]


def noisy_kinematics(source, target, rng, degrees=0.05):
    header, labels, rows = read_table(source)
    in_degrees = any(h.replace(" ", "").lower() == "indegrees=yes" for h in header)
    sigma = degrees if in_degrees else degrees * 3.141592653589793 / 180
    # Translations (pelvis_t*) in m: 0.05 mm.
    write_table(target, header, labels,
                perturb(rows, lambda j: 5e-5 if re.search(r"_t[xyz]$", labels[j].strip()) else sigma, rng))


def noisy_loads(xml_source, grf_source, directory, rng, fraction=0.005):
    header, labels, rows = read_table(grf_source)
    rms = [0.0] * len(labels)
    for j in range(1, len(labels)):
        rms[j] = (sum(r[j] ** 2 for r in rows) / len(rows)) ** 0.5
    grf = os.path.join(directory, "grf.mot")
    write_table(grf, header, labels, perturb(rows, lambda j: fraction * rms[j], rng))
    with open(xml_source) as f:
        xml = f.read()
    start = xml.index("<datafile>") + len("<datafile>")
    end = xml.index("</datafile>")
    xml = xml[:start] + grf + xml[end:]
    target = os.path.join(directory, "loads.xml")
    with open(target, "w") as f:
        f.write(xml)
    return target


def inverse_case(rng, directory, musco):
    kin = os.path.join(directory, "coordinates.mot")
    noisy_kinematics(os.path.join(ROOT, "data/rajagopal18/subject_walk_armless_coordinates.mot"),
                     kin, rng)
    loads = noisy_loads(os.path.join(ROOT, "data/rajagopal18/subject_walk_armless_external_loads.xml"),
                        os.path.join(ROOT, "data/rajagopal18/subject_walk_armless_grfs.mot"),
                        directory, rng)
    t0 = round(rng.uniform(0.45, 0.8), 3)
    t1 = round(rng.uniform(t0 + 0.15, 1.0), 3)
    args = [musco, "inverse", os.path.join(ROOT, "examples/rajagopal18_inverse.toml"),
            "--kinematics", kin, "--external-loads", loads, "--t0", str(t0), "--t1", str(t1),
            "--mesh-interval", str(rng.choice([0.02, 0.025, 0.03, 0.04])),
            "--transcription", rng.choice(["hermite-simpson", "trapezoidal"]),
            "--tolerance", rng.choice(["1e-3", "1e-4"]), "--constraint-tolerance", "1e-4",
            "--output", os.path.join(directory, "sol.sto"),
            "--outputs", os.path.join(directory, "outputs.sto"), "--quiet"]
    if rng.random() < 0.2:
        args += ["--max-time", "0.05"]
    return args, ["sol.sto", "outputs.sto"]


def solve_case(rng, directory, musco):
    with open(os.path.join(ROOT, "examples/pendulum_swing_up_solve.toml")) as f:
        text = f.read()
    text = text.replace('file = "../models/', 'file = "' + os.path.join(ROOT, "models") + "/")
    text = text.replace("num-intervals = 30", "num-intervals = %d" % rng.randint(10, 60))
    text = text.replace('scheme = "hermite-simpson"',
                        'scheme = "%s"' % rng.choice(["hermite-simpson", "trapezoidal"]))
    text = text.replace("final = 2\n", "final = %.3f\n" % rng.uniform(1.5, 3.0))
    text = text.replace('hessian = "exact"', 'hessian = "%s"' % rng.choice(["exact", "limited-memory"]))
    problem = os.path.join(directory, "problem.toml")
    with open(problem, "w") as f:
        f.write(text)
    return [musco, "solve", problem, "--output", os.path.join(directory, "sol.sto"), "--quiet"], \
        ["sol.sto"]


def so_case(rng, directory, musco):
    d = os.path.join(ROOT, "data/gait10dof18musc/reference/static_optimization")
    kin = os.path.join(directory, "kinematics.sto")
    noisy_kinematics(os.path.join(d, "walk_subject01_Kinematics_q.sto"), kin, rng)
    t0 = round(rng.uniform(0.5, 1.1), 3)
    t1 = round(rng.uniform(t0 + 0.1, 1.3), 3)
    return [musco, "static-optimization", "--model", os.path.join(d, "subject01_adjusted_spring.osim"),
            "--actuators", os.path.join(d, "gait10dof_Actuators_weak.xml"), "--kinematics", kin,
            "--external-loads", os.path.join(d, "externalForces.xml"), "--t0", str(t0), "--t1",
            str(t1), "--step-interval", str(rng.randint(1, 10)), "--threads",
            str(rng.randint(1, 2)), "--output-prefix", os.path.join(directory, "so"), "--quiet"], \
        ["so_activation.sto", "so_force.sto"]


CASES = {"inverse": inverse_case, "solve": solve_case, "so": so_case}


def run(args, timeout):
    """(exit code or -signal, 'hang' flag, peak RSS in MB, seconds, stderr)."""
    start = time.monotonic()
    with tempfile.TemporaryFile() as err, tempfile.TemporaryFile() as out:
        p = subprocess.Popen(args, stdout=out, stderr=err)
        hang = False
        while True:
            pid, status, usage = os.wait4(p.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() - start > timeout:
                hang = True
                p.send_signal(signal.SIGKILL)
                pid, status, usage = os.wait4(p.pid, 0)
                break
            time.sleep(0.01)
        p.returncode = 0  # reaped here, not by Popen
        err.seek(0)
        tail = err.read().decode(errors="replace")
        out.seek(0)
        status_line = next((line for line in out.read().decode(errors="replace").splitlines()
                            if line.startswith("ipopt: ")), "")
    code = os.waitstatus_to_exitcode(status)
    status_text = status_line.split(" ")[1] if status_line else ""
    return code, hang, usage.ru_maxrss / 1024.0, time.monotonic() - start, tail, status_text


def contents(path):
    with open(path, "rb") as f:
        return b"\n".join(line for line in f.read().split(b"\n")
                          if not line.startswith(b"solver_duration="))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--runs", type=int, default=1000)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds per run")
    parser.add_argument("--cases", default="inverse,solve,so")
    parser.add_argument("--repeat-every", type=int, default=10)
    parser.add_argument("--keep", help="copy the inputs of failed runs here")
    parser.add_argument("--report", help="write the summary as JSON here")
    o = parser.parse_args()
    musco = os.path.join(o.build, "musco")
    cases = o.cases.split(",")
    for c in cases:
        if c not in CASES:
            sys.exit("--cases: unknown case '%s' (inverse, solve, so)" % c)
    rng = random.Random(o.seed)
    records, failures = [], []
    start = time.monotonic()
    for i in range(o.runs):
        case = cases[i % len(cases)]
        directory = tempfile.mkdtemp(prefix="musco_soak_")
        try:
            args, outputs = CASES[case](rng, directory, musco)
            code, hang, rss, seconds, tail, ipopt = run(args, o.timeout)
            record = {"run": i, "case": case, "exit": code, "hang": hang, "rss_mb": rss,
                      "seconds": round(seconds, 3), "ipopt": ipopt, "args": args[1:]}
            problem = None
            if hang:
                problem = "hang (killed after %g s)" % o.timeout
            elif code < 0:
                problem = "crash (signal %d)" % -code
            elif code not in (0, 1):
                errors = [line for line in tail.splitlines() if line.startswith("error:")]
                problem = "exit %d: %s" % (code, errors[0] if errors else tail[-300:])
            elif "--max-time" in args and code == 1 and "Maximum_WallTime_Exceeded" not in tail:
                problem = "exit 1 under --max-time without the time-limit message: " + tail[-300:]
            elif o.repeat_every > 0 and i % o.repeat_every == 0:
                first = {name: contents(os.path.join(directory, name)) for name in outputs}
                code2, hang2, _, _, _, _ = run(args, o.timeout)
                again = {name: contents(os.path.join(directory, name)) for name in outputs}
                record["repeated"] = True
                timed = "--max-time" in args  # where the limit stops is a matter of timing
                if code2 != code or hang2:
                    problem = "repeat: exit %d then %d" % (code, code2)
                elif not timed and first != again:
                    problem = "repeat: outputs differ (%s)" % ", ".join(
                        n for n in outputs if first[n] != again[n])
            record["problem"] = problem
            records.append(record)
            if problem:
                failures.append({"run": i, "case": case, "problem": problem, "args": args})
                if o.keep:
                    shutil.copytree(directory, os.path.join(o.keep, "run%04d" % i))
            print("%4d %-8s exit %2d  %6.2f s  %6.1f MB  %s%s" % (
                i, case, code, seconds, rss, ipopt, "  " + problem if problem else ""), flush=True)
        finally:
            shutil.rmtree(directory, ignore_errors=True)

    summary = {"runs": o.runs, "seed": o.seed, "seconds": round(time.monotonic() - start, 1),
               "failures": failures, "cases": {}}
    for case in cases:
        rs = [r for r in records if r["case"] == case]
        if not rs:
            continue
        tenth = max(1, len(rs) // 10)
        exits, statuses = {}, {}
        for r in rs:
            exits[str(r["exit"])] = exits.get(str(r["exit"]), 0) + 1
            if r["ipopt"]:
                statuses[r["ipopt"]] = statuses.get(r["ipopt"], 0) + 1
        summary["cases"][case] = {
            "runs": len(rs), "exit_codes": exits, "ipopt_status": statuses,
            "crashes": sum(r["exit"] < 0 and not r["hang"] for r in rs),
            "hangs": sum(r["hang"] for r in rs),
            "repeated": sum(bool(r.get("repeated")) for r in rs),
            "seconds_median": statistics.median(r["seconds"] for r in rs),
            "seconds_max": max(r["seconds"] for r in rs),
            "rss_mb_first_tenth_median": statistics.median(r["rss_mb"] for r in rs[:tenth]),
            "rss_mb_last_tenth_median": statistics.median(r["rss_mb"] for r in rs[-tenth:]),
            "rss_mb_max": max(r["rss_mb"] for r in rs)}
    print(json.dumps(summary, indent=2))
    if o.report:
        with open(o.report, "w") as f:
            json.dump({"summary": summary, "records": records}, f, indent=1)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
