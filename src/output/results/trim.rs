//! `hydro trim`'s result: the tanks' new fillings, the attitude asked for
//! and reached, the disturbance and the residual (reference §6).
//!
//! The shipped semi-submersible trimmed to 1° of roll: the fillings reached meet
//! G₃₄₅ η_d = H ΔV (reference §6), and the output says so:
//!
//! ```
//! use hydro::input::vessel_file::load_vessel;
//! use hydro::output::results::Attitude;
//! use hydro::output::results::trim::{TrimMode, TrimOutput};
//! use hydro::physics::loading::ballast::{TrimRequest, heave_roll_pitch_block, trim};
//! use hydro::physics::hydrostatics::restoring::restoring_matrix;
//! use hydro::physics::Vector3;
//! use std::path::Path;
//!
//! let loaded = load_vessel(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/vessels/semisub-ballast.toml"))).unwrap();
//! let v = &loaded.vessel;
//! let g345 = heave_roll_pitch_block(&restoring_matrix(v).unwrap());
//! let centres: Vec<Vector3<f64>> = v.tanks.iter().map(|t| t.centre).collect();
//! let volumes: Vec<f64> = v.tanks.iter().map(|t| t.volume).collect();
//! let capacities: Vec<f64> = v.tanks.iter().map(|t| t.capacity).collect();
//! let eta_d = Vector3::new(0.0, 1f64.to_radians(), 0.0);
//! let result = trim(&TrimRequest {
//!     g345,
//!     rho_g: v.rho_g(),
//!     tank_centres: &centres,
//!     volumes: &volumes,
//!     capacities: &capacities,
//!     from_empty: false,
//!     eta_d,
//!     disturbance: Vector3::zeros(),
//! })
//! .unwrap();
//! assert!(result.solution.feasible);
//! let desired = Attitude { z_m: 0.0, phi_deg: 1.0, theta_deg: 0.0 };
//! let json = serde_json::to_value(TrimOutput::new(v, TrimMode::Change, desired, &Vector3::zeros(), &result)).unwrap();
//! assert_eq!(json["feasible"], true);
//! assert!((json["achieved"]["phi_deg"].as_f64().unwrap() - 1.0).abs() < 1e-6);
//! ```

pub use crate::output::results::Attitude;
use crate::output::results::CommandOutput;
use crate::output::{Cell, Table};
use crate::physics::Vector3;
use crate::physics::loading::ballast::Trim;
use crate::physics::vessel::Vessel;
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro trim` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct TrimOutput {
    pub vessel: String,
    pub mode: TrimMode,
    pub tanks: Vec<TankFilling>,
    pub desired: Attitude,
    pub achieved: Attitude,
    pub disturbance: Loads,
    pub residual: Loads,
    /// Whether the attitude asked for is reached exactly.
    pub feasible: bool,
    /// Directions of (heave force, roll moment, pitch moment) no filling can
    /// produce, each component scaled by the tanks' authority over it.
    pub out_of_reach: Vec<Direction>,
}

/// Volumes as changes from the condition the file describes, or from empty
/// tanks.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum TrimMode {
    Change,
    FromEmpty,
}

/// One tank before and after.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct TankFilling {
    pub tank: String,
    pub x_m: f64,
    pub y_m: f64,
    pub z_m: f64,
    pub current_volume_m3: f64,
    pub new_volume_m3: f64,
    pub change_m3: f64,
    pub percent_full: f64,
    /// Above the tank's bottom, for a box tank or one with a level table.
    pub new_level_m: Option<f64>,
    pub at_limit: Option<TankLimit>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum TankLimit {
    Empty,
    Full,
}

/// A heave force (kN, down) and roll and pitch moments (kN·m): forces
/// and moments are printed in kN and kN·m (the conventions table).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct Loads {
    #[serde(rename = "heave_kN")]
    pub heave_kn: f64,
    #[serde(rename = "roll_kN_m")]
    pub roll_kn_m: f64,
    #[serde(rename = "pitch_kN_m")]
    pub pitch_kn_m: f64,
}

/// A direction of loads, dimensionless (see [`TrimOutput::out_of_reach`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct Direction {
    pub heave: f64,
    pub roll: f64,
    pub pitch: f64,
}

impl Loads {
    fn of(v: &Vector3<f64>) -> Loads {
        Loads {
            heave_kn: v.x / 1e3,
            roll_kn_m: v.y / 1e3,
            pitch_kn_m: v.z / 1e3,
        }
    }
}

impl TrimOutput {
    /// The result of `trim` on `vessel` for `desired` (z in m, angles in
    /// degrees as given) under the disturbance `disturbance`.
    pub fn new(
        vessel: &Vessel,
        mode: TrimMode,
        desired: Attitude,
        disturbance: &Vector3<f64>,
        trim: &Trim,
    ) -> TrimOutput {
        let s = &trim.solution;
        let tanks = vessel
            .tanks
            .iter()
            .enumerate()
            .map(|(i, t)| {
                let new_volume = trim.base[i] + s.change[i];
                TankFilling {
                    tank: t.name.clone(),
                    x_m: t.centre.x,
                    y_m: t.centre.y,
                    z_m: t.centre.z,
                    current_volume_m3: t.volume,
                    new_volume_m3: new_volume,
                    change_m3: new_volume - t.volume,
                    percent_full: 100.0 * new_volume / t.capacity,
                    new_level_m: t.sounding.as_ref().and_then(|l| l.level_at(new_volume)),
                    at_limit: match s.at_limit[i] {
                        -1 => Some(TankLimit::Empty),
                        1 => Some(TankLimit::Full),
                        _ => None,
                    },
                }
            })
            .collect();
        let a = trim.achieved;
        TrimOutput {
            vessel: vessel.name.clone(),
            mode,
            tanks,
            desired,
            achieved: Attitude {
                z_m: a.x,
                phi_deg: a.y.to_degrees(),
                theta_deg: a.z.to_degrees(),
            },
            disturbance: Loads::of(disturbance),
            residual: Loads::of(&trim.residual),
            feasible: s.feasible,
            out_of_reach: s
                .out_of_reach
                .iter()
                .map(|d| Direction {
                    heave: d.x,
                    roll: d.y,
                    pitch: d.z,
                })
                .collect(),
        }
    }
}

impl CommandOutput for TrimOutput {
    /// The tables: the tanks, the attitude asked for and reached, the
    /// disturbance (when there is one) and the residual.
    fn tables(&self) -> Vec<Table> {
        let d = self.desired;
        let tanks = Table::of_rows(
            format!(
                "{} — ballast for z = {} m, phi = {} deg, theta = {} deg{}",
                self.vessel,
                d.z_m,
                d.phi_deg,
                d.theta_deg,
                match self.mode {
                    TrimMode::FromEmpty => " (from empty tanks)",
                    TrimMode::Change => "",
                }
            ),
            &self.tanks,
        );
        let mut reached = Table::new(
            if self.feasible {
                "trim reached (exact)"
            } else {
                "trim reached (best feasible filling)"
            },
            &["quantity", "desired", "achieved", "unit"],
        );
        let a = self.achieved;
        for (quantity, want, got, unit) in [
            ("z", d.z_m, a.z_m, "m"),
            ("phi", d.phi_deg, a.phi_deg, "deg"),
            ("theta", d.theta_deg, a.theta_deg, "deg"),
        ] {
            reached.push(vec![quantity.into(), want.into(), got.into(), unit.into()]);
        }
        let loads = |title: &str, l: &Loads| {
            let mut t = Table::new(title, &["quantity", "value", "unit"]);
            for (quantity, value, unit) in [
                ("heave force", l.heave_kn, "kN"),
                ("roll moment", l.roll_kn_m, "kN_m"),
                ("pitch moment", l.pitch_kn_m, "kN_m"),
            ] {
                t.push(vec![quantity.into(), Cell::Number(value), unit.into()]);
            }
            t
        };
        let mut tables = vec![tanks, reached];
        let w = self.disturbance;
        if [w.heave_kn, w.roll_kn_m, w.pitch_kn_m] != [0.0; 3] {
            tables.push(loads("known disturbance w", &w));
        }
        tables.push(loads("residual G345 eta_d - w - H dV", &self.residual));
        tables
    }
}
