"""musco.solve gives `musco solve`'s solution file (all but its solver_duration line)."""

import subprocess

import pytest

import musco
from conftest import without_duration


def test_hanging_mass_equals_the_cli(source, exe, tmp_path):
    problem = source / "examples" / "hanging_mass_solve.toml"
    subprocess.run([exe, "solve", str(problem), "--output", str(tmp_path / "cli.sto"), "--quiet"],
                   check=True, capture_output=True)
    iterations = []
    solution = musco.solve(problem, progress=lambda info: iterations.append(info["iteration"]))
    assert solution.success and iterations == list(range(solution.iterations + 1))
    solution.write(tmp_path / "py.sto")
    assert without_duration((tmp_path / "py.sto").read_text()) == without_duration(
        (tmp_path / "cli.sto").read_text())


def test_bad_problem_file_names_the_key(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('[model]\nfile = "nope.osim"\n[transcription]\nnum-intervals = "many"\n')
    with pytest.raises(musco.InputError) as info:
        musco.solve(path)
    assert info.value.file.endswith(".toml") or info.value.file.endswith(".osim")


def test_verify_runs_verify_problems_forward_check(source, exe, tmp_path):
    """verify=True gives `musco verify --problem`'s report: the same JSON but for the solution
    file it names (none here) and the simulation's wall-clock seconds."""
    import json

    problem = source / "examples" / "pendulum_swing_up_solve.toml"
    subprocess.run([exe, "solve", str(problem), "--output", str(tmp_path / "cli.sto"), "--quiet"],
                   check=True, capture_output=True)
    subprocess.run([exe, "verify", "--problem", str(problem), "--solution",
                    str(tmp_path / "cli.sto"), "--output", str(tmp_path / "cli.json")],
                   check=True, capture_output=True)
    solution = musco.solve(problem, verify=True)
    report = solution.verification
    assert isinstance(report, musco.DriftReport) and report.passed
    cli = json.loads((tmp_path / "cli.json").read_text())
    assert report.report["solution"] == ""
    cli["solution"] = ""
    for r in (cli, report.report):
        assert r["forward"].pop("seconds") > 0
    assert report.report == cli
    assert musco.solve(problem).verification is None
    with pytest.raises(musco.InputError, match="drift-tolerance"):
        musco.solve(problem, verify=True, drift_tolerance=0)
