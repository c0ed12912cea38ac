#!/usr/bin/env bash
# Times `hydro bem` against Capytaine 3.0 on the same mesh, NEMOH's mesh of
# WEC-Sim's sphere (tests/data/wecsim-sphere/sphere.dat, R = 5 m, 2500
# panels from its half), deep water, the same N frequencies (default 20,
# every 0.06 rad/s from 0.9, on WAMIT's grid and where its 50 m are nearly
# deep water, Kh ≥ 4; both codes solve deep water), the six radiation problems and four headings'
# diffraction at each, each code's own lid, two threads each; whole process,
# wall time and peak memory; and both codes' A33, B33, A11 at three of the
# frequencies beside WAMIT's run of the same sphere (its sphere.1). Not part of CI: it installs Capytaine (PyPI) into
# target/capytaine-venv.
#
#   bash scripts/compare-capytaine-bem.sh [N]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/capytaine-venv.sh
export RAYON_NUM_THREADS=2 OMP_NUM_THREADS=2
count=${1:-20}
mesh=tests/data/wecsim-sphere/sphere.dat
omegas=$(python3 -c "print(','.join(repr(round(0.9 + 0.06 * i, 6)) for i in range($count)))")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/sphere.py" <<'PY'
import sys, time
import numpy as np
import capytaine as cpt
cpt.set_logging("ERROR")
path, omegas = sys.argv[1], [float(w) for w in sys.argv[2].split(",")]
rho, g = 1025.0, 9.81
mesh = cpt.load_mesh(path, file_format="nemoh")
cell = np.mean(2 * mesh.faces_radiuses)
lid = mesh.generate_lid(z=-0.1 * cell, faces_max_radius=cell / np.sqrt(2))
body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)))
solver = cpt.BEMSolver()
print(f"{mesh.nb_faces} hull faces, {lid.nb_faces} lid faces, {len(omegas)} frequencies, capytaine {cpt.__version__}")
rows = []
for w in omegas:
    problems = [cpt.RadiationProblem(body=body, omega=w, radiating_dof=d, rho=rho, g=g) for d in body.dofs]
    problems += [cpt.DiffractionProblem(body=body, omega=w, wave_direction=b, rho=rho, g=g) for b in (0, np.pi / 2, np.pi, 1.5 * np.pi)]
    results = solver.solve_all(problems, progress_bar=False)
    r = {x.radiating_dof: x for x in results if hasattr(x, "radiating_dof")}
    rows.append((w, r["Surge"].added_masses["Surge"] / rho, r["Heave"].added_masses["Heave"] / rho, r["Heave"].radiation_dampings["Heave"] / (rho * w)))
for w, a11, a33, b33 in rows:
    print(f"capytaine ω {w:.4f}  A11/ρ {a11:10.4f}  A33/ρ {a33:10.4f}  B33/(ρω) {b33:10.4f}")
PY
echo "== $mesh, $count frequencies, 4 headings, 2 threads =="
echo "-- hydro bem"
/usr/bin/time -f "whole process: %e s, %M KB" target/release/hydro -q bem "$mesh" --out "$work/h" \
  --omegas "$omegas" --headings 0,90,180,270 > /dev/null
echo "-- Capytaine"
/usr/bin/time -f "whole process: %e s, %M KB" "$venv/bin/python" "$work/sphere.py" "$mesh" "$omegas" > "$work/c.txt"
cat "$work/c.txt" | head -1
# A11, A33 and B33 (WAMIT's non-dimensional form A/ρ, B/(ρω) at ULEN = 1) of
# both codes and of WAMIT's sphere.1 at the first, middle and last frequency.
python3 - "$work/h.1" "$work/c.txt" tests/data/wecsim-sphere/sphere.1 "$omegas" <<'PY'
import math, sys
ours, capy, wamit, omegas = sys.argv[1], sys.argv[2], sys.argv[3], [float(w) for w in sys.argv[4].split(",")]
sys.path.insert(0, "scripts")
from wamit_rows import rows_1 as read
h, w = read(ours), read(wamit)
c = {}
for line in open(capy):
    if line.startswith("capytaine ω"):
        v = line.split()
        c[round(float(v[2]), 4)] = (float(v[4]), float(v[6]), float(v[8]))
print("   ω      code        A11/ρ      A33/ρ   B33/(ρω)")
for k in sorted({0, len(omegas) // 2, len(omegas) - 1}):
    om = round(omegas[k], 4)
    for name, vals in (("hydro", (h.get((om, 1, 1), (math.nan,))[0], h.get((om, 3, 3), (math.nan,))[0], h.get((om, 3, 3), (0, math.nan))[1])),
                       ("capytaine", c.get(om, (math.nan,) * 3)),
                       ("WAMIT", (w.get((om, 1, 1), (math.nan,))[0], w.get((om, 3, 3), (math.nan,))[0], w.get((om, 3, 3), (0, math.nan))[1]))):
        print(f"{om:6.3f}  {name:10s} {vals[0]:10.4f} {vals[1]:10.4f} {vals[2]:10.4f}")
PY
