"""Capytaine's own RAOs of the shipped sphere dataset, for tests/capytaine.rs.

Not run in CI. Needs Capytaine 3.0 (`pip install "capytaine==3.0.*"`, which
brings xarray and scipy). Reads vessels/wecsim/sphere-capytaine/
sphere_hydrodynamics.nc (WEC-Sim's sphere, solved by Capytaine 2.3.1, with its
inertia_matrix and hydrostatic_stiffness), computes
capytaine.post_pro.rao(dataset) (no extra damping or stiffness), and writes
tests/data/capytaine/sphere-rao.csv in Capytaine's own conventions:
omega (rad/s), wave_direction (rad), dof, re, im: per metre of wave
amplitude, e^{-i omega t}, axes z up and y to port, rotations about the body's
rotation centre (0, 0, -2) in rad. Frequencies Capytaine left unsolved (NaN)
are left out. Usage: python3 scripts/capytaine_rao.py
"""
import capytaine as cpt
import numpy as np
import xarray as xr

ds = xr.open_dataset("vessels/wecsim/sphere-capytaine/sphere_hydrodynamics.nc")
ds = cpt.io.xarray.merge_complex_values(ds)
rao = cpt.post_pro.rao(ds)
lines = [
    f"# Capytaine {cpt.__version__} post_pro.rao of vessels/wecsim/sphere-capytaine/sphere_hydrodynamics.nc",
    "# Capytaine's conventions: e^(-i omega t), z up, y to port, about the rotation centre (0, 0, -2)",
    "omega_rad_s,wave_direction_rad,dof,re,im",
]
for w in rao.omega.values:
    for b in rao.wave_direction.values:
        for dof in rao.radiating_dof.values:
            x = complex(rao.sel(omega=w, wave_direction=b, radiating_dof=dof).values)
            if np.isfinite(x.real) and np.isfinite(x.imag):
                lines.append(f"{float(w)!r},{float(b)!r},{dof},{x.real!r},{x.imag!r}")
open("tests/data/capytaine/sphere-rao.csv", "w").write("\n".join(lines) + "\n")
print(f"{len(lines) - 3} rows")
