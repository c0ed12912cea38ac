//! `hydro pretrim`: simulated automatic pretrimming with pumps under feedback.

use super::trim::vessel_or_built_in;
use super::{Outcome, OutputArgs, emit, note_line, warn};
use anyhow::Context;
use clap::Args;
use hydro::input::scenario::{ScenarioLoads, load_scenario, parse_scenario};
use hydro::output::plot::{Band, Chart, Figure, Line, write_svg};
use hydro::output::{Cell, Report, Table};
use hydro::physics::Vector3;
use hydro::physics::ballast::{
    BallastPlant, Pump, ballast_matrix, heave_roll_pitch_block, simulate_pretrimming, summarize,
};
use hydro::physics::restoring::restoring_matrix;
use nalgebra::{DMatrix, DVector};
use serde_json::json;
use std::path::PathBuf;

#[derive(Args)]
pub struct PretrimArgs {
    /// Vessel file with tanks and [ballast] pumps (default: the built-in Example 4.3/4.4 semi-submersible)
    pub vessel: Option<PathBuf>,
    /// Scenario file (.toml or .json): duration, controller, setpoints, loads
    #[arg(long)]
    pub scenario: PathBuf,
    /// Also draw the run into this SVG file: roll and pitch with their setpoints,
    /// load events and settling band, heave when it moves, tank volumes, pump flows
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

const DOF: [&str; 3] = ["heave", "roll", "pitch"];

pub fn run(args: PretrimArgs) -> anyhow::Result<Outcome> {
    super::check_svg_name(args.plot.as_deref())?;
    let loaded = vessel_or_built_in(args.vessel.as_deref())?;
    let scenario = match super::stdin_document(&args.scenario)? {
        Some((name, text)) => parse_scenario(&name, &text)?,
        None => load_scenario(&args.scenario)?,
    };
    let vessel = &loaded.vessel;
    let name = loaded.path.display().to_string();
    let ballast = loaded.ballast.as_ref().with_context(|| {
        format!("{name}: ballast: missing section; pretrimming needs pumps and a flow_matrix")
    })?;
    anyhow::ensure!(!ballast.pump.is_empty(), "{name}: ballast.pump: no pumps");
    let flow = ballast.flow_matrix.as_ref().with_context(|| {
        format!("{name}: ballast.flow_matrix: missing (one row a tank, one column a pump)")
    })?;
    let n = vessel.tanks.len();
    let m = ballast.pump.len();
    let plant = BallastPlant {
        g345: heave_roll_pitch_block(&restoring_matrix(vessel).with_context(|| name.clone())?),
        h: ballast_matrix(
            vessel.rho_g(),
            &vessel.tanks.iter().map(|t| t.centre).collect::<Vec<_>>(),
        ),
        flow_matrix: DMatrix::from_fn(n, m, |i, j| flow[i][j]),
        pumps: ballast
            .pump
            .iter()
            .map(|p| Pump {
                max_flow: p.max_flow,
                max_reverse_flow: p.max_reverse_flow.unwrap_or(p.max_flow),
                time_constant: p.time_constant,
            })
            .collect(),
        capacity: DVector::from_iterator(n, vessel.tanks.iter().map(|t| t.capacity)),
        initial_volume: DVector::from_iterator(n, vessel.tanks.iter().map(|t| t.volume)),
    };
    let loads = ScenarioLoads {
        scenario: &scenario,
        gravity: scenario.gravity.unwrap_or(vessel.environment.g),
    };
    let run = simulate_pretrimming(
        &plant,
        &scenario.controller,
        &loads,
        scenario.duration,
        scenario.time_step,
        scenario.output_step,
    )
    .with_context(|| name.clone())?;
    for (name, controllable) in DOF.iter().zip(run.controllable) {
        if !controllable {
            note_line(&format!(
                "{name}: the pumps cannot change it (transfer pumps keep the total water), so it is not controlled"
            ));
        }
    }

    let band = Vector3::new(
        scenario.settle_band_heave,
        scenario.settle_band_angle,
        scenario.settle_band_angle,
    );
    let summary_values = summarize(&run, &band);
    let settled = !scenario.controller.feedback || summary_values.settled;
    let settling_time = if scenario.controller.feedback {
        summary_values.settling_time
    } else {
        None
    };
    let max_abs = |d: usize| summary_values.max_abs[d];
    let final_error = summary_values.final_error;
    let last = run.samples.last().expect("a run has at least one sample");
    let status = if !scenario.controller.feedback {
        "open loop"
    } else if settled {
        "settled"
    } else if run.saturated_at_end {
        "saturated: setpoint not reachable with these pumps and tanks"
    } else {
        "not settled within the duration"
    };
    if scenario.controller.feedback && !settled {
        warn(&format!(
            "pretrimming {status}; final error z = {:.4} m, phi = {:.4} deg, theta = {:.4} deg",
            final_error.x,
            final_error.y.to_degrees(),
            final_error.z.to_degrees()
        ));
    }

    let mut summary = Table::new(
        format!("{} — automatic pretrimming ({status})", vessel.name),
        &["quantity", "value", "unit"],
    );
    summary.push(vec!["max |z|".into(), max_abs(0).into(), "m".into()]);
    summary.push(vec![
        "max |phi|".into(),
        max_abs(1).to_degrees().into(),
        "deg".into(),
    ]);
    summary.push(vec![
        "max |theta|".into(),
        max_abs(2).to_degrees().into(),
        "deg".into(),
    ]);
    summary.push(vec![
        "settling time".into(),
        settling_time.into(),
        "s".into(),
    ]);
    summary.push(vec![
        "final error z".into(),
        final_error.x.into(),
        "m".into(),
    ]);
    summary.push(vec![
        "final error phi".into(),
        final_error.y.to_degrees().into(),
        "deg".into(),
    ]);
    summary.push(vec![
        "final error theta".into(),
        final_error.z.to_degrees().into(),
        "deg".into(),
    ]);
    let mut pumps = Table::new(
        "pumps",
        &[
            "pump",
            "time_saturated_s",
            "max_flow_m3_s",
            "max_reverse_flow_m3_s",
        ],
    );
    for (j, p) in ballast.pump.iter().enumerate() {
        pumps.push(vec![
            p.name.clone().into(),
            run.saturated_time[j].into(),
            plant.pumps[j].max_flow.into(),
            plant.pumps[j].max_reverse_flow.into(),
        ]);
    }
    let mut tanks = Table::new(
        "tanks",
        &[
            "tank",
            "initial_volume_m3",
            "final_volume_m3",
            "final_level_m",
            "capacity_m3",
        ],
    );
    for (i, t) in vessel.tanks.iter().enumerate() {
        tanks.push(vec![
            t.name.clone().into(),
            t.volume.into(),
            last.volumes[i].into(),
            t.sounding
                .as_ref()
                .and_then(|s| s.level_at(last.volumes[i]))
                .into(),
            t.capacity.into(),
        ]);
    }

    // Time series (the CSV form).
    let mut columns: Vec<String> = [
        "t_s",
        "z_m",
        "phi_deg",
        "theta_deg",
        "z_setpoint_m",
        "phi_setpoint_deg",
        "theta_setpoint_deg",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    columns.extend(vessel.tanks.iter().map(|t| format!("V_{}_m3", t.name)));
    columns.extend(ballast.pump.iter().map(|p| format!("flow_{}_m3_s", p.name)));
    columns.extend(
        ballast
            .pump
            .iter()
            .map(|p| format!("command_{}_m3_s", p.name)),
    );
    let refs: Vec<&str> = columns.iter().map(|s| s.as_str()).collect();
    let mut series = Table::new("time series", &refs);
    for s in &run.samples {
        let mut row: Vec<Cell> = vec![
            s.t.into(),
            s.eta.x.into(),
            s.eta.y.to_degrees().into(),
            s.eta.z.to_degrees().into(),
            s.setpoint.x.into(),
            s.setpoint.y.to_degrees().into(),
            s.setpoint.z.to_degrees().into(),
        ];
        row.extend(s.volumes.iter().map(|&v| Cell::from(v)));
        row.extend(s.flows.iter().map(|&v| Cell::from(v)));
        row.extend(s.commands.iter().map(|&v| Cell::from(v)));
        series.push(row);
    }

    if let Some(plot) = &args.plot {
        write_plot(plot, vessel, ballast, &scenario, &run, settling_time)?;
    }

    let json = json!({
        "vessel": vessel.name,
        "status": status,
        "controllable": {"heave": run.controllable[0], "roll": run.controllable[1], "pitch": run.controllable[2]},
        "summary": {
            "max_abs_z_m": max_abs(0), "max_abs_phi_deg": max_abs(1).to_degrees(), "max_abs_theta_deg": max_abs(2).to_degrees(),
            "settling_time_s": settling_time,
            "final_error": {"z_m": final_error.x, "phi_deg": final_error.y.to_degrees(), "theta_deg": final_error.z.to_degrees()},
            "pump_saturated_time_s": ballast.pump.iter().zip(&run.saturated_time).map(|(p, t)| json!({"pump": p.name, "time_s": t})).collect::<Vec<_>>(),
        },
        "samples": series.rows_json(),
    });
    emit(
        &Report {
            tables: vec![summary, pumps, tanks],
            csv: Some(series),
            json,
        },
        &args.output,
    )?;
    Ok(if scenario.controller.feedback && !settled {
        Outcome::CheckFailed
    } else {
        Outcome::Done
    })
}

/// The run as a figure: φ and θ with setpoints, load events and the settling
/// band; z when it moves; the tank volumes; the pump flows.
fn write_plot(
    plot: &std::path::Path,
    vessel: &hydro::physics::vessel::Vessel,
    ballast: &hydro::input::vessel_file::schema::BallastSection,
    scenario: &hydro::input::scenario::Scenario,
    run: &hydro::physics::ballast::BallastRun,
    settling_time: Option<f64>,
) -> anyhow::Result<()> {
    let series = |f: &dyn Fn(&hydro::physics::ballast::BallastSample) -> f64| -> Vec<(f64, f64)> {
        run.samples.iter().map(|s| (s.t, f(s))).collect()
    };
    let line = |label: &str, f: &dyn Fn(&hydro::physics::ballast::BallastSample) -> f64| Line {
        label: label.into(),
        points: series(f),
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
            band: None,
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
        lines: ballast
            .pump
            .iter()
            .enumerate()
            .map(|(j, p)| line(&p.name, &|s| s.flows[j]))
            .collect(),
        events,
        ..Chart::default()
    });
    write_svg(
        plot,
        &Figure {
            title: format!("{}: automatic pretrimming", vessel.name),
            x_label: "t (s)".into(),
            charts,
        },
    )
    .map_err(|e| anyhow::anyhow!("--plot {e}"))
}
