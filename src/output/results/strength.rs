//! `hydro strength`'s result: her floating position, the shear force and
//! bending moment at the read-out stations against their permissible values,
//! the largest values along her length, and the curves of weight, buoyancy,
//! shear and moment (`--plot`).

use crate::output::Table;

/// Outputs are in t, kN and kN·m (the conventions table): SI ÷ 1000.
const KILO: f64 = 1e3;
use crate::output::results::CommandOutput;
use crate::physics::loading::strength::{Limit, Reading, StrengthAnalysis};
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro strength` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct StrengthOutput {
    pub vessel: String,
    pub floating: FloatingSummary,
    /// Shear force positive where the part aft of the station is heavier
    /// than it is buoyant; bending moment positive hogging (IACS UR S11).
    pub stations: Vec<StationRow>,
    pub extremes: ExtremeSummary,
    /// From end to end, for the plot.
    pub curve: Vec<CurveRow>,
    /// The weight a metre of the loads spread along her (the lightship,
    /// items over their length, the tanks' liquid) and the buoyancy.
    pub distribution: Vec<DistributionRow>,
    /// The loads at a point, apart from the distribution.
    pub point_loads: Vec<PointLoadRow>,
    /// The permissible values as the file gives them (`[[strength.limit]]`).
    pub limits: Vec<LimitRow>,
    /// Whether the file gives permissible values.
    pub limits_given: bool,
    /// No station uses more than its permissible values (true when none
    /// are given).
    pub passed: bool,
}

/// Her floating position upright at free trim.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct FloatingSummary {
    pub displacement_t: f64,
    #[serde(rename = "LCG_m")]
    pub lcg_m: f64,
    pub draught_aft_m: f64,
    pub draught_mean_m: f64,
    pub draught_fore_m: f64,
    pub trim_by_stern_m: f64,
    pub trim_deg: f64,
    /// Q and M beyond her ends: the equilibrium's last digits.
    #[serde(rename = "closing_SF_kN")]
    pub closing_sf_kn: f64,
    #[serde(rename = "closing_BM_kN_m")]
    pub closing_bm_kn_m: f64,
}

/// A read-out station; a station on a point load is read twice, just aft of
/// it and just forward.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct StationRow {
    pub x_m: f64,
    #[serde(rename = "SF_kN")]
    pub sf_kn: f64,
    #[serde(rename = "BM_kN_m")]
    pub bm_kn_m: f64,
    /// The permissible |SF| there (`null`: none given there).
    #[serde(rename = "SF_limit_kN")]
    pub sf_limit_kn: Option<f64>,
    #[serde(rename = "SF_used_pct")]
    pub sf_used_pct: Option<f64>,
    /// The permissible hogging or sagging moment, by the moment's sign.
    #[serde(rename = "BM_limit_kN_m")]
    pub bm_limit_kn_m: Option<f64>,
    #[serde(rename = "BM_used_pct")]
    pub bm_used_pct: Option<f64>,
}

/// The largest values along her length and where they are.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct ExtremeSummary {
    #[serde(rename = "SF_max_kN")]
    pub sf_max_kn: f64,
    #[serde(rename = "x_SF_max_m")]
    pub x_sf_max_m: f64,
    /// `null` where she hogs nowhere.
    #[serde(rename = "BM_hogging_max_kN_m")]
    pub bm_hogging_max_kn_m: Option<f64>,
    #[serde(rename = "x_BM_hogging_max_m")]
    pub x_bm_hogging_max_m: Option<f64>,
    /// `null` where she sags nowhere.
    #[serde(rename = "BM_sagging_max_kN_m")]
    pub bm_sagging_max_kn_m: Option<f64>,
    #[serde(rename = "x_BM_sagging_max_m")]
    pub x_bm_sagging_max_m: Option<f64>,
}

/// A point of the shear and moment curves.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct CurveRow {
    pub x_m: f64,
    #[serde(rename = "SF_kN")]
    pub sf_kn: f64,
    #[serde(rename = "BM_kN_m")]
    pub bm_kn_m: f64,
}

/// A load at a point.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct PointLoadRow {
    pub load: String,
    pub x_m: f64,
    #[serde(rename = "weight_kN")]
    pub weight_kn: f64,
}

/// Permissible values at a station (magnitudes).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct LimitRow {
    pub x_m: f64,
    #[serde(rename = "SF_kN")]
    pub sf_kn: f64,
    #[serde(rename = "hogging_kN_m")]
    pub hogging_kn_m: f64,
    #[serde(rename = "sagging_kN_m")]
    pub sagging_kn_m: f64,
}

/// The weight and buoyancy a metre over one slab.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct DistributionRow {
    pub x_aft_m: f64,
    pub x_fore_m: f64,
    #[serde(rename = "weight_kN_per_m")]
    pub weight_kn_per_m: f64,
    #[serde(rename = "buoyancy_kN_per_m")]
    pub buoyancy_kn_per_m: f64,
}

impl StationRow {
    fn of(r: &Reading) -> StationRow {
        StationRow {
            x_m: r.x,
            sf_kn: r.shear / KILO,
            bm_kn_m: r.bending / KILO,
            sf_limit_kn: r.shear_limit.map(|v| v / KILO),
            sf_used_pct: r.shear_used,
            bm_limit_kn_m: r.bending_limit.map(|v| v / KILO),
            bm_used_pct: r.bending_used,
        }
    }
}

impl StrengthOutput {
    /// The report of one analysis; `limits_given` whether the file gave
    /// permissible values.
    pub fn new(vessel: &str, a: &StrengthAnalysis, limits: &[Limit]) -> StrengthOutput {
        let d = &a.draughts;
        StrengthOutput {
            vessel: vessel.to_string(),
            floating: FloatingSummary {
                displacement_t: a.mass / KILO,
                lcg_m: a.centre_of_gravity.x,
                draught_aft_m: d.aft,
                draught_mean_m: d.mean,
                draught_fore_m: d.fore,
                trim_by_stern_m: d.trim,
                trim_deg: a.position.theta.to_degrees(),
                closing_sf_kn: a.closing.0 / KILO,
                closing_bm_kn_m: a.closing.1 / KILO,
            },
            stations: a.readings.iter().map(StationRow::of).collect(),
            extremes: ExtremeSummary {
                sf_max_kn: a.shear_max.value / KILO,
                x_sf_max_m: a.shear_max.x,
                bm_hogging_max_kn_m: a.hogging_max.map(|e| e.value / KILO),
                x_bm_hogging_max_m: a.hogging_max.map(|e| e.x),
                bm_sagging_max_kn_m: a.sagging_max.map(|e| e.value / KILO),
                x_bm_sagging_max_m: a.sagging_max.map(|e| e.x),
            },
            curve: a
                .curve
                .iter()
                .map(|r| CurveRow {
                    x_m: r.x,
                    sf_kn: r.shear / KILO,
                    bm_kn_m: r.bending / KILO,
                })
                .collect(),
            distribution: a
                .distribution
                .iter()
                .map(|s| DistributionRow {
                    x_aft_m: s.x_aft,
                    x_fore_m: s.x_fore,
                    weight_kn_per_m: s.weight / KILO,
                    buoyancy_kn_per_m: s.buoyancy / KILO,
                })
                .collect(),
            point_loads: a
                .point_loads
                .iter()
                .map(|(name, x, w)| PointLoadRow {
                    load: name.clone(),
                    x_m: *x,
                    weight_kn: *w / KILO,
                })
                .collect(),
            limits: limits
                .iter()
                .map(|l| LimitRow {
                    x_m: l.x,
                    sf_kn: l.shear / KILO,
                    hogging_kn_m: l.hogging / KILO,
                    sagging_kn_m: l.sagging / KILO,
                })
                .collect(),
            limits_given: !limits.is_empty(),
            passed: a.passed(),
        }
    }

    /// Weight and buoyancy a metre (as steps over the slabs), shear force
    /// and bending moment, against x, one panel each, with the
    /// permissible values where given.
    pub fn figure(&self) -> crate::output::plot::Figure {
        use crate::output::plot::{Chart, Figure, Line};
        let steps = |f: &dyn Fn(&DistributionRow) -> f64| -> Vec<(f64, f64)> {
            self.distribution
                .iter()
                .flat_map(|s| [(s.x_aft_m, f(s)), (s.x_fore_m, f(s))])
                .collect()
        };
        let line = |label: &str, points: Vec<(f64, f64)>| Line {
            label: label.into(),
            points,
            style: None,
        };
        let curve = |f: &dyn Fn(&CurveRow) -> f64| -> Vec<(f64, f64)> {
            self.curve.iter().map(|r| (r.x_m, f(r))).collect()
        };
        // One permissible row holds along her whole length.
        let ends = (
            self.curve.first().map_or(0.0, |r| r.x_m),
            self.curve.last().map_or(0.0, |r| r.x_m),
        );
        let limit = |f: &dyn Fn(&LimitRow) -> f64| -> Vec<(f64, f64)> {
            match self.limits.as_slice() {
                [only] => vec![(ends.0, f(only)), (ends.1, f(only))],
                rows => rows.iter().map(|l| (l.x_m, f(l))).collect(),
            }
        };
        let mut shear = vec![line("SF", curve(&|r| r.sf_kn))];
        let mut bending = vec![line("BM", curve(&|r| r.bm_kn_m))];
        if self.limits_given {
            shear.push(line("permissible", limit(&|l| l.sf_kn)));
            shear.push(line("permissible (−)", limit(&|l| -l.sf_kn)));
            bending.push(line("permissible hogging", limit(&|l| l.hogging_kn_m)));
            bending.push(line("permissible sagging", limit(&|l| -l.sagging_kn_m)));
        }
        Figure {
            title: format!("{}: still-water longitudinal strength", self.vessel),
            x_label: "x (m, forward)".into(),
            charts: vec![
                Chart {
                    y_label: "load (kN/m)".into(),
                    lines: vec![
                        line("weight", steps(&|s| s.weight_kn_per_m)),
                        line("buoyancy", steps(&|s| s.buoyancy_kn_per_m)),
                    ],
                    events: self
                        .point_loads
                        .iter()
                        .map(|p| (p.x_m, format!("{} {:.0} kN", p.load, p.weight_kn)))
                        .collect(),
                    y_from_zero: true,
                    ..Chart::default()
                },
                Chart {
                    y_label: "shear force (kN)".into(),
                    lines: shear,
                    ..Chart::default()
                },
                Chart {
                    y_label: "bending moment (kN·m, + hogging)".into(),
                    lines: bending,
                    ..Chart::default()
                },
            ],
            columns: 1,
        }
    }
}

impl CommandOutput for StrengthOutput {
    /// The floating position, the stations, the extremes.
    fn tables(&self) -> Vec<Table> {
        vec![
            super::quantity_table(
                format!("{} — floating position for strength", self.vessel),
                &self.floating,
            ),
            Table::of_rows(
                format!(
                    "{} — still-water shear force and bending moment{}",
                    self.vessel,
                    if self.limits_given {
                        ", against the permissible values"
                    } else {
                        " (no permissible values given)"
                    }
                ),
                &self.stations,
            ),
            super::quantity_table(
                format!(
                    "{} — largest values along her length{}",
                    self.vessel,
                    match (self.limits_given, self.passed) {
                        (false, _) => "",
                        (true, true) => " — pass: within the permissible values",
                        (true, false) => " — FAIL: past the permissible values",
                    }
                ),
                &self.extremes,
            ),
        ]
    }

    /// The stations.
    fn csv(&self) -> Option<Table> {
        Some(Table::of_rows(
            format!("{} — stations", self.vessel),
            &self.stations,
        ))
    }
}
