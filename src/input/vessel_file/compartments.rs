//! `[[compartment]]` and `[[damage]]` of a loading condition, checked: each
//! compartment a closed shape inside the hull's extent with its
//! permeability (given, or by its use), no two overlapping, and each damage
//! case naming compartments that exist.

use super::field_check::Check;
use super::schema::{CompartmentSection, CompartmentUseName, TankSection, VesselFile};
use crate::input::InputError;
use crate::physics::loading::damage::CompartmentUse;
use crate::physics::loading::large_angle::LostBuoyancy;
use crate::physics::loading::spaces::winding_number;
use crate::physics::loading::tanks::tank_mesh;
use crate::physics::mesh::Mesh;
use nalgebra::Vector3;

/// A damage case: its name and the compartments it floods.
#[derive(Debug, Clone)]
pub struct DamageCase {
    pub name: String,
    pub flooded: Vec<LostBuoyancy>,
}

/// The compartments of the file, each as the buoyancy it loses when
/// flooded: its shape within the closed hull (notes say how much lay
/// outside), no two overlapping; and its damage cases.
pub(super) fn damage_cases(
    c: &Check,
    file: &VesselFile,
    (hull, notes, warnings): (&Mesh, &mut Vec<String>, &mut Vec<String>),
) -> Result<(Vec<LostBuoyancy>, Vec<DamageCase>), InputError> {
    let mut compartments: Vec<LostBuoyancy> = Vec::new();
    for (i, s) in file.compartment.iter().enumerate() {
        let field = |n: &str| format!("compartment[{i}].{n}");
        if compartments.iter().any(|k| k.name == s.name) {
            return Err(c.fail(
                &field("name"),
                format!(
                    "'{}' is named twice: compartments need their own names",
                    s.name
                ),
            ));
        }
        let permeability = permeability(c, i, s)?;
        let (geometry, centre) =
            super::tank_geometry::tank_geometry(c, ("compartment", i), &as_tank(s, permeability))?;
        let geometry = geometry.ok_or_else(|| {
            c.fail(
                &field("shape"),
                "missing: a compartment needs its shape (length, breadth and height of a box, or shape with its sizes, or a mesh)",
            )
        })?;
        let label = format!("compartment '{}'", s.name);
        let (geometry, centre) = super::tank_geometry::cut_to_hull(
            c,
            (&label, &field(if s.mesh.is_some() { "mesh" } else { "x" })),
            (geometry, centre),
            hull,
            (&mut *notes, &mut *warnings),
        )?;
        let mesh = tank_mesh(&geometry.shape, &centre)
            .map_err(|e| c.fail(&field("shape"), e.to_string()))?;
        if let Some(other) = compartments.iter().find(|o| overlap(&o.mesh, &mesh)) {
            return Err(c.fail(
                &field("name"),
                format!(
                    "compartment '{}' overlaps '{}': watertight compartments share at most their boundaries",
                    s.name, other.name
                ),
            ));
        }
        compartments.push(LostBuoyancy {
            name: s.name.clone(),
            mesh,
            permeability: geometry.permeability,
        });
    }
    let mut cases = Vec::new();
    for (i, d) in file.damage.iter().enumerate() {
        let field = format!("damage[{i}].compartments");
        if d.compartments.is_empty() {
            return Err(c.fail(
                &field,
                "empty: a damage case floods one compartment or more",
            ));
        }
        let mut flooded = Vec::new();
        for name in &d.compartments {
            let found = compartments
                .iter()
                .find(|k| &k.name == name)
                .ok_or_else(|| {
                    let names: Vec<&str> = compartments.iter().map(|k| k.name.as_str()).collect();
                    let nearest = crate::input::nearest_name(name, &names)
                        .map(|n| format!("; did you mean '{n}'?"))
                        .unwrap_or_default();
                    c.fail(
                        &field,
                        format!("no [[compartment]] is named '{name}'{nearest}"),
                    )
                })?;
            if flooded.iter().any(|k: &LostBuoyancy| &k.name == name) {
                return Err(c.fail(&field, format!("'{name}' is named twice")));
            }
            flooded.push(found.clone());
        }
        cases.push(DamageCase {
            name: d.name.clone(),
            flooded,
        });
    }
    if !file.damage.is_empty() && file.compartment.is_empty() {
        return Err(c.fail(
            "compartment",
            "missing: the damage cases flood compartments that are not described",
        ));
    }
    Ok((compartments, cases))
}

/// μ: given, or by its use; one of the two.
fn permeability(c: &Check, i: usize, s: &CompartmentSection) -> Result<Option<f64>, InputError> {
    let field = |n: &str| format!("compartment[{i}].{n}");
    Ok(match (s.permeability, s.usage) {
        (Some(_), Some(_)) => {
            return Err(c.fail(
                &field("use"),
                "give the permeability or the use it follows from, not both",
            ));
        }
        (Some(mu), None) => Some(mu),
        (None, Some(u)) => Some(
            match u {
                CompartmentUseName::Stores => CompartmentUse::Stores,
                CompartmentUseName::Accommodation => CompartmentUse::Accommodation,
                CompartmentUseName::Machinery => CompartmentUse::Machinery,
                CompartmentUseName::Void => CompartmentUse::Void,
                CompartmentUseName::Liquid => CompartmentUse::Liquid,
                CompartmentUseName::DryCargo => CompartmentUse::DryCargo,
                CompartmentUseName::Container => CompartmentUse::Container,
                CompartmentUseName::RoRo => CompartmentUse::RoRo,
            }
            .permeability(),
        ),
        (None, None) => {
            return Err(c.fail(
                &field("permeability"),
                "missing: the compartment's permeability (0–1), or its use (stores, accommodation, machinery, void, liquid, dry-cargo, container, ro-ro)",
            ));
        }
    })
}

/// The compartment's shape fields as a tank's, for the one shape reader.
fn as_tank(s: &CompartmentSection, permeability: Option<f64>) -> TankSection {
    TankSection {
        name: s.name.clone(),
        x: s.x,
        y: s.y,
        z: s.z,
        length: s.length,
        breadth: s.breadth,
        height: s.height,
        shape: s.shape,
        diameter: s.diameter,
        section: s.section.clone(),
        mesh: s.mesh.clone(),
        permeability,
        ..TankSection::default()
    }
}

/// Points per axis sampled where two compartments' boxes overlap.
const OVERLAP_SAMPLES: usize = 9;

/// Whether two closed meshes share volume: their bounding boxes overlap in
/// volume and a point of a 9 × 9 × 9 grid inside that overlap (cell
/// centres) lies inside both, by the winding number (the solid angle each
/// face subtends, summed over 4π: 1 inside, 0 outside).
fn overlap(a: &Mesh, b: &Mesh) -> bool {
    let ((alo, ahi), (blo, bhi)) = (a.extent(), b.extent());
    let (lo, hi) = (alo.sup(&blo), ahi.inf(&bhi));
    let size = a.size().min(b.size());
    if (0..3).any(|k| hi[k] - lo[k] <= 1e-9 * size) {
        return false;
    }
    let n = OVERLAP_SAMPLES;
    (0..n * n * n).any(|k| {
        let t = |j: usize| (j as f64 + 0.5) / n as f64;
        let p = Vector3::new(
            lo.x + (hi.x - lo.x) * t(k % n),
            lo.y + (hi.y - lo.y) * t(k / n % n),
            lo.z + (hi.z - lo.z) * t(k / (n * n)),
        );
        winding_number(a, &p).abs() > 0.5 && winding_number(b, &p).abs() > 0.5
    })
}
