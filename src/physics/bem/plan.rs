//! What a run will be before it starts: its panels (the hull's and the
//! lid's), its frequencies (given, or a default range the mesh resolves),
//! whether a finite depth is deep water at all of them, and what it will
//! cost in memory and time, so that a run that would not fit or not end
//! in seconds is said or refused up front.
//!
//! The mesh resolves a wave of at least [`PANELS_A_WAVELENGTH`] mean panel
//! diameters; a finite depth h is solved as deep water where
//! Kh ≥ [`DEEP_WATER_KH`] (K = ω²/g).

use super::lid::waterplane_lid;
use super::rankine::Panel;
use super::symmetry::{SymmetricPanels, Symmetry};
use crate::physics::PhysicsError;
use nalgebra::Vector3;

/// A wave shorter than this many mean panel diameters is not resolved.
pub const PANELS_A_WAVELENGTH: f64 = 5.0;

pub use super::finite_depth::{DEEP_WATER_KH, SHALLOWEST_KH};

/// The frequencies of a run without a list: this many, evenly spaced.
pub const DEFAULT_FREQUENCIES: usize = 20;

/// The panels a run solves: the hull's, then (with `lid`) the lid's,
/// square cells the size of the hull's mean panel ([`waterplane_lid`]);
/// none for a hull that does not reach the surface.
pub fn run_panels(hull: &[Panel], lid: bool) -> Vec<Panel> {
    let mut panels = hull.to_vec();
    if lid && !hull.is_empty() {
        panels.extend(waterplane_lid(hull, mean_diameter(hull)));
    }
    panels
}

/// The run's panels ([`run_panels`]) reduced by their symmetry: the given
/// planes (an error naming a panel without its mirror), or with `None`
/// the largest symmetry the hull and the lid have.
pub fn run_body(
    hull: &[Panel],
    lid: bool,
    symmetry: Option<Symmetry>,
) -> Result<SymmetricPanels, PhysicsError> {
    let panels = run_panels(hull, lid);
    match symmetry {
        None => Ok(SymmetricPanels::largest(&panels, hull.len())),
        Some(s) => SymmetricPanels::reduce(&panels, hull.len(), s),
    }
}

/// The largest extent of the panels' vertices (m).
pub fn extent(panels: &[Panel]) -> f64 {
    let (lo, hi) = panels.iter().flat_map(|p| p.vertices.iter()).fold(
        (Vector3::repeat(f64::MAX), Vector3::repeat(f64::MIN)),
        |(lo, hi), v| (lo.inf(v), hi.sup(v)),
    );
    (hi - lo).max()
}

/// The mean diameter of the panels (m).
pub fn mean_diameter(panels: &[Panel]) -> f64 {
    panels.iter().map(|p| p.diameter).sum::<f64>() / panels.len().max(1) as f64
}

/// The largest wavenumber (rad/m) the hull's panels resolve.
pub fn resolved_wavenumber(hull: &[Panel]) -> f64 {
    2.0 * std::f64::consts::PI / (PANELS_A_WAVELENGTH * mean_diameter(hull))
}

/// The default frequencies: [`DEFAULT_FREQUENCIES`] evenly spaced in ω from
/// kL = 0.05 (in water `depth` m deep, at least Kh = [`SHALLOWEST_KH`]) to
/// the smaller of kL = 20 and the resolved wavenumber (at least four times
/// the first), L the hull's largest extent, k = ω²/g.
pub fn default_frequencies(hull: &[Panel], g: f64, depth: f64) -> Vec<f64> {
    let length = extent(hull);
    // In finite depth no lower than the shallowest Kh solved.
    let k0 = (0.05 / length).max(SHALLOWEST_KH / depth);
    let k1 = (20.0 / length).min(resolved_wavenumber(hull)).max(4.0 * k0);
    let (w0, w1) = ((g * k0).sqrt(), (g * k1).sqrt());
    let last = (DEFAULT_FREQUENCIES - 1) as f64;
    (0..DEFAULT_FREQUENCIES)
        .map(|i| w0 + (w1 - w0) * i as f64 / last)
        .collect()
}

/// The frequencies whose wave the hull's panels do not resolve.
pub fn unresolved_frequencies(hull: &[Panel], omegas: &[f64], g: f64, depth: f64) -> Vec<f64> {
    let k = resolved_wavenumber(hull);
    omegas
        .iter()
        .copied()
        .filter(|&w| super::wave::Wave::new(w, g, depth).wavenumber > k)
        .collect()
}

/// How many of the run's frequencies a finite `depth` (m) solves as
/// finite depth (Kh < [`DEEP_WATER_KH`]; the others as deep water): an
/// error when the depth is not below the hull's deepest point, or a
/// frequency has Kh < [`SHALLOWEST_KH`].
pub fn finite_depth_frequencies(
    hull: &[Panel],
    omegas: &[f64],
    depth: f64,
    g: f64,
) -> Result<usize, PhysicsError> {
    let draught = hull
        .iter()
        .flat_map(|p| p.vertices.iter())
        .map(|v| v.z)
        .fold(0.0, f64::max);
    if depth.is_nan() || depth <= draught {
        return Err(PhysicsError::InvalidValue {
            what: "depth".into(),
            expected: format!("a depth below the hull's deepest point, {draught:.3} m"),
            got: format!("{depth} m"),
        });
    }
    let lowest = omegas.iter().copied().fold(f64::INFINITY, f64::min);
    if lowest * lowest / g * depth < SHALLOWEST_KH {
        return Err(PhysicsError::InvalidValue {
            what: "frequencies".into(),
            expected: format!(
                "ω²h/g ≥ {SHALLOWEST_KH} in finite depth, ω ≥ {:.4} rad/s in {depth} m (the finite-depth Green function is verified from there)",
                (SHALLOWEST_KH * g / depth).sqrt()
            ),
            got: format!("ω = {lowest} rad/s"),
        });
    }
    Ok(omegas
        .iter()
        .filter(|w| *w * *w / g * depth < DEEP_WATER_KH)
        .count())
}

/// The hull's panels too coarse for the gap under them in water `depth` m
/// deep: those within a diameter of the bed that are wider than twice the
/// clearance there (the flow in a gap narrower than half a panel is not
/// resolved by constant panels). `(count, largest diameter, smallest
/// clearance)` in m, `None` when there are none.
pub fn coarse_over_bed(hull: &[Panel], depth: f64) -> Option<(usize, f64, f64)> {
    let mut found: Option<(usize, f64, f64)> = None;
    for p in hull {
        let lowest = p
            .vertices
            .iter()
            .map(|v| v.z)
            .fold(f64::NEG_INFINITY, f64::max);
        let clearance = depth - lowest;
        if clearance < p.diameter && p.diameter > 2.0 * clearance {
            let (count, wide, gap) = found.unwrap_or((0, 0.0, f64::INFINITY));
            found = Some((count + 1, wide.max(p.diameter), gap.min(clearance)));
        }
    }
    found
}

/// Bytes of the matrices a run of `panels` panels (the whole body's hull
/// and lid) with a symmetry of `order` mirrors holds at once: three real
/// for the Rankine part and two complex a frequency (the system, the
/// potential's matrix), N²/order each ([`super::symmetry`]), and the LU's
/// copy of one block, (N/order)².
pub fn run_memory(panels: usize, order: usize) -> f64 {
    let n2 = (panels as f64) * (panels as f64);
    let order = order.max(1) as f64;
    n2 / order * (3.0 * 8.0 + 2.0 * 16.0) + n2 / (order * order) * 16.0
}

/// Seconds a run of `body` at `frequencies` frequencies takes on `threads`
/// threads, from the costs measured on this project's 2-core machine
/// (docs/bem.md): 0.05 µs a pair for the wave part at a centroid, 3.5 µs a
/// pair integrated near the image, the complex LU's N³ a block, and once
/// the Rankine part and the two limits' real LUs; a symmetry of order o
/// evaluates N²/o pairs and factorises o blocks of N/o. In finite depth
/// (`finite_depth` the frequencies solved so, `None` in deep water) each
/// such frequency adds its tables (0.022 s) and 0.26 µs a pair
/// ([`super::finite_depth`]), and the limit ω → ∞ over the bed 0.62 µs a
/// pair for its images.
pub fn run_seconds(
    body: &SymmetricPanels,
    frequencies: usize,
    finite_depth: Option<usize>,
    threads: usize,
) -> f64 {
    let order = body.symmetry.order() as f64;
    let whole = body.whole_len() as f64;
    let pairs = whole * whole / order;
    let block = whole / order;
    let near = super::frequency::near_image_pairs(body) as f64;
    let share = 2.0 / threads.max(1) as f64;
    let per_frequency = 4.6e-8 * pairs + 3.5e-6 * near + 6.0e-11 * block.powi(3) * order;
    let once = 1.5e-7 * pairs + 4.0e-11 * block.powi(3) * order;
    let depth = finite_depth.map_or(0.0, |count| {
        (0.022 + 2.6e-7 * pairs) * count as f64 + 6.2e-7 * pairs
    });
    (per_frequency * frequencies as f64 + depth + once) * share
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::bem::shapes::hemisphere;

    #[test]
    fn the_default_frequencies_end_where_the_mesh_resolves_the_wave() {
        // A hemisphere of 1 m, 8 × 32 panels: the last default wave is five
        // mean panel diameters long (kL = 20 is beyond it), none warned.
        let hull = hemisphere(1.0, 8, 32);
        let g = 9.81;
        let w = default_frequencies(&hull, g, f64::INFINITY);
        // In 0.1 m of water the first is the shallowest Kh solved.
        let shallow = default_frequencies(&hull, g, 0.1);
        assert!((shallow[0] * shallow[0] / g * 0.1 - SHALLOWEST_KH).abs() < 1e-12);
        assert_eq!(w.len(), DEFAULT_FREQUENCIES);
        let last = w[w.len() - 1];
        let wavelength = 2.0 * std::f64::consts::PI * g / (last * last);
        assert!((wavelength / (PANELS_A_WAVELENGTH * mean_diameter(&hull)) - 1.0).abs() < 1e-12);
        assert!(unresolved_frequencies(&hull, &w, g, f64::INFINITY).is_empty());
        assert_eq!(
            unresolved_frequencies(&hull, &[last * 1.01], g, f64::INFINITY).len(),
            1
        );
        // kL = 0.05 first, L = 2 m.
        assert!((w[0] * w[0] / g * 2.0 - 0.05).abs() < 1e-12);
    }

    #[test]
    fn a_depth_is_solved_as_deep_water_from_kh_eight() {
        let hull = hemisphere(1.0, 4, 16);
        let g = 9.81;
        let omega = (DEEP_WATER_KH * g / 10.0f64).sqrt();
        let count = |w: &[f64]| finite_depth_frequencies(&hull, w, 10.0, g).unwrap();
        assert_eq!(count(&[omega, 2.0 * omega]), 0);
        assert_eq!(count(&[0.99 * omega, omega, 0.5 * omega]), 2);
        assert!(finite_depth_frequencies(&hull, &[10.0], 0.9, g).is_err());
        assert!(finite_depth_frequencies(&hull, &[10.0], f64::NAN, g).is_err());
        let shallowest = (SHALLOWEST_KH * g / 10.0).sqrt();
        assert_eq!(count(&[shallowest * 1.001]), 1);
        assert!(finite_depth_frequencies(&hull, &[shallowest * 0.999], 10.0, g).is_err());
    }
}
