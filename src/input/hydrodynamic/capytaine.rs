//! Capytaine's own dataset (`cpt.io.xarray` exported to NetCDF-3 classic, read
//! with the pure-Rust `netcdf3` crate): `omega`, `added_mass` and
//! `radiation_damping` over (omega, radiating_dof, influenced_dof),
//! `inertia_matrix` and `hydrostatic_stiffness` over (influenced_dof,
//! radiating_dof), `rho` and `g`. Capytaine's axes have z up and y to port (as
//! WAMIT's), its origin on the free surface, its rotations about the body's
//! rotation centre, which the dataset does not hold: the vessel file gives it
//! (`hydrodynamics.rotation_centre`, Capytaine's axes), and the centres of
//! gravity and buoyancy (`[gravity]`, `[buoyancy]`). Frequencies whose
//! coefficients are not numbers (Capytaine leaves NaN where it did not solve)
//! are skipped, with a note.

use super::HydrodynamicRun;
use super::netcdf_classic::NetcdfFile;
use crate::input::InputError;
use crate::input::vessel_file::schema::EnvironmentSection;
use crate::physics::frames::{matrix_about_origin, wamit_point_to_body, wamit_to_body};
use crate::physics::motion::periods::FrequencyTable;
use nalgebra::{Matrix6, Vector3};
use std::path::Path;

/// The DOF names Capytaine writes for one rigid body, in order.
const DOFS: [&str; 6] = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"];

/// A matrix of every frequency: the values and their (omega, influenced,
/// radiating) strides.
type PerFrequency<'a> = (&'a [f64], [usize; 3]);

/// (ω, A, B) of one frequency.
type FrequencyRow = (f64, Matrix6<f64>, Matrix6<f64>);

/// (ω, A, B) at each frequency whose coefficients are numbers, moved by
/// `to_co`, in the dataset's order; and which frequencies those are.
fn frequency_rows(
    omega: &[f64],
    (added, sa): PerFrequency,
    (damping, sb): PerFrequency,
    to_co: impl Fn(&Matrix6<f64>) -> Matrix6<f64>,
) -> (Vec<FrequencyRow>, Vec<bool>) {
    let mut rows = Vec::with_capacity(omega.len());
    let mut keep = vec![false; omega.len()];
    for (k, &w) in omega.iter().enumerate() {
        // influenced i = force row, radiating j = motion column: A_ij.
        let block = |v: &[f64], [sw, si, sj]: [usize; 3]| {
            Matrix6::from_fn(|i, j| v[k * sw + i * si + j * sj])
        };
        let (a, b) = (block(added, sa), block(damping, sb));
        if w.is_finite() && a.iter().chain(b.iter()).all(|x| x.is_finite()) {
            keep[k] = true;
            rows.push((w, to_co(&a), to_co(&b)));
        }
    }
    (rows, keep)
}

/// The radiating DOF names, a character array (6 × string length): one
/// rigid body's six in order.
fn check_dof_names(nc: &NetcdfFile, path: &Path) -> Result<(), InputError> {
    let Ok((names, width)) = nc.chars("radiating_dof") else {
        return Ok(());
    };
    for (k, want) in DOFS.iter().enumerate() {
        let got: String = names
            .get(k * width..(k + 1) * width)
            .unwrap_or_default()
            .iter()
            .take_while(|&&c| c != 0)
            .map(|&c| c as char)
            .collect();
        if got.trim() != *want {
            return Err(InputError::new(
                path,
                format!(
                    "radiating DOF {} is '{got}': expected {want} (one rigid body's six DOFs in order)",
                    k + 1
                ),
            ));
        }
    }
    Ok(())
}

/// Its length is its format: the dataset's dimensions and variables, each
/// checked against the others.
pub(crate) fn read_capytaine(
    vessel_path: &Path,
    file: &str,
    rotation_centre: Option<[f64; 3]>,
    env: Option<&EnvironmentSection>,
) -> Result<HydrodynamicRun, InputError> {
    let path = crate::input::folder_of(vessel_path).join(file);
    if !path.exists() {
        return Err(InputError::new(
            vessel_path,
            format!("Capytaine dataset {} does not exist", path.display()),
        )
        .in_field("hydrodynamics.capytaine"));
    }
    let centre = rotation_centre.ok_or_else(|| {
        InputError::new(
            vessel_path,
            "missing: the point the rotations are about (Capytaine's axes, z up), which its dataset does not hold",
        )
        .in_field("hydrodynamics.rotation_centre")
    })?;
    if centre.iter().any(|v| !(v.is_finite() && v.abs() <= 1e5)) {
        return Err(InputError::new(
            vessel_path,
            "expected three finite numbers (m) within ±100 km",
        )
        .in_field("hydrodynamics.rotation_centre"));
    }
    let bad = |what: String| InputError::new(&path, what);
    let bytes =
        crate::input::file_access::read_bytes(&path, crate::input::file_access::SizeLimit::Data)?;
    let nc = NetcdfFile::parse(&bytes).map_err(|e| bad(format!("not a NetCDF-3 dataset: {e}")))?;
    let (nw, nr, ni) = (
        nc.dim("omega"),
        nc.dim("radiating_dof"),
        nc.dim("influenced_dof"),
    );
    let (Some(nw), Some(6), Some(6)) = (nw, nr, ni) else {
        return Err(bad(format!(
            "expected the dimensions omega, radiating_dof = 6 and influenced_dof = 6 (one rigid body), found {nw:?}, {nr:?}, {ni:?}"
        )));
    };
    let f64s = |name: &str, len: usize| -> Result<Vec<f64>, InputError> {
        let v = nc.f64s(name).map_err(&bad)?;
        if v.len() != len {
            return Err(bad(format!(
                "variable '{name}': expected {len} values, found {}",
                v.len()
            )));
        }
        Ok(v)
    };
    let omega = f64s("omega", nw)?;
    let added = f64s("added_mass", nw * 36)?;
    let damping = f64s("radiation_damping", nw * 36)?;
    let inertia = f64s("inertia_matrix", 36)?;
    let stiffness = f64s("hydrostatic_stiffness", 36)?;
    let rho_file = f64s("rho", 1)?[0];
    let g_file = f64s("g", 1)?[0];
    check_dof_names(&nc, &path)?;
    for (v, what) in [(rho_file, "rho"), (g_file, "g")] {
        if !(v.is_finite() && v > 0.0) {
            return Err(bad(format!(
                "variable '{what}' = {v}: expected a positive number"
            )));
        }
    }
    // (influenced = force row i, radiating = motion column j). Capytaine
    // writes the two DOF dimensions in either order (2.3 put radiating_dof
    // first in added_mass, 3.0 influenced_dof): the strides come from the
    // names.
    let strides = |name: &str| -> Result<[usize; 3], InputError> {
        nc.strides(name, ["omega", "influenced_dof", "radiating_dof"])
            .map(|(s, _)| s)
            .or_else(|_| {
                nc.strides(name, ["influenced_dof", "radiating_dof"])
                    .map(|([si, sj], _)| [0, si, sj])
            })
            .map_err(&bad)
    };
    let square = |v: &[f64], name: &str| -> Result<Matrix6<f64>, InputError> {
        if v.iter().any(|x| !x.is_finite()) {
            return Err(bad(format!("variable '{name}': not a number in it")));
        }
        let [_, si, sj] = strides(name)?;
        Ok(Matrix6::from_fn(|i, j| v[i * si + j * sj]))
    };
    let mass_matrix = square(&inertia, "inertia_matrix")?;
    let stiffness = square(&stiffness, "hydrostatic_stiffness")?;
    let mass = mass_matrix[(0, 0)];
    if mass <= 0.0 {
        return Err(bad(
            "inertia_matrix: expected a positive mass in its first entry".into(),
        ));
    }
    let point = wamit_point_to_body(&Vector3::from(centre));
    let to_co = |m: &Matrix6<f64>| matrix_about_origin(&wamit_to_body(m), &point);
    let (mut rows, keep) = frequency_rows(
        &omega,
        (&added, strides("added_mass")?),
        (&damping, strides("radiation_damping")?),
        to_co,
    );
    let skipped = keep.iter().filter(|k| !**k).count();
    rows.sort_by(|x, y| x.0.total_cmp(&y.0));
    if rows.len() < 2 || rows[0].0 <= 0.0 || rows.windows(2).any(|r| r[1].0 <= r[0].0) {
        return Err(bad(format!(
            "{} frequencies with numbers: expected at least two, positive and distinct",
            rows.len()
        )));
    }
    let mut notes = Vec::new();
    if skipped > 0 {
        notes.push(format!(
            "{}: {skipped} of {nw} frequencies have coefficients that are not numbers and are skipped",
            path.display()
        ));
    }
    let excitation = match super::capytaine_excitation::read_excitation(
        &nc, &path, &omega, &keep, &point,
    )? {
        Some(x) => super::ExcitationSource::Read(Box::new(x)),
        None => super::ExcitationSource::Absent(format!(
            "{} holds no excitation_force (nor diffraction_force and Froude_Krylov_force): solve the diffraction problems in Capytaine too",
            path.display()
        )),
    };
    let rho = env.and_then(|e| e.rho).unwrap_or(rho_file);
    let g = env.and_then(|e| e.g).unwrap_or(g_file);
    Ok(HydrodynamicRun {
        rho,
        g,
        mass: Some(mass),
        volume: Some(mass / rho_file),
        cg: None,
        cb: None,
        restoring: to_co(&stiffness),
        rigid_body_mass: Some(to_co(&mass_matrix)),
        table: FrequencyTable {
            omega: rows.iter().map(|r| r.0).collect(),
            added_mass: rows.iter().map(|r| r.1).collect(),
            damping: rows.iter().map(|r| r.2).collect(),
            infinite_frequency: None,
        },
        external_damping: Matrix6::zeros(),
        external_stiffness: Matrix6::zeros(),
        excitation,
        notes,
    })
}
