#!/usr/bin/env bash
# Solves a floating sphere (radius 5 m, half immersed, CG 2 m under the water,
# the WEC-Sim BEMIO example body) with Capytaine (PyPI `capytaine`), exports
# the result in WAMIT format (.1, .3, .hst: no .frc, no .out), writes a vessel
# file that gives the mass, CG, CB and inertia, and runs `hydro periods` on it
# next to the shipped NEMOH run of the same sphere. Not part of CI: it installs
# Capytaine into target/capytaine-venv. The files it writes to OUT (default a
# temporary folder) are the ones shipped in tests/data/capytaine-sphere/.
#
#   bash scripts/capytaine-periods.sh [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/capytaine-venv.sh
out=${1:-$(mktemp -d)}
mkdir -p "$out"
"$venv/bin/python" - "$out" <<'PY'
import sys
import numpy as np
import capytaine as cpt
import capytaine.io.wamit
out = sys.argv[1]
mesh = cpt.mesh_sphere(radius=5.0, center=(0, 0, 0), resolution=(24, 48)).immersed_part()
body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, -2)),
                        center_of_mass=(0, 0, -2), name="sphere")
body.inertia_matrix = body.compute_rigid_body_inertia(rho=1000.0)
body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=1000.0, g=9.81)
omegas = np.linspace(0.2, 4.0, 39)
problems = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=w, rho=1000.0, g=9.81,
                                 water_depth=np.inf) for d in body.dofs for w in omegas]
problems += [cpt.DiffractionProblem(body=body, wave_direction=0.0, omega=w, rho=1000.0, g=9.81,
                                    water_depth=np.inf) for w in omegas]
ds = cpt.assemble_dataset(cpt.BEMSolver().solve_all(problems, progress_bar=False), hydrostatics=True)
cpt.io.wamit.export_to_wamit(ds, f"{out}/sphere", exports=("1", "3", "hst"))
with open(f"{out}/mass.txt", "w") as f:
    f.write(f"{float(ds.inertia_matrix.values[0, 0])!r}\n")
print(f"Capytaine {cpt.__version__}: {mesh.nb_faces} panels, m = {float(ds.inertia_matrix.values[0, 0]):.1f} kg")
PY
mass=$(cat "$out/mass.txt")
# The matrices are about the rotation centre (the CG), which hydro takes as the
# run's origin: the CG is there (z = 0), the CB 0.125 m above it; NEMOH's inertia.
cat > "$out/sphere.toml" <<TOML
name = "Capytaine sphere (WAMIT-format export)"
kind = "surface"
[environment]
rho = 1000.0
[particulars]
mass = $mass
[gravity]
z = 0.0
[buoyancy]
z = -0.125
[inertia]
ix = 2781834.0
iy = 2781836.0
iz = 4346973.0
[hydrodynamics]
wamit = "sphere"
TOML
echo "== Capytaine (WAMIT-format export)"
./target/release/hydro periods "$out/sphere.toml"
echo "== NEMOH (shipped)"
./target/release/hydro periods vessels/sphere-nemoh.toml
