#!/usr/bin/env python3
"""Runs the commands of a Markdown page (README.md, docs/*.md), so the docs cannot rot.

Fenced blocks are taken by their info string:
  ```sh          run by bash -euo pipefail, in order, in one scratch folder per page;
  ```sh FILE     not run: written to FILE in that folder (a script a later block runs);
  ```python      run by /usr/bin/python3 with PYTHONPATH=build/python;
  anything else  (```text, ```toml, ```json) is not run.
The scratch folder holds a copy of examples/ (so a setup file's outputs cannot land in the
repository) and links to build/, models/, data/, tools/ and python/, so the pages' relative
paths (build/musco, models/…, data/…) work as they do from the repository root. A block fails
the page when it exits non-zero (a block that shows a failure says so itself: `|| [ $? -eq 1 ]`)
or runs longer than --timeout seconds.

Usage: check_doc_commands.py --root REPO --build BUILD [--timeout S] PAGE.md [...]
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

FENCE = re.compile(r"^```(.*)$")


def blocks(path):
    """(line, info, text) of every fenced block of the page."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    found, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        if j == len(lines):
            sys.exit(f"{path}:{i + 1}: a fenced block that never closes")
        found.append((i + 1, m.group(1).strip(), "\n".join(lines[i + 1 : j]) + "\n"))
        i = j + 1
    return found


def scratch(root, build):
    folder = tempfile.mkdtemp(prefix="musco-docs-")
    shutil.copytree(os.path.join(root, "examples"), os.path.join(folder, "examples"))
    for name in ("models", "data", "tools", "python"):
        os.symlink(os.path.join(root, name), os.path.join(folder, name))
    os.symlink(os.path.abspath(build), os.path.join(folder, "build"))
    return folder


def run_page(page, root, build, timeout):
    folder = scratch(root, build)
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1")
    failures, ran = 0, 0
    try:
        for line, info, text in blocks(page):
            words = info.split()
            kind = words[0] if words else ""
            where = f"{os.path.relpath(page, root)}:{line}"
            if kind == "sh" and len(words) == 2:
                target = os.path.join(folder, words[1])
                with open(target, "w", encoding="utf-8") as f:
                    f.write(text)
                os.chmod(target, 0o755)
                print(f"{where}: wrote {words[1]}", flush=True)
                continue
            if kind == "sh":
                command = ["bash", "-euo", "pipefail", "-c", text]
            elif kind == "python":
                command = ["/usr/bin/python3", "-c", text]
                env["PYTHONPATH"] = os.path.join(folder, "build", "python")
            else:
                continue
            ran += 1
            start = time.monotonic()
            try:
                done = subprocess.run(command, cwd=folder, env=env, capture_output=True,
                                      text=True, timeout=timeout)
                code = done.returncode
                out, err = done.stdout, done.stderr
            except subprocess.TimeoutExpired as e:
                code, out, err = "timeout", e.stdout or "", e.stderr or ""
                out = out if isinstance(out, str) else out.decode(errors="replace")
                err = err if isinstance(err, str) else err.decode(errors="replace")
            seconds = time.monotonic() - start
            if code == 0:
                print(f"{where}: ok ({seconds:.1f} s)", flush=True)
                continue
            failures += 1
            print(f"{where}: FAILED (exit {code}, {seconds:.1f} s)\n--- block\n{text}"
                  f"--- stdout (last 30 lines)\n" + "\n".join(out.splitlines()[-30:]) +
                  "\n--- stderr (last 30 lines)\n" + "\n".join(err.splitlines()[-30:]),
                  flush=True)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    print(f"{os.path.relpath(page, root)}: {ran} blocks run, {failures} failed")
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", required=True, help="the repository")
    parser.add_argument("--build", required=True, help="the build folder (build/musco in it)")
    parser.add_argument("--timeout", type=float, default=300, help="seconds per block")
    parser.add_argument("pages", nargs="+")
    a = parser.parse_args()
    failures = sum(run_page(os.path.abspath(p), os.path.abspath(a.root), a.build, a.timeout)
                   for p in a.pages)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
