#!/usr/bin/env python3
"""Synthetic EMG for a calibration manifest: what can these trials identify?

Alters muscle parameters of the manifest's model, solves every trial's inverse problem with
the altered model (`musco inverse`), and writes the excitations as each trial's "measured" EMG,
with a copy of the manifest that tracks them exactly (scale factors fixed at 1, no filter,
--emg-weight 1000). Calibrating that manifest from the unaltered model shows which parameters
the trials recover (docs/calibrate.md, "Synthetic recovery").

Usage:
  synthetic_trials.py MANIFEST.toml --alter MUSCLE:LOPT_SCALE:LTS_SCALE[,...] --out FOLDER
                      [--musco build/musco]
Writes FOLDER/altered.osim, FOLDER/<trial>_truth.sto, FOLDER/<trial>_emg.sto and
FOLDER/calibrate.toml (its paths absolute). The manifest needs a top-level mesh-interval:
every trial is solved on the calibration's own grid (its window in N equal intervals,
N = ceil(longest window / mesh-interval)).
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tomllib

PATH_KEYS = {"model", "kinematics", "external-loads", "actuators", "emg", "function-based-paths",
             "setup"}


def option_text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, list):
        return ",".join(option_text(v) for v in value)
    return str(value)


def toml_text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, list):
        return "[" + ", ".join(toml_text(v) for v in value) + "]"
    return repr(value)


def absolute(key, value, folder):
    key = key.replace("_", "-")
    if key in PATH_KEYS and isinstance(value, str) and not os.path.isabs(value):
        return os.path.normpath(os.path.join(folder, value))
    return value


def alter_model(text, alterations):
    for muscle, (lopt, lts) in alterations.items():
        start = re.search(r'<(\w*Muscle) name="%s">' % re.escape(muscle), text)
        if not start:
            sys.exit(f"synthetic_trials: no muscle '{muscle}' in the model")
        end = text.index("</%s>" % start.group(1), start.end())
        block = text[start.start():end]
        for tag, scale in (("optimal_fiber_length", lopt), ("tendon_slack_length", lts)):
            block, n = re.subn(r"<%s>([^<]*)</%s>" % (tag, tag),
                               lambda m: "<%s>%r</%s>" % (tag, float(m.group(1)) * scale, tag),
                               block, count=1)
            if n != 1:
                sys.exit(f"synthetic_trials: muscle '{muscle}' has no <{tag}>")
        text = text[:start.start()] + block + text[end:]
    return text


def read_table(path):
    lines = open(path).read().split("\n")
    k = lines.index("endheader")
    labels = lines[k + 1].split("\t")
    rows = [l.split("\t") for l in lines[k + 2:] if l.strip()]
    return labels, rows


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("manifest")
    p.add_argument("--alter", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--musco", default="build/musco")
    a = p.parse_args()
    folder = os.path.dirname(os.path.abspath(a.manifest))
    with open(a.manifest, "rb") as f:
        manifest = tomllib.load(f)
    common = {k: absolute(k, v, folder) for k, v in manifest.items()
              if k not in ("calibrate", "trial")}
    if "mesh-interval" not in common and "mesh_interval" not in common:
        sys.exit("synthetic_trials: the manifest needs a top-level mesh-interval")
    interval = common.get("mesh-interval", common.get("mesh_interval"))
    alterations = {}
    for item in a.alter.split(","):
        name, lopt, lts = item.split(":")
        alterations[name] = (float(lopt), float(lts))
    os.makedirs(a.out, exist_ok=True)
    out = os.path.abspath(a.out)
    model = common["model"]
    altered = os.path.join(out, "altered.osim")
    text = open(model).read()
    with open(altered, "w") as f:
        f.write(alter_model(text, alterations))
    muscles = set(re.findall(r'<\w*Muscle name="([^"]+)">', text))

    trials = manifest["trial"]
    longest = max(t["t1"] - t["t0"] for t in trials)
    intervals = math.ceil(longest / interval - 1e-9)
    musco = os.path.abspath(a.musco)
    for t in trials:
        own = {k: absolute(k, v, folder) for k, v in t.items() if k != "name"}
        options = dict(common)
        options.update(own)
        setup = options.pop("setup", None)
        options["model"] = altered
        options["mesh-interval"] = repr((t["t1"] - t["t0"]) / intervals)
        options.pop("mesh_interval", None)
        truth = os.path.join(out, t["name"] + "_truth.sto")
        command = [musco, "inverse"] + ([setup] if setup else [])
        for k, v in options.items():
            if isinstance(v, bool) and not v:
                continue
            command.append("--%s=%s" % (k.replace("_", "-"), option_text(v)))
        command += ["--output", truth, "--quiet"]
        run = subprocess.run(command, capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"synthetic_trials: trial '{t['name']}': musco inverse failed:\n{run.stderr}")
        labels, rows = read_table(truth)
        columns = [i for i, c in enumerate(labels)
                   if c.startswith("/forceset/") and c[len("/forceset/"):] in muscles]
        emg = os.path.join(out, t["name"] + "_emg.sto")
        with open(emg, "w") as f:
            f.write("synthetic_emg\nversion=1\nnRows=%d\nnColumns=%d\ninDegrees=no\nendheader\n"
                    % (len(rows), len(columns) + 1))
            f.write("\t".join(["time"] + [labels[i][len("/forceset/"):] for i in columns]) + "\n")
            for r in rows:
                f.write("\t".join([r[0]] + [r[i] for i in columns]) + "\n")
        t["emg"] = emg
        print(f"trial {t['name']}: truth {truth}, EMG {emg} ({len(columns)} muscles)")

    with open(os.path.join(out, "calibrate.toml"), "w") as f:
        f.write("# Written by tools/calibrate/synthetic_trials.py from %s\n" % a.manifest)
        f.write("# altered: %s\n" % a.alter)
        for k, v in common.items():
            f.write("%s = %s\n" % (k, toml_text(v)))
        f.write("emg-filter = -1\nemg-weight = 1000\nemg-scale-bounds = [1, 1]\n\n[calibrate]\n")
        for k, v in manifest["calibrate"].items():
            f.write("%s = %s\n" % (k, toml_text(v)))
        for t in trials:
            f.write("\n[[trial]]\n")
            for k, v in t.items():
                f.write("%s = %s\n" % (k, toml_text(absolute(k, v, folder))))
    print("manifest:", os.path.join(out, "calibrate.toml"))


if __name__ == "__main__":
    main()
