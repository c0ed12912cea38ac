//! ShipX/VERES strip-theory output: the hydrodynamic coefficients file `.re7`
//! (version 1 or 2, as MSS `read_veres_ABC` reads it) and the run's data check
//! `.hyd` (KB and LCB), put together into dimensional data in BODY axes about CO.
//!
//! `.re7`: six title lines; ρ g; Lpp B T; LCG VCG (LCG from midships, positive
//! aft; VCG above the baseline); version 2 only: a line `-1 2`; NVEL NHEAD NFREQ
//! NDOF; the 6×6 rigid-body mass matrix; then for each speed a line starting
//! with the speed (m/s), for each heading a line with the heading (deg), and for
//! each frequency a line with ω (rad/s), the 6×6 added mass A, (version 2: an
//! additional A), damping B, (additional B), restoring C, (additional C), each
//! row by row, and a line of viscous roll damping. The matrices are in VERES
//! axes: x aft, y to starboard, z up, origin on the waterline vertically above
//! the CG (the mass matrix's off-diagonal terms are m z_g with z_g = VCG − T,
//! and no x lever); that origin is at x = −LCG from CO (midships) in BODY axes.
//! A, B and C do not depend on the heading; the 90° heading is taken (as MSS),
//! else the first.
//!
//! The `.hyd` data check gives KB and LCB, the last number on their lines:
//!
//! ```
//! use hydro::input::hydrodynamic::veres::parse_hyd;
//! use std::path::Path;
//!
//! let text = " Vertical centre of buoyancy, KB   (m) :     3.412\n Longitudinal centre of buoyancy, LCB (m) :    40.050\n";
//! assert_eq!(parse_hyd(Path::new("supply.hyd"), text).unwrap(), (3.412, 40.05));
//! let e = parse_hyd(Path::new("supply.hyd"), "KB 3.4\n").unwrap_err();
//! assert_eq!(e.to_string(), "supply.hyd: no 'LCB' line with a number found");
//! ```

use super::veres_excitation::Re8File;
use super::veres_format::{Header, Lines, read_header};
use super::{ExcitationSource, HydrodynamicRun};
use crate::input::vessel_file::schema::EnvironmentSection;
use crate::input::{InputError, finite_number, read_text};
use crate::physics::frames::{matrix_about_origin, veres_to_body};
use crate::physics::motion::periods::FrequencyTable;
use nalgebra::{Matrix6, Vector3};
use std::path::{Path, PathBuf};

/// A `.re7` read: header values and, for the chosen speed and heading, the
/// matrices per frequency (VERES axes).
#[derive(Debug, Clone, PartialEq)]
pub struct Re7 {
    pub rho: f64,
    pub g: f64,
    pub lpp: f64,
    pub breadth: f64,
    pub draught: f64,
    /// LCG from midships, positive aft (m); VCG above the baseline (m).
    pub lcg: f64,
    pub vcg: f64,
    pub mass: Matrix6<f64>,
    pub speeds: Vec<f64>,
    pub speed: f64,
    pub heading_deg: f64,
    pub omega: Vec<f64>,
    pub added_mass: Vec<Matrix6<f64>>,
    pub damping: Vec<Matrix6<f64>>,
    pub restoring: Vec<Matrix6<f64>>,
    /// Version 2's additional A, B and C per frequency (roll-damping tanks,
    /// bilge keels, the user's own), zero in version 1.
    pub additional: Vec<[Matrix6<f64>; 3]>,
    /// The viscous roll damping line per frequency: the linear part, the
    /// quadratic coefficient, and the quadratic part linearised (N·m·s).
    pub viscous_roll: Vec<Vec<f64>>,
}

/// Reads a `.re7`, keeping the speed nearest `speed` (m/s).
/// Its length is its format: the `.re7`'s header, then per speed and
/// heading its blocks of M, A, B, C and the roll line, in file order.
pub fn parse_re7(path: &Path, text: &str, speed: f64) -> Result<Re7, InputError> {
    let mut l = Lines {
        path,
        lines: text.lines().collect(),
        at: 6,
    };
    let header = read_header(&mut l, ".re7")?;
    let Header {
        rho,
        g,
        lpp,
        breadth,
        draught,
        lcg,
        vcg,
        version2,
        nvel,
        nhead,
        nfreq,
    } = header;
    let mass = l.matrix("the rigid-body mass matrix")?;
    // The parser takes finite numbers only, so plain comparisons do.
    if mass[(0, 0)] <= 0.0 {
        return Err(InputError::new(
            path,
            "the rigid-body mass matrix: expected a positive mass M11",
        ));
    }
    header.check_length(&l, 1 + if version2 { 36 } else { 18 } + 1)?;
    let mut speeds = Vec::with_capacity(nvel);
    let mut chosen: Option<(usize, Re7Block)> = None;
    for v in 0..nvel {
        let s = l.numbers(1, "the speed")?[0];
        speeds.push(s);
        let mut blocks: Vec<Re7Block> = Vec::with_capacity(nhead);
        for _ in 0..nhead {
            let heading = l.numbers(1, "the heading")?[0];
            let mut b = Re7Block {
                heading,
                omega: Vec::with_capacity(nfreq),
                added_mass: Vec::with_capacity(nfreq),
                damping: Vec::with_capacity(nfreq),
                restoring: Vec::with_capacity(nfreq),
                additional: Vec::with_capacity(nfreq),
                viscous_roll: Vec::with_capacity(nfreq),
            };
            for _ in 0..nfreq {
                let omega = l.numbers(1, "the frequency")?[0];
                let mut additional = [Matrix6::zeros(); 3];
                let a = l.matrix("the added mass A")?;
                if version2 {
                    additional[0] = l.matrix("the additional added mass")?;
                }
                let d = l.matrix("the damping B")?;
                if version2 {
                    additional[1] = l.matrix("the additional damping")?;
                }
                let c = l.matrix("the restoring C")?;
                if version2 {
                    additional[2] = l.matrix("the additional restoring")?;
                }
                let roll = l.numbers(1, "the viscous roll damping")?;
                b.omega.push(omega);
                b.added_mass.push(a);
                b.damping.push(d);
                b.restoring.push(c);
                b.additional.push(additional);
                b.viscous_roll.push(roll);
            }
            blocks.push(b);
        }
        let nearer = chosen
            .as_ref()
            .is_none_or(|(k, _)| (s - speed).abs() < (speeds[*k] - speed).abs());
        if nearer {
            let k = blocks.iter().position(|b| b.heading == 90.0).unwrap_or(0);
            chosen = Some((v, blocks.swap_remove(k)));
        }
    }
    let (k, b) = chosen.ok_or_else(|| InputError::new(path, "no speed found"))?;
    // Frequencies increasing and positive.
    if b.omega.iter().any(|&w| w <= 0.0) || b.omega.windows(2).any(|w| w[1] <= w[0]) {
        return Err(InputError::new(
            path,
            "the frequencies must be positive and increase",
        ));
    }
    Ok(Re7 {
        rho,
        g,
        lpp,
        breadth,
        draught,
        lcg,
        vcg,
        mass,
        speed: speeds[k],
        speeds,
        heading_deg: b.heading,
        omega: b.omega,
        added_mass: b.added_mass,
        damping: b.damping,
        restoring: b.restoring,
        additional: b.additional,
        viscous_roll: b.viscous_roll,
    })
}

struct Re7Block {
    heading: f64,
    omega: Vec<f64>,
    added_mass: Vec<Matrix6<f64>>,
    damping: Vec<Matrix6<f64>>,
    restoring: Vec<Matrix6<f64>>,
    additional: Vec<[Matrix6<f64>; 3]>,
    viscous_roll: Vec<Vec<f64>>,
}

/// KB (m above the baseline) and LCB (m from the aft perpendicular) of a `.hyd`
/// data check, from its `KB` and `LCB` lines (the last number on each).
pub fn parse_hyd(path: &Path, text: &str) -> Result<(f64, f64), InputError> {
    let find = |key: &str| -> Result<f64, InputError> {
        text.lines()
            .enumerate()
            .find(|(_, l)| l.contains(key))
            .and_then(|(_, l)| {
                l.split_whitespace()
                    .rev()
                    .find_map(|t| finite_number(t.trim_end_matches('*').as_bytes()))
            })
            .ok_or_else(|| InputError::new(path, format!("no '{key}' line with a number found")))
    };
    Ok((find("KB")?, find("LCB")?))
}

/// A VERES run named by a vessel file (`hydrodynamics.veres`, the `.re7`; the
/// `.hyd` beside it, same stem, gives the centre of buoyancy), at the speed
/// asked for (`hydrodynamics.speed`), which the run must have (within 1 mm/s);
/// when none is asked for, 0 m/s, or the run's one speed (with a note).
pub(crate) fn read_veres(
    vessel_path: &Path,
    re7: &str,
    asked: Option<f64>,
    env: Option<&EnvironmentSection>,
) -> Result<HydrodynamicRun, InputError> {
    let dir = crate::input::folder_of(vessel_path);
    let re7_path = dir.join(re7);
    if !re7_path.exists() {
        return Err(InputError::new(
            vessel_path,
            format!("VERES file {} does not exist", re7_path.display()),
        )
        .in_field("hydrodynamics.veres"));
    }
    let speed = asked.unwrap_or(0.0);
    let r = parse_re7(&re7_path, &read_text(&re7_path)?, speed)?;
    let only = r.speeds.len() == 1;
    if (r.speed - speed).abs() > 1e-3 && (asked.is_some() || !only) {
        let speeds: Vec<String> = r.speeds.iter().map(|s| format!("{s}")).collect();
        return Err(InputError::new(
            vessel_path,
            format!(
                "{}: the run has no speed {speed} m/s, only {} m/s: give one of them",
                re7_path.display(),
                speeds.join(", ")
            ),
        )
        .in_field("hydrodynamics.speed"));
    }
    let hyd_path: PathBuf = re7_path.with_extension("hyd");
    let (kb, lcb_from_ap) = if hyd_path.exists() {
        parse_hyd(&hyd_path, &read_text(&hyd_path)?)?
    } else {
        return Err(InputError::new(
            vessel_path,
            format!(
                "VERES data check {} does not exist: it gives the centre of buoyancy (KB, LCB)",
                hyd_path.display()
            ),
        )
        .in_field("hydrodynamics.veres"));
    };
    let lcb_range = -0.5 * r.lpp..=1.5 * r.lpp;
    if !(kb > 0.0 && kb <= r.draught && lcb_range.contains(&lcb_from_ap)) {
        return Err(InputError::new(
            &hyd_path,
            format!(
                "KB = {kb} m, LCB = {lcb_from_ap} m: expected 0 < KB ≤ T = {} m and LCB within the length (Lpp = {} m, from the aft perpendicular)",
                r.draught, r.lpp
            ),
        ));
    }
    let mut notes = Vec::new();
    if r.speeds.len() > 1 || (r.speed - speed).abs() > 1e-3 {
        notes.push(format!(
            "{}: speed {} m/s of {:?} taken",
            re7_path.display(),
            r.speed,
            r.speeds
        ));
    }
    let total = TotalCoefficients::of(&r);
    if total.has_additional {
        notes.push(format!(
            "{}: the additional added mass, damping and restoring and the linearised viscous roll damping are included, as VERES's own motions have them",
            re7_path.display()
        ));
    }
    // VERES's origin, on the waterline above the CG, from CO (midships): x = −LCG.
    let origin = Vector3::new(-r.lcg, 0.0, 0.0);
    let to_co = |m: &Matrix6<f64>| matrix_about_origin(&veres_to_body(m), &origin);
    let rho = env.and_then(|e| e.rho).unwrap_or(r.rho);
    let g = env.and_then(|e| e.g).unwrap_or(r.g);
    let mass = r.mass[(0, 0)];
    let table = FrequencyTable {
        omega: r.omega.clone(),
        added_mass: total.added_mass.iter().map(to_co).collect(),
        damping: total.damping.iter().map(to_co).collect(),
        infinite_frequency: None,
    };
    let re8_path = re7_path.with_extension("re8");
    let excitation = if re8_path.exists() {
        ExcitationSource::Veres(Re8File {
            path: re8_path,
            speed_index: r.speeds.iter().position(|&s| s == r.speed).unwrap_or(0),
            speed: r.speed,
            lcg: r.lcg,
            vcg: r.vcg,
            draught: r.draught,
        })
    } else {
        ExcitationSource::Missing(re8_path)
    };
    Ok(HydrodynamicRun {
        rho,
        g,
        mass: Some(mass),
        volume: Some(mass / r.rho),
        cg: Some(Vector3::new(-r.lcg, 0.0, r.draught - r.vcg)),
        cb: Some(Vector3::new(lcb_from_ap - r.lpp / 2.0, 0.0, r.draught - kb)),
        restoring: to_co(&total.restoring),
        rigid_body_mass: Some(to_co(&r.mass)),
        table,
        external_damping: Matrix6::zeros(),
        external_stiffness: Matrix6::zeros(),
        excitation,
        notes,
    })
}

/// A VERES run's coefficients as its own motions use them (VERES axes):
/// A + A_add, B + B_add + B_v (B_v on roll: the viscous roll line's linear
/// part and linearised quadratic part, each negative value taken as zero as
/// MSS `read_veres_ABC` does, a limit of Ikeda's method), C + C_add. The
/// additional matrices are frequency-dependent (a roll-damping tank's A_add
/// changes sign through its natural frequency): solved with them, the `.re8`
/// forces give the `.re1` motions to 1e-5; without them roll is 60 % off.
struct TotalCoefficients {
    added_mass: Vec<Matrix6<f64>>,
    damping: Vec<Matrix6<f64>>,
    restoring: Matrix6<f64>,
    has_additional: bool,
}

impl TotalCoefficients {
    fn of(r: &Re7) -> TotalCoefficients {
        let viscous = |line: &[f64]| {
            let part = |k: usize| line.get(k).copied().unwrap_or(0.0).max(0.0);
            part(0) + part(2)
        };
        let added_mass = r
            .added_mass
            .iter()
            .zip(&r.additional)
            .map(|(a, add)| a + add[0])
            .collect();
        let damping = r
            .damping
            .iter()
            .zip(&r.additional)
            .zip(&r.viscous_roll)
            .map(|((b, add), roll)| {
                let mut total = b + add[1];
                total[(3, 3)] += viscous(roll);
                total
            })
            .collect();
        let has_additional = r
            .additional
            .iter()
            .any(|add| add.iter().any(|m| m.amax() > 0.0))
            || r.viscous_roll.iter().any(|l| viscous(l) > 0.0);
        TotalCoefficients {
            added_mass,
            damping,
            restoring: r.restoring[0] + r.additional[0][2],
            has_additional,
        }
    }
}
