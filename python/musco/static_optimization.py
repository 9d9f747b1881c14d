"""``musco.static_optimization``: OpenSim's Static Optimization, frame by frame."""

import os

import pandas as pd

from . import _musco, tables
from .model import Model, _coordinates


class StaticOptimizationResult:
    """Per-frame results. ``activations`` and ``forces``: the tables ``musco
    static-optimization`` writes (``<prefix>_activation.sto``, ``<prefix>_force.sto``; forces in
    N, actuators in N·m or N), DataFrames indexed by time (s). ``residuals`` and ``net_forces``:
    per balanced coordinate (N·m or N). ``converged``, ``balanced``, ``iterations``,
    ``solver_status``: per frame (Series indexed by time). ``seconds``: wall time of the frames."""

    def __init__(self, raw):
        self.activations = tables.dict_to_frame(raw["activations"])
        self.forces = tables.dict_to_frame(raw["forces"])
        index = pd.Index(raw["times"], name="time")
        self.residuals = pd.DataFrame(raw["residuals"], index=index, columns=raw["coordinates"])
        self.net_forces = pd.DataFrame(raw["net_forces"], index=index, columns=raw["coordinates"])
        self.converged = pd.Series(raw["converged"], index=index, name="converged")
        self.balanced = pd.Series(raw["balanced"], index=index, name="balanced")
        self.iterations = pd.Series(raw["iterations"], index=index, name="iterations")
        self.solver_status = pd.Series(raw["solver_status"], index=index, name="solver_status")
        self.seconds = raw["seconds"]

    def write(self, prefix):
        """Writes ``<prefix>_activation.sto`` and ``<prefix>_force.sto`` as the command does."""
        tables.write_table(self.activations, f"{prefix}_activation.sto")
        tables.write_table(self.forces, f"{prefix}_force.sto")

    def __repr__(self):
        return (f"<musco.StaticOptimizationResult {len(self.converged)} frames, "
                f"{int(self.converged.sum())} converged>")


def static_optimization(model, kinematics, *, external_loads=None, filter=None, t0=None,
                        t1=None, step_interval=1, exponent=2.0, physiology=True, solver="exact",
                        convergence_tolerance=1e-4, max_iterations=100, threads=0,
                        max_time=None, allow_extra_columns=False):
    """Static optimization as OpenSim's tool (``musco static-optimization``): per frame,
    minimise Σ aᵖ (``exponent`` p) subject to the equations of motion, with the muscles'
    force–length–velocity (``physiology``) or their maximum isometric forces only.

    ``model``: a ``musco.Model`` (with its welds and reserves) or an .osim path;
    ``kinematics``: a coordinates table path or DataFrame; ``external_loads``: an
    ExternalLoads .xml; ``filter`` (Hz), ``t0``/``t1`` (s), ``step_interval`` (rows);
    ``solver``: "exact" or "opensim-ipopt"; ``max_time`` (s). The GIL is released.
    """
    if not isinstance(model, Model):
        model = Model(model)
    raw = _musco.static_optimization(
        model._loaded, _coordinates(kinematics),
        external_loads=os.fspath(external_loads) if external_loads else "",
        filter=-1.0 if filter is None else float(filter), t0=t0, t1=t1,
        step_interval=step_interval, exponent=exponent, physiology=physiology, solver=solver,
        convergence_tolerance=convergence_tolerance, max_iterations=max_iterations,
        threads=threads, max_time=max_time, allow_extra_columns=allow_extra_columns)
    return StaticOptimizationResult(raw)
