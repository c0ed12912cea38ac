#!/usr/bin/env bash
# A box barge (40 m × 10 m, KG 2.5 m) solved by Capytaine (PyPI `capytaine`) at
# three draughts, 2, 3 and 4 m, each exported in WAMIT format (.1, .3, .hst),
# about CO on that draught's waterline: the loading conditions of
# vessels/barge-drafts.toml. Then `hydro periods --sweep draft` across them.
# Not part of CI: it installs Capytaine into target/capytaine-venv. The files it
# writes to OUT (default vessels/capytaine-barge) are the ones shipped.
#
#   bash scripts/capytaine-drafts.sh [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/capytaine-venv.sh
out=${1:-vessels/capytaine-barge}
mkdir -p "$out"
"$venv/bin/python" - "$out" <<'PY'
import sys
import numpy as np
import capytaine as cpt
import capytaine.io.wamit
out = sys.argv[1]
L, B, KG, rho, g = 40.0, 10.0, 2.5, 1025.0, 9.81
# Below the first irregular frequency of the 4 m draught (about 1.9 rad/s).
omegas = np.linspace(0.2, 1.7, 31)
for T in (2.0, 3.0, 4.0):
    mesh = cpt.mesh_parallelepiped(size=(L, B, T), center=(0, 0, -T / 2),
                                   resolution=(40, 10, int(2 * T)),
                                   missing_sides={"top"})
    cog = (0.0, 0.0, KG - T)   # Capytaine's axes, z up from the waterline
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=cog, name=f"barge-T{T:g}")
    body.mass = rho * L * B * T
    body.inertia_matrix = body.compute_rigid_body_inertia(rho=rho)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=rho, g=g)
    problems = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=w, rho=rho, g=g,
                                     water_depth=np.inf) for d in body.dofs for w in omegas]
    problems += [cpt.DiffractionProblem(body=body, wave_direction=0.0, omega=w, rho=rho, g=g,
                                        water_depth=np.inf) for w in omegas]
    ds = cpt.assemble_dataset(cpt.BEMSolver().solve_all(problems, progress_bar=False),
                              hydrostatics=True)
    cpt.io.wamit.export_to_wamit(ds, f"{out}/barge-T{T:g}", exports=("1", "3", "hst"))
    print(f"Capytaine {cpt.__version__}: T = {T} m, {mesh.nb_faces} panels, "
          f"m = {body.mass:.1f} kg")
PY
echo "== hydro periods --sweep draft=2:0.25:4 vessels/barge-drafts.toml"
./target/release/hydro periods vessels/barge-drafts.toml --sweep draft=2:0.25:4
