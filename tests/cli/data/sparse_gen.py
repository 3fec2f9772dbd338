#!/usr/bin/python3
"""Write a small sparse structural plant and its equivalent state space.

Usage: sparse_gen.py DIR [--singular]

A free-free 3-D lattice of point masses (6 DOFs each: translations with
masses, rotations with inertias) joined by springs in every component to
their neighbours, with a viscous C = a M + b K + a few dashpots and a loss
factor; M, C, K written as Matrix Market coordinate files (K and C with
symmetric storage, M general), the DOF map (grid,component), the sparse
plant YAML (sparse.yaml: viscous C only; sparse-eta.yaml: with a loss
factor) and, for the independent dense route, the state space x = [q; q']
of the viscous model as dense Matrix Market arrays (ss.yaml; a loss factor
K (1 + j eta) has no state space).  NumPy's dense complex solve of Z(w) of
the loss-factor plant at the test frequencies is written too
(reference.csv: freq, row, col, re, im).  --singular prints an elastic
natural frequency of the undamped model.
"""
import os
import sys

import numpy as np

d = sys.argv[1]
singular = "--singular" in sys.argv
os.makedirs(d, exist_ok=True)
rng = np.random.default_rng(20261222)
nx, ny, nz = 3, 2, 2
grids = []
for i in range(nx):
    for j in range(ny):
        for k in range(nz):
            grids.append((100 + 10 * i + 3 * j + k, (i, j, k)))
ng = len(grids)
n = 6 * ng
M = np.zeros((n, n))
K = np.zeros((n, n))
for g, _ in grids:
    pass
for a in range(ng):
    m = 1.0 + rng.random()
    for c in range(3):
        M[6 * a + c, 6 * a + c] = m
    for c in range(3, 6):
        M[6 * a + c, 6 * a + c] = 0.1 * m
# a coupling mass term (consistent-mass-like) between translations of neighbours
pos = {g: p for g, p in grids}
idx = {g: a for a, (g, _) in enumerate(grids)}
for a, (g, p) in enumerate(grids):
    for b, (h, q) in enumerate(grids):
        if b <= a:
            continue
        if sum(abs(np.array(p) - np.array(q))) != 1:
            continue
        for c in range(6):
            k = (1e5 if c < 3 else 2e3) * (1 + rng.random())
            i, j = 6 * a + c, 6 * b + c
            K[i, i] += k
            K[j, j] += k
            K[i, j] -= k
            K[j, i] -= k
        # cross coupling translation-rotation, symmetric
        kc = 500.0 * (1 + rng.random())
        i, j = 6 * a + 0, 6 * b + 4
        K[i, j] += kc
        K[j, i] += kc
        mc = 0.05
        i, j = 6 * a + 2, 6 * b + 2
        M[i, j] += mc
        M[j, i] += mc
# keep K positive semidefinite (the cross terms could break it): add to the diagonal
w = np.linalg.eigvalsh(K)
if w[0] < 0:
    K += (1e-9 - w[0]) * np.eye(n) * 1.0
C = 0.5 * M + 2e-5 * K
C[0, 0] += 30.0
eta = 0.03


def write_coo(path, A, symmetric):
    r, c = np.nonzero(np.tril(A) if symmetric else A)
    with open(path, "w") as f:
        f.write("%%%%MatrixMarket matrix coordinate real %s\n" % ("symmetric" if symmetric else "general"))
        f.write("%% written by tests/cli/sparse_gen.py\n")
        f.write("%d %d %d\n" % (n, n, len(r)))
        for i, j in zip(r, c):
            f.write("%d %d %.17g\n" % (i + 1, j + 1, A[i, j]))


def write_dense(path, A):
    with open(path, "w") as f:
        f.write("%%MatrixMarket matrix array real general\n")
        f.write("%d %d\n" % A.shape)
        for j in range(A.shape[1]):
            for i in range(A.shape[0]):
                f.write("%.17g\n" % A[i, j])


write_coo(os.path.join(d, "M.mtx"), M, False)
write_coo(os.path.join(d, "K.mtx"), K, True)
write_coo(os.path.join(d, "C.mtx"), C, True)
with open(os.path.join(d, "dofs.csv"), "w") as f:
    f.write("# grid,component\n")
    for g, _ in grids:
        for c in range(1, 7):
            f.write("%d,%d\n" % (g, c))
named = {"a": grids[0][0], "b": grids[5][0], "c": grids[-1][0]}
comp = ["x", "y", "z", "rx", "ry", "rz"]
chan = []
for nm, g in named.items():
    for c in range(6):
        chan.append(("%s.%s" % (nm, comp[c]), 6 * idx[g] + c))
direction = np.array([0.3, -0.4, 0.866])
V = np.zeros((n, len(chan) + 1))
for k, (_, r) in enumerate(chan):
    V[r, k] = 1.0
dn = direction / np.linalg.norm(direction)
for c in range(3):
    V[6 * idx[named["b"]] + c, len(chan)] = dn[c]
names = [c[0] for c in chan] + ["diag"]


def plant_yaml(path, with_eta, with_c=True):
    with open(path, "w") as f:
        f.write("rideq: 1\nkind: plant\nname: lattice\nsource:\n  sparse:\n    M: M.mtx\n    K: K.mtx\n")
        if with_c:
            f.write("    C: C.mtx\n")
        if with_eta:
            f.write("    loss_factor: %r\n" % eta)
        f.write("    dofs: dofs.csv\ngrids:\n")
        for nm, g in named.items():
            f.write("  %s: %d\n" % (nm, g))
        f.write("channels:\n  diag: {node: b, direction: [%r, %r, %r]}\n" % tuple(direction))


plant_yaml(os.path.join(d, "sparse.yaml"), False)
plant_yaml(os.path.join(d, "sparse-eta.yaml"), True)
# the state-space twin (viscous only): x = [q; q'], y = V^T q
Minv = np.linalg.inv(M)
A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
B = np.vstack([np.zeros((n, V.shape[1])), Minv @ V])
Cs = np.hstack([V.T, np.zeros((V.shape[1], n))])
D = np.zeros((V.shape[1], V.shape[1]))
for nm, X in (("A", A), ("B", B), ("C", Cs), ("D", D)):
    write_dense(os.path.join(d, "ss_%s.mtx" % nm), X)
with open(os.path.join(d, "ss.yaml"), "w") as f:
    f.write("rideq: 1\nkind: plant\nname: lattice-ss\nsource:\n  statespace:\n")
    f.write("    A: ss_A.mtx\n    B: ss_B.mtx\n    C: ss_C.mtx\n    D: ss_D.mtx\ninputs:\n")
    for nm in names:
        f.write("  - %s\n" % nm)
    f.write("outputs:\n")
    for nm in names:
        f.write("  - %s\n" % nm)
freqs = [0.7, 3.3, 11.0, 24.75, 61.0]
with open(os.path.join(d, "reference.csv"), "w") as f:
    for fr in freqs:
        w = 2 * np.pi * fr
        Z = K * (1 + 1j * eta) + 1j * w * C - w * w * M
        G = V.T @ np.linalg.solve(Z, V)
        for i in range(len(names)):
            for j in range(len(names)):
                f.write("%r,%s,%s,%.17g,%.17g\n" % (fr, names[i], names[j], G[i, j].real, G[i, j].imag))
if singular:
    # undamped, at an elastic natural frequency: K - w^2 M singular
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
    print("%.17g" % (np.sqrt(w2[10]) / (2 * np.pi)))
