"""``musco.calibrate``: muscle parameters estimated from several trials of one subject
(``musco calibrate``, docs/calibrate.md) from Python."""

import io
import os
import tempfile

import pandas as pd

from . import _musco, tables
from .errors import SolverError
from .inverse import _log_progress
from .solution import Solution


def _write_atomically(path, text):
    """Writes ``text`` to ``path`` whole or not at all (a temporary file in the same folder,
    renamed over it), as the command line writes its outputs."""
    folder = os.path.dirname(os.path.abspath(path))
    handle, scratch = tempfile.mkstemp(prefix=".musco-", dir=folder)
    try:
        with os.fdopen(handle, "w", encoding="utf-8", newline="") as f:
            f.write(text)
        os.replace(scratch, path)
    except BaseException:
        if os.path.exists(scratch):
            os.remove(scratch)
        raise


class Calibration:
    """The result of ``musco.calibrate``.

    - ``estimates``: DataFrame, one row per estimated parameter (the TSV ``musco calibrate``
      writes: ``muscle``, ``parameter``, ``nominal``, ``estimate``, ``scale``,
      ``change_percent``, ``identifiable`` (bool), ``reason`` and the sensitivities);
    - ``model_text``: the calibrated ``.osim`` (the input model with only the estimated
      properties rewritten), ``""`` when the solve failed; ``model``: the input model's path;
    - ``solutions``: dict of trial name to ``musco.Solution`` (musco inverse's layout);
    - ``success``, ``summary`` (the lines the command prints), ``failure`` (why it failed).
    """

    def __init__(self, raw):
        self.success = raw["success"]
        self.summary = raw["summary"]
        self.failure = raw["failure"]
        self.model = raw["model"]
        self.model_text = raw["calibrated_model"]
        self._estimates_text = raw["estimates"]
        self.estimates = pd.read_csv(io.StringIO(raw["estimates"]), sep="\t",
                                     keep_default_na=False)
        self.estimates["identifiable"] = self.estimates["identifiable"] == "yes"
        self.solutions = {name: Solution(tables.dict_to_frame(table))
                          for name, table in raw["solutions"]}

    def write(self, output_model, estimates=None, solutions=None):
        """Writes the calibrated model, the estimates TSV (default
        ``<output_model stem>_estimates.tsv``) and, if ``solutions`` is a folder, each trial's
        ``<trial>.sto``: the files ``musco calibrate`` writes. Refuses (``ValueError``) a failed
        calibration or ``output_model`` being the input model."""
        if not self.success:
            raise ValueError("the calibration failed: no calibrated model to write")
        if os.path.exists(output_model) and os.path.samefile(output_model, self.model):
            raise ValueError(f"output_model: '{output_model}' is the input model; write the "
                             "calibrated model to another file")
        if estimates is None:
            stem = os.path.splitext(os.fspath(output_model))[0]
            estimates = stem + "_estimates.tsv"
        _write_atomically(output_model, self.model_text)
        _write_atomically(estimates, self._estimates_text)
        if solutions is not None:
            for name, solution in self.solutions.items():
                solution.write(os.path.join(solutions, name + ".sto"))

    def __repr__(self):
        return (f"<musco.Calibration {len(self.estimates)} parameters, "
                f"{len(self.solutions)} trials, {'success' if self.success else 'FAILED'}>")


def calibrate(manifest, *, progress=None, raise_on_failure=True):
    """Estimates the muscle parameters a ``musco calibrate`` manifest (.toml, docs/calibrate.md)
    names from its trials, in one problem, and returns a ``musco.Calibration`` (its
    ``.write(output_model)`` writes what the command writes). ``progress``, Ctrl-C and errors as
    for ``musco.inverse``: ``musco.InputError`` for a bad manifest, ``musco.SolverError`` (with
    the ``Calibration`` as ``.calibration`` and no model text) when Ipopt does not succeed,
    unless ``raise_on_failure=False``."""

    def on_iteration(info):
        _log_progress(info)
        if progress is not None:
            progress(info)

    result = Calibration(_musco.calibrate_manifest(os.fspath(manifest), on_iteration))
    if not result.success and raise_on_failure:
        error = SolverError(result.failure + "\nno calibrated model or estimates were written")
        error.calibration = result
        raise error
    return result
