"""A floating box barge solved by Capytaine 3.0 in three wave directions, its
dataset, its WAMIT export and Capytaine's own RAOs, for tests/capytaine.rs.

Not run in CI. Needs Capytaine 3.0 (`pip install "capytaine==3.0.*"`). The
barge of scripts/capytaine-drafts.sh at its 3 m draught (40 m x 10 m, KG 2.5 m,
the same mesh: 40 x 10 x 6 panels, lid-less), rotations about CO on the
waterline, 16 frequencies from 0.2 to 1.7 rad/s, waves travelling at 0, 45 and
90 degrees (Capytaine's axes). Writes to tests/data/capytaine/barge/:
barge.nc (the dataset, NetCDF-3 classic, complex values on a `complex`
dimension), barge.1, barge.3, barge.hst (its WAMIT export), barge-rao.csv
(capytaine.post_pro.rao of the dataset, in Capytaine's conventions:
e^{-i omega t}, z up, y to port, rotations in rad about CO) and inertia.txt
(the radii of gyration about the CG the vessel files take).
Usage: python3 scripts/capytaine_barge_rao.py
"""
import numpy as np
import capytaine as cpt
import capytaine.io.wamit

out = "tests/data/capytaine/barge"
L, B, T, KG, rho, g = 40.0, 10.0, 3.0, 2.5, 1025.0, 9.81
omegas = np.linspace(0.2, 1.7, 16)
directions = [0.0, np.pi / 4, np.pi / 2]
mesh = cpt.mesh_parallelepiped(size=(L, B, T), center=(0, 0, -T / 2),
                               resolution=(40, 10, 6), missing_sides={"top"})
body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                        center_of_mass=(0.0, 0.0, KG - T), name="barge")
body.mass = rho * L * B * T
body.inertia_matrix = body.compute_rigid_body_inertia(rho=rho)
body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=rho, g=g)
problems = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=w, rho=rho, g=g,
                                 water_depth=np.inf) for d in body.dofs for w in omegas]
problems += [cpt.DiffractionProblem(body=body, wave_direction=b, omega=w, rho=rho, g=g,
                                    water_depth=np.inf) for b in directions for w in omegas]
ds = cpt.assemble_dataset(cpt.BEMSolver().solve_all(problems, progress_bar=False),
                          hydrostatics=True)
rao = cpt.post_pro.rao(ds)
cpt.io.wamit.export_to_wamit(ds, f"{out}/barge", exports=("1", "3", "hst"))
# As Capytaine's save_dataset_as_netcdf writes it, but NetCDF-3 classic (the
# format hydro reads, as the WEC-Sim sphere's dataset is).
plain = cpt.io.xarray.separate_complex_values(ds)
for dim in ("radiating_dof", "influenced_dof"):
    plain[dim] = plain[dim].astype("str")
plain.to_netcdf(f"{out}/barge.nc", format="NETCDF3_CLASSIC", engine="scipy")
lines = [
    f"# Capytaine {cpt.__version__} post_pro.rao of barge.nc (scripts/capytaine_barge_rao.py)",
    "# Capytaine's conventions: e^(-i omega t), z up, y to port, rotations in rad about CO",
    "omega_rad_s,wave_direction_rad,dof,re,im",
]
for w in rao.omega.values:
    for b in rao.wave_direction.values:
        for dof in rao.radiating_dof.values:
            x = complex(rao.sel(omega=w, wave_direction=b, radiating_dof=dof).values)
            lines.append(f"{float(w)!r},{float(b)!r},{dof},{x.real!r},{x.imag!r}")
open(f"{out}/barge-rao.csv", "w").write("\n".join(lines) + "\n")
# Radii of gyration about the CG: I about CO less the parallel-axis terms.
m = body.mass
I = np.asarray(body.inertia_matrix)
zg = KG - T
r44 = np.sqrt((I[3, 3] - m * zg * zg) / m)
r55 = np.sqrt((I[4, 4] - m * zg * zg) / m)
r66 = np.sqrt(I[5, 5] / m)
open(f"{out}/inertia.txt", "w").write(
    f"mass {float(m)!r}\nr44 {float(r44)!r}\nr55 {float(r55)!r}\nr66 {float(r66)!r}\n")
print(f"Capytaine {cpt.__version__}: {mesh.nb_faces} panels, {len(problems)} problems; "
      f"r44 {r44:.6f}, r55 {r55:.6f}, r66 {r66:.6f}")
