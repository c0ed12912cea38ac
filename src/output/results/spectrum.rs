//! `hydro spectrum`'s result: a wave spectrum on a frequency grid, its
//! moments and the wave height and periods they give.
//!
//! ```
//! use hydro::output::results::spectrum::SpectrumOutput;
//! use hydro::physics::waves::spectrum::{Period, Spectrum, sea_state};
//!
//! let omega: Vec<f64> = (1..=20_000).map(|k| k as f64 * 1e-3).collect();
//! let s = Spectrum::ModifiedPm { hs: 2.0, period: Period::Modal(8.0) };
//! let sea = sea_state(&s, &omega, 9.81).unwrap();
//! let json = serde_json::to_value(SpectrumOutput::new("modified PM, Hs 2 m, T0 8 s", &sea)).unwrap();
//! assert!((json["summary"]["Hs_m"].as_f64().unwrap() - 2.0).abs() < 1e-3);
//! assert_eq!(json["rows"].as_array().unwrap().len(), 20_000);
//! ```

use crate::output::Table;
use crate::output::plot::Figure;
use crate::output::results::{CommandOutput, quantity_table};
use crate::physics::waves::spectrum::{Period, SeaState, Spectrum};
use schemars::JsonSchema;
use serde::Serialize;

/// A spectrum's family and parameters in words, with their units.
pub fn describe(spectrum: &Spectrum) -> String {
    match *spectrum {
        Spectrum::TwoParameter { a, b } => format!("two-parameter, A {a} m²/s⁴, B {b} 1/s⁴"),
        Spectrum::PiersonMoskowitz { wind_speed } => {
            format!("Pierson–Moskowitz, U19.5 {wind_speed} m/s")
        }
        Spectrum::ModifiedPm { hs, period } => {
            let (name, t) = match period {
                Period::Modal(t) => ("T0", t),
                Period::Mean(t) => ("T1", t),
                Period::ZeroCrossing(t) => ("Tz", t),
            };
            format!("modified PM, Hs {hs} m, {name} {t} s")
        }
        Spectrum::Jonswap { hs, tp, gamma } => {
            let gamma = gamma.map_or("γ by DNV".to_string(), |g| format!("γ {g}"));
            format!("JONSWAP, Hs {hs} m, Tp {tp} s, {gamma}")
        }
        Spectrum::JonswapFetch { wind_speed, fetch } => {
            format!("JONSWAP, U10 {wind_speed} m/s, fetch {fetch} m")
        }
        Spectrum::Torsethaugen { hs, tp } => format!("Torsethaugen, Hs {hs} m, Tp {tp} s"),
    }
}

/// A spectrum and what it gives.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct SpectrumOutput {
    /// The family and its parameters, as asked for.
    pub spectrum: String,
    pub summary: SpectrumSummary,
    pub rows: Vec<SpectrumRow>,
}

/// The moments over the grid and the sea state they give.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct SpectrumSummary {
    /// H_m0 = 4 √m₀.
    #[serde(rename = "Hs_m")]
    pub hs_m: f64,
    /// T₁ = 2π m₀/m₁.
    #[serde(rename = "T1_s")]
    pub t1_s: f64,
    /// T_z = 2π √(m₀/m₂).
    #[serde(rename = "Tz_s")]
    pub tz_s: f64,
    /// 2π/ω at the largest sample.
    #[serde(rename = "Tp_s")]
    pub tp_s: f64,
    pub m0_m2: f64,
    pub m1_m2_per_s: f64,
    pub m2_m2_per_s2: f64,
    pub m4_m2_per_s4: f64,
}

/// One frequency.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct SpectrumRow {
    pub omega_rad_s: f64,
    #[serde(rename = "S_m2_s_per_rad")]
    pub s_m2_s_per_rad: f64,
}

impl SpectrumOutput {
    pub fn new(spectrum: &str, sea: &SeaState) -> SpectrumOutput {
        let [m0, m1, m2, m4] = sea.moments;
        SpectrumOutput {
            spectrum: spectrum.to_string(),
            summary: SpectrumSummary {
                hs_m: sea.hs,
                t1_s: sea.mean_period,
                tz_s: sea.zero_crossing_period,
                tp_s: sea.peak_period,
                m0_m2: m0,
                m1_m2_per_s: m1,
                m2_m2_per_s2: m2,
                m4_m2_per_s4: m4,
            },
            rows: sea
                .omega
                .iter()
                .zip(&sea.density)
                .map(|(&omega, &s)| SpectrumRow {
                    omega_rad_s: omega,
                    s_m2_s_per_rad: s,
                })
                .collect(),
        }
    }

    /// S(ω) against ω.
    pub fn figure(&self) -> Figure {
        let table = &self.tables()[1];
        let mut figure = Figure::of_table(
            &format!("wave spectrum: {}", self.spectrum),
            table,
            ("omega_rad_s", "wave frequency ω (rad/s)"),
            &[("S(ω) (m²·s/rad)", &[("S_m2_s_per_rad", "S(ω)")])],
        );
        // Drawn to where the density falls below 1/1000 of its peak: the
        // grid runs on to hold all but 1e-4 of m0, a tail flat on the axis.
        if let Some(line) = figure.charts[0].lines.first_mut() {
            let points = &mut line.points;
            let peak = points.iter().map(|p| p.1).fold(0.0, f64::max);
            if let Some(last) = points.iter().rposition(|p| p.1 >= 1e-3 * peak) {
                points.truncate((last + 2).min(points.len()));
            }
        }
        figure.charts[0].y_from_zero = true;
        figure
    }
}

impl CommandOutput for SpectrumOutput {
    fn tables(&self) -> Vec<Table> {
        vec![
            quantity_table(
                format!("{} — sea state over the grid", self.spectrum),
                &self.summary,
            ),
            Table::of_rows(format!("{} — spectral density", self.spectrum), &self.rows),
        ]
    }

    fn csv(&self) -> Option<Table> {
        self.tables().into_iter().nth(1)
    }
}
