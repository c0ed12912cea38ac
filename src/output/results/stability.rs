//! `hydro stability`'s result: a loading condition on its hull mesh, where
//! it floats, its GZ curve at free trim, the openings and the IMO 2008 IS
//! Code criteria (reference §7, `is-code.md`).
//!
//! A box barge's condition as `hydro stability` prints it: GM = KB + BM_T − KG
//! in the summary, and KN = GZ + KG sin φ in every row of the curve:
//!
//! ```
//! use hydro::output::results::stability::{StabilityCase, StabilityOutput};
//! use hydro::physics::loading::large_angle::{FreeSurface, LoadItem, StabilityRequest, analyse};
//! use hydro::physics::mesh::{Mesh, hull_datum};
//! use hydro::physics::Vector3;
//!
//! let (l, b, t, kg, rho) = (60.0, 12.0, 3.0, 4.0, 1025.0);
//! let mesh = Mesh::cuboid(Vector3::new(-l / 2.0, -b / 2.0, -4.0), Vector3::new(l / 2.0, b / 2.0, t));
//! let items = [LoadItem {
//!     name: "lightship".into(),
//!     mass: rho * l * b * t,
//!     centre: Vector3::new(0.0, 0.0, t - kg),
//!     free_surface_moments: [0.0; 2],
//! }];
//! let heels: Vec<f64> = (0..=40).map(|d| (d as f64).to_radians()).collect();
//! let datum = hull_datum(&mesh, None, None).unwrap();
//! let request = StabilityRequest { mesh: &mesh, rho, g: 9.81, datum, items: &items, liquids: &[], free_surface: FreeSurface::Shift, openings: &[], wind: None, heels: &heels, criteria: &hydro::physics::loading::large_angle::is_code_2008() };
//! let a = analyse(&request).unwrap();
//! let case = StabilityCase { name: "barge", criteria: "IS Code", mesh: "box", baseline_z: datum.baseline_z, items: &items, openings: &[] };
//! let json = serde_json::to_value(StabilityOutput::new(&case, &a)).unwrap();
//! let gm = t / 2.0 + b * b / (12.0 * t) - kg;
//! assert!((json["summary"]["GM_corrected_m"].as_f64().unwrap() - gm).abs() < 1e-9);
//! for row in json["gz_curve"].as_array().unwrap() {
//!     let phi = row["heel_deg"].as_f64().unwrap().to_radians();
//!     let kn = row["GZ_m"].as_f64().unwrap() + kg * phi.sin();
//!     assert!((row["KN_m"].as_f64().unwrap() - kn).abs() < 1e-12);
//! }
//! ```

use crate::output::Table;
use crate::output::gz_plot::GzFigure;
use crate::output::results::CommandOutput;
use crate::physics::Vector3;
use crate::physics::loading::large_angle::criteria::{Bound, RuleResult, Weather};
use crate::physics::loading::large_angle::{FreeSurface, GzPoint, LoadItem, StabilityAnalysis, kn};
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro stability` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct StabilityOutput {
    pub vessel: String,
    /// The hull mesh file.
    pub mesh: String,
    /// How the curve takes the free surfaces: `shift` (the slack liquids of
    /// known shape re-levelled at every heel and trim) or `code` (every slack
    /// tank by GZ − FSM sin φ / Δ).
    pub free_surface: String,
    /// The liquids re-levelled in the curve (none with `code`).
    pub shifted_liquids: Vec<String>,
    /// The items, then their total.
    pub condition: Vec<ItemRow>,
    pub summary: StabilitySummary,
    pub gz_curve: Vec<GzRow>,
    pub openings: Vec<OpeningRow>,
    /// The criteria's name: the IS Code's by default, or the `--criteria`
    /// file's.
    pub criteria_set: String,
    pub criteria: Vec<CriterionRow>,
    /// No criterion failed.
    pub passed: bool,
}

/// One item of the condition (or their total).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct ItemRow {
    pub item: String,
    pub mass_t: f64,
    pub x_m: f64,
    pub y_m: f64,
    pub z_m: f64,
    /// Above the baseline.
    #[serde(rename = "KG_m")]
    pub kg_m: f64,
    /// Transverse free-surface moment.
    #[serde(rename = "FSM_t_m")]
    pub fsm_t_m: f64,
}

/// The condition's particulars and the curve's landmarks; each key is the
/// quantity with its unit (`_m_rad`: m·rad), `null` where the curve does
/// not reach it.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct StabilitySummary {
    pub displacement_t: f64,
    #[serde(rename = "KG_m")]
    pub kg_m: f64,
    #[serde(rename = "LCG_m")]
    pub lcg_m: f64,
    #[serde(rename = "TCG_m")]
    pub tcg_m: f64,
    #[serde(rename = "FSC_m")]
    pub fsc_m: f64,
    #[serde(rename = "GM_solid_m")]
    pub gm_solid_m: f64,
    #[serde(rename = "GM_corrected_m")]
    pub gm_corrected_m: f64,
    pub draught_aft_m: f64,
    pub draught_mean_m: f64,
    pub draught_fore_m: f64,
    pub trim_by_stern_m: f64,
    pub heel_deg: f64,
    #[serde(rename = "GZ_max_m")]
    pub gz_max_m: Option<f64>,
    #[serde(rename = "angle_of_GZ_max_deg")]
    pub angle_of_gz_max_deg: Option<f64>,
    pub angle_of_vanishing_stability_deg: Option<f64>,
    pub deck_edge_immersion_deg: Option<f64>,
    pub downflooding_angle_deg: Option<f64>,
    pub area_0_30_m_rad: f64,
    pub area_0_40_or_flooding_m_rad: f64,
    pub area_30_40_or_flooding_m_rad: f64,
    /// The weather criterion's values, when it was assessed.
    #[serde(flatten)]
    pub weather: Option<WeatherSummary>,
}

/// The severe wind and rolling criterion (IS Code 2.3).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct WeatherSummary {
    pub lw1_m: f64,
    pub lw2_m: f64,
    pub roll_period_s: f64,
    pub theta0_deg: f64,
    pub theta1_deg: f64,
    pub theta2_deg: f64,
    pub area_a_m_rad: f64,
    pub area_b_m_rad: f64,
}

/// One heel of the curve.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct GzRow {
    pub heel_deg: f64,
    #[serde(rename = "GZ_m")]
    pub gz_m: f64,
    /// The lever judged: the liquids re-levelled (`shift`), or GZ − FSM sin φ / Δ (`code`).
    #[serde(rename = "GZ_corrected_m")]
    pub gz_corrected_m: f64,
    /// GZ − FSM sin φ / Δ by every slack tank's upright moment, for comparison.
    #[serde(rename = "GZ_fsm_m")]
    pub gz_fsm_m: f64,
    /// GZ + KG sin φ.
    #[serde(rename = "KN_m")]
    pub kn_m: f64,
    pub sinkage_m: f64,
    pub trim_deg: f64,
}

/// An opening and the heel at which it is immersed (`null`: not within the
/// curve).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct OpeningRow {
    pub opening: String,
    pub x_m: f64,
    pub y_m: f64,
    pub z_m: f64,
    pub immersed_at_deg: Option<f64>,
}

/// One criterion: `required_<unit>` and `attained_<unit>` with the rule's
/// unit (m_rad, m, deg; `null` when not assessed); `pass` `null` when not
/// assessed.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct CriterionRow {
    pub rule: String,
    pub criterion: String,
    /// `>=` or `<=`.
    pub bound: String,
    #[serde(flatten)]
    pub values: CriterionValues,
    pub pass: Option<bool>,
    #[serde(skip)]
    unit: String,
}

/// The required and attained values in the rule's unit: one pair is
/// written, the others left out.
#[derive(Debug, Clone, Default, PartialEq, Serialize, JsonSchema)]
pub struct CriterionValues {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub required_m_rad: Option<Option<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub attained_m_rad: Option<Option<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub required_m: Option<Option<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub attained_m: Option<Option<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub required_deg: Option<Option<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub attained_deg: Option<Option<f64>>,
    /// A dimensionless criterion's (unit 1): its keys carry no unit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub required: Option<Option<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub attained: Option<Option<f64>>,
}

impl CriterionValues {
    /// `required` and `attained` in `unit`.
    fn of(unit: &str, required: Option<f64>, attained: Option<f64>) -> CriterionValues {
        let (r, a) = (Some(required), Some(attained));
        match unit {
            "m_rad" => CriterionValues {
                required_m_rad: r,
                attained_m_rad: a,
                ..Default::default()
            },
            "m" => CriterionValues {
                required_m: r,
                attained_m: a,
                ..Default::default()
            },
            "1" => CriterionValues {
                required: r,
                attained: a,
                ..Default::default()
            },
            _ => CriterionValues {
                required_deg: r,
                attained_deg: a,
                ..Default::default()
            },
        }
    }

    /// The pair that is written.
    fn pair(&self) -> (Option<f64>, Option<f64>) {
        [
            (self.required_m_rad, self.attained_m_rad),
            (self.required_m, self.attained_m),
            (self.required_deg, self.attained_deg),
            (self.required, self.attained),
        ]
        .into_iter()
        .find_map(|(r, a)| Some((r?, a?)))
        .unwrap_or((None, None))
    }
}

/// What the report says of the condition besides the analysis.
pub struct StabilityCase<'a> {
    pub name: &'a str,
    /// The criteria's name: the IS Code's, or a criteria file's.
    pub criteria: &'a str,
    pub mesh: &'a str,
    pub baseline_z: f64,
    pub items: &'a [LoadItem],
    pub openings: &'a [(String, Vector3<f64>)],
}

fn heel(p: &Option<GzPoint>) -> Option<f64> {
    p.as_ref().map(|p| p.heel.to_degrees())
}

impl WeatherSummary {
    fn of(w: &Weather) -> WeatherSummary {
        let deg = f64::to_degrees;
        WeatherSummary {
            lw1_m: w.lw1,
            lw2_m: w.lw2,
            roll_period_s: w.roll_period,
            theta0_deg: deg(w.theta0),
            theta1_deg: deg(w.theta1),
            theta2_deg: deg(w.theta2),
            area_a_m_rad: w.area_a,
            area_b_m_rad: w.area_b,
        }
    }
}

impl CriterionRow {
    /// A rule's result as a row.
    pub fn of(r: &RuleResult) -> CriterionRow {
        debug_assert!(["m_rad", "m", "deg", "1"].contains(&r.unit), "{}", r.unit);
        CriterionRow {
            rule: r.id.clone(),
            criterion: r.text.clone(),
            bound: match r.bound {
                Bound::AtLeast => ">=",
                Bound::AtMost => "<=",
            }
            .into(),
            values: CriterionValues::of(r.unit, r.required, r.attained),
            pass: r.pass,
            unit: r.unit.into(),
        }
    }

    /// The row as a figure lists it.
    pub fn verdict(&self) -> crate::output::gz_plot::Verdict {
        let (required, attained) = self.values.pair();
        crate::output::gz_plot::Verdict {
            rule: self.rule.clone(),
            criterion: self.criterion.clone(),
            bound: self.bound.clone(),
            required,
            attained,
            unit: self.unit.clone(),
            pass: self.pass,
        }
    }
}

impl StabilityOutput {
    pub fn new(case: &StabilityCase, a: &StabilityAnalysis) -> StabilityOutput {
        let t = &a.totals;
        let item = |name: &str, mass: f64, c: &Vector3<f64>, fsm: f64| ItemRow {
            item: name.to_string(),
            mass_t: mass / 1000.0,
            x_m: c.x,
            y_m: c.y,
            z_m: c.z,
            kg_m: case.baseline_z - c.z,
            fsm_t_m: fsm / 1000.0,
        };
        let mut condition: Vec<ItemRow> = case
            .items
            .iter()
            .map(|it| item(&it.name, it.mass, &it.centre, it.free_surface_moments[0]))
            .collect();
        condition.push(item(
            "total",
            t.mass,
            &t.centre_of_gravity,
            t.free_surface_moment,
        ));
        let deg = f64::to_degrees;
        let summary = StabilitySummary {
            displacement_t: t.mass / 1000.0,
            kg_m: a.kg,
            lcg_m: t.centre_of_gravity.x,
            tcg_m: t.centre_of_gravity.y,
            fsc_m: t.free_surface_correction(),
            gm_solid_m: a.gm_solid,
            gm_corrected_m: a.gm_corrected,
            draught_aft_m: a.draughts.aft,
            draught_mean_m: a.draughts.mean,
            draught_fore_m: a.draughts.fore,
            trim_by_stern_m: a.draughts.trim,
            heel_deg: deg(a.floating.position.phi),
            gz_max_m: a.maximum.as_ref().map(|p| p.gz_corrected),
            angle_of_gz_max_deg: heel(&a.maximum),
            angle_of_vanishing_stability_deg: heel(&a.vanishing),
            deck_edge_immersion_deg: heel(&a.deck_edge),
            downflooding_angle_deg: a.flooding_angle.map(deg),
            area_0_30_m_rad: a.assessment.area_0_30,
            area_0_40_or_flooding_m_rad: a.assessment.area_0_40,
            area_30_40_or_flooding_m_rad: a.assessment.area_30_40,
            weather: match &a.weather {
                Some(Ok(w)) => Some(WeatherSummary::of(w)),
                _ => None,
            },
        };
        let gz_curve = a
            .points
            .iter()
            .map(|p| GzRow {
                heel_deg: deg(p.heel),
                gz_m: p.gz,
                gz_corrected_m: p.gz_corrected,
                gz_fsm_m: p.gz_fsm,
                kn_m: kn(p.gz, a.kg, p.heel),
                sinkage_m: p.solution.position.z,
                trim_deg: deg(p.solution.position.theta),
            })
            .collect();
        let openings = case
            .openings
            .iter()
            .zip(&a.openings)
            .map(|((name, point), im)| OpeningRow {
                opening: name.clone(),
                x_m: point.x,
                y_m: point.y,
                z_m: point.z,
                immersed_at_deg: heel(&im.point),
            })
            .collect();
        let criteria = a.results.iter().map(CriterionRow::of).collect();
        StabilityOutput {
            vessel: case.name.to_string(),
            mesh: case.mesh.to_string(),
            free_surface: free_surface_name(a.free_surface).into(),
            shifted_liquids: a.shifted.clone(),
            condition,
            summary,
            gz_curve,
            openings,
            criteria_set: case.criteria.to_string(),
            criteria,
            passed: a.passed(),
        }
    }
}

fn free_surface_name(f: FreeSurface) -> &'static str {
    match f {
        FreeSurface::Shift => "shift",
        FreeSurface::Code => "code",
    }
}

/// The angles a GZ plot marks: 30° and 40° (the Code's areas end there),
/// the deck edge's immersion and flooding.
fn landmarks(a: &StabilityAnalysis) -> Vec<crate::output::gz_plot::Mark> {
    use crate::output::gz_plot::{Mark, MarkKind};
    let deg = f64::to_degrees;
    let mut marks = vec![
        Mark {
            at_deg: 30.0,
            label: "30°".into(),
            kind: MarkKind::Reference,
        },
        Mark {
            at_deg: 40.0,
            label: "40°".into(),
            kind: MarkKind::Reference,
        },
    ];
    if let Some(d) = heel(&a.deck_edge) {
        marks.push(Mark {
            at_deg: d,
            label: format!("deck edge {d:.1}°"),
            kind: MarkKind::DeckEdge,
        });
    }
    if let Some(f) = a.flooding_angle.map(deg) {
        marks.push(Mark {
            at_deg: f,
            label: format!("flooding {f:.1}°"),
            kind: MarkKind::Flooding,
        });
    }
    marks
}

/// The figure `--plot` draws: the corrected GZ curve (beside the Code's
/// when liquids are re-levelled), the GM slope, the area to 40° or
/// flooding, the 30° and 40° marks, the deck-edge and flooding angles,
/// every heeling lever a criterion uses with the heel it gives, each
/// criterion's verdict, and the weather criterion when judged.
pub fn stability_figure(name: &str, criteria: &str, a: &StabilityAnalysis) -> GzFigure {
    use crate::output::gz_plot::{GzLine, GzPanel, LineKind, Mark, MarkKind, Shade};
    let deg = f64::to_degrees;
    let shifted = !a.shifted.is_empty();
    let points: Vec<(f64, f64)> = a
        .points
        .iter()
        .map(|p| (deg(p.heel), p.gz_corrected))
        .collect();
    let x_max = points.last().map_or(90.0, |p| p.0).max(0.0);
    let mut lines = vec![GzLine {
        label: if shifted {
            "GZ, liquids re-levelled".into()
        } else {
            "GZ − FSM sin φ/Δ".into()
        },
        points,
        kind: LineKind::Righting,
    }];
    if shifted {
        lines.push(GzLine {
            label: "GZ − FSM sin φ/Δ (Code)".into(),
            points: a.points.iter().map(|p| (deg(p.heel), p.gz_fsm)).collect(),
            kind: LineKind::Compared,
        });
    }
    let mut marks = landmarks(a);
    // Each heeling lever a rule judged, and the heel it gives her.
    let levers = a.results.iter().filter_map(|r| Some((r, r.lever?)));
    for (k, (r, lever)) in levers.enumerate() {
        let samples = (0..=180).map(|i| x_max * i as f64 / 180.0);
        lines.push(GzLine {
            label: format!(
                "{} lever {:.3} m{}",
                r.id,
                lever.upright,
                if lever.cosine { " · cos φ" } else { "" }
            ),
            points: samples.map(|d| (d, lever.at(d.to_radians()))).collect(),
            kind: LineKind::Heeling(k),
        });
        match r.attained {
            Some(heel) => marks.push(Mark {
                at_deg: heel,
                label: format!("{} heel {heel:.1}°", r.id),
                kind: MarkKind::Judged(Some(k)),
            }),
            None => marks.push(Mark {
                at_deg: x_max,
                label: format!("{}: no equilibrium", r.id),
                kind: MarkKind::Judged(Some(k)),
            }),
        }
    }
    let limit = a.flooding_angle.map_or(40.0, deg).min(40.0).min(x_max);
    let rows: Vec<CriterionRow> = a.results.iter().map(CriterionRow::of).collect();
    let failed = rows.iter().any(|r| r.pass == Some(false));
    GzFigure {
        title: format!("{name}: GZ at free trim"),
        panels: vec![GzPanel {
            caption: format!(
                "righting lever at free trim — {}",
                if failed { "FAIL" } else { "pass" }
            ),
            lines,
            gm: Some(a.gm_corrected),
            shaded: Some(Shade {
                from_deg: 0.0,
                to_deg: limit,
                label: format!("area 0–{limit:.1}°"),
            }),
            marks,
            maximum: a.maximum.as_ref().map(|p| (deg(p.heel), p.gz_corrected)),
            criteria: criteria.to_string(),
            verdicts: rows.iter().map(CriterionRow::verdict).collect(),
            note: None,
        }],
        weather: match &a.weather {
            Some(Ok(w)) => Some((w.clone(), a.curve.clone())),
            _ => None,
        },
    }
}

impl CommandOutput for StabilityOutput {
    /// The condition, the summary, the curve, the openings and the criteria.
    fn tables(&self) -> Vec<Table> {
        let summary = super::quantity_table(
            format!(
                "{} — stability at free trim (GZ corrected: {})",
                self.vessel,
                if self.shifted_liquids.is_empty() {
                    "GZ − FSM sin φ / Δ".to_string()
                } else {
                    format!("{} re-levelled", self.shifted_liquids.join(", "))
                }
            ),
            &self.summary,
        );
        let criteria = criteria_table(&self.criteria_set, &self.criteria);
        vec![
            Table::of_rows(
                format!("{} — loading condition", self.vessel),
                &self.condition,
            ),
            summary,
            self.curve_table(),
            Table::of_rows("openings (downflooding)", &self.openings),
            criteria,
        ]
    }

    /// The GZ curve.
    fn csv(&self) -> Option<Table> {
        Some(self.curve_table())
    }
}

/// Criteria as a table: rule, criterion, bound, required, attained, unit and
/// pass, FAIL or not assessed.
pub fn criteria_table(title: &str, rows: &[CriterionRow]) -> Table {
    let mut criteria = Table::new(
        title,
        &[
            "rule",
            "criterion",
            "bound",
            "required",
            "attained",
            "unit",
            "result",
        ],
    );
    for r in rows {
        let (required, attained) = r.values.pair();
        criteria.push(vec![
            r.rule.as_str().into(),
            r.criterion.as_str().into(),
            r.bound.as_str().into(),
            required.into(),
            attained.into(),
            r.unit.as_str().into(),
            match r.pass {
                Some(true) => "pass",
                Some(false) => "FAIL",
                None => "not assessed",
            }
            .into(),
        ]);
    }
    criteria
}

impl StabilityOutput {
    fn curve_table(&self) -> Table {
        Table::of_rows(format!("{} — GZ curve", self.vessel), &self.gz_curve)
    }
}

#[cfg(test)]
mod tests {
    use super::CriterionValues;
    use crate::physics::loading::large_angle::is_code_2008;

    #[test]
    fn every_rules_unit_has_its_pair_of_keys() {
        for rule in is_code_2008() {
            let unit = rule.measure.unit();
            let v = CriterionValues::of(unit, Some(1.0), Some(2.0));
            assert_eq!(v.pair(), (Some(1.0), Some(2.0)), "{}", rule.id);
            let json = serde_json::to_value(&v).unwrap();
            assert_eq!(json[format!("required_{unit}")], 1.0, "{}", rule.id);
            assert_eq!(json.as_object().unwrap().len(), 2, "{}", rule.id);
        }
    }
}
