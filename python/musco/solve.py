"""``musco.solve``: a general optimal control problem from a problem file (``musco solve``)."""

import os

from . import _musco, tables
from .errors import SolverError
from .inverse import _log_progress
from .solution import Solution


def solve(problem_file, *, progress=None, raise_on_failure=True):
    """Solves the problem a ``musco solve`` problem file (.toml, docs/solve.md) describes and
    returns a ``musco.Solution`` (the table ``musco solve`` writes: states, controls,
    multipliers, parameters in the header's counts; ``.write(path)`` writes that file; the
    file's own ``[output]`` is not written). ``progress``, Ctrl-C and errors as for
    ``musco.inverse``: ``musco.InputError`` for a bad file, ``musco.SolverError`` (with the last
    iterate as ``.solution``) when Ipopt does not succeed, unless ``raise_on_failure=False``."""

    def on_iteration(info):
        _log_progress(info)
        if progress is not None:
            progress(info)

    raw = _musco.solve_problem(os.fspath(problem_file), on_iteration)
    solution = Solution(tables.dict_to_frame(raw["table"]), notes=raw["notes"])
    if not solution.success and raise_on_failure:
        message = raw["failure"].replace(
            "the last iterate was written with success=false",
            "the last iterate is attached as the error's .solution (success=False)")
        raise SolverError(message, solution)
    return solution
