"""musco.calibrate runs `musco calibrate`'s problem: the same estimates table and calibrated model
byte for byte, the same trial solutions; a bad manifest is an InputError naming its line; a
failed solve is a SolverError carrying the result, and writes nothing."""

import subprocess
import time

import pytest

import musco
from conftest import without_duration


def test_gait_example_equals_the_cli(source, exe, tmp_path):
    manifest = source / "examples" / "gait10dof18musc_calibrate.toml"
    (tmp_path / "cli").mkdir()
    subprocess.run([exe, "calibrate", str(manifest), "--output-model",
                    str(tmp_path / "cli" / "cal.osim"), "--solutions", str(tmp_path / "cli"),
                    "--quiet"], check=True, capture_output=True)
    iterations = []
    result = musco.calibrate(manifest, progress=lambda info: iterations.append(info["iteration"]))
    assert result.success and iterations
    assert list(result.solutions) == ["first_half", "second_half"]
    assert len(result.estimates) == 18
    assert set(result.estimates["parameter"]) == {"optimal_fiber_length", "tendon_slack_length"}
    assert result.estimates["identifiable"].dtype == bool
    (tmp_path / "py").mkdir()
    result.write(tmp_path / "py" / "cal.osim", solutions=tmp_path / "py")
    for name in ("cal.osim", "cal_estimates.tsv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    for trial in ("first_half", "second_half"):
        assert without_duration((tmp_path / "py" / f"{trial}.sto").read_text()) == \
            without_duration((tmp_path / "cli" / f"{trial}.sto").read_text())
    # The input model is never overwritten.
    with pytest.raises(ValueError, match="is the input model"):
        result.write(result.model)


def test_bad_manifest_names_its_line(source, tmp_path):
    text = (source / "examples" / "gait10dof18musc_calibrate.toml").read_text()
    text = text.replace("regularization = 0.001", "regularisation = 0.001")
    (tmp_path / "bad.toml").write_text(text.replace('"../', f'"{source}/').replace(
        '"gait10dof18musc_reserves', f'"{source}/examples/gait10dof18musc_reserves'))
    with pytest.raises(musco.InputError) as info:
        musco.calibrate(tmp_path / "bad.toml")
    assert "bad.toml" in str(info.value) and "regularisation" in str(info.value)


def test_a_failed_solve_raises_with_the_result_and_writes_nothing(source, tmp_path):
    text = (source / "examples" / "gait10dof18musc_calibrate.toml").read_text()
    text = text.replace("tolerance = 1e-6", "tolerance = 1e-6\nmax-iterations = 2")
    (tmp_path / "short.toml").write_text(text.replace('"../', f'"{source}/').replace(
        '"gait10dof18musc_reserves', f'"{source}/examples/gait10dof18musc_reserves'))
    with pytest.raises(musco.SolverError, match="no calibrated model") as info:
        musco.calibrate(tmp_path / "short.toml")
    failed = info.value.calibration
    assert not failed.success and failed.model_text == ""
    assert list(failed.solutions) == ["first_half", "second_half"]
    with pytest.raises(ValueError, match="failed"):
        failed.write(tmp_path / "cal.osim")
    assert not (tmp_path / "cal.osim").exists()
    assert not musco.calibrate(tmp_path / "short.toml", raise_on_failure=False).success


def test_max_time_bounds_both_phases_together(source, tmp_path):
    """--max-time (here 6 s) is the whole calibration's: phase 1 is held 3 s at its first
    iteration and still succeeds; phase 2, held at its first iteration until 7 s have passed,
    then stops on the wall clock. (With the limit per phase, phase 2 would have had 6 s of its
    own and converged.)"""
    text = (source / "examples" / "gait10dof18musc_calibrate.toml").read_text()
    text = text.replace("tolerance = 1e-6", "tolerance = 1e-6\nmax-time = 6")
    (tmp_path / "timed.toml").write_text(text.replace('"../', f'"{source}/').replace(
        '"gait10dof18musc_reserves', f'"{source}/examples/gait10dof18musc_reserves'))
    starts = []
    begin = time.monotonic()

    def hold(info):
        if info["iteration"] != 0:
            return
        starts.append(time.monotonic() - begin)
        time.sleep(3.0 if len(starts) == 1 else max(0.0, 7.0 - (time.monotonic() - begin)))

    result = musco.calibrate(tmp_path / "timed.toml", progress=hold, raise_on_failure=False)
    assert len(starts) == 2, "phase 1 did not finish within the limit"
    assert not result.success
    assert "Maximum_WallTime_Exceeded" in result.summary
