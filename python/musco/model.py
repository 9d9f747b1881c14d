"""OpenSim models (.osim) as musco reads them."""

import os

import pandas as pd

from . import _musco, tables


class Model:
    """An OpenSim model read by musco's own reader, with optional edits.

    ``Model(path)``; the edits return a new Model and are applied in ``musco inverse``'s order
    whatever order they were called in: function-based paths, removed muscles, extra actuators,
    welds, reserves. Passed to ``musco.inverse``, a Model becomes the options ``model``,
    ``function_based_paths``, ``remove_muscles``, ``actuators``, ``weld`` and ``reserves...``.

    Tables (DataFrames indexed by name): ``bodies`` (mass in kg, mass_center in m, inertia in
    kg·m² as xx yy zz xy xz yz), ``joints``, ``coordinates`` (default_value and range in rad or
    m), ``muscles`` (max_isometric_force N, optimal_fiber_length and tendon_slack_length m,
    pennation_angle_at_optimal rad, max_contraction_velocity l_opt/s, time constants s),
    ``actuators`` (optimal_force N·m or N).
    """

    def __init__(self, path, *, function_based_paths=None, remove_muscles=(), actuators=None,
                 weld=(), reserves=None, reserve_bound=None, reserves_all_coordinates=False):
        self.path = os.fspath(path)
        self.edits = {
            "function_based_paths": os.fspath(function_based_paths) if function_based_paths else None,
            "remove_muscles": list(remove_muscles),
            "actuators": os.fspath(actuators) if actuators else None,
            "weld": list(weld),
            "reserves": reserves,
            "reserve_bound": reserve_bound,
            "reserves_all_coordinates": bool(reserves_all_coordinates),
        }
        if reserves is not None and not reserves > 0:
            raise ValueError(f"reserves={reserves}: expected a positive optimal force (N·m or N)")
        self._loaded = _musco.load_model(
            self.path,
            function_based_paths=self.edits["function_based_paths"] or "",
            remove_muscles=self.edits["remove_muscles"],
            actuators=self.edits["actuators"] or "",
            weld=self.edits["weld"],
            reserves=reserves,
            reserve_bound=reserve_bound,
            reserves_all_coordinates=self.edits["reserves_all_coordinates"],
        )

    def _edited(self, **changes):
        edits = dict(self.edits)
        edits.update(changes)
        return Model(self.path, **edits)

    # --- edits (each returns a new Model) ---
    def weld(self, *joints):
        """Replaces the named joints by welds at the default pose (``--weld``)."""
        return self._edited(weld=self.edits["weld"] + _names(joints))

    def remove_muscles(self, *muscles):
        """Removes the named muscles."""
        return self._edited(remove_muscles=self.edits["remove_muscles"] + _names(muscles))

    def add_reserves(self, optimal_force, bound=None, all_coordinates=False):
        """One reserve CoordinateActuator of ``optimal_force`` (N·m or N) per unconstrained
        coordinate without a CoordinateActuator (Moco's ModOpAddReserves; ``--reserves``),
        controls bounded by ``bound`` if given (``--reserve-bound``)."""
        return self._edited(reserves=optimal_force, reserve_bound=bound,
                            reserves_all_coordinates=all_coordinates)

    def with_function_based_paths(self, path):
        """Replaces the paths of the muscles a FunctionBasedPathSet file names."""
        return self._edited(function_based_paths=os.fspath(path))

    def with_actuators(self, path):
        """Adds the actuators of an OpenSim ForceSet file (``--actuators``)."""
        return self._edited(actuators=os.fspath(path))

    # --- what the model holds ---
    @property
    def name(self):
        return self._loaded.name

    @property
    def gravity(self):
        """Gravity in ground (m/s²)."""
        return tuple(self._loaded.gravity)

    @property
    def notes(self):
        """What the edits did (reserves added and skipped)."""
        return list(self._loaded.notes)

    @property
    def bodies(self):
        return _frame(self._loaded.bodies())

    @property
    def joints(self):
        return _frame(self._loaded.joints())

    @property
    def coordinates(self):
        return _frame(self._loaded.coordinates())

    @property
    def muscles(self):
        return _frame(self._loaded.muscles())

    @property
    def actuators(self):
        return _frame(self._loaded.actuators())

    # --- computations on the model ---
    def inverse_dynamics(self, kinematics, external_loads=None, filter=None, t0=None, t1=None,
                         allow_extra_columns=False):
        """Inverse dynamics as OpenSim's InverseDynamicsTool (``musco id``): gravity and
        external loads applied, muscles and actuators excluded. ``kinematics``: a coordinates
        table path or DataFrame; ``filter``: low-pass cut-off (Hz) of the whole table before
        the window; ``t0``, ``t1`` (s). Returns a DataFrame indexed by time (s) with one
        ``<coord>_moment`` (N·m) or ``<coord>_force`` (N) column per coordinate."""
        raw = _musco.inverse_dynamics(
            self._loaded, _coordinates(kinematics),
            external_loads=os.fspath(external_loads) if external_loads else "",
            filter=-1.0 if filter is None else float(filter), t0=t0, t1=t1,
            allow_extra_columns=allow_extra_columns)
        return tables.dict_to_frame(raw)

    def geometry(self, kinematics, moment_arms=True, moment_arm_definition="derivative",
                 filter=None, allow_extra_columns=False):
        """Muscle-tendon lengths and moment arms at the frames of ``kinematics`` (``musco
        geometry``). Returns ``(lengths, moment_arms)``: DataFrames indexed by time (s), columns
        ``/forceset/<muscle>|length`` (m) and ``/forceset/<muscle>|moment_arm_<coordinate>`` (m,
        or dimensionless for translations); ``moment_arms`` is None when not asked for.
        ``moment_arm_definition``: "derivative" (−∂lMT/∂q) or "opensim" (computeMomentArm)."""
        lengths, arms = _musco.geometry(
            self._loaded, _coordinates(kinematics), moment_arms=moment_arms,
            moment_arm_definition=moment_arm_definition,
            filter=-1.0 if filter is None else float(filter),
            allow_extra_columns=allow_extra_columns)
        return tables.dict_to_frame(lengths), (tables.dict_to_frame(arms) if arms else None)

    def inverse_options(self):
        """The ``musco.inverse`` options this model stands for."""
        options = {"model": self.path}
        for key, value in self.edits.items():
            if value not in (None, [], False):
                options[key] = value
        return options

    def __repr__(self):
        return (f"<musco.Model '{self.name}' from {self.path}: {len(self._loaded.bodies()) - 1} "
                f"bodies, {len(self._loaded.coordinates())} coordinates, "
                f"{len(self._loaded.muscles())} muscles>")


def _coordinates(kinematics):
    """A table dict for the compiled module: read from a path (messages name the file) or
    converted from a DataFrame."""
    if isinstance(kinematics, pd.DataFrame):
        return tables.frame_to_dict(kinematics)
    return _musco.read_table(os.fspath(kinematics))


def _names(items):
    out = []
    for item in items:
        out.extend([item] if isinstance(item, str) else list(item))
    return out


def _frame(rows):
    frame = pd.DataFrame(rows)
    return frame.set_index("name") if "name" in frame.columns else frame
