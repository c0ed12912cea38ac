//! `hydro periods`'s result: the decoupled and coupled natural periods of one
//! loading condition, or a sweep of them over a load parameter, a mass or a
//! draught (reference §5).
//!
//! The tanker's periods as `hydro periods` prints them: T = 2π/ω in every mode:
//!
//! ```
//! use hydro::input::vessel_file::load_vessel;
//! use hydro::output::results::periods::{PeriodsOutput, PeriodsSetting};
//! use hydro::physics::motion::period_study::{decoupled_point, solve};
//! use hydro::physics::motion::periods::OscillationProblem;
//! use hydro::physics::hydrostatics::restoring::restoring_matrix;
//! use std::path::Path;
//!
//! let loaded = load_vessel(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/vessels/tanker.toml"))).unwrap();
//! let g = restoring_matrix(&loaded.vessel).unwrap();
//! let problem = OscillationProblem::new(&g, loaded.dynamics.as_ref().unwrap());
//! let (about, point) = decoupled_point(&problem, None).unwrap();
//! let periods = solve(&problem, &point, 0.5);
//! let setting = PeriodsSetting {
//!     vessel: &loaded.vessel.name,
//!     draft: None,
//!     about: &about,
//!     point,
//!     start: 0.5,
//!     inertia_is_estimate: false,
//!     without_restoring: Vec::new(),
//! };
//! let json = serde_json::to_value(PeriodsOutput::new(setting, &periods)).unwrap();
//! let roll = &json["decoupled"]["roll"];
//! let (t, omega) = (roll["T_s"].as_f64().unwrap(), roll["omega_rad_s"].as_f64().unwrap());
//! assert!((t * omega - 2.0 * std::f64::consts::PI).abs() < 1e-12);
//! ```

use crate::output::plot::Figure;
use crate::output::results::CommandOutput;
use crate::output::{Cell, Table, number_text};
use crate::physics::motion::period_study::{Periods, SweepPoint};
use crate::physics::motion::periods::{NaturalMode, OSCILLATING_DOFS, mode_nearest};
use crate::physics::{PhysicsError, Vector3};
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro periods` prints for one loading condition.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct PeriodsOutput {
    pub vessel: String,
    /// The draught between loading conditions the periods are at.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub draft_m: Option<f64>,
    /// CF, CG or CO.
    pub decoupled_about: String,
    pub decoupled_about_point_m: [f64; 3],
    pub start_rad_s: f64,
    /// The inertia was estimated from the hull, not given.
    pub inertia_is_estimate: bool,
    /// DOFs without restoring.
    pub without_restoring: Vec<String>,
    pub decoupled: DecoupledModes,
    pub coupled: CoupledModes,
}

/// The decoupled mode of each oscillating DOF, and of surge, sway and yaw
/// where a mooring or controller restores them.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct DecoupledModes {
    pub heave: ModeOrError,
    pub roll: ModeOrError,
    pub pitch: ModeOrError,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub surge: Option<ModeOrError>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sway: Option<ModeOrError>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub yaw: Option<ModeOrError>,
}

/// A mode, or why there is none in the data's range.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum ModeOrError {
    Mode(ModeValues),
    Error { error: String },
}

/// The coupled modes by increasing ω, or why there are none.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum CoupledModes {
    Modes(Vec<CoupledMode>),
    Error { error: String },
}

/// One natural mode.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct ModeValues {
    #[serde(rename = "T_s")]
    pub t_s: f64,
    pub omega_rad_s: f64,
    /// From the damped eigenproblem at the mode's ω.
    pub zeta: f64,
    /// φᵀDφ/(2ω φᵀMφ) of the undamped mode shape.
    pub zeta_modal: f64,
    #[serde(rename = "T_damped_s")]
    pub t_damped_s: Option<f64>,
    /// Shares of the mode's kinetic energy.
    pub heave_share: f64,
    pub roll_share: f64,
    pub pitch_share: f64,
    /// Solutions found in the data's range; the one nearest `start` is given.
    pub roots: usize,
}

/// A coupled mode, numbered and named after its largest share.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct CoupledMode {
    pub index: usize,
    pub mode: String,
    #[serde(flatten)]
    pub values: ModeValues,
}

/// Shares below 1e-12 are round-off of exactly decoupled DOFs.
fn tidy(share: f64) -> f64 {
    if share.abs() < 1e-12 { 0.0 } else { share }
}

impl ModeValues {
    fn of(m: &NaturalMode) -> ModeValues {
        ModeValues {
            t_s: m.period,
            omega_rad_s: m.omega,
            zeta: m.damping_ratio,
            zeta_modal: m.modal_damping_ratio,
            t_damped_s: m.damped_period,
            heave_share: tidy(m.participation[2]),
            roll_share: tidy(m.participation[3]),
            pitch_share: tidy(m.participation[4]),
            roots: m.roots_found,
        }
    }

    fn cells(&self) -> Vec<Cell> {
        vec![
            self.t_s.into(),
            self.omega_rad_s.into(),
            self.zeta.into(),
            self.zeta_modal.into(),
            self.t_damped_s.into(),
            self.heave_share.into(),
            self.roll_share.into(),
            self.pitch_share.into(),
            Cell::Integer(self.roots as i64),
        ]
    }
}

impl ModeOrError {
    fn of(m: &Result<NaturalMode, PhysicsError>) -> ModeOrError {
        match m {
            Ok(m) => ModeOrError::Mode(ModeValues::of(m)),
            Err(e) => ModeOrError::Error {
                error: e.to_string(),
            },
        }
    }
}

/// What is known of the condition besides its periods.
pub struct PeriodsSetting<'a> {
    pub vessel: &'a str,
    pub draft: Option<f64>,
    pub about: &'a str,
    pub point: Vector3<f64>,
    pub start: f64,
    pub inertia_is_estimate: bool,
    pub without_restoring: Vec<&'static str>,
}

impl PeriodsOutput {
    pub fn new(setting: PeriodsSetting, periods: &Periods) -> PeriodsOutput {
        let mode = |dof: usize| {
            periods
                .decoupled
                .iter()
                .find(|(d, _)| *d == dof)
                .map(|(_, m)| ModeOrError::of(m))
        };
        let missing = || ModeOrError::Error {
            error: "not computed".into(),
        };
        let p = setting.point;
        PeriodsOutput {
            vessel: setting.vessel.to_string(),
            draft_m: setting.draft,
            decoupled_about: setting.about.to_string(),
            decoupled_about_point_m: [p.x, p.y, p.z],
            start_rad_s: setting.start,
            inertia_is_estimate: setting.inertia_is_estimate,
            without_restoring: setting
                .without_restoring
                .iter()
                .map(|d| d.to_string())
                .collect(),
            decoupled: DecoupledModes {
                heave: mode(2).unwrap_or_else(missing),
                roll: mode(3).unwrap_or_else(missing),
                pitch: mode(4).unwrap_or_else(missing),
                surge: mode(0),
                sway: mode(1),
                yaw: mode(5),
            },
            coupled: match &periods.coupled {
                Ok(modes) => CoupledModes::Modes(
                    modes
                        .iter()
                        .enumerate()
                        .map(|(i, m)| CoupledMode {
                            index: i + 1,
                            mode: m.name().to_string(),
                            values: ModeValues::of(m),
                        })
                        .collect(),
                ),
                Err(e) => CoupledModes::Error {
                    error: e.to_string(),
                },
            },
        }
    }
}

impl CommandOutput for PeriodsOutput {
    /// One table: a row a decoupled mode (heave, roll, pitch, then the
    /// restored horizontal DOFs), then a row a coupled mode.
    fn tables(&self) -> Vec<Table> {
        let [x, _, z] = self.decoupled_about_point_m;
        let mut table = Table::new(
            format!(
                "{}{} — natural periods (decoupled about {} at x = {} m, z = {} m; coupled 6-DOF)",
                self.vessel,
                self.draft_m
                    .map(|d| format!(" at draught {d} m"))
                    .unwrap_or_default(),
                self.decoupled_about,
                number_text(x),
                number_text(z)
            ),
            &[
                "method",
                "index",
                "mode",
                "T_s",
                "omega_rad_s",
                "zeta",
                "zeta_modal",
                "T_damped_s",
                "heave_share",
                "roll_share",
                "pitch_share",
                "roots",
            ],
        );
        let d = &self.decoupled;
        let decoupled = [
            ("heave", Some(&d.heave)),
            ("roll", Some(&d.roll)),
            ("pitch", Some(&d.pitch)),
            ("surge", d.surge.as_ref()),
            ("sway", d.sway.as_ref()),
            ("yaw", d.yaw.as_ref()),
        ];
        for (name, m) in decoupled {
            let Some(m) = m else { continue };
            let mut row: Vec<Cell> = vec!["decoupled".into(), Cell::Empty, name.into()];
            match m {
                ModeOrError::Mode(v) => row.extend(v.cells()),
                ModeOrError::Error { .. } => row.extend(std::iter::repeat_n(Cell::Empty, 9)),
            }
            table.push(row);
        }
        if let CoupledModes::Modes(modes) = &self.coupled {
            for m in modes {
                let mut row: Vec<Cell> = vec![
                    "coupled".into(),
                    Cell::Integer(m.index as i64),
                    m.mode.as_str().into(),
                ];
                row.extend(m.values.cells());
                table.push(row);
            }
        }
        vec![table]
    }
}

/// What `hydro periods --sweep` prints: a row a swept value.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct SweepOutput {
    pub vessel: String,
    /// gm_t, r44, r55, r66, mass or draft.
    pub sweep: String,
    /// The table's title.
    #[serde(skip)]
    pub title: String,
    pub rows: Vec<SweepRow>,
}

/// The swept value and the periods at it: the decoupled periods of heave,
/// roll and pitch, and the coupled modes nearest them (`null` where there is
/// none).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct SweepRow {
    #[serde(flatten)]
    #[schemars(schema_with = "swept_keys")]
    pub swept: Swept,
    #[serde(rename = "T_heave_decoupled_s")]
    pub t_heave_decoupled_s: Option<f64>,
    #[serde(rename = "T_roll_decoupled_s")]
    pub t_roll_decoupled_s: Option<f64>,
    #[serde(rename = "T_pitch_decoupled_s")]
    pub t_pitch_decoupled_s: Option<f64>,
    #[serde(rename = "T_heave_coupled_s")]
    pub t_heave_coupled_s: Option<f64>,
    #[serde(rename = "T_roll_coupled_s")]
    pub t_roll_coupled_s: Option<f64>,
    #[serde(rename = "T_pitch_coupled_s")]
    pub t_pitch_coupled_s: Option<f64>,
}

/// The swept value's keys: `GM_T_m`, `R44_m`, `R55_m` or `R66_m`; `mass_t`
/// and `draft_m`; or `draft_m` and `mass_t`.
fn swept_keys(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
    super::pattern_keys(&[("<swept>", "^(GM_T_m|R44_m|R55_m|R66_m|mass_t|draft_m)$")])
}

/// The value a sweep row is at.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Swept {
    GmT {
        #[serde(rename = "GM_T_m")]
        gm_t_m: f64,
    },
    R44 {
        #[serde(rename = "R44_m")]
        r44_m: f64,
    },
    R55 {
        #[serde(rename = "R55_m")]
        r55_m: f64,
    },
    R66 {
        #[serde(rename = "R66_m")]
        r66_m: f64,
    },
    Mass {
        mass_t: f64,
        draft_m: Option<f64>,
    },
    Draft {
        draft_m: f64,
        mass_t: f64,
    },
}

impl SweepRow {
    /// The row of `periods` at `swept`: coupled modes nearest each DOF from
    /// `start` (rad/s).
    pub fn new(swept: Swept, periods: &Periods, start: f64) -> SweepRow {
        let decoupled = |k: usize| {
            periods
                .decoupled
                .get(k)
                .and_then(|(_, m)| m.as_ref().ok())
                .map(|m| m.period)
        };
        let coupled = periods.coupled.as_deref().unwrap_or(&[]);
        let nearest =
            |k: usize| mode_nearest(coupled, OSCILLATING_DOFS[k], start).map(|m| m.period);
        SweepRow {
            swept,
            t_heave_decoupled_s: decoupled(0),
            t_roll_decoupled_s: decoupled(1),
            t_pitch_decoupled_s: decoupled(2),
            t_heave_coupled_s: nearest(0),
            t_roll_coupled_s: nearest(1),
            t_pitch_coupled_s: nearest(2),
        }
    }

    /// A row of a mass sweep (`point.mass` in kg).
    pub fn of_mass(point: &SweepPoint, start: f64) -> SweepRow {
        SweepRow::new(
            Swept::Mass {
                mass_t: point.mass / 1000.0,
                draft_m: point.draft,
            },
            &point.periods,
            start,
        )
    }

    /// A row of a draught sweep.
    pub fn of_draft(point: &SweepPoint, start: f64) -> SweepRow {
        SweepRow::new(
            Swept::Draft {
                draft_m: point.draft.unwrap_or(f64::NAN),
                mass_t: point.mass / 1000.0,
            },
            &point.periods,
            start,
        )
    }
}

impl SweepOutput {
    /// The swept column and the axis label of the plot.
    fn swept_axis(&self) -> (&'static str, String) {
        match self.sweep.as_str() {
            "gm_t" => ("GM_T_m", "GM_T (m)".into()),
            "mass" => ("mass_t", "mass m (t)".into()),
            "draft" => ("draft_m", "draught T (m)".into()),
            r => (
                match r {
                    "r44" => "R44_m",
                    "r55" => "R55_m",
                    _ => "R66_m",
                },
                format!("radius of gyration R{} (m)", &r[1..]),
            ),
        }
    }

    /// The periods against the swept value: one colour a DOF, solid
    /// decoupled, dashed coupled.
    pub fn figure(&self) -> Figure {
        let table = &self.tables()[0];
        let (column, label) = self.swept_axis();
        let lines: [(&str, &str); 6] = [
            ("T_heave_decoupled_s", "heave, decoupled"),
            ("T_roll_decoupled_s", "roll, decoupled"),
            ("T_pitch_decoupled_s", "pitch, decoupled"),
            ("T_heave_coupled_s", "heave, coupled"),
            ("T_roll_coupled_s", "roll, coupled"),
            ("T_pitch_coupled_s", "pitch, coupled"),
        ];
        let mut figure = Figure::of_table(
            "natural periods against the load condition",
            table,
            (column, &label),
            &[("natural period T (s)", &lines)],
        );
        for (k, line) in figure.charts[0].lines.iter_mut().enumerate() {
            line.style = Some((k % 3, k / 3));
        }
        figure.title = table.title.clone();
        figure
    }
}

impl CommandOutput for SweepOutput {
    fn tables(&self) -> Vec<Table> {
        vec![Table::of_rows(self.title.clone(), &self.rows)]
    }
}
