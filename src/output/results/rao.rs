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
//! let output = RaoOutput::new("ship", &raos, false, &[]);
//! let json = serde_json::to_value(&output).unwrap();
//! let row = &json["rows"][0];
//! assert_eq!(row["heading_deg"], 90.0);
//! assert!((row["roll_deg_per_m"].as_f64().unwrap() - 2.0).abs() < 1e-12);
//! assert!((row["roll_phase_deg"].as_f64().unwrap() + 90.0).abs() < 1e-12);
//! assert_eq!(output.tables()[0].columns[3], "surge_m_per_m");
//! ```

use crate::output::Table;
use crate::output::plot::{Chart, Figure, Line};
use crate::output::results::CommandOutput;
use crate::physics::Vector3;
use crate::physics::waves::{MotionRaos, point_motion};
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
    /// The motions of the points asked for (`--point`), in the rows' order.
    pub points: Vec<PointRaos>,
}

/// A point's motion per metre of wave amplitude: displacement s = s_CO + θ × r
/// (small rotations), its vertical velocity and acceleration iω s_z, −ω² s_z.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct PointRaos {
    /// As `--point` named it (unnamed: p1, p2, …).
    pub name: String,
    /// BODY axes from CO.
    pub x_m: f64,
    pub y_m: f64,
    pub z_m: f64,
    pub rows: Vec<PointRow>,
}

/// One heading and frequency of a point.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct PointRow {
    pub heading_deg: f64,
    pub omega_rad_s: f64,
    #[serde(rename = "T_s")]
    pub t_s: f64,
    pub x_m_per_m: f64,
    pub x_phase_deg: f64,
    pub y_m_per_m: f64,
    pub y_phase_deg: f64,
    pub z_m_per_m: f64,
    pub z_phase_deg: f64,
    /// ω |s_z|.
    pub z_velocity_m_s_per_m: f64,
    /// ω² |s_z|.
    pub z_acceleration_m_s2_per_m: f64,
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

impl PointRaos {
    pub fn new(name: &str, point: &Vector3<f64>, raos: &MotionRaos) -> PointRaos {
        let mut rows = Vec::new();
        for (beta, motion) in raos.headings.iter().zip(&raos.motion) {
            for (&omega, xi) in raos.omega.iter().zip(motion) {
                let s = point_motion(xi, point);
                rows.push(PointRow {
                    heading_deg: beta.to_degrees(),
                    omega_rad_s: omega,
                    t_s: 2.0 * std::f64::consts::PI / omega,
                    x_m_per_m: s[0].norm(),
                    x_phase_deg: s[0].arg().to_degrees(),
                    y_m_per_m: s[1].norm(),
                    y_phase_deg: s[1].arg().to_degrees(),
                    z_m_per_m: s[2].norm(),
                    z_phase_deg: s[2].arg().to_degrees(),
                    z_velocity_m_s_per_m: omega * s[2].norm(),
                    z_acceleration_m_s2_per_m: omega * omega * s[2].norm(),
                });
            }
        }
        PointRaos {
            name: name.to_string(),
            x_m: point.x,
            y_m: point.y,
            z_m: point.z,
            rows,
        }
    }
}

impl RaoOutput {
    /// The RAOs at CO, and at each of `points` (BODY axes from CO).
    pub fn new(
        vessel: &str,
        raos: &MotionRaos,
        mirrored: bool,
        points: &[(&str, Vector3<f64>)],
    ) -> RaoOutput {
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
            points: points
                .iter()
                .map(|(name, p)| PointRaos::new(name, p, raos))
                .collect(),
        }
    }
}

/// The longest wave period the figure shows (s): swell beyond it is rare,
/// and the RAOs there tend to their long-wave limits.
pub const FIGURE_LONGEST_PERIOD_S: f64 = 50.0;

impl RaoOutput {
    /// Amplitude and phase of each DOF against the wave period up to
    /// [`FIGURE_LONGEST_PERIOD_S`], a line a heading; phases only where the
    /// amplitude is 2 % of the DOF's largest or more.
    pub fn figure(&self) -> Figure {
        let mut headings: Vec<f64> = Vec::new();
        for r in &self.rows {
            if !headings.contains(&r.heading_deg) {
                headings.push(r.heading_deg);
            }
        }
        type Pick = fn(&RaoRow) -> (f64, f64);
        let dofs: [(&str, &str, Pick); 6] = [
            ("surge", "m/m", |r| (r.surge_m_per_m, r.surge_phase_deg)),
            ("sway", "m/m", |r| (r.sway_m_per_m, r.sway_phase_deg)),
            ("heave", "m/m", |r| (r.heave_m_per_m, r.heave_phase_deg)),
            ("roll", "°/m", |r| (r.roll_deg_per_m, r.roll_phase_deg)),
            ("pitch", "°/m", |r| (r.pitch_deg_per_m, r.pitch_phase_deg)),
            ("yaw", "°/m", |r| (r.yaw_deg_per_m, r.yaw_phase_deg)),
        ];
        // `keep` leaves out points (a phase where the motion is round-off)
        // by a break in the line, not a segment across them.
        let lines = |pick: &dyn Fn(&RaoRow) -> f64, keep: &dyn Fn(&RaoRow) -> bool| -> Vec<Line> {
            headings
                .iter()
                .map(|&beta| {
                    let mut rows: Vec<&RaoRow> = self
                        .rows
                        .iter()
                        .filter(|r| r.heading_deg == beta && r.t_s <= FIGURE_LONGEST_PERIOD_S)
                        .collect();
                    rows.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
                    Line {
                        label: format!("β = {beta}°"),
                        points: rows
                            .iter()
                            .map(|r| (r.t_s, if keep(r) { pick(r) } else { f64::NAN }))
                            .collect(),
                        style: None,
                    }
                })
                .collect()
        };
        // Amplitude beside phase, a row a DOF. Phases where the amplitude is
        // at least 2 % of the DOF's largest in the figure: below, the phase
        // of a vanishing motion is noise. A phase that wraps round (±180°)
        // breaks its line there instead of drawing a vertical jump.
        let mut charts = Vec::new();
        for (name, unit, pick) in dofs {
            charts.push(Chart {
                y_label: format!("{name} ({unit})"),
                lines: lines(&|r| pick(r).0, &|_| true),
                ..Chart::default()
            });
            let largest = (self.rows.iter())
                .filter(|r| r.t_s <= FIGURE_LONGEST_PERIOD_S)
                .map(|r| pick(r).0)
                .fold(0.0, f64::max);
            let mut phase = lines(&|r| pick(r).1, &|r| pick(r).0 >= 0.02 * largest);
            for line in &mut phase {
                line.points = break_at_wraps(&line.points);
            }
            charts.push(Chart {
                y_label: format!("{name} phase (°)"),
                lines: phase,
                ..Chart::default()
            });
        }
        Figure {
            title: format!("{}: motion RAOs per metre of wave amplitude", self.vessel),
            x_label: "wave period T (s)".into(),
            charts,
            columns: 2,
        }
    }
}

/// A phase curve (degrees, in −180 … 180) with a break (a NaN point) where
/// it wraps round: consecutive points more than 180° apart.
pub fn break_at_wraps(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(points.len());
    for (k, &p) in points.iter().enumerate() {
        if k > 0 && (p.1 - points[k - 1].1).abs() > 180.0 {
            out.push((f64::NAN, f64::NAN));
        }
        out.push(p);
    }
    out
}

impl CommandOutput for RaoOutput {
    fn tables(&self) -> Vec<Table> {
        let mut tables = vec![Table::of_rows(
            format!("{} — motion RAOs per metre of wave amplitude", self.vessel),
            &self.rows,
        )];
        for p in &self.points {
            tables.push(Table::of_rows(
                format!(
                    "{} — motion of the point {} ({}, {}, {}) m from CO per metre of wave amplitude",
                    self.vessel, p.name, p.x_m, p.y_m, p.z_m
                ),
                &p.rows,
            ));
        }
        tables
    }
}

#[cfg(test)]
mod tests {
    use super::break_at_wraps;

    #[test]
    fn a_phase_wrapping_round_is_broken_not_joined() {
        let phase = [(1.0, 170.0), (2.0, 178.0), (3.0, -175.0), (4.0, -160.0)];
        let broken = break_at_wraps(&phase);
        assert_eq!(broken.len(), 5);
        assert!(broken[2].1.is_nan());
        assert_eq!(broken[3], (3.0, -175.0));
        // A steep but unwrapped change is kept whole.
        assert_eq!(break_at_wraps(&[(1.0, -90.0), (2.0, 89.0)]).len(), 2);
    }
}
