"""Writes a closed Wigley hull as a WAMIT .gdf (quadrilaterals) and as a binary
STL (two triangles a quadrilateral), z up, y to port, the design waterline at
z = 0: y = ±B/2 (1 − (2x/L)²)(1 − (z/T)²) below it, vertical topsides of the
waterline shape above it up to the deck at z = F.

    python3 scripts/wigley_mesh.py PANELS OUT_STEM [--stl-only]

PANELS is the approximate number of quadrilaterals; OUT_STEM.gdf and
OUT_STEM.stl are written. Used by scripts/compare-navaltoolbox.sh.
"""
import sys

import numpy as np

L, B, T, F = 100.0, 10.0, 6.25, 3.0


def half_breadth(x, z):
    zz = np.minimum(z, 0.0)
    return B / 2 * (1 - (2 * x / L) ** 2) * (1 - (zz / T) ** 2)


def quads(panels):
    # Two sides of nx × nz panels and a deck of nx panels: 2 nx nz + nx ≈ panels.
    nz = max(2, int(round((panels / 8) ** 0.5)))
    nx = max(2, int(round(panels / (2 * nz))))
    x = np.linspace(-L / 2, L / 2, nx + 1)
    z = np.linspace(-T, F, nz + 1)
    X, Z = np.meshgrid(x, z, indexing="ij")
    Y = half_breadth(X, Z)
    out = []
    for side in (1.0, -1.0):
        p = np.stack([X, side * Y, Z], axis=-1)  # (nx+1, nz+1, 3)
        q = np.stack([p[:-1, :-1], p[1:, :-1], p[1:, 1:], p[:-1, 1:]], axis=2)  # (nx, nz, 4, 3)
        q = q.reshape(-1, 4, 3)
        # Outward normal by the right-hand rule: reverse the order on the port side (+y).
        out.append(q[:, ::-1, :] if side > 0 else q)
    h = half_breadth(x, np.full_like(x, F))
    deck = np.stack(
        [
            np.stack([x[:-1], -h[:-1], np.full(nx, F)], axis=-1),
            np.stack([x[1:], -h[1:], np.full(nx, F)], axis=-1),
            np.stack([x[1:], h[1:], np.full(nx, F)], axis=-1),
            np.stack([x[:-1], h[:-1], np.full(nx, F)], axis=-1),
        ],
        axis=1,
    )
    out.append(deck)
    return np.concatenate(out)


def write_gdf(path, q):
    with open(path, "w") as f:
        f.write("Wigley hull L=100 B=10 T=6.25\n1.0 9.81\n0 0\n%d\n" % len(q))
        np.savetxt(f, q.reshape(-1, 3), fmt="%.9f")


def write_stl(path, q):
    tri = np.concatenate([q[:, [0, 1, 2]], q[:, [0, 2, 3]]]).astype("<f4")
    n = len(tri)
    rec = np.zeros(n, dtype=[("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    rec["v"] = tri
    with open(path, "wb") as f:
        f.write(b"Wigley hull".ljust(80, b" "))
        f.write(np.uint32(n).tobytes())
        rec.tofile(f)


if __name__ == "__main__":
    panels, stem = int(sys.argv[1]), sys.argv[2]
    q = quads(panels)
    if "--stl-only" not in sys.argv:
        write_gdf(stem + ".gdf", q)
    write_stl(stem + ".stl", q)
    print(len(q), "quadrilaterals,", 2 * len(q), "triangles")
