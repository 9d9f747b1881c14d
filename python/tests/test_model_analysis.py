"""Model.inverse_dynamics and Model.geometry give the files `musco id` and `musco geometry`
write, bit for bit."""

import subprocess

import pytest

import musco

GAIT = "models/gait10dof18musc/subject01.osim"
IK = "data/gait10dof18musc/subject01_walk_IK.mot"
GRF = "data/gait10dof18musc/subject01_walk_grf.xml"


def test_inverse_dynamics_equals_musco_id(source, exe, tmp_path):
    subprocess.run([exe, "id", "--model", str(source / GAIT), "--kinematics", str(source / IK),
                    "--external-loads", str(source / GRF), "--filter", "6", "--t0", "0.6",
                    "--t1", "1.4", "--output", str(tmp_path / "cli.sto"), "--quiet"],
                   check=True, capture_output=True)
    tau = musco.Model(source / GAIT).inverse_dynamics(source / IK, external_loads=source / GRF,
                                                       filter=6, t0=0.6, t1=1.4)
    assert all(c.endswith(("_moment", "_force")) for c in tau.columns)
    musco.write_table(tau, tmp_path / "py.sto")
    assert (tmp_path / "py.sto").read_bytes() == (tmp_path / "cli.sto").read_bytes()


def test_geometry_equals_musco_geometry(source, exe, tmp_path):
    subprocess.run([exe, "geometry", "--model", str(source / GAIT), "--kinematics",
                    str(source / IK), "--output", str(tmp_path / "cli_l.sto"), "--moment-arms",
                    str(tmp_path / "cli_r.sto"), "--quiet"], check=True, capture_output=True)
    model = musco.Model(source / GAIT)
    lengths, arms = model.geometry(musco.read_table(source / IK))
    assert list(lengths.columns) == [f"/forceset/{m}|length" for m in model.muscles.index]
    musco.write_table(lengths, tmp_path / "py_l.sto")
    musco.write_table(arms, tmp_path / "py_r.sto")
    assert (tmp_path / "py_l.sto").read_bytes() == (tmp_path / "cli_l.sto").read_bytes()
    assert (tmp_path / "py_r.sto").read_bytes() == (tmp_path / "cli_r.sto").read_bytes()
    assert model.geometry(source / IK, moment_arms=False)[1] is None


def test_bad_coordinates_name_the_column(source, tmp_path):
    ik = musco.read_table(source / IK).drop(columns=["knee_angle_r"])
    with pytest.raises(musco.InputError, match="knee_angle_r"):
        musco.Model(source / GAIT).inverse_dynamics(ik)
    with pytest.raises(musco.InputError, match="--filter"):
        musco.Model(source / GAIT).inverse_dynamics(source / IK, filter=-3)


def test_static_optimization_equals_the_cli(source, exe, tmp_path):
    subprocess.run([exe, "static-optimization", "--model", str(source / GAIT), "--kinematics",
                    str(source / IK), "--external-loads", str(source / GRF), "--filter", "6",
                    "--t0", "0.8", "--t1", "1.0", "--reserves", "10",
                    "--output-prefix", str(tmp_path / "cli"), "--quiet"],
                   check=True, capture_output=True)
    model = musco.Model(source / GAIT).add_reserves(10)
    result = musco.static_optimization(model, source / IK, external_loads=source / GRF,
                                       filter=6, t0=0.8, t1=1.0)
    assert result.converged.all() and len(result.converged) == len(result.activations)
    assert (result.residuals.abs().to_numpy() < 1e-6).all()
    result.write(tmp_path / "py")
    for suffix in ("_activation.sto", "_force.sto"):
        assert (tmp_path / f"py{suffix}").read_bytes() == (tmp_path / f"cli{suffix}").read_bytes()
