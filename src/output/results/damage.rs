//! `hydro damage`'s result: each damage case of a loading condition by the
//! lost-buoyancy method: its equilibrium, the residual righting lever, the
//! openings' margins, the damaged GZ curve, and the criteria of MARPOL
//! Annex I Reg. 28(6) and SOLAS II-1 Reg. 7-2 (docs/damage.md).

use super::stability::{CriterionRow, criteria_table};
use crate::output::Table;
use crate::output::results::CommandOutput;
use crate::physics::loading::damage::{DamageAnalysis, DamageRules, ShipType};
use crate::physics::loading::large_angle::LostBuoyancy;
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro damage` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct DamageOutput {
    pub vessel: String,
    /// `cargo` or `passenger` (SOLAS 7-2's θ_min, θ_max).
    pub ship: String,
    /// The regulations judged: both by default, or a criteria file's.
    pub criteria_set: String,
    pub cases: Vec<CaseReport>,
    /// No criterion of any case failed.
    pub passed: bool,
}

/// One damage case.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct CaseReport {
    pub case: String,
    pub compartments: Vec<CompartmentRow>,
    /// `null` when she finds no equilibrium within 60°: she capsizes.
    pub equilibrium: Option<EquilibriumSummary>,
    /// Whether the deck edge is under the final waterline (`null`: no deck
    /// found on the hull, or capsized).
    pub deck_edge_immersed: Option<bool>,
    pub openings: Vec<MarginRow>,
    /// The damaged curve to the side she heels (heels signed: + starboard).
    pub gz_curve: Vec<DamagedGzRow>,
    pub criteria: Vec<CriterionRow>,
    pub passed: bool,
}

/// A flooded compartment.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct CompartmentRow {
    pub compartment: String,
    pub permeability: f64,
}

/// The damaged equilibrium and the residual lever beyond it.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct EquilibriumSummary {
    pub heel_deg: f64,
    pub trim_deg: f64,
    /// The draughts as her marks read them (along the ship's vertical).
    pub draught_aft_m: f64,
    pub draught_mean_m: f64,
    pub draught_fore_m: f64,
    pub trim_by_stern_m: f64,
    /// The mean draught's increase from the intact condition's, upright
    /// (> 0: deeper).
    pub sinkage_m: f64,
    #[serde(rename = "GM_m")]
    pub gm_m: f64,
    pub residual_range_deg: f64,
    #[serde(rename = "residual_GZ_max_m")]
    pub residual_gz_max_m: f64,
    #[serde(rename = "angle_of_residual_GZ_max_deg")]
    pub angle_of_residual_gz_max_deg: f64,
    #[serde(rename = "residual_GZ_max_20_m")]
    pub residual_gz_max_20_m: f64,
    pub residual_area_20_m_rad: f64,
    /// SOLAS II-1 Reg. 7-2.
    #[serde(rename = "K")]
    pub k: f64,
    pub s_final: f64,
}

/// An opening against the final waterline.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct MarginRow {
    pub opening: String,
    /// Above the final waterline (negative: under it; `null`: capsized).
    pub height_above_water_m: Option<f64>,
    /// The heel (magnitude) at which it is immersed, within the curve.
    pub immersed_at_deg: Option<f64>,
}

/// One heel of the damaged curve.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct DamagedGzRow {
    pub heel_deg: f64,
    /// The lever against a heel to starboard, the liquids as the condition
    /// takes them.
    #[serde(rename = "GZ_m")]
    pub gz_m: f64,
    /// The mean draught at the marks less the intact one (> 0: deeper).
    pub sinkage_m: f64,
    pub trim_deg: f64,
}

/// One row of the CSV: a case's equilibrium, residual and verdict.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct CaseRow {
    case: String,
    heel_deg: Option<f64>,
    trim_deg: Option<f64>,
    draught_mean_m: Option<f64>,
    #[serde(rename = "GM_m")]
    gm_m: Option<f64>,
    residual_range_deg: Option<f64>,
    #[serde(rename = "residual_GZ_max_m")]
    residual_gz_max_m: Option<f64>,
    residual_area_20_m_rad: Option<f64>,
    s_final: f64,
    passed: bool,
}

impl DamageOutput {
    /// The report of each case (its name, its flooded compartments, its
    /// analysis).
    pub fn new(
        vessel: &str,
        ship: ShipType,
        rules: DamageRules,
        cases: &[(&str, &[LostBuoyancy], &DamageAnalysis)],
    ) -> DamageOutput {
        let deg = f64::to_degrees;
        let cases: Vec<CaseReport> = cases
            .iter()
            .map(|(name, flooded, a)| CaseReport {
                case: name.to_string(),
                compartments: flooded
                    .iter()
                    .map(|c| CompartmentRow {
                        compartment: c.name.clone(),
                        permeability: c.permeability,
                    })
                    .collect(),
                equilibrium: match (&a.equilibrium, &a.draughts, a.gm, &a.residual, a.sinkage) {
                    (Some(e), Some(d), Some(gm), Some(r), Some(sinkage)) => {
                        Some(EquilibriumSummary {
                            sinkage_m: sinkage,
                            heel_deg: deg(e.heel),
                            trim_deg: deg(e.solution.position.theta),
                            draught_aft_m: d.aft,
                            draught_mean_m: d.mean,
                            draught_fore_m: d.fore,
                            trim_by_stern_m: d.trim,
                            gm_m: gm,
                            residual_range_deg: deg(r.range),
                            residual_gz_max_m: r.gz_max,
                            angle_of_residual_gz_max_deg: deg(r.angle_of_gz_max),
                            residual_gz_max_20_m: r.gz_max_20,
                            residual_area_20_m_rad: r.area_20,
                            k: a.k,
                            s_final: a.survival,
                        })
                    }
                    _ => None,
                },
                deck_edge_immersed: a.deck_edge_immersed,
                openings: a
                    .openings
                    .iter()
                    .map(|o| MarginRow {
                        opening: o.name.clone(),
                        height_above_water_m: o.height.is_finite().then_some(o.height),
                        immersed_at_deg: o.immersed_at.map(deg),
                    })
                    .collect(),
                gz_curve: a
                    .points
                    .iter()
                    .zip(&a.sinkages)
                    .map(|(p, &sinkage)| DamagedGzRow {
                        heel_deg: deg(p.heel),
                        gz_m: p.gz_corrected,
                        sinkage_m: sinkage,
                        trim_deg: deg(p.solution.position.theta),
                    })
                    .collect(),
                criteria: a.results.iter().map(CriterionRow::of).collect(),
                passed: a.passed(),
            })
            .collect();
        DamageOutput {
            vessel: vessel.to_string(),
            ship: match ship {
                ShipType::Cargo => "cargo",
                ShipType::Passenger => "passenger",
            }
            .into(),
            criteria_set: rules.title().into(),
            passed: cases.iter().all(|c| c.passed),
            cases,
        }
    }

    fn summary_table(&self) -> Table {
        let rows: Vec<CaseRow> = self
            .cases
            .iter()
            .map(|c| {
                let e = c.equilibrium.as_ref();
                CaseRow {
                    case: c.case.clone(),
                    heel_deg: e.map(|e| e.heel_deg),
                    trim_deg: e.map(|e| e.trim_deg),
                    draught_mean_m: e.map(|e| e.draught_mean_m),
                    gm_m: e.map(|e| e.gm_m),
                    residual_range_deg: e.map(|e| e.residual_range_deg),
                    residual_gz_max_m: e.map(|e| e.residual_gz_max_m),
                    residual_area_20_m_rad: e.map(|e| e.residual_area_20_m_rad),
                    s_final: e.map_or(0.0, |e| e.s_final),
                    passed: c.passed,
                }
            })
            .collect();
        Table::of_rows(format!("{} — damage cases", self.vessel), &rows)
    }
}

impl DamageOutput {
    /// Each case's residual lever (the lever against a further heel to the
    /// side she lists to) against the heel to that side, one line a case.
    pub fn figure(&self) -> crate::output::plot::Figure {
        use crate::output::plot::{Chart, Figure, Line};
        let lines = self
            .cases
            .iter()
            .map(|c| {
                let side = c
                    .gz_curve
                    .last()
                    .map_or(1.0, |r| if r.heel_deg < 0.0 { -1.0 } else { 1.0 });
                Line {
                    label: c.case.clone(),
                    points: c
                        .gz_curve
                        .iter()
                        .map(|r| (r.heel_deg.abs(), side * r.gz_m))
                        .collect(),
                    style: None,
                }
            })
            .collect();
        Figure {
            title: format!("{}: damaged GZ by lost buoyancy", self.vessel),
            x_label: "heel to the side she lists to (°)".into(),
            charts: vec![Chart {
                y_label: "residual GZ (m)".into(),
                lines,
                ..Chart::default()
            }],
        }
    }
}

impl CommandOutput for DamageOutput {
    /// The cases side by side, then each case's equilibrium, openings,
    /// criteria and curve.
    fn tables(&self) -> Vec<Table> {
        let mut tables = vec![self.summary_table()];
        for c in &self.cases {
            let flooded: Vec<String> = c
                .compartments
                .iter()
                .map(|k| format!("{} (μ {})", k.compartment, k.permeability))
                .collect();
            let title = format!(
                "{} — case {}: {} flooded",
                self.vessel,
                c.case,
                flooded.join(", ")
            );
            match &c.equilibrium {
                Some(e) => tables.push(super::quantity_table(
                    format!("{title}, equilibrium by lost buoyancy"),
                    e,
                )),
                None => tables.push(Table::new(
                    format!("{title}: no equilibrium within 60° — she capsizes"),
                    &["quantity"],
                )),
            }
            if !c.openings.is_empty() {
                tables.push(Table::of_rows(
                    format!("case {}: openings against the final waterline", c.case),
                    &c.openings,
                ));
            }
            tables.push(criteria_table(
                &format!("case {}: {}", c.case, self.criteria_set),
                &c.criteria,
            ));
            tables.push(Table::of_rows(
                format!("case {}: damaged GZ curve", c.case),
                &c.gz_curve,
            ));
        }
        tables
    }

    /// One row a case.
    fn csv(&self) -> Option<Table> {
        Some(self.summary_table())
    }
}
