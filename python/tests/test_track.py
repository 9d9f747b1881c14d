"""musco.track gives `musco track`'s solution file (all but its solver_duration line)."""

import subprocess

import pytest

import musco
from conftest import without_duration


def test_torque_driven_equals_the_cli(source, exe, tmp_path):
    data = source / "data" / "gait10dof18musc"
    lengths = data / "reference" / "muscle_lengths"
    subprocess.run([exe, "track", str(source / "examples" / "gait10dof_torque_track.toml"),
                    "--output", str(tmp_path / "cli.sto"), "--quiet"],
                   check=True, capture_output=True)
    iterations = []
    solution = musco.track(
        lengths / "walk_gait1018_subject01.osim", lengths / "walk_gait1018_state_reference.mot",
        remove_muscles=True, reserves=100, external_loads=data / "subject01_walk_grf.xml",
        filter=6, tracking_weight=10, track_speeds=True, t0=0.5, t1=1.0, tolerance=1e-4,
        constraint_tolerance=1e-4, progress=lambda info: iterations.append(info["iteration"]))
    assert solution.success and iterations == list(range(solution.iterations + 1))
    solution.write(tmp_path / "py.sto")
    assert without_duration((tmp_path / "py.sto").read_text()) == without_duration(
        (tmp_path / "cli.sto").read_text())
    errors = solution.tracking_errors
    assert list(errors.index[:3]) == ["pelvis_tilt", "pelvis_tx", "pelvis_ty"]
    assert errors.loc["pelvis_tx", "unit"] == "m"
    assert 0 < errors["max"].max() < 1e-3  # 0.062 cm at most (tests/track)
    assert "/jointset/ground_pelvis/pelvis_tx|tracking_error" in solution.outputs.columns


def test_bad_option_is_an_input_error(source):
    data = source / "data" / "gait10dof18musc"
    lengths = data / "reference" / "muscle_lengths"
    with pytest.raises(musco.InputError) as info:
        musco.track(lengths / "walk_gait1018_subject01.osim",
                    lengths / "walk_gait1018_state_reference.mot", dynamics="semi")
    assert "--dynamics: expected explicit or implicit" in str(info.value)
    with pytest.raises(TypeError):
        musco.track(lengths / "walk_gait1018_subject01.osim",
                    lengths / "walk_gait1018_state_reference.mot", tracking_wieght=3)


def test_verify_runs_the_commands_forward_check(source, exe, tmp_path):
    """verify=True gives `musco track --verify`'s report: the same JSON but for the solution
    file it names (none here) and the simulation's wall-clock seconds. (Open loop, this
    torque-driven gait falls before the end: both say so.)"""
    import json

    data = source / "data" / "gait10dof18musc"
    lengths = data / "reference" / "muscle_lengths"
    subprocess.run([exe, "track", str(source / "examples" / "gait10dof_torque_track.toml"),
                    "--output", str(tmp_path / "cli.sto"), "--verify", str(tmp_path / "cli.json"),
                    "--quiet"], capture_output=True)
    solution = musco.track(
        lengths / "walk_gait1018_subject01.osim", lengths / "walk_gait1018_state_reference.mot",
        remove_muscles=True, reserves=100, external_loads=data / "subject01_walk_grf.xml",
        filter=6, tracking_weight=10, track_speeds=True, t0=0.5, t1=1.0, tolerance=1e-4,
        constraint_tolerance=1e-4, verify=True)
    report = solution.verification
    assert isinstance(report, musco.DriftReport)
    cli = json.loads((tmp_path / "cli.json").read_text())
    assert cli["solution"] == str(tmp_path / "cli.sto") and report.report["solution"] == ""
    cli["solution"] = ""
    for r in (cli, report.report):
        assert r["forward"].pop("seconds") > 0
    assert report.report == cli
    assert report.passed == cli["pass"] and report.failures == cli["failures"]
    assert "forward" in report.report and report.summary
    report.write(tmp_path / "py.json")
    assert json.loads((tmp_path / "py.json").read_text())["failures"] == report.failures
    # Without verify there is no report; a bad tolerance is refused before solving.
    with pytest.raises(musco.InputError, match="drift-tolerance"):
        musco.track(lengths / "walk_gait1018_subject01.osim",
                    lengths / "walk_gait1018_state_reference.mot", verify=True,
                    drift_tolerance=-1)
