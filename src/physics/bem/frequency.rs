//! The first-order radiation and diffraction problems at one frequency, in
//! deep water or water of finite depth, at zero speed.
//!
//! Time dependence e^{iωt}; K = ω²/g and k the wavenumber (k = K in deep
//! water, k tanh kh = K in depth h). The body moves as Re{ξ e^{iωt}}; a
//! mode's potential is Φ = Re{iω ξ_j φ_j e^{iωt}}, with ∂φ_j/∂n = n_j on the
//! body (n out of it, the generalised normal (n, r × n)). The incident wave
//! of unit amplitude travelling towards heading β (from the bow towards
//! starboard, hydro's convention) is
//!
//! φ₀ = (i g/ω) P(z) e^{−ik(x cos β + y sin β)}   (BODY z down),
//!
//! P(z) = e^{−Kz} in deep water and cosh k(h − z)/cosh kh in depth h, whose
//! elevation Re{e^{i(ωt − k(x cos β + y sin β))}} has its crest at the
//! origin at t = 0; the scattered potential φ₇ has ∂φ₇/∂n = −∂φ₀/∂n. With
//! the source distribution of [`super::influence`] and G's wave part from
//! [`super::deep_water`] (at the source panel's centroid, or integrated over
//! the panel near the source's image), plus in finite depth the bed's image
//! (integrated exactly, with the Rankine part) and the smooth rest of
//! [`super::finite_depth`] at the centroid, one complex
//! LU factorisation (one a character of the body's symmetry,
//! [`super::symmetry`]) serves the six modes and every heading. Then (Newman
//! 1977, *Marine Hydrodynamics*, chapter 6; Newman 1962, J. Ship Res. 6):
//!
//! - A_kj − i B_kj/ω = −ρ ∫ φ_j n_k dS;
//! - X_k = iωρ ∫ (φ₀ + φ₇) n_k dS (the Froude–Krylov part from φ₀ alone);
//! - B from the far field's energy flux ([`super::far_field`]), a check;
//! - Haskind's relation X_k = iωρ ∫ (φ₀ n_k − φ_k ∂φ₀/∂n) dS, which needs
//!   no diffraction problem and is a check on it.
//!
//! Forces per metre of wave amplitude, BODY axes about the reference point.

use super::deep_water::wave_part;
use super::far_field::far_field_damping;
use super::finite_depth::FiniteDepth;
use super::influence::{RankinePart, check_wetted, generalised_normal, solve_whole};
use super::rankine::Panel;
use super::symmetry::SymmetricPanels;
use super::wave::Wave;
use crate::physics::PhysicsError;
use crate::physics::waves::{Complex, ComplexVector6};
use faer::{Mat, c64};
use nalgebra::{Matrix6, Vector3};
use rayon::prelude::*;
use std::f64::consts::PI;

/// The body and the conditions every frequency shares.
#[derive(Debug, Clone)]
pub struct WaveProblem<'a> {
    /// The hull's wetted panels, then the lid's (if any), as the
    /// representatives of their symmetry ([`super::symmetry`]). The lid
    /// is an interior one on which the normal velocity is zero in every
    /// problem (the irregular frequencies' removal, [`super::lid`]);
    /// forces are integrated over the hull alone.
    pub body: &'a SymmetricPanels,
    /// The point moments and rotations are about (BODY axes, m).
    pub reference: Vector3<f64>,
    /// kg/m³.
    pub rho: f64,
    /// m/s².
    pub g: f64,
    /// β (rad), hydro's convention.
    pub headings: Vec<f64>,
    /// The water depth h (m); `f64::INFINITY` for deep water. A frequency
    /// with Kh ≥ [`super::finite_depth::DEEP_WATER_KH`] is solved as deep
    /// water.
    pub depth: f64,
}

/// The coefficients at one frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencySolution {
    /// rad/s.
    pub omega: f64,
    /// kg, kg·m, kg·m².
    pub added_mass: Matrix6<f64>,
    /// kg/s, kg·m/s, kg·m²/s.
    pub damping: Matrix6<f64>,
    /// X = Froude–Krylov + diffraction, per heading (N/m, N·m/m).
    pub excitation: Vec<ComplexVector6>,
    /// The Froude–Krylov part alone, per heading.
    pub froude_krylov: Vec<ComplexVector6>,
    /// X by Haskind's relation, per heading.
    pub haskind: Vec<ComplexVector6>,
    /// B from the energy flux far away ([`super::far_field`]), a check on
    /// `damping`.
    pub far_field_damping: Matrix6<f64>,
}

/// The incident potential φ₀ of unit amplitude at `p` and its gradient.
fn incident(p: &Vector3<f64>, wave: &Wave, omega: f64, g: f64, heading: f64) -> (c64, [c64; 3]) {
    let (c, s) = (heading.cos(), heading.sin());
    let k = wave.wavenumber;
    let phase = Complex::new(0.0, -k * (p.x * c + p.y * s)).exp() * Complex::new(0.0, g / omega);
    let (profile, slope) = wave.profile(p.z);
    let value = phase * profile;
    let along = value * Complex::new(0.0, -k);
    (value, [along * c, along * s, phase * slope])
}

/// A, B and X at `omega` (rad/s) for the problem, with the Rankine part
/// (image of the same sign) computed once for the panels.
pub fn solve_frequency(
    problem: &WaveProblem,
    rankine: &RankinePart,
    omega: f64,
) -> Result<FrequencySolution, PhysicsError> {
    let body = problem.body;
    if !(omega.is_finite() && omega > 0.0 && problem.g.is_finite() && problem.g > 0.0) {
        return Err(PhysicsError::InvalidValue {
            what: "frequency".into(),
            expected: "ω and g finite and positive (ω → 0 and ω → ∞ are bem::limits')".into(),
            got: format!("ω = {omega} rad/s, g = {} m/s²", problem.g),
        });
    }
    check_wetted(&body.panels[..body.hull.min(body.len())], true)?;
    let wave = Wave::new(omega, problem.g, problem.depth);
    let depth = finite_depth(&wave, rankine)?;
    let (system, potential) = assemble(body, rankine, wave.k, depth.as_ref());
    let panels = body.whole();
    let hull = body.whole_hull().min(panels.len());
    let headings = problem.headings.len();
    let normals: Vec<[f64; 6]> = panels
        .iter()
        .map(|p| generalised_normal(p, &problem.reference))
        .collect();
    // Right-hand sides: the six modes, then each heading's −∂φ₀/∂n.
    let incident_at: Vec<Vec<(c64, c64)>> = problem
        .headings
        .iter()
        .map(|&beta| {
            panels
                .iter()
                .map(|p| {
                    let (value, gradient) = incident(&p.centroid, &wave, omega, problem.g, beta);
                    let normal = gradient[0] * p.normal.x
                        + gradient[1] * p.normal.y
                        + gradient[2] * p.normal.z;
                    (value, normal)
                })
                .collect()
        })
        .collect();
    let rhs = Mat::<c64>::from_fn(panels.len(), 6 + headings, |i, c| {
        if i >= hull {
            Complex::new(0.0, 0.0)
        } else if c < 6 {
            Complex::new(normals[i][c], 0.0)
        } else {
            -incident_at[c - 6][i].1
        }
    });
    let (sources, phi) = solve_whole(body, &system, &potential, &rhs);
    let mut radiation = [[Complex::new(0.0, 0.0); 6]; 6];
    for (i, panel) in panels[..hull].iter().enumerate() {
        for row in 0..6 {
            let weight = -problem.rho * normals[i][row] * panel.area;
            for col in 0..6 {
                radiation[row][col] += phi[(i, col)] * weight;
            }
        }
    }
    let added_mass = Matrix6::from_fn(|r, c| radiation[r][c].re);
    let damping = Matrix6::from_fn(|r, c| -omega * radiation[r][c].im);
    let (excitation, froude_krylov, haskind) = excitations(
        &panels[..hull],
        &normals,
        &incident_at,
        &phi,
        omega * problem.rho,
    );
    let finite = added_mass
        .iter()
        .chain(damping.iter())
        .all(|v| v.is_finite())
        && excitation
            .iter()
            .chain(&haskind)
            .flat_map(|x| x.iter())
            .all(|c| c.re.is_finite() && c.im.is_finite());
    if !finite {
        return Err(PhysicsError::Singular(format!(
            "the panels' influence matrix is singular at ω = {omega} rad/s: panels overlap or a normal points into the body"
        )));
    }
    let far_field_damping = far_field_damping(&panels, &sources, &wave, omega, problem.rho);
    Ok(FrequencySolution {
        omega,
        added_mass,
        damping,
        excitation,
        froude_krylov,
        haskind,
        far_field_damping,
    })
}

/// The finite-depth Green function of the wave's frequency, if it is
/// solved in finite depth; the Rankine part must hold the bed's image at
/// that depth ([`RankinePart::with_bed`]).
fn finite_depth(wave: &Wave, rankine: &RankinePart) -> Result<Option<FiniteDepth>, PhysicsError> {
    let Some(h) = wave.depth else {
        return Ok(None);
    };
    if rankine.bed.as_ref().map(|b| b.depth) != Some(h) {
        return Err(PhysicsError::InvalidValue {
            what: "Rankine part".into(),
            expected: format!("the bed's image at the problem's depth, {h} m"),
            got: format!("{:?}", rankine.bed.as_ref().map(|b| b.depth)),
        });
    }
    FiniteDepth::new(wave.k, h).map(Some)
}

/// Per heading, X by pressure (Froude–Krylov plus diffraction), its
/// Froude–Krylov part and X by Haskind's relation, over the hull's panels;
/// `incident_at[h][i]` is (φ₀, ∂φ₀/∂n) at panel i, column 6 + h of `phi`
/// the scattered potential, columns 0…5 the radiation potentials.
fn excitations(
    hull: &[Panel],
    normals: &[[f64; 6]],
    incident_at: &[Vec<(c64, c64)>],
    phi: &Mat<c64>,
    omega_rho: f64,
) -> (
    Vec<ComplexVector6>,
    Vec<ComplexVector6>,
    Vec<ComplexVector6>,
) {
    let pressure = Complex::new(0.0, omega_rho);
    let mut excitation = Vec::with_capacity(incident_at.len());
    let mut froude_krylov = Vec::with_capacity(incident_at.len());
    let mut haskind = Vec::with_capacity(incident_at.len());
    for (h, at) in incident_at.iter().enumerate() {
        let (mut total, mut fk, mut reciprocal) = (
            ComplexVector6::zeros(),
            ComplexVector6::zeros(),
            ComplexVector6::zeros(),
        );
        for (i, panel) in hull.iter().enumerate() {
            let (phi0, dphi0) = at[i];
            let scattered = phi[(i, 6 + h)];
            for mode in 0..6 {
                let weight = normals[i][mode] * panel.area;
                fk[mode] += pressure * phi0 * weight;
                total[mode] += pressure * (phi0 + scattered) * weight;
                reciprocal[mode] +=
                    pressure * (phi0 * weight - phi[(i, mode)] * dphi0 * panel.area);
            }
        }
        excitation.push(total);
        froude_krylov.push(fk);
        haskind.push(reciprocal);
    }
    (excitation, froude_krylov, haskind)
}

/// Within this many source-panel diameters of the source's image, the wave
/// part is integrated over the panel rather than taken at its centroid: its
/// logarithm (and its gradient's 1/r) near the image varies across the
/// panel there.
const NEAR_IMAGE: f64 = 3.0;

/// How many (field, source) pairs of the body have the wave part
/// integrated over the source panel (within three diameters of its
/// image), the field points the representatives and the sources their
/// images: with the panel count, what a frequency's assembly costs.
pub fn near_image_pairs(body: &SymmetricPanels) -> usize {
    body.images
        .iter()
        .flatten()
        .collect::<Vec<_>>()
        .par_iter()
        .map(|source| {
            let image = Vector3::new(source.centroid.x, source.centroid.y, -source.centroid.z);
            let reach = NEAR_IMAGE * source.diameter;
            body.panels
                .iter()
                .filter(|field| (field.centroid - image).norm() < reach)
                .count()
        })
        .sum()
}

/// The points a side of the collapsed Gauss rule over each fan triangle,
/// within [`CLOSE_IMAGE`] diameters of the image and beyond it (where the
/// integrand is smoother and a quarter of the points do).
const NEAR_POINTS: usize = 4;
const FAR_POINTS: usize = 2;

/// Within this many source-panel diameters of the image, the finer rule.
const CLOSE_IMAGE: f64 = 1.5;

/// ∫ over the panel of the wave part W and its gradient at `field`: the
/// panel's fan triangles from its centroid, each mapped from the unit
/// square with the centroid at the collapsed side (Duffy 1982, "Quadrature
/// over a pyramid or cube of integrands with a singularity at a vertex",
/// SIAM J. Numer. Anal. 19), which absorbs a 1/r at the centroid and
/// weakens a logarithm, [`NEAR_POINTS`]² Gauss points each when `close`,
/// else [`FAR_POINTS`]².
fn integrated_wave_part(
    field: &Vector3<f64>,
    source: &Panel,
    k: f64,
    close: bool,
) -> (c64, nalgebra::Vector3<c64>) {
    static FINE: std::sync::OnceLock<Vec<(f64, f64)>> = std::sync::OnceLock::new();
    static COARSE: std::sync::OnceLock<Vec<(f64, f64)>> = std::sync::OnceLock::new();
    let rule = if close {
        FINE.get_or_init(|| super::quadrature::gauss_legendre(NEAR_POINTS))
    } else {
        COARSE.get_or_init(|| super::quadrature::gauss_legendre(FAR_POINTS))
    };
    let c = source.centroid;
    let m = source.vertices.len();
    let mut value = Complex::new(0.0, 0.0);
    let mut gradient = nalgebra::Vector3::<c64>::zeros();
    for e in 0..m {
        let (a, b) = (source.vertices[e], source.vertices[(e + 1) % m]);
        let twice_area = (a - c).cross(&(b - c)).dot(&source.normal);
        for (xu, wu) in rule {
            let u = 0.5 * (xu + 1.0);
            for (xv, wv) in rule {
                let v = 0.5 * (xv + 1.0);
                let point = c + (a - c + (b - a) * v) * u;
                let weight = 0.25 * wu * wv * u * twice_area;
                let (w, g) = wave_part(field, &point, k);
                value += w * weight;
                gradient += g * Complex::new(weight, 0.0);
            }
        }
    }
    (value, gradient)
}

/// The body condition's matrix and the potential's at K = `k`, in
/// [`RankinePart`]'s layout (a block of rows a character of the symmetry):
/// the Rankine part plus the wave part, −(1/4π) ∫ W and −(1/4π) n_i·∫∇W over
/// panel g·j at centroid i (one point, the centroid, unless the image is
/// near), combined by character; in finite depth the bed's image and the
/// smooth rest of [`FiniteDepth::correction`] (at the centroid) too;
/// column j (representative j's influence) a task.
fn assemble(
    body: &SymmetricPanels,
    rankine: &RankinePart,
    k: f64,
    depth: Option<&FiniteDepth>,
) -> (Mat<c64>, Mat<c64>) {
    let n = body.len();
    let characters = body.symmetry.characters();
    let rows = n * characters.len();
    let mut system = Mat::<c64>::zeros(rows, n);
    let mut potential = Mat::<c64>::zeros(rows, n);
    let scale = -1.0 / (4.0 * PI);
    system
        .par_col_iter_mut()
        .zip(potential.par_col_iter_mut())
        .enumerate()
        .for_each(|(j, (mut k_col, mut s_col))| {
            for (g, images) in body.images.iter().enumerate() {
                let source = &images[j];
                let image = Vector3::new(source.centroid.x, source.centroid.y, -source.centroid.z);
                for i in 0..n {
                    let field = &body.panels[i];
                    let to_image = (field.centroid - image).norm();
                    let area = Complex::new(source.area, 0.0);
                    let (mut w, mut gradient) = if to_image < NEAR_IMAGE * source.diameter {
                        let close = to_image < CLOSE_IMAGE * source.diameter;
                        integrated_wave_part(&field.centroid, source, k, close)
                    } else {
                        let (w, g) = wave_part(&field.centroid, &source.centroid, k);
                        (w * area, g * area)
                    };
                    if let Some(depth) = depth {
                        let (c, g) = depth.correction(&field.centroid, &source.centroid);
                        w += c * area;
                        gradient += g * area;
                    }
                    let normal = (gradient.x * field.normal.x
                        + gradient.y * field.normal.y
                        + gradient.z * field.normal.z)
                        * scale;
                    let w = w * scale;
                    for (c, chi) in characters.iter().enumerate() {
                        k_col[c * n + i] += normal * chi[g];
                        s_col[c * n + i] += w * chi[g];
                    }
                }
            }
            for i in 0..rows {
                let field = &body.panels[i % n];
                // The wave part's −2K/r₁ in ∂W/∂z, integrated exactly.
                let image = 2.0 * k * field.normal.z * rankine.image_source[(i, j)] / (4.0 * PI);
                let (bed_velocity, bed_potential) = match (&rankine.bed, depth) {
                    (Some(bed), Some(_)) => (bed.normal_velocity[(i, j)], bed.potential[(i, j)]),
                    _ => (0.0, 0.0),
                };
                k_col[i] +=
                    Complex::new(rankine.normal_velocity[(i, j)] + image + bed_velocity, 0.0);
                s_col[i] += Complex::new(rankine.potential[(i, j)] + bed_potential, 0.0);
            }
        });
    (system, potential)
}
