#!/usr/bin/python3
"""Generate a finite-element-like airframe of the example helicopter.

Usage: /usr/bin/python3 examples/airframe/gen_airframe.py [OUTDIR] [--elements N]

(--elements 1: the same airframe with one element per member, about 4 000
DOFs and the same grid ids, for the tests.)

Writes OUTDIR (default examples/airframe/sparse/fe) M.mtx, K.mtx, C.mtx (Matrix
Market coordinate, symmetric storage, lower triangle), dofs.csv (the DOF
map: grid,component per matrix row), grids.csv (the named grids:
sparse/plant-fe.yaml lists the same ids, which this script checks) and
geometry.npz (node coordinates and beta, for bench/sparse_airframe.py).  The matrices are not committed (about 100 MB); this script
regenerates them bit for bit (no random numbers).

The model: a 3-D space frame of aluminium beams (Euler-Bernoulli, 12 DOFs,
consistent mass) in the shape of the stick model of
examples/helicopter/airframe.yaml — a cabin tube (elliptic frames 2.0 m wide
and 1.8 m high every 0.4-0.6 m from x = 0 to 7.5 m, 24 stringers, one
diagonal per skin panel standing in for the skin's shear stiffness), a
tapered tail-boom tube to x = 13 m, a cabin floor at z = -0.6 m with the ten
seat grids (CKPT1 ... CBN4L at y = +-0.6 m), a transmission deck at
z = 0.3 m with the four strut feet (frame_fl ... frame_ar), the gearbox
(700 kg) on four axial struts (50 MN/m) with a rocking restraint, the mast
(10 elements) and the hub (450 kg).  Every frame member is divided into
--elements beam elements (default 12), which makes 107 250 DOFs.
Non-structural mass is lumped on the cabin and tail joints so that the
airframe has the stick model's 6588.6 kg.  Damping: C = beta K (stiffness
proportional, 2 % of critical at N_b/rev = 24.75 Hz), which the modal route
represents exactly (zeta_i = beta w_i / 2, rigid-body modes undamped).
"""
import os
import sys

import numpy as np
import scipy.sparse as sps

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "sparse", "fe")
NEL = 12
args = sys.argv[1:]
if "--elements" in args:
    k = args.index("--elements")
    NEL = int(args[k + 1])
    del args[k : k + 2]
if args:
    OUT = args[0]

E, G, RHO = 7.0e10, 2.6e10, 2780.0
F_NB = 24.75
BETA = 2 * 0.02 / (2 * np.pi * F_NB)  # zeta = beta w / 2 = 0.02 at N_b/rev
MASS_TOTAL = 6588.6  # the stick model's airframe (examples/helicopter/loads.yaml)

nodes = []  # xyz
named = {}


def node(xyz, name=None):
    nodes.append(np.asarray(xyz, float))
    if name:
        named[name] = len(nodes) - 1
    return len(nodes) - 1


elems = []  # (a, b, section)
sections = {
    # A, Iy, Iz, J (m^2, m^4): effective members of a skinned shell
    "stringer": (6.0e-5, 2.0e-8, 2.0e-8, 1.0e-9),
    "frame": (2.0e-4, 2.0e-7, 2.0e-7, 2.0e-9),
    "diagonal": (3.0e-5, 5.0e-9, 5.0e-9, 5.0e-10),
    "floor": (6.0e-4, 2.0e-6, 2.0e-6, 5.0e-8),
    "deck": (1.5e-3, 8.0e-6, 8.0e-6, 2.0e-7),
    "t_stringer": (1.0e-4, 2.0e-8, 2.0e-8, 1.0e-9),
    "t_frame": (1.0e-4, 4.0e-8, 4.0e-8, 1.0e-9),
    "t_diagonal": (5.0e-5, 5.0e-9, 5.0e-9, 5.0e-10),
    # the mast: EA 5e9, EI 1e8 (stick model), 30 kg/m
    "mast": (5.0e9 / E, 1.0e8 / E, 1.0e8 / E, 1.0e8 / G),
}


members = []  # (a, b, section, elements): subdivided once every joint exists


def member(a, b, sec, nel=None):
    """A member from joint a to joint b in nel elements (default NEL)."""
    members.append((a, b, sec, nel or NEL))


def subdivide():
    """The members' elements; their internal nodes are numbered after every
    joint, so the joints' (and the named grids') ids do not depend on NEL."""
    for a, b, sec, nel in members:
        pa, pb = nodes[a], nodes[b]
        prev = a
        for k in range(1, nel):
            cur = node(pa + (pb - pa) * k / nel)
            elems.append((prev, cur, sec))
            prev = cur
        elems.append((prev, b, sec))


# ---- cabin tube ------------------------------------------------------------
NS = 24
AY, AZ = 1.0, 0.9
XC = [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.6, 5.0, 5.4, 6.0, 6.5, 7.0, 7.5]
ang = 2 * np.pi * np.arange(NS) / NS  # from +y, towards +z
# snap four stringers onto the floor (z = -0.6) and deck (z = 0.3) levels


def ang_at(y_sign, z):
    t = np.arcsin(z / AZ)
    return t if y_sign > 0 else np.pi - t


special = {}
for ys in (1, -1):
    for z, key in ((-0.6, "floor"), (0.3, "deck")):
        a0 = ang_at(ys, z) % (2 * np.pi)
        k = int(np.argmin(np.abs(np.angle(np.exp(1j * (ang - a0))))))
        ang[k] = a0
        special[(key, ys)] = k
ring = []
for x in XC:
    ring.append([node((x, AY * np.cos(t), AZ * np.sin(t))) for t in ang])
for f in range(len(XC)):
    for s in range(NS):
        member(ring[f][s], ring[f][(s + 1) % NS], "frame")
for f in range(len(XC) - 1):
    for s in range(NS):
        member(ring[f][s], ring[f + 1][s], "stringer")
        member(ring[f][s], ring[f + 1][(s + 1) % NS], "diagonal")
# ---- floor -----------------------------------------------------------------
seats = {1.5: ("CKPT1", "CKPT2"), 3.0: ("CBN1R", "CBN1L"), 4.0: ("CBN2R", "CBN2L"), 5.0: ("CBN3R", "CBN3L"),
         6.0: ("CBN4R", "CBN4L")}
floor_rows = []
for f, x in enumerate(XC):
    names = seats.get(x, (None, None))
    r = node((x, 0.6, -0.6), names[0])
    c = node((x, 0.0, -0.6))
    l = node((x, -0.6, -0.6), names[1])
    member(ring[f][special[("floor", 1)]], r, "floor", max(1, NEL // 4))
    member(r, c, "floor", max(1, NEL // 2))
    member(c, l, "floor", max(1, NEL // 2))
    member(l, ring[f][special[("floor", -1)]], "floor", max(1, NEL // 4))
    floor_rows.append((r, c, l))
for f in range(len(XC) - 1):
    for k in range(3):
        member(floor_rows[f][k], floor_rows[f + 1][k], "floor")
# ---- transmission deck at z = 0.3 (frames at x = 4.6, 5.0, 5.4) -------------
deck = {}
for x, names in ((4.6, ("frame_fr", "frame_fl")), (5.0, (None, None)), (5.4, ("frame_ar", "frame_al"))):
    f = XC.index(x)
    r = node((x, 0.35, 0.3), names[0])
    c = node((x, 0.0, 0.3), "deck" if x == 5.0 else None)
    l = node((x, -0.35, 0.3), names[1])
    member(ring[f][special[("deck", 1)]], r, "deck", max(1, NEL // 2))
    member(r, c, "deck", max(1, NEL // 4))
    member(c, l, "deck", max(1, NEL // 4))
    member(l, ring[f][special[("deck", -1)]], "deck", max(1, NEL // 2))
    deck[x] = (r, c, l)
for xa, xb in ((4.6, 5.0), (5.0, 5.4)):
    for k in range(3):
        member(deck[xa][k], deck[xb][k], "deck", max(1, NEL // 2))
# ---- tail boom ---------------------------------------------------------------
NT = 12
XT = [8.0 + 0.5 * k for k in range(11)]
tring = []
for x in XT:
    rad = 0.6 + (0.3 - 0.6) * (x - 8.0) / 5.0
    tring.append([node((x, rad * np.cos(t), 0.2 + rad * np.sin(t))) for t in 2 * np.pi * np.arange(NT) / NT])
for f in range(len(XT)):
    for s in range(NT):
        member(tring[f][s], tring[f][(s + 1) % NT], "t_frame")
for s in range(NT):  # the joint: every other cabin stringer to the tail ring
    member(ring[-1][2 * s], tring[0][s], "t_stringer")
    member(ring[-1][2 * s + 1], tring[0][(s + 1) % NT], "t_diagonal")
for f in range(len(XT) - 1):
    for s in range(NT):
        member(tring[f][s], tring[f + 1][s], "t_stringer")
        member(tring[f][s], tring[f + 1][(s + 1) % NT], "t_diagonal")
# ---- gearbox, mast, hub ----------------------------------------------------------
gb = node((5.0, 0.0, 1.2), "gearbox")
hub = node((5.0, 0.0, 2.2), "hub")
member(gb, hub, "mast", 10)
struts = [("frame_fl", 5.0e7), ("frame_fr", 5.0e7), ("frame_al", 5.0e7), ("frame_ar", 5.0e7)]
njoints = len(nodes)
subdivide()

nn = len(nodes)
n = 6 * nn
X = np.array(nodes)
# ---- element matrices (vectorised over elements) ---------------------------------
ea = np.array([e[0] for e in elems])
eb = np.array([e[1] for e in elems])
sec = np.array([sections[e[2]] for e in elems])
A, Iy, Iz, J = sec.T
d = X[eb] - X[ea]
L = np.linalg.norm(d, axis=1)
ex = d / L[:, None]
ref = np.where(np.abs(ex[:, 2:3]) < 0.9, np.array([[0.0, 0.0, 1.0]]), np.array([[0.0, 1.0, 0.0]]))
ey = np.cross(ref, ex)
ey /= np.linalg.norm(ey, axis=1)[:, None]
ez = np.cross(ex, ey)
R = np.stack([ex, ey, ez], axis=1)  # rows: local axes
ne = len(elems)
kl = np.zeros((ne, 12, 12))
ml = np.zeros((ne, 12, 12))


def put(m, i, j, v):
    m[:, i, j] += v
    if i != j:
        m[:, j, i] += v


ka, kt = E * A / L, G * J / L
put(kl, 0, 0, ka); put(kl, 6, 6, ka); put(kl, 0, 6, -ka)
put(kl, 3, 3, kt); put(kl, 9, 9, kt); put(kl, 3, 9, -kt)
for I_, (v1, r1, v2, r2), s in ((Iz, (1, 5, 7, 11), 1.0), (Iy, (2, 4, 8, 10), -1.0)):
    b = E * I_
    put(kl, v1, v1, 12 * b / L**3); put(kl, v2, v2, 12 * b / L**3); put(kl, v1, v2, -12 * b / L**3)
    put(kl, v1, r1, s * 6 * b / L**2); put(kl, v1, r2, s * 6 * b / L**2)
    put(kl, v2, r1, -s * 6 * b / L**2); put(kl, v2, r2, -s * 6 * b / L**2)
    put(kl, r1, r1, 4 * b / L); put(kl, r2, r2, 4 * b / L); put(kl, r1, r2, 2 * b / L)
    mm = RHO * A * L / 420
    put(ml, v1, v1, 156 * mm); put(ml, v2, v2, 156 * mm); put(ml, v1, v2, 54 * mm)
    put(ml, v1, r1, s * 22 * L * mm); put(ml, v2, r2, -s * 22 * L * mm)
    put(ml, v1, r2, -s * 13 * L * mm); put(ml, v2, r1, s * 13 * L * mm)
    put(ml, r1, r1, 4 * L**2 * mm); put(ml, r2, r2, 4 * L**2 * mm); put(ml, r1, r2, -3 * L**2 * mm)
mx = RHO * A * L / 6
put(ml, 0, 0, 2 * mx); put(ml, 6, 6, 2 * mx); put(ml, 0, 6, mx)
mj = RHO * (Iy + Iz) * L / 6
put(ml, 3, 3, 2 * mj); put(ml, 9, 9, 2 * mj); put(ml, 3, 9, mj)
# the mast's mass per length is 30 kg/m (not RHO A)
is_mast = np.array([e[2] == "mast" for e in elems])
ml[is_mast] *= (30.0 / (RHO * A[is_mast]))[:, None, None]
T = np.zeros((ne, 12, 12))
for k in range(4):
    T[:, 3 * k : 3 * k + 3, 3 * k : 3 * k + 3] = R
kg = np.einsum("eji,ejk,ekl->eil", T, kl, T)
mg = np.einsum("eji,ejk,ekl->eil", T, ml, T)
dof = np.concatenate([6 * ea[:, None] + np.arange(6), 6 * eb[:, None] + np.arange(6)], axis=1)
rows = np.repeat(dof, 12, axis=1).ravel()
cols = np.tile(dof, (1, 12)).ravel()
K = sps.coo_matrix((kg.ravel(), (rows, cols)), shape=(n, n)).tocsr()
M = sps.coo_matrix((mg.ravel(), (rows, cols)), shape=(n, n)).tocsr()
# struts (axial springs) and the rocking restraint
extra_r, extra_c, extra_v = [], [], []
for nm, k in struts:
    a, b = named[nm], gb
    u = (X[b] - X[a]) / np.linalg.norm(X[b] - X[a])
    blk = k * np.outer(u, u)
    for (p, q, sgn) in ((a, a, 1), (b, b, 1), (a, b, -1), (b, a, -1)):
        for i in range(3):
            for j in range(3):
                extra_r.append(6 * p + i); extra_c.append(6 * q + j); extra_v.append(sgn * blk[i, j])
for i in range(3, 6):
    p, q = gb, named["deck"]
    for (a, b, sgn) in ((p, p, 1), (q, q, 1), (p, q, -1), (q, p, -1)):
        extra_r.append(6 * a + i); extra_c.append(6 * b + i); extra_v.append(sgn * 1.5e7)
K = K + sps.coo_matrix((extra_v, (extra_r, extra_c)), shape=(n, n)).tocsr()
# lumped masses: gearbox, hub, seat floors; non-structural mass on the joints
lump = np.zeros(n)
for nm, m, inert in (("gearbox", 700.0, (250, 300, 200)), ("hub", 450.0, (300, 300, 600))):
    lump[6 * named[nm] : 6 * named[nm] + 3] += m
    lump[6 * named[nm] + 3 : 6 * named[nm] + 6] += inert
for names in seats.values():
    for nm in names:
        lump[6 * named[nm] : 6 * named[nm] + 3] += 10.0
        lump[6 * named[nm] + 3 : 6 * named[nm] + 6] += 0.5
struct_mass = M.diagonal()[0::6].sum()  # consistent mass: the x-translation total is the row sum; use r^T M r
rx = np.zeros(n)
rx[0::6] = 1.0
struct_mass = rx @ (M @ rx)
cabin_j = [j for rr in ring for j in rr] + [j for rr in floor_rows for j in rr]
tail_j = [j for rr in tring for j in rr]
rest = MASS_TOTAL - struct_mass - lump[0::6].sum()
m_tail = 0.06 * rest
for js, m in ((cabin_j, rest - m_tail), (tail_j, m_tail)):
    for j in js:
        lump[6 * j : 6 * j + 3] += m / len(js)
M = M + sps.diags(lump)
K = ((K + K.T) * 0.5).tocsr()
M = ((M + M.T) * 0.5).tocsr()
C = (BETA * K).tocsr()
total = rx @ (M @ rx)
os.makedirs(OUT, exist_ok=True)


def write_mtx(path, A, comment):
    L = sps.tril(A).tocoo()
    order = np.lexsort((L.row, L.col))
    r, c, v = L.row[order] + 1, L.col[order] + 1, L.data[order]
    with open(path, "w") as f:
        f.write("%%MatrixMarket matrix coordinate real symmetric\n")
        f.write("%% " + comment + "\n")
        f.write("%d %d %d\n" % (n, n, len(v)))
        np.savetxt(f, np.column_stack([r, c, v]), fmt=["%d", "%d", "%.17g"], delimiter=" ")


write_mtx(os.path.join(OUT, "M.mtx"), M, "mass, kg (gen_airframe.py)")
write_mtx(os.path.join(OUT, "K.mtx"), K, "stiffness, N/m (gen_airframe.py)")
write_mtx(os.path.join(OUT, "C.mtx"), C, "damping beta K, N s/m (gen_airframe.py)")
with open(os.path.join(OUT, "dofs.csv"), "w") as f:
    f.write("# grid,component per matrix row (gen_airframe.py); grid = node index + 1\n")
    for j in range(nn):
        for c in range(1, 7):
            f.write("%d,%d\n" % (j + 1, c))
with open(os.path.join(OUT, "grids.csv"), "w") as f:
    for nm in sorted(named):
        f.write("%s,%d\n" % (nm, named[nm] + 1))
np.savez(os.path.join(OUT, "geometry.npz"), xyz=X, beta=BETA)
pf = os.path.join(os.path.dirname(os.path.abspath(__file__)), "sparse", "plant-fe.yaml")
if os.path.exists(pf):  # the committed plant names the same grid ids
    import re
    text = open(pf).read()
    for nm, j in named.items():
        m = re.search(r"^  %s: (\d+)$" % re.escape(nm), text, re.M)
        if nm != "deck" and (not m or int(m.group(1)) != j + 1):  # deck: a grid the plant does not name
            raise SystemExit("plant-fe.yaml: grid %s should be %d" % (nm, j + 1))
print("%d nodes, %d DOFs, %d elements, K: %d stored entries, mass %.1f kg (structure %.1f kg)"
      % (nn, n, ne, sps.tril(K).nnz, total, struct_mass))
