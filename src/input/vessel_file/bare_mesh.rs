//! The vessel a bare hull mesh stands for when nothing else is given
//! (`hydro bem MESH`): a body floating freely at the mesh's position, its
//! mass ρ∇, its CG at the centre of buoyancy (so GM = BM, stable), its
//! radii of gyration 0.35 B, 0.25 L, 0.25 L (the offshore estimate of
//! reference §5), each unless given; written as a vessel file's text that
//! names the mesh, so that it is read and checked as every vessel file is.

use super::super::InputError;
use crate::input::mesh_file::read_mesh;
use crate::physics::mesh::{Position, closed_hydrostatics};
use nalgebra::Vector3;
use std::path::Path;

/// What the command line gives of the body.
#[derive(Debug, Clone, Copy, Default)]
pub struct GivenBody {
    /// kg.
    pub mass: Option<f64>,
    /// BODY axes from CO (m).
    pub centre_of_gravity: Option<Vector3<f64>>,
    /// R44, R55, R66 about the CG (m).
    pub radii: Option<[f64; 3]>,
    pub rho: f64,
    pub g: f64,
}

/// The assumed vessel: its file's text, and what was assumed, one phrase
/// each (for a note).
#[derive(Debug, Clone)]
pub struct BareMeshVessel {
    pub text: String,
    pub assumed: Vec<String>,
}

/// The vessel of the mesh at `path` (its folder is the vessel file's).
pub fn bare_mesh_vessel(path: &Path, given: &GivenBody) -> Result<BareMeshVessel, InputError> {
    let mesh = read_mesh(path)?;
    let h = closed_hydrostatics(&mesh, &Position::default())
        .map_err(|e| InputError::new(path, e.to_string()))?;
    // NaN is refused too.
    if h.volume.is_nan() || h.volume <= 0.0 {
        return Err(InputError::new(
            path,
            "the mesh displaces no water at its position (z up, the waterline at z = 0): expected a hull with its keel below z = 0",
        ));
    }
    let length = h.waterline_length.max(h.draft);
    let beam = h.waterline_breadth.max(h.draft);
    let mass = given.mass.unwrap_or(given.rho * h.volume);
    let cg = given.centre_of_gravity.unwrap_or(h.centre_of_buoyancy);
    let r = given
        .radii
        .unwrap_or([0.35 * beam, 0.25 * length, 0.25 * length]);
    let mut assumed = vec![];
    if given.mass.is_none() {
        assumed.push(format!("mass ρ∇ = {mass:.6e} kg (floating freely)"));
    }
    if given.centre_of_gravity.is_none() {
        assumed.push(format!(
            "CG at the centre of buoyancy ({:.4}, {:.4}, {:.4}) m (--cg)",
            cg.x, cg.y, cg.z
        ));
    }
    if given.radii.is_none() {
        assumed.push(format!(
            "radii of gyration {:.3}, {:.3}, {:.3} m (0.35 B, 0.25 L, 0.25 L; --radii)",
            r[0], r[1], r[2]
        ));
    }
    let file_name = path
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let kind = if h.waterplane.area > 0.0 {
        "surface"
    } else {
        "underwater"
    };
    let table = |pairs: &[(&str, f64)]| -> toml::Value {
        toml::Value::Table(
            pairs
                .iter()
                .map(|(k, v)| (k.to_string(), toml::Value::Float(*v)))
                .collect(),
        )
    };
    let mut vessel = toml::Table::new();
    vessel.insert("name".into(), file_name.clone().into());
    vessel.insert("kind".into(), kind.into());
    vessel.insert(
        "environment".into(),
        table(&[("rho", given.rho), ("g", given.g)]),
    );
    vessel.insert(
        "particulars".into(),
        table(&[
            ("lpp", length),
            ("beam", beam),
            ("draft", h.draft),
            ("mass", mass),
        ]),
    );
    vessel.insert(
        "gravity".into(),
        table(&[("x", cg.x), ("y", cg.y), ("z", cg.z)]),
    );
    vessel.insert(
        "inertia".into(),
        table(&[("r44", r[0]), ("r55", r[1]), ("r66", r[2])]),
    );
    let mut hull = toml::Table::new();
    hull.insert("mesh".into(), file_name.into());
    vessel.insert("hull".into(), toml::Value::Table(hull));
    let text = toml::to_string(&vessel).expect("a TOML table serialises");
    Ok(BareMeshVessel { text, assumed })
}
