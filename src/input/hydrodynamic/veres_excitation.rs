//! VERES's wave excitation transfer functions, `.re8`: X(ω, β) per unit wave
//! amplitude per speed, heading and frequency, beside the `.re7` of the same
//! run (MSS `read_veres_TF` reads it, and `.re1`'s motions, the same way).
//!
//! Layout: six title lines; ρ g; Lpp B T; LCG VCG (as the `.re7`'s); NVEL
//! NHEAD NFREQ NDOF; then for each speed a line `U sinkage trim XMTN ZMTN`
//! (the motions' reference point: XMTN aft of midships, ZMTN above the
//! baseline), for each heading a line with the heading (deg), for each
//! frequency a line with ω (rad/s) and NDOF rows `DOF Re Im`.
//!
//! Conventions, found from the run's own files (tests/veres_rao.rs):
//! - axes and reference point are the `.re7`'s, x aft, y to starboard, z up,
//!   origin at (XMTN, ZMTN): solved with the `.re7`'s matrices, the forces give
//!   VERES's own `.re1` motions to 1e-5;
//! - time dependence e^{iωt} (that solve holds with +iωB, not −iωB), with the
//!   incident wave's crest at that origin at t = 0: in head and following
//!   seas the heave force's phase puts the centre of flotation where
//!   −C35/C33 does from the origin, with the deep-water wave number ω²/g;
//! - heading 0° is head seas and 90° waves travelling to starboard (the
//!   long-wave sway motion at 90° is −i along +y), so hydro's heading
//!   (the waves' travel from the bow towards starboard) is β = 180° − β_VERES.
//!
//! In BODY axes X_body = T X_veres with T = diag(−1, 1, −1, −1, 1, −1); moved
//! to CO, the moments gain r × F and the phases e^{−i k·r} (deep water: VERES's
//! files do not state the depth, and the phases above are deep water's).
//!
//! ```
//! use hydro::input::hydrodynamic::veres_excitation::parse_re8;
//! use std::path::Path;
//!
//! let text = "\
//! WAVE EXCITATION FORCE TRANSFER FUNCTIONS\n\n\n\n\n\n\
//!   1025.0  9.81\n  80.0  20.0  6.0\n  0.0  7.0\n  1  1  1  6\n\
//!   0.0  0.0  0.0  0.0  6.0\n  0.0\n  0.5\n\
//!   1  1.0  0.0\n  2  0.0  0.0\n  3  2.0  0.0\n  4  0.0  0.0\n  5  3.0  0.0\n  6  0.0  0.0\n";
//! let r = parse_re8(Path::new("run.re8"), text, 0).unwrap();
//! // Head seas (VERES 0°) are hydro's 180°; x aft and z up turn round.
//! assert!((r.excitation.headings[0] - std::f64::consts::PI).abs() < 1e-15);
//! let x = r.excitation.force[0][0];
//! assert_eq!((x[0].re, x[2].re, x[4].re), (-1.0, -2.0, 3.0));
//! ```

use super::veres_format::{Header, Lines, read_header};
use crate::input::InputError;
use crate::physics::waves::{Complex, ComplexVector6, Excitation, wave_number};
use nalgebra::Vector3;
use std::path::{Path, PathBuf};

/// T = diag(−1, 1, −1, −1, 1, −1): VERES axes (x aft, z up) to BODY axes.
const TO_BODY: [f64; 6] = [-1.0, 1.0, -1.0, -1.0, 1.0, -1.0];

/// A `.re8` read at one speed: its header and the excitation about VERES's
/// origin in BODY axes and hydro's headings (phases still referred to the
/// wave's crest at that origin).
#[derive(Debug, Clone, PartialEq)]
pub struct Re8 {
    pub rho: f64,
    pub g: f64,
    pub lpp: f64,
    pub draught: f64,
    /// The `.re7`'s LCG (m aft of midships) and VCG (m above the baseline).
    pub lcg: f64,
    pub vcg: f64,
    pub speeds: Vec<f64>,
    /// The motions' reference point of the speed read: XMTN (m aft of
    /// midships), ZMTN (m above the baseline).
    pub reference: (f64, f64),
    pub excitation: Excitation,
}

/// Reads a `.re8`, keeping the speed at `speed_index` (the `.re7`'s chosen
/// one). Every speed must have NHEAD headings of NFREQ frequencies of the
/// six DOFs, each DOF once; headings in 0°…360°, increasing.
pub fn parse_re8(path: &Path, text: &str, speed_index: usize) -> Result<Re8, InputError> {
    let mut l = Lines {
        path,
        lines: text.lines().collect(),
        at: 6,
    };
    let header = read_header(&mut l, ".re8")?;
    let Header {
        rho,
        g,
        lpp,
        draught,
        lcg,
        vcg,
        nvel,
        nhead,
        nfreq,
        ..
    } = header;
    if speed_index >= nvel {
        return Err(InputError::new(
            path,
            format!("has {nvel} speeds, fewer than the .re7 beside it"),
        ));
    }
    // An ω line and six DOF rows a frequency.
    header.check_length(&l, 7)?;
    let mut speeds = Vec::with_capacity(nvel);
    let mut kept = None;
    for v in 0..nvel {
        let speed_line = l.numbers(5, "U sinkage trim XMTN ZMTN")?;
        speeds.push(speed_line[0]);
        let block = read_speed(&mut l, nhead, nfreq)?;
        if v == speed_index {
            kept = Some(((speed_line[3], speed_line[4]), block));
        }
    }
    let (reference, (headings_deg, omega, force)) = kept.expect("speed_index < nvel");
    let (headings, force) = hydro_headings(path, &headings_deg, force)?;
    let excitation = Excitation::new(omega, headings, force)
        .map_err(|e| InputError::new(path, e.to_string()))?;
    Ok(Re8 {
        rho,
        g,
        lpp,
        draught,
        lcg,
        vcg,
        speeds,
        reference,
        excitation,
    })
}

/// One speed's headings (deg, VERES's), frequencies and X (BODY axes) per
/// heading and frequency.
type SpeedBlock = (Vec<f64>, Vec<f64>, Vec<Vec<ComplexVector6>>);

fn read_speed(l: &mut Lines, nhead: usize, nfreq: usize) -> Result<SpeedBlock, InputError> {
    let mut headings = Vec::with_capacity(nhead);
    let mut omega: Vec<f64> = Vec::with_capacity(nfreq);
    let mut force = Vec::with_capacity(nhead);
    for h in 0..nhead {
        let heading_line = l.at + 1;
        let heading = l.numbers(1, "the heading")?[0];
        if !(0.0..=360.0).contains(&heading) || headings.last().is_some_and(|&p| heading <= p) {
            return Err(InputError::new(
                l.path,
                format!("heading {heading}°: expected increasing headings in 0° … 360°"),
            )
            .at_line(heading_line));
        }
        headings.push(heading);
        let mut row = Vec::with_capacity(nfreq);
        for f in 0..nfreq {
            let line = l.at + 1;
            let w = l.numbers(1, "the frequency")?[0];
            if h == 0 {
                omega.push(w);
            } else if w != omega[f] {
                return Err(InputError::new(
                    l.path,
                    format!(
                        "frequency {w} rad/s at heading {heading}°: the first heading has {} here; every heading needs the same frequencies",
                        omega[f]
                    ),
                )
                .at_line(line));
            }
            row.push(dof_rows(l)?);
        }
        force.push(row);
    }
    Ok((headings, omega, force))
}

/// The six `DOF Re Im` rows of one frequency, each DOF once, in BODY axes.
fn dof_rows(l: &mut Lines) -> Result<ComplexVector6, InputError> {
    let mut x = ComplexVector6::zeros();
    let mut seen = [false; 6];
    for _ in 0..6 {
        let line = l.at + 1;
        let v = l.numbers(3, "a row DOF Re Im")?;
        let dof = v[0];
        if !(1.0..=6.0).contains(&dof) || dof.fract() != 0.0 || seen[dof as usize - 1] {
            return Err(InputError::new(
                l.path,
                format!("DOF {dof}: expected each of 1 … 6 once a frequency"),
            )
            .at_line(line));
        }
        let k = dof as usize - 1;
        seen[k] = true;
        x[k] = Complex::new(v[1], v[2]) * TO_BODY[k];
    }
    Ok(x)
}

/// VERES's headings (deg, 0° head seas) as hydro's (rad, 180° head seas),
/// β = 180° − β_VERES in [0, 2π), increasing, with their rows.
fn hydro_headings(
    path: &Path,
    veres_deg: &[f64],
    force: Vec<Vec<ComplexVector6>>,
) -> Result<(Vec<f64>, Vec<Vec<ComplexVector6>>), InputError> {
    let mut rows: Vec<(f64, Vec<ComplexVector6>)> = veres_deg
        .iter()
        .map(|d| (180.0 - d).rem_euclid(360.0).to_radians())
        .zip(force)
        .collect();
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    if rows.windows(2).any(|w| w[1].0 - w[0].0 < 1e-9) {
        return Err(InputError::new(
            path,
            "two headings name the same direction (0° and 360°?): expected each direction once",
        ));
    }
    Ok(rows.into_iter().unzip())
}

/// A VERES run's `.re8`, read when a command asks for it, with what of the
/// `.re7` it must agree with.
#[derive(Debug, Clone, PartialEq)]
pub struct Re8File {
    pub path: PathBuf,
    /// The `.re7`'s speed read: its place in the file and value (m/s).
    pub speed_index: usize,
    pub speed: f64,
    pub lcg: f64,
    pub vcg: f64,
    pub draught: f64,
}

impl Re8File {
    /// The excitation, dimensional, BODY axes about CO, the phases referred
    /// to the crest at CO.
    pub fn read(&self) -> Result<Excitation, InputError> {
        if self.speed != 0.0 {
            return Err(InputError::new(
                &self.path,
                format!(
                    "RAOs at a forward speed ({} m/s) need VERES's coefficients per heading at the frequency of encounter, which are not read yet: choose speed = 0",
                    self.speed
                ),
            ));
        }
        let text = crate::input::read_text(&self.path)?;
        let r = parse_re8(&self.path, &text, self.speed_index)?;
        let same = |a: f64, b: f64| (a - b).abs() <= 1e-6 * a.abs().max(b.abs()).max(1.0);
        let header_agrees =
            same(r.lcg, self.lcg) && same(r.vcg, self.vcg) && same(r.draught, self.draught);
        if !header_agrees {
            return Err(InputError::new(
                &self.path,
                format!(
                    "LCG {} m, VCG {} m, T {} m, where the .re7 has {}, {}, {}: is it from another run?",
                    r.lcg, r.vcg, r.draught, self.lcg, self.vcg, self.draught
                ),
            ));
        }
        // Other frequencies than the .re7's are met in the RAO solve
        // (`on_common_frequencies`): interpolated inside, left out outside.
        // The motions' reference point from CO in BODY axes (x forward, z
        // down); the run's own g gives the wave number its phases used.
        let (xmtn, zmtn) = r.reference;
        let origin = Vector3::new(-xmtn, 0.0, self.draught - zmtn);
        r.excitation
            .moved_to_co(&origin, |w| wave_number(w, r.g, None))
            .map_err(|e| InputError::new(&self.path, e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(rows: &str) -> String {
        format!(
            "title\n\n\n\n\n\n 1025.0 9.81\n 80.0 20.0 6.0\n 1.0 7.0\n 1 2 1 6\n 0.0 0.0 0.0 1.0 6.0\n{rows}"
        )
    }

    fn frequency(w: f64) -> String {
        format!(" {w}\n 1 1.0 0.5\n 2 2.0 0.0\n 3 3.0 0.0\n 4 4.0 0.0\n 5 5.0 0.0\n 6 6.0 0.0\n")
    }

    #[test]
    fn headings_turn_round_and_sort() {
        let text = file(&format!(
            " 0.0\n{} 90.0\n{}",
            frequency(0.5),
            frequency(0.5)
        ));
        let r = parse_re8(Path::new("t.re8"), &text, 0).unwrap();
        let deg: Vec<f64> = r
            .excitation
            .headings
            .iter()
            .map(|b| b.to_degrees())
            .collect();
        assert!((deg[0] - 90.0).abs() < 1e-12 && (deg[1] - 180.0).abs() < 1e-12);
        // Surge turns round (x aft → forward), sway keeps its sign.
        let x = r.excitation.force[1][0];
        assert_eq!(x[0], Complex::new(-1.0, -0.5));
        assert_eq!(x[1], Complex::new(2.0, 0.0));
    }

    #[test]
    fn damaged_files_are_refused_with_their_line() {
        let two = |a: &str, b: &str| file(&format!("{a}{}{b}{}", frequency(0.5), frequency(0.5)));
        let cases = [
            (
                two(" 0.0\n", " 0.0\n"),
                "t.re8:20: heading 0°: expected increasing",
            ),
            (two(" 0.0\n", " 400.0\n"), "t.re8:20: heading 400°"),
            (
                file(&format!(
                    " 0.0\n{} 90.0\n{}",
                    frequency(0.5),
                    frequency(0.6)
                )),
                "t.re8:21: frequency 0.6 rad/s at heading 90°",
            ),
            (
                file(&format!(
                    " 0.0\n{} 90.0\n{}",
                    frequency(0.5).replace(" 2 2.0", " 1 2.0"),
                    frequency(0.5)
                )),
                "t.re8:15: DOF 1: expected each of 1 … 6 once",
            ),
            (
                file(&format!(
                    " 0.0\n{} 90.0\n{}",
                    frequency(0.5).replace("3.0 0.0", "NaN 0.0"),
                    frequency(0.5)
                )),
                "t.re8:16: a row DOF Re Im: expected finite numbers",
            ),
            (
                file(" 0.0\n"),
                "t.re8: file ends early: 1 speeds × 2 headings",
            ),
            (
                file("").replace(" 1 2 1 6", " 1 2 1 3"),
                "t.re8:10: NDOF = 3: expected 6",
            ),
            (
                file("").replace(" 1 2 1 6", " 1 99999999 1 6"),
                "t.re8:10: NHEAD = 99999999: expected a whole number",
            ),
        ];
        for (text, expected) in cases {
            let e = parse_re8(Path::new("t.re8"), &text, 0)
                .unwrap_err()
                .to_string();
            assert!(e.starts_with(expected), "{e}\n  expected {expected}");
        }
    }

    #[test]
    fn windows_line_ends_read_the_same() {
        let text = file(&format!(
            " 0.0\n{} 90.0\n{}",
            frequency(0.5),
            frequency(0.5)
        ));
        let crlf = text.replace('\n', "\r\n");
        assert_eq!(
            parse_re8(Path::new("t.re8"), &text, 0).unwrap(),
            parse_re8(Path::new("t.re8"), &crlf, 0).unwrap()
        );
    }
}
