//! `hydro simulate`'s result: the motion in time, summarised per DOF, and
//! its samples (the CSV).
//!
//! A heave decay as `hydro simulate` prints it: samples on the output grid, z
//! following 0.1 cos ωt with ω = √(C33/(m + A33)), and the measured period:
//!
//! ```
//! use hydro::output::results::simulate::{Drive, SimulateOutput};
//! use hydro::physics::motion::added_mass::AddedMass;
//! use hydro::physics::motion::periods::OscillationProblem;
//! use hydro::physics::motion::time_domain::{Radiation, RestoringModel, RunRequest, run};
//! use hydro::physics::{Matrix6, Vector6};
//!
//! let mut g = Matrix6::zeros();
//! g[(2, 2)] = 15_000.0;
//! let mut a = Matrix6::zeros();
//! a[(2, 2)] = 500.0;
//! let problem = OscillationProblem {
//!     restoring: g,
//!     rigid_body_mass: Matrix6::identity() * 1000.0,
//!     added_mass: AddedMass::Constant { added_mass: a, damping: Matrix6::zeros() },
//!     external_damping: Matrix6::zeros(),
//! };
//! let linear = |eta: &Vector6<f64>| Ok(g * eta);
//! let request = RunRequest {
//!     problem: &problem,
//!     linear_restoring: g,
//!     restoring: (RestoringModel::Linear, &linear),
//!     start: Vector6::new(0.0, 0.0, 0.1, 0.0, 0.0, 0.0),
//!     forcing: None,
//!     quadratic_roll_damping: 0.0,
//!     omega: None,
//!     duration: Some(10.0),
//!     output_step: Some(0.05),
//!     radiation: Radiation::Constant,
//!     rtol: 1e-9,
//! };
//! let result = run(&request).unwrap();
//! let json = serde_json::to_value(SimulateOutput::new("buoy", RestoringModel::Linear, Drive::Decay, &result)).unwrap();
//! let omega = 10f64.sqrt();
//! let samples = json["samples"].as_array().unwrap();
//! assert_eq!(samples.len(), 201);
//! for s in samples {
//!     let t = s["t_s"].as_f64().unwrap();
//!     assert!((s["z_m"].as_f64().unwrap() - 0.1 * (omega * t).cos()).abs() < 1e-7);
//! }
//! let heave = json["summary"].as_array().unwrap().iter().find(|r| r["dof"] == "heave").unwrap();
//! let period = 2.0 * std::f64::consts::PI / omega;
//! assert!((heave["measured_period_s"].as_f64().unwrap() - period).abs() < 1e-3 * period);
//! ```

use crate::output::plot::{Chart, Figure, Line};
use crate::output::results::CommandOutput;
use crate::output::{Table, number_text};
use crate::physics::Notice;
use crate::physics::motion::periods::DOF_NAMES;
use crate::physics::motion::time_domain::{CumminsConsistency, RestoringModel, RunResult};
use crate::physics::waves::irregular::IrregularSea;
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro simulate` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct SimulateOutput {
    pub vessel: String,
    /// mesh, formulas or linear.
    pub restoring: String,
    /// constant (A and B at one ω) or cummins.
    pub radiation: String,
    /// The ω of A and B; `null` with Cummins.
    pub omega_rad_s: Option<f64>,
    /// Integration steps, accepted and rejected.
    pub steps: usize,
    /// The sea of a run in waves; absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sea: Option<SeaRow>,
    /// The DOFs that move.
    pub summary: Vec<DofRow>,
    pub samples: Vec<SampleRow>,
    /// The summary table's title.
    #[serde(skip)]
    pub title: String,
}

/// One DOF's motion (in waves also the wave elevation at CO, `wave`): a
/// translation's values in m, a rotation's in degrees (one column each).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct DofRow {
    pub dof: String,
    /// The mean spacing of the upward zero crossings: the period of a free
    /// or forced motion, in waves the mean zero up-crossing period.
    pub measured_period_s: Option<f64>,
    pub log_decrement: Option<f64>,
    pub max_abs_m: Option<f64>,
    pub max_abs_deg: Option<f64>,
    pub steady_amplitude_m: Option<f64>,
    pub steady_amplitude_deg: Option<f64>,
    /// In waves: the record's standard deviation (its significant amplitude
    /// is twice it).
    pub std_dev_m: Option<f64>,
    pub std_dev_deg: Option<f64>,
}

/// One output sample of η (BODY index order).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct SampleRow {
    pub t_s: f64,
    pub x_m: f64,
    pub y_m: f64,
    pub z_m: f64,
    pub phi_deg: f64,
    pub theta_deg: f64,
    pub psi_deg: f64,
    /// In waves: the wave elevation at CO, positive up.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub zeta_m: Option<f64>,
}

/// The irregular sea of a run in waves.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct SeaRow {
    /// The family and its parameters.
    pub spectrum: String,
    /// The direction the waves travel, from the bow towards starboard.
    pub heading_deg: f64,
    pub seed: u64,
    pub components: usize,
    /// The frequencies the components fill.
    pub omega_min_rad_s: f64,
    pub omega_max_rad_s: f64,
    /// The share of the spectrum's m₀ between them.
    pub energy_share: f64,
}

/// What drives a run, for its title.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Drive<'a> {
    Decay,
    Harmonic,
    Waves(&'a IrregularSea),
}

impl Drive<'_> {
    fn title(&self) -> String {
        match self {
            Drive::Decay => "free decay".into(),
            Drive::Harmonic => "forced motion".into(),
            Drive::Waves(sea) => format!(
                "in waves: {}, heading {}°",
                super::spectrum::describe(&sea.spectrum),
                heading_text(sea.heading)
            ),
        }
    }

    fn sea(&self) -> Option<SeaRow> {
        let Drive::Waves(sea) = self else {
            return None;
        };
        Some(SeaRow {
            spectrum: super::spectrum::describe(&sea.spectrum),
            heading_deg: sea.heading.to_degrees(),
            seed: sea.seed,
            components: sea.components.len(),
            omega_min_rad_s: sea.range.0,
            omega_max_rad_s: sea.range.1,
            energy_share: sea.energy_share,
        })
    }
}

/// A heading (rad) in degrees as given: 180, 157.5, without trailing zeros.
fn heading_text(beta: f64) -> String {
    format!("{}", (beta.to_degrees() * 1e6).round() / 1e6)
}

/// Radians to degrees as the samples have always been scaled (180/π, one
/// rounding), so the printed digits stay as they were.
fn degrees(v: f64) -> f64 {
    v * (180.0 / std::f64::consts::PI)
}

/// The title of a restoring model.
fn title(model: RestoringModel) -> &'static str {
    match model {
        RestoringModel::Mesh => "restoring from the hull mesh",
        RestoringModel::Formulas => "nonlinear restoring of §2/§3",
        RestoringModel::Linear => "linear restoring",
    }
}

impl SimulateOutput {
    pub fn new(
        vessel: &str,
        model: RestoringModel,
        drive: Drive,
        run: &RunResult,
    ) -> SimulateOutput {
        let radiation = match (run.omega, run.memory) {
            (Some(omega), _) => format!("A and B at ω = {} rad/s", number_text(omega)),
            (None, memory) => format!("Cummins, K(t) over {} s", memory.unwrap_or(0.0)),
        };
        let scaled = |d: usize, v: f64| if d >= 3 { degrees(v) } else { v };
        let split = |d: usize, v: Option<f64>| {
            let v = v.map(|v| scaled(d, v));
            if d >= 3 { (None, v) } else { (v, None) }
        };
        SimulateOutput {
            vessel: vessel.to_string(),
            restoring: model.name().into(),
            radiation: if run.memory.is_some() {
                "cummins"
            } else {
                "constant"
            }
            .into(),
            omega_rad_s: run.omega,
            steps: run.trace.steps,
            sea: drive.sea(),
            summary: run
                .wave
                .iter()
                .map(|w| DofRow {
                    dof: "wave".into(),
                    measured_period_s: w.zero_crossing_period,
                    log_decrement: None,
                    max_abs_m: Some(w.max_abs),
                    max_abs_deg: None,
                    steady_amplitude_m: None,
                    steady_amplitude_deg: None,
                    std_dev_m: Some(w.standard_deviation),
                    std_dev_deg: None,
                })
                .chain(run.summary.iter().map(|s| {
                    let (max_abs_m, max_abs_deg) = split(s.dof, Some(s.max_abs));
                    let (steady_amplitude_m, steady_amplitude_deg) =
                        split(s.dof, s.steady_amplitude);
                    let (std_dev_m, std_dev_deg) = split(s.dof, s.standard_deviation);
                    DofRow {
                        dof: DOF_NAMES[s.dof].into(),
                        measured_period_s: s.period,
                        log_decrement: s.decrement,
                        max_abs_m,
                        max_abs_deg,
                        steady_amplitude_m,
                        steady_amplitude_deg,
                        std_dev_m,
                        std_dev_deg,
                    }
                }))
                .collect(),
            samples: run
                .trace
                .samples
                .iter()
                .enumerate()
                .map(|(k, s)| SampleRow {
                    t_s: s.t,
                    x_m: s.eta[0],
                    y_m: s.eta[1],
                    z_m: s.eta[2],
                    phi_deg: degrees(s.eta[3]),
                    theta_deg: degrees(s.eta[4]),
                    psi_deg: degrees(s.eta[5]),
                    zeta_m: run.wave.as_ref().map(|w| w.elevation[k]),
                })
                .collect(),
            title: format!(
                "{vessel} — {} ({}, {radiation}, {} steps)",
                drive.title(),
                title(model),
                run.trace.steps
            ),
        }
    }

    /// Heave, and roll and pitch, against time: only what moves (a flat line
    /// of round-off says nothing).
    pub fn figure(&self) -> Figure {
        let moves = |dof: &str| self.summary.iter().any(|s| s.dof == dof);
        let line = |value: fn(&SampleRow) -> f64, label: &str| Line {
            label: label.into(),
            points: self.samples.iter().map(|s| (s.t_s, value(s))).collect(),
            style: None,
        };
        let mut rotations = vec![];
        if moves("roll") {
            rotations.push(line(|s| s.phi_deg, "roll φ"));
        }
        if moves("pitch") {
            rotations.push(line(|s| s.theta_deg, "pitch θ"));
        }
        let wave: Vec<(f64, f64)> = self
            .samples
            .iter()
            .filter_map(|s| s.zeta_m.map(|z| (s.t_s, z)))
            .collect();
        Figure {
            title: self.title.clone(),
            x_label: "t (s)".into(),
            charts: [
                Chart {
                    y_label: "wave ζ at CO (m)".into(),
                    lines: (!wave.is_empty())
                        .then(|| Line {
                            label: "wave elevation ζ".into(),
                            points: wave,
                            style: None,
                        })
                        .into_iter()
                        .collect(),
                    ..Chart::default()
                },
                Chart {
                    y_label: "heave z (m)".into(),
                    lines: moves("heave")
                        .then(|| line(|s| s.z_m, "heave z"))
                        .into_iter()
                        .collect(),
                    ..Chart::default()
                },
                Chart {
                    // The axis names only what is drawn on it.
                    y_label: match rotations.len() {
                        2 => "roll φ, pitch θ (°)",
                        _ if moves("roll") => "roll φ (°)",
                        _ => "pitch θ (°)",
                    }
                    .into(),
                    lines: rotations,
                    ..Chart::default()
                },
            ]
            .into_iter()
            .filter(|c| !c.lines.is_empty())
            .collect(),
            columns: 1,
        }
    }
}

impl CommandOutput for SimulateOutput {
    fn tables(&self) -> Vec<Table> {
        vec![Table::of_rows(self.title.clone(), &self.summary)]
    }

    /// The samples.
    fn csv(&self) -> Option<Table> {
        Some(Table::of_rows("time series", &self.samples))
    }
}

/// What a Cummins run's data consistency is worth saying: a note, or a
/// warning when the Cummins form is unreliable with them.
pub fn consistency_notice(c: &CumminsConsistency) -> Option<Notice> {
    if !c.worth_saying() {
        return None;
    }
    let what = if c.stated {
        "A(∞) by Ogilvie's relation differs from the run's own A(∞) (PER = 0) by up to"
    } else {
        "A(∞) by Ogilvie's relation varies by"
    };
    let text = format!(
        "{what} {:.1} % of its largest term across the table's frequencies, and B(ω) still has {:.0} % of its peak at the last, ω = {} rad/s: {}",
        100.0 * c.spread,
        100.0 * c.tail,
        number_text(c.last_omega),
        if c.unreliable() {
            "the Cummins form is unreliable with these data (compare `hydro periods`, or drop --cummins)"
        } else {
            "A(ω) and B(ω) are not quite consistent, or B(ω) is cut off early"
        }
    );
    Some(if c.unreliable() {
        Notice::Warning(text)
    } else {
        Notice::Note(text)
    })
}
