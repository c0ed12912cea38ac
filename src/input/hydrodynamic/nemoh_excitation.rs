//! NEMOH's wave excitation (v2 and v3): `Results/ExcitationForce.tec`, else
//! the sum of `Results/DiffractionForce.tec` and `Results/FKForce.tec`. Each
//! is a Tecplot file with a zone per wave direction (`Zone t="… beta =
//! 30.000 deg",I= n`) and a row per frequency: ω (rad/s), then |F_j| and
//! arg F_j (rad) for each generalised force j = 1 … 6, per unit wave
//! amplitude (N/m, N·m/m), the moments about the point `Nemoh.cal` names.
//! (NEMOH v2 titles its excitation zones "Diffraction force": the title's
//! beta is what is read.)
//!
//! NEMOH's time dependence is e^{−iωt} with the incident wave's crest at the
//! wave measurement point (XEFF, YEFF) at t = 0, so its X is the complex
//! conjugate of hydro's (as WEC-Sim's BEMIO takes it, negating the phase);
//! its axes are WAMIT's (y to port, z up) and its beta is the waves'
//! direction of travel from +x towards its +y: X_body = T X̄ with T =
//! diag(1, −1, −1, 1, −1, −1) and β = −beta (docs/waves.md).
//!
//! ```
//! use hydro::input::hydrodynamic::nemoh_excitation::parse_force_tec;
//! use std::path::Path;
//!
//! let text = "VARIABLES=\"w (rad/s)\"\nZone t=\"Excitation force - beta =   0.000 deg\",I=   1,F=POINT\n  0.5 1.0 -1.5707963 0 0 2.0 0.0 0 0 3.0 -1.5707963 0 0\n";
//! let x = parse_force_tec(Path::new("ExcitationForce.tec"), text).unwrap();
//! assert_eq!(x.omega, vec![0.5]);
//! assert_eq!(x.beta_deg, vec![0.0]);
//! // |F| e^{i arg F}: surge 1 at −90°, heave 2 at 0°.
//! assert!((x.force[0][0][0].im + 1.0).abs() < 1e-6);
//! assert!((x.force[0][0][2].re - 2.0).abs() < 1e-12);
//! ```

use crate::input::{InputError, finite_number, read_text};
use crate::physics::waves::{Complex, ComplexVector6, Excitation};
use nalgebra::Vector3;
use std::path::{Path, PathBuf};

/// T = diag(1, −1, −1, 1, −1, −1): NEMOH's (WAMIT's) axes to BODY axes.
const TO_BODY: [f64; 6] = [1.0, -1.0, -1.0, 1.0, -1.0, -1.0];

/// One of NEMOH's force files as written: NEMOH's convention and axes.
#[derive(Debug, Clone, PartialEq)]
pub struct ForceTable {
    /// ω (rad/s), the first zone's.
    pub omega: Vec<f64>,
    /// beta (deg) of each zone, in the file's order.
    pub beta_deg: Vec<f64>,
    /// `force[zone][k]`: |F| e^{i arg F} at the zone's beta and ω_k.
    pub force: Vec<Vec<ComplexVector6>>,
}

/// The beta (deg) of a zone title `Zone t="… beta =   30.000 deg",I= …`
/// (FKForce.tec leaves out the `deg`: `beta =   0.000",I= …`).
fn zone_beta(line: &str) -> Option<f64> {
    let after = line[line.find("beta")? + 4..]
        .trim_start()
        .strip_prefix('=')?;
    let value = after.trim_start();
    let end = value
        .find(|c: char| !(c.is_ascii_digit() || "+-.eE".contains(c)))
        .unwrap_or(value.len());
    finite_number(&value.as_bytes()[..end])
}

/// A NEMOH force file (`ExcitationForce.tec`, `DiffractionForce.tec`,
/// `FKForce.tec`) of one body: its zones checked to list the same
/// frequencies, positive and increasing, in rad/s.
pub fn parse_force_tec(path: &Path, text: &str) -> Result<ForceTable, InputError> {
    let mut beta_deg = Vec::new();
    let mut zones: Vec<Vec<(f64, ComplexVector6)>> = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let at = |what: String| InputError::new(path, what).at_line(n + 1);
        let t = line.trim_start();
        if t.starts_with("VARIABLES") {
            // Nemoh.cal may ask for Hz or periods: only rad/s is read.
            if !t.contains("rad/s") {
                return Err(at(format!(
                    "{}: expected the frequency in rad/s (Nemoh.cal's output frequency type 1)",
                    t.trim_end()
                )));
            }
            continue;
        }
        if t.starts_with("Zone") {
            let beta = zone_beta(t).ok_or_else(|| {
                at(
                    "a zone title without 'beta = … deg': expected one zone per wave direction"
                        .into(),
                )
            })?;
            beta_deg.push(beta);
            zones.push(Vec::new());
            continue;
        }
        if t.is_empty() || t.starts_with('"') {
            continue;
        }
        let Some(zone) = zones.last_mut() else {
            return Err(at("numbers before the first Zone".into()));
        };
        let v = t
            .split_whitespace()
            .map(|x| finite_number(x.as_bytes()))
            .collect::<Option<Vec<f64>>>()
            .ok_or_else(|| at("expected finite numbers".into()))?;
        if v.len() != 13 {
            return Err(at(format!(
                "{} numbers: expected ω and six amplitude–phase pairs (one body)",
                v.len()
            )));
        }
        let x = ComplexVector6::from_fn(|j, _| Complex::from_polar(v[1 + 2 * j], v[2 + 2 * j]));
        zone.push((v[0], x));
    }
    if zones.is_empty() {
        return Err(InputError::new(
            path,
            "no Zone: expected one per wave direction",
        ));
    }
    let omega: Vec<f64> = zones[0].iter().map(|r| r.0).collect();
    if let Some(z) = zones
        .iter()
        .position(|z| z.len() != omega.len() || z.iter().zip(&omega).any(|(r, w)| r.0 != *w))
    {
        return Err(InputError::new(
            path,
            format!(
                "the zone of beta = {}° lists other frequencies than the first",
                beta_deg[z]
            ),
        ));
    }
    if omega.is_empty() || omega[0] <= 0.0 || omega.windows(2).any(|w| w[1] <= w[0]) {
        return Err(InputError::new(
            path,
            "the frequencies must be positive and increase",
        ));
    }
    let force = zones
        .into_iter()
        .map(|z| z.into_iter().map(|r| r.1).collect())
        .collect();
    Ok(ForceTable {
        omega,
        beta_deg,
        force,
    })
}

/// Where a NEMOH run's excitation is, read when a command asks for it, with
/// what of the run it must agree with.
#[derive(Debug, Clone, PartialEq)]
pub struct NemohExcitationFiles {
    /// `ExcitationForce.tec`, or `DiffractionForce.tec` and `FKForce.tec`.
    pub files: Vec<PathBuf>,
    /// The point the moments are about, from CO (BODY axes, m).
    pub moment_point: Vector3<f64>,
    /// XEFF, YEFF (m, NEMOH axes): where the incident wave's crest is at t = 0.
    pub wave_point: (f64, f64),
}

impl NemohExcitationFiles {
    /// The excitation, dimensional, in BODY axes about CO.
    pub fn read(&self) -> Result<Excitation, InputError> {
        let tables = self
            .files
            .iter()
            .map(|p| parse_force_tec(p, &read_text(p)?).map(|t| (p, t)))
            .collect::<Result<Vec<_>, _>>()?;
        let (first_path, first) = &tables[0];
        for (p, t) in &tables {
            if t.omega != first.omega {
                return Err(InputError::new(
                    p,
                    format!(
                        "has {} frequencies where {} has {}, or other ones: expected the parts of one run",
                        t.omega.len(),
                        first_path.display(),
                        first.omega.len()
                    ),
                ));
            }
            if t.beta_deg != first.beta_deg {
                return Err(InputError::new(
                    p,
                    format!(
                        "wave directions {:?}° where {} has {:?}°",
                        t.beta_deg,
                        first_path.display(),
                        first.beta_deg
                    ),
                ));
            }
        }
        if self.wave_point != (0.0, 0.0) {
            return Err(InputError::new(
                first_path,
                format!(
                    "the wave measurement point (XEFF, YEFF) is ({}, {}) m: the excitation of a run whose waves are measured off CO is not read yet (its phase reference would move with the water depth); run NEMOH with XEFF = YEFF = 0",
                    self.wave_point.0, self.wave_point.1
                ),
            ));
        }
        let bad = |e: crate::physics::PhysicsError| InputError::new(first_path, e.to_string());
        let full_turn = 2.0 * std::f64::consts::PI;
        let mut rows: Vec<(f64, Vec<ComplexVector6>)> = first
            .beta_deg
            .iter()
            .enumerate()
            .map(|(h, beta)| {
                let force = (0..first.omega.len())
                    .map(|k| {
                        let sum: ComplexVector6 = tables.iter().map(|(_, t)| t.force[h][k]).sum();
                        ComplexVector6::from_fn(|i, _| sum[i].conj() * TO_BODY[i])
                    })
                    .collect();
                ((-beta.to_radians()).rem_euclid(full_turn) + 0.0, force)
            })
            .collect();
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        if rows.windows(2).any(|w| w[1].0 - w[0].0 < 1e-9) {
            return Err(InputError::new(
                first_path,
                "two zones name the same wave direction (0° and 360°?): expected each once",
            ));
        }
        let (headings, force) = rows.into_iter().unzip();
        // The phase reference is CO already (XEFF = YEFF = 0): only the
        // moments move.
        Excitation::new(first.omega.clone(), headings, force)
            .and_then(|x| x.moved_to_co(&self.moment_point, |_| Ok(0.0)))
            .map_err(bad)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn zone(beta: f64, rows: &[(f64, f64)]) -> String {
        let mut s = format!(
            "Zone t=\"Excitation force - beta = {beta:8.3} deg\",I= {},F=POINT\n",
            rows.len()
        );
        for (w, a) in rows {
            s += &format!(" {w} {a} 0.5 0 0 {a} 0 0 0 0 0 0 0\n");
        }
        s
    }

    #[test]
    fn zones_give_headings_and_other_units_are_refused() {
        let text = format!(
            "VARIABLES=\"w (rad/s)\"\n{}{}",
            zone(0.0, &[(0.5, 1.0), (1.0, 2.0)]),
            zone(90.0, &[(0.5, 3.0), (1.0, 4.0)])
        );
        let t = parse_force_tec(Path::new("x.tec"), &text).unwrap();
        assert_eq!(t.beta_deg, vec![0.0, 90.0]);
        assert_eq!(t.force[1][1][2], Complex::new(4.0, 0.0));
        let hz = text.replace("w (rad/s)", "f (Hz)");
        let e = parse_force_tec(Path::new("x.tec"), &hz)
            .unwrap_err()
            .to_string();
        assert!(e.contains("rad/s") && e.contains("x.tec:1:"), "{e}");
        let short = format!(
            "{}{}",
            zone(0.0, &[(0.5, 1.0), (1.0, 2.0)]),
            zone(90.0, &[(0.5, 3.0)])
        );
        let e = parse_force_tec(Path::new("x.tec"), &short)
            .unwrap_err()
            .to_string();
        assert!(e.contains("beta = 90"), "{e}");
        let e = parse_force_tec(Path::new("x.tec"), " 0.5 1 2\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("before the first Zone"), "{e}");
    }

    #[test]
    fn heading_and_phase_turn_into_hydros() {
        let dir = std::env::temp_dir().join(format!("hydro-nemoh-x-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("ExcitationForce.tec");
        std::fs::write(&path, zone(90.0, &[(0.5, 1.0)])).unwrap();
        let files = NemohExcitationFiles {
            files: vec![path],
            moment_point: Vector3::zeros(),
            wave_point: (0.0, 0.0),
        };
        let x = files.read().unwrap();
        // beta 90° (towards NEMOH's +y, port) is 270° in BODY axes.
        assert!((x.headings[0] - 1.5 * std::f64::consts::PI).abs() < 1e-12);
        // Conjugated: surge keeps its sign, phase −0.5; heave turns over.
        assert!((x.force[0][0][0] - Complex::from_polar(1.0, -0.5)).norm() < 1e-12);
        assert!((x.force[0][0][2] + Complex::new(1.0, 0.0)).norm() < 1e-12);
        let off = NemohExcitationFiles {
            wave_point: (1.0, 0.0),
            ..files
        };
        assert!(off.read().unwrap_err().to_string().contains("XEFF"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
