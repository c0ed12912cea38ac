//! The vessel file's schema: the serde types of every section, as written in
//! `docs/vessel-format.md`. Checking and building happen in `vessel_file`.
//!
//! The types deserialize a file as written and refuse a misspelt key:
//!
//! ```
//! use hydro::input::vessel_file::schema::VesselFile;
//!
//! let file: VesselFile = toml::from_str("name = \"Barge\"\nkind = \"surface\"\n[particulars]\nlpp = 60.0\n").unwrap();
//! assert_eq!(file.particulars.unwrap().lpp, Some(60.0));
//! let e = toml::from_str::<VesselFile>("name = \"Barge\"\nkind = \"surface\"\n[particulars]\nlength = 60.0\n");
//! assert!(e.unwrap_err().to_string().contains("unknown field `length`"));
//! ```

use schemars::JsonSchema;
use serde::Deserialize;
use std::collections::BTreeMap;

#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VesselFile {
    /// The JSON Schema the file follows (`hydro schema vessel`), for editors;
    /// not read otherwise.
    #[serde(rename = "$schema")]
    pub schema: Option<String>,
    /// The vessel's name, shown in every report title.
    pub name: String,
    /// `surface` (floating) or `underwater` (submerged vehicle).
    pub kind: KindName,
    /// Vessel type for estimated radii of gyration: tanker, offshore, semisub, other (default other).
    #[serde(rename = "type")]
    pub vessel_type: Option<TypeName>,
    /// Water density and gravity (default 1025 kg/m³, 9.81 m/s²).
    pub environment: Option<EnvironmentSection>,
    /// Main dimensions and displacement.
    pub particulars: Option<ParticularsSection>,
    /// The centre of gravity.
    pub gravity: Option<GravitySection>,
    /// The centre of buoyancy.
    pub buoyancy: Option<BuoyancySection>,
    /// The waterplane: area and moments, an outline, a rectangle or form coefficients.
    pub waterplane: Option<WaterplaneSection>,
    /// GM given directly (overrides the geometry).
    pub metacentric: Option<MetacentricSection>,
    /// Tanks, one table each (`[[tank]]`).
    #[serde(default)]
    pub tank: Vec<TankSection>,
    /// Suspended loads, one table each (`[[load]]`).
    #[serde(default)]
    pub load: Vec<LoadSection>,
    /// Radii of gyration or moments of inertia about the CG (for `periods`).
    pub inertia: Option<InertiaSection>,
    /// Added mass and damping (for `periods`, `response`).
    pub hydrodynamics: Option<HydrodynamicsSection>,
    /// Pumps and their flow matrix (for `pretrim`).
    pub ballast: Option<BallastSection>,
    /// A hull mesh whose hydrostatics at rest give volume, CB and waterplane.
    pub hull: Option<HullSection>,
    /// The empty ship of a loading condition (for `stability`).
    pub lightship: Option<LightshipSection>,
    /// Deadweight items of a loading condition (`[[item]]`).
    #[serde(default)]
    pub item: Vec<ItemSection>,
    /// Openings through which water floods the hull (`[[opening]]`).
    #[serde(default)]
    pub opening: Vec<OpeningSection>,
    /// Wind and bilge data for the IS Code weather criterion.
    pub weather: Option<WeatherSection>,
    /// How `hydro stability` takes the slack tanks' free surfaces.
    pub stability: Option<StabilitySection>,
    /// Watertight compartments that damage may flood (`[[compartment]]`).
    #[serde(default)]
    pub compartment: Vec<CompartmentSection>,
    /// Damage cases, each flooding compartments (`[[damage]]`, for `hydro damage`).
    #[serde(default)]
    pub damage: Vec<DamageSection>,
    /// Read-out stations and permissible values for `hydro strength`.
    pub strength: Option<StrengthSection>,
    /// Items and tank fillings from CSV tables (a spreadsheet's export).
    pub loading: Option<LoadingSection>,
    /// Mooring lines as linear springs and dampers (K_p, D), about CO.
    pub mooring: Option<SpringSection>,
    /// A positioning controller's gains (K_p, K_d), about CO.
    pub control: Option<SpringSection>,
}

/// Linear stiffness and damping added to G and D (reference §5: G + K_p,
/// B + K_d): moorings or a DP controller, BODY axes about CO.
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SpringSection {
    /// K_p: six diagonal values (N/m for surge, sway, heave; N·m/rad for roll,
    /// pitch, yaw) or a 6 × 6 matrix.
    pub stiffness: Option<MatrixInput>,
    /// D or K_d: six diagonal values (N·s/m, N·m·s/rad) or a 6 × 6 matrix.
    pub damping: Option<MatrixInput>,
}

/// Six diagonal values or a full 6 × 6 matrix (rows).
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(untagged)]
pub enum MatrixInput {
    Diagonal(Vec<f64>),
    Full(Vec<Vec<f64>>),
}

/// The empty ship: a loading condition's first mass (`hydro stability`).
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LightshipSection {
    /// Mass (kg).
    pub mass: f64,
    /// x of the CG (m, from CO, forward).
    pub x: f64,
    /// y of the CG (m, to starboard; default 0).
    pub y: Option<f64>,
    /// z of the CG (m, from CO, down); or give kg.
    pub z: Option<f64>,
    /// Height of the CG above the keel (m); or give z.
    pub kg: Option<f64>,
    /// Its weight along her length for `hydro strength`: points (x m, kg/m),
    /// linear between them, x not decreasing (two at one x make a step).
    /// Must hold `mass` at `x` (0.1 %); or give `[[lightship.block]]`s.
    pub curve: Option<Vec<[f64; 2]>>,
    /// Its weight along her length as blocks, each spread evenly.
    #[serde(default)]
    pub block: Vec<BlockSection>,
}

/// A part of the lightship spread evenly between two stations.
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BlockSection {
    /// From x (m, from CO, forward) …
    pub x_aft: f64,
    /// … to x (m).
    pub x_fore: f64,
    /// Mass (kg).
    pub mass: f64,
}

/// Longitudinal strength (`hydro strength`): read-out stations and the
/// permissible values.
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StrengthSection {
    /// Read-out stations, x (m, from CO, forward) increasing; default 21
    /// evenly from end to end of the hull mesh.
    pub stations: Option<Vec<f64>>,
    /// Permissible values (`[[strength.limit]]`): one row holds along her
    /// whole length; more are linear between them.
    #[serde(default)]
    pub limit: Vec<LimitSection>,
}

/// Permissible still-water values at a station (magnitudes).
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LimitSection {
    /// x (m, from CO, forward).
    pub x: f64,
    /// |shear force| (N).
    pub shear: f64,
    /// Hogging bending moment (N·m).
    pub hogging: f64,
    /// Sagging bending moment, as a magnitude (N·m).
    pub sagging: f64,
}

impl ItemSection {
    /// How messages name the `i`-th item: `item[i]`, after the table's
    /// file and line when a table gave it.
    pub fn label(&self, i: usize) -> String {
        match &self.origin {
            Some(origin) => format!("{origin}: item[{i}]"),
            None => format!("item[{i}]"),
        }
    }
}

/// A loading condition's tables, relative to the vessel file.
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LoadingSection {
    /// Items, one a row: `name`, `mass_kg` or `mass_t`, `x_m`, `y_m`, `z_m`
    /// or `kg_m`, `length_m`; appended after the `[[item]]`s.
    pub items: Option<String>,
    /// Tank fillings, one a row: `tank` and one of `percent`, `volume_m3`,
    /// `mass_kg`, `mass_t`, `level_m`, `ullage_m`; optional `density_kg_m3`.
    pub fillings: Option<String>,
}

/// A deadweight item of a loading condition.
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ItemSection {
    /// Name of the item.
    pub name: String,
    /// Mass (kg).
    pub mass: f64,
    /// x of its centre (m, from CO, forward).
    pub x: f64,
    /// y of its centre (m, to starboard; default 0).
    pub y: Option<f64>,
    /// z of its centre (m, from CO, down); or give kg.
    pub z: Option<f64>,
    /// Height of its centre above the keel (m); or give z.
    pub kg: Option<f64>,
    /// Its length (m) for `hydro strength`: spread evenly over x ± length/2;
    /// without it a point load.
    pub length: Option<f64>,
    /// Where a table gave it (`[loading] items`), for the messages.
    #[serde(skip)]
    #[schemars(skip)]
    pub origin: Option<String>,
}

/// An opening through which water floods the hull (downflooding).
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OpeningSection {
    /// Name of the opening.
    pub name: String,
    /// x (m, from CO, forward).
    pub x: f64,
    /// y (m, to starboard).
    pub y: f64,
    /// z (m, from CO, down); or give kg.
    pub z: Option<f64>,
    /// Height above the keel (m); or give z.
    pub kg: Option<f64>,
}

/// How `hydro stability` treats the loading condition.
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StabilitySection {
    /// `shift` (default): each slack tank of known shape has its liquid
    /// re-levelled at every heel and trim of the GZ curve; `code`: every
    /// slack tank by its upright moment, GZ − FSM sin φ/Δ.
    pub fsm: Option<FsmName>,
    /// `cargo` (default) or `passenger`: SOLAS II-1 Reg. 7-2's θ_min and
    /// θ_max for the survival factor of `hydro damage`.
    pub ship: Option<ShipName>,
}

/// The ship's type for SOLAS II-1 Reg. 7-2.
#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq, JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum ShipName {
    Cargo,
    Passenger,
}

/// A watertight compartment: its shape as a tank's (a box by x, y, z and
/// its sizes, a cylinder, a prism or a closed mesh) and its permeability,
/// given or by its use.
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CompartmentSection {
    pub name: String,
    /// Centre (m from CO, BODY axes); not for a mesh.
    pub x: Option<f64>,
    pub y: Option<f64>,
    pub z: Option<f64>,
    pub length: Option<f64>,
    pub breadth: Option<f64>,
    pub height: Option<f64>,
    /// box (default with the three sizes), vertical-cylinder,
    /// horizontal-cylinder, prism or mesh, as for a tank.
    pub shape: Option<TankShapeName>,
    pub diameter: Option<f64>,
    pub section: Option<Vec<[f64; 2]>>,
    pub mesh: Option<String>,
    /// μ, the share of its volume the sea fills (0–1); or give `use`.
    pub permeability: Option<f64>,
    /// What it holds, for SOLAS II-1 Reg. 7-3's permeability: stores 0.60,
    /// accommodation 0.95, machinery 0.85, void 0.95, liquid 0.95,
    /// dry-cargo 0.70, container 0.70, ro-ro 0.90.
    #[serde(rename = "use")]
    pub usage: Option<CompartmentUseName>,
}

/// A compartment's use by name.
#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq, JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum CompartmentUseName {
    Stores,
    Accommodation,
    Machinery,
    Void,
    Liquid,
    DryCargo,
    Container,
    RoRo,
}

/// A damage case: the compartments it floods.
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DamageSection {
    pub name: String,
    /// Names of `[[compartment]]`s, one or more.
    pub compartments: Vec<String>,
}

/// The free-surface method by name.
#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq, JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum FsmName {
    Shift,
    Code,
}

/// Wind and bilge data for the IS Code weather criterion (2.3).
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct WeatherSection {
    /// Projected lateral windage area A above the waterline (m²).
    pub lateral_area: f64,
    /// Height Z of its centre above the centre of the underwater lateral area, or about half the draught above the waterline (m).
    pub lateral_lever: f64,
    /// Wind pressure P (Pa; default 504).
    pub wind_pressure: Option<f64>,
    /// Total area of the bilge keels A_k (m²; default 0).
    pub bilge_keel_area: Option<f64>,
    /// A hull with sharp bilges (k = 0.7; default false).
    pub sharp_bilges: Option<bool>,
}

/// A hull mesh whose hydrostatics at rest (upright, at the still waterline) give
/// the volume, centre of buoyancy and waterplane.
#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct HullSection {
    /// `.gdf` or `.stl`, relative to the vessel file.
    pub mesh: String,
    /// `exact` (default) or `wamit` (one point a panel for the waterplane moments).
    pub quadrature: Option<QuadratureName>,
    /// The moulded baseline, BODY z (m, down): heights (`kg`) and draughts
    /// are measured from it. Default: the mesh's lowest point, which is not
    /// the baseline where a sonar dome, a skeg or a keel hangs below it.
    pub baseline_z: Option<f64>,
    /// The aft and fore perpendiculars, BODY x (m, forward): draughts are
    /// read there. Both or neither; default: the mesh's ends.
    pub aft_perpendicular_x: Option<f64>,
    pub fore_perpendicular_x: Option<f64>,
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum QuadratureName {
    Exact,
    Wamit,
}

#[derive(Debug, Deserialize, Clone, Copy, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum KindName {
    Surface,
    Underwater,
}

#[derive(Debug, Deserialize, Clone, Copy, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum TypeName {
    Tanker,
    Offshore,
    Semisub,
    Other,
}

#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EnvironmentSection {
    /// Water density ρ (kg/m³; default 1025).
    pub rho: Option<f64>,
    /// Gravity g (m/s²; default 9.81).
    pub g: Option<f64>,
}

#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ParticularsSection {
    /// Length between perpendiculars Lpp (m).
    pub lpp: Option<f64>,
    /// Beam B (m).
    pub beam: Option<f64>,
    /// Draught T (m).
    pub draft: Option<f64>,
    /// Displaced volume ∇ (m³).
    pub volume: Option<f64>,
    /// Displacement mass m (kg).
    pub mass: Option<f64>,
    /// Block coefficient C_b (∇ = C_b Lpp B T).
    pub block_coefficient: Option<f64>,
    /// Weight W (N); or give mass.
    pub weight: Option<f64>,
    /// Buoyancy force B (N); or give volume.
    pub buoyancy: Option<f64>,
}

#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GravitySection {
    /// x of the CG (m, from CO, forward; default 0).
    pub x: Option<f64>,
    /// y of the CG (m, to starboard; default 0).
    pub y: Option<f64>,
    /// z of the CG (m, from CO, down); or give kg.
    pub z: Option<f64>,
    /// Height of the CG above the keel (m; needs particulars.draft); or give z.
    pub kg: Option<f64>,
}

#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BuoyancySection {
    /// x of the CB (m, from CO, forward; default 0).
    pub x: Option<f64>,
    /// y of the CB (m, to starboard; default 0).
    pub y: Option<f64>,
    /// z of the CB (m, from CO, down); or kb or estimate.
    pub z: Option<f64>,
    /// Height of the CB above the keel (m); or z or estimate.
    pub kb: Option<f64>,
    /// `morrish`: KB by Morrish's formula (5T/2 − ∇/A_wp)/3.
    pub estimate: Option<KbEstimate>,
}

#[derive(Debug, Deserialize, Clone, Copy, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum KbEstimate {
    Morrish,
}

#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct WaterplaneSection {
    /// Waterplane area A_wp (m²).
    pub area: Option<f64>,
    /// x of the centre of flotation (m, from CO).
    pub lcf: Option<f64>,
    /// y of the centre of flotation (m; default 0).
    pub tcf: Option<f64>,
    /// Transverse second moment I_T about the CF (m⁴).
    pub i_t: Option<f64>,
    /// Longitudinal second moment I_L about the CF (m⁴).
    pub i_l: Option<f64>,
    /// Product moment about the CF (m⁴; default 0).
    pub i_xy: Option<f64>,
    /// Waterline polygon [[x, y], …] (m), counter-clockwise seen from above.
    pub outline: Option<Vec<[f64; 2]>>,
    /// The outline is the starboard half, mirrored (default false).
    pub half: Option<bool>,
    /// The waterplane is the Lpp × B rectangle (an upper bound).
    pub rectangle: Option<bool>,
    /// Waterplane coefficient C_wp (A_wp = C_wp Lpp B).
    pub c_wp: Option<f64>,
    /// Coefficient of I_L (I_L = C_IL Lpp³ B / 12; default from C_wp).
    pub c_il: Option<f64>,
    /// A_wp against heave: [[z (m), A_wp (m²)], …] for the nonlinear heave force.
    pub area_table: Option<Vec<[f64; 2]>>,
}

#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MetacentricSection {
    /// Transverse metacentric height GM_T (m).
    pub gm_t: Option<f64>,
    /// Longitudinal metacentric height GM_L (m).
    pub gm_l: Option<f64>,
}

#[derive(Debug, Deserialize, Clone, Default, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TankSection {
    /// Name of the tank.
    pub name: String,
    /// x of the tank's centre (m, from CO, forward); not for a mesh tank,
    /// which its file places.
    pub x: Option<f64>,
    /// y of the tank's centre (m, to starboard).
    pub y: Option<f64>,
    /// z of the tank's centre (m, from CO, down).
    pub z: Option<f64>,
    /// Length of a box tank (m).
    pub length: Option<f64>,
    /// Breadth of a box tank (m).
    pub breadth: Option<f64>,
    /// Height of a box tank (m).
    pub height: Option<f64>,
    /// Capacity (m³; default length × breadth × height).
    pub capacity: Option<f64>,
    /// Free-surface second moment about the tank's own axis, transverse (m⁴; default l b³/12).
    pub i_t: Option<f64>,
    /// Same, longitudinal (m⁴; default b l³/12).
    pub i_l: Option<f64>,
    /// Liquid density ρ_t (kg/m³; default the water's).
    pub density: Option<f64>,
    /// Liquid volume (m³); or give percent.
    pub volume: Option<f64>,
    /// Filling as a percentage of capacity; or give volume or level.
    pub percent: Option<f64>,
    /// Filling as the liquid's level above the tank's bottom (m): a box tank's
    /// volume is length × breadth × level, another tank's from level_table.
    pub level: Option<f64>,
    /// Sounding table [[level (m), volume (m³)], …], levels increasing from 0.
    pub level_table: Option<Vec<[f64; 2]>>,
    /// The tank's shape: box (length, breadth, height; the default when the
    /// three are given), vertical-cylinder (diameter, height),
    /// horizontal-cylinder (diameter, length; axis along x), prism
    /// (section, length along x) or mesh (a closed STL or GDF file in the
    /// hull mesh's axes).
    pub shape: Option<TankShapeName>,
    /// A mesh tank's file (`.stl` or `.gdf`, relative to the vessel file),
    /// in the same axes as the hull mesh: x forward, y to port, z up from CO.
    pub mesh: Option<String>,
    /// Diameter of a cylinder (m).
    pub diameter: Option<f64>,
    /// A prism's section [[y, z], …] (m, about the tank's centre, z down).
    pub section: Option<Vec<[f64; 2]>>,
    /// The share of the tank's volume the liquid can take (0–1; default 1).
    pub permeability: Option<f64>,
    /// Filling as the empty height above the liquid, measured from the
    /// tank's top (m).
    pub ullage: Option<f64>,
    /// Filling as the liquid's mass (kg).
    pub mass: Option<f64>,
}

/// A tank's shape by name.
#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq, JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum TankShapeName {
    Box,
    VerticalCylinder,
    HorizontalCylinder,
    Prism,
    Mesh,
}

#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LoadSection {
    /// Name of the load.
    pub name: String,
    /// Mass of the load m_p (kg).
    pub mass: f64,
    /// Length of the rope from the suspension point h (m).
    pub rope_length: f64,
    /// x of the suspension point (m, from CO).
    pub x: f64,
    /// y of the suspension point (m).
    pub y: f64,
    /// z of the suspension point (m, from CO, down).
    pub z: f64,
}

#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InertiaSection {
    /// Radius of gyration in roll about the CG (m); or ix.
    pub r44: Option<f64>,
    /// Radius of gyration in pitch about the CG (m); or iy.
    pub r55: Option<f64>,
    /// Radius of gyration in yaw about the CG (m); or iz.
    pub r66: Option<f64>,
    /// Roll moment of inertia about the CG (kg m²).
    pub ix: Option<f64>,
    /// Pitch moment of inertia about the CG (kg m²).
    pub iy: Option<f64>,
    /// Yaw moment of inertia about the CG (kg m²).
    pub iz: Option<f64>,
}

#[derive(Debug, Deserialize, Clone, JsonSchema)]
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
    /// Constant added mass about the CF (`[hydrodynamics.added_mass]`); beside
    /// `wamit` only when the run has no `.1` (a `hydro export` of a vessel
    /// with constant added mass), then as a33, a44, a55.
    pub added_mass: Option<ConstantAddedMass>,
    /// What `hydro export` wrote (`[hydrodynamics.exported]`): a `.1` or
    /// `.hst` with other counts is refused as cut short.
    pub exported: Option<ExportedCounts>,
    /// Several loading conditions (`[[hydrodynamics.condition]]`), each a draught
    /// with its own data; then the data fields above stay empty.
    #[serde(default)]
    pub condition: Vec<HydrodynamicsSection>,
    /// A condition's draught (m); only inside a condition.
    pub draft: Option<f64>,
    /// A condition's own sections, replacing the file's for that condition.
    /// A condition's own particulars (inside a condition only).
    pub particulars: Option<ParticularsSection>,
    /// A condition's own centre of gravity.
    pub gravity: Option<GravitySection>,
    /// A condition's own centre of buoyancy.
    pub buoyancy: Option<BuoyancySection>,
    /// A condition's own waterplane.
    pub waterplane: Option<WaterplaneSection>,
    /// A condition's own metacentric heights.
    pub metacentric: Option<MetacentricSection>,
    /// A condition's own inertia.
    pub inertia: Option<InertiaSection>,
}

/// What `hydro export` wrote of a WAMIT run, for its reader to check: the
/// files (a reader of the export reads these and no other), and their
/// counts (a file with other counts is refused as cut short).
#[derive(Debug, Deserialize, Clone, JsonSchema, PartialEq, Eq)]
#[serde(deny_unknown_fields)]
pub struct ExportedCounts {
    /// The files written, by name, beside the vessel file.
    pub files: Option<Vec<String>>,
    /// Files an earlier export to the same prefix wrote that are still
    /// beside it: not read, but a later export may replace them.
    pub left: Option<Vec<String>>,
    /// Periods in the `.1` (PER = −1 and PER = 0 rows each count as one).
    pub periods_in_1: Option<usize>,
    /// Rows in the `.1`.
    pub rows_in_1: Option<usize>,
    /// Rows in the `.hst`.
    pub rows_in_hst: Option<usize>,
    /// Rows in the `.3`.
    pub rows_in_3: Option<usize>,
}

impl ExportedCounts {
    /// Whether the export wrote the file of this name; an export written
    /// before the list was kept wrote every file beside its companion but a
    /// `.3` and a `.pot`.
    pub fn wrote(&self, name: &str) -> bool {
        match &self.files {
            Some(files) => files.iter().any(|f| f == name),
            None => !(name.ends_with(".3") || name.ends_with(".pot")),
        }
    }
}

#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ConstantAddedMass {
    /// Heave added mass A33 (kg).
    pub a33: Option<f64>,
    /// Roll added mass A44 (kg m²).
    pub a44: Option<f64>,
    /// Pitch added mass A55 (kg m²).
    pub a55: Option<f64>,
    /// A33 as a fraction of the mass.
    pub kappa33: Option<f64>,
    /// A44 as a fraction of I_x.
    pub kappa44: Option<f64>,
    /// A55 as a fraction of I_y.
    pub kappa55: Option<f64>,
}

#[derive(Debug, Deserialize, Clone, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BallastSection {
    #[serde(default)]
    /// Pumps (`[[ballast.pump]]`).
    pub pump: Vec<PumpSection>,
    /// L, one row a tank, one column a pump: V̇ = L p.
    pub flow_matrix: Option<Vec<Vec<f64>>>,
}

#[derive(Debug, Deserialize, Clone, JsonSchema)]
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

/// The JSON Schema of the vessel file (draft 2020-12), generated from these
/// types: what `hydro schema vessel` prints, for editors (Taplo, VS Code).
pub fn json_schema() -> serde_json::Value {
    let mut schema = schemars::schema_for!(VesselFile);
    schema.insert("title".into(), "hydro vessel file".into());
    schema.insert(
        "description".into(),
        "A vessel for hydro (TOML or JSON): SI units, BODY axes from CO on the waterline (x forward, y starboard, z down). See docs/vessel-format.md.".into(),
    );
    schema.to_value()
}
