//! The vessel description file (TOML or JSON, one schema; the extension picks the
//! parser), checked and turned into a [`Vessel`]. The format is documented in
//! `docs/vessel-format.md`.

use super::{InputError, read_text, wamit};
use crate::physics::periods::{AddedMass, FrequencyTable};
use crate::physics::stability::{morrish_kb, rectangular_surface_inertia};
use crate::physics::vessel::{
    Dynamics, Environment, Kind, Particulars, SuspendedLoad, Tank, Vessel, VesselType,
    estimated_radii_of_gyration, rigid_body_mass,
};
use crate::physics::waterplane::{self, AreaTable, Waterplane};
use nalgebra::{Matrix6, Vector3};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VesselFile {
    pub name: String,
    pub kind: KindName,
    #[serde(rename = "type")]
    pub vessel_type: Option<TypeName>,
    pub environment: Option<EnvironmentSection>,
    pub particulars: Option<ParticularsSection>,
    pub gravity: Option<GravitySection>,
    pub buoyancy: Option<BuoyancySection>,
    pub waterplane: Option<WaterplaneSection>,
    pub metacentric: Option<MetacentricSection>,
    #[serde(default)]
    pub tank: Vec<TankSection>,
    #[serde(default)]
    pub load: Vec<LoadSection>,
    pub inertia: Option<InertiaSection>,
    pub hydrodynamics: Option<HydrodynamicsSection>,
    pub ballast: Option<BallastSection>,
    pub hull: Option<HullSection>,
}

/// A hull mesh whose hydrostatics at rest (upright, at the still waterline) give
/// the volume, centre of buoyancy and waterplane.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HullSection {
    /// `.gdf` or `.stl`, relative to the vessel file.
    pub mesh: String,
    /// `exact` (default) or `wamit` (one point a panel for the waterplane moments).
    pub quadrature: Option<QuadratureName>,
}

#[derive(Debug, Deserialize, Clone, Copy)]
#[serde(rename_all = "lowercase")]
pub enum QuadratureName {
    Exact,
    Wamit,
}

#[derive(Debug, Deserialize, Clone, Copy)]
#[serde(rename_all = "lowercase")]
pub enum KindName {
    Surface,
    Underwater,
}

#[derive(Debug, Deserialize, Clone, Copy)]
#[serde(rename_all = "lowercase")]
pub enum TypeName {
    Tanker,
    Offshore,
    Semisub,
    Other,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvironmentSection {
    pub rho: Option<f64>,
    pub g: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParticularsSection {
    pub lpp: Option<f64>,
    pub beam: Option<f64>,
    pub draft: Option<f64>,
    pub volume: Option<f64>,
    pub mass: Option<f64>,
    pub block_coefficient: Option<f64>,
    pub weight: Option<f64>,
    pub buoyancy: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GravitySection {
    pub x: Option<f64>,
    pub y: Option<f64>,
    pub z: Option<f64>,
    pub kg: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BuoyancySection {
    pub x: Option<f64>,
    pub y: Option<f64>,
    pub z: Option<f64>,
    pub kb: Option<f64>,
    pub estimate: Option<KbEstimate>,
}

#[derive(Debug, Deserialize, Clone, Copy)]
#[serde(rename_all = "lowercase")]
pub enum KbEstimate {
    Morrish,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaterplaneSection {
    pub area: Option<f64>,
    pub lcf: Option<f64>,
    pub tcf: Option<f64>,
    pub i_t: Option<f64>,
    pub i_l: Option<f64>,
    pub i_xy: Option<f64>,
    pub outline: Option<Vec<[f64; 2]>>,
    pub half: Option<bool>,
    pub rectangle: Option<bool>,
    pub c_wp: Option<f64>,
    pub c_il: Option<f64>,
    pub area_table: Option<Vec<[f64; 2]>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MetacentricSection {
    pub gm_t: Option<f64>,
    pub gm_l: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TankSection {
    pub name: String,
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub length: Option<f64>,
    pub breadth: Option<f64>,
    pub height: Option<f64>,
    pub capacity: Option<f64>,
    pub i_t: Option<f64>,
    pub i_l: Option<f64>,
    pub density: Option<f64>,
    pub volume: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadSection {
    pub name: String,
    pub mass: f64,
    pub rope_length: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InertiaSection {
    pub r44: Option<f64>,
    pub r55: Option<f64>,
    pub r66: Option<f64>,
    pub ix: Option<f64>,
    pub iy: Option<f64>,
    pub iz: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HydrodynamicsSection {
    /// Base path (no extension) of a WAMIT run, relative to the vessel file.
    pub wamit: Option<String>,
    /// CSV table of A_ij(ω), B_ij(ω), relative to the vessel file.
    pub table: Option<String>,
    /// Inline rows: `omega` plus any of `a11`..`a66`, `b11`..`b66`.
    pub rows: Option<Vec<BTreeMap<String, f64>>>,
    pub added_mass: Option<ConstantAddedMass>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstantAddedMass {
    pub a33: Option<f64>,
    pub a44: Option<f64>,
    pub a55: Option<f64>,
    pub kappa33: Option<f64>,
    pub kappa44: Option<f64>,
    pub kappa55: Option<f64>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct BallastSection {
    #[serde(default)]
    pub pump: Vec<PumpSection>,
    /// L, one row a tank, one column a pump: V̇ = L p.
    pub flow_matrix: Option<Vec<Vec<f64>>>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct PumpSection {
    pub name: String,
    /// Largest flow in the positive direction (m³/s, ≥ 0).
    pub max_flow: f64,
    /// Largest flow in the negative direction (m³/s, ≥ 0, applied as −min_flow).
    pub max_reverse_flow: Option<f64>,
    /// Time constant T_j of the pump's first-order dynamics (s).
    pub time_constant: f64,
}

/// A vessel file read and checked: the physics description plus what the ballast
/// commands need.
#[derive(Debug, Clone)]
pub struct LoadedVessel {
    pub path: PathBuf,
    pub vessel: Vessel,
    pub dynamics: Option<Dynamics>,
    pub ballast: Option<BallastSection>,
    /// Notes for the user (estimates made, defaults taken).
    pub notes: Vec<String>,
}

/// Parses vessel text; the format follows the file name's extension.
pub fn parse_vessel_text(path: &Path, text: &str) -> Result<VesselFile, InputError> {
    super::parse_document(path, text, "a vessel description")
}

/// Field checks that name the field.
struct Check<'a> {
    path: &'a Path,
}

impl Check<'_> {
    fn fail(&self, field: &str, message: impl Into<String>) -> InputError {
        InputError::new(self.path, message).in_field(field)
    }
    fn finite(&self, field: &str, v: f64) -> Result<f64, InputError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.fail(field, format!("expected a finite number, got {v}")))
        }
    }
    fn positive(&self, field: &str, v: f64) -> Result<f64, InputError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.fail(field, format!("expected a positive number, got {v}")))
        }
    }
    fn non_negative(&self, field: &str, v: f64) -> Result<f64, InputError> {
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(self.fail(field, format!("expected a number ≥ 0, got {v}")))
        }
    }
    fn opt<F: Fn(&Self, &str, f64) -> Result<f64, InputError>>(
        &self,
        field: &str,
        v: Option<f64>,
        f: F,
    ) -> Result<Option<f64>, InputError> {
        v.map(|v| f(self, field, v)).transpose()
    }
}

/// Reads, parses and checks a vessel file; WAMIT and table files it names are
/// read relative to it.
pub fn load_vessel(path: &Path) -> Result<LoadedVessel, InputError> {
    let text = read_text(path)?;
    load_vessel_text(path, &text)
}

/// Parses and checks vessel text as if read from `path` (for built-in vessels).
pub fn load_vessel_text(path: &Path, text: &str) -> Result<LoadedVessel, InputError> {
    let file = parse_vessel_text(path, text)?;
    build_vessel(path, file)
}

struct WamitRun {
    rho: f64,
    g: f64,
    mass: f64,
    volume: f64,
    cg: Vector3<f64>,
    cb: Vector3<f64>,
    restoring: Matrix6<f64>,
    rigid_body_mass: Matrix6<f64>,
    table: FrequencyTable,
    external_damping: Matrix6<f64>,
    external_stiffness: Matrix6<f64>,
}

fn read_wamit(
    vessel_path: &Path,
    base: &str,
    env: Option<&EnvironmentSection>,
) -> Result<WamitRun, InputError> {
    let dir = vessel_path.parent().unwrap_or(Path::new("."));
    let stem = dir.join(base);
    let with_ext = |e: &str| PathBuf::from(format!("{}.{e}", stem.display()));
    let read = |e: &str| -> Result<(PathBuf, String), InputError> {
        let p = with_ext(e);
        if !p.exists() {
            return Err(InputError::new(
                vessel_path,
                format!("WAMIT file {} does not exist", p.display()),
            )
            .in_field("hydrodynamics.wamit"));
        }
        let t = read_text(&p)?;
        Ok((p, t))
    };
    let (out_path, out_text) = read("out")?;
    let summary = wamit::parse_out(&out_path, &out_text)?;
    let (frc_path, frc_text) = read("frc")?;
    let frc = wamit::parse_frc(&frc_path, &frc_text)?;
    let (one_path, one_text) = read("1")?;
    let coefficients = wamit::parse_added_mass(&one_path, &one_text)?;
    let (hst_path, hst_text) = read("hst")?;
    let hst = wamit::parse_hst(&hst_path, &hst_text)?;

    let need = |v: Option<f64>, what: &str| {
        v.ok_or_else(|| InputError::new(&out_path, format!("no '{what}' line found")))
    };
    let ulen = summary.length_scale.unwrap_or(1.0);
    let g = match env.and_then(|e| e.g) {
        Some(g) => g,
        None => need(summary.gravity, "Gravity:")?,
    };
    let volume = need(summary.volume(), "Volumes (VOLX,VOLY,VOLZ):")? * ulen.powi(3);
    let cb = summary
        .centre_of_buoyancy_body()
        .ok_or_else(|| InputError::new(&out_path, "no 'Center of Buoyancy' line found"))?
        * ulen;
    let (rho, cg, mass, mrb, damping, stiffness) = match frc {
        wamit::ForceControl::Matrices {
            rho,
            centre_of_gravity,
            mass,
            damping,
            stiffness,
        } => {
            let rho = env.and_then(|e| e.rho).unwrap_or(rho);
            let m = mass.ok_or_else(|| {
                InputError::new(
                    &frc_path,
                    "the mass matrix flag is 0: hydro needs the body's mass matrix",
                )
            })?;
            let body = crate::physics::frames::wamit_to_body(&m);
            (
                rho,
                crate::physics::frames::wamit_point_to_body(&centre_of_gravity),
                body[(0, 0)],
                body,
                damping
                    .map(|d| crate::physics::frames::wamit_to_body(&d))
                    .unwrap_or_else(Matrix6::zeros),
                stiffness
                    .map(|k| crate::physics::frames::wamit_to_body(&k))
                    .unwrap_or_else(Matrix6::zeros),
            )
        }
        wamit::ForceControl::Radii { vcg, radii } => {
            let rho = match env.and_then(|e| e.rho) {
                Some(r) => r,
                None => need(summary.water_density, "Water density:")?,
            };
            let mass = rho * volume;
            let m = wamit::radii_mass_matrix(mass, vcg, &radii);
            let cg = Vector3::new(0.0, 0.0, -vcg);
            (
                rho,
                cg,
                mass,
                crate::physics::frames::wamit_to_body(&m),
                Matrix6::zeros(),
                Matrix6::zeros(),
            )
        }
    };
    let (table, _infinite) = wamit::dimensional_table(&coefficients, rho, ulen);
    Ok(WamitRun {
        rho,
        g,
        mass,
        volume,
        cg,
        cb,
        restoring: wamit::dimensional_restoring(&hst, rho, g, ulen),
        rigid_body_mass: mrb,
        table,
        external_damping: damping,
        external_stiffness: stiffness,
    })
}

fn build_vessel(path: &Path, file: VesselFile) -> Result<LoadedVessel, InputError> {
    let c = Check { path };
    let mut notes = Vec::new();
    let kind = match file.kind {
        KindName::Surface => Kind::Surface,
        KindName::Underwater => Kind::Underwater,
    };
    let vessel_type = match file.vessel_type.unwrap_or(TypeName::Other) {
        TypeName::Tanker => VesselType::Tanker,
        TypeName::Offshore => VesselType::Offshore,
        TypeName::Semisub => VesselType::Semisub,
        TypeName::Other => VesselType::Other,
    };
    if file.name.trim().is_empty() {
        return Err(c.fail("name", "expected a non-empty name"));
    }
    let hydro = file.hydrodynamics.as_ref();
    let wamit_run = match hydro.and_then(|h| h.wamit.as_deref()) {
        Some(base) => Some(read_wamit(path, base, file.environment.as_ref())?),
        None => None,
    };
    let default_env = Environment::default();
    let rho = match (file.environment.as_ref().and_then(|e| e.rho), &wamit_run) {
        (Some(r), _) => c.positive("environment.rho", r)?,
        (None, Some(w)) => w.rho,
        (None, None) => default_env.rho,
    };
    let g = match (file.environment.as_ref().and_then(|e| e.g), &wamit_run) {
        (Some(g), _) => c.positive("environment.g", g)?,
        (None, Some(w)) => w.g,
        (None, None) => default_env.g,
    };
    let environment = Environment { rho, g };

    let p = file.particulars.as_ref();
    let length = c.opt("particulars.lpp", p.and_then(|p| p.lpp), Check::positive)?;
    let beam = c.opt("particulars.beam", p.and_then(|p| p.beam), Check::positive)?;
    let draft = c.opt(
        "particulars.draft",
        p.and_then(|p| p.draft),
        Check::positive,
    )?;
    let particulars = match (length, beam, draft) {
        (Some(length), Some(beam), Some(draft)) => Some(Particulars {
            length,
            beam,
            draft,
        }),
        _ => None,
    };
    let given_volume = c.opt(
        "particulars.volume",
        p.and_then(|p| p.volume),
        Check::positive,
    )?;
    let given_mass = c.opt("particulars.mass", p.and_then(|p| p.mass), Check::positive)?;
    let block = c.opt(
        "particulars.block_coefficient",
        p.and_then(|p| p.block_coefficient),
        Check::positive,
    )?;
    let weight = c.opt(
        "particulars.weight",
        p.and_then(|p| p.weight),
        Check::positive,
    )?;
    let buoyancy_force = c.opt(
        "particulars.buoyancy",
        p.and_then(|p| p.buoyancy),
        Check::positive,
    )?;
    if let Some(cb) = block
        && cb > 1.0
    {
        return Err(c.fail(
            "particulars.block_coefficient",
            format!("expected a number in (0, 1], got {cb}"),
        ));
    }
    let block_volume = match (block, particulars) {
        (Some(cb), Some(pp)) => Some(cb * pp.length * pp.beam * pp.draft),
        (Some(_), None) => {
            return Err(c.fail(
                "particulars.block_coefficient",
                "needs lpp, beam and draft to give the volume",
            ));
        }
        _ => None,
    };
    let hull = match &file.hull {
        Some(h) => Some(hull_hydrostatics(path, h)?),
        None => None,
    };
    let volume_in = given_volume
        .or(block_volume)
        .or(buoyancy_force.map(|b| b / (rho * g)))
        .or(hull.as_ref().map(|h| h.volume));
    let mass_in = given_mass.or(weight.map(|w| w / g));
    let (mass, volume) = match (kind, mass_in, volume_in, &wamit_run) {
        (_, None, None, Some(w)) => (w.mass, w.volume),
        (_, Some(m), None, Some(w)) => (m, w.volume),
        (_, None, Some(v), Some(w)) => (w.mass, v),
        (Kind::Surface, Some(m), Some(v), _) => {
            let from_volume = rho * v;
            if (m - from_volume).abs() > 1e-3 * from_volume {
                return Err(c.fail(
                    "particulars.mass",
                    format!("mass {m} kg and volume {v} m³ disagree by more than 0.1 % (ρ∇ = {from_volume:.1} kg); with a hull mesh, `hydro hull --equilibrium` finds where it floats"),
                ));
            }
            (m, v)
        }
        (Kind::Underwater, Some(m), Some(v), _) => (m, v),
        (Kind::Surface, Some(m), None, None) => (m, m / rho),
        (Kind::Surface, None, Some(v), None) => (rho * v, v),
        (Kind::Underwater, _, _, None) => {
            return Err(c.fail("particulars", "an underwater vehicle needs both its mass (or weight) and its volume (or buoyancy)"));
        }
        (Kind::Surface, None, None, None) => {
            return Err(c.fail(
                "particulars",
                "expected the displacement as volume, mass or block_coefficient",
            ));
        }
    };

    // Centre of gravity.
    let height = |field: &str, value: f64, from_keel: &str| -> Result<f64, InputError> {
        let t = draft.ok_or_else(|| {
            c.fail(
                field,
                format!("{from_keel} needs particulars.draft to place it from CO"),
            )
        })?;
        Ok(t - c.finite(field, value)?)
    };
    let cg = match (&file.gravity, &wamit_run) {
        (Some(gs), _) => {
            let x = c.opt("gravity.x", gs.x, Check::finite)?.unwrap_or(0.0);
            let y = c.opt("gravity.y", gs.y, Check::finite)?.unwrap_or(0.0);
            let z = match (gs.z, gs.kg) {
                (Some(_), Some(_)) => {
                    return Err(c.fail(
                        "gravity",
                        "give either z (from CO, down) or kg (above the keel), not both",
                    ));
                }
                (Some(z), None) => c.finite("gravity.z", z)?,
                (None, Some(kg)) => height("gravity.kg", kg, "kg")?,
                (None, None) => {
                    return Err(c.fail(
                        "gravity",
                        "expected z (from CO, down) or kg (above the keel)",
                    ));
                }
            };
            Vector3::new(x, y, z)
        }
        (None, Some(w)) => w.cg,
        (None, None) => {
            return Err(c.fail(
                "gravity",
                "missing section: expected the centre of gravity (x, y and z or kg)",
            ));
        }
    };

    // Waterplane (needed by the Morrish estimate of KB).
    let wp_section = file.waterplane.as_ref();
    let mut waterplane = match (wp_section, &hull) {
        (Some(_), Some(_)) => {
            return Err(c.fail(
                "waterplane",
                "give either a waterplane or a hull mesh, not both",
            ));
        }
        (Some(w), None) => Some(build_waterplane(&c, w, particulars)?),
        (None, Some(h)) => Some(h.waterplane),
        (None, None) => None,
    };
    if let (Some(wp), Some(pp)) = (&waterplane, particulars)
        && wp.lcf.abs() > pp.length / 2.0
    {
        return Err(c.fail(
            "waterplane",
            format!(
                "the centre of flotation x = {:.3} m lies outside the hull length",
                wp.lcf
            ),
        ));
    }

    let cb = match (&file.buoyancy, &wamit_run) {
        (Some(bs), _) => {
            let x = c.opt("buoyancy.x", bs.x, Check::finite)?.unwrap_or(0.0);
            let y = c.opt("buoyancy.y", bs.y, Check::finite)?.unwrap_or(0.0);
            let z =
                match (bs.z, bs.kb, bs.estimate) {
                    (Some(z), None, None) => c.finite("buoyancy.z", z)?,
                    (None, Some(kb), None) => height("buoyancy.kb", kb, "kb")?,
                    (None, None, Some(KbEstimate::Morrish)) => {
                        let t = draft.ok_or_else(|| {
                            c.fail(
                                "buoyancy.estimate",
                                "the Morrish estimate needs particulars.draft",
                            )
                        })?;
                        let area = waterplane.map(|w| w.area).ok_or_else(|| {
                            c.fail(
                                "buoyancy.estimate",
                                "the Morrish estimate needs the waterplane area",
                            )
                        })?;
                        notes.push("KB estimated by Morrish's formula (5T/2 − ∇/A_wp)/3".into());
                        t - morrish_kb(t, volume, area)
                    }
                    (None, None, None) => return Err(c.fail(
                        "buoyancy",
                        "expected z (from CO, down), kb (above the keel) or estimate = \"morrish\"",
                    )),
                    _ => return Err(c.fail("buoyancy", "give only one of z, kb and estimate")),
                };
            Some(Vector3::new(x, y, z))
        }
        (None, Some(w)) => Some(w.cb),
        (None, None) => hull.as_ref().map(|h| h.centre_of_buoyancy),
    };
    if waterplane.is_none()
        && let Some(w) = &wamit_run
    {
        waterplane = Some(crate::physics::restoring::waterplane_from_restoring_matrix(
            &w.restoring,
            rho * g,
            volume,
            mass * g,
            &cg,
            cb.as_ref().unwrap_or(&w.cb),
        ));
    }
    let area_table = match wp_section.and_then(|w| w.area_table.as_ref()) {
        Some(rows) => Some(build_area_table(&c, rows, waterplane.as_ref())?),
        None => None,
    };

    let m = file.metacentric.as_ref();
    let given_gm_t = c.opt("metacentric.gm_t", m.and_then(|m| m.gm_t), Check::finite)?;
    let given_gm_l = c.opt("metacentric.gm_l", m.and_then(|m| m.gm_l), Check::finite)?;

    let mut tanks = Vec::new();
    for (i, t) in file.tank.iter().enumerate() {
        tanks.push(build_tank(&c, i, t, particulars)?);
    }
    let mut loads = Vec::new();
    for (i, l) in file.load.iter().enumerate() {
        let f = |name: &str| format!("load[{i}].{name}");
        loads.push(SuspendedLoad {
            name: l.name.clone(),
            mass: c.positive(&f("mass"), l.mass)?,
            rope_length: c.positive(&f("rope_length"), l.rope_length)?,
            suspension_point: Vector3::new(
                c.finite(&f("x"), l.x)?,
                c.finite(&f("y"), l.y)?,
                c.finite(&f("z"), l.z)?,
            ),
        });
    }

    let vessel = Vessel {
        name: file.name.clone(),
        kind,
        vessel_type,
        environment,
        particulars,
        mass,
        volume,
        centre_of_gravity: cg,
        centre_of_buoyancy: cb,
        waterplane,
        area_table,
        given_gm_t,
        given_gm_l,
        tanks,
        loads,
        restoring_matrix: wamit_run.as_ref().map(|w| w.restoring),
    };
    let dynamics = build_dynamics(&c, path, &file, &vessel, wamit_run, &mut notes)?;
    if let Some(b) = &file.ballast {
        check_ballast(&c, b, vessel.tanks.len())?;
    }
    Ok(LoadedVessel {
        path: path.to_path_buf(),
        vessel,
        dynamics,
        ballast: file.ballast,
        notes,
    })
}

fn hull_hydrostatics(
    path: &Path,
    h: &HullSection,
) -> Result<crate::physics::mesh::MeshHydrostatics, InputError> {
    use crate::physics::mesh::{Position, Quadrature, hydrostatics};
    let mesh_path = path.parent().unwrap_or(Path::new(".")).join(&h.mesh);
    if !mesh_path.exists() {
        return Err(InputError::new(
            path,
            format!("mesh file {} does not exist", mesh_path.display()),
        )
        .in_field("hull.mesh"));
    }
    let mesh = super::mesh_file::read_mesh(&mesh_path)?;
    let report = mesh.check();
    if report.inconsistent_edges > 0 {
        return Err(InputError::new(
            &mesh_path,
            format!(
                "the panel normals are inconsistent across {} edges",
                report.inconsistent_edges
            ),
        ));
    }
    let quadrature = match h.quadrature.unwrap_or(QuadratureName::Exact) {
        QuadratureName::Exact => Quadrature::Exact,
        QuadratureName::Wamit => Quadrature::Centroid,
    };
    hydrostatics(&mesh, &Position::default(), quadrature)
        .map_err(|e| InputError::new(&mesh_path, e.to_string()))
}

fn build_waterplane(
    c: &Check,
    w: &WaterplaneSection,
    particulars: Option<Particulars>,
) -> Result<Waterplane, InputError> {
    let direct = w.area.is_some() || w.i_t.is_some() || w.i_l.is_some();
    let outline = w.outline.is_some();
    let rectangle = w.rectangle == Some(true);
    let coefficients = w.c_wp.is_some() || w.c_il.is_some();
    let forms = [direct, outline, rectangle, coefficients]
        .iter()
        .filter(|&&f| f)
        .count();
    if forms != 1 {
        return Err(c.fail(
            "waterplane",
            format!("expected exactly one form: area with i_t and i_l, outline, rectangle = true, or c_wp with c_il (found {forms})"),
        ));
    }
    let need_pp = |form: &str| {
        particulars.ok_or_else(|| {
            c.fail(
                "waterplane",
                format!("the {form} form needs particulars.lpp, beam and draft"),
            )
        })
    };
    if direct {
        let need = |field: &str, v: Option<f64>| {
            v.ok_or_else(|| {
                c.fail(
                    &format!("waterplane.{field}"),
                    "missing: the direct form needs area, i_t and i_l",
                )
            })
        };
        return Ok(Waterplane {
            area: c.positive("waterplane.area", need("area", w.area)?)?,
            lcf: c
                .opt("waterplane.lcf", w.lcf, Check::finite)?
                .unwrap_or(0.0),
            tcf: c
                .opt("waterplane.tcf", w.tcf, Check::finite)?
                .unwrap_or(0.0),
            transverse_inertia: c.positive("waterplane.i_t", need("i_t", w.i_t)?)?,
            longitudinal_inertia: c.positive("waterplane.i_l", need("i_l", w.i_l)?)?,
            product_inertia: c
                .opt("waterplane.i_xy", w.i_xy, Check::finite)?
                .unwrap_or(0.0),
            is_upper_bound: false,
        });
    }
    if let Some(points) = &w.outline {
        for (i, p) in points.iter().enumerate() {
            c.finite(&format!("waterplane.outline[{i}]"), p[0])?;
            c.finite(&format!("waterplane.outline[{i}]"), p[1])?;
            if w.half == Some(true) && p[1] < 0.0 {
                return Err(c.fail(
                    &format!("waterplane.outline[{i}]"),
                    format!("a starboard half needs y ≥ 0, got {}", p[1]),
                ));
            }
        }
        let full = if w.half == Some(true) {
            waterplane::mirror_starboard_half(points)
        } else {
            points.clone()
        };
        return waterplane::from_polygon(&full)
            .map_err(|e| c.fail("waterplane.outline", e.to_string()));
    }
    if rectangle {
        let pp = need_pp("rectangle")?;
        return Ok(waterplane::rectangular_bound(pp.length, pp.beam));
    }
    let pp = need_pp("coefficient")?;
    let c_wp = c.positive(
        "waterplane.c_wp",
        w.c_wp.ok_or_else(|| {
            c.fail(
                "waterplane.c_wp",
                "missing: the coefficient form needs c_wp and c_il",
            )
        })?,
    )?;
    let c_il = c.positive(
        "waterplane.c_il",
        w.c_il.ok_or_else(|| {
            c.fail(
                "waterplane.c_il",
                "missing: the coefficient form needs c_wp and c_il",
            )
        })?,
    )?;
    if c_wp > 1.0 {
        return Err(c.fail(
            "waterplane.c_wp",
            format!("expected a number in (0, 1], got {c_wp}"),
        ));
    }
    let lcf = c
        .opt("waterplane.lcf", w.lcf, Check::finite)?
        .unwrap_or(0.0);
    Ok(waterplane::from_coefficients(
        pp.length, pp.beam, c_wp, c_il, lcf,
    ))
}

fn build_area_table(
    c: &Check,
    rows: &[[f64; 2]],
    waterplane: Option<&Waterplane>,
) -> Result<AreaTable, InputError> {
    if rows.len() < 2 {
        return Err(c.fail(
            "waterplane.area_table",
            "expected at least 2 rows [sinkage_m, area_m2]",
        ));
    }
    for (i, r) in rows.iter().enumerate() {
        let f = format!("waterplane.area_table[{i}]");
        c.finite(&f, r[0])?;
        c.positive(&f, r[1])?;
        if i > 0 && r[0] <= rows[i - 1][0] {
            return Err(c.fail(&f, "sinkage must increase strictly from row to row"));
        }
    }
    let table = AreaTable {
        sinkage: rows.iter().map(|r| r[0]).collect(),
        area: rows.iter().map(|r| r[1]).collect(),
    };
    if !(table.sinkage[0] <= 0.0 && *table.sinkage.last().unwrap() >= 0.0) {
        return Err(c.fail(
            "waterplane.area_table",
            "the sinkage column must span 0 (the still waterline)",
        ));
    }
    if let Some(wp) = waterplane {
        let a0 = table.area_at(0.0);
        if (a0 - wp.area).abs() > 0.01 * wp.area {
            return Err(c.fail(
                "waterplane.area_table",
                format!(
                    "A_wp(0) = {a0} m² differs from the waterplane area {} m² by more than 1 %",
                    wp.area
                ),
            ));
        }
    }
    Ok(table)
}

fn build_tank(
    c: &Check,
    i: usize,
    t: &TankSection,
    particulars: Option<Particulars>,
) -> Result<Tank, InputError> {
    let f = |name: &str| format!("tank[{i}].{name}");
    let centre = Vector3::new(
        c.finite(&f("x"), t.x)?,
        c.finite(&f("y"), t.y)?,
        c.finite(&f("z"), t.z)?,
    );
    if let Some(pp) = particulars
        && (centre.x.abs() > pp.length / 2.0 * 1.05 || centre.y.abs() > pp.beam / 2.0 * 1.05)
    {
        return Err(c.fail(
            &f("x"),
            format!(
                "tank '{}' at ({}, {}) lies outside the hull's extent (±{} m, ±{} m)",
                t.name,
                centre.x,
                centre.y,
                pp.length / 2.0,
                pp.beam / 2.0
            ),
        ));
    }
    let box_dims = (t.length, t.breadth, t.height);
    let (capacity, i_t, i_l) = match box_dims {
        (Some(l), Some(b), Some(h)) => {
            let (l, b, h) = (
                c.positive(&f("length"), l)?,
                c.positive(&f("breadth"), b)?,
                c.positive(&f("height"), h)?,
            );
            let (it, il) = rectangular_surface_inertia(l, b);
            if t.capacity.is_some() || t.i_t.is_some() {
                return Err(c.fail(
                    &f("capacity"),
                    "give either length, breadth and height, or capacity with i_t",
                ));
            }
            (l * b * h, it, il)
        }
        (None, None, None) => {
            let cap = c.positive(
                &f("capacity"),
                t.capacity.ok_or_else(|| {
                    c.fail(
                        &f("capacity"),
                        "missing: give length, breadth and height, or capacity with i_t",
                    )
                })?,
            )?;
            let it = c.non_negative(
                &f("i_t"),
                t.i_t.ok_or_else(|| {
                    c.fail(
                        &f("i_t"),
                        "missing: the free-surface moment of inertia (m⁴)",
                    )
                })?,
            )?;
            let il = c.opt(&f("i_l"), t.i_l, Check::non_negative)?.unwrap_or(0.0);
            (cap, it, il)
        }
        _ => {
            return Err(c.fail(
                &f("length"),
                "a rectangular tank needs all of length, breadth and height",
            ));
        }
    };
    let volume = c
        .opt(&f("volume"), t.volume, Check::non_negative)?
        .unwrap_or(0.0);
    if volume > capacity * (1.0 + 1e-12) {
        return Err(c.fail(
            &f("volume"),
            format!("current volume {volume} m³ is above the capacity {capacity} m³"),
        ));
    }
    Ok(Tank {
        name: t.name.clone(),
        centre,
        capacity,
        volume,
        density: c
            .opt(&f("density"), t.density, Check::positive)?
            .unwrap_or(1025.0),
        transverse_surface_inertia: i_t,
        longitudinal_surface_inertia: i_l,
    })
}

fn check_ballast(c: &Check, b: &BallastSection, tanks: usize) -> Result<(), InputError> {
    for (j, p) in b.pump.iter().enumerate() {
        let f = |n: &str| format!("ballast.pump[{j}].{n}");
        c.non_negative(&f("max_flow"), p.max_flow)?;
        c.opt(
            &f("max_reverse_flow"),
            p.max_reverse_flow,
            Check::non_negative,
        )?;
        c.positive(&f("time_constant"), p.time_constant)?;
    }
    if let Some(l) = &b.flow_matrix {
        if l.len() != tanks {
            return Err(c.fail(
                "ballast.flow_matrix",
                format!("expected {tanks} rows (one a tank), found {}", l.len()),
            ));
        }
        for (i, row) in l.iter().enumerate() {
            if row.len() != b.pump.len() {
                return Err(c.fail(
                    &format!("ballast.flow_matrix[{i}]"),
                    format!(
                        "expected {} columns (one a pump), found {}",
                        b.pump.len(),
                        row.len()
                    ),
                ));
            }
            for v in row {
                c.finite(&format!("ballast.flow_matrix[{i}]"), *v)?;
            }
        }
    }
    Ok(())
}

fn build_dynamics(
    c: &Check,
    path: &Path,
    file: &VesselFile,
    vessel: &Vessel,
    wamit_run: Option<WamitRun>,
    notes: &mut Vec<String>,
) -> Result<Option<Dynamics>, InputError> {
    let Some(h) = &file.hydrodynamics else {
        return Ok(None);
    };
    let forms = [
        h.wamit.is_some(),
        h.table.is_some(),
        h.rows.is_some(),
        h.added_mass.is_some(),
    ]
    .iter()
    .filter(|&&f| f)
    .count();
    if forms != 1 {
        return Err(c.fail(
            "hydrodynamics",
            format!("expected exactly one of wamit, table, rows and added_mass (found {forms})"),
        ));
    }
    let m = vessel.mass;
    let radii_or_inertia = |notes: &mut Vec<String>| -> Result<([f64; 3], bool), InputError> {
        if let Some(i) = &file.inertia {
            let pick = |r: Option<f64>,
                        inertia: Option<f64>,
                        rn: &str,
                        iname: &str|
             -> Result<f64, InputError> {
                match (r, inertia) {
                    (Some(r), None) => Ok(m * c.positive(&format!("inertia.{rn}"), r)?.powi(2)),
                    (None, Some(v)) => c.positive(&format!("inertia.{iname}"), v),
                    _ => Err(c.fail(
                        &format!("inertia.{rn}"),
                        format!("expected exactly one of {rn} (m) and {iname} (kg m²)"),
                    )),
                }
            };
            return Ok((
                [
                    pick(i.r44, i.ix, "r44", "ix")?,
                    pick(i.r55, i.iy, "r55", "iy")?,
                    pick(i.r66, i.iz, "r66", "iz")?,
                ],
                false,
            ));
        }
        let pp = vessel.particulars.ok_or_else(|| {
            c.fail(
                "inertia",
                "missing: no inertia given and no lpp, beam to estimate it",
            )
        })?;
        let r = estimated_radii_of_gyration(vessel.vessel_type, pp.length, pp.beam)
            .ok_or_else(|| c.fail("inertia", "missing: give r44, r55, r66 (or ix, iy, iz), or a type (tanker, offshore, semisub) to estimate them"))?;
        notes.push(format!(
            "inertia estimated from radii of gyration by vessel type: R44 = {:.2} m, R55 = {:.2} m, R66 = {:.2} m",
            r[0], r[1], r[2]
        ));
        Ok(([m * r[0] * r[0], m * r[1] * r[1], m * r[2] * r[2]], true))
    };
    if let Some(w) = wamit_run {
        let (rigid_body_mass, estimate) = if file.inertia.is_some() {
            let (inertia, est) = radii_or_inertia(notes)?;
            (rigid_body_mass(m, &vessel.centre_of_gravity, inertia), est)
        } else {
            (w.rigid_body_mass, false)
        };
        return Ok(Some(Dynamics {
            rigid_body_mass,
            inertia_is_estimate: estimate,
            added_mass: AddedMass::Table(w.table),
            external_damping: w.external_damping,
            external_stiffness: w.external_stiffness,
        }));
    }
    let (inertia, estimate) = radii_or_inertia(notes)?;
    let mrb = rigid_body_mass(m, &vessel.centre_of_gravity, inertia);
    let added_mass = if let Some(a) = &h.added_mass {
        let mut am = Matrix6::zeros();
        let masses = [m, inertia[0], inertia[1]];
        for (k, (value, kappa, name)) in [
            (a.a33, a.kappa33, "33"),
            (a.a44, a.kappa44, "44"),
            (a.a55, a.kappa55, "55"),
        ]
        .into_iter()
        .enumerate()
        {
            let d = 2 + k;
            am[(d, d)] = match (value, kappa) {
                (Some(v), None) => {
                    c.non_negative(&format!("hydrodynamics.added_mass.a{name}"), v)?
                }
                (None, Some(r)) => {
                    masses[k]
                        * c.non_negative(&format!("hydrodynamics.added_mass.kappa{name}"), r)?
                }
                (None, None) => 0.0,
                _ => {
                    return Err(c.fail(
                        &format!("hydrodynamics.added_mass.a{name}"),
                        format!("give a{name} or kappa{name}, not both"),
                    ));
                }
            };
        }
        // Constant added mass is given about the CF, where the decoupled equations hold.
        let cf = vessel
            .waterplane
            .map(|w| Vector3::new(w.lcf, w.tcf, 0.0))
            .unwrap_or_else(Vector3::zeros);
        AddedMass::Constant {
            added_mass: crate::physics::frames::matrix_about_origin(&am, &cf),
            damping: Matrix6::zeros(),
        }
    } else if let Some(rows) = &h.rows {
        AddedMass::Table(super::added_mass_table::table_from_rows(
            path,
            "hydrodynamics.rows",
            rows,
        )?)
    } else {
        let rel = h.table.as_deref().expect("one form is present");
        let table_path = path.parent().unwrap_or(Path::new(".")).join(rel);
        if !table_path.exists() {
            return Err(c.fail(
                "hydrodynamics.table",
                format!("file {} does not exist", table_path.display()),
            ));
        }
        AddedMass::Table(super::added_mass_table::read_csv(&table_path)?)
    };
    Ok(Some(Dynamics {
        rigid_body_mass: mrb,
        inertia_is_estimate: estimate,
        added_mass,
        external_damping: Matrix6::zeros(),
        external_stiffness: Matrix6::zeros(),
    }))
}
