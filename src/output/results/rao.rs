//! `hydro rao`'s result: the motion RAOs of every DOF at each heading and
//! frequency of the data, amplitude per metre of wave amplitude and phase
//! (the conventions of [`crate::physics::waves`]).
//!
//! ```
//! use hydro::output::results::CommandOutput;
//! use hydro::output::results::rao::RaoOutput;
//! use hydro::physics::waves::{Complex, ComplexVector6, MotionRaos};
//!
//! // A roll of 2° per metre lagging the wave crest by 90°.
//! let mut xi = ComplexVector6::zeros();
//! xi[3] = Complex::new(0.0, -2f64.to_radians());
//! let raos = MotionRaos { omega: vec![0.5], headings: vec![std::f64::consts::FRAC_PI_2], motion: vec![vec![xi]] };
//! let output = RaoOutput::new("ship", &raos, false);
//! let json = serde_json::to_value(&output).unwrap();
//! let row = &json["rows"][0];
//! assert_eq!(row["heading_deg"], 90.0);
//! assert!((row["roll_deg_per_m"].as_f64().unwrap() - 2.0).abs() < 1e-12);
//! assert!((row["roll_phase_deg"].as_f64().unwrap() + 90.0).abs() < 1e-12);
//! assert_eq!(output.tables()[0].columns[3], "surge_m_per_m");
//! ```

use crate::output::Table;
use crate::output::results::CommandOutput;
use crate::physics::waves::MotionRaos;
use schemars::JsonSchema;
use serde::Serialize;

/// The RAOs of one vessel.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct RaoOutput {
    pub vessel: String,
    /// True when the data's headings were completed by their mirror images
    /// (the hull is symmetric about its centreline).
    pub mirrored_headings: bool,
    pub rows: Vec<RaoRow>,
}

/// One heading and frequency: per DOF the amplitude per metre of wave
/// amplitude and the phase (deg, lead over the wave crest at CO).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct RaoRow {
    /// Direction the waves travel, from the bow towards starboard: 0
    /// following, 180 head seas.
    pub heading_deg: f64,
    pub omega_rad_s: f64,
    #[serde(rename = "T_s")]
    pub t_s: f64,
    pub surge_m_per_m: f64,
    pub surge_phase_deg: f64,
    pub sway_m_per_m: f64,
    pub sway_phase_deg: f64,
    pub heave_m_per_m: f64,
    pub heave_phase_deg: f64,
    pub roll_deg_per_m: f64,
    pub roll_phase_deg: f64,
    pub pitch_deg_per_m: f64,
    pub pitch_phase_deg: f64,
    pub yaw_deg_per_m: f64,
    pub yaw_phase_deg: f64,
}

impl RaoOutput {
    pub fn new(vessel: &str, raos: &MotionRaos, mirrored: bool) -> RaoOutput {
        let mut rows = Vec::new();
        for (beta, motion) in raos.headings.iter().zip(&raos.motion) {
            for (&omega, xi) in raos.omega.iter().zip(motion) {
                // Translations in m/m; rotations from rad/m to deg/m.
                let amplitude = |i: usize| {
                    let a = xi[i].norm();
                    if i < 3 { a } else { a.to_degrees() }
                };
                let phase = |i: usize| xi[i].arg().to_degrees();
                rows.push(RaoRow {
                    heading_deg: beta.to_degrees(),
                    omega_rad_s: omega,
                    t_s: 2.0 * std::f64::consts::PI / omega,
                    surge_m_per_m: amplitude(0),
                    surge_phase_deg: phase(0),
                    sway_m_per_m: amplitude(1),
                    sway_phase_deg: phase(1),
                    heave_m_per_m: amplitude(2),
                    heave_phase_deg: phase(2),
                    roll_deg_per_m: amplitude(3),
                    roll_phase_deg: phase(3),
                    pitch_deg_per_m: amplitude(4),
                    pitch_phase_deg: phase(4),
                    yaw_deg_per_m: amplitude(5),
                    yaw_phase_deg: phase(5),
                });
            }
        }
        RaoOutput {
            vessel: vessel.to_string(),
            mirrored_headings: mirrored,
            rows,
        }
    }
}

impl CommandOutput for RaoOutput {
    fn tables(&self) -> Vec<Table> {
        vec![Table::of_rows(
            format!("{} — motion RAOs per metre of wave amplitude", self.vessel),
            &self.rows,
        )]
    }
}
