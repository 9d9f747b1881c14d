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
