"""A window of several gait cycles, built by repeating the one whole cycle of the
gait10dof18musc data (tools/bench/scaling.py's `cycles` series; docs/scaling.md).

examples/gait10dof18musc_inverse.toml solves one right gait cycle, heel strike 0.62 s to heel
strike 1.85 s (L = 1.23 s). build() writes a coordinate table, a GRF table and an ExternalLoads
file holding N cycles on [0.62, 0.62 + N·L]:

  pre-roll   the original rows before 0.62 s, unchanged;
  cycle k    the original rows in [0.62, 1.85), k = 0 … N−1, time + k·L;
  post-roll  the original rows from 1.85 s on, time + (N−1)·L.

pelvis_tx and the centres of pressure along x (the x components of each ExternalForce's
point columns, expressed in ground) are advanced by k·d in cycle k and (N−1)·d in the
post-roll, d the pelvis's displacement over the cycle, x(1.85) − x(0.62) (linear
interpolation; −3.8 mm: the subject walks on a treadmill and drifts back a little). Every other
column is repeated as is. The rolls are the original data around the window, so that the
low-pass filter, which musco applies to the whole coordinate table (padded at its ends,
src/signal/lowpass_filter.hpp), sees the same edges for every N, and N = 1 rewrites the
original files: the same problem. The seams between cycles are the only thing built;
seam_jumps() measures them.

With blend B > 0 (a check, not the series' data) cycles 1 … N−1 start where the previous one
ended instead: every column of cycle k gets + j·w(τ), j minus the column's seam jump,
τ the time into the cycle, w(τ) = (1 + cos(πτ/B)) / 2 for τ < B and 0 after (a half cosine,
flat at both ends), so the values join and the cycle is the original again from B on. The
slopes still differ at the seam as the data's do.
"""
import math
import os
import xml.etree.ElementTree as ET

from bench_common import ROOT

DATA = os.path.join(ROOT, "data", "gait10dof18musc")
KINEMATICS = os.path.join(DATA, "subject01_walk_IK.mot")
LOADS_XML = os.path.join(DATA, "subject01_walk_grf.xml")
START, END = 0.62, 1.85  # heel strike to heel strike of the right foot (s)
LENGTH = END - START
DRIFTING = "pelvis_tx"  # the coordinate along the walking direction (ground x)


class Table:
    """A .mot/.sto table: the header lines up to endheader, the labels, the rows (floats)."""

    def __init__(self, path):
        lines = open(path).read().splitlines()
        end = next(i for i, l in enumerate(lines) if l.strip().lower() == "endheader")
        self.header = [l.rstrip() for l in lines[:end + 1]]
        self.labels = lines[end + 1].split()
        self.rows = [[float(x) for x in l.split()] for l in lines[end + 2:] if l.strip()]

    def column(self, name):
        j = self.labels.index(name)
        return [r[j] for r in self.rows]

    def at(self, name, t):
        """Linear interpolation of column `name` at time t."""
        ts, xs = self.column("time"), self.column(name)
        i = next(i for i in range(1, len(ts)) if ts[i] >= t)
        w = (t - ts[i - 1]) / (ts[i] - ts[i - 1])
        return xs[i - 1] + w * (xs[i] - xs[i - 1])

    def write(self, path, rows):
        header = [f"nRows={len(rows)}" if h.strip().startswith("nRows=") else h
                  for h in self.header]
        with open(path, "w") as f:
            f.write("\n".join(header + ["\t".join(self.labels)]) + "\n")
            for r in rows:
                f.write("\t".join(repr(x) for x in r) + "\n")


def point_x_columns(loads_xml, labels):
    """The x columns of the application points that the ExternalLoads file gives in ground."""
    root = ET.parse(loads_xml).getroot()
    out = []
    for force in root.iter("ExternalForce"):
        if (force.findtext("point_expressed_in_body") or "ground").strip() != "ground":
            raise ValueError(f"{loads_xml}: {force.get('name')}: point not in ground")
        name = force.findtext("point_identifier").strip() + "x"
        if name not in labels:
            raise ValueError(f"{loads_xml}: no column {name}")
        out.append(name)
    return out


def displacement(kinematics):
    return kinematics.at(DRIFTING, END) - kinematics.at(DRIFTING, START)


def repeat(table, cycles, advanced, d, decimals, blend=0.0):
    """The rows of `table` for `cycles` cycles; the columns in `advanced` move by d a cycle;
    blend > 0 joins the seams (the module's docstring)."""
    if not 0 <= blend < LENGTH:
        raise ValueError(f"blend {blend} s: expected 0 ≤ blend < {LENGTH:g} s")
    moved = [table.labels.index(c) for c in advanced]
    # Minus each column's seam jump: what cycle k ≥ 1 adds at its start to join the seam.
    join = [0.0] + [table.at(c, END) - table.at(c, START) - (d if c in advanced else 0.0)
                    for c in table.labels[1:]]

    def shifted(row, k):
        out = list(row)
        out[0] = round(row[0] + k * LENGTH, decimals)
        for j in moved:
            out[j] = row[j] + k * d
        tau = row[0] - START
        if blend > 0 and k > 0 and tau < blend:
            w = 0.5 * (1 + math.cos(math.pi * tau / blend))
            out[1:] = [x + w * j for x, j in zip(out[1:], join[1:])]
        return out

    rows = [r for r in table.rows if r[0] < START - 1e-9]
    cycle = [r for r in table.rows if START - 1e-9 <= r[0] < END - 1e-9]
    for k in range(cycles):
        rows += [shifted(r, k) for r in cycle]
    rows += [shifted(r, cycles - 1) for r in table.rows if r[0] >= END - 1e-9]
    return rows


def build(cycles, directory, blend=0.0):
    """Writes the N-cycle coordinate table, GRF table and ExternalLoads file into directory;
    returns (coordinates path, ExternalLoads path, t1)."""
    kin = Table(KINEMATICS)
    tree = ET.parse(LOADS_XML)
    grf_path = os.path.join(DATA, tree.getroot().findtext(".//datafile").strip())
    grf = Table(grf_path)
    d = displacement(kin)
    kin_out = os.path.join(directory, f"cycles{cycles}_IK.mot")
    grf_out = os.path.join(directory, f"cycles{cycles}_grf.mot")
    xml_out = os.path.join(directory, f"cycles{cycles}_grf.xml")
    # The shifted times with the files' own digits, plus two: rows stay strictly increasing.
    kin.write(kin_out, repeat(kin, cycles, [DRIFTING], d, 10, blend))
    grf.write(grf_out, repeat(grf, cycles, point_x_columns(LOADS_XML, grf.labels), d, 6, blend))
    tree.getroot().find(".//datafile").text = os.path.basename(grf_out)
    tree.write(xml_out, encoding="UTF-8", xml_declaration=True)
    return kin_out, xml_out, round(START + cycles * LENGTH, 10)


def seam_jumps():
    """(table, column, jump, range over the cycle): the value the next cycle starts with
    (after the advance) minus the value the cycle ends with, at 1.85 s."""
    kin = Table(KINEMATICS)
    grf = Table(os.path.join(DATA, ET.parse(LOADS_XML).getroot().findtext(".//datafile")
                             .strip()))
    d = displacement(kin)
    out = []
    for name, table, advanced in (("coordinates", kin, [DRIFTING]),
                                  ("GRF", grf, point_x_columns(LOADS_XML, grf.labels))):
        ts = table.column("time")
        for c in table.labels[1:]:
            xs = [x for t, x in zip(ts, table.column(c)) if START - 1e-9 <= t <= END + 1e-9]
            jump = table.at(c, START) + (d if c in advanced else 0.0) - table.at(c, END)
            out.append((name, c, jump, max(xs) - min(xs)))
    return out
