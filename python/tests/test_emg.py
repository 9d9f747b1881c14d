"""musco.inverse with EMG (docs/emg.md): the setup file's [emg-map] table as a dict, the scale
factors in Solution.parameters equal to the command line's header."""

import subprocess

import musco
from musco import tables


def test_emg_tracking_equals_the_cli(source, exe, tmp_path):
    setup = source / "examples" / "rajagopal80_emg_inverse.toml"
    cli_sol = tmp_path / "cli.sto"
    subprocess.run([exe, "inverse", str(setup), "--t1", "1.05", "--output", str(cli_sol),
                    "--quiet"], check=True, capture_output=True)
    options = musco.read_setup(setup)
    assert isinstance(options["emg_map"], dict)
    options["t1"] = 1.05
    solution = musco.inverse(**options)
    assert solution.success
    assert len(solution.parameters) == 10
    header = tables.read_table(cli_sol).attrs
    for name, value in solution.parameters.items():
        assert name.startswith("emg_scale_")
        assert float(header[name]) == value
