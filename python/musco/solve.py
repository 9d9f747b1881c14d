"""``musco.solve``: a general optimal control problem from a problem file (``musco solve``)."""

import os

from . import _musco, tables
from .errors import raise_if_failed
from .inverse import _log_progress
from .solution import Solution
from .verify import DriftReport


def solve(problem_file, *, progress=None, raise_on_failure=True, verify=False, track_gains=None,
          drift_tolerance=0.02):
    """Solves the problem a ``musco solve`` problem file (.toml, docs/solve.md) describes and
    returns a ``musco.Solution`` (the table ``musco solve`` writes: states, controls,
    multipliers, parameters in the header's counts; ``.write(path)`` writes that file; the
    file's own ``[output]`` is not written). ``progress``, Ctrl-C and errors as for
    ``musco.inverse``: ``musco.InputError`` for a bad file, ``musco.SolverError`` (with the last
    iterate as ``.solution``) when Ipopt does not succeed, unless ``raise_on_failure=False``.

    ``verify=True`` (or ``track_gains=(KP, KD)``) also runs ``musco verify --problem``'s forward
    check (the whole model from the solution's initial state with its controls, each state's
    drift judged against ``drift_tolerance``): ``solution.verification``, a
    ``musco.DriftReport`` (None otherwise); a failed check does not raise."""

    def on_iteration(info):
        _log_progress(info)
        if progress is not None:
            progress(info)

    gains = None if track_gains is None else tuple(float(g) for g in track_gains)
    raw = _musco.solve_problem(os.fspath(problem_file), on_iteration, bool(verify),
                               float(drift_tolerance), gains)
    solution = Solution(tables.dict_to_frame(raw["table"]), notes=raw["notes"])
    solution.verification = DriftReport(raw["verification"]) if "verification" in raw else None
    raise_if_failed(solution, raw["failure"], raise_on_failure)
    return solution
