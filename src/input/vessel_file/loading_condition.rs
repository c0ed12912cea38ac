//! A loading condition from a vessel file, for large-angle stability: the closed
//! hull mesh, the lightship, the deadweight items, the liquid in the tanks, the
//! openings and the wind data (`[hull]`, `[lightship]`, `[[item]]`, `[[tank]]`,
//! `[[opening]]`, `[weather]`; docs/vessel-format.md).
//!
//! The shipped deck-cargo barge: its closed 60 × 16 × 5 m hull encloses L B D,
//! and the condition is lightship, cargo and a half-full tank:
//!
//! ```
//! use hydro::input::vessel_file::loading_condition::load_condition;
//! use hydro::physics::mesh::enclosed_volume;
//! use std::path::Path;
//!
//! let path = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/vessels/box-barge-stability.toml"));
//! let c = load_condition(path).unwrap();
//! assert!((enclosed_volume(&c.hull.mesh).unwrap() - 60.0 * 16.0 * 5.0).abs() < 1e-6);
//! let names: Vec<&str> = c.items.iter().map(|i| i.name.as_str()).collect();
//! assert_eq!(names, ["lightship", "deck cargo", "tank ballast 1"]);
//! // 50 % of a 10 × 14 × 1.2 m tank of water at 1025 kg/m³.
//! assert!((c.items[2].mass - 0.5 * 10.0 * 14.0 * 1.2 * 1025.0).abs() < 1e-6);
//! ```

use super::field_check::Check;
use super::schema::VesselFile;
use super::sections::build_tank;
use crate::input::{InputError, read_document_text};
use crate::physics::PhysicsError;
use crate::physics::loading::large_angle::{
    FreeSurface, LoadItem, ShiftingLiquid, Wind, box_liquid_centre,
};
use crate::physics::mesh::enclosed_volume;
use crate::physics::mesh::{Datum, Mesh, hull_datum};
use crate::physics::plausibility::{displacement_against_hull, lightship_against_hull};
use crate::physics::vessel::Tank;
use nalgebra::Vector3;
use std::path::{Path, PathBuf};

/// An opening in the hull (BODY axes from CO).
#[derive(Debug, Clone, PartialEq)]
pub struct Opening {
    pub name: String,
    pub point: Vector3<f64>,
}

/// A loading condition read and checked.
#[derive(Debug, Clone)]
pub struct LoadingCondition {
    pub name: String,
    /// Its closed hull, the water, and the datum of heights and draughts.
    pub hull: ClosedHull,
    /// Lightship first, then the items, then each tank's liquid.
    pub items: Vec<LoadItem>,
    pub tanks: Vec<Tank>,
    /// The slack tanks of known shape, whose liquid can be re-levelled.
    pub liquids: Vec<ShiftingLiquid>,
    /// `[stability] fsm`: whether those liquids move in the GZ curve.
    pub free_surface: FreeSurface,
    /// `[[compartment]]`s as the buoyancy each loses flooded, and the
    /// `[[damage]]` cases; `[stability] ship` for SOLAS 7-2.
    pub compartments: Vec<crate::physics::loading::large_angle::LostBuoyancy>,
    pub damages: Vec<super::compartments::DamageCase>,
    pub ship: crate::physics::loading::damage::ShipType,
    pub openings: Vec<Opening>,
    pub wind: Option<Wind>,
    /// Numbers possible but unusual (a tank of 300 kg/m³, a condition of
    /// 1 % of the hull's volume), for the command to show.
    pub warnings: Vec<String>,
    /// How the file was read (a table's filling in place of the file's).
    pub notes: Vec<String>,
}

impl LoadingCondition {
    /// The openings as (name, BODY point), as the analyses take them.
    pub fn opening_points(&self) -> Vec<(String, Vector3<f64>)> {
        self.openings
            .iter()
            .map(|o| (o.name.clone(), o.point))
            .collect()
    }
}

/// A vessel file's closed hull and water.
#[derive(Debug, Clone)]
pub struct ClosedHull {
    pub mesh_path: PathBuf,
    pub mesh: Mesh,
    pub rho: f64,
    pub g: f64,
    /// The datum of heights and draughts: the baseline (BODY z, `[hull]
    /// baseline_z`, else the mesh's deepest point) and the draught marks.
    pub datum: Datum,
    /// Which datum was taken, for a note.
    /// What the datum was taken from when the file does not give it (the
    /// mesh's lowest point, its ends); `None` when the file gives both.
    pub datum_note: Option<String>,
}

/// Reads a vessel file's loading condition; the mesh is read relative to it.
pub fn load_condition(path: &Path) -> Result<LoadingCondition, InputError> {
    load_condition_text(path, &read_document_text(path)?)
}

/// A loading condition from vessel text as if read from `path`.
pub fn load_condition_text(path: &Path, text: &str) -> Result<LoadingCondition, InputError> {
    let (file, notes) = parse_condition_file(path, text)?;
    build_condition(path, file, notes)
}

/// A loading condition's vessel text parsed, with its `[loading]` tables
/// merged in ([`super::loading_tables::merge_tables`]) and the notes that
/// gives.
pub(super) fn parse_condition_file(
    path: &Path,
    text: &str,
) -> Result<(VesselFile, Vec<String>), InputError> {
    let mut file: VesselFile = crate::input::parse_document(path, text, "a vessel description")?;
    let notes = super::loading_tables::merge_tables(path, &mut file)?;
    Ok((file, notes))
}

/// Reads only a vessel file's closed hull (for cross curves).
pub fn load_hull(path: &Path) -> Result<ClosedHull, InputError> {
    load_hull_text(path, &read_document_text(path)?)
}

/// [`load_hull`] from vessel text as if read from `path`.
pub fn load_hull_text(path: &Path, text: &str) -> Result<ClosedHull, InputError> {
    let file: VesselFile = crate::input::parse_document(path, text, "a vessel description")?;
    build_hull(path, &file)
}

fn build_hull(path: &Path, file: &VesselFile) -> Result<ClosedHull, InputError> {
    let c = Check { path };
    let hull = file.hull.as_ref().ok_or_else(|| {
        c.fail(
            "hull",
            "missing: a loading condition stands on a closed hull mesh with its deck ([hull] mesh = \"…\"), and this file has none",
        )
    })?;
    let mesh_path = crate::input::folder_of(path).join(&hull.mesh);
    if !mesh_path.exists() {
        return Err(c.fail(
            "hull.mesh",
            format!("mesh file {} does not exist", mesh_path.display()),
        ));
    }
    let mesh = crate::input::mesh_file::read_mesh(&mesh_path)?;
    let report = mesh.check();
    if report.inconsistent_edges > 0 {
        let at = report.first_inconsistent_at.unwrap_or_default();
        return Err(InputError::new(
            &mesh_path,
            format!(
                "the panel normals are inconsistent across {} edges (one near x = {:.3}, y = {:.3}, z = {:.3} m, BODY axes)",
                report.inconsistent_edges, at.x, at.y, at.z
            ),
        ));
    }
    if report.open_edges > 0 {
        let at = report.first_open_at.unwrap_or_default();
        return Err(InputError::new(
            &mesh_path,
            format!(
                "the mesh is open ({} edges, one near x = {:.3}, y = {:.3}, z = {:.3} m, BODY axes): large-angle stability needs a closed hull with its deck",
                report.open_edges, at.x, at.y, at.z
            ),
        ));
    }
    let env = file.environment.as_ref();
    let rho = c
        .opt("environment.rho", env.and_then(|e| e.rho), Check::positive)?
        .unwrap_or(1025.0);
    let g = c
        .opt("environment.g", env.and_then(|e| e.g), Check::positive)?
        .unwrap_or(9.81);
    let perpendiculars = match (hull.aft_perpendicular_x, hull.fore_perpendicular_x) {
        (Some(aft), Some(fore)) => Some([
            c.finite("hull.aft_perpendicular_x", aft)?,
            c.finite("hull.fore_perpendicular_x", fore)?,
        ]),
        (None, None) => None,
        (Some(_), None) => {
            return Err(c.fail(
                "hull.fore_perpendicular_x",
                "missing: give both perpendiculars, or neither",
            ));
        }
        (None, Some(_)) => {
            return Err(c.fail(
                "hull.aft_perpendicular_x",
                "missing: give both perpendiculars, or neither",
            ));
        }
    };
    let baseline_z = hull
        .baseline_z
        .map(|z| c.finite("hull.baseline_z", z))
        .transpose()?;
    let datum = hull_datum(&mesh, baseline_z, perpendiculars).map_err(|e| {
        let field = match &e {
            PhysicsError::InvalidValue { what, .. } if what == "perpendiculars" => {
                "hull.aft_perpendicular_x"
            }
            _ => "hull.baseline_z",
        };
        c.fail(field, e.to_string())
    })?;
    let datum_note =
        (!(datum.baseline_given && datum.perpendiculars_given)).then(|| datum_description(&datum));
    Ok(ClosedHull {
        mesh_path,
        mesh,
        rho,
        g,
        datum,
        datum_note,
    })
}

pub(super) fn build_condition(
    path: &Path,
    file: VesselFile,
    mut notes: Vec<String>,
) -> Result<LoadingCondition, InputError> {
    let c = Check { path };
    let hull = build_hull(path, &file)?;
    let (mesh, rho) = (&hull.mesh, hull.rho);
    let keel_z = hull.datum.baseline_z;
    if !(500.0..=2000.0).contains(&rho) {
        return Err(c.fail(
            "environment.rho",
            format!("water density {rho} kg/m³: expected 500 … 2000 kg/m³ for a loading condition"),
        ));
    }
    let (lo, hi) = mesh.extent();
    let height =
        |field: &str, z: Option<f64>, kg: Option<f64>| item_height(&c, keel_z, field, z, kg);
    // Masses on board: within the hull's extent and half its size around it.
    let margin = 0.5 * mesh.size();
    let on_board = |field: &str, p: Vector3<f64>| -> Result<Vector3<f64>, InputError> {
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            if p[k] < lo[k] - margin || p[k] > hi[k] + margin {
                return Err(c.fail(
                    &format!("{field}.{axis}"),
                    format!(
                        "{axis} = {:.3} m is far outside the hull ({:.3} … {:.3} m): a mass of the condition must be on board",
                        p[k], lo[k], hi[k]
                    ),
                ));
            }
        }
        Ok(p)
    };
    let lightship = file.lightship.as_ref().ok_or_else(|| {
        c.fail(
            "lightship",
            "missing: a loading condition starts from the lightship mass and centre",
        )
    })?;
    let mut items = vec![LoadItem {
        name: "lightship".into(),
        mass: c.positive("lightship.mass", lightship.mass)?,
        centre: Vector3::new(
            c.finite("lightship.x", lightship.x)?,
            c.opt("lightship.y", lightship.y, Check::finite)?
                .unwrap_or(0.0),
            height("lightship", lightship.z, lightship.kg)?,
        ),
        free_surface_moments: [0.0; 2],
    }];
    for (i, it) in file.item.iter().enumerate() {
        let label = it.label(i);
        let f = |n: &str| format!("{label}.{n}");
        items.push(LoadItem {
            name: it.name.clone(),
            mass: c.positive(&f("mass"), it.mass)?,
            centre: on_board(
                &label,
                Vector3::new(
                    c.finite(&f("x"), it.x)?,
                    c.opt(&f("y"), it.y, Check::finite)?.unwrap_or(0.0),
                    height(&label, it.z, it.kg)?,
                ),
            )?,
            free_surface_moments: [0.0; 2],
        });
    }
    let slack = 1e-9 * mesh.size();
    let mut space_warnings = Vec::new();
    let (tanks, liquids) = condition_tanks(
        &c,
        &file,
        (lo, hi, slack),
        &mut items,
        (mesh, &mut notes, &mut space_warnings),
    )?;
    let only_lightship = file.item.is_empty() && tanks.is_empty();
    let mut warnings = condition_warnings(&c, mesh, rho, &items, &tanks, only_lightship)?;
    let openings = condition_openings(&c, &file, (lo, hi, slack), &height)?;
    let wind = condition_wind(&c, &file)?;
    let (compartments, damages) =
        super::compartments::damage_cases(&c, &file, (mesh, &mut notes, &mut space_warnings))?;
    warnings.extend(space_warnings);
    let (ship, free_surface) = stability_choices(&file);
    Ok(LoadingCondition {
        name: file.name,
        hull,
        items,
        tanks,
        liquids,
        free_surface,
        compartments,
        damages,
        ship,
        openings,
        wind,
        warnings,
        notes,
    })
}

/// `[stability]`'s ship type (default cargo) and free-surface method
/// (default the true shift).
fn stability_choices(
    file: &VesselFile,
) -> (crate::physics::loading::damage::ShipType, FreeSurface) {
    let ship = match file.stability.as_ref().and_then(|s| s.ship) {
        None | Some(super::schema::ShipName::Cargo) => {
            crate::physics::loading::damage::ShipType::Cargo
        }
        Some(super::schema::ShipName::Passenger) => {
            crate::physics::loading::damage::ShipType::Passenger
        }
    };
    let free_surface = match file.stability.as_ref().and_then(|s| s.fsm) {
        None | Some(super::schema::FsmName::Shift) => FreeSurface::Shift,
        Some(super::schema::FsmName::Code) => FreeSurface::Code,
    };
    (ship, free_surface)
}

/// A condition's numbers judged against its hull (`physics::plausibility`):
/// each tank's density, and the whole displacement against ρ V of the closed
/// hull wholly submerged. Refusals name the field; unusual values are the
/// warnings returned.
fn condition_warnings(
    c: &Check,
    mesh: &Mesh,
    rho: f64,
    items: &[LoadItem],
    tanks: &[Tank],
    only_lightship: bool,
) -> Result<Vec<String>, InputError> {
    let mut warnings = Vec::new();
    super::sections::judge_tank_densities(c, tanks, &mut warnings)?;
    if let Ok(whole) = enclosed_volume(mesh) {
        let mass: f64 = items.iter().map(|i| i.mass).sum();
        let field = if only_lightship {
            "lightship.mass"
        } else {
            "lightship.mass (with the items and tanks)"
        };
        c.judge(
            field,
            displacement_against_hull(mass, rho, whole),
            &mut warnings,
        )?;
        if !only_lightship {
            c.judge(
                "lightship.mass",
                lightship_against_hull(items[0].mass, rho, whole),
                &mut warnings,
            )?;
        }
    }
    Ok(warnings)
}

/// One line saying which datum was taken, for a note.
fn datum_description(datum: &Datum) -> String {
    // Shortest round-trip form: the number as the user wrote it.
    let number = |v: f64| format!("{}", v + 0.0);
    let heights = if datum.baseline_given {
        format!(
            "heights and draughts from the moulded baseline at z = {} m ([hull] baseline_z)",
            number(datum.baseline_z)
        )
    } else {
        format!(
            "heights and draughts from the mesh's lowest point, z = {} m; give [hull] baseline_z where a dome or keel hangs below the moulded baseline",
            number(datum.baseline_z)
        )
    };
    let [aft, fore] = datum.marks;
    let marks = if datum.perpendiculars_given {
        format!(
            "draughts at the perpendiculars, x = {} and {} m",
            number(aft),
            number(fore)
        )
    } else {
        format!(
            "draughts at the mesh's ends, x = {} and {} m (give [hull] aft_perpendicular_x and fore_perpendicular_x for the perpendiculars)",
            number(aft),
            number(fore)
        )
    };
    format!("{heights}; {marks}")
}

/// A height by field, z and kg, as [`item_height`] reads it.
type ItemHeight<'a> = dyn Fn(&str, Option<f64>, Option<f64>) -> Result<f64, InputError> + 'a;

/// A height as BODY z (m from CO, down): `z`, or `kg` above the keel at
/// `keel_z`; one of the two.
fn item_height(
    c: &Check,
    keel_z: f64,
    field: &str,
    z: Option<f64>,
    kg: Option<f64>,
) -> Result<f64, InputError> {
    match (z, kg) {
        (Some(z), None) => c.finite(&format!("{field}.z"), z),
        (None, Some(kg)) => Ok(keel_z - c.finite(&format!("{field}.kg"), kg)?),
        (Some(_), Some(_)) => Err(c.fail(
            &format!("{field}.kg"),
            "give the height as z (m from CO, down) or as kg (m above the keel), not both",
        )),
        (None, None) => Err(c.fail(
            &format!("{field}.z"),
            "missing: the height as z (m from CO, down) or kg (m above the keel)",
        )),
    }
}

/// The tanks of `[[tank]]`, each within the hull's extent (`lo`, `hi`, to
/// `slack`), the liquid of each that holds any as an item (its free
/// surface's moments when slack; its centroid from its shape when known),
/// and the slack liquids of known shape that can move.
fn condition_tanks(
    c: &Check,
    file: &VesselFile,
    (lo, hi, slack): (Vector3<f64>, Vector3<f64>, f64),
    items: &mut Vec<LoadItem>,
    (hull, notes, warnings): (&Mesh, &mut Vec<String>, &mut Vec<String>),
) -> Result<(Vec<Tank>, Vec<ShiftingLiquid>), InputError> {
    let mut tanks = Vec::new();
    let mut liquids = Vec::new();
    for (i, t) in file.tank.iter().enumerate() {
        let spaces = super::sections::HullSpaces {
            hull,
            notes: &mut *notes,
            warnings: &mut *warnings,
        };
        // A tank of a shape is its shape within the hull; one given by its
        // capacity alone is checked by its centre.
        let tank = build_tank(c, i, t, None, Some(spaces))?;
        let at = tank.centre;
        let inside = tank.geometry.is_some()
            || (0..3).all(|k| at[k] >= lo[k] - slack && at[k] <= hi[k] + slack);
        if !inside {
            return Err(c.fail(
                &format!("tank[{i}].x"),
                format!(
                    "tank '{}' reaches outside the hull mesh (x {:.3} … {:.3}, y {:.3} … {:.3}, z {:.3} … {:.3} m)",
                    tank.name, lo.x, hi.x, lo.y, hi.y, lo.z, hi.z
                ),
            ));
        }
        let liquid = match &tank.geometry {
            Some(g) if tank.volume > 0.0 => {
                let field = format!("tank[{i}]");
                let fail = |e: PhysicsError| c.fail(&field, e.to_string());
                let mesh = crate::physics::loading::tanks::tank_mesh(&g.shape, &tank.centre)
                    .map_err(fail)?;
                let mass = tank.density * tank.volume;
                Some(
                    ShiftingLiquid::new(
                        &format!("tank {}", tank.name),
                        mesh,
                        tank.volume / g.permeability,
                        (mass, tank.density),
                    )
                    .map_err(fail)?,
                )
            }
            _ => None,
        };
        if tank.volume > 0.0 {
            let centre = match (&liquid, t.height) {
                (Some(l), _) => l.upright,
                (None, Some(h)) => box_liquid_centre(&tank.centre, h, tank.volume, tank.capacity),
                (None, None) => tank.centre,
            };
            let moments = if tank.is_slack() {
                [
                    tank.density * tank.transverse_surface_inertia,
                    tank.density * tank.longitudinal_surface_inertia,
                ]
            } else {
                [0.0; 2]
            };
            items.push(LoadItem {
                name: format!("tank {}", tank.name),
                mass: tank.density * tank.volume,
                centre,
                free_surface_moments: moments,
            });
        }
        if let Some(l) = liquid
            && tank.is_slack()
        {
            liquids.push(l);
        }
        tanks.push(tank);
    }
    Ok((tanks, liquids))
}

/// The openings of `[[opening]]`: within the hull's length and breadth,
/// above the keel, and at most one hull depth above the deck (vents and air
/// pipes stand above it).
fn condition_openings(
    c: &Check,
    file: &VesselFile,
    (lo, hi, slack): (Vector3<f64>, Vector3<f64>, f64),
    height: &ItemHeight,
) -> Result<Vec<Opening>, InputError> {
    let depth = hi.z - lo.z;
    let mut openings = Vec::new();
    for (i, o) in file.opening.iter().enumerate() {
        let f = |n: &str| format!("opening[{i}].{n}");
        let point = Vector3::new(
            c.finite(&f("x"), o.x)?,
            c.finite(&f("y"), o.y)?,
            height(&format!("opening[{i}]"), o.z, o.kg)?,
        );
        let height_field = if o.kg.is_some() { "kg" } else { "z" };
        let outside = if point.x < lo.x - slack || point.x > hi.x + slack {
            Some("x")
        } else if point.y < lo.y - slack || point.y > hi.y + slack {
            Some("y")
        } else if point.z > hi.z + slack || point.z < lo.z - depth {
            Some(height_field)
        } else {
            None
        };
        if let Some(field) = outside {
            return Err(c.fail(
                &f(field),
                format!(
                    "opening '{}' at ({:.3}, {:.3}, {:.3}) m is outside the hull (x {:.3} … {:.3}, y {:.3} … {:.3}, z from {:.3} down to the keel at {:.3} m)",
                    o.name, point.x, point.y, point.z, lo.x, hi.x, lo.y, hi.y, lo.z - depth, hi.z
                ),
            ));
        }
        openings.push(Opening {
            name: o.name.clone(),
            point,
        });
    }
    Ok(openings)
}

/// The wind of `[weather]` for the IS Code's weather criterion.
fn condition_wind(c: &Check, file: &VesselFile) -> Result<Option<Wind>, InputError> {
    file.weather
        .as_ref()
        .map(|w| -> Result<Wind, InputError> {
            Ok(Wind {
                lateral_area: c.positive("weather.lateral_area", w.lateral_area)?,
                lateral_lever: c.positive("weather.lateral_lever", w.lateral_lever)?,
                wind_pressure: c
                    .opt("weather.wind_pressure", w.wind_pressure, Check::positive)?
                    .unwrap_or(504.0),
                bilge_keel_area: c
                    .opt(
                        "weather.bilge_keel_area",
                        w.bilge_keel_area,
                        Check::non_negative,
                    )?
                    .unwrap_or(0.0),
                sharp_bilges: w.sharp_bilges.unwrap_or(false),
            })
        })
        .transpose()
}
