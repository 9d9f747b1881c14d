"""examples/python/gait_emg.py runs headless (MPLBACKEND=Agg) and writes what it says."""

import json
import os
import subprocess
import sys

import musco


def test_gait_emg_example(source, tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    run = subprocess.run([sys.executable, str(source / "examples" / "python" / "gait_emg.py"),
                          "--output-dir", str(tmp_path)], capture_output=True, text=True,
                         env=env, timeout=300)
    assert run.returncode == 0, run.stderr
    # The verdict printed is the report's (rajagopal80 fails the replay thresholds on a few
    # muscles, as `musco inverse --verify` does on the same case).
    report = json.loads((tmp_path / "verify.json").read_text())
    assert f"verification: {'pass' if report['pass'] else 'FAIL'}" in run.stdout, run.stdout
    png = (tmp_path / "activations_vs_emg.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10000
    solution = musco.Solution.read(tmp_path / "solution.sto")
    assert solution.success and solution.activations.shape[1] == 80
