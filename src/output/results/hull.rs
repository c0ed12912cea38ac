//! `hydro hull`'s results: a hull mesh's hydrostatics at one position (with
//! the restoring matrices of a body of given mass and CG), or its
//! hydrostatic table over draughts (reference §3).
//!
//! A box hull at 4 m draught: ∇ = L B T, KB = T/2 and BM_T = B²/(12 T), as
//! `hydro hull` prints them:
//!
//! ```
//! use hydro::output::results::hull::HullOutput;
//! use hydro::physics::mesh::{HullRequest, Mesh, Position, Quadrature, hull_state};
//! use hydro::physics::Vector3;
//!
//! let (l, b, t) = (40.0, 10.0, 4.0);
//! let mesh = Mesh::cuboid(Vector3::new(-l / 2.0, -b / 2.0, -2.0), Vector3::new(l / 2.0, b / 2.0, t));
//! let state = hull_state(&HullRequest {
//!     mesh: &mesh,
//!     rho: 1025.0,
//!     g: 9.81,
//!     quadrature: Quadrature::Exact,
//!     position: Position::default(),
//!     body: None,
//!     equilibrium: false,
//!     baseline_z: t,
//!     area_table: false,
//! })
//! .unwrap();
//! let json = serde_json::to_value(HullOutput::new("box.gdf", "exact", 1025.0, &state, false)).unwrap();
//! let h = &json["hydrostatics"];
//! assert!((h["volume_m3"].as_f64().unwrap() - l * b * t).abs() < 1e-9);
//! assert!((h["KB_m"].as_f64().unwrap() - t / 2.0).abs() < 1e-12);
//! assert!((h["BM_T_m"].as_f64().unwrap() - b * b / (12.0 * t)).abs() < 1e-12);
//! ```

use crate::output::curves_of_form::{Curve, CurvesOfForm};
use crate::output::results::{Attitude, CommandOutput, quantity_table};
use crate::output::{Cell, Table, number_text};
use crate::physics::mesh::{HullNotice, HullState, HydrostaticRow, MeshReport};
use crate::physics::{Matrix6, Notice};
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro hull` prints at one position.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct HullOutput {
    pub mesh: String,
    pub position: Attitude,
    pub hydrostatics: Hydrostatics,
    /// With `--equilibrium`: Newton iterations taken.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub equilibrium_iterations: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub roll_stable: Option<bool>,
    /// At an angle of loll.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub loll: Option<bool>,
    /// A_wp against further sinkage (not in the CSV form, which is the
    /// summary).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub area_table: Option<Vec<AreaRow>>,
    /// With a mass and CG: WAMIT's restoring matrix at CO, WAMIT axes.
    #[serde(rename = "C_wamit_SI", skip_serializing_if = "Option::is_none")]
    pub c_wamit_si: Option<[[f64; 6]; 6]>,
    /// Fossen's G at CO, BODY axes.
    #[serde(rename = "G_SI", skip_serializing_if = "Option::is_none")]
    pub g_si: Option<[[f64; 6]; 6]>,
    #[serde(rename = "GM_T_m", skip_serializing_if = "Option::is_none")]
    pub gm_t_m: Option<f64>,
    #[serde(rename = "GM_L_m", skip_serializing_if = "Option::is_none")]
    pub gm_l_m: Option<f64>,
    #[serde(skip)]
    title: String,
}

/// The hydrostatics at the position (earth axes through the point above
/// CO); KB and KM when upright.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct Hydrostatics {
    pub volume_m3: f64,
    /// ∫x n_x dS, ∫y n_y dS, ∫z n_z dS: their spread is a quality figure.
    pub volume_x_m3: f64,
    pub volume_y_m3: f64,
    pub volume_z_m3: f64,
    pub volume_spread: f64,
    pub displacement_t: f64,
    pub x_b_m: f64,
    pub y_b_m: f64,
    pub z_b_m: f64,
    pub wetted_area_m2: f64,
    #[serde(rename = "A_wp_m2")]
    pub a_wp_m2: f64,
    #[serde(rename = "LCF_m")]
    pub lcf_m: f64,
    #[serde(rename = "TCF_m")]
    pub tcf_m: f64,
    #[serde(rename = "I_T_m4")]
    pub i_t_m4: f64,
    #[serde(rename = "I_L_m4")]
    pub i_l_m4: f64,
    #[serde(rename = "I_xy_m4")]
    pub i_xy_m4: f64,
    #[serde(rename = "BM_T_m")]
    pub bm_t_m: f64,
    #[serde(rename = "BM_L_m")]
    pub bm_l_m: f64,
    pub draft_m: f64,
    #[serde(flatten)]
    pub heights: Option<Heights>,
}

/// Heights above the baseline, upright only.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct Heights {
    #[serde(rename = "KB_m")]
    pub kb_m: f64,
    #[serde(rename = "KM_T_m")]
    pub km_t_m: f64,
    #[serde(rename = "KM_L_m")]
    pub km_l_m: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct AreaRow {
    pub zeta_m: f64,
    #[serde(rename = "A_wp_m2")]
    pub a_wp_m2: f64,
}

fn rows(m: &Matrix6<f64>) -> [[f64; 6]; 6] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

impl HullOutput {
    /// `quadrature` names the rule of the waterplane moments in the title.
    pub fn new(
        mesh: &str,
        quadrature: &str,
        rho: f64,
        state: &HullState,
        with_areas: bool,
    ) -> HullOutput {
        let h = &state.hydrostatics;
        let wp = &h.waterplane;
        let p = state.position;
        let (bm_t, bm_l) = (
            wp.transverse_inertia / h.volume,
            wp.longitudinal_inertia / h.volume,
        );
        let eq = state.equilibrium.as_ref();
        let r = state.restoring.as_ref();
        HullOutput {
            mesh: mesh.to_string(),
            position: Attitude {
                z_m: p.z,
                phi_deg: p.phi.to_degrees(),
                theta_deg: p.theta.to_degrees(),
            },
            hydrostatics: Hydrostatics {
                volume_m3: h.volume,
                volume_x_m3: h.volumes[0],
                volume_y_m3: h.volumes[1],
                volume_z_m3: h.volumes[2],
                volume_spread: h.volume_spread(),
                displacement_t: rho * h.volume / 1000.0,
                x_b_m: h.centre_of_buoyancy.x,
                y_b_m: h.centre_of_buoyancy.y,
                z_b_m: h.centre_of_buoyancy.z,
                wetted_area_m2: h.wetted_area,
                a_wp_m2: wp.area,
                lcf_m: wp.lcf,
                tcf_m: wp.tcf,
                i_t_m4: wp.transverse_inertia,
                i_l_m4: wp.longitudinal_inertia,
                i_xy_m4: wp.product_inertia,
                bm_t_m: bm_t,
                bm_l_m: bm_l,
                draft_m: h.draft,
                heights: state.keel_depth.map(|k| {
                    let kb = k - h.centre_of_buoyancy.z;
                    Heights {
                        kb_m: kb,
                        km_t_m: kb + bm_t,
                        km_l_m: kb + bm_l,
                    }
                }),
            },
            equilibrium_iterations: eq.map(|e| e.iterations),
            roll_stable: eq.map(|e| e.roll_stable),
            loll: eq.map(|e| e.loll),
            area_table: with_areas.then(|| {
                state
                    .areas
                    .iter()
                    .map(|&(zeta_m, a_wp_m2)| AreaRow { zeta_m, a_wp_m2 })
                    .collect()
            }),
            c_wamit_si: r.map(|r| rows(&r.wamit)),
            g_si: r.map(|r| rows(&r.fossen)),
            gm_t_m: r.map(|r| r.gm_t),
            gm_l_m: r.map(|r| r.gm_l),
            title: format!(
                "{mesh} — hydrostatics at z = {} m, phi = {} deg{}, theta = {} deg ({quadrature} quadrature)",
                number_text(p.z),
                number_text(p.phi.to_degrees()),
                if eq.is_some_and(|e| e.loll) {
                    " (angle of loll)"
                } else {
                    ""
                },
                number_text(p.theta.to_degrees()),
            ),
        }
    }
}

fn matrix_table(title: &str, m: &[[f64; 6]; 6]) -> Table {
    let mut t = Table::new(title, &["row", "1", "2", "3", "4", "5", "6"]);
    for (i, row) in m.iter().enumerate() {
        let mut cells: Vec<Cell> = vec![Cell::Integer(i as i64 + 1)];
        cells.extend(row.iter().map(|&v| Cell::from(v)));
        t.push(cells);
    }
    t
}

impl CommandOutput for HullOutput {
    /// The hydrostatics, the area table, and for a body the two restoring
    /// matrices and its metacentric heights.
    fn tables(&self) -> Vec<Table> {
        let mut tables = vec![quantity_table(self.title.clone(), &self.hydrostatics)];
        if let Some(areas) = &self.area_table {
            let mut t = Table::of_rows("waterplane area against further sinkage", areas);
            if t.columns.is_empty() {
                t.columns = vec!["zeta_m".into(), "A_wp_m2".into()];
            }
            tables.push(t);
        }
        if let (Some(c), Some(g), Some(gm_t), Some(gm_l)) =
            (&self.c_wamit_si, &self.g_si, self.gm_t_m, self.gm_l_m)
        {
            tables.push(matrix_table(
                "WAMIT-convention restoring matrix at CO, WAMIT axes (z up, y to port), SI",
                c,
            ));
            tables.push(matrix_table(
                "Fossen's G at CO, BODY axes (reference §3), SI",
                g,
            ));
            let mut stability = Table::new(
                "metacentric heights for the given mass and CG",
                &["quantity", "value", "unit"],
            );
            stability.push(vec!["GM_T".into(), gm_t.into(), "m".into()]);
            stability.push(vec!["GM_L".into(), gm_l.into(), "m".into()]);
            tables.push(stability);
        }
        tables
    }
}

/// What `hydro hull --drafts` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct HullTableOutput {
    pub mesh: String,
    pub rho_kg_m3: f64,
    /// The baseline the draughts are measured from, BODY z.
    pub baseline_z_m: f64,
    pub rows: Vec<TableRow>,
    #[serde(skip)]
    title: String,
}

/// One draught of the table.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct TableRow {
    pub draft_m: f64,
    pub volume_m3: f64,
    pub displacement_t: f64,
    #[serde(rename = "KB_m")]
    pub kb_m: f64,
    #[serde(rename = "LCB_m")]
    pub lcb_m: f64,
    #[serde(rename = "A_wp_m2")]
    pub a_wp_m2: f64,
    #[serde(rename = "LCF_m")]
    pub lcf_m: f64,
    #[serde(rename = "TPC_t_cm")]
    pub tpc_t_cm: f64,
    #[serde(rename = "MCT_1cm_t_m")]
    pub mct_1cm_t_m: f64,
    #[serde(rename = "BM_T_m")]
    pub bm_t_m: f64,
    #[serde(rename = "BM_L_m")]
    pub bm_l_m: f64,
    #[serde(rename = "KM_T_m")]
    pub km_t_m: f64,
    #[serde(rename = "KM_L_m")]
    pub km_l_m: f64,
    #[serde(rename = "C_b")]
    pub c_b: f64,
    #[serde(rename = "C_wp")]
    pub c_wp: f64,
}

impl HullTableOutput {
    pub fn new(
        mesh: &str,
        rho: f64,
        (baseline_z, baseline_given): (f64, bool),
        rows: &[HydrostaticRow],
    ) -> HullTableOutput {
        HullTableOutput {
            mesh: mesh.to_string(),
            rho_kg_m3: rho,
            baseline_z_m: baseline_z,
            rows: rows
                .iter()
                .map(|r| TableRow {
                    draft_m: r.draft,
                    volume_m3: r.volume,
                    displacement_t: r.displacement_t,
                    kb_m: r.kb,
                    lcb_m: r.lcb,
                    a_wp_m2: r.waterplane_area,
                    lcf_m: r.lcf,
                    tpc_t_cm: r.tpc,
                    mct_1cm_t_m: r.mct_1cm,
                    bm_t_m: r.bm_t,
                    bm_l_m: r.bm_l,
                    km_t_m: r.km_t,
                    km_l_m: r.km_l,
                    c_b: r.block_coefficient,
                    c_wp: r.waterplane_coefficient,
                })
                .collect(),
            title: format!(
                "{mesh} — hydrostatic table (draughts from the {} at z = {baseline_z:.4} m, ρ = {rho} kg/m³)",
                if baseline_given {
                    "moulded baseline"
                } else {
                    "mesh's lowest point"
                },
            ),
        }
    }

    /// The curves of form: each quantity against draught.
    pub fn figure(&self) -> CurvesOfForm {
        let table = &self.tables()[0];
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
        CurvesOfForm {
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
        }
    }
}

impl CommandOutput for HullTableOutput {
    fn tables(&self) -> Vec<Table> {
        vec![Table::of_rows(self.title.clone(), &self.rows)]
    }
}

/// A hull's notices in words, the mesh named where it was.
pub fn hull_notice(mesh: &str, notice: &HullNotice) -> Notice {
    match notice {
        HullNotice::Loll { phi, symmetric } => Notice::Warning(format!(
            "{mesh}: unstable upright (GM_T < 0); it floats at an angle of loll, φ = {:.4}°{}",
            phi.to_degrees(),
            if *symmetric {
                " (or as far to the other side: no heeling moment picks one)"
            } else {
                ""
            }
        )),
        HullNotice::RollUnstable => Notice::Warning(format!(
            "{mesh}: this equilibrium is unstable in roll and no angle of loll was found"
        )),
        HullNotice::Imbalance(f) => Notice::Warning(format!(
            "rho * volume differs from --mass by {:.3} %: the body is not floating freely at this position (try --equilibrium)",
            100.0 * f
        )),
    }
}

/// What a mesh's check says: an error when its normals are inconsistent
/// (the volume would be meaningless), else notes and warnings on open edges
/// and panels without area.
pub fn mesh_check(mesh: &str, report: &MeshReport) -> Result<Vec<Notice>, String> {
    if report.inconsistent_edges > 0 {
        let at = report.first_inconsistent_at.unwrap_or_default();
        return Err(format!(
            "{mesh}: the panel normals are inconsistent across {} edges (for one, near x = {:.3}, y = {:.3}, z = {:.3} m, BODY axes): the volume would be meaningless",
            report.inconsistent_edges, at.x, at.y, at.z
        ));
    }
    let mut notices = vec![];
    let top_edges = report.open_edges - report.open_edges_below_top;
    if top_edges > 0 {
        notices.push(Notice::Note(format!(
            "{mesh}: the mesh is open at its top ({top_edges} edges at z = {:.4} m): it describes the wetted hull only, and positions that would put that edge under water are refused",
            report.open_edge_top.unwrap_or(0.0) + 0.0
        )));
    }
    if report.open_edges_below_top > 0 {
        let at = report.first_open_below_top_at.unwrap_or_default();
        notices.push(Notice::Warning(format!(
            "{mesh}: {} open edges below the top (one near x = {:.3}, y = {:.3}, z = {:.3} m, BODY axes): gaps or T-junctions between panels of different sizes",
            report.open_edges_below_top, at.x, at.y, at.z
        )));
    }
    if !report.degenerate_faces.is_empty() {
        notices.push(Notice::Warning(format!(
            "{mesh}: {} panels have no area (the first is panel {}); they are ignored",
            report.degenerate_faces.len(),
            report.degenerate_faces[0] + 1
        )));
    }
    Ok(notices)
}
