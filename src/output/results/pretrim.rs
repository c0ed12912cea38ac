//! `hydro pretrim`'s result: a simulated automatic pretrimming run, its
//! summary, the pumps and tanks, and its time series (reference §6).
//!
//! The shipped Sea Launch-style rocket transfer as `hydro pretrim` runs it; the
//! summary's largest roll is the largest of the samples':
//!
//! ```
//! use hydro::input::scenario::{ScenarioLoads, load_scenario};
//! use hydro::input::vessel_file::load_vessel;
//! use hydro::output::results::pretrim::PretrimOutput;
//! use hydro::physics::loading::ballast::{pretrim_outcome, simulate_pretrimming};
//! use hydro::physics::hydrostatics::restoring::restoring_matrix;
//! use hydro::physics::Vector3;
//! use std::path::Path;
//!
//! let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/vessels"));
//! let loaded = load_vessel(&dir.join("semisub-ballast.toml")).unwrap();
//! let scenario = load_scenario(&dir.join("scenarios/rocket-transfer.toml")).unwrap();
//! let plant = loaded.ballast_plant(&restoring_matrix(&loaded.vessel).unwrap()).unwrap();
//! let loads = ScenarioLoads { scenario: &scenario, gravity: loaded.vessel.environment.g };
//! let run = simulate_pretrimming(&plant, &scenario.controller, &loads, scenario.duration, scenario.time_step, scenario.output_step).unwrap();
//! let band = Vector3::new(scenario.settle_band_heave, scenario.settle_band_angle, scenario.settle_band_angle);
//! let (summary, status) = pretrim_outcome(&run, &band, scenario.controller.feedback);
//! let pumps: Vec<(String, f64, f64)> = plant.pumps.iter().enumerate().map(|(k, p)| (format!("p{k}"), p.max_flow, p.max_reverse_flow)).collect();
//! let json = serde_json::to_value(PretrimOutput::new(&loaded.vessel, &pumps, &run, &summary, status)).unwrap();
//! let samples = json["samples"].as_array().unwrap();
//! assert_eq!(samples.len(), 2400 / 5 + 1);
//! let largest = samples.iter().map(|s| s["phi_deg"].as_f64().unwrap().abs()).fold(0.0, f64::max);
//! assert!((json["summary"]["max_abs_phi_deg"].as_f64().unwrap() - largest).abs() < 1e-12);
//! ```

use crate::input::scenario::Scenario;
use crate::output::plot::{Band, Chart, Figure, Line};
use crate::output::results::{Attitude, CommandOutput};
use crate::output::{Cell, Table};
use crate::physics::loading::ballast::{BallastRun, BallastSample, PretrimStatus, RunSummary};
use crate::physics::vessel::Vessel;
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro pretrim` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct PretrimOutput {
    pub vessel: String,
    /// settled, open loop, saturated: …, not settled within the duration.
    pub status: String,
    /// Whether the pumps can change each DOF.
    pub controllable: Controllable,
    pub summary: PretrimSummary,
    pub samples: Vec<PretrimSample>,
    #[serde(skip)]
    pub pumps: Vec<PumpRow>,
    #[serde(skip)]
    pub tanks: Vec<TankRow>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct Controllable {
    pub heave: bool,
    pub roll: bool,
    pub pitch: bool,
}

/// The run's largest excursions, settling time and final error.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct PretrimSummary {
    pub max_abs_z_m: f64,
    pub max_abs_phi_deg: f64,
    pub max_abs_theta_deg: f64,
    /// `null` when not settled, or open loop.
    pub settling_time_s: Option<f64>,
    /// η_d − η at the end.
    pub final_error: Attitude,
    pub pump_saturated_time_s: Vec<PumpTime>,
}

#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct PumpTime {
    pub pump: String,
    pub time_s: f64,
}

/// One sample: η, η_d, and per tank and pump (keys `V_<tank>_m3`,
/// `flow_<pump>_m3_s`, `command_<pump>_m3_s`) its volume, flow and command.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct PretrimSample {
    pub t_s: f64,
    pub z_m: f64,
    pub phi_deg: f64,
    pub theta_deg: f64,
    pub z_setpoint_m: f64,
    pub phi_setpoint_deg: f64,
    pub theta_setpoint_deg: f64,
    #[serde(flatten)]
    #[schemars(schema_with = "per_tank_and_pump")]
    pub per_tank_and_pump: serde_json::Map<String, serde_json::Value>,
}

fn per_tank_and_pump(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
    super::pattern_keys(&[
        ("V_<tank>_m3", "^V_.+_m3$"),
        ("flow_<pump>_m3_s", "^flow_.+_m3_s$"),
        ("command_<pump>_m3_s", "^command_.+_m3_s$"),
    ])
}

/// A pump's limits and time at them.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct PumpRow {
    pub pump: String,
    pub time_saturated_s: f64,
    pub max_flow_m3_s: f64,
    pub max_reverse_flow_m3_s: f64,
}

/// A tank before and after.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct TankRow {
    pub tank: String,
    pub initial_volume_m3: f64,
    pub final_volume_m3: f64,
    /// Above the tank's bottom, for a tank with a level table.
    pub final_level_m: Option<f64>,
    pub capacity_m3: f64,
}

impl PretrimOutput {
    /// The result of `run` on `vessel` with pumps `pumps` (name, max flow,
    /// max reverse flow).
    pub fn new(
        vessel: &Vessel,
        pumps: &[(String, f64, f64)],
        run: &BallastRun,
        summary: &RunSummary,
        status: PretrimStatus,
    ) -> PretrimOutput {
        let last = run.samples.last();
        let e = summary.final_error;
        PretrimOutput {
            vessel: vessel.name.clone(),
            status: status.text().into(),
            controllable: Controllable {
                heave: run.controllable[0],
                roll: run.controllable[1],
                pitch: run.controllable[2],
            },
            summary: PretrimSummary {
                max_abs_z_m: summary.max_abs.x,
                max_abs_phi_deg: summary.max_abs.y.to_degrees(),
                max_abs_theta_deg: summary.max_abs.z.to_degrees(),
                settling_time_s: summary.settling_time,
                final_error: Attitude {
                    z_m: e.x,
                    phi_deg: e.y.to_degrees(),
                    theta_deg: e.z.to_degrees(),
                },
                pump_saturated_time_s: pumps
                    .iter()
                    .zip(&run.saturated_time)
                    .map(|((name, _, _), t)| PumpTime {
                        pump: name.clone(),
                        time_s: *t,
                    })
                    .collect(),
            },
            samples: run
                .samples
                .iter()
                .map(|s| sample(s, vessel, pumps))
                .collect(),
            pumps: pumps
                .iter()
                .zip(&run.saturated_time)
                .map(|((name, max, reverse), t)| PumpRow {
                    pump: name.clone(),
                    time_saturated_s: *t,
                    max_flow_m3_s: *max,
                    max_reverse_flow_m3_s: *reverse,
                })
                .collect(),
            tanks: vessel
                .tanks
                .iter()
                .enumerate()
                .map(|(i, t)| {
                    let v = last.map_or(t.volume, |s| s.volumes[i]);
                    TankRow {
                        tank: t.name.clone(),
                        initial_volume_m3: t.volume,
                        final_volume_m3: v,
                        final_level_m: t.sounding.as_ref().and_then(|s| s.level_at(v)),
                        capacity_m3: t.capacity,
                    }
                })
                .collect(),
        }
    }
}

fn sample(s: &BallastSample, vessel: &Vessel, pumps: &[(String, f64, f64)]) -> PretrimSample {
    let mut per = serde_json::Map::new();
    for (t, v) in vessel.tanks.iter().zip(s.volumes.iter()) {
        per.insert(format!("V_{}_m3", t.name), (*v).into());
    }
    for ((p, _, _), v) in pumps.iter().zip(s.flows.iter()) {
        per.insert(format!("flow_{p}_m3_s"), (*v).into());
    }
    for ((p, _, _), v) in pumps.iter().zip(s.commands.iter()) {
        per.insert(format!("command_{p}_m3_s"), (*v).into());
    }
    PretrimSample {
        t_s: s.t,
        z_m: s.eta.x,
        phi_deg: s.eta.y.to_degrees(),
        theta_deg: s.eta.z.to_degrees(),
        z_setpoint_m: s.setpoint.x,
        phi_setpoint_deg: s.setpoint.y.to_degrees(),
        theta_setpoint_deg: s.setpoint.z.to_degrees(),
        per_tank_and_pump: per,
    }
}

impl CommandOutput for PretrimOutput {
    /// The summary, the pumps and the tanks.
    fn tables(&self) -> Vec<Table> {
        let s = &self.summary;
        let mut summary = Table::new(
            format!("{} — automatic pretrimming ({})", self.vessel, self.status),
            &["quantity", "value", "unit"],
        );
        for (quantity, value, unit) in [
            ("max |z|", Some(s.max_abs_z_m), "m"),
            ("max |phi|", Some(s.max_abs_phi_deg), "deg"),
            ("max |theta|", Some(s.max_abs_theta_deg), "deg"),
            ("settling time", s.settling_time_s, "s"),
            ("final error z", Some(s.final_error.z_m), "m"),
            ("final error phi", Some(s.final_error.phi_deg), "deg"),
            ("final error theta", Some(s.final_error.theta_deg), "deg"),
        ] {
            summary.push(vec![quantity.into(), Cell::from(value), unit.into()]);
        }
        vec![
            summary,
            Table::of_rows("pumps", &self.pumps),
            Table::of_rows("tanks", &self.tanks),
        ]
    }

    /// The time series.
    fn csv(&self) -> Option<Table> {
        Some(Table::of_rows("time series", &self.samples))
    }
}

/// The run as a figure: φ and θ with setpoints, load events and the settling
/// band; z when it moves; the tank volumes; the pump flows.
pub fn pretrim_figure(
    vessel: &Vessel,
    pumps: &[(String, f64, f64)],
    scenario: &Scenario,
    run: &BallastRun,
    settling_time: Option<f64>,
) -> Figure {
    let line = |label: &str, f: &dyn Fn(&BallastSample) -> f64| Line {
        label: label.into(),
        points: run.samples.iter().map(|s| (s.t, f(s))).collect(),
        style: None,
    };
    let mut events: Vec<(f64, String)> = scenario
        .step_loads
        .iter()
        .map(|(t, m, _, _)| (*t, format!("{:.0} t placed", m / 1000.0)))
        .collect();
    for (m, path) in &scenario.moving_masses {
        if let (Some(first), Some(last)) = (path.first(), path.last()) {
            events.push((first[0], format!("{:.0} t starts moving", m / 1000.0)));
            events.push((last[0], format!("{:.0} t stops", m / 1000.0)));
        }
    }
    if let Some(t) = settling_time {
        events.push((t, "settled".into()));
    }
    let band = scenario.settle_band_angle.to_degrees();
    let mut charts = vec![Chart {
        y_label: "φ, θ (°)".into(),
        lines: vec![
            line("roll φ", &|s| s.eta.y.to_degrees()),
            line("pitch θ", &|s| s.eta.z.to_degrees()),
        ],
        targets: vec![
            line("φ setpoint", &|s| s.setpoint.y.to_degrees()),
            line("θ setpoint", &|s| s.setpoint.z.to_degrees()),
        ],
        events: events.clone(),
        band: Some(Band {
            half_width: band,
            label: format!("settling bands ±{band}°"),
        }),
        ..Chart::default()
    }];
    let heave_moves = run
        .samples
        .iter()
        .any(|s| (s.eta.x - run.samples[0].eta.x).abs() > 1e-9 || s.setpoint.x != 0.0);
    if heave_moves {
        charts.push(Chart {
            y_label: "z (m, down)".into(),
            lines: vec![line("heave z", &|s| s.eta.x)],
            targets: vec![line("z setpoint", &|s| s.setpoint.x)],
            events: events.clone(),
            ..Chart::default()
        });
    }
    charts.push(Chart {
        y_label: "volume (m³)".into(),
        lines: vessel
            .tanks
            .iter()
            .enumerate()
            .map(|(i, t)| line(&t.name, &|s| s.volumes[i]))
            .collect(),
        events: events.clone(),
        ..Chart::default()
    });
    charts.push(Chart {
        y_label: "flow (m³/s)".into(),
        lines: pumps
            .iter()
            .enumerate()
            .map(|(j, (p, _, _))| line(p, &|s| s.flows[j]))
            .collect(),
        events,
        ..Chart::default()
    });
    Figure {
        title: format!("{}: automatic pretrimming", vessel.name),
        x_label: "t (s)".into(),
        charts,
        columns: 1,
    }
}
