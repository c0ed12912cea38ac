//! `hydro response`'s result: the steady forced response of one DOF as a
//! damped oscillator, against the frequency ratio (reference §5).
//!
//! At resonance the amplitude ratio of a damped oscillator is 1/(2ζ) and its
//! phase lag 90°:
//!
//! ```
//! use hydro::output::results::response::ResponseOutput;
//! use hydro::physics::motion::periods::forced_response_curve;
//!
//! let (omega_0, zeta) = (0.5, 0.05);
//! let curve = forced_response_curve(omega_0, zeta, &[0.5, 1.0, 2.0]).unwrap();
//! let period = 2.0 * std::f64::consts::PI / omega_0;
//! let json = serde_json::to_value(ResponseOutput::new("tanker", "roll", (omega_0, period), zeta, &curve)).unwrap();
//! let at_resonance = &json["rows"][1];
//! assert!((at_resonance["amplitude_ratio"].as_f64().unwrap() - 10.0).abs() < 1e-12);
//! assert!((at_resonance["phase_deg"].as_f64().unwrap() - 90.0).abs() < 1e-12);
//! assert_eq!(at_resonance["omega_rad_s"], 0.5);
//! ```

use crate::output::plot::Figure;
use crate::output::results::CommandOutput;
use crate::output::{Table, number_text};
use crate::physics::motion::periods::ResponsePoint;
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro response` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct ResponseOutput {
    pub vessel: String,
    /// heave, roll or pitch.
    pub dof: String,
    pub omega_0_rad_s: f64,
    #[serde(rename = "T_0_s")]
    pub t_0_s: f64,
    pub zeta: f64,
    pub rows: Vec<ResponseRow>,
}

/// One frequency ratio.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct ResponseRow {
    /// ω/ω₀.
    pub r: f64,
    pub omega_rad_s: f64,
    /// Of the static deflection.
    pub amplitude_ratio: f64,
    /// The lag behind the force.
    pub phase_deg: f64,
}

impl ResponseOutput {
    pub fn new(
        vessel: &str,
        dof: &str,
        (omega_0, period): (f64, f64),
        zeta: f64,
        curve: &[ResponsePoint],
    ) -> ResponseOutput {
        ResponseOutput {
            vessel: vessel.to_string(),
            dof: dof.to_string(),
            omega_0_rad_s: omega_0,
            t_0_s: period,
            zeta,
            rows: curve
                .iter()
                .map(|p| ResponseRow {
                    r: p.ratio,
                    omega_rad_s: p.omega,
                    amplitude_ratio: p.amplitude,
                    phase_deg: p.phase.to_degrees(),
                })
                .collect(),
        }
    }

    /// The amplitude ratio and the phase against r.
    pub fn figure(&self) -> Figure {
        let table = &self.tables()[0];
        Figure::of_table(
            &table.title,
            table,
            ("r", "frequency ratio r = ω/ω₀"),
            &[
                (
                    "amplitude ratio (1)",
                    &[("amplitude_ratio", "amplitude ratio")],
                ),
                ("phase (°)", &[("phase_deg", "phase lag")]),
            ],
        )
    }
}

impl CommandOutput for ResponseOutput {
    fn tables(&self) -> Vec<Table> {
        vec![Table::of_rows(
            format!(
                "{} — forced {}: omega_0 = {} rad/s (T = {} s), zeta = {}",
                self.vessel,
                self.dof,
                number_text(self.omega_0_rad_s),
                number_text(self.t_0_s),
                number_text(self.zeta)
            ),
            &self.rows,
        )]
    }
}
