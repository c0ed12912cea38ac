//! `hydro operability`'s result: per heading, the share of a scatter
//! diagram's probability in which every limit holds, and the limit that
//! excludes the most.
//!
//! ```
//! use hydro::output::results::operability::OperabilityOutput;
//! use hydro::physics::waves::operability::{HeadingOperability, Limit, Operability, Quantity, Statistic};
//!
//! let study = Operability {
//!     headings: vec![HeadingOperability { heading: std::f64::consts::PI, operable_share: 0.8, excluded: vec![0.2] }],
//!     total: 1.0,
//!     mirrored: false,
//!     interpolated: vec![],
//!     notices: vec![],
//! };
//! let limits = [Limit { name: "roll".into(), quantity: Quantity::Dof(3), statistic: Statistic::Significant, value: 6f64.to_radians() }];
//! let json = serde_json::to_value(OperabilityOutput::new("ship", "scatter.csv", "JONSWAP", 10_800.0, &limits, &study)).unwrap();
//! assert_eq!(json["headings"][0]["heading_deg"], 180.0);
//! assert_eq!(json["headings"][0]["limiting"], "roll");
//! assert!((json["limits"][0]["value"].as_f64().unwrap() - 6.0).abs() < 1e-12);
//! assert_eq!(json["limits"][0]["unit"], "deg");
//! ```

use crate::output::polar_plot::PolarFigure;
use crate::output::results::CommandOutput;
use crate::output::{Table, number_text};
use crate::physics::waves::operability::{Limit, Operability, Quantity, Statistic};
use schemars::JsonSchema;
use serde::Serialize;

/// The spectrum family of a scatter diagram's cells in words.
pub fn describe_family(family: crate::physics::waves::operability::Family) -> String {
    use crate::physics::waves::operability::Family;
    match family {
        Family::Jonswap { gamma: Some(g) } => format!("JONSWAP, γ {g}"),
        Family::Jonswap { gamma: None } => "JONSWAP, γ by DNV".into(),
        Family::ModifiedPm => "modified PM".into(),
        Family::Torsethaugen => "Torsethaugen".into(),
    }
}
/// What `hydro operability` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct OperabilityOutput {
    pub vessel: String,
    /// The scatter diagram file.
    pub scatter: String,
    /// The spectrum family of its sea states.
    pub spectrum: String,
    /// The duration of a sea state for most probable maxima.
    pub duration_s: f64,
    /// The diagram's total (1 for probabilities, the count for counts).
    pub total_probability: f64,
    pub limits: Vec<LimitRow>,
    pub headings: Vec<HeadingRow>,
}

/// A limit as given, in the unit it was given in.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct LimitRow {
    pub quantity: String,
    /// rms, significant or mpm.
    pub statistic: String,
    pub value: f64,
    /// m, deg, m/s or m/s2.
    pub unit: String,
}

/// One heading's operability.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct HeadingRow {
    /// The direction the waves travel, from the bow towards starboard.
    pub heading_deg: f64,
    /// The share of the probability in which every limit holds (0 … 1).
    pub operable_share: f64,
    /// The limit that fails in the largest share; `null` when none fails.
    pub limiting: Option<String>,
    /// Per limit, in the order of `limits`, the share in which it fails.
    pub excluded_share: Vec<f64>,
}

/// A limit's unit and its value in it.
fn unit_of(limit: &Limit) -> (&'static str, f64) {
    match limit.quantity {
        Quantity::Dof(d) if d >= 3 => ("deg", limit.value.to_degrees()),
        Quantity::Dof(_) | Quantity::Point { order: 0, .. } => ("m", limit.value),
        Quantity::Point { order: 1, .. } => ("m/s", limit.value),
        Quantity::Point { .. } => ("m/s2", limit.value),
    }
}

impl OperabilityOutput {
    pub fn new(
        vessel: &str,
        scatter: &str,
        spectrum: &str,
        duration: f64,
        limits: &[Limit],
        study: &Operability,
    ) -> OperabilityOutput {
        OperabilityOutput {
            vessel: vessel.into(),
            scatter: scatter.into(),
            spectrum: spectrum.into(),
            duration_s: duration,
            total_probability: study.total,
            limits: limits
                .iter()
                .map(|l| {
                    let (unit, value) = unit_of(l);
                    // Degrees back from radians to the digits given (6, not
                    // 6.000000000000001).
                    let value = (value * 1e9).round() / 1e9;
                    LimitRow {
                        quantity: l.name.clone(),
                        statistic: match l.statistic {
                            Statistic::Rms => "rms",
                            Statistic::Significant => "significant",
                            Statistic::MostProbableMaximum => "mpm",
                        }
                        .into(),
                        value,
                        unit: unit.into(),
                    }
                })
                .collect(),
            headings: study
                .headings
                .iter()
                .map(|h| {
                    let worst = h
                        .excluded
                        .iter()
                        .enumerate()
                        .filter(|(_, s)| **s > 0.0)
                        .max_by(|a, b| a.1.total_cmp(b.1));
                    HeadingRow {
                        heading_deg: (h.heading.to_degrees() * 1e9).round() / 1e9,
                        operable_share: h.operable_share,
                        limiting: worst.map(|(k, _)| limits[k].name.clone()),
                        excluded_share: h.excluded.clone(),
                    }
                })
                .collect(),
        }
    }

    /// The operability polar, its limits named as the user wrote them
    /// (`written`, in the order of `limits`; the output's own words when
    /// not given).
    pub fn figure(&self, written: &[String]) -> PolarFigure {
        let limits: Vec<String> = self
            .limits
            .iter()
            .enumerate()
            .map(|(k, l)| {
                written.get(k).cloned().unwrap_or_else(|| {
                    format!(
                        "{} {} ≤ {} {}",
                        l.quantity,
                        l.statistic,
                        number_text(l.value),
                        l.unit
                    )
                })
            })
            .collect();
        let scatter = std::path::Path::new(&self.scatter)
            .file_name()
            .map_or(self.scatter.clone(), |n| n.to_string_lossy().into_owned());
        PolarFigure {
            title: format!("{} — operability by heading, {scatter}", self.vessel),
            label: "share where every limit holds".into(),
            points: self
                .headings
                .iter()
                .map(|h| (h.heading_deg, h.operable_share))
                .collect(),
            limiting: self
                .headings
                .iter()
                .map(|h| {
                    // By index, as `limiting` is found: two limits may share
                    // a quantity (roll rms and roll mpm).
                    h.excluded_share
                        .iter()
                        .enumerate()
                        .filter(|(_, s)| **s > 0.0)
                        .max_by(|a, b| a.1.total_cmp(b.1))
                        .map(|(k, _)| k)
                })
                .collect(),
            notes: vec![
                format!("limits: {}", limits.join("; ")),
                format!(
                    "{}, {} s a sea state; the ship points up, each heading drawn on the side the waves come from",
                    self.spectrum, self.duration_s
                ),
            ],
            limits,
        }
    }
}

/// The table's rows: the heading, its share and its limiting criterion.
#[derive(Serialize)]
struct TableRow<'a> {
    heading_deg: f64,
    operable_share: f64,
    limiting: Option<&'a str>,
}

impl CommandOutput for OperabilityOutput {
    fn tables(&self) -> Vec<Table> {
        let rows: Vec<TableRow> = self
            .headings
            .iter()
            .map(|h| TableRow {
                heading_deg: h.heading_deg,
                operable_share: h.operable_share,
                limiting: h.limiting.as_deref(),
            })
            .collect();
        vec![Table::of_rows(
            format!(
                "{} — operability ({}, {})",
                self.vessel, self.scatter, self.spectrum
            ),
            &rows,
        )]
    }
}
