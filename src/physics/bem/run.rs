//! A whole radiation–diffraction run: the coefficients at every frequency
//! of a list and in the two limits, for one body in deep water at zero
//! speed, about a reference point. The Rankine part is computed once for
//! the finite frequencies ([`super::influence`]) and once for each limit
//! ([`super::limits`]); each frequency is one [`solve_frequency`].
//!
//! What a run costs is known before it starts ([`run_memory`]): the
//! Rankine part's three real N × N matrices, and per frequency the complex
//! system, the potential's matrix and the LU's copy.

use super::frequency::{WaveProblem, solve_frequency};
use super::influence::{Image, RankinePart};
use super::lid::waterplane_lid;
use super::limits::{FreeSurface, limit_added_mass};
use super::rankine::Panel;
use crate::physics::PhysicsError;
use crate::physics::waves::ComplexVector6;
use nalgebra::{Matrix6, Vector3};

/// What a run solves.
#[derive(Debug, Clone)]
pub struct RunRequest<'a> {
    /// The hull's wetted panels, normals out of the body (BODY axes).
    pub hull: &'a [Panel],
    /// An interior lid on the waterplane against the irregular
    /// frequencies ([`super::lid`]); no lid is made for a body with no
    /// waterplane.
    pub lid: bool,
    /// The point moments and rotations are about (BODY axes, m).
    pub reference: Vector3<f64>,
    pub rho: f64,
    pub g: f64,
    /// ω (rad/s), each finite and positive.
    pub omegas: &'a [f64],
    /// β (rad), hydro's convention.
    pub headings: &'a [f64],
}

/// The coefficients of a run.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// The lid's panels (none without one).
    pub lid_panels: usize,
    /// The frequencies solved (rad/s), as asked.
    pub omega: Vec<f64>,
    pub added_mass: Vec<Matrix6<f64>>,
    pub damping: Vec<Matrix6<f64>>,
    /// A as ω → 0 (the surface a rigid wall) and as ω → ∞ (φ = 0 on it).
    pub zero_frequency: Matrix6<f64>,
    pub infinite_frequency: Matrix6<f64>,
    /// `excitation[h][k]`: X (Froude–Krylov and diffraction) at heading h
    /// and frequency k, per metre of wave amplitude.
    pub excitation: Vec<Vec<ComplexVector6>>,
    /// The same by Haskind's relation.
    pub haskind: Vec<Vec<ComplexVector6>>,
}

/// Bytes of the N × N matrices a run of `panels` panels (hull and lid)
/// holds at once: three real for the Rankine part, three complex a
/// frequency (the system, the potential's matrix, the LU's copy).
pub fn run_memory(panels: usize) -> f64 {
    let n2 = (panels as f64) * (panels as f64);
    n2 * (3.0 * 8.0 + 3.0 * 16.0)
}

/// Seconds a run of `panels` (hull and lid) at `frequencies` frequencies
/// takes on `threads` threads, from the costs measured on this project's
/// 2-core machine (docs/bem.md): 0.05 µs a pair for the wave part at a
/// centroid, 3.5 µs a pair integrated near the image, the complex LU's
/// N³, and once the Rankine part and the two limits' real LUs.
pub fn run_seconds(panels: &[Panel], frequencies: usize, threads: usize) -> f64 {
    let n = panels.len() as f64;
    let near = super::frequency::near_image_pairs(panels) as f64;
    let share = 2.0 / threads.max(1) as f64;
    let per_frequency = 4.6e-8 * n * n + 3.5e-6 * near + 6.0e-11 * n * n * n;
    let once = 1.5e-7 * n * n + 4.0e-11 * n * n * n;
    (per_frequency * frequencies as f64 + once) * share
}

/// The lid for a hull's wetted panels: square cells the size of its mean
/// panel (none when the hull does not reach the surface).
pub fn lid_for(hull: &[Panel]) -> Vec<Panel> {
    if hull.is_empty() {
        return Vec::new();
    }
    let mean = hull.iter().map(|p| p.diameter).sum::<f64>() / hull.len() as f64;
    waterplane_lid(hull, mean)
}

/// A, B and X at every frequency of the request and A in both limits;
/// `progress(k)` is called after the k-th of the finite frequencies (and
/// with 0 when the limits are done), from the calling thread.
pub fn solve_run(
    request: &RunRequest,
    progress: &mut dyn FnMut(usize),
) -> Result<RunResult, PhysicsError> {
    let hull = request.hull;
    let (rho, reference) = (request.rho, &request.reference);
    let zero_frequency = limit_added_mass(hull, FreeSurface::RigidWall, reference, rho)?;
    let infinite_frequency = limit_added_mass(hull, FreeSurface::ZeroPotential, reference, rho)?;
    progress(0);
    let mut panels = hull.to_vec();
    if request.lid {
        panels.extend(lid_for(hull));
    }
    let lid_panels = panels.len() - hull.len();
    let rankine = RankinePart::new(&panels, Image::Same);
    let problem = WaveProblem {
        panels: &panels,
        hull_panels: hull.len(),
        reference: *reference,
        rho,
        g: request.g,
        headings: request.headings.to_vec(),
    };
    let headings = request.headings.len();
    let mut result = RunResult {
        lid_panels,
        omega: Vec::with_capacity(request.omegas.len()),
        added_mass: Vec::new(),
        damping: Vec::new(),
        zero_frequency,
        infinite_frequency,
        excitation: vec![Vec::new(); headings],
        haskind: vec![Vec::new(); headings],
    };
    for (k, &omega) in request.omegas.iter().enumerate() {
        let s = solve_frequency(&problem, &rankine, omega)?;
        result.omega.push(omega);
        result.added_mass.push(s.added_mass);
        result.damping.push(s.damping);
        for h in 0..headings {
            result.excitation[h].push(s.excitation[h]);
            result.haskind[h].push(s.haskind[h]);
        }
        progress(k + 1);
    }
    Ok(result)
}
