#!/usr/bin/env python3
"""What the untried structural levers of issue 19 would do to one factorization of the rajagopal80
study's KKT system, measured before any of musco is rewritten to produce them.

The run: `musco inverse examples/rajagopal80_inverse.toml` with tools/bench/mumps_phase_timer.c
preloaded, which writes the matrix of one numerical factorization (--at K) and the MUMPS controls
Ipopt set (kkt_dump.h). Each lever removes variables that a reformulated NLP would not have, and
on the KKT system that is a block elimination: with E the removed primal variables and the
multipliers of the constraints that define them, and R the rest,
    K = [K_RR K_RE; K_ER K_EE]   ->   S = K_RR − K_RE K_EE⁻¹ K_ER,
the KKT matrix of the smaller problem at the same point (its sparsity exactly; its values up to
the second-order terms of the eliminated definitions). By Sylvester's law of inertia S has as
many negative eigenvalues as K minus one per eliminated constraint, which the script checks
through MUMPS's count. The levers (the layout from src/transcription/nlp_layout.hpp: per grid
point k the activations a, the excitations e, the other actuators r; rows in grid order: the
force balance at every k, then at the end of each interval its Hermite and Simpson defects, then
the initial-activation rows):
  actuators   every actuator r_kj with the force-balance row (k, j) it closes (the reserves and
              the pelvis residual actuators enter only there, linearly: r = τ − Σ moment arm·F);
  compressed  Hermite–Simpson's midpoint activations with the Hermite interpolation rows that
              define them (a_m = (a_k + a_k+1)/2 + h/8 (f_k − f_k+1)), the compressed form;
  both        the two together.
Each matrix is factorized outside the solve by tools/bench/kkt_factor_bench.c under the same
controls (SCOTCH ordering as musco sets it, no scaling): one analysis, R factorizations and R
back-solves, medians. The projection multiplies by the run's own counts of factorizations and
back-solves and adds the run's "other" time (its wall time less MUMPS's): it assumes the smaller
NLP takes the same iterations, which only solving it would show.

Columns: removed, the eliminated (variable, constraint) pairs; block, the largest diagonal block
of K_EE inverted; then the matrix's rows and entries, MUMPS's analysis, factorization and
back-solve times, its flops, factor entries, largest front and delayed pivots, whether the
negative pivots are K's less one per removed pair, and the projected end-to-end seconds.

Usage: tools/bench/kkt_levers.py [--exe build/musco] [--at K] [--repeats R] [--order ORDER]
Not a test: timings depend on the load, which the script prints.
"""
import argparse
import os
import re
import struct
import subprocess
import sys
import tempfile
import time

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

from bench_common import ROOT, print_machine

SETUP = os.path.join(ROOT, "examples", "rajagopal80_inverse.toml")


def build(folder):
    bench = os.path.join(ROOT, "tools", "bench")
    timer = os.path.join(folder, "mumps_phase_timer.so")
    factor = os.path.join(folder, "kkt_factor_bench")
    subprocess.run(["cc", "-O2", "-shared", "-fPIC", "-I/usr/include/mumps_seq", "-o", timer,
                    os.path.join(bench, "mumps_phase_timer.c"), "-ldl"], check=True)
    subprocess.run(["cc", "-O2", "-I/usr/include/mumps_seq", "-o", factor,
                    os.path.join(bench, "kkt_factor_bench.c"), "-ldmumps_seq"], check=True)
    return timer, factor


def read_dump(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"KKT1":
        sys.exit(f"{path}: not a KKT dump")
    n, nz = struct.unpack_from("<iq", data, 4)
    offset = 16
    icntl = np.frombuffer(data, "<i4", 60, offset)
    offset += 240
    cntl = np.frombuffer(data, "<f8", 15, offset)
    offset += 120
    irn = np.frombuffer(data, "<i4", nz, offset)
    offset += 4 * nz
    jcn = np.frombuffer(data, "<i4", nz, offset)
    offset += 4 * nz
    a = np.frombuffer(data, "<f8", nz, offset)
    return n, icntl, cntl, irn - 1, jcn - 1, a


def write_dump(path, n, icntl, cntl, lower):
    """lower: scipy COO of the lower triangle."""
    rows = lower.row.astype("<i4") + 1
    cols = lower.col.astype("<i4") + 1
    with open(path, "wb") as f:
        f.write(b"KKT1" + struct.pack("<iq", n, len(rows)))
        f.write(icntl.astype("<i4").tobytes() + cntl.astype("<f8").tobytes())
        f.write(rows.tobytes() + cols.tobytes() + lower.data.astype("<f8").tobytes())


def symmetric(n, rows, cols, values):
    """The full matrix of one triangle's triplets (duplicates summed, as MUMPS does)."""
    t = sp.coo_matrix((values, (rows, cols)), shape=(n, n)).tocsr()
    return (t + t.T - sp.diags(t.diagonal())).tocsr()


class Layout:
    """Indices of the rajagopal80 study's NLP (src/transcription/nlp_layout.hpp), Hermite–Simpson."""

    def __init__(self, muscles, actuators, intervals):
        self.M, self.A, self.N = muscles, actuators, intervals
        self.G = 2 * intervals + 1
        self.nz = 2 * muscles + actuators
        self.n = self.G * self.nz
        balance, hermite, row = {}, {}, self.n
        for k in range(self.G):
            balance[k] = row
            row += actuators
            if k % 2 == 0 and k >= 2:
                hermite[k // 2] = row  # then the Simpson defects, M rows further
                row += 2 * muscles
        self.balance, self.hermite = balance, hermite
        self.rows = row + muscles  # the initial-activation rows
        self.m = self.rows - self.n

    def activation(self, k, i):
        return k * self.nz + i

    def actuator(self, k, j):
        return k * self.nz + 2 * self.M + j


def eliminated(layout, lever):
    out = []
    if lever in ("actuators", "both"):
        for k in range(layout.G):
            for j in range(layout.A):
                out += [layout.actuator(k, j), layout.balance[k] + j]
    if lever in ("compressed", "both"):
        for interval in range(1, layout.N + 1):
            for i in range(layout.M):
                out += [layout.activation(2 * interval - 1, i), layout.hermite[interval] + i]
    return np.array(sorted(out))


def check_layout(layout, K):
    """The assumed layout against the matrix: each Hermite row holds its midpoint activation with
    coefficient 1 and its end activations with −1/2 (plus h/8 ∂f/∂a); each actuator appears in one
    balance row."""
    for interval in (1, layout.N):
        for i in (0, layout.M - 1):
            row = layout.hermite[interval] + i
            if abs(K[row, layout.activation(2 * interval - 1, i)] - 1.0) > 1e-12:
                sys.exit(f"layout mismatch: Hermite row {row} of interval {interval}, muscle {i}")
    for j in range(layout.A):
        column = K[:, layout.actuator(3, j)].tocoo()
        constraints = [r for r in column.row if r >= layout.n]
        if constraints != [layout.balance[3] + j]:
            sys.exit(f"layout mismatch: actuator {j} at grid 3 appears in rows {constraints}")


def schur(K, removed):
    n = K.shape[0]
    keep = np.setdiff1d(np.arange(n), removed)
    K_EE = K[removed][:, removed].tocsr()
    # K_EE is block diagonal (a variable and the row defining it, or one midpoint's group):
    # inverted block by block, densely.
    count, label = connected_components(K_EE, directed=False)
    blocks = {}
    for position, c in enumerate(label):
        blocks.setdefault(c, []).append(position)
    rows, cols, vals = [], [], []
    largest = 0
    for members in blocks.values():
        block = K_EE[members][:, members].toarray()
        if np.linalg.cond(block) > 1e14:
            sys.exit("an eliminated block is singular: the lever is not an elimination here")
        inv = np.linalg.inv(block)
        largest = max(largest, len(members))
        for a, p in enumerate(members):
            for b, q in enumerate(members):
                rows.append(p)
                cols.append(q)
                vals.append(inv[a, b])
    inverse = sp.csr_matrix((vals, (rows, cols)), shape=K_EE.shape)
    K_RE = K[keep][:, removed].tocsr()
    S = K[keep][:, keep] - K_RE @ inverse @ K_RE.T
    return sp.csr_matrix(S), count, largest


def factor(factor_exe, files, repeats, order):
    arguments = [factor_exe, "-r", str(repeats)] + (["-o", str(order)] if order >= 0 else [])
    p = subprocess.run(arguments + files, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"kkt_factor_bench failed:\n{p.stderr}")
    out = {}
    for line in p.stdout.splitlines():
        f, n, nz, analysis, each, solve, mflop, entries, front, negative, delayed = line.split()
        out[f] = dict(n=int(n), nz=int(nz), analysis=float(analysis), each=float(each),
                      solve=float(solve), mflop=float(mflop), entries=int(entries),
                      front=int(front), negative=int(negative), delayed=int(delayed))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "musco"))
    ap.add_argument("--at", type=int, default=16, help="the factorization to dump (1-based)")
    ap.add_argument("--repeats", type=int, default=9)
    ap.add_argument("--order", type=int, default=-1, help="ICNTL(7) instead of musco's")
    args = ap.parse_args()
    print_machine()
    with tempfile.TemporaryDirectory() as folder:
        timer, factor_exe = build(folder)
        dump, times = os.path.join(folder, "kkt.bin"), os.path.join(folder, "times.txt")
        env = dict(os.environ, LD_PRELOAD=timer, MUSCO_MUMPS_TIMES=times, MUSCO_MUMPS_DUMP=dump,
                   MUSCO_MUMPS_DUMP_AT=str(args.at))
        start = time.perf_counter()
        p = subprocess.run([args.exe, "inverse", SETUP, "--output",
                            os.path.join(folder, "sol.sto")], capture_output=True, text=True,
                           env=env)
        wall = time.perf_counter() - start
        if p.returncode != 0 or not os.path.exists(dump):
            sys.exit(f"musco failed or wrote no dump:\n{p.stdout}\n{p.stderr}")
        sizes = re.search(r"(\d+) muscles, (\d+) other actuators", p.stdout)
        intervals = re.search(r"hermite-simpson, (\d+) intervals", p.stdout)
        iterations = int(re.search(r"(\d+) iterations", p.stdout).group(1))
        phases = {line.split()[0]: line.split()[1:] for line in open(times)}
        factorizations, solves = int(phases["factorization"][0]), int(phases["solve"][0])
        mumps = sum(float(v[1]) for v in phases.values())
        other = wall - mumps
        layout = Layout(int(sizes.group(1)), int(sizes.group(2)), int(intervals.group(1)))
        n, icntl, cntl, irn, jcn, a = read_dump(dump)
        if n != layout.rows:
            sys.exit(f"layout mismatch: the dump has {n} rows, the layout {layout.rows}")
        K = symmetric(n, irn, jcn, a)
        check_layout(layout, K)
        print(f"run: {iterations} iterations, {factorizations} factorizations, {solves} "
              f"back-solves, wall {wall:.3f} s, other {other:.3f} s; matrix of factorization "
              f"{args.at}: {n} rows ({layout.n} variables, {layout.m} constraints)")
        files, labels = [], []
        original = sp.tril(K).tocoo()
        write_dump(os.path.join(folder, "as-solved.bin"), n, icntl, cntl, original)
        files.append(os.path.join(folder, "as-solved.bin"))
        labels.append(("as solved", 0, 0, 0))
        for lever in ("actuators", "compressed", "both"):
            removed = eliminated(layout, lever)
            S, blocks, largest = schur(K, removed)
            path = os.path.join(folder, lever + ".bin")
            write_dump(path, S.shape[0], icntl, cntl, sp.tril(S).tocoo())
            files.append(path)
            labels.append((lever, len(removed) // 2, blocks, largest))
        results = factor(factor_exe, files, args.repeats, args.order)
    expected = results[files[0]]["negative"]
    print(f"medians of {args.repeats} factorizations and back-solves of one matrix each; "
          f"projected = analysis + {factorizations} × factorization + {solves} × back-solve + "
          f"other ({other:.3f} s)")
    print(f"{'lever':<12}{'removed':>8}{'block':>6}{'rows':>7}{'entries':>8}{'anal s':>8}{'LDLT ms':>8}"
          f"{'solve ms':>9}{'Mflop':>7}{'factor':>9}{'front':>6}{'delay':>6}{'neg ok':>7}"
          f"{'proj s':>8}")
    for f, (label, removed, blocks, largest) in zip(files, labels):
        r = results[f]
        projected = (r["analysis"] + factorizations * r["each"] + solves * r["solve"] + other)
        inertia = r["negative"] == expected - removed
        print(f"{label:<12}{removed:>8}{largest:>6}{r['n']:>7}{r['nz']:>8}{r['analysis']:>8.3f}"
              f"{1e3 * r['each']:>8.1f}{1e3 * r['solve']:>9.2f}{r['mflop']:>7.0f}"
              f"{r['entries']:>9}{r['front']:>6}{r['delayed']:>6}{'yes' if inertia else 'NO':>7}"
              f"{projected:>8.3f}")


if __name__ == "__main__":
    main()
