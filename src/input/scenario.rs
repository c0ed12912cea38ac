//! The pretrimming scenario file (TOML or JSON): duration, controller, setpoint
//! changes, step loads and masses moved along a path on deck. Angles in degrees.
//!
//! ```
//! use hydro::input::scenario::parse_scenario;
//! use std::path::Path;
//!
//! let text = r#"
//! duration = 600.0
//! time_step = 0.1
//! output_step = 5.0
//! [controller]
//! feedback = true
//! time_constant = 60.0
//! [[setpoint]]
//! t = 100.0
//! z = 0.0
//! phi = 1.0
//! theta = 0.0
//! "#;
//! let s = parse_scenario(Path::new("s.toml"), text).unwrap();
//! assert_eq!(s.duration, 600.0);
//! // Angles in degrees in the file, radians inside.
//! assert!((s.setpoints[0].1.y - 1f64.to_radians()).abs() < 1e-15);
//! let e = parse_scenario(Path::new("s.toml"), "duration = -1.0\ntime_step = 0.1\noutput_step = 5.0\n");
//! assert!(e.unwrap_err().to_string().contains("duration"));
//! ```

use super::{InputError, parse_document, read_document_text};
use crate::physics::loading::ballast::{BallastScenario, Controller, deck_load};
use nalgebra::Vector3;
use schemars::JsonSchema;
use serde::Deserialize;
use std::path::Path;

#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    /// Length of the run (s).
    duration: f64,
    /// Integration step (s; default 0.1).
    time_step: Option<f64>,
    /// Interval between output samples (s; default 1).
    output_step: Option<f64>,
    /// Gravity g (m/s²; default the vessel's).
    gravity: Option<f64>,
    /// The PID feedback from z, φ, θ.
    controller: Option<ControllerSection>,
    #[serde(default)]
    /// Setpoint changes (`[[setpoint]]`).
    setpoint: Vec<SetpointSection>,
    #[serde(default)]
    /// Step loads (`[[step_load]]`).
    step_load: Vec<StepLoadSection>,
    #[serde(default)]
    /// Masses moved along a path on deck (`[[moving_mass]]`).
    moving_mass: Vec<MovingMassSection>,
}

#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct ControllerSection {
    /// Feedback on (default true); off runs the open loop.
    feedback: Option<bool>,
    /// Closed-loop time constant τ (s; default 120).
    time_constant: Option<f64>,
    /// Integral time T_i (s; default 300; 0: no integral action).
    integral_time: Option<f64>,
    /// Derivative time T_d (s; default 0).
    derivative_time: Option<f64>,
    /// Settling band of φ and θ (degrees; default 0.05).
    settle_band_deg: Option<f64>,
    /// Settling band of z (m; default 0.01).
    settle_band_m: Option<f64>,
}

#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct SetpointSection {
    /// Time of the change (s).
    t: f64,
    /// New heave setpoint (m, down).
    z: Option<f64>,
    /// New roll setpoint (degrees).
    phi: Option<f64>,
    /// New pitch setpoint (degrees).
    theta: Option<f64>,
}

#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct StepLoadSection {
    /// Time the load is placed (s).
    t: f64,
    /// Mass (kg; negative removes).
    mass: f64,
    /// x on deck (m, from CO, forward).
    x: f64,
    /// y on deck (m, to starboard).
    y: f64,
}

#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
struct MovingMassSection {
    /// Name of the mass.
    name: Option<String>,
    /// Mass (kg).
    mass: f64,
    /// [t (s), x (m), y (m)] rows, time increasing.
    path: Vec<[f64; 3]>,
}

/// A checked scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    pub duration: f64,
    pub time_step: f64,
    pub output_step: f64,
    /// g for the weight of loads (m/s²); the vessel's unless given.
    pub gravity: Option<f64>,
    pub controller: Controller,
    /// Settling bands: angles (rad) and heave (m).
    pub settle_band_angle: f64,
    pub settle_band_heave: f64,
    /// (t, η_d) rows, η_d with angles in radians; before the first, η_d = 0.
    pub setpoints: Vec<(f64, Vector3<f64>)>,
    /// (t, mass, x, y): a mass put on deck at time t.
    pub step_loads: Vec<(f64, f64, f64, f64)>,
    /// (mass, path of (t, x, y)): a mass moved along a path; its disturbance is
    /// the change from where it starts (the vessel's condition includes it there).
    pub moving_masses: Vec<(f64, Vec<[f64; 3]>)>,
}

/// A scenario with the vessel's gravity filled in: the [`BallastScenario`].
pub struct ScenarioLoads<'a> {
    pub scenario: &'a Scenario,
    pub gravity: f64,
}

fn position_at(path: &[[f64; 3]], t: f64) -> (f64, f64) {
    if t <= path[0][0] {
        return (path[0][1], path[0][2]);
    }
    for w in path.windows(2) {
        if t <= w[1][0] {
            let span = w[1][0] - w[0][0];
            let s = if span > 0.0 {
                (t - w[0][0]) / span
            } else {
                1.0
            };
            return (
                w[0][1] + s * (w[1][1] - w[0][1]),
                w[0][2] + s * (w[1][2] - w[0][2]),
            );
        }
    }
    let last = path[path.len() - 1];
    (last[1], last[2])
}

impl BallastScenario for ScenarioLoads<'_> {
    fn setpoint(&self, t: f64) -> Vector3<f64> {
        self.scenario
            .setpoints
            .iter()
            .rev()
            .find(|(ts, _)| *ts <= t)
            .map_or_else(Vector3::zeros, |(_, eta)| *eta)
    }

    fn disturbance(&self, t: f64) -> Vector3<f64> {
        let g = self.gravity;
        let mut w = Vector3::zeros();
        for &(ts, mass, x, y) in &self.scenario.step_loads {
            if t >= ts {
                w += deck_load(mass, g, x, y);
            }
        }
        for (mass, path) in &self.scenario.moving_masses {
            let (x0, y0) = position_at(path, f64::NEG_INFINITY);
            let (x, y) = position_at(path, t);
            w += deck_load(*mass, g, x, y) - deck_load(*mass, g, x0, y0);
        }
        w
    }
}

/// Reads and checks a scenario file.
pub fn load_scenario(path: &Path) -> Result<Scenario, InputError> {
    parse_scenario(path, &read_document_text(path)?)
}

/// Parses and checks scenario text as if read from `path`.
/// Its length is its format: one block a section of the scenario file.
pub fn parse_scenario(path: &Path, text: &str) -> Result<Scenario, InputError> {
    let file: ScenarioFile = parse_document(path, text, "a pretrimming scenario")?;
    let fail = |field: &str, message: String| InputError::new(path, message).in_field(field);
    let positive = |field: &str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(fail(field, format!("expected a positive number, got {v}")))
        }
    };
    let finite = |field: &str, v: f64| {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(fail(field, format!("expected a finite number, got {v}")))
        }
    };
    let duration = positive("duration", file.duration)?;
    let time_step = positive("time_step", file.time_step.unwrap_or(0.1))?;
    if time_step > duration {
        return Err(fail(
            "time_step",
            format!("time step {time_step} s is longer than the duration {duration} s"),
        ));
    }
    if duration / time_step > 1e7 {
        return Err(fail(
            "time_step",
            format!("{} steps is too many (at most 1e7)", duration / time_step),
        ));
    }
    let output_step = positive("output_step", file.output_step.unwrap_or(1.0))?;
    if duration / output_step > 1e6 {
        return Err(fail(
            "output_step",
            format!(
                "{} output samples is too many (at most 1e6)",
                duration / output_step
            ),
        ));
    }
    let gravity = file.gravity.map(|g| positive("gravity", g)).transpose()?;
    let c = file.controller.as_ref();
    let controller = Controller {
        feedback: c.and_then(|c| c.feedback).unwrap_or(true),
        time_constant: positive(
            "controller.time_constant",
            c.and_then(|c| c.time_constant).unwrap_or(120.0),
        )?,
        integral_time: c
            .and_then(|c| c.integral_time)
            .map(|v| {
                if v >= 0.0 && v.is_finite() {
                    Ok(v)
                } else {
                    Err(fail(
                        "controller.integral_time",
                        format!("expected a number ≥ 0 (0: no integral action), got {v}"),
                    ))
                }
            })
            .transpose()?
            .unwrap_or(300.0),
        derivative_time: c
            .and_then(|c| c.derivative_time)
            .map(|v| {
                if v >= 0.0 && v.is_finite() {
                    Ok(v)
                } else {
                    Err(fail(
                        "controller.derivative_time",
                        format!("expected a number ≥ 0, got {v}"),
                    ))
                }
            })
            .transpose()?
            .unwrap_or(0.0),
    };
    let settle_band_angle = positive(
        "controller.settle_band_deg",
        c.and_then(|c| c.settle_band_deg).unwrap_or(0.05),
    )?
    .to_radians();
    let settle_band_heave = positive(
        "controller.settle_band_m",
        c.and_then(|c| c.settle_band_m).unwrap_or(0.01),
    )?;
    let mut setpoints = Vec::new();
    for (i, s) in file.setpoint.iter().enumerate() {
        let f = |n: &str| format!("setpoint[{i}].{n}");
        let t = finite(&f("t"), s.t)?;
        if let Some(&(previous, _)) = setpoints.last()
            && t < previous
        {
            return Err(fail(
                &f("t"),
                format!("time goes backwards: {t} s after {previous} s"),
            ));
        }
        let eta = Vector3::new(
            finite(&f("z"), s.z.unwrap_or(0.0))?,
            finite(&f("phi"), s.phi.unwrap_or(0.0))?.to_radians(),
            finite(&f("theta"), s.theta.unwrap_or(0.0))?.to_radians(),
        );
        setpoints.push((t, eta));
    }
    let mut step_loads = Vec::new();
    for (i, l) in file.step_load.iter().enumerate() {
        let f = |n: &str| format!("step_load[{i}].{n}");
        step_loads.push((
            finite(&f("t"), l.t)?,
            finite(&f("mass"), l.mass)?,
            finite(&f("x"), l.x)?,
            finite(&f("y"), l.y)?,
        ));
    }
    let mut moving_masses = Vec::new();
    for (i, mm) in file.moving_mass.iter().enumerate() {
        let f = |n: &str| format!("moving_mass[{i}].{n}");
        let mass = positive(&f("mass"), mm.mass)?;
        if mm.path.is_empty() {
            return Err(fail(
                &f("path"),
                format!(
                    "moving mass {}: expected at least one [t, x, y] row",
                    mm.name.as_deref().unwrap_or("")
                ),
            ));
        }
        for (k, row) in mm.path.iter().enumerate() {
            for v in row {
                finite(&format!("moving_mass[{i}].path[{k}]"), *v)?;
            }
            if k > 0 && row[0] < mm.path[k - 1][0] {
                return Err(fail(
                    &format!("moving_mass[{i}].path[{k}]"),
                    format!(
                        "time goes backwards: {} s after {} s",
                        row[0],
                        mm.path[k - 1][0]
                    ),
                ));
            }
        }
        moving_masses.push((mass, mm.path.clone()));
    }
    Ok(Scenario {
        duration,
        time_step,
        output_step,
        gravity,
        controller,
        settle_band_angle,
        settle_band_heave,
        setpoints,
        step_loads,
        moving_masses,
    })
}

/// The JSON Schema of the scenario file (draft 2020-12): `hydro schema scenario`.
pub fn json_schema() -> serde_json::Value {
    let mut schema = schemars::schema_for!(ScenarioFile);
    schema.insert("title".into(), "hydro pretrimming scenario".into());
    schema.insert(
        "description".into(),
        "A pretrimming scenario for `hydro pretrim` (TOML or JSON): times in s, angles in degrees. See docs/scenario-format.md.".into(),
    );
    schema.to_value()
}
