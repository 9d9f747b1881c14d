"""musco: muscle redundancy by direct collocation, from Python.

    import musco
    model = musco.Model("models/rajagopal18/subject_walk_armless_18musc.osim")
    solution = musco.inverse(model, "coordinates.mot", external_loads="grf.xml", t0=0.45, t1=1.0)
    solution.states, solution.controls, solution.outputs   # pandas DataFrames indexed by time (s)

Tables: ``read_table``, ``write_table``. Models: ``Model``. Problems: ``inverse``, ``static_optimization``, ``solve``, ``track``, ``calibrate`` (and
``read_setup`` for the bundled ``examples/*.toml``). Checks: ``verify``. Errors: ``InputError``, ``SolverError``,
``MuscoError``. See docs/python.md.
"""

from . import _musco
from .calibrate import Calibration, calibrate
from .errors import InputError, MuscoError, SolverError
from .inverse import inverse, read_setup
from .model import Model
from .solution import Solution
from .solve import solve
from .static_optimization import StaticOptimizationResult, static_optimization
from .track import track
from .tables import format_table, read_table, write_table
from .verify import DriftReport, VerifyReport, verify

__version__ = _musco.__version__

__all__ = [
    "Calibration", "DriftReport", "InputError", "Model", "calibrate", "MuscoError", "Solution", "SolverError", "format_table", "inverse",
    "read_setup", "read_table", "solve", "static_optimization", "StaticOptimizationResult", "track", "verify", "VerifyReport", "write_table",
]
