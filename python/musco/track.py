"""``musco.track``: joint-kinematics tracking with real dynamics (``musco track``, MocoTrack's
problem) from Python."""

import os
import tempfile

import pandas as pd

from . import _musco, tables
from .errors import raise_if_failed
from .inverse import _log_progress, _model_and_data_options, log
from .solution import Solution
from .verify import DriftReport

# The keyword arguments of track(): the command line's long options, '-' as '_'.
TRACK_OPTIONS = (
    "external_loads", "actuators", "function_based_paths", "remove_muscles", "t0", "t1",
    "mesh_interval", "transcription", "filter", "allow_extra_columns", "weld", "tendon",
    "ignore_passive", "active_width_scale", "fiber_damping", "reserves",
    "reserves_all_coordinates", "reserve_bound", "minimize_activations", "tolerance",
    "constraint_tolerance", "max_iterations", "max_time", "objective_scaling", "ipopt_option",
    "tracking_weight",
    "weights", "track_speeds", "control_weight", "implicit_derivative_weight", "dynamics",
    "hessian", "initial_guess", "verify", "drift_tolerance", "track_gains",
)
_PATHS = ("external_loads", "actuators", "function_based_paths")


def track(model, states_reference, *, progress=None, raise_on_failure=True, **options):
    """Tracks the coordinates of ``states_reference`` with the model's full dynamics, as
    ``musco track`` does, and returns a ``musco.Solution`` (q and u as states; ``.outputs``
    the derived quantities of ``--outputs``; ``.tracking_errors`` a DataFrame per coordinate
    of the RMS and largest |q − q_ref| in rad or m).

    ``model``: a ``musco.Model`` or an .osim path. ``states_reference``: a coordinates table path
    or a DataFrame. Keyword arguments mirror the command line's long options (see
    ``musco track --help``, docs/track.md): ``tracking_weight`` [1], ``weights`` (dict of state
    path or coordinate name to weight), ``track_speeds``, ``control_weight`` [0.001],
    ``implicit_derivative_weight`` [1e-5], ``minimize_activations``, ``dynamics``
    ("explicit" | "implicit"), ``hessian`` ("exact-analytic" | "limited-memory" | "exact"),
    ``initial_guess`` ("bounds" | "reference" | "inverse" | a solution file), ``remove_muscles``
    (True for all, or a list of names), ``reserves``, ``reserve_bound``, ``external_loads``,
    ``filter``, ``t0``, ``t1``, ``mesh_interval``, ``tolerance`` [0.01], ``constraint_tolerance``
    [0.01], and the muscle options of ``musco.inverse``. ``progress``, Ctrl-C, the GIL and the
    errors as for ``musco.inverse``.

    ``verify=True`` (or ``track_gains=(KP, KD)``) also runs ``musco track --verify``'s forward
    check: the whole model simulated from the solution's initial state with its controls (with
    tracking gains, if given), each state's drift judged against ``drift_tolerance`` [0.02];
    the result is ``solution.verification``, a ``musco.DriftReport`` (None otherwise). A failed
    check does not raise: read ``.verification.passed``.
    """
    options = dict(options)
    options.setdefault("tolerance", 1e-2)  # MocoTrack's, as the command's defaults
    options.setdefault("constraint_tolerance", 1e-2)
    if options.get("remove_muscles") is True:
        options["remove_all_muscles"] = True
        del options["remove_muscles"]
    elif options.get("remove_muscles") is False:
        del options["remove_muscles"]
    if isinstance(options.get("weights"), dict):
        options["weights"] = [(str(k), float(v)) for k, v in options["weights"].items()]
    if options.get("track_gains") is not None:
        options["track_gains"] = tuple(float(g) for g in options["track_gains"])
    if options.get("initial_guess") not in (None, "bounds", "reference", "inverse"):
        options["initial_guess"] = os.fspath(options["initial_guess"])

    def on_iteration(info):
        _log_progress(info)
        if progress is not None:
            progress(info)

    with tempfile.TemporaryDirectory(prefix="musco-") as scratch:
        known = TRACK_OPTIONS + ("remove_all_muscles",)
        options = _model_and_data_options(model, states_reference, options, known, _PATHS,
                                          scratch)
        raw = _musco.track_problem(options, on_iteration)
    for note in raw["notes"]:
        log.info("%s", note)
    solution = Solution(tables.dict_to_frame(raw["table"]),
                        outputs=tables.dict_to_frame(raw["outputs"]), notes=raw["notes"])
    solution.tracking_errors = pd.DataFrame(
        [(rms, worst, "rad" if rotational else "m") for _, rotational, rms, worst in
         raw["tracking_errors"]],
        index=[name for name, *_ in raw["tracking_errors"]], columns=["rms", "max", "unit"])
    solution.verification = DriftReport(raw["verification"]) if "verification" in raw else None
    raise_if_failed(solution, raw["failure"], raise_on_failure)
    return solution
