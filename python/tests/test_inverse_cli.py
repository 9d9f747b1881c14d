"""musco.inverse gives the command line's solution, bit for bit (the whole file but its
solver_duration line, a wall-clock time)."""

import pickle
import subprocess

import numpy as np

import musco
from conftest import rajagopal18_setup, without_duration


def test_rajagopal18_preset_equals_the_cli(source, exe, tmp_path):
    cli_sol, cli_out = tmp_path / "cli.sto", tmp_path / "cli_outputs.sto"
    cli_verify = tmp_path / "cli_verify.json"
    subprocess.run([exe, "inverse", str(source / "examples" / "rajagopal18_inverse.toml"),
                    "--output", str(cli_sol), "--outputs", str(cli_out), "--verify",
                    str(cli_verify), "--quiet"], check=True, capture_output=True)
    solution = musco.inverse(**rajagopal18_setup())
    assert solution.success
    solution.write(tmp_path / "py.sto", outputs=tmp_path / "py_outputs.sto")
    assert without_duration((tmp_path / "py.sto").read_text()) == without_duration(cli_sol.read_text())
    assert (tmp_path / "py_outputs.sto").read_text() == cli_out.read_text()

    # musco.verify writes the report `--verify` writes.
    report = musco.verify(solution)
    report.write(tmp_path / "py_verify.json")
    assert (tmp_path / "py_verify.json").read_text() == cli_verify.read_text()
    assert report.passed == report.report["pass"]
    replay = report.activations
    assert set(replay.columns.get_level_values(0)) == {"solution", "cvodes", "idas"}
    assert replay.shape[0] == len(solution.table)

    # The pieces are the table's columns, by the header's counts.
    t = solution.table
    assert solution.states.shape[1] == int(t.attrs["num_states"])
    assert solution.controls.shape[1] == int(t.attrs["num_controls"])
    assert solution.derivatives.shape[1] == int(t.attrs["num_derivatives"])
    assert list(solution.states.columns) + list(solution.controls.columns) + list(
        solution.derivatives.columns) == list(t.columns)
    assert solution.iterations == int(t.attrs["num_iterations"]) > 0
    assert solution.objective == float(t.attrs["objective"])
    assert abs(sum(solution.objective_terms.values()) - solution.objective) <= 1e-9 * solution.objective
    assert solution.status == "Solve_Succeeded"

    # Solution.read gives the same tables back.
    back = musco.Solution.read(tmp_path / "py.sto")
    assert back.table.equals(solution.table)
    assert back.objective == solution.objective and back.iterations == solution.iterations
    assert back.states.equals(solution.states) and back.controls.equals(solution.controls)


def test_a_model_object_and_a_dataframe_give_the_same_solution(source):
    setup = rajagopal18_setup()
    reference = musco.inverse(**setup)
    model = musco.Model(setup.pop("model")).weld(*setup.pop("weld"))
    kinematics = musco.read_table(setup.pop("kinematics"))
    solution = musco.inverse(model, kinematics, **setup)
    assert np.array_equal(solution.table.to_numpy(), reference.table.to_numpy())
    assert solution.objective == reference.objective
    # Picklable (a ProcessPoolExecutor returns solutions pickled), without the problem handle.
    copy = pickle.loads(pickle.dumps(solution))
    assert copy.table.equals(solution.table) and copy.outputs.equals(solution.outputs)
    assert copy.objective_terms == solution.objective_terms
