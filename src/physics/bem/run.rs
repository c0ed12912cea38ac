//! A whole radiation–diffraction run: the coefficients at every frequency
//! of a list and in the two limits, for one body in deep water or water of
//! finite depth at zero speed, about a reference point. In finite depth
//! there is no ω = 0 limit: the flow a heaving body drives then spreads
//! between the surface and the bed as from a line source, φ ~ ln R, and
//! A₃₃ grows without bound (its kinetic energy diverges logarithmically);
//! as ω → ∞ the surface is φ = 0 over the rigid bed
//! ([`super::limits::infinite_frequency_over_bed`]). The Rankine part is computed once for
//! the finite frequencies ([`super::influence`]) and once for each limit
//! ([`super::limits`]); each frequency is one [`solve_frequency`].
//!
//! What a run costs and which panels it solves are decided before it
//! starts ([`super::plan`]).

use super::frequency::{WaveProblem, solve_frequency};
use super::influence::{Image, RankinePart};
use super::limits::{FreeSurface, infinite_frequency_over_bed, symmetric_limit_added_mass};
use super::symmetry::SymmetricPanels;
use crate::physics::PhysicsError;
use crate::physics::motion::added_mass::FrequencyTable;
use crate::physics::waves::{ComplexVector6, Excitation};
use nalgebra::{Matrix6, Vector3};

/// What a run solves.
#[derive(Debug, Clone)]
pub struct RunRequest<'a> {
    /// The hull's wetted panels (normals out of the body, BODY axes),
    /// then an interior lid's against the irregular frequencies, if any,
    /// as the representatives of their symmetry ([`super::plan::run_body`]).
    pub body: &'a SymmetricPanels,
    /// The point moments and rotations are about (BODY axes, m).
    pub reference: Vector3<f64>,
    pub rho: f64,
    pub g: f64,
    /// ω (rad/s), each finite and positive.
    pub omegas: &'a [f64],
    /// β (rad), hydro's convention.
    pub headings: &'a [f64],
    /// The water depth (m), `f64::INFINITY` for deep water.
    pub depth: f64,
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
    /// A as ω → 0 (the surface a rigid wall; `None` in finite depth: the
    /// module's text).
    pub zero_frequency: Option<Matrix6<f64>>,
    /// A as ω → ∞ (φ = 0 on the surface, over the bed in finite depth).
    pub infinite_frequency: Matrix6<f64>,
    /// `excitation[h][k]`: X (Froude–Krylov and diffraction) at heading h
    /// and frequency k, per metre of wave amplitude.
    pub excitation: Vec<Vec<ComplexVector6>>,
    /// The same by Haskind's relation.
    pub haskind: Vec<Vec<ComplexVector6>>,
    /// B at each frequency from the far field's energy flux.
    pub far_field_damping: Vec<Matrix6<f64>>,
}

/// A, B and X at every frequency of the request and A in both limits;
/// `progress(k)` is called after the k-th of the finite frequencies (and
/// with 0 when the limits are done), from the calling thread.
pub fn solve_run(
    request: &RunRequest,
    progress: &mut dyn FnMut(usize),
) -> Result<RunResult, PhysicsError> {
    let body = request.body;
    let (rho, reference) = (request.rho, &request.reference);
    let finite = request.depth.is_finite();
    let (zero_frequency, infinite_frequency) = if finite {
        let over_bed = infinite_frequency_over_bed(body, request.depth, reference, rho)?;
        (None, over_bed)
    } else {
        let limit = |surface| symmetric_limit_added_mass(body, surface, reference, rho);
        (
            Some(limit(FreeSurface::RigidWall)?),
            limit(FreeSurface::ZeroPotential)?,
        )
    };
    progress(0);
    let lid_panels = body.whole_len() - body.whole_hull();
    let rankine = if finite {
        RankinePart::with_bed(body, Image::Same, request.depth)
    } else {
        RankinePart::new(body, Image::Same)
    };
    let problem = WaveProblem {
        body,
        reference: *reference,
        rho,
        g: request.g,
        headings: request.headings.to_vec(),
        depth: request.depth,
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
        far_field_damping: Vec::new(),
    };
    for (k, &omega) in request.omegas.iter().enumerate() {
        let s = solve_frequency(&problem, &rankine, omega)?;
        result.omega.push(omega);
        result.added_mass.push(s.added_mass);
        result.damping.push(s.damping);
        result.far_field_damping.push(s.far_field_damping);
        for h in 0..headings {
            result.excitation[h].push(s.excitation[h]);
            result.haskind[h].push(s.haskind[h]);
        }
        progress(k + 1);
    }
    Ok(result)
}

impl RunResult {
    /// A(ω), B(ω) as a frequency table: ω = 0 first (the rigid-wall limit,
    /// no damping) where there is one, then the frequencies solved, A(∞)
    /// beside them.
    pub fn frequency_table(&self) -> FrequencyTable {
        let (mut omega, mut added_mass, mut damping) = (Vec::new(), Vec::new(), Vec::new());
        if let Some(a) = self.zero_frequency {
            omega.push(0.0);
            added_mass.push(a);
            damping.push(Matrix6::zeros());
        }
        omega.extend(&self.omega);
        added_mass.extend(&self.added_mass);
        damping.extend(&self.damping);
        FrequencyTable {
            omega,
            added_mass,
            damping,
            infinite_frequency: Some(self.infinite_frequency),
        }
    }

    /// X(ω, β) by diffraction and by Haskind's relation, at `headings`
    /// (rad, increasing in [0, 2π), those the run solved, in its order).
    pub fn excitations(&self, headings: &[f64]) -> Result<(Excitation, Excitation), PhysicsError> {
        let of = |force: &[Vec<ComplexVector6>]| {
            Excitation::new(self.omega.clone(), headings.to_vec(), force.to_vec())
        };
        Ok((of(&self.excitation)?, of(&self.haskind)?))
    }

    /// The largest difference between the damping from the pressure and
    /// from the far field's energy flux over the run, B_jj of each DOF
    /// against that DOF's largest.
    pub fn far_field_difference(&self) -> f64 {
        let largest = |dof: usize| {
            self.damping
                .iter()
                .map(|b| b[(dof, dof)].abs())
                .fold(0.0, f64::max)
        };
        let scale: Vec<f64> = (0..6).map(largest).collect();
        let overall = scale.iter().copied().fold(0.0, f64::max);
        let mut worst: f64 = 0.0;
        for (b, far) in self.damping.iter().zip(&self.far_field_damping) {
            for dof in 0..6 {
                // A DOF that radiates nothing (a sphere's rotations about
                // its centre) has only round-off to compare.
                if scale[dof] > 1e-9 * overall {
                    worst = worst.max((b[(dof, dof)] - far[(dof, dof)]).abs() / scale[dof]);
                }
            }
        }
        worst
    }

    /// The largest |X_diffraction − X_Haskind| over the largest excitation
    /// of its kind: a force against the largest force, a moment against
    /// the largest moment or the largest force times `length` (a body's
    /// moments are that large; a sphere's about its centre are round-off).
    pub fn haskind_difference(&self, length: f64) -> f64 {
        let all = || self.excitation.iter().flatten();
        let largest = |dofs: std::ops::Range<usize>| -> f64 {
            all()
                .flat_map(|x| dofs.clone().map(move |d| x[d].norm()))
                .fold(0.0, f64::max)
        };
        let force = largest(0..3);
        let moment = largest(3..6).max(force * length);
        let mut worst: f64 = 0.0;
        for (a, b) in all().zip(self.haskind.iter().flatten()) {
            for dof in 0..6 {
                let scale = if dof < 3 { force } else { moment };
                if scale > 0.0 {
                    worst = worst.max((a[dof] - b[dof]).norm() / scale);
                }
            }
        }
        worst
    }
}
