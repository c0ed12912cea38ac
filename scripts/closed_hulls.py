#!/usr/bin/env python3
"""Writes the closed hulls (with decks) shipped in vessels/meshes/ as WAMIT .gdf
files (file axes: x forward, y to port, z up, origin on the design waterline
amidships). Pure Python, deterministic: `python3 scripts/closed_hulls.py`.

- box-barge.gdf: a box 60 x 16 x 5 m, design draught 2.5 m.
- barge-40x10.gdf: a box 40 x 10 x 6 m, design draught 3 m: the barge of
  vessels/capytaine-barge/ (Capytaine's barge-T3 run) closed by a deck.
- wigley-freeboard.gdf: the Wigley hull y = B/2 (1 - (2x/L)^2)(1 - (z/T)^2),
  L = 100, B = 10, T = 6.25 m, continued wall-sided 3 m above the waterline
  (the breadth at z = 0), closed by a flat deck.
- coaster.gdf: a parametric ship-like hull of this project's own: L = 90 m,
  B = 15 m, depth 8 m, design draught 5.5 m; a parallel middle body of 30 % of
  the length, waterlines that narrow to a small bow and a transom stern,
  flat bottom with a 2 m bilge radius, wall sides, flat deck.
- sphere.gdf: a sphere of radius 10 m with its centre on the waterline, 16
  rings from pole to pole x 32 panels round (the floating hemisphere of
  Hulme 1982 when cut at the waterline; `hydro bem`'s example).
- tank-forepeak.gdf: a tank of vessels/tank-shapes.toml, not a hull: 8 m
  long (x 40 to 48 m), its rectangular sections 3 m deep (z -1 to -4 m) and
  narrowing from 12 m aft to 6 m forward, 216 m3.
"""
import math
import os
import sys


def write_gdf(path, title, panels):
    with open(path, "w") as f:
        f.write(f"{title}\n1.0 9.81\n0 0\n{len(panels)}\n")
        for p in panels:
            for (x, y, z) in p:
                f.write(f"{x:.9f} {y:.9f} {z:.9f}\n")


def quad(a, b, c, d):
    return [a, b, c, d]


def station_hull(stations, section_points):
    """Panels of a hull given as stations x_k, each a closed section polygon
    (y, z) in file axes listed the same way round, joined by quads, the end
    sections closed by fans of triangles (as quads with a repeated vertex)."""
    panels = []
    n = len(section_points[0])
    for k in range(len(stations) - 1):
        x0, x1 = stations[k], stations[k + 1]
        s0, s1 = section_points[k], section_points[k + 1]
        for i in range(n):
            j = (i + 1) % n
            panels.append(quad((x0, *s0[i]), (x1, *s1[i]), (x1, *s1[j]), (x0, *s0[j])))
    for end, sign in ((0, -1), (len(stations) - 1, 1)):
        x, s = stations[end], section_points[end]
        cy = sum(p[0] for p in s) / n
        cz = sum(p[1] for p in s) / n
        for i in range(n):
            j = (i + 1) % n
            a, b = s[i], s[j]
            if sign < 0:
                panels.append(quad((x, cy, cz), (x, *a), (x, *b), (x, *b)))
            else:
                panels.append(quad((x, cy, cz), (x, *b), (x, *a), (x, *a)))
    return panels


def check_orientation(panels):
    """Volume by the divergence theorem (∫ z n_z dS): positive when outward."""
    v = 0.0
    for p in panels:
        for (a, b, c) in ((p[0], p[1], p[2]), (p[0], p[2], p[3])):
            ux, uy, uz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
            wx, wy, wz = c[0] - a[0], c[1] - a[1], c[2] - a[2]
            nz = ux * wy - uy * wx
            v += (a[2] + b[2] + c[2]) / 3.0 * nz / 2.0
    return v


def section(half_breadth, keel, deck, bilge, ns_bottom=4, ns_arc=8, ns_side=10, ns_deck=6):
    """A section polygon (y, z), file axes, counter-clockwise seen from ahead
    (y to port on the left): keel centre, starboard bottom, bilge arc, side up
    to the deck, deck across, port side down, port bilge, back to the centre."""
    w = half_breadth
    r = min(bilge, 0.95 * w, 0.95 * (deck - keel))
    pts = []
    # Starboard half (y < 0), from the keel centre outwards and up.
    for i in range(ns_bottom):
        pts.append((-(w - r) * i / ns_bottom, keel))
    for i in range(ns_arc):
        a = -math.pi / 2 - math.pi / 2 * i / ns_arc
        pts.append((-(w - r) + r * math.cos(a), keel + r + r * math.sin(a)))
    for i in range(ns_side):
        pts.append((-w, keel + r + (deck - keel - r) * i / ns_side))
    for i in range(ns_deck):
        pts.append((-w + w * i / ns_deck, deck))
    # Port half: the mirror image, from the deck centre back down.
    half = len(pts)
    mirrored = [(-y, z) for (y, z) in reversed(pts[1:])]
    pts = pts + [(0.0, deck)] + mirrored
    # Keep the polygon closed once, counter-clockwise seen from +x (z up, y left).
    area = sum(pts[i][0] * pts[(i + 1) % len(pts)][1] - pts[(i + 1) % len(pts)][0] * pts[i][1]
               for i in range(len(pts)))
    if area < 0:
        pts.reverse()
    return pts


def box_barge():
    l, b, d, t = 60.0, 16.0, 5.0, 2.5
    xs = [-l / 2 + l * k / 30 for k in range(31)]
    secs = [section(b / 2, -t, d - t, 0.0) for _ in xs]
    return station_hull(xs, secs)


def barge_40x10():
    l, b, d, t = 40.0, 10.0, 6.0, 3.0
    xs = [-l / 2 + l * k / 20 for k in range(21)]
    secs = [section(b / 2, -t, d - t, 0.0) for _ in xs]
    return station_hull(xs, secs)


def wigley():
    l, b, t, freeboard = 100.0, 10.0, 6.25, 3.0
    nx, nz = 60, 14
    xs = [-l / 2 + l * k / nx for k in range(nx + 1)]
    secs = []
    for x in xs:
        hx = max(1.0 - (2 * x / l) ** 2, 0.004)
        pts = []
        # Starboard, keel up to the waterline (Wigley), then wall-sided to the deck.
        for i in range(nz + 1):
            z = -t + t * i / nz
            pts.append((-b / 2 * hx * (1 - (z / t) ** 2), z))
        for i in range(1, 5):
            pts.append((-b / 2 * hx, freeboard * i / 4))
        for i in range(1, 4):
            pts.append((-b / 2 * hx * (1 - i / 4), freeboard))
        starboard = pts
        port = [(-y, z) for (y, z) in reversed(starboard)]
        # Keel centre and deck centre on y = 0.
        poly = [(0.0, -t)] + starboard[1:] + [(0.0, freeboard)] + port[:-1]
        area = sum(poly[i][0] * poly[(i + 1) % len(poly)][1] - poly[(i + 1) % len(poly)][0] * poly[i][1]
                   for i in range(len(poly)))
        if area < 0:
            poly.reverse()
        secs.append(poly)
    return station_hull(xs, secs)


def coaster():
    l, b, depth, t = 90.0, 15.0, 8.0, 5.5
    n = 72
    xs = [-l / 2 + l * k / n for k in range(n + 1)]
    secs = []
    for x in xs:
        xi = 2 * x / l  # −1 stern … 1 bow
        if abs(xi) <= 0.3:
            f = 1.0
        elif xi > 0:  # entrance: to 4 % of the breadth at the stem
            u = (xi - 0.3) / 0.7
            f = 1.0 - 0.96 * u ** 2
        else:  # run: to a transom of 55 % of the breadth
            u = (-xi - 0.3) / 0.7
            f = 1.0 - 0.45 * u ** 1.6
        # The keel rises towards the stem (a cut-up of 2 m over the last 15 %).
        keel = -t + (2.0 * ((xi - 0.85) / 0.15) ** 2 if xi > 0.85 else 0.0)
        secs.append(section(b / 2 * f, keel, depth - t, 2.0))
    return station_hull(xs, secs)


def forepeak_tank():
    x0, x1, top, bottom = 40.0, 48.0, -1.0, -4.0
    def rect(half):
        return [(-half, bottom), (half, bottom), (half, top), (-half, top)]
    return station_hull([x0, x1], [rect(6.0), rect(3.0)])


def sphere(radius=10.0, rings=16, sides=32):
    def point(i, j):
        t = math.pi * i / rings
        f = 2.0 * math.pi * j / sides
        return (radius * math.sin(t) * math.cos(f), radius * math.sin(t) * math.sin(f), radius * math.cos(t))
    panels = []
    for i in range(rings):
        for j in range(sides):
            a, b, c, d = point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)
            if i == 0:
                panels.append([a, b, c, a])
            elif i == rings - 1:
                panels.append([a, b, d, a])
            else:
                panels.append(quad(a, b, c, d))
    return panels


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "vessels", "meshes")
    os.makedirs(out, exist_ok=True)
    for name, title, panels in (
        ("box-barge.gdf", "Box barge 60 x 16 x 5 m, closed (hydro)", box_barge()),
        ("barge-40x10.gdf", "Box barge 40 x 10 x 6 m, design draught 3 m, closed (hydro)", barge_40x10()),
        ("wigley-freeboard.gdf", "Wigley hull L=100 B=10 T=6.25, 3 m freeboard, closed (hydro)", wigley()),
        ("coaster.gdf", "Parametric coaster L=90 B=15 D=8 T=5.5, closed (hydro)", coaster()),
        ("sphere.gdf", "Sphere of radius 10 m, centre on the waterline, closed (hydro)", sphere()),
        ("tank-forepeak.gdf", "Forepeak tank x 40-48 m, 12 to 6 m wide, 3 m deep (hydro)", forepeak_tank()),
    ):
        v = check_orientation(panels)
        if v < 0:  # the sections run the other way round: turn every panel
            panels = [p[::-1] for p in panels]
            v = check_orientation(panels)
        if v <= 0:
            sys.exit(f"{name}: no enclosed volume ({v})")
        write_gdf(os.path.join(out, name), title, panels)
        print(f"{name}: {len(panels)} panels, enclosed volume {v:.3f} m3")


if __name__ == "__main__":
    main()
