//! NEMOH (v2 and v3) result folders: `Nemoh.cal` (ρ, g, the bodies and the
//! point the rotations are about), the hydrostatic stiffness `Mechanics/Kh.dat`
//! (v3) or `Mesh/KH.dat` (v2), the inertia `Mechanics/Inertia.dat` (6×6, v3) or
//! `Mesh/Inertia_hull.dat` (3×3, v2, the mass then ρ∇), `Mesh/Hydrostatics.dat`
//! (centres of buoyancy and gravity, displacement), and the radiation
//! coefficients `Results/RadiationCoefficients.tec` (a zone per body DOF k, a
//! row per ω: ω, then A_jk, B_jk for j = 1…6). NEMOH's axes have z up and y
//! to port (as WAMIT's), its origin on the free surface; its matrices are about
//! the point the rotations of `Nemoh.cal` are about. They are turned into BODY
//! axes about CO: X = H(r)ᵀ T X T H(r), T = diag(1, −1, −1, 1, −1, −1), r that
//! point in BODY axes.
//!
//! NEMOH's 6 × 6 files (`Kh.dat`, `Inertia.dat`) are six rows of six numbers:
//!
//! ```
//! use hydro::input::hydrodynamic::nemoh::parse_matrix6;
//! use std::path::Path;
//!
//! let mut text = String::new();
//! for i in 0..6 {
//!     let row: Vec<String> = (0..6).map(|j| format!("{:e}", if i == j { (i + 1) as f64 } else { 0.0 })).collect();
//!     text += &(row.join("  ") + "\n");
//! }
//! let m = parse_matrix6(Path::new("Kh.dat"), &text).unwrap();
//! assert_eq!(m[(2, 2)], 3.0);
//! assert!(parse_matrix6(Path::new("Kh.dat"), "1 2 3\n").is_err());
//! ```

use super::HydrodynamicRun;
use super::nemoh_excitation::NemohExcitationFiles;
use crate::input::file_access::find_like_windows;
use crate::input::vessel_file::schema::EnvironmentSection;
use crate::input::{InputError, finite_number, read_text};
use crate::physics::frames::{matrix_about_origin, wamit_point_to_body, wamit_to_body};
use crate::physics::motion::periods::FrequencyTable;
use nalgebra::{Matrix3, Matrix6, Vector3};
use std::path::{Path, PathBuf};

/// The numbers of a line, or the line's number on a token that is not one.
fn numbers(path: &Path, n: usize, line: &str) -> Result<Vec<f64>, InputError> {
    line.split_whitespace()
        .map(|t| finite_number(t.as_bytes()))
        .collect::<Option<Vec<f64>>>()
        .ok_or_else(|| InputError::new(path, "expected finite numbers").at_line(n))
}

/// The leading numbers of a line (NEMOH puts comments after them).
fn leading(line: &str) -> Vec<f64> {
    line.split_whitespace()
        .map_while(|t| finite_number(t.as_bytes()))
        .collect()
}

/// What `Nemoh.cal` says: ρ, g, the wave measurement point (the incident
/// wave's crest at t = 0), the number of bodies, and body 1's point of
/// rotation (NEMOH axes), which its moments are taken about too.
#[derive(Debug, Clone, PartialEq)]
pub struct NemohCal {
    pub rho: f64,
    pub g: f64,
    /// XEFF, YEFF (m, NEMOH axes).
    pub wave_point: (f64, f64),
    pub bodies: usize,
    pub rotation_point: Vector3<f64>,
}

pub fn parse_nemoh_cal(path: &Path, text: &str) -> Result<NemohCal, InputError> {
    let lines: Vec<&str> = text.lines().collect();
    let value = |k: usize, what: &str| -> Result<f64, InputError> {
        lines
            .get(k)
            .and_then(|l| leading(l).first().copied())
            .ok_or_else(|| InputError::new(path, format!("expected {what}")).at_line(k + 1))
    };
    let rho = value(1, "RHO (kg/m³)")?;
    let g = value(2, "G (m/s²)")?;
    for (v, what, k) in [(rho, "RHO", 2), (g, "G", 3)] {
        if v <= 0.0 {
            return Err(
                InputError::new(path, format!("{what} = {v}: expected a positive number"))
                    .at_line(k),
            );
        }
    }
    let bodies = value(6, "the number of bodies")?;
    if !(bodies >= 1.0 && bodies.fract() == 0.0 && bodies <= 100.0) {
        return Err(InputError::new(
            path,
            format!("{bodies} bodies: expected a whole number 1 … 100"),
        )
        .at_line(7));
    }
    // Body 1: mesh, points/panels, the DOF count, then one line a DOF:
    // type (1 translation, 2 rotation), direction, point.
    let ndof = value(10, "body 1's number of degrees of freedom")?;
    if !(1.0..=6.0).contains(&ndof) || ndof.fract() != 0.0 {
        return Err(
            InputError::new(path, format!("{ndof} degrees of freedom: expected 1 … 6")).at_line(11),
        );
    }
    let wave_point = lines.get(4).map(|l| leading(l)).unwrap_or_default();
    if wave_point.len() < 2 {
        return Err(InputError::new(
            path,
            "expected XEFF and YEFF (the wave measurement point, m)",
        )
        .at_line(5));
    }
    let mut point: Option<Vector3<f64>> = None;
    let rotations = rotation_points(path, &lines, 11, ndof as usize, "degree of freedom")?;
    // The generalised forces follow the DOFs: their count, then one line each
    // in the same form; their moments are about their own point.
    let nforces = 11 + ndof as usize;
    let forces = value(nforces, "body 1's number of generalised forces")?;
    if !(0.0..=6.0).contains(&forces) || forces.fract() != 0.0 {
        return Err(
            InputError::new(path, format!("{forces} generalised forces: expected 0 … 6"))
                .at_line(nforces + 1),
        );
    }
    let moments = rotation_points(path, &lines, nforces + 1, forces as usize, "force")?;
    for (k, p) in rotations.into_iter().chain(moments) {
        if let Some(q) = point
            && (q - p).norm() > 1e-9
        {
            return Err(InputError::new(
                path,
                "the rotations and moments are about different points: hydro needs one",
            )
            .at_line(k + 1));
        }
        point = Some(p);
    }
    Ok(NemohCal {
        rho,
        g,
        wave_point: (wave_point[0], wave_point[1]),
        bodies: bodies as usize,
        rotation_point: point.unwrap_or_else(Vector3::zeros),
    })
}

/// The points (NEMOH axes) of the `n` lines from line `first` (0-based) that
/// are rotations or moments (type 2), with their line's index: each line is
/// type (1 translation or force, 2 rotation or moment), direction, point.
fn rotation_points(
    path: &Path,
    lines: &[&str],
    first: usize,
    n: usize,
    what: &str,
) -> Result<Vec<(usize, Vector3<f64>)>, InputError> {
    let mut points = Vec::new();
    for k in first..first + n {
        let v = lines.get(k).map(|l| leading(l)).unwrap_or_default();
        if v.len() < 7 {
            return Err(InputError::new(
                path,
                format!("a {what}: expected type, direction and point (7 numbers)"),
            )
            .at_line(k + 1));
        }
        if v[0] == 2.0 {
            points.push((k, Vector3::new(v[4], v[5], v[6])));
        }
    }
    Ok(points)
}

/// A matrix of `n` rows of `n` numbers at the start of a file.
fn square<const N: usize>(path: &Path, text: &str) -> Result<[[f64; N]; N], InputError> {
    let mut m = [[0.0; N]; N];
    let mut rows = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    for row in m.iter_mut() {
        let (n, line) = rows.next().ok_or_else(|| {
            InputError::new(
                path,
                format!("file ends early: expected {N} rows of {N} numbers"),
            )
        })?;
        let v = numbers(path, n + 1, line)?;
        if v.len() < N {
            return Err(
                InputError::new(path, format!("expected {N} numbers, found {}", v.len()))
                    .at_line(n + 1),
            );
        }
        row.copy_from_slice(&v[..N]);
    }
    Ok(m)
}

pub fn parse_matrix6(path: &Path, text: &str) -> Result<Matrix6<f64>, InputError> {
    let m = square::<6>(path, text)?;
    Ok(Matrix6::from_fn(|i, j| m[i][j]))
}

/// `Mesh/Hydrostatics.dat`: the centre of buoyancy (XF, YF, ZF), of gravity
/// (XG, YG, ZG) and the displacement (m³).
pub fn parse_hydrostatics(
    path: &Path,
    text: &str,
) -> Result<(Vector3<f64>, Vector3<f64>, f64), InputError> {
    // A line `XF =  -0.000 - XG =   0.000`: the numbers after each `=`.
    let pair = |key: &str| -> Result<(f64, f64), InputError> {
        let (n, line) = text
            .lines()
            .enumerate()
            .find(|(_, l)| l.trim_start().starts_with(key))
            .ok_or_else(|| InputError::new(path, format!("no '{key} =' line found")))?;
        let v: Vec<f64> = line
            .split('=')
            .skip(1)
            .filter_map(|part| {
                part.split_whitespace()
                    .next()
                    .and_then(|t| finite_number(t.as_bytes()))
            })
            .collect();
        if v.len() < 2 {
            return Err(InputError::new(path, format!("{key}: expected two values")).at_line(n + 1));
        }
        Ok((v[0], v[1]))
    };
    let (xf, xg) = pair("XF")?;
    let (yf, yg) = pair("YF")?;
    let (zf, zg) = pair("ZF")?;
    let (n, line) = text
        .lines()
        .enumerate()
        .find(|(_, l)| l.trim_start().starts_with("Displacement"))
        .ok_or_else(|| InputError::new(path, "no 'Displacement =' line found"))?;
    let volume = line
        .split('=')
        .nth(1)
        .and_then(|p| p.split_whitespace().next())
        .and_then(|t| finite_number(t.as_bytes()))
        .filter(|&v| v > 0.0)
        .ok_or_else(|| {
            InputError::new(path, "Displacement: expected a positive volume (m³)").at_line(n + 1)
        })?;
    Ok((Vector3::new(xf, yf, zf), Vector3::new(xg, yg, zg), volume))
}

/// `RadiationCoefficients.tec`: ω and A, B (NEMOH axes) per frequency.
pub fn parse_radiation(path: &Path, text: &str) -> Result<FrequencyTable, InputError> {
    let mut zones: Vec<Vec<(f64, [f64; 12])>> = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let t = line.trim_start();
        if t.starts_with("Zone") {
            zones.push(Vec::new());
            continue;
        }
        if t.is_empty() || t.starts_with("VARIABLES") || t.starts_with('"') {
            continue;
        }
        let Some(zone) = zones.last_mut() else {
            return Err(InputError::new(path, "numbers before the first Zone").at_line(n + 1));
        };
        let v = numbers(path, n + 1, line)?;
        if v.len() < 13 {
            return Err(InputError::new(
                path,
                format!("expected ω and 12 coefficients, found {} numbers", v.len()),
            )
            .at_line(n + 1));
        }
        let mut ab = [0.0; 12];
        ab.copy_from_slice(&v[1..13]);
        zone.push((v[0], ab));
    }
    if zones.len() != 6 {
        return Err(InputError::new(
            path,
            format!(
                "{} zones: expected 6 (one body, six degrees of freedom)",
                zones.len()
            ),
        ));
    }
    let omega: Vec<f64> = zones[0].iter().map(|r| r.0).collect();
    if omega.is_empty()
        || zones
            .iter()
            .any(|z| z.len() != omega.len() || z.iter().zip(&omega).any(|(r, w)| r.0 != *w))
    {
        return Err(InputError::new(
            path,
            "the zones do not list the same frequencies",
        ));
    }
    if omega.iter().any(|&w| w <= 0.0) || omega.windows(2).any(|w| w[1] <= w[0]) {
        return Err(InputError::new(
            path,
            "the frequencies must be positive and increase",
        ));
    }
    let mut added_mass = vec![Matrix6::zeros(); omega.len()];
    let mut damping = vec![Matrix6::zeros(); omega.len()];
    for (k, zone) in zones.iter().enumerate() {
        for (f, (_, ab)) in zone.iter().enumerate() {
            for j in 0..6 {
                added_mass[f][(j, k)] = ab[2 * j];
                damping[f][(j, k)] = ab[2 * j + 1];
            }
        }
    }
    Ok(FrequencyTable {
        omega,
        added_mass,
        damping,
        infinite_frequency: None,
    })
}

/// A NEMOH result folder named by a vessel file (`hydrodynamics.nemoh`).
pub(crate) fn read_nemoh(
    vessel_path: &Path,
    folder: &str,
    env: Option<&EnvironmentSection>,
) -> Result<HydrodynamicRun, InputError> {
    let dir = crate::input::folder_of(vessel_path).join(folder);
    // NEMOH's own file names, found as Windows finds them (a run made there
    // may have `mesh/` and `results/`).
    let find = |names: &[&str]| -> Option<PathBuf> {
        names.iter().find_map(|n| find_like_windows(&dir, n))
    };
    let first = |names: &[&str]| -> Result<PathBuf, InputError> {
        find(names).ok_or_else(|| {
            InputError::new(
                vessel_path,
                format!(
                    "NEMOH folder {}: none of {} exists",
                    dir.display(),
                    names.join(", ")
                ),
            )
            .in_field("hydrodynamics.nemoh")
        })
    };
    let read = |p: &PathBuf| read_text(p).map(|t| (p.clone(), t));
    let (cal_path, cal_text) = read(&first(&["Nemoh.cal"])?)?;
    let cal = parse_nemoh_cal(&cal_path, &cal_text)?;
    if cal.bodies != 1 {
        return Err(InputError::new(
            &cal_path,
            format!("{} bodies: hydro reads one-body NEMOH runs", cal.bodies),
        ));
    }
    let (kh_path, kh_text) = read(&first(&["Mechanics/Kh.dat", "Mesh/KH.dat"])?)?;
    let stiffness = parse_matrix6(&kh_path, &kh_text)?;
    let (hs_path, hs_text) = read(&first(&["Mesh/Hydrostatics.dat"])?)?;
    let (cb, cg, volume) = parse_hydrostatics(&hs_path, &hs_text)?;
    let rho = env.and_then(|e| e.rho).unwrap_or(cal.rho);
    let g = env.and_then(|e| e.g).unwrap_or(cal.g);
    let point = wamit_point_to_body(&cal.rotation_point);
    // Without an inertia file (a v2.3 run may have none), the mass is ρ∇ and
    // the inertia comes from the vessel file's [inertia].
    let parts = NemohParts {
        dir: &dir,
        rho,
        g,
        volume,
        cg,
        cb,
        stiffness: &stiffness,
        point: &point,
        tec: read(&first(&["Results/RadiationCoefficients.tec"])?)?,
        excitation: excitation_files(&dir, &find),
        wave_point: cal.wave_point,
    };
    let Some(inertia_path) = find(&["Mechanics/Inertia.dat", "Mesh/Inertia_hull.dat"]) else {
        return run_of(parts, None);
    };
    let (ip, it) = read(&inertia_path)?;
    let is_v3 = inertia_path
        .file_name()
        .and_then(|n| n.to_str())
        .is_some_and(|n| n.eq_ignore_ascii_case("Inertia.dat"));
    let mass_matrix = if is_v3 {
        parse_matrix6(&ip, &it)?
    } else {
        // v2: the 3×3 inertia about the CG, the mass ρ∇.
        let i = square::<3>(&ip, &it)?;
        let mut m = Matrix6::zeros();
        let mass = cal.rho * volume;
        for k in 0..3 {
            m[(k, k)] = mass;
        }
        m.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&Matrix3::from_fn(|r, c| i[r][c]));
        m
    };
    let mass = mass_matrix[(0, 0)];
    if mass <= 0.0 {
        return Err(InputError::new(
            &ip,
            "expected a positive mass in the first row",
        ));
    }
    run_of(parts, Some((mass, mass_matrix)))
}

/// What a NEMOH run's files give beside its inertia.
struct NemohParts<'a> {
    dir: &'a Path,
    rho: f64,
    g: f64,
    volume: f64,
    cg: nalgebra::Vector3<f64>,
    cb: nalgebra::Vector3<f64>,
    stiffness: &'a Matrix6<f64>,
    point: &'a nalgebra::Vector3<f64>,
    tec: (PathBuf, String),
    /// `ExcitationForce.tec`, or its two parts; else why there is none.
    excitation: Result<Vec<PathBuf>, String>,
    wave_point: (f64, f64),
}

/// The files a NEMOH run's excitation is in: `Results/ExcitationForce.tec`,
/// else `Results/DiffractionForce.tec` and `Results/FKForce.tec` (their sum),
/// else why the run has none.
fn excitation_files(
    dir: &Path,
    find: &dyn Fn(&[&str]) -> Option<PathBuf>,
) -> Result<Vec<PathBuf>, String> {
    if let Some(p) = find(&["Results/ExcitationForce.tec"]) {
        return Ok(vec![p]);
    }
    match (
        find(&["Results/DiffractionForce.tec"]),
        find(&["Results/FKForce.tec"]),
    ) {
        (Some(d), Some(f)) => Ok(vec![d, f]),
        _ => Err(format!(
            "NEMOH folder {} has no Results/ExcitationForce.tec (nor both DiffractionForce.tec and FKForce.tec)",
            dir.display()
        )),
    }
}

/// The run in BODY axes about CO, with its mass and mass matrix (NEMOH's
/// axes, about the point of rotation); without an inertia file
/// (`Mechanics/Inertia.dat`, `Mesh/Inertia_hull.dat`: a v2.3 run may have
/// none) the mass is ρ∇ and no mass matrix is given, so that the vessel
/// file's `[inertia]` gives it (or its absence is refused, naming it).
fn run_of(
    parts: NemohParts,
    inertia: Option<(f64, Matrix6<f64>)>,
) -> Result<HydrodynamicRun, InputError> {
    let radiation = parse_radiation(&parts.tec.0, &parts.tec.1)?;
    let to_co = |m: &Matrix6<f64>| matrix_about_origin(&wamit_to_body(m), parts.point);
    let notes = match inertia {
        Some(_) => Vec::new(),
        None => vec![format!(
            "{}: no inertia file (Mechanics/Inertia.dat, Mesh/Inertia_hull.dat): the mass is ρ∇ and the inertia is the vessel file's [inertia]",
            parts.dir.display()
        )],
    };
    Ok(HydrodynamicRun {
        rho: parts.rho,
        g: parts.g,
        mass: Some(inertia.map_or(parts.rho * parts.volume, |i| i.0)),
        volume: Some(parts.volume),
        cg: Some(wamit_point_to_body(&parts.cg)),
        cb: Some(wamit_point_to_body(&parts.cb)),
        restoring: to_co(parts.stiffness),
        rigid_body_mass: inertia.map(|i| to_co(&i.1)),
        table: FrequencyTable {
            omega: radiation.omega.clone(),
            added_mass: radiation.added_mass.iter().map(to_co).collect(),
            damping: radiation.damping.iter().map(to_co).collect(),
            infinite_frequency: radiation.infinite_frequency.as_ref().map(to_co),
        },
        external_damping: Matrix6::zeros(),
        external_stiffness: Matrix6::zeros(),
        excitation: match parts.excitation {
            Ok(files) => super::ExcitationSource::Nemoh(NemohExcitationFiles {
                files,
                moment_point: *parts.point,
                wave_point: parts.wave_point,
            }),
            Err(why) => super::ExcitationSource::Absent(why),
        },
        notes,
    })
}
