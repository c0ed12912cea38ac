//! `hydro motions`' result: the motions of every DOF in one long-crested
//! sea state, their response spectra and short-term statistics.
//!
//! ```
//! use hydro::output::results::motions::MotionsOutput;
//! use hydro::physics::waves::statistics::{Motions, response_statistics};
//!
//! // A heave of m₀ = 1 m² over three hours: significant amplitude 2 m.
//! let stats = response_statistics(1.0, 0.25, 0.0625, 10_800.0);
//! let motions = Motions {
//!     omega: vec![0.5],
//!     wave: vec![1.0],
//!     response: vec![[0.0; 6]],
//!     statistics: [stats; 6],
//!     points: Vec::new(),
//!     wave_statistics: stats,
//!     energy_share: 1.0,
//!     mirrored: false,
//!     interpolated: false,
//!     notices: Vec::new(),
//! };
//! let json = serde_json::to_value(MotionsOutput::new("buoy", "sea", 180.0, None, 10_800.0, &motions)).unwrap();
//! assert_eq!(json["summary"]["heave_significant_m"], 2.0);
//! // Rotations in degrees: √1 rad is 57.3°.
//! assert!((json["summary"]["roll_rms_deg"].as_f64().unwrap() - 1f64.to_degrees()).abs() < 1e-12);
//! ```

use crate::output::Table;
use crate::output::plot::Figure;
use crate::output::results::{CommandOutput, quantity_table};
use crate::physics::waves::statistics::{Motions, PointStatistics, ResponseStatistics};
use schemars::JsonSchema;
use serde::Serialize;

/// The motions of one vessel in one sea state.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct MotionsOutput {
    pub vessel: String,
    /// The spectrum and its parameters, as asked for.
    pub sea: String,
    /// Direction the waves travel, from the bow towards starboard (the mean
    /// direction of a short-crested sea).
    pub heading_deg: f64,
    /// The cos-2s spreading exponent of a short-crested sea; `null`
    /// long-crested.
    pub spreading_s: Option<f64>,
    pub duration_s: f64,
    pub summary: MotionsSummary,
    pub rows: Vec<MotionsRow>,
    /// The points asked for (`--point`), in their order.
    pub points: Vec<PointMotions>,
}

/// A point's motion statistics along BODY x, y, z: its displacement
/// s + θ × r, velocity and acceleration (statistics as for the DOFs).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct PointMotions {
    pub name: String,
    /// BODY axes from CO.
    pub x_m: f64,
    pub y_m: f64,
    pub z_m: f64,
    pub x: DisplacementStatistics,
    pub y: DisplacementStatistics,
    pub z: DisplacementStatistics,
    pub vx: VelocityStatistics,
    pub vy: VelocityStatistics,
    pub vz: VelocityStatistics,
    pub ax: AccelerationStatistics,
    pub ay: AccelerationStatistics,
    pub az: AccelerationStatistics,
}

/// A displacement's significant amplitude, RMS, T_z and most probable
/// largest amplitude.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct DisplacementStatistics {
    pub significant_m: f64,
    pub rms_m: f64,
    #[serde(rename = "Tz_s")]
    pub tz_s: Option<f64>,
    pub mpm_m: Option<f64>,
}

/// A velocity's statistics, as [`DisplacementStatistics`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct VelocityStatistics {
    pub significant_m_s: f64,
    pub rms_m_s: f64,
    #[serde(rename = "Tz_s")]
    pub tz_s: Option<f64>,
    pub mpm_m_s: Option<f64>,
}

/// An acceleration's statistics, as [`DisplacementStatistics`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct AccelerationStatistics {
    pub significant_m_s2: f64,
    pub rms_m_s2: f64,
    #[serde(rename = "Tz_s")]
    pub tz_s: Option<f64>,
    pub mpm_m_s2: Option<f64>,
}

/// (significant, RMS, T_z, MPM) of one response.
type Four = (f64, f64, Option<f64>, Option<f64>);

impl DisplacementStatistics {
    fn four(&self) -> Four {
        (self.significant_m, self.rms_m, self.tz_s, self.mpm_m)
    }
}

impl VelocityStatistics {
    fn four(&self) -> Four {
        (self.significant_m_s, self.rms_m_s, self.tz_s, self.mpm_m_s)
    }
}

impl AccelerationStatistics {
    fn four(&self) -> Four {
        (
            self.significant_m_s2,
            self.rms_m_s2,
            self.tz_s,
            self.mpm_m_s2,
        )
    }
}

fn four(s: &ResponseStatistics) -> Four {
    (
        s.significant_amplitude,
        s.rms,
        s.zero_crossing_period,
        s.most_probable_maximum,
    )
}

impl PointMotions {
    fn new(name: &str, at: &nalgebra::Vector3<f64>, p: &PointStatistics) -> PointMotions {
        let d = |s: &ResponseStatistics| {
            let (significant_m, rms_m, tz_s, mpm_m) = four(s);
            DisplacementStatistics {
                significant_m,
                rms_m,
                tz_s,
                mpm_m,
            }
        };
        let v = |s: &ResponseStatistics| {
            let (significant_m_s, rms_m_s, tz_s, mpm_m_s) = four(s);
            VelocityStatistics {
                significant_m_s,
                rms_m_s,
                tz_s,
                mpm_m_s,
            }
        };
        let a = |s: &ResponseStatistics| {
            let (significant_m_s2, rms_m_s2, tz_s, mpm_m_s2) = four(s);
            AccelerationStatistics {
                significant_m_s2,
                rms_m_s2,
                tz_s,
                mpm_m_s2,
            }
        };
        let [dx, dy, dz] = &p.displacement;
        let [vx, vy, vz] = &p.velocity;
        let [ax, ay, az] = &p.acceleration;
        PointMotions {
            name: name.to_string(),
            x_m: at.x,
            y_m: at.y,
            z_m: at.z,
            x: d(dx),
            y: d(dy),
            z: d(dz),
            vx: v(vx),
            vy: v(vy),
            vz: v(vz),
            ax: a(ax),
            ay: a(ay),
            az: a(az),
        }
    }

    /// A table a point: one row a quantity, its unit, and its statistics.
    fn table(&self, vessel: &str) -> Table {
        let mut table = Table::new(
            format!(
                "{vessel} — point {} at ({}, {}, {}) m",
                self.name, self.x_m, self.y_m, self.z_m
            ),
            &["quantity", "unit", "significant", "rms", "Tz_s", "mpm"],
        );
        let rows: [(&str, &str, Four); 9] = [
            ("x", "m", self.x.four()),
            ("y", "m", self.y.four()),
            ("z", "m", self.z.four()),
            ("vx", "m/s", self.vx.four()),
            ("vy", "m/s", self.vy.four()),
            ("vz", "m/s", self.vz.four()),
            ("ax", "m/s2", self.ax.four()),
            ("ay", "m/s2", self.ay.four()),
            ("az", "m/s2", self.az.four()),
        ];
        for (quantity, unit, (significant, rms, tz, mpm)) in rows {
            table.push(vec![
                quantity.into(),
                unit.into(),
                significant.into(),
                rms.into(),
                tz.into(),
                mpm.into(),
            ]);
        }
        table
    }
}

/// The sea on the RAOs' frequencies and each DOF's statistics:
/// significant amplitude 2√m₀, RMS √m₀, mean zero up-crossing period
/// 2π√(m₀/m₂) and the most probable largest amplitude √(2 m₀ ln N) in the
/// duration (N its zero up-crossings).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct MotionsSummary {
    /// 4√m₀ of the waves on the grid.
    #[serde(rename = "Hs_m")]
    pub hs_m: f64,
    /// The share of the sea's m₀ inside the RAOs' frequencies.
    pub energy_share: f64,
    pub surge_significant_m: f64,
    pub surge_rms_m: f64,
    #[serde(rename = "surge_Tz_s")]
    pub surge_tz_s: Option<f64>,
    pub surge_mpm_m: Option<f64>,
    pub sway_significant_m: f64,
    pub sway_rms_m: f64,
    #[serde(rename = "sway_Tz_s")]
    pub sway_tz_s: Option<f64>,
    pub sway_mpm_m: Option<f64>,
    pub heave_significant_m: f64,
    pub heave_rms_m: f64,
    #[serde(rename = "heave_Tz_s")]
    pub heave_tz_s: Option<f64>,
    pub heave_mpm_m: Option<f64>,
    pub roll_significant_deg: f64,
    pub roll_rms_deg: f64,
    #[serde(rename = "roll_Tz_s")]
    pub roll_tz_s: Option<f64>,
    pub roll_mpm_deg: Option<f64>,
    pub pitch_significant_deg: f64,
    pub pitch_rms_deg: f64,
    #[serde(rename = "pitch_Tz_s")]
    pub pitch_tz_s: Option<f64>,
    pub pitch_mpm_deg: Option<f64>,
    pub yaw_significant_deg: f64,
    pub yaw_rms_deg: f64,
    #[serde(rename = "yaw_Tz_s")]
    pub yaw_tz_s: Option<f64>,
    pub yaw_mpm_deg: Option<f64>,
}

/// One frequency of the wave and response spectra (rotations in degrees).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct MotionsRow {
    pub omega_rad_s: f64,
    #[serde(rename = "S_wave_m2_s_per_rad")]
    pub s_wave_m2_s: f64,
    #[serde(rename = "S_surge_m2_s_per_rad")]
    pub s_surge_m2_s: f64,
    #[serde(rename = "S_sway_m2_s_per_rad")]
    pub s_sway_m2_s: f64,
    #[serde(rename = "S_heave_m2_s_per_rad")]
    pub s_heave_m2_s: f64,
    #[serde(rename = "S_roll_deg2_s_per_rad")]
    pub s_roll_deg2_s: f64,
    #[serde(rename = "S_pitch_deg2_s_per_rad")]
    pub s_pitch_deg2_s: f64,
    #[serde(rename = "S_yaw_deg2_s_per_rad")]
    pub s_yaw_deg2_s: f64,
}

impl MotionsOutput {
    pub fn new(
        vessel: &str,
        sea: &str,
        heading_deg: f64,
        spreading_s: Option<f64>,
        duration_s: f64,
        m: &Motions,
    ) -> MotionsOutput {
        // Rotations from rad to degrees: amplitudes by 180/π, spectra by its square.
        let deg = 1f64.to_degrees();
        let s = |i: usize| -> (f64, f64, Option<f64>, Option<f64>) {
            let st: &ResponseStatistics = &m.statistics[i];
            let k = if i < 3 { 1.0 } else { deg };
            (
                st.significant_amplitude * k,
                st.rms * k,
                st.zero_crossing_period,
                st.most_probable_maximum.map(|v| v * k),
            )
        };
        let [su, sw, he, ro, pi, ya] = std::array::from_fn(s);
        MotionsOutput {
            vessel: vessel.to_string(),
            sea: sea.to_string(),
            heading_deg,
            spreading_s,
            duration_s,
            summary: MotionsSummary {
                hs_m: 2.0 * m.wave_statistics.significant_amplitude,
                energy_share: m.energy_share,
                surge_significant_m: su.0,
                surge_rms_m: su.1,
                surge_tz_s: su.2,
                surge_mpm_m: su.3,
                sway_significant_m: sw.0,
                sway_rms_m: sw.1,
                sway_tz_s: sw.2,
                sway_mpm_m: sw.3,
                heave_significant_m: he.0,
                heave_rms_m: he.1,
                heave_tz_s: he.2,
                heave_mpm_m: he.3,
                roll_significant_deg: ro.0,
                roll_rms_deg: ro.1,
                roll_tz_s: ro.2,
                roll_mpm_deg: ro.3,
                pitch_significant_deg: pi.0,
                pitch_rms_deg: pi.1,
                pitch_tz_s: pi.2,
                pitch_mpm_deg: pi.3,
                yaw_significant_deg: ya.0,
                yaw_rms_deg: ya.1,
                yaw_tz_s: ya.2,
                yaw_mpm_deg: ya.3,
            },
            rows: m
                .omega
                .iter()
                .zip(m.wave.iter().zip(&m.response))
                .map(|(&omega, (&wave, r))| MotionsRow {
                    omega_rad_s: omega,
                    s_wave_m2_s: wave,
                    s_surge_m2_s: r[0],
                    s_sway_m2_s: r[1],
                    s_heave_m2_s: r[2],
                    s_roll_deg2_s: r[3] * deg * deg,
                    s_pitch_deg2_s: r[4] * deg * deg,
                    s_yaw_deg2_s: r[5] * deg * deg,
                })
                .collect(),
            points: Vec::new(),
        }
    }

    /// The same with the points `names` at `at` (BODY axes from CO) and
    /// their statistics.
    pub fn with_points(
        mut self,
        names: &[&str],
        at: &[nalgebra::Vector3<f64>],
        statistics: &[PointStatistics],
    ) -> MotionsOutput {
        self.points = names
            .iter()
            .zip(at)
            .zip(statistics)
            .map(|((n, r), p)| PointMotions::new(n, r, p))
            .collect();
        self
    }

    /// ", cos-2s spreading s = …" of a short-crested sea, else nothing.
    fn spread(&self) -> String {
        self.spreading_s
            .map_or(String::new(), |s| format!(", cos-2s spreading s = {s}"))
    }

    /// The wave spectrum, and the response spectra of the translations and
    /// of the rotations, over the frequencies where the waves hold energy
    /// (S above 1 % of its peak: the responses are products with it).
    pub fn figure(&self) -> Figure {
        let peak = self.rows.iter().map(|r| r.s_wave_m2_s).fold(0.0, f64::max);
        let live = |r: &MotionsRow| r.s_wave_m2_s >= 1e-2 * peak;
        let first = self.rows.iter().position(live).unwrap_or(0);
        let last = self.rows.iter().rposition(live).unwrap_or(first).max(first);
        let rows = self.rows.get(first..=last).unwrap_or(&self.rows);
        let table = &Table::of_rows("", rows);
        let mut figure = Figure::of_table(
            &format!(
                "{} in {}, heading {}°{}",
                self.vessel,
                self.sea,
                self.heading_deg,
                self.spread()
            ),
            table,
            ("omega_rad_s", "wave frequency ω (rad/s)"),
            &[
                ("wave (m²·s/rad)", &[("S_wave_m2_s_per_rad", "waves")]),
                (
                    "translations (m²·s/rad)",
                    &[
                        ("S_surge_m2_s_per_rad", "surge"),
                        ("S_sway_m2_s_per_rad", "sway"),
                        ("S_heave_m2_s_per_rad", "heave"),
                    ],
                ),
                (
                    "rotations (deg²·s/rad)",
                    &[
                        ("S_roll_deg2_s_per_rad", "roll"),
                        ("S_pitch_deg2_s_per_rad", "pitch"),
                        ("S_yaw_deg2_s_per_rad", "yaw"),
                    ],
                ),
            ],
        );
        // Densities: read from 0.
        for chart in &mut figure.charts {
            chart.y_from_zero = true;
        }
        figure
    }
}

impl CommandOutput for MotionsOutput {
    fn tables(&self) -> Vec<Table> {
        // The points beside the summary, before the spectra's 4000 rows.
        let mut tables = vec![quantity_table(
            format!(
                "{} — motions in {}, heading {}°{}, {} s",
                self.vessel,
                self.sea,
                self.heading_deg,
                self.spread(),
                self.duration_s
            ),
            &self.summary,
        )];
        tables.extend(self.points.iter().map(|p| p.table(&self.vessel)));
        tables.extend(self.csv());
        tables
    }

    fn csv(&self) -> Option<Table> {
        Some(Table::of_rows(
            format!("{} — wave and response spectra", self.vessel),
            &self.rows,
        ))
    }
}
