"""musco.verify(forward=True, track_gains=...) writes the report `musco inverse --verify ...
--track-gains` writes (the multibody forward simulation included), all but its one wall-clock
figure (the forward section's "seconds")."""

import json
import subprocess

import musco
from conftest import rajagopal18_setup


def test_forward_verification_equals_the_cli(source, exe, tmp_path):
    # A short window of the preset keeps the forward simulation to about a second.
    subprocess.run([exe, "inverse", str(source / "examples" / "rajagopal18_inverse.toml"),
                    "--t1", "0.6", "--output", str(tmp_path / "sol.sto"), "--verify",
                    str(tmp_path / "cli.json"), "--track-gains", "1000,100", "--quiet"],
                   capture_output=True)  # exit 1 when the verdict fails: the report is the point
    solution = musco.inverse(**dict(rajagopal18_setup(), t1=0.6))
    report = musco.verify(solution, track_gains=(1000, 100))
    report.write(tmp_path / "py.json")
    py, cli = (json.loads((tmp_path / f).read_text()) for f in ("py.json", "cli.json"))
    assert py["forward"].pop("seconds") > 0 and cli["forward"].pop("seconds") > 0
    assert py == cli
    assert "forward" in report.report and report.forward_failure == ""
