"""``musco.inverse``: the muscle redundancy problem (``musco inverse``) from Python."""

import logging
import os
import tempfile
import tomllib

import pandas as pd

from . import _musco, tables
from .errors import raise_if_failed
from .model import Model
from .solution import Solution

log = logging.getLogger("musco")

# The keyword arguments of inverse(): the command line's long options, '-' as '_'.
INVERSE_OPTIONS = (
    "model", "kinematics", "external_loads", "actuators", "function_based_paths",
    "remove_muscles", "t0", "t1", "mesh_interval", "transcription", "filter",
    "allow_extra_columns", "weld", "tendon", "ignore_passive", "active_width_scale",
    "fiber_damping", "reserves", "reserves_all_coordinates", "reserve_bound", "reserves_weight",
    "minimize_activations", "tolerance", "constraint_tolerance", "max_iterations", "max_time",
    "objective_scaling", "ipopt_option", "initial_guess", "emg", "emg_map", "emg_mode", "emg_weight", "emg_band",
    "emg_scale_bounds", "emg_filter",
)
_PATHS = ("model", "kinematics", "external_loads", "actuators", "function_based_paths", "emg")


def _emg_map_entries(emg_map):
    """``emg_map`` as the command line's CHANNEL=MUSCLE[+MUSCLE...] entries: a dict of channel
    to muscle name or list of names (a setup file's [emg-map] table), or such entries."""
    if isinstance(emg_map, dict):
        return [f"{channel}=" + (muscles if isinstance(muscles, str) else "+".join(muscles))
                for channel, muscles in emg_map.items()]
    return [emg_map] if isinstance(emg_map, str) else list(emg_map)


def read_setup(path):
    """The options of a setup file (``examples/*.toml``) as ``musco.inverse`` keyword arguments:
    keys with '_' for '-', relative paths made relative to the file, as the command line does."""
    with open(path, "rb") as f:
        raw = tomllib.load(f)
    base = os.path.dirname(os.path.abspath(path))
    options = {}
    for key, value in raw.items():
        name = key.replace("-", "_")
        if name in _PATHS and isinstance(value, str) and not os.path.isabs(value):
            value = os.path.normpath(os.path.join(base, value))
        options[name] = value
    return options


def _log_progress(info):
    log.info("iter %4d%s objective %.8e  inf_pr %.2e  inf_du %.2e", info["iteration"],
             "r" if info["restoration"] else " ", info["objective"],
             info["primal_infeasibility"], info["dual_infeasibility"])


def _model_and_data_options(model, kinematics, options, known, paths, scratch):
    """The compiled module's option dict for a problem on `model` (a Model, whose edits come
    first, or an .osim path) and `kinematics` (a path, or a DataFrame written to `scratch`);
    TypeError for an option not in `known`. Shared by inverse() and track()."""
    unknown = sorted(set(options) - set(known))
    if unknown:
        raise TypeError(f"unknown option(s) {', '.join(unknown)}; expected one of "
                        f"{', '.join(known)}")
    if isinstance(options.get("weld"), str):
        options["weld"] = [options["weld"]]
    if isinstance(model, Model):
        merged = model.inverse_options()
        merged["weld"] = merged.get("weld", []) + list(options.pop("weld", []))
        merged.update(options)
        options = merged
    else:
        options["model"] = os.fspath(model)
    for key in paths:
        if options.get(key) is not None:
            options[key] = os.fspath(options[key])
    if isinstance(kinematics, pd.DataFrame):
        path = os.path.join(scratch, "kinematics.sto")
        tables.write_table(kinematics, path)
        options["kinematics"] = path
    else:
        options["kinematics"] = os.fspath(kinematics)
    return options


def _options(model, kinematics, options, scratch):
    """The compiled module's option dict for inverse() arguments."""
    if options.get("emg_map") is not None:
        options["emg_map"] = _emg_map_entries(options["emg_map"])
    return _model_and_data_options(model, kinematics, options, INVERSE_OPTIONS, _PATHS, scratch)


def prepare(model, kinematics, **options):
    """Loads and precomputes an inverse problem without solving it (the handle verify uses)."""
    with tempfile.TemporaryDirectory(prefix="musco-") as scratch:
        return _musco.prepare_inverse(_options(model, kinematics, dict(options), scratch))


def inverse(model, kinematics, *, progress=None, raise_on_failure=True, **options):
    """Solves the muscle redundancy problem with prescribed kinematics (MocoInverse's problem)
    by direct collocation, as ``musco inverse`` does, and returns a ``musco.Solution``.

    ``model``: a ``musco.Model`` or an .osim path. ``kinematics``: a coordinates table path
    (.mot/.sto) or a DataFrame (as ``musco.read_table`` returns; written to a temporary STO
    file, an exact round trip, and read like a file). Keyword arguments mirror the command
    line's long options: ``external_loads`` (path), ``t0``, ``t1`` (s), ``mesh_interval``
    (s, default 0.02), ``transcription`` ("hermite-simpson" | "trapezoidal"), ``filter`` (Hz),
    ``allow_extra_columns``, ``weld`` (joint names), ``tendon`` ("model" | "rigid" |
    "implicit"), ``ignore_passive``, ``active_width_scale``, ``fiber_damping``, ``reserves``
    (optimal force, N·m or N), ``reserve_bound``, ``reserves_weight``, ``minimize_activations``,
    ``tolerance``, ``constraint_tolerance``, ``max_iterations``, ``max_time`` (s),
    ``objective_scaling``, ``ipopt_option`` (a list of "NAME=VALUE" Ipopt options, set after
    musco's own: docs/cli.md), ``initial_guess`` ("bounds" | "static-optimization"), and
    ``actuators``, ``function_based_paths`` (paths); EMG (docs/emg.md): ``emg`` (path),
    ``emg_map`` (dict channel → muscle or muscles, or "CHANNEL=M+M" entries), ``emg_mode``
    ("track" | "bound"), ``emg_weight``, ``emg_band``, ``emg_scale_bounds`` ([lower, upper]),
    ``emg_filter`` (Hz, -1: none). See ``musco inverse --help``.

    ``progress``: called after every Ipopt iteration with a dict (iteration, objective,
    primal_infeasibility, dual_infeasibility, barrier_parameter, restoration); every iteration
    is also logged at INFO level on the ``musco`` logger. An exception raised by ``progress``,
    or Ctrl-C (KeyboardInterrupt), stops the solve and propagates.

    The GIL is released while loading and solving: trials run in parallel from a thread pool.
    Raises ``musco.InputError`` on bad input and ``musco.SolverError`` (with ``.solution``,
    the last iterate) when Ipopt does not succeed, unless ``raise_on_failure=False``.
    """
    def on_iteration(info):
        _log_progress(info)
        if progress is not None:
            progress(info)

    with tempfile.TemporaryDirectory(prefix="musco-") as scratch:
        case = _musco.prepare_inverse(_options(model, kinematics, options, scratch))
        for note in case.notes:
            log.info("%s", note)
        run = _musco.solve_inverse(case, on_iteration)
    solution = Solution(tables.dict_to_frame(run.solution_table()),
                        outputs=tables.dict_to_frame(run.outputs_table()), notes=case.notes,
                        force_balance_residuals=run.force_balance_residuals(), case=case)
    raise_if_failed(solution, run.failure_message(), raise_on_failure)
    return solution
