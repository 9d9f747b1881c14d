"""``musco.verify``: the forward replay of an inverse solution (``musco verify``)."""

import json

import pandas as pd

from . import _musco, tables


class VerifyReport:
    """The verification of an inverse solution by forward integration of its muscle activation
    and tendon dynamics, driven by its excitations (SUNDIALS CVODES and IDAS).

    - ``passed`` and ``failures`` (the verdict);
    - ``report``: the JSON report as a dict (``json`` its text, the file ``musco verify
      --output`` writes); ``summary``: the command line's summary text;
    - ``activations``: a DataFrame indexed by time (s) with columns (source, muscle), source
      one of ``solution``, ``cvodes``, ``idas``; ``tendon_forces`` the same for the
      normalized tendon forces (dimensionless; empty columns for rigid tendons);
    - with ``forward=True``: ``report["forward"]`` (the drift of every coordinate) and
      ``forward_failure`` ("" unless the integration stopped before the end).
    """

    def __init__(self, raw):
        self.json = raw["json"]
        self.report = json.loads(raw["json"])
        self.summary = raw["summary"]
        self.forward_failure = raw["forward_failure"]  # "" unless the simulation stopped early
        self.passed = bool(raw["pass"])
        self.failures = list(raw["failures"])
        index = pd.Index(raw["times"], name="time")
        self.activations = self._frame(raw, "activation", index)
        self.tendon_forces = self._frame(raw, "tendon_force", index)

    @staticmethod
    def _frame(raw, what, index):
        parts = {}
        for source in ("solution", "cvodes", "idas"):
            values = raw[f"{source}_{what}"]
            if values.size:
                parts[source] = pd.DataFrame(values, index=index, columns=raw["muscles"][:values.shape[1]])
        return pd.concat(parts, axis=1) if parts else pd.DataFrame(index=index)

    def write(self, path):
        """Writes the JSON report (the file ``musco verify --output`` writes)."""
        with open(path, "w") as f:
            f.write(self.json)

    def __repr__(self):
        return f"<musco.VerifyReport {'pass' if self.passed else 'FAIL'}: {len(self.failures)} failure(s)>"


class DriftReport:
    """The forward check of a full-dynamics solution (``musco.track(..., verify=True)``, as
    ``musco track --verify``): the whole model simulated from the solution's initial state with
    its controls, each state's drift from the solution judged against ``drift_tolerance``.

    - ``passed`` and ``failures`` (the verdict);
    - ``report``: the JSON report as a dict (``json`` its text, the file ``--verify`` writes but
      for its ``solution`` field, which names no file here); ``summary``: the command line's
      summary text; ``.write(path)`` writes the JSON.
    """

    def __init__(self, raw):
        self.json = raw["json"]
        self.report = json.loads(raw["json"])
        self.summary = raw["summary"]
        self.passed = bool(raw["pass"])
        self.failures = list(raw["failures"])

    def write(self, path):
        """Writes the JSON report."""
        with open(path, "w") as f:
            f.write(self.json)

    def __repr__(self):
        return f"<musco.DriftReport {'pass' if self.passed else 'FAIL'}: {len(self.failures)} failure(s)>"


def verify(solution, *, forward=False, track_gains=None, **options):
    """Verifies an inverse solution (``musco.Solution``) by forward integration.

    A solution returned by ``musco.inverse`` carries its problem; a solution read from a file
    needs the inverse options it was solved with (the keyword arguments of ``musco.inverse``:
    ``model``, ``kinematics``, ...). Returns a ``VerifyReport``; raises ``musco.InputError``
    when the solution does not belong to the problem (another window, mesh or transcription).
    ``forward=True`` adds the multibody forward simulation driven by the solution's controls
    (``--forward``: the report's "forward" section, each coordinate's drift in rad or m);
    ``track_gains=(KP, KD)`` adds PD tracking forces (N·m/rad, N·m·s/rad; ``--track-gains``).
    """
    case = solution._case if not options else None
    if case is None:
        if not options:
            raise TypeError("verify(): this solution was read from a file; pass the inverse "
                            "options it was solved with (model=..., kinematics=..., ...)")
        from .inverse import prepare
        case = prepare(**options)
    source = solution.source or "the solution"
    raw = _musco.verify_inverse(case, tables.frame_to_dict(solution.table, source),
                                forward=forward,
                                track_gains=tuple(track_gains) if track_gains else None)
    return VerifyReport(raw)
