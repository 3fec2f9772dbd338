#!/usr/bin/python3
"""Residual flexibility of modal plants (issue 24): the channel receptance of
a truncated modal plant, with and without the residual, against the full
model.

A generated 400-DOF grounded spring-mass chain (seeded; masses 2-20 kg,
springs 1e5-1e6 N/m, three of them stiff "struts" of 5e8 N/m) and Rayleigh
damping; 8 channels
along it, the struts' ends among them.  Its modes come from numpy's
symmetric eigensolver, the full receptance from a direct complex solve of
(K - w^2 M + j w C) x = f at the channels.  For 10 ... 100 retained modes,
rideq's modal plant (`rideq frf`) is evaluated at four harmonics, fixed in
Hz at 0.1, 0.2, 0.3 and 0.45 of the 10th mode (so below half the highest
retained mode in every case, where the truncation check is silent), once
plain and once with `static:` K^-1 at the channels (rideq computes R).

Prints a table (the one in bench/README.md) of, per mode count: the
largest relative Frobenius error of the 8 x 8 channel receptance over the
harmonics, and the largest relative error of a driving-point receptance.

Usage: /usr/bin/python3 bench/modal_residual.py [RIDEQ]   (default build/rideq)
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

RIDEQ = sys.argv[1] if len(sys.argv) > 1 else "build/rideq"
N, NCH = 400, 8
rng = np.random.default_rng(24)
m = rng.uniform(2.0, 20.0, N)
k = rng.uniform(1e5, 1e6, N)           # k[0]: ground - 1, k[i]: i-1 - i
struts = [120, 121, 300]               # stiff springs
k[struts] = 5e8
K = np.zeros((N, N))
K[0, 0] = k[0]
for i in range(1, N):
    K[i - 1, i - 1] += k[i]
    K[i, i] += k[i]
    K[i - 1, i] -= k[i]
    K[i, i - 1] -= k[i]
M = np.diag(m)
Mh = np.diag(1 / np.sqrt(m))
w2, U = np.linalg.eigh(Mh @ K @ Mh)
w = np.sqrt(w2)
Phi = Mh @ U
a_r, b_r = 0.5, 2e-5                   # C = a M + b K
C = a_r * M + b_r * K
zeta = (a_r / w + b_r * w) / 2
ch = [10, 119, 120, 121, 122, 200, 299, 300]  # channels (0-based DOFs): the struts' ends among them
G = np.linalg.inv(K)[np.ix_(ch, ch)]
f10 = w[9] / (2 * np.pi)
harm = [0.1 * f10, 0.2 * f10, 0.3 * f10, 0.45 * f10]
E = np.zeros((N, NCH))
E[ch, range(NCH)] = 1
Hfull = [np.linalg.solve(K - (2 * np.pi * f) ** 2 * M + 2j * np.pi * f * C, E)[ch, :] for f in harm]
names = [f"c{i}" for i in range(NCH)]


def csv(path, A):
    with open(path, "w") as fh:
        for row in np.atleast_2d(A):
            fh.write(", ".join(repr(float(v)) for v in row) + "\n")


def rideq_H(d, nm, residual):
    csv(f"{d}/shapes.csv", Phi[ch, :nm])
    csv(f"{d}/static.csv", G)
    extra = "    static: static.csv\n" if residual else ""
    with open(f"{d}/p.yaml", "w") as fh:
        fh.write(f"""rideq: 1
kind: plant
source:
  modal:
    frequencies: [{", ".join(repr(float(x / (2 * np.pi))) for x in w[:nm])}]
    damping: [{", ".join(repr(float(z)) for z in zeta[:nm])}]
    shapes: shapes.csv
{extra}inputs: [{", ".join(names)}]
""")
    out = subprocess.run([RIDEQ, "frf", f"{d}/p.yaml", "--drive", "all", "--freq",
                          ",".join(repr(f) for f in harm), "--json"], check=True, capture_output=True, text=True)
    H = np.zeros((len(harm), NCH, NCH), complex)
    for r in json.loads(out.stdout)["responses"]:
        H[:, names.index(r["output"]), names.index(r["drive"])] = np.array(r["re"]) + 1j * np.array(r["im"])
    return H


def errors(H):
    fro = max(np.linalg.norm(H[i] - Hfull[i]) / np.linalg.norm(Hfull[i]) for i in range(len(harm)))
    dp = max(abs(H[i][j, j] - Hfull[i][j, j]) / abs(Hfull[i][j, j]) for i in range(len(harm)) for j in range(NCH))
    return fro, dp


print(f"chain of {N} DOFs, {NCH} channels; harmonics {', '.join(f'{f:.4g}' for f in harm)} Hz "
      f"(0.1-0.45 of mode 10, {f10:.4g} Hz)")
print("| modes | highest mode (Hz) | Frobenius, plain | Frobenius, residual | driving point, plain | driving point, residual |")
print("|---:|---:|---:|---:|---:|---:|")
with tempfile.TemporaryDirectory() as d:
    for nm in (10, 20, 50, 100):
        fp, dpp = errors(rideq_H(d, nm, False))
        fr, dpr = errors(rideq_H(d, nm, True))
        print(f"| {nm} | {w[nm - 1] / (2 * np.pi):.4g} | {fp:.2e} | {fr:.2e} | {dpp:.2e} | {dpr:.2e} |")
