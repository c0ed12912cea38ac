//! `hydro damage`'s result: each damage case of a loading condition by the
//! lost-buoyancy method: its equilibrium, the residual righting lever, the
//! openings' margins, the damaged GZ curve, and the criteria of MARPOL
//! Annex I Reg. 28(6) and SOLAS II-1 Reg. 7-2 (docs/damage.md).

use super::stability::{CriterionRow, criteria_table};
use crate::output::Table;
use crate::output::gz_plot::{
    GzFigure, GzLine, GzPanel, LineKind, Mark, MarkKind, Shade, lever_at,
};
use crate::output::results::CommandOutput;
use crate::physics::loading::damage::{DAMAGED_CURVE_DEG, DamageAnalysis, DamageRules, ShipType};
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
    /// One panel a case: the residual lever against the heel to the side
    /// she lists to, solid within the residual range and dashed beyond it,
    /// the equilibrium, the range's end and each opening's immersion
    /// marked, the area the criteria read within 20° of the range shaded,
    /// and each criterion with its verdict.
    pub fn figure(&self) -> GzFigure {
        GzFigure {
            title: format!(
                "{}: damaged GZ by lost buoyancy — {}",
                self.vessel,
                if self.passed { "pass" } else { "FAIL" }
            ),
            panels: self
                .cases
                .iter()
                .map(|c| c.panel(&self.criteria_set))
                .collect(),
            weather: None,
        }
    }
}

impl CaseReport {
    /// The case's panel of [`DamageOutput::figure`].
    /// Each opening's immersion, marked where it floods.
    fn immersion_marks(&self) -> Vec<Mark> {
        (self.openings.iter())
            .filter_map(|o| Some((o.opening.as_str(), o.immersed_at_deg?)))
            .map(|(name, at)| Mark {
                at_deg: at,
                label: format!("{name} immersed {at:.1}°"),
                kind: MarkKind::Flooding,
            })
            .collect()
    }

    fn panel(&self, criteria: &str) -> GzPanel {
        let side = self
            .gz_curve
            .last()
            .map_or(1.0, |r| if r.heel_deg < 0.0 { -1.0 } else { 1.0 });
        let curve: Vec<(f64, f64)> = self
            .gz_curve
            .iter()
            .map(|r| (r.heel_deg.abs(), side * r.gz_m))
            .collect();
        let curve_end = curve.last().map_or(0.0, |p| p.0);
        let immersions = self
            .openings
            .iter()
            .filter_map(|o| Some((o.opening.as_str(), o.immersed_at_deg?)));
        let mut marks = self.immersion_marks();
        let verdict = if self.passed { "pass" } else { "FAIL" };
        let mut panel = GzPanel {
            criteria: criteria.to_string(),
            verdicts: self.criteria.iter().map(CriterionRow::verdict).collect(),
            note: (curve_end < DAMAGED_CURVE_DEG as f64 - 1e-9).then(|| {
                format!(
                    "The curve ends at {curve_end:.0}°: she finds no free-trim \
                     position beyond it."
                )
            }),
            ..GzPanel::default()
        };
        let Some(e) = &self.equilibrium else {
            panel.caption = format!(
                "case {}: no equilibrium within {DAMAGED_CURVE_DEG}° — she capsizes: FAIL",
                self.case
            );
            panel.lines.push(GzLine {
                label: "residual GZ".into(),
                points: curve,
                kind: LineKind::Righting,
            });
            panel.marks = marks;
            return panel;
        };
        let (start, end) = (e.heel_deg.abs(), e.heel_deg.abs() + e.residual_range_deg);
        let [within, beyond] = split_at(&curve, end);
        // Why the range ends there: an opening's immersion, or GZ vanishing.
        let flooded = immersions
            .filter(|(_, at)| (at - end).abs() < 1e-6)
            .map(|(name, _)| name)
            .next();
        panel.caption = format!(
            "case {}: {} — residual range {:.1}°",
            self.case, verdict, e.residual_range_deg
        );
        // Nothing to draw within a range of 0°.
        if within.last().map(|p| p.0) > within.first().map(|p| p.0) {
            panel.lines.push(GzLine {
                label: "residual GZ within the range".into(),
                points: within,
                kind: LineKind::Righting,
            });
        }
        if beyond.len() > 1 {
            panel.lines.push(GzLine {
                label: match flooded {
                    Some(name) => format!("beyond: {name} floods"),
                    None => "beyond the range".into(),
                },
                points: beyond,
                kind: LineKind::Beyond,
            });
        }
        let window = e.residual_range_deg.min(20.0);
        if window > 0.0 {
            panel.shaded = Some(Shade {
                from_deg: start,
                to_deg: start + window,
                label: format!("area {:.4} m·rad in {window:.0}°", e.residual_area_20_m_rad),
            });
        }
        let judged = |at_deg: f64, label: String| Mark {
            at_deg,
            label,
            kind: MarkKind::Judged(None),
        };
        let mut judged_marks = vec![judged(start, format!("equilibrium {start:.1}°"))];
        if e.residual_range_deg > 0.0 {
            judged_marks.push(judged(end, format!("range ends {end:.1}°")));
        }
        judged_marks.append(&mut marks);
        panel.marks = judged_marks;
        if e.residual_gz_max_m > 0.0 {
            panel.maximum = Some((e.angle_of_residual_gz_max_deg.abs(), e.residual_gz_max_m));
        }
        panel
    }
}

/// A curve cut at heel `end`: the part up to it and the part beyond, both
/// holding the lever at `end` itself so that they meet.
fn split_at(curve: &[(f64, f64)], end: f64) -> [Vec<(f64, f64)>; 2] {
    let at_end = lever_at(curve, end).map(|y| (end, y));
    let within = (curve.iter().copied())
        .filter(|p| p.0 <= end + 1e-9)
        .chain(at_end)
        .collect();
    let beyond = (at_end.into_iter())
        .chain(curve.iter().copied().filter(|p| p.0 > end + 1e-9))
        .collect();
    [within, beyond]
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
