"""``musco.solve``: a general optimal control problem from a problem file (``musco solve``)."""

import os

from . import _musco, tables
from .errors import raise_if_failed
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
    raise_if_failed(solution, raw["failure"], raise_on_failure)
    return solution
