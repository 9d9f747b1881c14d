"""Errors become Python exceptions naming the file, line or element."""

import pytest

import musco
from conftest import rajagopal18_setup


def test_missing_model_file(tmp_path):
    setup = rajagopal18_setup()
    setup["model"] = str(tmp_path / "missing.osim")
    with pytest.raises(musco.InputError) as info:
        musco.inverse(**setup)
    assert info.value.file == str(tmp_path / "missing.osim")
    assert "missing.osim" in str(info.value)


def test_kinematics_without_a_coordinate_column():
    setup = rajagopal18_setup()
    kinematics = musco.read_table(setup.pop("kinematics")).drop(columns=["knee_angle_r"])
    with pytest.raises(musco.InputError) as info:
        musco.inverse(setup.pop("model"), kinematics, **setup)
    assert "knee_angle_r" in str(info.value)
    assert info.value.file.endswith("kinematics.sto")


def test_bad_option_value_names_the_option():
    setup = rajagopal18_setup()
    setup["tendon"] = "stretchy"
    with pytest.raises(musco.InputError, match="--tendon: expected model, rigid or implicit, got 'stretchy'"):
        musco.inverse(**setup)
    with pytest.raises(TypeError, match="unknown option"):
        musco.inverse(**rajagopal18_setup(), mesh=0.1)


def test_iteration_limit_raises_solver_error_with_the_last_iterate():
    setup = rajagopal18_setup()
    setup["max_iterations"] = 3
    with pytest.raises(musco.SolverError) as info:
        musco.inverse(**setup)
    error = info.value
    assert error.status == "Maximum_Iterations_Exceeded"
    assert "max_iterations=" in str(error)
    assert error.solution is not None and not error.solution.success
    assert error.solution.iterations == 3
    assert error.solution.states.shape[0] == error.solution.table.shape[0] > 0
    # raise_on_failure=False returns the same last iterate.
    again = musco.inverse(**setup, raise_on_failure=False)
    assert not again.success
    assert again.table.equals(error.solution.table)  # values (attrs hold the wall clock)


def test_infeasible_problem_raises_solver_error(source):
    # The planar gait model without reserves cannot balance the pelvis forces with its muscles.
    with pytest.raises(musco.SolverError) as info:
        musco.inverse(source / "models" / "gait10dof18musc" / "subject01.osim",
                      source / "data" / "gait10dof18musc" / "subject01_walk_IK.mot",
                      external_loads=source / "data" / "gait10dof18musc" / "subject01_walk_grf.xml",
                      t0=0.7, t1=0.8, mesh_interval=0.05, max_iterations=200)
    assert info.value.status == "Infeasible_Problem_Detected"
    assert not info.value.solution.success
    assert "error's .solution" in str(info.value)
    assert "path 'force balance' pelvis_tx" in str(info.value)


def test_option_of_the_wrong_type_names_it():
    setup = rajagopal18_setup()
    with pytest.raises(TypeError, match=r"mesh_interval='fine': expected a number"):
        musco.inverse(**dict(setup, mesh_interval="fine"))
    with pytest.raises(TypeError, match=r"weld=\['subtalar_r', 3\]: expected a list of strings"):
        musco.inverse(**dict(setup, weld=["subtalar_r", 3]))


def test_a_solution_of_another_problem_is_an_input_error(tmp_path):
    setup = rajagopal18_setup()
    short = musco.inverse(**dict(setup, t1=0.6))
    short.write(tmp_path / "short.sto")
    rows = len(short.table)
    with pytest.raises(musco.InputError, match=f"short.sto: has {rows} rows but the problem's grid"):
        musco.verify(musco.Solution.read(tmp_path / "short.sto"), **setup)


def test_ipopt_options_apply_and_bad_ones_are_input_errors():
    setup = rajagopal18_setup()
    with pytest.raises(musco.SolverError) as info:
        musco.inverse(**setup, ipopt_option=["max_iter=2"])
    assert info.value.solution.iterations == 2
    with pytest.raises(musco.InputError, match="--ipopt-option mu_int=0.1: Ipopt has no option"):
        musco.inverse(**setup, ipopt_option=["mu_int=0.1"])
    with pytest.raises(musco.InputError, match="expected NAME=VALUE"):
        musco.inverse(**setup, ipopt_option=["mu_init"])
