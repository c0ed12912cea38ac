//! `hydro periods`: natural periods, decoupled about the CF (the CG under water,
//! or CO) and coupled.

use super::{Outcome, OutputArgs, emit, load, note_line, parse_mass_range, parse_range, warn};
use anyhow::Context;
use clap::{Args, ValueEnum};
use hydro::input::vessel_file::LoadedVessel;
use hydro::output::plot::{Figure, write_svg};
use hydro::output::{Cell, Report, Table, number_text};
use hydro::physics::conditions::{LoadingCondition, problem_at_draft};
use hydro::physics::periods::SWEEP_ROWS;
use hydro::physics::periods::{
    AddedMass, DOF_NAMES, FREE_DOFS, MODE_NAMES, NaturalMode, OSCILLATING_DOFS, OscillationProblem,
    centre_of_flotation, centre_of_gravity, coupled_modes, decoupled_mode, decoupling_point,
    mode_nearest, restored_dofs,
};
use hydro::physics::restoring::restoring_matrix;
use hydro::physics::{Matrix6, PhysicsError, Vector3};
use serde_json::{Value, json};
use std::path::PathBuf;

#[derive(Clone, Copy, ValueEnum)]
pub enum About {
    /// Centre of flotation, where heave and pitch decouple (surface vessels)
    Cf,
    /// Centre of gravity (the default without a waterplane)
    Cg,
    /// Coordinate origin
    Co,
}

#[derive(Args)]
pub struct PeriodsArgs {
    /// Vessel file (.toml or .json) with a [hydrodynamics] section
    pub vessel: PathBuf,
    /// Point for the decoupled periods (coupled ones do not depend on it);
    /// default the CF, or the CG of a body without a waterplane
    #[arg(long, value_enum)]
    pub about: Option<About>,
    /// Starting frequency, rad/s: of several solutions the nearest is reported
    #[arg(long, default_value_t = 0.5, value_parser = super::values::frequency)]
    pub start: f64,
    /// Load conditions: PARAM=START:STEP:END with PARAM one of gm_t (m),
    /// r44, r55, r66 (radii of gyration about the CG, m), mass (t; a wall-sided
    /// vessel loaded at its CG, the draught following from ∇ = m/ρ), or draft
    /// (m) between the file's [[hydrodynamics.condition]] entries; one row a value
    #[arg(long)]
    pub sweep: Option<String>,
    /// Draught (m) between the file's loading conditions, whose data are
    /// interpolated linearly in draught; default the first condition listed
    #[arg(long, allow_hyphen_values = true, value_parser = super::values::metres)]
    pub draft: Option<f64>,
    /// With --sweep: also draw the periods against the swept value into this SVG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The oscillation problem of a vessel about CO.
pub fn problem(loaded: &LoadedVessel) -> anyhow::Result<OscillationProblem> {
    let path = loaded.path.display().to_string();
    let dynamics = loaded
        .dynamics
        .as_ref()
        .with_context(|| format!("{path}: hydrodynamics: no added-mass data; natural periods need them (wamit with its .1, veres, nemoh, capytaine, table, rows or added_mass)"))?;
    let g = restoring_matrix(&loaded.vessel).with_context(|| path.clone())?;
    Ok(OscillationProblem::new(&g, dynamics))
}

/// The file's loading conditions, each as its oscillation problem about CO.
fn loading_conditions(loaded: &LoadedVessel) -> anyhow::Result<Vec<LoadingCondition>> {
    loaded
        .conditions
        .iter()
        .map(|c| {
            let g = restoring_matrix(&c.vessel).with_context(|| {
                format!(
                    "{}: hydrodynamics.condition[{}]",
                    loaded.path.display(),
                    c.index
                )
            })?;
            Ok(LoadingCondition {
                draft: c.draft,
                problem: OscillationProblem::new(&g, &c.dynamics),
            })
        })
        .collect()
}

/// The problem at `--draft`, or the first condition's when none is asked for.
fn problem_for_draft(
    loaded: &LoadedVessel,
    draft: Option<f64>,
) -> anyhow::Result<(OscillationProblem, Option<f64>)> {
    let path = loaded.path.display();
    if loaded.conditions.is_empty() {
        anyhow::ensure!(
            draft.is_none(),
            "--draft: {path} holds one loading condition; --draft picks between [[hydrodynamics.condition]] entries"
        );
        return Ok((problem(loaded)?, None));
    }
    let set = loading_conditions(loaded)?;
    let first = loaded
        .conditions
        .iter()
        .find(|c| c.index == 0)
        .expect("condition 0 exists");
    let draft = draft.unwrap_or(first.draft);
    let p = problem_at_draft(&set, draft).with_context(|| format!("{path}: --draft {draft}"))?;
    Ok((p, Some(draft)))
}

/// The point the decoupled periods are computed about, by name.
pub fn decoupled_point(
    problem: &OscillationProblem,
    about: Option<About>,
) -> anyhow::Result<(&'static str, Vector3<f64>)> {
    Ok(match about {
        None => decoupling_point(problem),
        Some(About::Cf) => (
            "CF",
            centre_of_flotation(&problem.restoring).context(
                "--about cf: the body has no waterplane (C33 = 0), so no centre of flotation; use --about cg or co",
            )?,
        ),
        Some(About::Cg) => ("CG", centre_of_gravity(&problem.rigid_body_mass)),
        Some(About::Co) => ("CO", Vector3::zeros()),
    })
}

struct Periods {
    /// (DOF, mode): heave, roll, pitch, then surge, sway, yaw where restored.
    decoupled: Vec<(usize, Result<NaturalMode, PhysicsError>)>,
    coupled: Result<Vec<NaturalMode>, PhysicsError>,
}

impl Periods {
    /// A non-finite intermediate means the input holds extreme values: that is
    /// bad input, not a period that does not exist.
    fn first_non_finite(&self) -> Option<&PhysicsError> {
        self.decoupled
            .iter()
            .filter_map(|(_, m)| m.as_ref().err())
            .chain(self.coupled.as_ref().err())
            .find(|e| matches!(e, PhysicsError::NonFinite(_)))
    }
}

fn solve(problem: &OscillationProblem, point: &Vector3<f64>, start: f64) -> Periods {
    let at_point = problem.about_point(point);
    Periods {
        decoupled: {
            // Surge, sway and yaw too where a mooring or controller restores them.
            let restored = restored_dofs(&problem.restoring);
            OSCILLATING_DOFS
                .iter()
                .chain(FREE_DOFS.iter().filter(|d| restored.contains(d)))
                .map(|&d| (d, decoupled_mode(&at_point, d, start)))
                .collect()
        },
        coupled: coupled_modes(problem),
    }
}

/// Shares below 1e-12 are round-off of exactly decoupled DOFs.
fn tidy(share: f64) -> f64 {
    if share.abs() < 1e-12 { 0.0 } else { share }
}

fn mode_json(m: &NaturalMode, index: Option<usize>) -> Value {
    let mut v = json!({
        "T_s": m.period,
        "omega_rad_s": m.omega,
        "zeta": m.damping_ratio,
        "zeta_modal": m.modal_damping_ratio,
        "T_damped_s": m.damped_period,
    });
    if let Some(i) = index {
        let mut named = json!({"index": i, "mode": m.name()});
        named
            .as_object_mut()
            .expect("an object")
            .extend(v.as_object().expect("an object").clone());
        v = named;
    }
    for (k, dof) in ["heave", "roll", "pitch"].iter().enumerate() {
        v[format!("{dof}_share")] = json!(tidy(m.participation[2 + k]));
    }
    v["roots"] = json!(m.roots_found);
    v
}

/// Warnings about how far the data can be trusted near a root.
fn check_data(problem: &OscillationProblem, periods: &Periods) {
    if let AddedMass::Table(t) = &problem.added_mass
        && t.omega.len() < 5
    {
        warn(&format!(
            "the added-mass data have only {} frequencies; periods interpolated between so few rows may be far off",
            t.omega.len()
        ));
    }
    let coupled = periods.coupled.as_deref().unwrap_or(&[]);
    // One line per wide interval, naming the roots in it.
    let mut wide: Vec<((f64, f64), Vec<String>)> = Vec::new();
    for (method, m) in periods
        .decoupled
        .iter()
        .filter_map(|(_, m)| m.as_ref().ok())
        .map(|m| ("decoupled", m))
        .chain(coupled.iter().map(|m| ("coupled", m)))
    {
        if let Some((a, b)) = m.bracket
            && b - a > 0.2 * m.omega
        {
            let text = format!("{method} {} ω = {:.4}", m.name(), m.omega);
            match wide.iter_mut().find(|w| w.0 == (a, b)) {
                Some(w) => w.1.push(text),
                None => wide.push(((a, b), vec![text])),
            }
        }
    }
    for ((a, b), roots) in wide {
        warn(&format!(
            "table rows {a:.4} and {b:.4} rad/s are more than 20 % of ω apart around {} rad/s; the added mass there is interpolated over a wide gap",
            roots.join(", ")
        ));
    }
}

pub fn run(args: PeriodsArgs) -> anyhow::Result<Outcome> {
    anyhow::ensure!(
        args.start.is_finite() && args.start > 0.0,
        "--start: expected a positive frequency in rad/s"
    );
    super::check_svg_name(args.plot.as_deref())?;
    anyhow::ensure!(
        args.plot.is_none() || args.sweep.is_some(),
        "--plot: draws a sweep; give --sweep PARAM=START:STEP:END"
    );
    let loaded = load(&args.vessel)?;
    let swept = args
        .sweep
        .as_deref()
        .and_then(|s| s.split_once('='))
        .map(|(p, _)| p.trim().to_string());
    if let (Some(sweep), Some("mass")) = (&args.sweep, swept.as_deref()) {
        return run_mass_sweep(&args, &loaded, sweep);
    }
    if let Some(sweep) = &args.sweep
        && swept.as_deref() == Some("draft")
    {
        anyhow::ensure!(
            args.draft.is_none(),
            "--draft and --sweep draft=…: give one"
        );
        return run_draft_sweep(&args, &loaded, sweep);
    }
    let (base, draft) = problem_for_draft(&loaded, args.draft)?;
    let (about_name, point) = decoupled_point(&base, args.about)?;
    if let Some(sweep) = &args.sweep {
        return run_sweep(&args, &loaded, &base, &point, sweep);
    }
    if let Some(d) = draft {
        let drafts: Vec<String> = loaded
            .conditions
            .iter()
            .map(|c| format!("{}", c.draft))
            .collect();
        note_line(&format!(
            "{} loading conditions (draughts {} m); periods at {d} m (choose with --draft, or --sweep draft=START:STEP:END)",
            drafts.len(),
            drafts.join(", ")
        ));
    }
    let periods = solve(&base, &point, args.start);
    if let Some(e) = periods.first_non_finite() {
        anyhow::bail!("{}: {e}", loaded.path.display());
    }
    check_data(&base, &periods);
    let springs = restored_dofs(&base.restoring);
    let free: Vec<&str> = (0..6)
        .filter(|d| !springs.contains(d))
        .map(|d| DOF_NAMES[d])
        .collect();
    if !free.is_empty() && free != ["surge", "sway", "yaw"] {
        note_line(&format!(
            "{}: no restoring, so no natural period; they move freely with the others",
            free.join(", ")
        ));
    }
    for (dof, m) in &periods.decoupled {
        match m {
            Err(e) if base.restoring[(*dof, *dof)] == 0.0 => note_line(&format!("decoupled {e}")),
            Err(e) => warn(&format!("decoupled {e}")),
            Ok(m) if m.roots_found > 1 => note_line(&format!(
                "decoupled {}: {} solutions in the data's range; reporting the one nearest --start {} rad/s",
                m.name(),
                m.roots_found,
                args.start
            )),
            Ok(_) => {}
        }
    }
    if let Ok(modes) = &periods.coupled {
        for why in modes.iter().filter_map(|m| m.damped_fallback.as_ref()) {
            warn(&format!("coupled: {why}"));
        }
    }
    match &periods.coupled {
        Err(e) => warn(&format!("coupled: {e}")),
        Ok(modes) if modes.len() < springs.len() => note_line(&format!(
            "coupled: {} of the {} modes of the restored DOFs lie inside the data's range",
            modes.len(),
            springs.len()
        )),
        Ok(_) => {}
    }
    let mut table = Table::new(
        format!(
            "{}{} — natural periods (decoupled about {about_name} at x = {} m, z = {} m; coupled 6-DOF)",
            loaded.vessel.name,
            draft
                .map(|d| format!(" at draught {d} m"))
                .unwrap_or_default(),
            number_text(point.x),
            number_text(point.z)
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
    let mode_cells = |m: &NaturalMode| -> Vec<Cell> {
        let mut row: Vec<Cell> = vec![
            m.period.into(),
            m.omega.into(),
            m.damping_ratio.into(),
            m.modal_damping_ratio.into(),
            m.damped_period.into(),
        ];
        row.extend(m.participation[2..5].iter().map(|&p| Cell::from(tidy(p))));
        row.push(Cell::Integer(m.roots_found as i64));
        row
    };
    for (dof, m) in &periods.decoupled {
        let mut row: Vec<Cell> = vec!["decoupled".into(), Cell::Empty, DOF_NAMES[*dof].into()];
        match m {
            Ok(m) => row.extend(mode_cells(m)),
            Err(_) => row.extend(std::iter::repeat_n(Cell::Empty, 9)),
        }
        table.push(row);
    }
    let coupled = periods.coupled.as_deref().unwrap_or(&[]);
    for (i, m) in coupled.iter().enumerate() {
        let mut row: Vec<Cell> = vec![
            "coupled".into(),
            Cell::Integer(i as i64 + 1),
            m.name().into(),
        ];
        row.extend(mode_cells(m));
        table.push(row);
    }
    let mut decoupled_json = serde_json::Map::new();
    for (dof, m) in &periods.decoupled {
        let v = match m {
            Ok(m) => mode_json(m, None),
            Err(e) => json!({"error": e.to_string()}),
        };
        decoupled_json.insert(DOF_NAMES[*dof].into(), v);
    }
    let coupled_json: Value = match &periods.coupled {
        Ok(modes) => modes
            .iter()
            .enumerate()
            .map(|(i, m)| mode_json(m, Some(i + 1)))
            .collect(),
        Err(e) => json!({"error": e.to_string()}),
    };
    let mut json = json!({"vessel": loaded.vessel.name});
    if let Some(d) = draft {
        json["draft_m"] = json!(d);
    }
    let rest = json!({
        "decoupled_about": about_name,
        "decoupled_about_point_m": [point.x, point.y, point.z],
        "start_rad_s": args.start,
        "inertia_is_estimate": loaded.dynamics.as_ref().is_some_and(|d| d.inertia_is_estimate),
        "without_restoring": free,
        "decoupled": Value::Object(decoupled_json),
        "coupled": coupled_json,
    });
    if let (Some(object), Value::Object(rest)) = (json.as_object_mut(), rest) {
        object.extend(rest);
    }
    emit(&Report::new(vec![table], json), &args.output)?;
    Ok(Outcome::Done)
}

fn run_sweep(
    args: &PeriodsArgs,
    loaded: &LoadedVessel,
    base: &OscillationProblem,
    point: &Vector3<f64>,
    sweep: &str,
) -> anyhow::Result<Outcome> {
    let (param, range) = sweep
        .split_once('=')
        .context("--sweep: expected PARAM=START:STEP:END, e.g. gm_t=1:0.5:10")?;
    let values = parse_range("--sweep", range, SWEEP_ROWS)?;
    let vessel = &loaded.vessel;
    let param = param.trim();
    let column = match param {
        "gm_t" => {
            anyhow::ensure!(
                centre_of_flotation(&base.restoring).is_some(),
                "--sweep gm_t: the body has no waterplane (C33 = 0); GM_T belongs to floating bodies"
            );
            "GM_T_m".to_string()
        }
        "r44" | "r55" | "r66" => format!("R{}_m", &param[1..]),
        other => {
            anyhow::bail!(
                "--sweep: unknown parameter '{other}': expected gm_t, r44, r55, r66, mass or draft"
            )
        }
    };
    let mut table = Table::new(
        format!("{} — natural periods against {}", vessel.name, column),
        &[&[column.as_str()][..], &PERIOD_COLUMNS].concat(),
    );
    let mut rows_json = Vec::new();
    for v in values {
        anyhow::ensure!(
            param == "gm_t" || v > 0.0,
            "--sweep: {param} = {v} is not allowed (radii must be positive)"
        );
        let p = match param {
            "gm_t" => base.with_transverse_metacentric_height(point, vessel.weight(), v),
            "r44" => base.with_radius_of_gyration(&vessel.centre_of_gravity, vessel.mass, 3, v),
            "r55" => base.with_radius_of_gyration(&vessel.centre_of_gravity, vessel.mass, 4, v),
            _ => base.with_radius_of_gyration(&vessel.centre_of_gravity, vessel.mass, 5, v),
        };
        let periods = solve(&p, point, args.start);
        if let Some(e) = periods.first_non_finite() {
            anyhow::bail!("{}: {param} = {v}: {e}", loaded.path.display());
        }
        let mut row: Vec<Cell> = vec![v.into()];
        let mut obj = json!({ column.clone(): v });
        warn_row(&format!("{param} = {v}"), &periods);
        period_cells(&periods, args.start, &mut row, &mut obj);
        table.push(row);
        rows_json.push(obj);
    }
    let json = json!({"vessel": vessel.name, "sweep": param, "rows": rows_json});
    let x_label = match param {
        "gm_t" => "GM_T (m)".to_string(),
        r => format!("radius of gyration R{} (m)", &r[1..]),
    };
    plot_sweep(args.plot.as_deref(), &table, (&column, &x_label))?;
    emit(&Report::new(vec![table], json), &args.output)?;
    Ok(Outcome::Done)
}

/// What a sweep row could not give, one warning each, naming the row: the
/// coupled modes lost, or a mode's ζ left at the modal estimate.
fn warn_row(row: &str, periods: &Periods) {
    match &periods.coupled {
        Err(e) => warn(&format!("--sweep {row}: coupled: {e}")),
        Ok(modes) => {
            for why in modes.iter().filter_map(|m| m.damped_fallback.as_ref()) {
                warn(&format!("--sweep {row}: coupled: {why}"));
            }
        }
    }
}

/// The coupled periods of the modes nearest heave, roll and pitch, and the
/// decoupled ones, as cells and JSON fields of one sweep row.
fn period_cells(periods: &Periods, start: f64, row: &mut Vec<Cell>, obj: &mut Value) {
    for (k, (_, m)) in periods.decoupled.iter().take(3).enumerate() {
        let t = m.as_ref().ok().map(|m| m.period);
        row.push(t.into());
        obj[format!("T_{}_decoupled_s", MODE_NAMES[k])] = json!(t);
    }
    let coupled = periods.coupled.as_deref().unwrap_or(&[]);
    for (k, &d) in OSCILLATING_DOFS.iter().enumerate() {
        let t = mode_nearest(coupled, d, start).map(|m| m.period);
        row.push(t.into());
        obj[format!("T_{}_coupled_s", MODE_NAMES[k])] = json!(t);
    }
}

const PERIOD_COLUMNS: [&str; 6] = [
    "T_heave_decoupled_s",
    "T_roll_decoupled_s",
    "T_pitch_decoupled_s",
    "T_heave_coupled_s",
    "T_roll_coupled_s",
    "T_pitch_coupled_s",
];

/// `--sweep draft=A:STEP:B`: periods between the file's loading conditions, the
/// data interpolated linearly in draught (`physics::conditions`); the decoupled
/// ones about each draught's own CF (or `--about`).
fn run_draft_sweep(
    args: &PeriodsArgs,
    loaded: &LoadedVessel,
    sweep: &str,
) -> anyhow::Result<Outcome> {
    let path = loaded.path.display();
    anyhow::ensure!(
        !loaded.conditions.is_empty(),
        "--sweep draft: {path} has one loading condition; give [[hydrodynamics.condition]] entries, each a draft with its own data"
    );
    let (_, range) = sweep.split_once('=').expect("checked by the caller");
    let drafts = parse_range("--sweep", range, SWEEP_ROWS)?;
    let set = loading_conditions(loaded)?;
    let mut columns = vec!["draft_m", "mass_t"];
    columns.extend(PERIOD_COLUMNS);
    let mut table = Table::new(
        format!(
            "{} — natural periods against draught (data linear in draught between {} conditions)",
            loaded.vessel.name,
            set.len()
        ),
        &columns,
    );
    let mut rows_json = Vec::new();
    for t in drafts {
        let p = problem_at_draft(&set, t).with_context(|| format!("{path}: --sweep draft"))?;
        let (_, point) =
            decoupled_point(&p, args.about).with_context(|| format!("--sweep draft: at {t} m"))?;
        let periods = solve(&p, &point, args.start);
        if let Some(e) = periods.first_non_finite() {
            anyhow::bail!("{path}: draft = {t} m: {e}");
        }
        let mass_t = p.rigid_body_mass[(0, 0)] / 1000.0;
        let mut row: Vec<Cell> = vec![t.into(), mass_t.into()];
        let mut obj = json!({"draft_m": t, "mass_t": mass_t});
        warn_row(&format!("draft = {t} m"), &periods);
        period_cells(&periods, args.start, &mut row, &mut obj);
        table.push(row);
        rows_json.push(obj);
    }
    let json = json!({"vessel": loaded.vessel.name, "sweep": "draft", "rows": rows_json});
    plot_sweep(args.plot.as_deref(), &table, ("draft_m", "draught T (m)"))?;
    emit(&Report::new(vec![table], json), &args.output)?;
    Ok(Outcome::Done)
}

/// `--plot` of a sweep: the decoupled and coupled periods against the swept value.
fn plot_sweep(
    plot: Option<&std::path::Path>,
    table: &Table,
    x: (&str, &str),
) -> anyhow::Result<()> {
    let Some(plot) = plot else { return Ok(()) };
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
        x,
        &[("natural period T (s)", &lines)],
    );
    // One colour a DOF; solid decoupled, dashed coupled.
    for (k, line) in figure.charts[0].lines.iter_mut().enumerate() {
        line.style = Some((k % 3, k / 3));
    }
    figure.title = table.title.clone();
    write_svg(plot, &figure).map_err(|e| anyhow::anyhow!("--plot {e}"))
}

/// `--sweep mass=A:STEP:B` (kg, or t written): the wall-sided vessel reloaded at each mass
/// (`Vessel::at_mass`: the load at the CG, ∇ = m/ρ, the draught and KB from
/// the added slice), M_RB scaled with the radii of gyration kept, the added
/// mass and damping as given.
fn run_mass_sweep(
    args: &PeriodsArgs,
    loaded: &LoadedVessel,
    sweep: &str,
) -> anyhow::Result<Outcome> {
    let path = loaded.path.display();
    let (_, range) = sweep.split_once('=').expect("checked by the caller");
    let masses = parse_mass_range("--sweep mass", range, SWEEP_ROWS)?;
    let vessel = &loaded.vessel;
    let base = problem(loaded)?;
    let external = loaded
        .dynamics
        .as_ref()
        .map_or_else(Matrix6::zeros, |d| d.external_stiffness);
    note_line(
        "--sweep mass: the added mass and damping are kept as the file gives them (at its own draught)",
    );
    let mut columns = vec!["mass_t", "draft_m"];
    columns.extend(PERIOD_COLUMNS);
    let mut table = Table::new(
        format!(
            "{} — natural periods against mass (wall-sided, loaded at the CG)",
            vessel.name
        ),
        &columns,
    );
    let mut rows_json = Vec::new();
    for mass_kg in masses {
        let mass_t = mass_kg / 1000.0;
        let reloaded = vessel
            .at_mass(mass_kg)
            .with_context(|| format!("{path}: --sweep mass = {mass_t} t"))?;
        let g = restoring_matrix(&reloaded).with_context(|| format!("{path}: mass {mass_t} t"))?;
        let p = base.at_mass(
            &g,
            &external,
            reloaded.mass / vessel.mass,
            &vessel.centre_of_gravity,
            &reloaded.centre_of_gravity,
        );
        let (_, point) = decoupled_point(&p, args.about)
            .with_context(|| format!("--sweep mass: at {mass_t} t"))?;
        let periods = solve(&p, &point, args.start);
        if let Some(e) = periods.first_non_finite() {
            anyhow::bail!("{path}: mass = {mass_t} t: {e}");
        }
        let draft = reloaded.particulars.map(|p| p.draft);
        let mut row: Vec<Cell> = vec![mass_t.into(), draft.into()];
        let mut obj = json!({"mass_t": mass_t, "draft_m": draft});
        warn_row(&format!("mass = {mass_t} t"), &periods);
        period_cells(&periods, args.start, &mut row, &mut obj);
        table.push(row);
        rows_json.push(obj);
    }
    let json = json!({"vessel": vessel.name, "sweep": "mass", "rows": rows_json});
    plot_sweep(args.plot.as_deref(), &table, ("mass_t", "mass m (t)"))?;
    emit(&Report::new(vec![table], json), &args.output)?;
    Ok(Outcome::Done)
}
