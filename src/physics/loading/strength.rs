//! Longitudinal strength in still water: the hull girder's shear force and
//! bending moment from the weight along her length and the buoyancy of the
//! hull's sections at her floating position.
//!
//! She floats upright at free trim under the weights' own total and centre
//! (`large_angle::free_trim` at φ = 0, the tanks' liquid
//! level at the trim found). Every load and the buoyancy are cut at the
//! stations: the hull below the water and each tank's liquid by
//! [`crate::physics::mesh::slabs_below_water`], weight curves by their exact
//! integrals, point loads where they stand. Forces are vertical (earth
//! axes) and levers horizontal, so that at free trim the sums over the whole
//! ship vanish exactly:
//!
//! Q(x) = g Σ_{parts aft of x} (m_i − ρ ∇_i),
//! M(x) = g Σ_{parts aft of x} (m_i − ρ ∇_i) (X(x) − X_i),
//!
//! X = x cos θ + z sin θ the earth-horizontal place of a part's centroid
//! (x, z) and of the station's point on the baseline. dM/dx = Q; M > 0 is
//! hogging, M < 0 sagging (IACS UR S11's sign); Q > 0 where the part aft of
//! the station is heavier than it is buoyant.
//!
//! A box barge of uniform weight W and a point load P amidships floats
//! level; her buoyancy is (W + P)/L a metre, so that Q = ∓P g/2 either side
//! of midships and M = −P g L/8 there, both zero at her ends:
//!
//! ```
//! use hydro::physics::mesh::{Mesh, hull_datum};
//! use hydro::physics::loading::strength::{Load, StrengthRequest, strength};
//! use hydro::physics::Vector3;
//!
//! let (l, b, d, rho, g) = (60.0, 16.0, 5.0, 1025.0, 9.81);
//! let mesh = Mesh::cuboid(Vector3::new(-l / 2.0, -b / 2.0, -d / 2.0), Vector3::new(l / 2.0, b / 2.0, d / 2.0));
//! let (w, p) = (1.2e6, 2.0e5);
//! let loads = [
//!     Load::Curve { name: "lightship".into(), points: vec![(-l / 2.0, w / l), (l / 2.0, w / l)], z: 0.0 },
//!     Load::Point { name: "crane".into(), mass: p, centre: Vector3::new(0.0, 0.0, -d / 2.0) },
//! ];
//! let s = strength(&StrengthRequest {
//!     mesh: &mesh,
//!     rho,
//!     g,
//!     datum: hull_datum(&mesh, None, None).unwrap(),
//!     loads: &loads,
//!     stations: &[0.0],
//!     limits: &[],
//! })
//! .unwrap();
//! // Two readings amidships: just aft of the load and just forward of it.
//! let (aft, fore) = (&s.readings[0], &s.readings[1]);
//! assert!((aft.shear + p * g / 2.0).abs() < 1e-9 * p * g * l);
//! assert!((fore.shear - p * g / 2.0).abs() < 1e-9 * p * g * l);
//! assert!((aft.bending + p * g * l / 8.0).abs() < 1e-9 * p * g * l);
//! assert!(s.closing.0.abs() < 1e-9 * p * g * l && s.closing.1.abs() < 1e-9 * p * g * l);
//! ```

use crate::physics::loading::large_angle::{
    Buoyancy, Draughts, Gravity, ShiftingLiquid, draughts, free_trim, level_sinkage,
};
use crate::physics::loading::tanks::liquid_level;
use crate::physics::mesh::{Datum, Mesh, Position, Slab, slabs_below_water};
use crate::physics::{Notice, PhysicsError};
use nalgebra::Vector3;

/// Slabs of the curves drawn and searched for the largest values, between
/// the hull's ends.
pub const CURVE_SLABS: usize = 240;

/// Read-out stations a request may name.
pub const STATIONS: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 10_000,
    each: "a read-out station",
};

/// A weight on board along her length.
#[derive(Debug, Clone, PartialEq)]
pub enum Load {
    /// A mass (kg) at a point (BODY axes, m).
    Point {
        name: String,
        mass: f64,
        centre: Vector3<f64>,
    },
    /// A weight curve: kg a metre, linear between the points (x, w) sorted
    /// by x (a step where two share an x), its centre at height z (BODY, m).
    Curve {
        name: String,
        points: Vec<(f64, f64)>,
        z: f64,
    },
    /// A tank's liquid, levelled at her trim (boxed: it holds its mesh).
    Liquid(Box<ShiftingLiquid>),
}

/// Permissible values at a station (magnitudes: N, N·m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit {
    pub x: f64,
    pub shear: f64,
    pub hogging: f64,
    pub sagging: f64,
}

/// What `hydro strength` asks: the closed hull, water, gravity, the datum of
/// draughts and heights, the loads, the read-out stations (BODY x) and the
/// permissible values sorted by x (one row: along her whole length; more:
/// linear between them, and none beyond the first and last).
#[derive(Debug, Clone, Copy)]
pub struct StrengthRequest<'a> {
    pub mesh: &'a Mesh,
    pub rho: f64,
    pub g: f64,
    pub datum: Datum,
    pub loads: &'a [Load],
    pub stations: &'a [f64],
    pub limits: &'a [Limit],
}

/// The shear force Q (N) and bending moment M (N·m) at a station, and
/// against the permissible values where given.
#[derive(Debug, Clone, PartialEq)]
pub struct Reading {
    pub x: f64,
    pub shear: f64,
    pub bending: f64,
    /// The permissible |Q| and the permissible |M| for M's sign (hogging or
    /// sagging), and the percentage of each used.
    pub shear_limit: Option<f64>,
    pub bending_limit: Option<f64>,
    pub shear_used: Option<f64>,
    pub bending_used: Option<f64>,
}

/// The weight and buoyancy a metre over one slab (N/m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlabLoad {
    pub x_aft: f64,
    pub x_fore: f64,
    pub weight: f64,
    pub buoyancy: f64,
}

/// The largest value of a curve and where it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extreme {
    pub value: f64,
    pub x: f64,
}

/// Longitudinal strength at one floating position.
#[derive(Debug, Clone, PartialEq)]
pub struct StrengthAnalysis {
    pub position: Position,
    pub draughts: Draughts,
    /// Δ (kg) and the weights' centre (BODY axes, the liquids upright).
    pub mass: f64,
    pub centre_of_gravity: Vector3<f64>,
    /// At the stations asked for; a station on a point load twice, just aft
    /// of it and just forward.
    pub readings: Vec<Reading>,
    /// At [`CURVE_SLABS`] + 1 points from end to end and at the stations,
    /// for the plot and the extremes (not judged: the stations are).
    pub curve: Vec<Reading>,
    /// The weight a metre of the loads spread along her, and the buoyancy.
    pub distribution: Vec<SlabLoad>,
    /// The point loads: name, x (m) and weight (N).
    pub point_loads: Vec<(String, f64, f64)>,
    /// The largest |Q|, the largest hogging and sagging moments along the
    /// curve (none where she has no moment of that sign).
    pub shear_max: Extreme,
    pub hogging_max: Option<Extreme>,
    pub sagging_max: Option<Extreme>,
    /// Q and M beyond everything on board: zero but for the equilibrium's
    /// last digits.
    pub closing: (f64, f64),
    pub notices: Vec<Notice>,
}

impl StrengthAnalysis {
    /// No reading uses more than its permissible value.
    pub fn passed(&self) -> bool {
        self.readings.iter().all(|r| {
            r.shear_used.is_none_or(|u| u <= 100.0) && r.bending_used.is_none_or(|u| u <= 100.0)
        })
    }
}

/// A curve's mass and first moment over [a, b]: ∫ w dx and ∫ x w dx, exact
/// for w linear between its points (each piece h/2 (w₀ + w₁) and
/// h/6 (w₀(2x₀ + x₁) + w₁(x₀ + 2x₁))).
fn curve_between(points: &[(f64, f64)], a: f64, b: f64) -> (f64, f64) {
    let mut sums = (0.0, 0.0);
    for p in points.windows(2) {
        let ((x0, w0), (x1, w1)) = (p[0], p[1]);
        let (lo, hi) = (x0.max(a), x1.min(b));
        if hi <= lo || x1 <= x0 {
            continue;
        }
        let at = |x: f64| w0 + (w1 - w0) * (x - x0) / (x1 - x0);
        let (wl, wh, h) = (at(lo), at(hi), hi - lo);
        sums.0 += 0.5 * h * (wl + wh);
        sums.1 += h / 6.0 * (wl * (2.0 * lo + hi) + wh * (lo + 2.0 * hi));
    }
    sums
}

/// A weight curve's mass ∫ w dx (kg) and first moment ∫ x w dx (kg·m).
pub fn curve_mass_and_moment(points: &[(f64, f64)]) -> (f64, f64) {
    curve_between(points, f64::NEG_INFINITY, f64::INFINITY)
}

/// A load's mass (kg) and its centre upright (BODY axes).
fn mass_and_centre(load: &Load) -> (f64, Vector3<f64>) {
    match load {
        Load::Point { mass, centre, .. } => (*mass, *centre),
        Load::Curve { points, z, .. } => {
            let (m, mx) = curve_mass_and_moment(points);
            (m, Vector3::new(mx / m, 0.0, *z))
        }
        Load::Liquid(l) => (l.mass, l.upright),
    }
}

/// The stations' cuts: the curve's even grid from end to end with the
/// stations put in (a grid point within 1e-9 of her length of a station
/// gives way to it), sorted and distinct.
fn cuts_of(ends: (f64, f64), stations: &[f64]) -> Vec<f64> {
    let (aft, fore) = ends;
    let tie = 1e-9 * (fore - aft);
    let mut cuts: Vec<f64> = (0..=CURVE_SLABS)
        .map(|k| aft + (fore - aft) * k as f64 / CURVE_SLABS as f64)
        .filter(|c| stations.iter().all(|s| (s - c).abs() > tie))
        .chain(stations.iter().copied())
        .collect();
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    cuts
}

/// The net downward force g (m − ρ∇) of each slab of `cuts` and its
/// moment about X = 0, each part at its earth-horizontal place X.
struct SlabForces {
    force: Vec<f64>,
    moment: Vec<f64>,
    weight: Vec<f64>,
    buoyancy: Vec<f64>,
}

/// A point load's station x (BODY, m), weight (N) and earth-horizontal
/// place X (m).
#[derive(Debug, Clone, Copy)]
struct PointForce {
    x: f64,
    force: f64,
    place: f64,
}

/// The loads' and the buoyancy's forces in each slab, at the floating
/// position; the point loads are returned apart.
fn slab_forces(
    req: &StrengthRequest,
    position: &Position,
    cuts: &[f64],
) -> Result<(SlabForces, Vec<PointForce>), PhysicsError> {
    let (st, ct) = position.theta.sin_cos();
    let place = |c: &Vector3<f64>| c.x * ct + c.z * st;
    let n = cuts.len() + 1;
    let mut f = SlabForces {
        force: vec![0.0; n],
        moment: vec![0.0; n],
        weight: vec![0.0; n],
        buoyancy: vec![0.0; n],
    };
    let mut add = |j: usize, force: f64, centre: &Vector3<f64>| {
        f.force[j] += force;
        f.moment[j] += force * place(centre);
        if force > 0.0 {
            f.weight[j] += force;
        } else {
            f.buoyancy[j] -= force;
        }
    };
    let g = req.g;
    let hull = slabs_below_water(req.mesh, position.z, position.theta, cuts)?;
    for (j, s) in hull.iter().enumerate() {
        add(j, -g * req.rho * s.volume, &s.centroid);
    }
    let mut points = Vec::new();
    for load in req.loads {
        match load {
            Load::Point { mass, centre, .. } => points.push(PointForce {
                x: centre.x,
                force: g * mass,
                place: place(centre),
            }),
            Load::Curve { points: w, z, .. } => {
                for j in 0..n {
                    let a = if j == 0 {
                        f64::NEG_INFINITY
                    } else {
                        cuts[j - 1]
                    };
                    let b = cuts.get(j).copied().unwrap_or(f64::INFINITY);
                    let (m, mx) = curve_between(w, a, b);
                    if m > 0.0 {
                        add(j, g * m, &Vector3::new(mx / m, 0.0, *z));
                    }
                }
            }
            Load::Liquid(l) => {
                let (sinkage, _) = liquid_level(&l.mesh, l.volume, 0.0, position.theta)?;
                let slabs: Vec<Slab> = slabs_below_water(&l.mesh, sinkage, position.theta, cuts)?;
                let whole: f64 = slabs.iter().map(|s| s.volume).sum();
                for (j, s) in slabs.iter().enumerate() {
                    if s.volume > 0.0 {
                        add(j, g * l.mass * s.volume / whole, &s.centroid);
                    }
                }
            }
        }
    }
    Ok((f, points))
}

/// Q and M at each cut, each cut with point loads on it read twice (just
/// aft, just forward); and Q, M beyond the last slab.
fn readings_at(
    cuts: &[f64],
    forces: &SlabForces,
    points: &[PointForce],
    (theta, baseline_z, tie): (f64, f64, f64),
) -> (Vec<Reading>, (f64, f64)) {
    let (st, ct) = theta.sin_cos();
    let reading = |x: f64, (q, m): (f64, f64)| Reading {
        x,
        shear: q,
        bending: (x * ct + baseline_z * st) * q - m,
        shear_limit: None,
        bending_limit: None,
        shear_used: None,
        bending_used: None,
    };
    let mut out = Vec::with_capacity(cuts.len() + points.len());
    let (mut q, mut m) = (0.0, 0.0);
    for (k, &c) in cuts.iter().enumerate() {
        q += forces.force[k];
        m += forces.moment[k];
        let (mut q_aft, mut m_aft) = (q, m);
        let (mut q_on, mut m_on) = (0.0, 0.0);
        for p in points {
            if p.x < c - tie {
                q_aft += p.force;
                m_aft += p.force * p.place;
            } else if p.x <= c + tie {
                q_on += p.force;
                m_on += p.force * p.place;
            }
        }
        out.push(reading(c, (q_aft, m_aft)));
        if q_on != 0.0 {
            out.push(reading(c, (q_aft + q_on, m_aft + m_on)));
        }
    }
    q += forces.force[cuts.len()];
    m += forces.moment[cuts.len()];
    for p in points {
        q += p.force;
        m += p.force * p.place;
    }
    // Beyond everything, M about any point is the same: the couple left.
    (out, (q, -m))
}

/// The permissible values at x: one row everywhere; more, linear between
/// neighbours and none outside them.
fn limit_at(limits: &[Limit], x: f64) -> Option<Limit> {
    match limits {
        [] => None,
        [only] => Some(*only),
        _ => {
            let k = limits.windows(2).position(|w| x >= w[0].x && x <= w[1].x)?;
            let (a, b) = (limits[k], limits[k + 1]);
            let t = (x - a.x) / (b.x - a.x);
            let lerp = |u: f64, v: f64| u + (v - u) * t;
            Some(Limit {
                x,
                shear: lerp(a.shear, b.shear),
                hogging: lerp(a.hogging, b.hogging),
                sagging: lerp(a.sagging, b.sagging),
            })
        }
    }
}

/// Warnings for permissible values far below any a hull of her weight W and
/// length L has: a still-water moment limit is of the order of W L / 30
/// and a shear limit of W / 10 (IACS UR S11's minimum section modulus gives
/// moments of that size), so a limit below 10⁻⁴ W L or 10⁻³ W is a unit
/// slip (MN·m written where N·m is read).
fn implausible_limits(limits: &[Limit], weight: f64, length: f64) -> Vec<Notice> {
    let mut notices = Vec::new();
    for (k, l) in limits.iter().enumerate() {
        let moment = l.hogging.min(l.sagging);
        if moment < 1e-4 * weight * length {
            notices.push(Notice::Warning(format!(
                "strength.limit[{k}]: a permissible moment of {moment} N·m is {:.1e} of her weight × length ({:.4e} N·m): far below any hull's; the limits are in N·m (1 MN·m = 1e6 N·m)",
                moment / (weight * length),
                weight * length
            )));
        }
        if l.shear < 1e-3 * weight {
            notices.push(Notice::Warning(format!(
                "strength.limit[{k}]: a permissible shear force of {} N is {:.1e} of her weight ({:.4e} N): far below any hull's; the limits are in N (1 MN = 1e6 N)",
                l.shear,
                l.shear / weight,
                weight
            )));
        }
    }
    notices
}

/// Each reading against its permissible values: |Q| against the shear
/// limit, M against the hogging limit when M ≥ 0 and the sagging limit
/// when below, each as a percentage used.
fn judge(readings: &mut [Reading], limits: &[Limit]) {
    for r in readings {
        if let Some(l) = limit_at(limits, r.x) {
            let bending_limit = if r.bending >= 0.0 {
                l.hogging
            } else {
                l.sagging
            };
            r.shear_limit = Some(l.shear);
            r.bending_limit = Some(bending_limit);
            r.shear_used = Some(100.0 * r.shear.abs() / l.shear);
            r.bending_used = Some(100.0 * r.bending.abs() / bending_limit);
        }
    }
}

/// The largest |Q| of a curve, its largest hogging M (none where M exceeds
/// `noise` nowhere) and its largest sagging M (none where −M exceeds it
/// nowhere): the ends' moments are zero but for the last digits.
fn extremes(curve: &[Reading], noise: f64) -> (Extreme, Option<Extreme>, Option<Extreme>) {
    let at = |r: &Reading, value: f64| Extreme { value, x: r.x };
    let mut shear = Extreme { value: 0.0, x: 0.0 };
    let (mut hogging, mut sagging): (Option<Extreme>, Option<Extreme>) = (None, None);
    for r in curve {
        if r.shear.abs() > shear.value.abs() {
            shear = at(r, r.shear);
        }
        if r.bending > hogging.map_or(noise, |h| h.value) {
            hogging = Some(at(r, r.bending));
        }
        if r.bending < sagging.map_or(-noise, |s| s.value) {
            sagging = Some(at(r, r.bending));
        }
    }
    (shear, hogging, sagging)
}

/// The floating position upright at free trim under the loads' total and
/// centre, the tanks' liquids levelled at each trim tried.
fn floating_position(
    req: &StrengthRequest,
    mass: f64,
    centre: Vector3<f64>,
) -> Result<Position, PhysicsError> {
    let liquids: Vec<ShiftingLiquid> = req
        .loads
        .iter()
        .filter_map(|l| match l {
            Load::Liquid(l) => Some(l.as_ref().clone()),
            _ => None,
        })
        .collect();
    let gravity = Gravity {
        mass,
        upright: centre,
        liquids: &liquids,
    };
    let start = Position {
        z: level_sinkage(req.mesh, mass / req.rho)?,
        ..Position::default()
    };
    Ok(free_trim(&Buoyancy::intact(req.mesh), req.rho, &gravity, 0.0, start)?.position)
}

/// Still-water shear force and bending moment (module notes): she floats at
/// free trim, upright, under the loads; Q(x) = g Σ_aft (m_i − ρ∇_i) and
/// M(x) = g Σ_aft (m_i − ρ∇_i)(X(x) − X_i) at the stations, on a curve of
/// [`CURVE_SLABS`] slabs from end to end, with the weight and buoyancy a
/// metre of each slab, judged against the permissible values.
pub fn strength(req: &StrengthRequest) -> Result<StrengthAnalysis, PhysicsError> {
    if req.stations.len() > STATIONS.most {
        return Err(PhysicsError::InvalidValue {
            what: "read-out stations".into(),
            expected: format!(
                "at most {} ({} each) so that the run ends in seconds",
                STATIONS.most, STATIONS.each
            ),
            got: req.stations.len().to_string(),
        });
    }
    let (mut mass, mut moment) = (0.0, Vector3::zeros());
    for load in req.loads {
        let (m, c) = mass_and_centre(load);
        mass += m;
        moment += c * m;
    }
    if !(mass > 0.0 && mass.is_finite()) {
        return Err(PhysicsError::InvalidValue {
            what: "the weights on board".into(),
            expected: "a positive total mass".into(),
            got: format!("{mass} kg"),
        });
    }
    let centre = moment / mass;
    let position = floating_position(req, mass, centre)?;
    let (lo, hi) = {
        let (lo, hi) = req.mesh.extent();
        (lo.x, hi.x)
    };
    let cuts = cuts_of((lo, hi), req.stations);
    let (forces, points) = slab_forces(req, &position, &cuts)?;
    let tie = 1e-9 * (hi - lo);
    let context = (position.theta, req.datum.baseline_z, tie);
    let (curve, closing) = readings_at(&cuts, &forces, &points, context);
    let mut readings: Vec<Reading> = curve
        .iter()
        .filter(|r| req.stations.contains(&r.x))
        .cloned()
        .collect();
    judge(&mut readings, req.limits);
    let noise = 1e-9 * req.g * mass * (hi - lo);
    let (shear_max, hogging_max, sagging_max) = extremes(&curve, noise);
    let distribution = distribution(&cuts, &forces);
    let mut notices = implausible_limits(req.limits, req.g * mass, hi - lo);
    for load in req.loads {
        if let Load::Point { name, centre, .. } = load
            && (centre.x < lo - tie || centre.x > hi + tie)
        {
            notices.push(Notice::Warning(format!(
                "'{name}' stands beyond her ends (x = {:.3} m; the hull runs {lo:.3} … {hi:.3} m): the shear and moment at her end are not zero",
                centre.x
            )));
        }
    }
    let point_loads = req
        .loads
        .iter()
        .filter_map(|l| match l {
            Load::Point { name, mass, centre } => Some((name.clone(), centre.x, req.g * mass)),
            _ => None,
        })
        .collect();
    Ok(StrengthAnalysis {
        point_loads,
        draughts: draughts(&req.datum, &position),
        position,
        mass,
        centre_of_gravity: centre,
        readings,
        curve,
        distribution,
        shear_max,
        hogging_max,
        sagging_max,
        closing,
        notices,
    })
}

/// The weight and buoyancy a metre of each slab between the hull's ends
/// (N/m); the point loads are apart ([`StrengthAnalysis::point_loads`]).
fn distribution(cuts: &[f64], forces: &SlabForces) -> Vec<SlabLoad> {
    (1..cuts.len())
        .map(|j| {
            let (a, b) = (cuts[j - 1], cuts[j]);
            SlabLoad {
                x_aft: a,
                x_fore: b,
                weight: forces.weight[j] / (b - a),
                buoyancy: forces.buoyancy[j] / (b - a),
            }
        })
        .collect()
}
