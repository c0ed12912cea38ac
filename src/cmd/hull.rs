//! `hydro hull`: hydrostatics from a hull mesh at a floating position, a table over
//! drafts, or the floating equilibrium for a mass and CG.

use super::{Outcome, OutputArgs, emit, note_line, parse_range, radians, warn};
use anyhow::Context;
use clap::{Args, ValueEnum};
use hydro::input::mesh_file::read_mesh;
use hydro::input::vessel_file::parse_vessel_text;
use hydro::input::vessel_file::schema::QuadratureName;
use hydro::output::curves_of_form::{Curve, CurvesOfForm, write_curves_of_form_svg};
use hydro::output::{Cell, Format, Report, Table, number_text};
use hydro::physics::Vector3;
use hydro::physics::frames::wamit_to_body;
use hydro::physics::mesh::{
    Mesh, MeshHydrostatics, Position, Quadrature, find_equilibrium, fossen_restoring_matrix,
    hydrostatic_table, hydrostatics_and_areas, wamit_restoring_matrix,
};
use hydro::physics::mesh::{TABLE_ROWS, hull_datum};
use serde_json::{Value, json};
use std::path::PathBuf;

#[derive(Clone, Copy, ValueEnum)]
pub enum Rule {
    /// Exact integrals over each planar panel
    Exact,
    /// WAMIT's one point a panel (the centroid) for the waterplane moments
    Wamit,
}

#[derive(Args)]
pub struct HullArgs {
    /// Mesh file: WAMIT .gdf or STL (x forward, y to port, z up, origin at CO on
    /// the waterline); or a vessel file (.toml, .json, `-` for standard input)
    /// with a [hull] section, whose mass, CG, ρ and g are then used
    pub mesh: PathBuf,
    /// Heave (sinkage) z, metres (positive down); the start for --equilibrium
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = super::values::metres)]
    pub z: f64,
    /// Heel φ, degrees (positive starboard down)
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = super::values::degrees)]
    pub phi: f64,
    /// Trim θ, degrees (positive bow up)
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = super::values::degrees)]
    pub theta: f64,
    /// Hydrostatic table over drafts START:STEP:END, metres above the
    /// baseline (--baseline-z)
    #[arg(long, allow_hyphen_values = true)]
    pub drafts: Option<String>,
    /// The moulded baseline, BODY z in metres (down), from which --drafts,
    /// --kg, KB and KM are measured [default: the vessel file's [hull]
    /// baseline_z, else the mesh's lowest point]
    #[arg(long, allow_hyphen_values = true, value_parser = super::values::metres)]
    pub baseline_z: Option<f64>,
    /// Mass of the body: kg, or tonnes with `t` written (6000t) (for the
    /// restoring matrices and --equilibrium)
    #[arg(long, value_parser = super::mass_value)]
    pub mass: Option<f64>,
    /// Centre of gravity X,Y,Z in metres from CO, BODY axes (z down)
    #[arg(long, allow_hyphen_values = true)]
    pub cg: Option<String>,
    /// Find the floating position for --mass and --cg, starting from --z/--phi/--theta
    #[arg(long)]
    pub equilibrium: bool,
    /// With --drafts: also draw the hydrostatic curves into this SVG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// KG (m above the baseline) for MCT 1 cm in --drafts; without it GM_L ≈ BM_L
    #[arg(long, value_parser = super::values::metres, allow_hyphen_values = true)]
    pub kg: Option<f64>,
    /// Quadrature of the waterplane moments [default: exact, or the vessel file's]
    #[arg(long, value_enum)]
    pub rule: Option<Rule>,
    /// Water density, kg/m³ [default: 1025, or the vessel file's]
    #[arg(long, value_parser = super::values::water_density)]
    pub rho: Option<f64>,
    /// Gravity, m/s² [default: 9.81, or the vessel file's]
    #[arg(long, value_parser = super::values::gravity)]
    pub g: Option<f64>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Mesh warnings and errors, said where.
fn check_mesh(mesh: &Mesh, name: &str) -> anyhow::Result<()> {
    let report = mesh.check();
    if report.inconsistent_edges > 0 {
        let at = report.first_inconsistent_at.unwrap_or_default();
        anyhow::bail!(
            "{name}: the panel normals are inconsistent across {} edges (for one, near x = {:.3}, y = {:.3}, z = {:.3} m, BODY axes): the volume would be meaningless",
            report.inconsistent_edges,
            at.x,
            at.y,
            at.z
        );
    }
    let top_edges = report.open_edges - report.open_edges_below_top;
    if top_edges > 0 {
        note_line(&format!(
            "{name}: the mesh is open at its top ({top_edges} edges at z = {:.4} m): it describes the wetted hull only, and positions that would put that edge under water are refused",
            report.open_edge_top.unwrap_or(0.0) + 0.0
        ));
    }
    if report.open_edges_below_top > 0 {
        let at = report.first_open_below_top_at.unwrap_or_default();
        warn(&format!(
            "{name}: {} open edges below the top (one near x = {:.3}, y = {:.3}, z = {:.3} m, BODY axes): gaps or T-junctions between panels of different sizes",
            report.open_edges_below_top, at.x, at.y, at.z
        ));
    }
    if !report.degenerate_faces.is_empty() {
        warn(&format!(
            "{name}: {} panels have no area (the first is panel {}); they are ignored",
            report.degenerate_faces.len(),
            report.degenerate_faces[0] + 1
        ));
    }
    Ok(())
}

fn hydrostatics_rows(
    h: &MeshHydrostatics,
    rho: f64,
    keel: Option<f64>,
) -> Vec<(&'static str, f64, &'static str)> {
    let wp = &h.waterplane;
    let mut rows = vec![
        ("volume", h.volume, "m3"),
        ("volume_x", h.volumes[0], "m3"),
        ("volume_y", h.volumes[1], "m3"),
        ("volume_z", h.volumes[2], "m3"),
        ("volume_spread", h.volume_spread(), "1"),
        ("displacement", rho * h.volume / 1000.0, "t"),
        ("x_b", h.centre_of_buoyancy.x, "m"),
        ("y_b", h.centre_of_buoyancy.y, "m"),
        ("z_b", h.centre_of_buoyancy.z, "m"),
        ("wetted_area", h.wetted_area, "m2"),
        ("A_wp", wp.area, "m2"),
        ("LCF", wp.lcf, "m"),
        ("TCF", wp.tcf, "m"),
        ("I_T", wp.transverse_inertia, "m4"),
        ("I_L", wp.longitudinal_inertia, "m4"),
        ("I_xy", wp.product_inertia, "m4"),
        ("BM_T", wp.transverse_inertia / h.volume, "m"),
        ("BM_L", wp.longitudinal_inertia / h.volume, "m"),
        ("draft", h.draft, "m"),
    ];
    if let Some(k) = keel {
        let kb = k - h.centre_of_buoyancy.z;
        rows.push(("KB", kb, "m"));
        rows.push(("KM_T", kb + wp.transverse_inertia / h.volume, "m"));
        rows.push(("KM_L", kb + wp.longitudinal_inertia / h.volume, "m"));
    }
    rows
}

fn matrix_json(m: &nalgebra::Matrix6<f64>) -> Value {
    json!(
        (0..6)
            .map(|i| (0..6).map(|j| m[(i, j)]).collect::<Vec<_>>())
            .collect::<Vec<_>>()
    )
}

fn matrix_table(title: String, m: &nalgebra::Matrix6<f64>) -> Table {
    let mut t = Table::new(title, &["row", "1", "2", "3", "4", "5", "6"]);
    for i in 0..6 {
        let mut row: Vec<Cell> = vec![Cell::Integer(i as i64 + 1)];
        row.extend((0..6).map(|j| Cell::from(m[(i, j)])));
        t.push(row);
    }
    t
}

/// What a vessel file with a [hull] section gives `hull`: the mesh, its rule,
/// and the body's mass, CG, ρ and g.
struct VesselHull {
    mesh: PathBuf,
    rule: Rule,
    mass: f64,
    cg: Vector3<f64>,
    rho: f64,
    g: f64,
    /// `[hull] baseline_z`, when the file gives it.
    baseline_z: Option<f64>,
}

fn is_vessel_file(path: &std::path::Path) -> bool {
    path == std::path::Path::new("-")
        || path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("toml") || e.eq_ignore_ascii_case("json"))
}

fn vessel_hull(path: &std::path::Path) -> anyhow::Result<VesselHull> {
    let (name, text) = match super::stdin_document(path)? {
        Some(d) => d,
        None => (path.to_path_buf(), hydro::input::read_document_text(path)?),
    };
    let file = parse_vessel_text(&name, &text)?;
    if file.lightship.is_some() {
        // A loading condition: its mesh, and the mass and CG of its items.
        let condition =
            hydro::input::vessel_file::loading_condition::load_condition_text(&name, &text)?;
        for warning in &condition.warnings {
            super::warn(warning);
        }
        let totals = hydro::physics::large_angle::condition_totals(&condition.items);
        return Ok(VesselHull {
            mesh: condition.hull.mesh_path,
            rule: match file.hull.as_ref().and_then(|h| h.quadrature) {
                Some(QuadratureName::Wamit) => Rule::Wamit,
                _ => Rule::Exact,
            },
            mass: totals.mass,
            cg: totals.centre_of_gravity,
            rho: condition.hull.rho,
            g: condition.hull.g,
            baseline_z: condition
                .hull
                .datum
                .baseline_given
                .then_some(condition.hull.datum.baseline_z),
        });
    }
    let section = file.hull.as_ref().with_context(|| {
        format!(
            "{}: hull: missing section: `hydro hull` on a vessel file needs [hull] mesh = \"…\" (or give the mesh file itself)",
            name.display()
        )
    })?;
    let mesh = name
        .parent()
        .unwrap_or(std::path::Path::new("."))
        .join(&section.mesh);
    let rule = match section.quadrature {
        Some(QuadratureName::Wamit) => Rule::Wamit,
        _ => Rule::Exact,
    };
    let loaded = super::load_document(&name, &text)?;
    let v = &loaded.vessel;
    Ok(VesselHull {
        mesh,
        rule,
        mass: v.mass,
        cg: v.centre_of_gravity,
        rho: v.environment.rho,
        g: v.environment.g,
        baseline_z: section.baseline_z,
    })
}

pub fn run(mut args: HullArgs) -> anyhow::Result<Outcome> {
    if is_vessel_file(&args.mesh) {
        let from = vessel_hull(&args.mesh)?;
        args.mesh = from.mesh;
        args.rule = args.rule.or(Some(from.rule));
        args.rho = args.rho.or(Some(from.rho));
        args.g = args.g.or(Some(from.g));
        args.mass = args.mass.or(Some(from.mass));
        args.baseline_z = args.baseline_z.or(from.baseline_z);
        if args.cg.is_none() {
            args.cg = Some(format!("{:?},{:?},{:?}", from.cg.x, from.cg.y, from.cg.z));
        }
    }
    super::check_svg_name(args.plot.as_deref())?;
    anyhow::ensure!(
        args.plot.is_none() || args.drafts.is_some(),
        "--plot: draws the hydrostatic curves of --drafts START:STEP:END"
    );
    let rho = args.rho.unwrap_or(1025.0);
    let g = args.g.unwrap_or(9.81);
    anyhow::ensure!(
        rho.is_finite() && rho > 0.0 && g.is_finite() && g > 0.0,
        "--rho and --g must be positive"
    );
    anyhow::ensure!(args.z.is_finite(), "--z: expected a finite heave in metres");
    let name = args.mesh.display().to_string();
    anyhow::ensure!(
        args.mesh != std::path::Path::new("-"),
        "-: a mesh cannot be read from standard input (give the .gdf or .stl file)"
    );
    let mesh = read_mesh(&args.mesh)?;
    check_mesh(&mesh, &name)?;
    let rule = args.rule.unwrap_or(Rule::Exact);
    let quadrature = match rule {
        Rule::Exact => Quadrature::Exact,
        Rule::Wamit => Quadrature::Centroid,
    };
    let mut position = Position {
        z: args.z,
        phi: radians("phi", args.phi)?,
        theta: radians("theta", args.theta)?,
    };
    let datum = hull_datum(&mesh, args.baseline_z, None)
        .with_context(|| format!("{name}: --baseline-z"))?;
    let keel_depth = datum.baseline_z;
    let rho_g = rho * g;

    if let Some(range) = &args.drafts {
        let drafts = parse_range("--drafts", range, TABLE_ROWS)?;
        anyhow::ensure!(
            drafts.iter().all(|&t| t > 0.0),
            "--drafts: drafts must be positive"
        );
        let mut table = Table::new(
            format!(
                "{name} — hydrostatic table (draughts from the {} at z = {keel_depth:.4} m, ρ = {} kg/m³)",
                if datum.baseline_given {
                    "moulded baseline"
                } else {
                    "mesh's lowest point"
                },
                rho
            ),
            &[
                "draft_m",
                "volume_m3",
                "displacement_t",
                "KB_m",
                "LCB_m",
                "A_wp_m2",
                "LCF_m",
                "TPC_t_cm",
                "MCT_1cm_t_m",
                "BM_T_m",
                "BM_L_m",
                "KM_T_m",
                "KM_L_m",
                "C_b",
                "C_wp",
            ],
        );
        let computed = hydrostatic_table(&mesh, &drafts, keel_depth, rho, args.kg, quadrature);
        for (t, r) in drafts.iter().zip(computed) {
            let r = r.with_context(|| format!("{name}: draft {t} m"))?;
            let values = [
                r.draft,
                r.volume,
                r.displacement_t,
                r.kb,
                r.lcb,
                r.waterplane_area,
                r.lcf,
                r.tpc,
                r.mct_1cm,
                r.bm_t,
                r.bm_l,
                r.km_t,
                r.km_l,
                r.block_coefficient,
                r.waterplane_coefficient,
            ];
            table.push(values.iter().map(|&v| Cell::from(v)).collect());
        }
        if args.kg.is_none() {
            note_line("MCT 1 cm uses GM_L ≈ BM_L; give --kg for GM_L = KB + BM_L − KG");
        }
        let json = json!({"mesh": name, "rho_kg_m3": rho, "baseline_z_m": keel_depth, "rows": table.rows_json()});
        if let Some(plot) = &args.plot {
            let curves = [
                ("displacement_t", "displacement Δ (t)"),
                ("KB_m", "KB (m)"),
                ("KM_T_m", "KM_T (m)"),
                ("BM_L_m", "BM_L (m)"),
                ("LCB_m", "LCB from CO (m)"),
                ("LCF_m", "LCF from CO (m)"),
                ("A_wp_m2", "waterplane area (m²)"),
                ("TPC_t_cm", "TPC (t/cm)"),
                ("MCT_1cm_t_m", "MCT 1 cm (t·m)"),
                ("C_b", "C_B"),
                ("C_wp", "C_WP"),
            ];
            let figure = CurvesOfForm {
                title: table.title.clone(),
                draught_label: "draught T (m)".into(),
                curves: curves
                    .iter()
                    .filter_map(|(column, label)| {
                        Some(Curve {
                            label: label.to_string(),
                            points: table.column_pairs("draft_m", column)?,
                        })
                    })
                    .collect(),
            };
            write_curves_of_form_svg(plot, &figure).map_err(|e| anyhow::anyhow!("--plot {e}"))?;
        }
        emit(&Report::new(vec![table], json), &args.output)?;
        return Ok(Outcome::Done);
    }

    let cg = args
        .cg
        .as_deref()
        .map(|t| super::values::point(t).map_err(|e| anyhow::anyhow!("--cg: {e}")))
        .transpose()?;
    if let Some(m) = args.mass {
        anyhow::ensure!(
            m.is_finite() && m > 0.0,
            "--mass: expected a positive mass in kg"
        );
    }
    let mut equilibrium = None;
    if args.equilibrium {
        let mass = args.mass.context("--equilibrium needs --mass")?;
        let cg = cg.context("--equilibrium needs --cg X,Y,Z")?;
        let eq = find_equilibrium(&mesh, mass, rho, &cg, position).with_context(|| name.clone())?;
        position = eq.position;
        if eq.loll {
            warn(&format!(
                "{name}: unstable upright (GM_T < 0); it floats at an angle of loll, φ = {:.4}°{}",
                position.phi.to_degrees(),
                if cg.y == 0.0 {
                    " (or as far to the other side: no heeling moment picks one)"
                } else {
                    ""
                }
            ));
        } else if !eq.roll_stable {
            warn(&format!(
                "{name}: this equilibrium is unstable in roll and no angle of loll was found"
            ));
        }
        equilibrium = Some(eq);
    }
    // A_wp(ζ) about this position, for the nonlinear heave term: printed by the
    // table and JSON forms only (the CSV is the summary), so computed only then,
    // in the same pass as the hydrostatics.
    let with_area_table = args.output.format != Format::Csv;
    // The levels: ±20 % of the draft in steps of 5 %.
    let sinkages: Vec<f64> = if with_area_table {
        let scale = mesh.depth_below_water(&position).max(1e-3);
        (-4..=4).map(|k| 0.05 * scale * k as f64).collect()
    } else {
        Vec::new()
    };
    let (h, areas) = hydrostatics_and_areas(&mesh, &position, quadrature, &sinkages)
        .with_context(|| name.clone())?;
    let mut summary = Table::new(
        format!(
            "{name} — hydrostatics at z = {} m, phi = {} deg{}, theta = {} deg ({} quadrature)",
            number_text(position.z),
            number_text(position.phi.to_degrees()),
            if equilibrium.as_ref().is_some_and(|e| e.loll) {
                " (angle of loll)"
            } else {
                ""
            },
            number_text(position.theta.to_degrees()),
            match rule {
                Rule::Exact => "exact",
                Rule::Wamit => "WAMIT one-point",
            }
        ),
        &["quantity", "value", "unit"],
    );
    let keel = (position.phi == 0.0 && position.theta == 0.0).then_some(keel_depth + position.z);
    let rows = hydrostatics_rows(&h, rho, keel);
    let mut hydro_json = serde_json::Map::new();
    for (q, v, u) in &rows {
        summary.push(vec![(*q).into(), (*v).into(), (*u).into()]);
        hydro_json.insert(format!("{q}_{u}").replace("_1", ""), json!(v));
    }
    let mut tables = vec![summary];
    let mut json = json!({
        "mesh": name,
        "position": {"z_m": position.z, "phi_deg": position.phi.to_degrees(), "theta_deg": position.theta.to_degrees()},
        "hydrostatics": hydro_json,
    });
    if let Some(eq) = &equilibrium {
        json["equilibrium_iterations"] = json!(eq.iterations);
        json["roll_stable"] = json!(eq.roll_stable);
        json["loll"] = json!(eq.loll);
    }
    if with_area_table {
        let mut area_table = Table::new(
            "waterplane area against further sinkage",
            &["zeta_m", "A_wp_m2"],
        );
        for (zeta, area) in sinkages.iter().zip(areas) {
            if let Some(area) = area {
                area_table.push(vec![(*zeta).into(), area.into()]);
            }
        }
        json["area_table"] = json!(area_table.rows_json());
        tables.push(area_table);
    }
    if let (Some(mass), Some(cg)) = (args.mass, cg) {
        let c_body = wamit_restoring_matrix(&h, rho_g, mass * g, &cg);
        let c_wamit = wamit_to_body(&c_body);
        let (fossen, gm_t, gm_l) = fossen_restoring_matrix(&h, rho_g, &cg);
        tables.push(matrix_table(
            "WAMIT-convention restoring matrix at CO, WAMIT axes (z up, y to port), SI".into(),
            &c_wamit,
        ));
        tables.push(matrix_table(
            "Fossen's G at CO, BODY axes (reference §3), SI".into(),
            &fossen,
        ));
        json["C_wamit_SI"] = matrix_json(&c_wamit);
        json["G_SI"] = matrix_json(&fossen);
        json["GM_T_m"] = json!(gm_t);
        json["GM_L_m"] = json!(gm_l);
        let mut stability = Table::new(
            "metacentric heights for the given mass and CG",
            &["quantity", "value", "unit"],
        );
        stability.push(vec!["GM_T".into(), gm_t.into(), "m".into()]);
        stability.push(vec!["GM_L".into(), gm_l.into(), "m".into()]);
        tables.push(stability);
        let imbalance = (rho * h.volume - mass) / mass;
        if imbalance.abs() > 1e-3 && !args.equilibrium {
            warn(&format!(
                "rho * volume differs from --mass by {:.3} %: the body is not floating freely at this position (try --equilibrium)",
                100.0 * imbalance
            ));
        }
    }
    emit(&Report::new(tables, json), &args.output)?;
    Ok(Outcome::Done)
}
