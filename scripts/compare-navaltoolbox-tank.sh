#!/usr/bin/env bash
# Tank liquids at heel and trim: `hydro tanks` against NavalToolbox's `Tank`
# (PyPI `navaltoolbox`, `center_of_gravity_at`) on the five tanks of
# vessels/tank-shapes.toml. NavalToolbox gets the box from `Tank.from_box`,
# the cylinders and the prism as STL files written here from the file's
# numbers (the same 180-gon hydro uses for a circle), and the mesh tank's
# GDF as an STL. At each attitude
# (heel 0, 10, 30, 60°; trim 0 and 2° by the stern, and both together) each
# tank is filled to nine fractions; NavalToolbox 0.9.3 finds its level only
# to a tolerance (its liquid's volume, from its own fluid mesh, is up to
# ~1e-4 off the fraction asked), so its centroid is compared with hydro's at
# NavalToolbox's actual volume: hydro's sounding table every 0.5 mm,
# interpolated in volume (quadratic through the three nearest rows). In hydro's axes (NavalToolbox: y to port, z up,
# trim positive by the head). Prints NavalToolbox's volume error and the
# largest centroid difference a tank; exits 1 above 1e-6 m. Not part of CI:
# it installs NavalToolbox into target/navaltoolbox-venv.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/navaltoolbox-venv.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$venv/bin/python" - "$work" <<'PY'
import json, math, os, struct, subprocess, sys, tomllib
work = sys.argv[1]
hydro = os.path.abspath("target/release/hydro")
vessel = "vessels/tank-shapes.toml"
import navaltoolbox as ntb

FACETS = 180

def prism(section, length, along, centre):
    """Triangles of a closed prism: `section` (u, v) pairs in the two axes
    other than `along`, extruded by `length`, in hydro's BODY axes."""
    other = [k for k in range(3) if k != along]
    def point(u, v, w):
        p = [0.0, 0.0, 0.0]
        p[other[0]], p[other[1]], p[along] = u, v, w
        return tuple(p[k] + centre[k] for k in range(3))
    lo = [point(u, v, -length / 2) for u, v in section]
    hi = [point(u, v, length / 2) for u, v in section]
    n = len(section)
    tris = []
    for i in range(1, n - 1):
        tris.append((lo[0], lo[i + 1], lo[i]))
        tris.append((hi[0], hi[i], hi[i + 1]))
    for i in range(n):
        j = (i + 1) % n
        tris.append((lo[i], lo[j], hi[j]))
        tris.append((lo[i], hi[j], hi[i]))
    return tris

def write_stl(path, tris):
    """Binary STL in NavalToolbox's axes (x, −y, −z); the orientation is
    not used by a volume-and-centroid comparison that takes |V|."""
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", 0, 0, 0))
            for x, y, z in t:
                f.write(struct.pack("<3f", x, -y, -z))
            f.write(b"\0\0")

def circle(d):
    return [(0.5 * d * math.cos(2 * math.pi * k / FACETS), 0.5 * d * math.sin(2 * math.pi * k / FACETS))
            for k in range(FACETS)]

def ntb_tank(t):
    c = (t.get("x", 0.0), t.get("y", 0.0), t.get("z", 0.0))
    shape = t.get("shape", "box")
    if shape == "box":
        l, b, h = t["length"], t["breadth"], t["height"]
        return ntb.Tank.from_box(t["name"], c[0] - l / 2, c[0] + l / 2, -c[1] - b / 2, -c[1] + b / 2,
                                 -c[2] - h / 2, -c[2] + h / 2, 1000.0)
    if shape == "mesh":
        # A .gdf in the hull mesh's file axes (x, y port, z up): NavalToolbox's
        # own, so its panels go to the STL as they are.
        nums = [float(t) for l in open(os.path.join("vessels", t["mesh"])).read().split("\n")[4:]
                for t in l.split()]
        tris = []
        for k in range(0, len(nums) - 11, 12):
            p = [tuple(nums[k + 3 * i:k + 3 * i + 3]) for i in range(4)]
            q = [v for i, v in enumerate(p) if i == 0 or v != p[i - 1]]
            if len(q) > 1 and q[0] == q[-1]:
                q.pop()
            tris += [(q[0], q[i], q[i + 1]) for i in range(1, len(q) - 1)]
        # Into hydro's BODY axes, which write_stl turns back.
        tris = [tuple((x, -y, -z) for x, y, z in tri) for tri in tris]
    elif shape == "horizontal-cylinder":
        tris = prism(circle(t["diameter"]), t["length"], 0, c)
    elif shape == "vertical-cylinder":
        tris = prism(circle(t["diameter"]), t["height"], 2, c)
    else:
        ring = [tuple(p) for p in t["section"]]
        area = sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(ring, ring[1:] + ring[:1]))
        if area < 0:
            ring.reverse()
        tris = prism(ring, t["length"], 0, c)
    path = os.path.join(work, t["name"] + ".stl")
    write_stl(path, tris)
    return ntb.Tank(path, 1000.0, t["name"])

def polyhedron(vertices, faces):
    """Volume and centroid of a closed triangle mesh (divergence theorem);
    the orientation's sign cancels in the centroid."""
    v6, m = 0.0, [0.0, 0.0, 0.0]
    for i, j, k in faces:
        a, b, c = vertices[i], vertices[j], vertices[k]
        d = (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
             + a[2] * (b[0] * c[1] - b[1] * c[0]))
        v6 += d
        for n in range(3):
            m[n] += d * (a[n] + b[n] + c[n]) / 4.0
    return abs(v6) / 6.0, [x / v6 for x in m]

def interpolate(rows, volume):
    """hydro's centroid at `volume`: the quadratic in volume through the
    three rows nearest it (the centroid is far from linear in volume near a
    cylinder's bottom)."""
    for k, (r, q) in enumerate(zip(rows, rows[1:])):
        if r["volume_m3"] <= volume <= q["volume_m3"] and q["volume_m3"] > r["volume_m3"]:
            near = rows[max(k - 1, 0):k + 3]
            near = sorted(near, key=lambda p: abs(p["volume_m3"] - volume))[:3]
            if len({p["volume_m3"] for p in near}) < 3:
                near = [r, q]
            out = []
            for key in ("lcg_m", "tcg_m", "z_m"):
                value = 0.0
                for i, p in enumerate(near):
                    w = 1.0
                    for j, o in enumerate(near):
                        if j != i:
                            w *= (volume - o["volume_m3"]) / (p["volume_m3"] - o["volume_m3"])
                    value += w * p[key]
                out.append(value)
            return out
    return None

tanks = {t["name"]: t for t in tomllib.load(open(vessel, "rb"))["tank"]}
theirs = {name: ntb_tank(t) for name, t in tanks.items()}
for name, t in theirs.items():
    print(f"{name}: NavalToolbox's volume {t.total_volume:.6f} m3")
worst = {name: (0.0, None) for name in tanks}
volume_error = {name: 0.0 for name in tanks}
points, outside = 0, 0
fills = [0.05, 0.15, 0.3, 0.45, 0.5, 0.6, 0.75, 0.9, 0.97]
for heel, trim in [(0, 0), (10, 0), (30, 0), (60, 0), (0, 2), (10, 2), (30, 2)]:
    out = subprocess.run([hydro, "tanks", vessel, "--heel", str(heel), "--trim", str(trim),
                          "--step", "0.0005", "--format", "json"], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(out.stderr)
    for table in json.loads(out.stdout)["tanks"]:
        name, mu = table["name"], table["permeability"]
        tank = theirs[name]
        rows = [dict(r, volume_m3=r["volume_m3"] / mu) for r in table["rows"]]
        for f in fills:
            tank.fill_level = f
            x, y, z = tank.center_of_gravity_at(float(heel), -float(trim))
            # NavalToolbox's own liquid at this attitude: its level is found
            # to a tolerance, so its volume is not quite f of the tank's.
            v, _ = polyhedron(tank.get_fluid_vertices(float(heel), -float(trim)),
                              tank.get_fluid_faces(float(heel), -float(trim)))
            volume_error[name] = max(volume_error[name], abs(v / (f * tank.total_volume) - 1.0))
            ours = interpolate(rows, v)
            if ours is None:
                # Heeled or trimmed, the table runs from the sounding 0 to
                # the tank's height at its centre: a wedge below the one and
                # above the other is outside it.
                outside += 1
                continue
            d = max(abs(x - ours[0]), abs(-y - ours[1]), abs(-z - ours[2]))
            points += 1
            if d > worst[name][0]:
                worst[name] = (d, (heel, trim, f))
ok = True
print(f"{'tank':8} {'shape':20} {'NTB |dV/V|':>10} {'max |d centroid| m':>19}  at (heel, trim, fill)")
for name, (d, at) in worst.items():
    print(f"{name:8} {tanks[name].get('shape', 'box'):20} {volume_error[name]:10.1e} {d:19.2e}  {at}")
    ok = ok and d <= 1e-6
print(f"{points} fillings compared at NavalToolbox's own volumes ({outside} outside the sounding range left out): "
      + ("centroids agree within 1e-6 m" if ok else "DISAGREEMENT above 1e-6 m"))
sys.exit(0 if ok else 1)
PY
