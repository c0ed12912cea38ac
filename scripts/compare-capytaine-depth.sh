#!/usr/bin/env bash
# `hydro bem` against Capytaine 3.0 in finite depth: NEMOH's mesh of WEC-Sim's
# sphere (tests/data/wecsim-sphere/sphere.dat, R = 5 m, 2500 panels) in H m of
# water (default 10) and in deep water, at ω = 0.5, 0.9, 1.3, 1.7 rad/s, each
# code's own lid, two threads each. It prints, for A and B of surge, heave,
# pitch and surge-pitch, the change the bed makes to each code's coefficient
# (the meshes' and methods' common part cancels in it), and each run's time.
# Not part of CI: it installs Capytaine (PyPI) into target/capytaine-venv.
#
#   bash scripts/compare-capytaine-depth.sh [H]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/capytaine-venv.sh
export RAYON_NUM_THREADS=2 OMP_NUM_THREADS=2
depth=${1:-10}
mesh=tests/data/wecsim-sphere/sphere.dat
omegas=0.5,0.9,1.3,1.7
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/run.py" <<'PY'
import sys
import numpy as np
import capytaine as cpt
cpt.set_logging("ERROR")
path, depth, omegas = sys.argv[1], float(sys.argv[2]), [float(w) for w in sys.argv[3].split(",")]
rho, g = 1025.0, 9.81
mesh = cpt.load_mesh(path, file_format="nemoh").immersed_part()
cell = np.mean(2 * mesh.faces_radiuses)
lid = mesh.generate_lid(z=-0.1 * cell, faces_max_radius=cell / np.sqrt(2))
body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)))
solver = cpt.BEMSolver()
dofs = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
for w in omegas:
    problems = [cpt.RadiationProblem(body=body, omega=w, radiating_dof=d, rho=rho, g=g, water_depth=depth) for d in dofs]
    r = {x.radiating_dof: x for x in solver.solve_all(problems, progress_bar=False)}
    for i, di in enumerate(dofs):
        for j, dj in enumerate(dofs):
            print(w, i + 1, j + 1, r[dj].added_masses[di] / rho, r[dj].radiation_dampings[di] / (rho * w))
PY
for h in inf "$depth"; do
  echo "-- depth $h: hydro bem, then Capytaine"
  /usr/bin/time -f "   %e s, %M KB" target/release/hydro -q bem "$mesh" --depth "$h" --omegas "$omegas" \
    --headings 0 --out "$work/h$h" > /dev/null
  /usr/bin/time -f "   %e s, %M KB" "$venv/bin/python" "$work/run.py" "$mesh" "$h" "$omegas" > "$work/c$h.txt"
done
python3 - "$work" "$depth" <<'PY'
import math, sys
work, depth = sys.argv[1], sys.argv[2]
sys.path.insert(0, "scripts")
from wamit_rows import rows_1 as ours
def theirs(path):
    rows = {}
    for line in open(path):
        v = line.split()
        rows[(round(float(v[0]), 4), int(v[1]), int(v[2]))] = (float(v[3]), float(v[4]))
    return rows
hd, hf = ours(f"{work}/hinf.1"), ours(f"{work}/h{depth}.1")
cd, cf = theirs(f"{work}/cinf.txt"), theirs(f"{work}/c{depth}.txt")
print(f"the change a bed {depth} m down makes (finite depth / deep water − 1):")
print("   ω    coefficient   hydro     Capytaine")
for key in sorted(cf):
    w, i, j = key
    if (i, j) not in ((1, 1), (3, 3), (5, 5), (1, 5)):
        continue
    for k, name in ((0, "A"), (1, "B")):
        h = 100 * (hf[key][k] / hd[key][k] - 1)
        c = 100 * (cf[key][k] / cd[key][k] - 1)
        print(f"{w:5.2f}   {name}{i}{j}         {h:+8.2f} %  {c:+8.2f} %")
PY
