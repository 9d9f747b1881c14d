"""OpenSim tables (.sto/.mot) as pandas DataFrames.

A table is a DataFrame indexed by time (s, the index is named ``time``), one column per label,
float64 values exactly as in the file (no unit conversion: ``df.attrs["inDegrees"]`` says
whether rotational coordinates are in degrees). ``df.attrs`` holds the header: every
``key=value`` line as strings in file order, plus ``"name"`` for the name line when the file has
one. Reading and writing use musco's C++ reader and writer, so a table written from Python is
the file the command line writes (STO v3, each value the shortest text that reads back to the
same double).
"""

import numpy as np
import pandas as pd

from . import _musco


def dict_to_frame(table):
    """The DataFrame of a table dict from the compiled module (internal)."""
    frame = pd.DataFrame(
        np.asarray(table["data"], dtype=np.float64).reshape(len(table["time"]), len(table["labels"])),
        index=pd.Index(np.asarray(table["time"], dtype=np.float64), name="time"),
        columns=list(table["labels"]),
    )
    attrs = {}
    if table["name"]:
        attrs["name"] = table["name"]
    for key, value in table["metadata"]:
        attrs.setdefault(key, value)
    attrs["inDegrees"] = "yes" if table["in_degrees"] else "no"
    frame.attrs = attrs
    return frame


def frame_to_dict(frame, source=""):
    """The table dict the compiled module writes (internal); ``source`` names it in messages."""
    if not isinstance(frame, pd.DataFrame):
        raise TypeError(f"expected a pandas DataFrame indexed by time, got {type(frame).__name__}")
    attrs = dict(frame.attrs)
    name = str(attrs.pop("name", ""))
    in_degrees = str(attrs.get("inDegrees", "no")).lower() in ("yes", "true", "1")
    return {
        "source_file": source,
        "name": name,
        "metadata": [(str(k), str(v)) for k, v in attrs.items()],
        "in_degrees": in_degrees,
        "time": frame.index.to_numpy(dtype=np.float64),
        "labels": [str(c) for c in frame.columns],
        "data": frame.to_numpy(dtype=np.float64),
    }


def read_table(path):
    """Reads an OpenSim table (.sto or .mot, Storage v1, STO v3 or legacy SIMM header).

    Returns a DataFrame indexed by time (s) with the header in ``.attrs``.
    Raises ``musco.InputError`` naming the file and line (missing file, ragged rows,
    non-numeric cells, time not increasing, ...).
    """
    return dict_to_frame(_musco.read_table(str(path)))


def write_table(frame, path):
    """Writes a DataFrame indexed by time (s) as an STO v3 table, with ``frame.attrs`` as the
    header, exactly as the command line writes tables (a temporary file renamed at the end)."""
    _musco.write_table(str(path), frame_to_dict(frame))


def format_table(frame):
    """The text ``write_table`` would write."""
    return _musco.format_table(frame_to_dict(frame))
