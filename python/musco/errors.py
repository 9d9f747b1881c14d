"""The exceptions musco raises.

- ``MuscoError``: anything musco cannot do (base class of the others).
- ``InputError``: the input is wrong (a file, a column, an option); ``.file``, ``.line`` and
  ``.element`` say where ("" or 0 when not known), and the message what was expected.
- ``SolverError``: Ipopt did not converge; ``.solution`` is the last iterate (a
  ``musco.Solution`` with ``success == False``), ``.status`` Ipopt's status name.
"""


class MuscoError(RuntimeError):
    """An error reported by musco's library."""


class InputError(MuscoError, ValueError):
    """Bad input: the message names the file, the line or element and what was expected."""

    def __init__(self, message, file="", line=0, element=""):
        super().__init__(message)
        self.file = file
        self.line = line
        self.element = element


class SolverError(MuscoError):
    """A solve that did not succeed. ``.solution`` holds the last iterate."""

    def __init__(self, message, solution=None):
        super().__init__(message)
        self.solution = solution
        self.status = solution.status if solution is not None else ""


def raise_if_failed(solution, failure_message, raise_on_failure):
    """Raises SolverError with the command line's failure message, reworded for Python (the last
    iterate is the error's ``.solution``), when the solve failed and the caller asked for it."""
    if solution.success or not raise_on_failure:
        return
    raise SolverError(failure_message.replace(
        "the last iterate was written with success=false",
        "the last iterate is attached as the error's .solution (success=False)"), solution)
