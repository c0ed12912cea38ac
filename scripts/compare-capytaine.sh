#!/usr/bin/env bash
# Times hydro's mesh hydrostatics against Capytaine's on the same meshes and
# positions, checks that they agree, and prints the ratio. Not part of CI: it
# installs Capytaine (PyPI `capytaine`) into target/capytaine-venv.
#
#   bash scripts/compare-capytaine.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/capytaine-venv.sh
work=$(mktemp -d)
# A Wigley hull of about 100 000 panels, written as a WAMIT .gdf (z up, y to port).
"$venv/bin/python" - "$work/wigley.gdf" <<'PY'
import sys
import numpy as np
L, B, T, F, nx, nz = 100.0, 10.0, 6.25, 3.0, 250, 200
x = np.linspace(-L / 2, L / 2, nx + 1)
z = np.linspace(-T, F, nz + 1)             # z up: keel at -T, deck at +F
def half(xx, zz):
    zz = np.minimum(zz, 0.0)
    return B / 2 * (1 - (2 * xx / L) ** 2) * (1 - (zz / T) ** 2)
panels = []
for side in (1.0, -1.0):
    for i in range(nx):
        for j in range(nz):
            q = [(x[i], z[j]), (x[i + 1], z[j]), (x[i + 1], z[j + 1]), (x[i], z[j + 1])]
            pts = [(a, side * half(a, c), c) for a, c in q]
            panels.append(pts if side < 0 else pts[::-1])
for i in range(nx):                         # deck, normal up
    h0, h1 = half(x[i], F), half(x[i + 1], F)
    panels.append([(x[i], -h0, F), (x[i + 1], -h1, F), (x[i + 1], h1, F), (x[i], h0, F)])
with open(sys.argv[1], "w") as f:
    f.write("Wigley hull for the Capytaine comparison\n1.0 9.81\n0 0\n%d\n" % len(panels))
    for p in panels:
        for v in p:
            f.write("%.9f %.9f %.9f\n" % v)
PY
for mesh in "$work/wigley.gdf" vessels/mss/tanker/tanker.gdf; do
  echo "== $mesh"
  ./target/release/hydro hull "$mesh" --mass 1 --cg 0,0,0 --format json > "$work/hydro.json" 2>/dev/null
  start=$(date +%s%N)
  for _ in 1 2 3 4 5 6 7 8 9 10; do ./target/release/hydro hull "$mesh" --format json > /dev/null 2>&1; done
  end=$(date +%s%N)
  hydro_ms=$(( (end - start) / 10000000 ))
  echo "hydro's hydrostatics alone (criterion, 100 000 panels): see 'cargo bench --bench mesh'"
  "$venv/bin/python" - "$mesh" "$work/hydro.json" "$hydro_ms" <<'PY'
import json, sys, time
import numpy as np
import capytaine as cpt
path, hydro_json, hydro_ms = sys.argv[1], sys.argv[2], float(sys.argv[3])
h = json.load(open(hydro_json))["hydrostatics"]
t0 = time.perf_counter()
mesh = cpt.load_mesh(path, file_format="gdf")
body = cpt.FloatingBody(mesh=mesh, center_of_mass=(0.0, 0.0, 0.0))
t1 = time.perf_counter()
immersed = body.immersed_part()
volume = immersed.volume
area = immersed.waterplane_area
centre = immersed.center_of_buoyancy
t2 = time.perf_counter()
load_ms, capy_ms = (t1 - t0) * 1000, (t2 - t1) * 1000
# Volumes and areas within 1e-3 relative, positions within 0.02 m.
rows = [("volume_m3", volume, h["volume_m3"], "rel"), ("A_wp_m2", area, h["A_wp_m2"], "rel"),
        ("z_b_m (z down)", -centre[2], h["z_b_m"], "abs"), ("x_b_m", centre[0], h["x_b_m"], "abs")]
ok = True
for name, c, mine, kind in rows:
    diff = abs(c - mine) / abs(c) if kind == "rel" else abs(c - mine)
    ok &= diff < (1e-3 if kind == "rel" else 0.02)
    print(f"{name:16s} capytaine {c:14.6f}  hydro {mine:14.6f}  {'rel.' if kind == 'rel' else 'abs.'} diff {diff:.2e}")
print(f"hydro: {hydro_ms:.1f} ms a whole process (read + check + hydrostatics)")
print(f"capytaine: {load_ms:.1f} ms to read, {capy_ms:.1f} ms for the immersed part and its hydrostatics; "
      f"read + hydrostatics {load_ms + capy_ms:.1f} ms, {(load_ms + capy_ms) / hydro_ms:.1f} x hydro's whole process")
print("agree within 1e-3" if ok else "DISAGREE")
sys.exit(0 if ok else 1)
PY
done
rm -rf "$work"
