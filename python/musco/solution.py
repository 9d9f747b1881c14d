"""The solution of a muscle redundancy problem (``musco.inverse``)."""

from . import tables


class Solution:
    """A solution in Moco's MocoTrajectory layout, at every grid point (mesh points and
    Hermite–Simpson midpoints).

    - ``table``: the whole solution table (DataFrame indexed by time in s; header in
      ``.attrs``), the file ``musco inverse --output`` writes;
    - ``states``: coordinate values (rad or m) and speeds (rad/s or m/s), muscle activations
      and normalized tendon forces; ``controls``: excitations and actuator controls;
      ``derivatives``: ``implicitderiv_normalized_tendon_force`` (1/s); column subsets of
      ``table`` by the header's counts; ``parameters``: dict of the time-invariant values
      (``emg_scale_<channel>`` with ``emg``, docs/emg.md), empty otherwise;
    - ``outputs``: derived quantities (tendon forces in N, fiber lengths in m, ...; the file of
      ``--outputs``), or None for a solution read from a file;
    - ``objective`` and ``objective_terms`` (dict), ``iterations``, ``status`` (Ipopt's name),
      ``success``; ``solve_time`` (s, Ipopt's wall clock).
    """

    def __init__(self, table, outputs=None, notes=(), force_balance_residuals=None, case=None):
        self._case = case  # the prepared problem (musco.verify), None when read from a file
        self.source = ""  # the file it was read from
        self.table = table
        self.outputs = outputs
        self.notes = list(notes)
        self.force_balance_residuals = force_balance_residuals
        a = table.attrs
        counts = [int(a.get(k, 0)) for k in ("num_states", "num_controls", "num_multipliers",
                                              "num_derivatives", "num_parameters")]
        edges = [0]
        for n in counts:
            edges.append(edges[-1] + n)
        columns = list(table.columns)
        self.states = table[columns[edges[0]:edges[1]]]
        self.controls = table[columns[edges[1]:edges[2]]]
        self.multipliers = table[columns[edges[2]:edges[3]]]
        self.derivatives = table[columns[edges[3]:edges[4]]]
        # Time-invariant values (the EMG scale factors), one constant column each.
        self.parameters = {c: float(table[c].iloc[0]) for c in columns[edges[4]:edges[5]]}
        self.success = a.get("success", "false") == "true"
        self.status = a.get("status", "")
        self.objective = float(a.get("objective", "nan"))
        self.iterations = int(a.get("num_iterations", 0))
        self.solve_time = float(a.get("solver_duration", "nan"))
        self.objective_terms = {k[len("objective_"):]: float(v) for k, v in a.items()
                                if k.startswith("objective_")}

    def __getstate__(self):
        # The prepared problem stays in its process (a pickled solution, e.g. from a
        # ProcessPoolExecutor, is verified with the problem's options: musco.verify).
        state = dict(self.__dict__)
        state["_case"] = None
        return state

    def write(self, path, outputs=None):
        """Writes the solution table (the file ``musco inverse --output`` writes) and, if
        ``outputs`` is a path, the derived quantities (``--outputs``)."""
        tables.write_table(self.table, path)
        if outputs is not None:
            if self.outputs is None:
                raise ValueError("this solution has no outputs table (it was read from a file)")
            tables.write_table(self.outputs, outputs)

    @classmethod
    def read(cls, path):
        """Reads a solution table written by ``Solution.write`` or ``musco inverse``."""
        solution = cls(tables.read_table(path))
        solution.source = str(path)
        return solution

    @property
    def activations(self):
        """Muscle activations (columns ``/forceset/<muscle>/activation``), dimensionless."""
        cols = [c for c in self.states.columns if c.endswith("/activation")]
        return self.states[cols]

    @property
    def excitations(self):
        """Muscle excitations and actuator controls (``/forceset/<name>``), dimensionless."""
        return self.controls

    def __repr__(self):
        return (f"<musco.Solution {self.status} ({'success' if self.success else 'FAILED'}), "
                f"{self.iterations} iterations, objective {self.objective:.10g}, "
                f"{len(self.table)} times, {self.table.shape[1]} columns>")
