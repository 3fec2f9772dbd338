#!/usr/bin/env python3
"""Write a network of a given shape and size as rideq YAML (bench/README.md,
"Compile time and memory of large networks").

  gen_network.py chain N    N masses in a line, Kelvin elements, one port
  gen_network.py ladder N   two rails of N/2 masses, rungs between them
  gen_network.py grid3d N   a cubic lattice of about N/3 3-D point masses
                            (x, y, z each) on springs and dampers

N is the number of degrees of freedom, roughly; the network is written to
stdout."""
import sys


def chain(n):
    out = ["rideq: 1", "kind: network", "name: chain", "nodes:", "  base: {}"]
    out += ["  m%d: {mass: %g}" % (i, 1.0 + (i % 7) * 0.1) for i in range(1, n + 1)]
    out += ["ports: [base]", "elements:"]
    prev = "base"
    for i in range(1, n + 1):
        out.append("  - {kelvin: [%s, m%d], k: %g, c: 10}" % (prev, i, 1e4 * (1 + i % 3)))
        prev = "m%d" % i
    return out


def ladder(n):
    h = max(1, n // 2)
    out = ["rideq: 1", "kind: network", "name: ladder", "nodes:", "  base: {}"]
    for s in "ab":
        out += ["  %s%d: {mass: %g}" % (s, i, 1.0 + (i % 5) * 0.2) for i in range(1, h + 1)]
    out += ["ports: [base]", "elements:"]
    for s in "ab":
        prev = "base"
        for i in range(1, h + 1):
            out.append("  - {kelvin: [%s, %s%d], k: 2e4, c: 5}" % (prev, s, i))
            prev = "%s%d" % (s, i)
    for i in range(1, h + 1):
        out.append("  - {spring: [a%d, b%d], k: 5e3}" % (i, i))
    return out


def grid3d(n):
    side = 1
    while (side + 1) ** 3 * 3 <= n:
        side += 1
    def name(i, j, k):
        return "p%d_%d_%d" % (i, j, k)
    out = ["rideq: 1", "kind: network", "name: grid", "space: 3d", "nodes:",
           "  base: {at: [0.3, 0.2, -1]}"]
    pts = [(i, j, k) for i in range(side) for j in range(side) for k in range(side)]
    for (i, j, k) in pts:
        out.append("  %s: {mass: 1, at: [%d, %d, %d]}" % (name(i, j, k), i, j, k))
    out += ["ports: [{node: base, dofs: [x, y, z]}]", "elements:"]
    for (i, j, k) in pts:
        if k == 0:
            out.append("  - {axial: [base, %s], k: 1e4, c: 10}" % name(i, j, k))
        for (a, b, c) in ((i + 1, j, k), (i, j + 1, k), (i, j, k + 1)):
            if a < side and b < side and c < side:
                out.append("  - {axial: [%s, %s], k: 1e4, c: 10}" % (name(i, j, k), name(a, b, c)))
        if i + 1 < side and j + 1 < side:
            out.append("  - {axial: [%s, %s], k: 3e3}" % (name(i, j, k), name(i + 1, j + 1, k)))
    return out


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("chain", "ladder", "grid3d"):
        sys.exit(__doc__)
    shape, n = sys.argv[1], int(sys.argv[2])
    print("\n".join({"chain": chain, "ladder": ladder, "grid3d": grid3d}[shape](n)))


if __name__ == "__main__":
    main()
