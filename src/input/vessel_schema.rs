//! The vessel file's schema: the serde types of every section, as written in
//! `docs/vessel-format.md`. Checking and building happen in `vessel_file`.

use serde::Deserialize;
use std::collections::BTreeMap;

#[derive(Debug, Deserialize, Clone)]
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
    pub lightship: Option<LightshipSection>,
    #[serde(default)]
    pub item: Vec<ItemSection>,
    #[serde(default)]
    pub opening: Vec<OpeningSection>,
    pub weather: Option<WeatherSection>,
}

/// The empty ship: a loading condition's first mass (`hydro stability`).
#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct LightshipSection {
    pub mass: f64,
    pub x: f64,
    pub y: Option<f64>,
    pub z: Option<f64>,
    pub kg: Option<f64>,
}

/// A deadweight item of a loading condition.
#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct ItemSection {
    pub name: String,
    pub mass: f64,
    pub x: f64,
    pub y: Option<f64>,
    pub z: Option<f64>,
    pub kg: Option<f64>,
}

/// An opening through which water floods the hull (downflooding).
#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct OpeningSection {
    pub name: String,
    pub x: f64,
    pub y: f64,
    pub z: Option<f64>,
    pub kg: Option<f64>,
}

/// Wind and bilge data for the IS Code weather criterion (2.3).
#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct WeatherSection {
    pub lateral_area: f64,
    pub lateral_lever: f64,
    pub wind_pressure: Option<f64>,
    pub bilge_keel_area: Option<f64>,
    pub sharp_bilges: Option<bool>,
}

/// A hull mesh whose hydrostatics at rest (upright, at the still waterline) give
/// the volume, centre of buoyancy and waterplane.
#[derive(Debug, Deserialize, Clone)]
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

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct EnvironmentSection {
    pub rho: Option<f64>,
    pub g: Option<f64>,
}

#[derive(Debug, Deserialize, Clone)]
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

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct GravitySection {
    pub x: Option<f64>,
    pub y: Option<f64>,
    pub z: Option<f64>,
    pub kg: Option<f64>,
}

#[derive(Debug, Deserialize, Clone)]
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

#[derive(Debug, Deserialize, Clone)]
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

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct MetacentricSection {
    pub gm_t: Option<f64>,
    pub gm_l: Option<f64>,
}

#[derive(Debug, Deserialize, Clone)]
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
    pub percent: Option<f64>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct LoadSection {
    pub name: String,
    pub mass: f64,
    pub rope_length: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct InertiaSection {
    pub r44: Option<f64>,
    pub r55: Option<f64>,
    pub r66: Option<f64>,
    pub ix: Option<f64>,
    pub iy: Option<f64>,
    pub iz: Option<f64>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct HydrodynamicsSection {
    /// Base path (no extension) of a WAMIT run, relative to the vessel file.
    pub wamit: Option<String>,
    /// Body k (1-based) of a multi-body WAMIT run, the others held fixed.
    pub body: Option<f64>,
    /// A ShipX/VERES `.re7` (with its `.hyd` beside it), relative to the vessel file.
    pub veres: Option<String>,
    /// The VERES run's speed to take (m/s), default 0: the nearest in the file.
    pub speed: Option<f64>,
    /// A NEMOH (v2 or v3) result folder, relative to the vessel file.
    pub nemoh: Option<String>,
    /// A Capytaine dataset (NetCDF-3), relative to the vessel file.
    pub capytaine: Option<String>,
    /// The point a Capytaine body's rotations are about (Capytaine's axes, z up, m).
    pub rotation_centre: Option<[f64; 3]>,
    /// CSV table of A_ij(ω), B_ij(ω), relative to the vessel file.
    pub table: Option<String>,
    /// Inline rows: `omega` plus any of `a11`..`a66`, `b11`..`b66`.
    pub rows: Option<Vec<BTreeMap<String, f64>>>,
    pub added_mass: Option<ConstantAddedMass>,
    /// Several loading conditions (`[[hydrodynamics.condition]]`), each a draught
    /// with its own data; then the data fields above stay empty.
    #[serde(default)]
    pub condition: Vec<HydrodynamicsSection>,
    /// A condition's draught (m); only inside a condition.
    pub draft: Option<f64>,
    /// A condition's own sections, replacing the file's for that condition.
    pub particulars: Option<ParticularsSection>,
    pub gravity: Option<GravitySection>,
    pub buoyancy: Option<BuoyancySection>,
    pub waterplane: Option<WaterplaneSection>,
    pub metacentric: Option<MetacentricSection>,
    pub inertia: Option<InertiaSection>,
}

#[derive(Debug, Deserialize, Clone)]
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
