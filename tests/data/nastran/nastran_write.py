"""The independent writer of NASTRAN files for rideq's tests.

Written from the record layout of the formats (OUTPUT4 of the MSC/NX
Nastran DMAP guide: header, column records, the non-BIGMAT and BIGMAT
string forms, as also read by pyYeti's op4 module, which was consulted for
the layout only; the punch format of DISPLACEMENT(PUNCH) eigenvectors),
summarised below, not from rideq's reader (compiler/nastran.c), so that a
reader bug is not mirrored here.  Python 3 with numpy (Debian's
/usr/bin/python3).

OUTPUT4, per matrix:
  header       NCOL, NROW (negative: BIGMAT), FORM, TYPE, NAME (8 characters)
  columns      ICOL, IROW, NW, data; IROW > 0: dense from row IROW;
               IROW = 0: strings, each with a header
                 non-BIGMAT  IS = IROW + 65536 * (L + 1)   (one word)
                 BIGMAT      L + 1, IROW                   (two words)
               L and NW count 4-byte words (a double is two, a complex
               double four), headers included in NW
  closing      ICOL = NCOL + 1, IROW = 1, one number
  TYPE 1 real single, 2 real double, 3 complex single, 4 complex double.
Formatted: "4I8, A8, the number format" header, 3I8 column headers, the
numbers in fixed-width fields (here 1P,3E23.16); in a dense column NW counts
the numbers.  Binary: Fortran unformatted records (4-byte length before and
after), 4-byte integers.

Punch eigenvectors: "$EIGENVECTOR", "$REAL OUTPUT", "$SUBCASE ID =",
"$EIGENVALUE = x  MODE = n" then per point I10 id, its type (G or S) in
column 18, three E18.6 fields from column 19 (T1 T2 T3), and for a grid a
"-CONT-" line with R1 R2 R3; columns 73-80 the line number.
"""
import struct

import numpy as np


def _strings(col):
    """Runs of consecutive nonzero rows of a column: [(first row, values)]."""
    nz = np.nonzero(col)[0]
    runs = []
    for r in nz:
        if runs and r == runs[-1][0] + len(runs[-1][1]):
            runs[-1][1].append(col[r])
        else:
            runs.append((int(r), [col[r]]))
    return runs


def _type(a, single):
    cplx = np.iscomplexobj(a)
    return (3 if cplx else 1) if single else (4 if cplx else 2)


def _flat(vals, cplx):
    out = []
    for v in vals:
        out += [float(np.real(v)), float(np.imag(v))] if cplx else [float(v)]
    return out


def _form(a):
    r, c = a.shape
    return 2 if r != c else (6 if np.array_equal(a, a.T) else 1)


# ---- formatted -------------------------------------------------------------------------

def _num(x):
    s = "%23.16E" % x
    assert len(s) == 23, s  # a 3-digit exponent does not fit E23.16
    return s


def _lines(nums, per=3):
    return ["".join(_num(x) for x in nums[i:i + per]) for i in range(0, len(nums), per)]


def op4_ascii(path, mats, form="dense"):
    """mats: [(name, 2-D array)]; form: dense | sparse | bigmat."""
    out = []
    for name, a in mats:
        a = np.atleast_2d(a)
        rows, cols = a.shape
        t = _type(a, False)
        cplx = t == 4
        wpv = 4 if cplx else 2  # words per value
        nrow = -rows if form == "bigmat" else rows
        out.append("%8d%8d%8d%8d%-8s1P,3E23.16" % (cols, nrow, _form(a), t, name.upper()))
        for j in range(cols):
            col = a[:, j]
            if not np.any(col):
                continue
            if form == "dense":
                nz = np.nonzero(col)[0]
                vals = _flat(col[nz[0]:nz[-1] + 1], cplx)
                out.append("%8d%8d%8d" % (j + 1, nz[0] + 1, len(vals)))
                out += _lines(vals)
            else:
                runs = _strings(col)
                hw = 1 if form == "sparse" else 2
                nw = sum(hw + wpv * len(v) for _, v in runs)
                out.append("%8d%8d%8d" % (j + 1, 0, nw))
                for r0, v in runs:
                    L = wpv * len(v)
                    out.append("%12d" % (r0 + 1 + 65536 * (L + 1)) if form == "sparse" else "%8d%8d" % (L + 1, r0 + 1))
                    out += _lines(_flat(v, cplx))
        out.append("%8d%8d%8d" % (cols + 1, 1, 1))
        out.append(_num(1.0))
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


# ---- binary -------------------------------------------------------------------------------

def op4_binary(path, mats, endian="<", single=False, form="dense"):
    """Fortran unformatted records, 4-byte integers, byte order endian."""
    e = endian
    fl = "f" if single else "d"
    buf = bytearray()

    def record(payload):
        buf.extend(struct.pack(e + "i", len(payload)) + payload + struct.pack(e + "i", len(payload)))

    for name, a in mats:
        a = np.atleast_2d(a)
        rows, cols = a.shape
        t = _type(a, single)
        cplx = t in (3, 4)
        wpn = 1 if single else 2  # words per number
        wpv = wpn * (2 if cplx else 1)
        nrow = -rows if form == "bigmat" else rows
        record(struct.pack(e + "4i", cols, nrow, _form(a), t) + name.upper().ljust(8).encode())
        for j in range(cols):
            col = a[:, j]
            if not np.any(col):
                continue
            if form == "dense":
                nz = np.nonzero(col)[0]
                vals = _flat(col[nz[0]:nz[-1] + 1], cplx)
                record(struct.pack(e + "3i", j + 1, int(nz[0]) + 1, wpn * len(vals)) +
                       struct.pack(e + "%d%s" % (len(vals), fl), *vals))
            else:
                runs = _strings(col)
                body = b""
                nw = 0
                for r0, v in runs:
                    L = wpv * len(v)
                    if form == "sparse":
                        body += struct.pack(e + "i", r0 + 1 + 65536 * (L + 1))
                        nw += 1
                    else:
                        body += struct.pack(e + "2i", L + 1, r0 + 1)
                        nw += 2
                    nums = _flat(v, cplx)
                    body += struct.pack(e + "%d%s" % (len(nums), fl), *nums)
                    nw += L
                record(struct.pack(e + "3i", j + 1, 0, nw) + body)
        record(struct.pack(e + "3i", cols + 1, 1, wpn) + struct.pack(e + fl, 1.0))
    with open(path, "wb") as f:
        f.write(bytes(buf))


# ---- punch ---------------------------------------------------------------------------------

def punch_value(x):
    """The value as the punch file holds it (E18.6: 7 significant digits)."""
    return float("%18.6E" % x)


def punch(path, subcases, title="RIDEQ TEST"):
    """subcases: [(subcase id, points [(id, 'G' or 'S')], eigenvalues, Phi)],
    Phi rows: 6 per grid (T1 T2 T3 R1 R2 R3), 1 per scalar point."""
    lines = []

    def card(text):
        lines.append("%-72s%8d" % (text, len(lines) + 1))

    for sid, pts, lam, phi in subcases:
        for k, lk in enumerate(lam):
            card("$TITLE   = %s" % title)
            card("$SUBTITLE=")
            card("$LABEL   =")
            card("$EIGENVECTOR")
            card("$REAL OUTPUT")
            card("$SUBCASE ID = %11d" % sid)
            card("$EIGENVALUE = %14.7E  MODE = %5d" % (lk, k + 1))
            r = 0
            for pid, ty in pts:
                v = phi[:, k]
                if ty == "G":
                    card("%10d%8s%18.6E%18.6E%18.6E" % (pid, "G", v[r], v[r + 1], v[r + 2]))
                    card("-CONT-%12s%18.6E%18.6E%18.6E" % ("", v[r + 3], v[r + 4], v[r + 5]))
                    r += 6
                else:
                    card("%10d%8s%18.6E" % (pid, "S", v[r]))
                    r += 1
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def punch_eigenvalue(x):
    return float("%14.7E" % x)
