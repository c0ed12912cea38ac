//! Righting levers of a hull mesh at free trim: the GZ curve of a loading
//! condition, KN cross curves, and the angles at which the curve, the deck edge
//! or an opening meets the water, each found by solving the floating position
//! at the angle itself.
//!
//! A box is wall-sided until its deck edge or bilge meets the water, so its GZ
//! is the wall-sided formula GZ = sin φ (GM + ½ BM tan² φ) exactly:
//!
//! ```
//! use hydro::physics::loading::large_angle::StabilityCase;
//! use hydro::physics::mesh::{Mesh, Position};
//! use hydro::physics::Vector3;
//!
//! let (l, b, t, freeboard, kg, rho) = (40.0, 10.0, 4.0, 2.0, 3.0, 1025.0);
//! let mesh = Mesh::cuboid(Vector3::new(-l / 2.0, -b / 2.0, -freeboard), Vector3::new(l / 2.0, b / 2.0, t));
//! let case = StabilityCase {
//!     mesh: &mesh,
//!     mass: rho * l * b * t,
//!     rho,
//!     cg: Vector3::new(0.0, 0.0, t - kg),
//!     free_surface_moment: 0.0,
//!     liquids: &[],
//!     lost: &[],
//! };
//! let (kb, bm) = (t / 2.0, b * b / (12.0 * t));
//! for degrees in [5.0f64, 10.0, 20.0] {
//!     let phi = degrees.to_radians();
//!     let p = case.at(phi, Position::default()).unwrap();
//!     let wall_sided = phi.sin() * (kb + bm - kg + 0.5 * bm * phi.tan().powi(2));
//!     assert!((p.gz - wall_sided).abs() < 1e-9);
//! }
//! ```

use super::buoyancy::{Buoyancy, LostBuoyancy};
use super::free_trim::{FreeTrim, free_trim};
use super::loading::{Gravity, ShiftingLiquid};
use crate::physics::PhysicsError;
use crate::physics::mesh::{Mesh, Position, closed_hydrostatics, rotation};
use nalgebra::Vector3;

/// A body on a hull mesh: its mass, CG and the free-surface moment of its
/// tanks, and the liquids that move as she heels.
#[derive(Debug, Clone, Copy)]
pub struct StabilityCase<'a> {
    pub mesh: &'a Mesh,
    /// Δ (kg).
    pub mass: f64,
    /// Water density (kg/m³).
    pub rho: f64,
    /// The CG (BODY axes from CO, m), every liquid at its upright place.
    pub cg: Vector3<f64>,
    /// Σ ρ_t i_T of all the slack tanks (kg·m).
    pub free_surface_moment: f64,
    /// The slack liquids re-levelled at every heel and trim (none: each is
    /// corrected by its moment, FSM sin φ/Δ).
    pub liquids: &'a [ShiftingLiquid],
    /// Compartments open to the sea (none: intact), by lost buoyancy.
    pub lost: &'a [LostBuoyancy],
}

/// One point of a GZ curve.
#[derive(Debug, Clone, PartialEq)]
pub struct GzPoint {
    /// φ (rad).
    pub heel: f64,
    /// GZ = y_B − y_G at free trim (m), the liquids held as solids.
    pub gz: f64,
    /// The righting lever judged (m): with the case's liquids moved to their
    /// level at this heel and trim (the rest corrected by their moments),
    /// or, with none moving, `gz_fsm`.
    pub gz_corrected: f64,
    /// GZ − (FSM/Δ) sin φ (m): the Code's correction by the moments of all
    /// slack tanks.
    pub gz_fsm: f64,
    /// The floating position of `gz_corrected`.
    pub solution: FreeTrim,
}

impl StabilityCase<'_> {
    /// The floating position at heel φ from a start: at free trim with the
    /// liquids held as solids, and, where liquids move, again with them
    /// re-levelled (its position is the point's).
    pub fn at(&self, phi: f64, start: Position) -> Result<GzPoint, PhysicsError> {
        let buoyancy = Buoyancy {
            mesh: self.mesh,
            lost: self.lost,
        };
        let solid = free_trim(
            &buoyancy,
            self.rho,
            &Gravity::fixed(self.mass, self.cg),
            phi,
            start,
        )?;
        let gz = solid.righting_lever();
        let gz_fsm = gz - self.free_surface_moment / self.mass * phi.sin();
        if self.liquids.is_empty() {
            return Ok(GzPoint {
                heel: phi,
                gz,
                gz_corrected: gz_fsm,
                gz_fsm,
                solution: solid,
            });
        }
        let gravity = Gravity {
            mass: self.mass,
            upright: self.cg,
            liquids: self.liquids,
        };
        let moved = free_trim(&buoyancy, self.rho, &gravity, phi, solid.position)?;
        let unmoved: f64 = self.free_surface_moment
            - self
                .liquids
                .iter()
                .map(|l| l.free_surface_moment)
                .sum::<f64>();
        Ok(GzPoint {
            heel: phi,
            gz,
            gz_corrected: moved.righting_lever() - unmoved / self.mass * phi.sin(),
            gz_fsm,
            solution: moved,
        })
    }

    /// The upright floating position (φ = 0, trim free).
    pub fn upright(&self) -> Result<GzPoint, PhysicsError> {
        self.at(0.0, Position::default())
    }

    /// The GZ curve at the given heels (rad, any order; the points come back in
    /// that order): solved outwards from upright on each side, each heel
    /// started from its neighbour's solution.
    pub fn curve(&self, heels: &[f64]) -> Result<Vec<GzPoint>, PhysicsError> {
        let upright = self.upright()?;
        let mut order: Vec<usize> = (0..heels.len()).collect();
        order.sort_by(|&a, &b| heels[a].total_cmp(&heels[b]));
        let split = order.partition_point(|&k| heels[k] < 0.0);
        let mut points: Vec<Option<GzPoint>> = vec![None; heels.len()];
        for side in [&order[split..], &order[..split]] {
            let mut start = upright.solution.position;
            let walk: Box<dyn Iterator<Item = &usize>> =
                if side.first().is_some_and(|&k| heels[k] < 0.0) {
                    Box::new(side.iter().rev())
                } else {
                    Box::new(side.iter())
                };
            for &k in walk {
                let p = self.at(heels[k], start).map_err(|e| at_heel(heels[k], e))?;
                start = p.solution.position;
                points[k] = Some(p);
            }
        }
        Ok(points.into_iter().flatten().collect())
    }

    /// The first heel in (a, b] at which `f` of the floating position changes
    /// sign, given the solved points at a and b, found by the Illinois variant
    /// of regula falsi on φ (each evaluation a free-trim solution started from
    /// the nearer end), to 1e-10 rad or 60 steps.
    pub fn refine(
        &self,
        f: &dyn Fn(&GzPoint) -> f64,
        a: &GzPoint,
        b: &GzPoint,
    ) -> Result<GzPoint, PhysicsError> {
        let (mut lo, mut hi) = (a.clone(), b.clone());
        let (mut flo, mut fhi) = (f(&lo), f(&hi));
        if flo.signum() == fhi.signum() {
            return Ok(if flo.abs() < fhi.abs() { lo } else { hi });
        }
        let mut side = 0i8;
        for _ in 0..60 {
            if hi.heel - lo.heel < 1e-10 {
                break;
            }
            let mut phi = (lo.heel * fhi - hi.heel * flo) / (fhi - flo);
            if !(phi > lo.heel && phi < hi.heel) {
                phi = 0.5 * (lo.heel + hi.heel);
            }
            let start = if phi - lo.heel < hi.heel - phi {
                lo.solution.position
            } else {
                hi.solution.position
            };
            let p = self.at(phi, start).map_err(|e| at_heel(phi, e))?;
            let fp = f(&p);
            if fp == 0.0 {
                return Ok(p);
            }
            if fp.signum() == flo.signum() {
                lo = p;
                flo = fp;
                if side == -1 {
                    fhi /= 2.0;
                }
                side = -1;
            } else {
                hi = p;
                fhi = fp;
                if side == 1 {
                    flo /= 2.0;
                }
                side = 1;
            }
        }
        Ok(if flo.abs() < fhi.abs() { lo } else { hi })
    }

    /// The largest corrected GZ between two solved points around a sampled
    /// maximum, by golden sections on φ with free-trim solutions (to 1e-8 rad
    /// or 60 steps).
    pub fn maximum(&self, a: &GzPoint, b: &GzPoint) -> Result<GzPoint, PhysicsError> {
        let ratio = (5f64.sqrt() - 1.0) / 2.0;
        let (mut lo, mut hi) = (a.heel, b.heel);
        let mut best = if a.gz_corrected >= b.gz_corrected {
            a.clone()
        } else {
            b.clone()
        };
        let mut c = hi - ratio * (hi - lo);
        let mut d = lo + ratio * (hi - lo);
        let mut pc = self.at(c, best.solution.position)?;
        let mut pd = self.at(d, pc.solution.position)?;
        for _ in 0..60 {
            if hi - lo < 1e-8 {
                break;
            }
            if pc.gz_corrected > pd.gz_corrected {
                hi = d;
                d = c;
                pd = pc.clone();
                c = hi - ratio * (hi - lo);
                pc = self.at(c, pd.solution.position)?;
            } else {
                lo = c;
                c = d;
                pc = pd.clone();
                d = lo + ratio * (hi - lo);
                pd = self.at(d, pc.solution.position)?;
            }
        }
        for p in [pc, pd] {
            if p.gz_corrected > best.gz_corrected {
                best = p;
            }
        }
        Ok(best)
    }
}

fn at_heel(phi: f64, e: PhysicsError) -> PhysicsError {
    match e {
        PhysicsError::NoSolution(m) if !m.contains("heel") => {
            PhysicsError::NoSolution(format!("at heel {:.3}°: {m}", phi.to_degrees()))
        }
        e => e,
    }
}

/// The earth z of a BODY point at a floating position (> 0 under water).
pub fn depth_of(point: &Vector3<f64>, position: &Position) -> f64 {
    (rotation(position.phi, position.theta) * point).z + position.z
}

/// The vertices of the deck: faces facing up (outward normal within 60° of
/// BODY −z) wholly above the water at `position` (so the top of a bulb or of a
/// submerged pontoon is not deck).
pub fn deck_vertices(mesh: &Mesh, position: &Position) -> Vec<usize> {
    let mut deck: Vec<usize> = (0..mesh.face_count())
        .filter(|&k| {
            let a = mesh.face_area_vector_of(k);
            let n = a.norm();
            n > 0.0
                && a.z < -0.5 * n
                && mesh
                    .face(k)
                    .iter()
                    .all(|&i| depth_of(&mesh.vertices[i as usize], position) < 0.0)
        })
        .flat_map(|k| mesh.face(k).iter().map(|&i| i as usize))
        .collect();
    deck.sort_unstable();
    deck.dedup();
    deck
}

/// The depth of the deepest of `vertices` at a position (> 0: immersed).
pub fn deepest_of(mesh: &Mesh, vertices: &[usize], position: &Position) -> f64 {
    vertices
        .iter()
        .map(|&i| depth_of(&mesh.vertices[i], position))
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The sinkage at which the upright hull (φ = θ = 0) displaces `volume`, by
/// Newton's method on ∇(z) with dz = ΔV/A_wp (bounded to 5 % of the mesh
/// size a step, 200 steps).
pub fn level_sinkage(mesh: &Mesh, volume: f64) -> Result<f64, PhysicsError> {
    let size = mesh.size().max(1e-12);
    let mut z = 0.0;
    for _ in 0..200 {
        let at = Position {
            z,
            ..Position::default()
        };
        match closed_hydrostatics(mesh, &at) {
            Ok(h) => {
                let error = h.volume - volume;
                if error.abs() <= 1e-13 * volume {
                    return Ok(z);
                }
                let step = if h.waterplane.area > 1e-9 * size * size {
                    -error / h.waterplane.area
                } else if error > 0.0 {
                    -0.05 * size
                } else {
                    0.05 * size
                };
                z += step.clamp(-0.05 * size, 0.05 * size);
            }
            Err(_) => z += 0.05 * size,
        }
        if !z.is_finite() {
            return Err(PhysicsError::NonFinite("the level sinkage".into()));
        }
    }
    Err(PhysicsError::NoSolution(format!(
        "no upright draught displaces {volume:.6} m³"
    )))
}
