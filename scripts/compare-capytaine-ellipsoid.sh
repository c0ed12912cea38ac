#!/usr/bin/env bash
# Mesh refinement of WEC-Sim's floating ellipsoid (an oblate spheroid of
# semi-axes 4.5, 4.5, 1.8 m, its centre on the waterline; its Capytaine run is
# tests/data/wecsim-ellipsoid): Capytaine 3.0 meshes it (its unit sphere,
# resolution (n, 2n), scaled), solves surge and heave at ω = 2.01 rad/s with
# its own lid, and writes each wetted mesh as a .gdf that `hydro bem` solves.
# It prints A/ρ and B/(ρω) of both codes per mesh (docs/bem.md's table).
# Not part of CI: it installs Capytaine (PyPI) into target/capytaine-venv.
#
#   bash scripts/compare-capytaine-ellipsoid.sh [N…]     (default 10 20 30 50 70)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/capytaine-venv.sh
export RAYON_NUM_THREADS=2 OMP_NUM_THREADS=2
sizes=${*:-10 20 30 50 70}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/run.py" <<'PY'
import sys
import numpy as np
import capytaine as cpt
cpt.set_logging("ERROR")
n, gdf, omega, rho = int(sys.argv[1]), sys.argv[2], 2.01, 1000.0
sphere = cpt.mesh_sphere(radius=1.0, center=(0, 0, 0), resolution=(n, 2 * n))
mesh = cpt.Mesh(vertices=sphere.vertices * np.array([4.5, 4.5, 1.8]), faces=sphere.faces).immersed_part()
with open(gdf, "w") as f:
    f.write("ellipsoid (Capytaine's sphere scaled)\n1 9.81\n0 0\n%d\n" % mesh.nb_faces)
    for face in mesh.faces:
        for k in face:
            f.write("%r %r %r\n" % tuple(float(c) for c in mesh.vertices[k]))
body = cpt.FloatingBody(mesh=mesh, lid_mesh=mesh.generate_lid(), dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)))
solver = cpt.BEMSolver()
values = []
for dof in ["Surge", "Heave"]:
    r = solver.solve(cpt.RadiationProblem(body=body, radiating_dof=dof, omega=omega, rho=rho), keep_details=False)
    values += [r.added_mass[dof] / rho, r.radiation_damping[dof] / (rho * omega)]
print(mesh.nb_faces, *values)
PY
hydro=target/release/hydro
[ -x "$hydro" ] || cargo build --release -q
echo "panels | A11 Capytaine hydro | B11 Capytaine hydro | A33 Capytaine hydro | B33 Capytaine hydro"
for n in $sizes; do
    read -r panels a11 b11 a33 b33 < <("$venv/bin/python" "$work/run.py" "$n" "$work/e$n.gdf")
    "$hydro" -q bem "$work/e$n.gdf" --out "$work/h$n" --omegas 2.01 --headings 0 --rho 1000 > /dev/null
    python3 - "$work/h$n.1" "$panels" "$a11" "$b11" "$a33" "$b33" <<'PY'
import sys
d = {}
for line in open(sys.argv[1]):
    v = line.split()
    if float(v[0]) > 0 and v[1] == v[2]:
        d[int(v[1])] = (float(v[3]), float(v[4]))
c = [float(x) for x in sys.argv[3:]]
h = [d[1][0], d[1][1], d[3][0], d[3][1]]
print(sys.argv[2], " | ".join(f"{a:.3f} {b:.3f}" for a, b in zip(c, h)))
PY
done
