//! clap value parsers for the command line's numbers: each refuses what no
//! run can use (NaN, ±inf, a heave of 1e308 m, a gravity of 0) in clap's one
//! line, naming the option, before any work is done. The bounds are wide:
//! they stop numbers that would overflow, not unusual cases.

/// Degrees from the command line to radians, refusing non-finite input.
pub fn radians(name: &str, degrees: f64) -> anyhow::Result<f64> {
    anyhow::ensure!(
        degrees.is_finite(),
        "--{name}: expected a finite angle in degrees, got {degrees}"
    );
    Ok(degrees.to_radians())
}

/// A mass typed on the command line: kg as every file and option takes it,
/// or tonnes with `t` written after the number (`6000t`); `kg` may be
/// written too. The one mass unit of the README's table of units.
pub fn parse_mass(option: &str, text: &str) -> anyhow::Result<f64> {
    let kg = mass_in_kg(text)
        .filter(|m| (MASS_RANGE_KG.0..=MASS_RANGE_KG.1).contains(m))
        .ok_or_else(|| {
            anyhow::anyhow!(
                "{option}: expected a mass in kg from 1e-3 to 1e12, or in tonnes with `t` written (6000t), got '{}'",
                cut(text)
            )
        })?;
    Ok(kg)
}

/// [`parse_mass`] as a clap value parser (its error is clap's one line).
pub fn mass_value(text: &str) -> Result<f64, String> {
    mass_in_kg(text)
        .filter(|m| (MASS_RANGE_KG.0..=MASS_RANGE_KG.1).contains(m))
        .ok_or_else(|| {
            "expected a mass in kg from 1e-3 to 1e12, or in tonnes with `t` written (6000t)"
                .to_string()
        })
}

/// Masses a body can have: a model of a gram to ten times the largest ship.
const MASS_RANGE_KG: (f64, f64) = (1e-3, 1e12);

pub(crate) fn mass_in_kg(text: &str) -> Option<f64> {
    let t = text.trim();
    let (number, scale) = if let Some(n) = t.strip_suffix("kg") {
        (n, 1.0)
    } else if let Some(n) = t.strip_suffix('t') {
        (n, 1000.0)
    } else {
        (t, 1.0)
    };
    let v = number.trim().parse::<f64>().ok()? * scale;
    v.is_finite().then_some(v)
}

/// An echoed value cut to 60 characters.
pub fn cut(text: &str) -> String {
    if text.chars().count() <= 60 {
        return text.to_string();
    }
    format!("{}…", text.chars().take(60).collect::<String>())
}

/// [`values::numbers`] for option `--{option}`, its error named by it.
fn option_numbers(option: &str, text: &str, count: usize, what: &str) -> anyhow::Result<Vec<f64>> {
    numbers(text, count, what).map_err(|e| anyhow::anyhow!("--{option}: {e}"))
}

/// `--quaternion q0,q1,q2,q3` (scalar first) as a rotation matrix: within
/// 1e-3 of unit length it is normalised (with a note), else refused.
pub fn quaternion_rotation(text: &str) -> anyhow::Result<nalgebra::Matrix3<f64>> {
    let q = option_numbers("quaternion", text, 4, "q0,q1,q2,q3")?;
    let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    anyhow::ensure!(
        (norm - 1.0).abs() <= 1e-3,
        "--quaternion: |q| = {norm}: expected a unit quaternion (within 1e-3 of 1, which is normalised)"
    );
    if (norm - 1.0).abs() > 1e-12 {
        super::note_line(&format!("--quaternion: |q| = {norm}; normalised to 1"));
    }
    let q = [q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm];
    Ok(hydro::physics::frames::rotation_from_quaternion(&q))
}

/// `--rotation R11,…,R33` (row by row): orthonormal with det 1 to 1e-6.
pub fn rotation_matrix_option(text: &str) -> anyhow::Result<nalgebra::Matrix3<f64>> {
    let v = option_numbers("rotation", text, 9, "R11,R12,…,R33 row by row")?;
    let r = nalgebra::Matrix3::from_row_slice(&v);
    let orthogonality = (r * r.transpose() - nalgebra::Matrix3::identity()).amax();
    anyhow::ensure!(
        orthogonality <= 1e-6 && (r.determinant() - 1.0).abs() <= 1e-6,
        "--rotation: expected a rotation (R Rᵀ = I and det R = 1 to 1e-6), got |R Rᵀ − I| = {orthogonality:e}, det R = {}",
        r.determinant()
    );
    Ok(r)
}

/// A finite number.
pub fn finite(text: &str) -> Result<f64, String> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| "expected a number".to_string())?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err("expected a finite number".into())
    }
}

fn within(text: &str, lo: f64, hi: f64, what: &str) -> Result<f64, String> {
    let v = finite(text)?;
    if (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(format!("expected {what}"))
    }
}

/// A length or position in metres: no vessel reaches 100 km.
pub fn metres(text: &str) -> Result<f64, String> {
    within(text, -1e5, 1e5, "a length in metres within ±100 km")
}

/// An angle in degrees, within a turn either way.
pub fn degrees(text: &str) -> Result<f64, String> {
    within(text, -360.0, 360.0, "an angle in degrees within ±360")
}

/// A number ≥ 0 (a minimum GM, a damping coefficient).
pub fn non_negative(text: &str) -> Result<f64, String> {
    within(text, 0.0, 1e30, "a number ≥ 0")
}

/// A number > 0 and finite (a wave height, a wind speed, a spectrum's A).
pub fn positive(text: &str) -> Result<f64, String> {
    let v = within(text, f64::MIN_POSITIVE, 1e30, "a positive number")?;
    Ok(v)
}

/// A sea's significant wave height in metres (the library's range).
pub fn wave_height(text: &str) -> Result<f64, String> {
    let (lo, hi) = hydro::physics::waves::spectrum::WAVE_HEIGHT_RANGE;
    within(text, lo, hi, &format!("a wave height from {lo} to {hi} m"))
}

/// A sea's period in seconds (the library's range).
pub fn wave_period(text: &str) -> Result<f64, String> {
    let (lo, hi) = hydro::physics::waves::spectrum::WAVE_PERIOD_RANGE;
    within(text, lo, hi, &format!("a wave period from {lo} to {hi} s"))
}

/// A wind speed in m/s (the library's range).
pub fn wind_speed(text: &str) -> Result<f64, String> {
    let (lo, hi) = hydro::physics::waves::spectrum::WIND_SPEED_RANGE;
    within(text, lo, hi, &format!("a wind speed from {lo} to {hi} m/s"))
}

/// A fetch in metres (the library's range).
pub fn fetch(text: &str) -> Result<f64, String> {
    let (lo, hi) = hydro::physics::waves::spectrum::FETCH_RANGE;
    within(text, lo, hi, &format!("a fetch from {lo} to {hi} m"))
}

/// A frequency in rad/s: a hull's are between 0.001 and 100.
pub fn frequency(text: &str) -> Result<f64, String> {
    within(text, 1e-6, 1e4, "a frequency in rad/s from 1e-6 to 1e4")
}

/// A cos-2s spreading exponent s (1 broad, 15 or more for swell).
pub fn spreading(text: &str) -> Result<f64, String> {
    use hydro::physics::waves::spreading::LARGEST_S;
    within(
        text,
        f64::MIN_POSITIVE,
        LARGEST_S,
        &format!("a cos-2s exponent s above 0 and at most {LARGEST_S}"),
    )
}

/// A wave heading in degrees from −360 to 360, as radians in [0, 2π).
pub fn heading(text: &str) -> Result<f64, String> {
    let degrees = within(text, -360.0, 360.0, "a heading in degrees from -360 to 360")?;
    // + 0.0: −0° is 0°.
    Ok(degrees.to_radians().rem_euclid(2.0 * std::f64::consts::PI) + 0.0)
}

/// A duration: seconds, or a number with `s`, `min` or `h` (`3h`), up to a year.
pub fn duration(text: &str) -> Result<f64, String> {
    let t = text.trim();
    let (number, scale) = [("min", 60.0), ("h", 3600.0), ("s", 1.0)]
        .iter()
        .find_map(|(unit, scale)| t.strip_suffix(unit).map(|n| (n, *scale)))
        .unwrap_or((t, 1.0));
    let seconds = finite(number.trim()).map_err(|_| {
        format!(
            "expected a duration (seconds, or 3h, 20min), got '{}'",
            super::cut(text)
        )
    })? * scale;
    if seconds > 0.0 && seconds <= 3.2e7 {
        Ok(seconds)
    } else {
        Err(format!(
            "expected a duration > 0 and at most a year, got '{}'",
            super::cut(text)
        ))
    }
}

/// A time in seconds, up to a year.
pub fn seconds(text: &str) -> Result<f64, String> {
    let v = within(
        text,
        0.0,
        3.2e7,
        "a time in seconds, > 0 and at most a year",
    )?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err("expected a time in seconds > 0".into())
    }
}

/// An integrator's relative tolerance, below 0.01.
pub fn integration_tolerance(text: &str) -> Result<f64, String> {
    within(
        text,
        1e-15,
        0.0099,
        "a relative tolerance from 1e-15 to below 0.01",
    )
}

/// The memory of a Cummins run, s: up to an hour.
pub fn memory(text: &str) -> Result<f64, String> {
    let v = within(text, 0.0, 3600.0, "a positive time up to 3600 s")?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err("expected a positive time up to 3600 s".into())
    }
}

/// A damping ratio ζ: ≥ 0, critically damped at 1.
pub fn damping_ratio(text: &str) -> Result<f64, String> {
    within(text, 0.0, 100.0, "a damping ratio from 0 to 100")
}

/// The density of water, kg/m³, judged as a vessel file's is.
pub fn water_density(text: &str) -> Result<f64, String> {
    use hydro::physics::plausibility::{Verdict, water_density_verdict};
    let v = finite(text)?;
    match water_density_verdict(v) {
        Verdict::Refuse(why) => Err(why),
        _ => Ok(v),
    }
}

/// The acceleration of gravity, m/s²: 9.78–9.83 on Earth; 1 to 100 taken.
pub fn gravity(text: &str) -> Result<f64, String> {
    within(
        text,
        1.0,
        100.0,
        "gravity in m/s² from 1 to 100 (9.81 on Earth)",
    )
}

/// `--force DOF:AMPLITUDE:OMEGA`: a harmonic force (N) or moment (N·m) on
/// one DOF, τ = F sin ωt.
pub use hydro::physics::motion::time_domain::HarmonicForce;

/// `count` finite numbers separated by commas (`what` names them, with their
/// units: "X,Y,Z in metres"): the one parser of every comma list option.
pub fn numbers(text: &str, count: usize, what: &str) -> Result<Vec<f64>, String> {
    let values: Option<Vec<f64>> = text
        .split(',')
        .map(|s| s.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect();
    match values {
        Some(v) if v.len() == count => Ok(v),
        _ => Err(format!(
            "expected {what} ({count} finite numbers), got '{}'",
            super::cut(text)
        )),
    }
}

/// A point X,Y,Z in metres, BODY axes.
pub fn point(text: &str) -> Result<nalgebra::Vector3<f64>, String> {
    let v = numbers(text, 3, "X,Y,Z in metres")?;
    Ok(nalgebra::Vector3::new(v[0], v[1], v[2]))
}

/// `--about`: the point a WAMIT run's files are written about.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ReferencePoint {
    /// CO, on the waterline: hydro's own reference.
    Co,
    /// The vessel's centre of gravity (what WEC-Sim expects).
    Cg,
    /// X,Y,Z in metres from CO, BODY axes.
    At(nalgebra::Vector3<f64>),
}

impl ReferencePoint {
    /// The point from CO, BODY axes (m).
    pub fn position(self, centre_of_gravity: &nalgebra::Vector3<f64>) -> nalgebra::Vector3<f64> {
        match self {
            ReferencePoint::Co => nalgebra::Vector3::zeros(),
            ReferencePoint::Cg => *centre_of_gravity,
            ReferencePoint::At(p) => p,
        }
    }
}

/// `--about co|cg|X,Y,Z`, each coordinate within ±100 km.
pub fn reference_point(text: &str) -> Result<ReferencePoint, String> {
    match text.trim().to_ascii_lowercase().as_str() {
        "co" => Ok(ReferencePoint::Co),
        "cg" => Ok(ReferencePoint::Cg),
        _ => {
            let p = point(text).map_err(|e| format!("{e}, or co, or cg"))?;
            if p.amax() > 1e5 {
                return Err(format!(
                    "expected a point within 100 km of CO, got '{}'",
                    super::cut(text)
                ));
            }
            Ok(ReferencePoint::At(p))
        }
    }
}

pub fn harmonic_force(text: &str) -> Result<HarmonicForce, String> {
    use hydro::physics::motion::periods::DOF_NAMES;
    let parts: Vec<&str> = text.split(':').collect();
    let [dof, amplitude, omega] = parts[..] else {
        return Err("expected DOF:AMPLITUDE:OMEGA, e.g. heave:1e6:0.6".into());
    };
    let dof = DOF_NAMES
        .iter()
        .position(|n| n.eq_ignore_ascii_case(dof.trim()))
        .ok_or_else(|| format!("expected a DOF, one of {}", DOF_NAMES.join(", ")))?;
    let amplitude = within(amplitude, -1e13, 1e13, "an amplitude within ±1e13 N (N·m)")
        .map_err(|e| format!("AMPLITUDE: {e}"))?;
    let omega = frequency(omega).map_err(|e| format!("OMEGA: {e}"))?;
    Ok(HarmonicForce {
        dof,
        amplitude,
        omega,
    })
}

/// `--waves FAMILY:…:HEADING`: a long-crested sea of a spectrum family and
/// its heading (deg): `jonswap:HS:TP:HEADING[:GAMMA]` (γ DNV's unless
/// given), `modified-pm:HS:TP:HEADING`, `torsethaugen:HS:TP:HEADING`,
/// `pm:WIND:HEADING` (Pierson–Moskowitz by the wind at 19.5 m) and
/// `jonswap-fetch:WIND:FETCH:HEADING` (the wind at 10 m, the fetch in m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveSea {
    pub spectrum: hydro::physics::waves::spectrum::Spectrum,
    /// β (rad) in [0, 2π).
    pub heading: f64,
}

pub fn wave_sea(text: &str) -> Result<WaveSea, String> {
    use hydro::physics::waves::spectrum::{Period, Spectrum};
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    let usage = "expected FAMILY:…:HEADING: jonswap:HS:TP:HEADING[:GAMMA], modified-pm:HS:TP:HEADING, torsethaugen:HS:TP:HEADING, pm:WIND:HEADING or jonswap-fetch:WIND:FETCH:HEADING";
    let Some((family, numbers)) = parts.split_first() else {
        return Err(usage.into());
    };
    let counts: &[usize] = match *family {
        "jonswap" => &[3, 4],
        "modified-pm" | "torsethaugen" | "jonswap-fetch" => &[3],
        "pm" => &[2],
        other => {
            return Err(format!(
                "FAMILY: expected jonswap, modified-pm, torsethaugen, pm or jonswap-fetch, got '{}'",
                super::cut(other)
            ));
        }
    };
    if !counts.contains(&numbers.len()) {
        return Err(format!("{usage}, got '{}'", super::cut(text)));
    }
    let heading_at = if *family == "jonswap" {
        2
    } else {
        numbers.len() - 1
    };
    let heading = heading(numbers[heading_at]).map_err(|e| format!("HEADING: {e}"))?;
    let hs = || wave_height(numbers[0]).map_err(|e| format!("HS: {e}"));
    let tp = || wave_period(numbers[1]).map_err(|e| format!("TP: {e}"));
    let wind = || wind_speed(numbers[0]).map_err(|e| format!("WIND: {e}"));
    let spectrum = match *family {
        "jonswap" => Spectrum::Jonswap {
            hs: hs()?,
            tp: tp()?,
            gamma: numbers
                .get(3)
                .map(|g| within(g, 1.0, 20.0, "a peak enhancement γ from 1 to 20"))
                .transpose()
                .map_err(|e| format!("GAMMA: {e}"))?,
        },
        "modified-pm" => Spectrum::ModifiedPm {
            hs: hs()?,
            period: Period::Modal(tp()?),
        },
        "torsethaugen" => Spectrum::Torsethaugen {
            hs: hs()?,
            tp: tp()?,
        },
        "pm" => Spectrum::PiersonMoskowitz {
            wind_speed: wind()?,
        },
        _ => Spectrum::JonswapFetch {
            wind_speed: wind()?,
            fetch: fetch(numbers[1]).map_err(|e| format!("FETCH: {e}"))?,
        },
    };
    Ok(WaveSea { spectrum, heading })
}

/// `--point [NAME=]X,Y,Z`: a point (m, BODY axes from CO) with or without
/// its name, the one syntax of every command's `--point`; [`named_points`]
/// names the unnamed ones.
#[derive(Debug, Clone, PartialEq)]
pub struct PointArg {
    pub name: Option<String>,
    pub at: nalgebra::Vector3<f64>,
}

/// A point of a command, named.
#[derive(Debug, Clone, PartialEq)]
pub struct NamedPoint {
    pub name: String,
    pub at: nalgebra::Vector3<f64>,
}

pub fn point_arg(text: &str) -> Result<PointArg, String> {
    let Some((name, at)) = text.split_once('=') else {
        return Ok(PointArg {
            name: None,
            at: point(text).map_err(|e| format!("{e}; or NAME=X,Y,Z (bridge=40,0,-25)"))?,
        });
    };
    let name = name.trim();
    if name.is_empty()
        || !name
            .chars()
            .all(|c| c.is_alphanumeric() || c == '-' || c == '_')
    {
        return Err(format!(
            "NAME: expected letters, digits, - or _, got '{}'",
            super::cut(name)
        ));
    }
    Ok(PointArg {
        name: Some(name.to_string()),
        at: point(at)?,
    })
}

/// The `--point`s with their names: a point given without one is `p1`,
/// `p2`, … by its place among them; two of one name are refused (a limit or
/// a table would not say which is meant).
pub fn named_points(points: &[PointArg]) -> Result<Vec<NamedPoint>, String> {
    let named: Vec<NamedPoint> = points
        .iter()
        .enumerate()
        .map(|(k, p)| NamedPoint {
            name: p.name.clone().unwrap_or_else(|| format!("p{}", k + 1)),
            at: p.at,
        })
        .collect();
    for (k, p) in named.iter().enumerate() {
        if named[..k].iter().any(|q| q.name == p.name) {
            return Err(format!(
                "--point: the name '{}' is given twice: expected each point's own name",
                p.name
            ));
        }
    }
    Ok(named)
}

/// `--limit QUANTITY=VALUE[UNIT][:STATISTIC]` as written: the quantity's
/// name (a DOF, or POINT.x|y|z|vx|vy|vz|ax|ay|az), the value in SI (a
/// rotation's in rad, g as 9.80665 m/s²), its unit's kind and the statistic.
#[derive(Debug, Clone, PartialEq)]
pub struct LimitText {
    pub quantity: String,
    pub value: f64,
    /// 0 length, 1 angle, 2 velocity, 3 acceleration.
    pub kind: u8,
    pub unit: String,
    pub statistic: hydro::physics::waves::operability::Statistic,
    /// The limit as the user wrote it, for the plot's legend.
    pub written: String,
}

pub fn limit(text: &str) -> Result<LimitText, String> {
    use hydro::physics::waves::operability::Statistic;
    let usage =
        "expected QUANTITY=VALUE UNIT[:rms|:significant|:mpm] (roll=6deg, bridge.az=0.15g:rms)";
    let Some((quantity, rest)) = text.split_once('=') else {
        return Err(format!("{usage}, got '{}'", super::cut(text)));
    };
    let (amount, statistic) = match rest.rsplit_once(':') {
        Some((a, "rms")) => (a, Statistic::Rms),
        Some((a, "significant")) => (a, Statistic::Significant),
        Some((a, "mpm")) => (a, Statistic::MostProbableMaximum),
        Some((_, other)) => {
            return Err(format!(
                "STATISTIC: expected rms, significant or mpm, got '{}'",
                super::cut(other)
            ));
        }
        None => (rest, Statistic::Significant),
    };
    let amount = amount.trim();
    // The unit is what follows the number; the longest suffix first.
    let units: [(&str, f64, u8); 8] = [
        ("m/s2", 1.0, 3),
        ("m/s²", 1.0, 3),
        ("m/s", 1.0, 2),
        ("deg", 1f64.to_radians(), 1),
        ("rad", 1.0, 1),
        ("°", 1f64.to_radians(), 1),
        ("g", 9.80665, 3),
        ("m", 1.0, 0),
    ];
    let Some((number, (unit, scale, kind))) = units
        .iter()
        .find_map(|u| amount.strip_suffix(u.0).map(|n| (n, *u)))
    else {
        return Err(format!(
            "VALUE: expected a number with its unit (m, deg, rad, m/s, m/s2, g), got '{}'",
            super::cut(amount)
        ));
    };
    let value = finite(number.trim()).map_err(|_| {
        format!(
            "VALUE: expected a number before {unit}, got '{}'",
            super::cut(number)
        )
    })?;
    if value <= 0.0 {
        return Err(format!("VALUE: expected a positive limit, got {value}"));
    }
    Ok(LimitText {
        quantity: quantity.trim().to_string(),
        value: value * scale,
        kind,
        unit: unit.to_string(),
        statistic,
        written: format!(
            "{} {} ≤ {}",
            quantity.trim(),
            match statistic {
                Statistic::Rms => "rms",
                Statistic::Significant => "significant",
                Statistic::MostProbableMaximum => "mpm",
            },
            super::cut(amount)
        ),
    })
}

/// The limits as the library takes them: each quantity's name resolved
/// against the DOFs and the named points, its unit checked against it.
pub fn resolve_limits(
    limits: &[LimitText],
    points: &[NamedPoint],
) -> Result<Vec<hydro::physics::waves::operability::Limit>, String> {
    use hydro::physics::motion::periods::DOF_NAMES;
    use hydro::physics::waves::operability::{Limit, Quantity};
    const KINDS: [&str; 4] = [
        "a length (m)",
        "an angle (deg, rad)",
        "a velocity (m/s)",
        "an acceleration (m/s2, g)",
    ];
    limits
        .iter()
        .map(|l| {
            let (quantity, kind) = if let Some(d) = DOF_NAMES.iter().position(|n| *n == l.quantity) {
                (Quantity::Dof(d), if d >= 3 { 1 } else { 0 })
            } else if let Some((name, part)) = l.quantity.split_once('.') {
                let point = points.iter().position(|p| p.name == name).ok_or_else(|| {
                    format!(
                        "--limit {}: no --point named '{}' (give --point {name}=X,Y,Z)",
                        l.quantity,
                        super::cut(name)
                    )
                })?;
                let (order, axis) = match part {
                    "x" => (0, 0),
                    "y" => (0, 1),
                    "z" => (0, 2),
                    "vx" => (1, 0),
                    "vy" => (1, 1),
                    "vz" => (1, 2),
                    "ax" => (2, 0),
                    "ay" => (2, 1),
                    "az" => (2, 2),
                    other => {
                        return Err(format!(
                            "--limit {}: expected POINT.x|y|z (displacement), vx|vy|vz or ax|ay|az, got '{}'",
                            l.quantity,
                            super::cut(other)
                        ));
                    }
                };
                (Quantity::Point { point, order, axis: axis as usize }, order + if order == 0 { 0 } else { 1 })
            } else {
                return Err(format!(
                    "--limit {}: expected a DOF ({}) or POINT.QUANTITY",
                    super::cut(&l.quantity),
                    DOF_NAMES.join(", ")
                ));
            };
            if kind != l.kind {
                return Err(format!(
                    "--limit {}: {} is {}, not {}",
                    l.quantity, l.quantity, KINDS[kind as usize], KINDS[l.kind as usize]
                ));
            }
            Ok(Limit {
                name: l.quantity.clone(),
                quantity,
                statistic: l.statistic,
                value: l.value,
            })
        })
        .collect()
}

/// Angles (rad) as a list for a message in degrees: each to 1e-6° (1.5°,
/// not 1.5000000000000002°), the first twelve and how many more.
pub fn degrees_list(angles: &[f64]) -> String {
    const SHOWN: usize = 12;
    let mut list: Vec<String> = angles
        .iter()
        .take(SHOWN)
        .map(|a| format!("{}°", (a.to_degrees() * 1e6).round() / 1e6 + 0.0))
        .collect();
    if angles.len() > SHOWN {
        list.push(format!("and {} more", angles.len() - SHOWN));
    }
    list.join(", ")
}

/// Headings START:STEP:END in degrees (at most 360 of them), as radians.
pub fn heading_range(text: &str) -> Result<Range, String> {
    let bound = hydro::physics::WorkBound {
        most: 360,
        each: "a heading",
    };
    let Range(degrees) = range(bound)(text)?;
    degrees
        .iter()
        .map(|d| heading(&d.to_string()))
        .collect::<Result<_, _>>()
        .map(Range)
}

/// A clap value parser of a count from 1 to the bound's most.
pub fn count(
    hydro::physics::WorkBound { most, each }: hydro::physics::WorkBound,
) -> impl Fn(&str) -> Result<usize, String> + Clone + Send + Sync + 'static {
    move |text| match text.trim().parse::<usize>() {
        Ok(n) if (1..=most).contains(&n) => Ok(n),
        _ => Err(format!(
            "expected a whole number from 1 to {most} (each {each}), got '{}'",
            super::cut(text)
        )),
    }
}

/// START:STEP:END (inclusive, STEP > 0) of at most `most` values, each
/// part read by `part`; the error without the option's name.
pub(crate) fn range_of(
    text: &str,
    hydro::physics::WorkBound { most, each }: hydro::physics::WorkBound,
    part: impl Fn(&str) -> Option<f64>,
) -> Result<Vec<f64>, String> {
    let texts: Vec<&str> = text.split(':').map(str::trim).collect();
    let [start, step, end] = texts[..] else {
        return Err(format!(
            "expected START:STEP:END, got '{}'",
            super::cut(text)
        ));
    };
    let read = |name: &str, p: &str| {
        part(p).filter(|v| v.is_finite()).ok_or_else(|| {
            format!(
                "{name} of START:STEP:END: expected a finite number, got '{}'",
                super::cut(p)
            )
        })
    };
    let (start, step, end) = (
        read("START", start)?,
        read("STEP", step)?,
        read("END", end)?,
    );
    if !(step > 0.0 && end >= start) {
        return Err(format!(
            "expected START ≤ END and STEP > 0, got '{}'",
            super::cut(text)
        ));
    }
    let steps = ((end - start) / step + 1e-9).floor();
    if steps >= most as f64 {
        return Err(format!(
            "{} values (each {each}) would not end in seconds: at most {most}; widen STEP",
            steps + 1.0
        ));
    }
    let n = steps as usize;
    Ok((0..=n).map(|k| start + step * k as f64).collect())
}

/// START:STEP:END, inclusive, STEP > 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Range(pub Vec<f64>);

/// A clap value parser of a [`Range`] of at most `bound.most` values, refused
/// at once past that.
pub fn range(
    bound: hydro::physics::WorkBound,
) -> impl Fn(&str) -> Result<Range, String> + Clone + Send + Sync + 'static {
    move |text| range_of(text, bound, |p| p.parse::<f64>().ok()).map(Range)
}

/// START:STEP:END or a list V1,V2,… (in `unit`), at most `bound.most`
/// values, each finite.
fn range_or_list(
    text: &str,
    bound: hydro::physics::WorkBound,
    unit: &str,
) -> Result<Vec<f64>, String> {
    if text.contains(':') {
        return Ok(range(bound)(text)?.0);
    }
    let values: Vec<f64> = text
        .split(',')
        .map(|w| w.trim().parse::<f64>().ok().filter(|w| w.is_finite()))
        .collect::<Option<_>>()
        .ok_or_else(|| {
            format!(
                "expected START:STEP:END or V1,V2,… in {unit}, got '{}'",
                super::cut(text)
            )
        })?;
    if values.len() > bound.most {
        return Err(format!(
            "{} values (each {}) would not end in seconds: at most {}",
            values.len(),
            bound.each,
            bound.most
        ));
    }
    Ok(values)
}

/// A clap value parser of wave frequencies (rad/s): START:STEP:END or a
/// list W1,W2,…, at most `bound.most` of them, each above 0 and at most
/// 10⁴ rad/s, increasing.
pub fn frequencies(
    bound: hydro::physics::WorkBound,
) -> impl Fn(&str) -> Result<Range, String> + Clone + Send + Sync + 'static {
    move |text| {
        let values = range_or_list(text, bound, "rad/s")?;
        if let Some(w) = values.iter().find(|w| !(**w > 0.0 && **w <= 1e4)) {
            return Err(format!(
                "every frequency must be above 0 and at most 1e4 rad/s, got ω = {w}"
            ));
        }
        if let Some(pair) = values.windows(2).find(|p| p[1] <= p[0]) {
            return Err(format!(
                "expected increasing frequencies, got {} after {}",
                pair[1], pair[0]
            ));
        }
        Ok(Range(values))
    }
}

/// A clap value parser of wave periods (s), START:STEP:END or T1,T2,…,
/// each from 1e-3 to 1e4 s and distinct, at most `bound.most`: as their
/// frequencies ω = 2π/T (rad/s), increasing.
pub fn periods_as_frequencies(
    bound: hydro::physics::WorkBound,
) -> impl Fn(&str) -> Result<Range, String> + Clone + Send + Sync + 'static {
    move |text| {
        let values = range_or_list(text, bound, "seconds")?;
        if let Some(t) = values.iter().find(|t| !(**t >= 1e-3 && **t <= 1e4)) {
            return Err(format!("every period must be from 1e-3 to 1e4 s, got {t}"));
        }
        let mut omegas: Vec<f64> = values
            .iter()
            .map(|t| 2.0 * std::f64::consts::PI / t)
            .collect();
        omegas.sort_by(f64::total_cmp);
        if omegas.windows(2).any(|w| w[1] <= w[0]) {
            return Err("expected distinct periods".into());
        }
        Ok(Range(omegas))
    }
}

/// A peak enhancement γ of JONSWAP, 1 to 20.
pub fn peak_enhancement(text: &str) -> Result<f64, String> {
    within(text, 1.0, 20.0, "a peak enhancement γ from 1 to 20")
}

/// A clap value parser of a [`Range`] of heel angles in degrees: at least
/// `fewest` of them, from 0° up to at most 90°.
pub fn heels(
    bound: hydro::physics::WorkBound,
    fewest: usize,
) -> impl Fn(&str) -> Result<Range, String> + Clone + Send + Sync + 'static {
    move |text| {
        let Range(heels) = range(bound)(text)?;
        if heels.len() >= fewest && heels[0] >= 0.0 && heels.last().is_some_and(|h| *h <= 90.0) {
            Ok(Range(heels))
        } else if fewest > 1 {
            Err(format!(
                "expected at least {fewest} angles from 0° up to at most 90°, got '{}'",
                super::cut(text)
            ))
        } else {
            Err(format!(
                "expected angles from 0° up to at most 90°, got '{}'",
                super::cut(text)
            ))
        }
    }
}

/// A clap value parser of a [`Range`] of draughts in metres, each > 0.
pub fn drafts(
    bound: hydro::physics::WorkBound,
) -> impl Fn(&str) -> Result<Range, String> + Clone + Send + Sync + 'static {
    move |text| {
        let Range(drafts) = range(bound)(text)?;
        if drafts.iter().all(|&t| t > 0.0) {
            Ok(Range(drafts))
        } else {
            Err("drafts must be positive".into())
        }
    }
}

/// A load sweep `PARAM=START:STEP:END` of `hydro periods`.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    pub parameter: SweepParameter,
    /// The values: m for GM_T, radii and draughts; kg for masses.
    pub values: Vec<f64>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SweepParameter {
    GmT,
    R44,
    R55,
    R66,
    Mass,
    Draft,
}

impl SweepParameter {
    /// The name as the option takes it.
    pub fn name(self) -> &'static str {
        match self {
            SweepParameter::GmT => "gm_t",
            SweepParameter::R44 => "r44",
            SweepParameter::R55 => "r55",
            SweepParameter::R66 => "r66",
            SweepParameter::Mass => "mass",
            SweepParameter::Draft => "draft",
        }
    }
}

pub fn sweep(text: &str) -> Result<Sweep, String> {
    use hydro::physics::motion::periods::SWEEP_ROWS;
    let (name, range) = text
        .split_once('=')
        .ok_or("expected PARAM=START:STEP:END, e.g. gm_t=1:0.5:10")?;
    let parameter = [
        SweepParameter::GmT,
        SweepParameter::R44,
        SweepParameter::R55,
        SweepParameter::R66,
        SweepParameter::Mass,
        SweepParameter::Draft,
    ]
    .into_iter()
    .find(|p| p.name() == name.trim())
    .ok_or_else(|| {
        format!(
            "unknown parameter '{}': expected gm_t, r44, r55, r66, mass or draft",
            super::cut(name.trim())
        )
    })?;
    let values = match parameter {
        SweepParameter::Mass => range_of(range, SWEEP_ROWS, super::mass_in_kg)?,
        _ => range_of(range, SWEEP_ROWS, |p| p.parse::<f64>().ok())?,
    };
    let radius = matches!(
        parameter,
        SweepParameter::R44 | SweepParameter::R55 | SweepParameter::R66
    );
    if let Some(v) = values.iter().find(|v| radius && **v <= 0.0) {
        return Err(format!(
            "{} = {v}: radii must be positive",
            parameter.name()
        ));
    }
    Ok(Sweep { parameter, values })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extremes_are_refused_and_ordinary_values_pass() {
        for bad in ["nan", "inf", "-inf", "1e308", "x"] {
            assert!(metres(bad).is_err(), "{bad}");
        }
        assert_eq!(metres("-2.5"), Ok(-2.5));
        assert!(degrees("400").is_err());
        assert!(non_negative("-1").is_err());
        assert!(frequency("0").is_err() && frequency("1e308").is_err());
        assert!(seconds("0").is_err());
        assert!(water_density("1.025").is_err());
        assert_eq!(water_density("1025"), Ok(1025.0));
        assert!(gravity("0").is_err() && gravity("1e308").is_err());
        let f = harmonic_force("Heave:1e6:0.6").unwrap();
        assert_eq!((f.dof, f.amplitude, f.omega), (2, 1e6, 0.6));
        assert!(harmonic_force("heave:1e6:1e308").is_err());
        assert!(harmonic_force("heave:nan:0.5").is_err());
        assert!(harmonic_force("bow:1:1").is_err());
        let s = sweep("mass=1t:1t:3t").unwrap();
        assert_eq!(
            (s.parameter, s.values),
            (SweepParameter::Mass, vec![1e3, 2e3, 3e3])
        );
        assert!(sweep("r44=-1:1:1").is_err() && sweep("gm=1:1:2").is_err());
        assert_eq!(sweep("gm_t=-1:1:0").unwrap().values, vec![-1.0, 0.0]);
    }
}
