//! What a vessel file gives `hydro hull`: its hull mesh and quadrature, and
//! the body's mass, CG, ρ and g (of a loading condition: its items' totals).

use super::loading_condition::load_condition_text;
use super::schema::QuadratureName;
use super::{load_vessel_text, parse_vessel_text};
use crate::input::InputError;
use crate::physics::Vector3;
use std::path::{Path, PathBuf};

/// A hull and its body from a vessel file.
#[derive(Debug, Clone, PartialEq)]
pub struct HullSource {
    /// The mesh file, found from the vessel file's folder.
    pub mesh: PathBuf,
    pub quadrature: Option<QuadratureName>,
    /// kg.
    pub mass: f64,
    pub centre_of_gravity: Vector3<f64>,
    pub rho: f64,
    pub g: f64,
    /// `[hull] baseline_z`, when the file gives it.
    pub baseline_z: Option<f64>,
    /// The reader's notes and warnings on the file.
    pub notes: Vec<String>,
    pub warnings: Vec<String>,
}

/// The hull of the vessel file `text` read as `name`.
pub fn hull_source(name: &Path, text: &str) -> Result<HullSource, InputError> {
    let file = parse_vessel_text(name, text)?;
    let quadrature = file.hull.as_ref().and_then(|h| h.quadrature);
    if file.lightship.is_some() {
        // A loading condition: its mesh, and the mass and CG of its items.
        let condition = load_condition_text(name, text)?;
        let totals = crate::physics::loading::large_angle::condition_totals(&condition.items);
        let datum = condition.hull.datum;
        return Ok(HullSource {
            mesh: condition.hull.mesh_path,
            quadrature,
            mass: totals.mass,
            centre_of_gravity: totals.centre_of_gravity,
            rho: condition.hull.rho,
            g: condition.hull.g,
            baseline_z: datum.baseline_given.then_some(datum.baseline_z),
            notes: vec![],
            warnings: condition.warnings,
        });
    }
    let section = file.hull.as_ref().ok_or_else(|| {
        InputError::new(
            name,
            "missing section: `hydro hull` on a vessel file needs [hull] mesh = \"…\" (or give the mesh file itself)",
        )
        .in_field("hull")
    })?;
    let mesh = crate::input::folder_of(name).join(&section.mesh);
    let baseline_z = section.baseline_z;
    let loaded = load_vessel_text(name, text)?;
    let v = &loaded.vessel;
    Ok(HullSource {
        mesh,
        quadrature,
        mass: v.mass,
        centre_of_gravity: v.centre_of_gravity,
        rho: v.environment.rho,
        g: v.environment.g,
        baseline_z,
        notes: loaded.notes,
        warnings: loaded.warnings,
    })
}
