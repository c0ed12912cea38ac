//! Waterplane properties: area, centre of flotation and second moments
//! (reference §3–§4), from an outline polygon, from form coefficients, or as the
//! rectangular upper bound.
//!
//! A rectangle 100 × 20 m: A = L B, I_T = L B³/12, I_L = B L³/12.
//!
//! ```
//! use hydro::physics::hydrostatics::waterplane::from_polygon;
//!
//! let w = from_polygon(&[[-50.0, -10.0], [50.0, -10.0], [50.0, 10.0], [-50.0, 10.0]]).unwrap();
//! assert!((w.area - 2000.0).abs() < 1e-9);
//! assert!((w.transverse_inertia - 100.0 * 8000.0 / 12.0).abs() < 1e-6);
//! assert!((w.longitudinal_inertia - 20.0 * 1e6 / 12.0).abs() < 1e-6);
//! ```

use crate::physics::PhysicsError;

/// The waterplane of a floating hull in BODY axes (x forward, y starboard).
///
/// Second moments are about axes through the centre of flotation CF; use the
/// `*_about_co` methods for the moments about CO.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Waterplane {
    /// A_wp (m²).
    pub area: f64,
    /// LCF: x of the CF from CO (m), usually negative.
    pub lcf: f64,
    /// TCF: y of the CF from CO (m).
    pub tcf: f64,
    /// I_T = ∬ (y − TCF)² dA about the CF (m⁴).
    pub transverse_inertia: f64,
    /// I_L = ∬ (x − LCF)² dA about the CF (m⁴).
    pub longitudinal_inertia: f64,
    /// ∬ (x − LCF)(y − TCF) dA about the CF (m⁴).
    pub product_inertia: f64,
    /// True when the values are the rectangular upper bound, not the hull's own.
    pub is_upper_bound: bool,
}

impl Waterplane {
    /// A waterplane from its integrals about CO: A = ∬dA, ∬x, ∬y, ∬x², ∬y², ∬xy,
    /// with the second moments moved to the CF by the parallel-axis theorem.
    pub fn from_moments_about_co(
        area: f64,
        sx: f64,
        sy: f64,
        sxx: f64,
        syy: f64,
        sxy: f64,
    ) -> Waterplane {
        let lcf = sx / area;
        let tcf = sy / area;
        Waterplane {
            area,
            lcf,
            tcf,
            transverse_inertia: syy - area * tcf * tcf,
            longitudinal_inertia: sxx - area * lcf * lcf,
            product_inertia: sxy - area * lcf * tcf,
            is_upper_bound: false,
        }
    }

    /// No waterplane (a body wholly under water or clear of it).
    pub fn none() -> Waterplane {
        Waterplane {
            area: 0.0,
            lcf: 0.0,
            tcf: 0.0,
            transverse_inertia: 0.0,
            longitudinal_inertia: 0.0,
            product_inertia: 0.0,
            is_upper_bound: false,
        }
    }

    /// ∬ x dA about CO (m³).
    pub fn first_moment_x(&self) -> f64 {
        self.area * self.lcf
    }
    /// ∬ y dA about CO (m³).
    pub fn first_moment_y(&self) -> f64 {
        self.area * self.tcf
    }
    /// ∬ y² dA about CO (m⁴), by the parallel-axis theorem.
    pub fn transverse_inertia_about_co(&self) -> f64 {
        self.transverse_inertia + self.area * self.tcf * self.tcf
    }
    /// ∬ x² dA about CO (m⁴).
    pub fn longitudinal_inertia_about_co(&self) -> f64 {
        self.longitudinal_inertia + self.area * self.lcf * self.lcf
    }
    /// ∬ x y dA about CO (m⁴).
    pub fn product_inertia_about_co(&self) -> f64 {
        self.product_inertia + self.area * self.lcf * self.tcf
    }
}

/// Rectangular waterplane L × B centred on CO: the upper bounds I_L = L³B/12 and
/// I_T = B³L/12 of reference §4.
pub fn rectangular_bound(length: f64, beam: f64) -> Waterplane {
    Waterplane {
        area: length * beam,
        lcf: 0.0,
        tcf: 0.0,
        transverse_inertia: beam.powi(3) * length / 12.0,
        longitudinal_inertia: length.powi(3) * beam / 12.0,
        product_inertia: 0.0,
        is_upper_bound: true,
    }
}

/// The factor k in I_T = k B³ L / 12 estimated from the waterplane coefficient:
/// k = 6 C_w³ / ((1 + C_w)(1 + 2 C_w)) (the ship-by-coefficients example of the
/// core-calculator issue; equals 1 for C_w = 1, the rectangle).
pub fn transverse_inertia_factor(waterplane_coefficient: f64) -> f64 {
    let c = waterplane_coefficient;
    6.0 * c.powi(3) / ((1.0 + c) * (1.0 + 2.0 * c))
}

/// A waterplane estimated from form coefficients: A_wp = C_w L B,
/// I_T = k(C_w) B³ L / 12 ([`transverse_inertia_factor`]) and
/// I_L = c_IL L³ B / 12, with the CF at (LCF, 0).
pub fn from_coefficients(
    length: f64,
    beam: f64,
    waterplane_coefficient: f64,
    longitudinal_inertia_coefficient: f64,
    lcf: f64,
) -> Waterplane {
    Waterplane {
        area: waterplane_coefficient * length * beam,
        lcf,
        tcf: 0.0,
        transverse_inertia: transverse_inertia_factor(waterplane_coefficient)
            * beam.powi(3)
            * length
            / 12.0,
        longitudinal_inertia: longitudinal_inertia_coefficient * length.powi(3) * beam / 12.0,
        product_inertia: 0.0,
        is_upper_bound: false,
    }
}

/// The full outline from a starboard half given as an open path of (x, y ≥ 0)
/// points: the path, then its mirror image (x, −y) walked back. Points on the
/// centreline are not doubled.
pub fn mirror_starboard_half(half: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut full: Vec<[f64; 2]> = half.to_vec();
    for p in half.iter().rev() {
        if p[1] != 0.0 {
            full.push([p[0], -p[1]]);
        }
    }
    full
}

/// Exact waterplane integrals of a simple polygon (either orientation) by Green's
/// theorem: A, ∬x, ∬y, ∬x², ∬y², ∬xy, then moved to the centroid.
pub fn from_polygon(points: &[[f64; 2]]) -> Result<Waterplane, PhysicsError> {
    if points.len() < 3 {
        return Err(PhysicsError::InvalidValue {
            what: "waterplane outline".into(),
            expected: "at least 3 points".into(),
            got: format!("{} points", points.len()),
        });
    }
    if let Some((first, second)) = first_self_intersection(points) {
        return Err(PhysicsError::SelfIntersectingPolygon { first, second });
    }
    let (mut a, mut sx, mut sy, mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    let n = points.len();
    for i in 0..n {
        let [x0, y0] = points[i];
        let [x1, y1] = points[(i + 1) % n];
        let c = x0 * y1 - x1 * y0;
        a += c;
        sx += (x0 + x1) * c;
        sy += (y0 + y1) * c;
        sxx += (x0 * x0 + x0 * x1 + x1 * x1) * c;
        syy += (y0 * y0 + y0 * y1 + y1 * y1) * c;
        sxy += (x0 * y1 + 2.0 * x0 * y0 + 2.0 * x1 * y1 + x1 * y0) * c;
    }
    // Clockwise outlines give negative signed integrals; all six flip together.
    let sign = a.signum();
    let area = 0.5 * a * sign;
    if area <= 0.0 {
        return Err(PhysicsError::InvalidValue {
            what: "waterplane outline".into(),
            expected: "a polygon enclosing a positive area".into(),
            got: "zero area".into(),
        });
    }
    Ok(Waterplane::from_moments_about_co(
        area,
        sx * sign / 6.0,
        sy * sign / 6.0,
        sxx * sign / 12.0,
        syy * sign / 12.0,
        sxy * sign / 24.0,
    ))
}

/// The first pair of non-adjacent edges that touch or cross, if any (edge i runs
/// from point i to point i+1). O(n²), ample for hand-written outlines.
pub fn first_self_intersection(points: &[[f64; 2]]) -> Option<(usize, usize)> {
    let n = points.len();
    for i in 0..n {
        for j in (i + 1)..n {
            let adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if adjacent {
                continue;
            }
            if segments_intersect(
                points[i],
                points[(i + 1) % n],
                points[j],
                points[(j + 1) % n],
            ) {
                return Some((i, j));
            }
        }
    }
    None
}

fn segments_intersect(p1: [f64; 2], p2: [f64; 2], q1: [f64; 2], q2: [f64; 2]) -> bool {
    let orient = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    };
    let on_segment = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        c[0] >= a[0].min(b[0])
            && c[0] <= a[0].max(b[0])
            && c[1] >= a[1].min(b[1])
            && c[1] <= a[1].max(b[1])
    };
    let d1 = orient(q1, q2, p1);
    let d2 = orient(q1, q2, p2);
    let d3 = orient(p1, p2, q1);
    let d4 = orient(p1, p2, q2);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on_segment(q1, q2, p1))
        || (d2 == 0.0 && on_segment(q1, q2, p2))
        || (d3 == 0.0 && on_segment(p1, p2, q1))
        || (d4 == 0.0 && on_segment(p1, p2, q2))
}

/// A_wp(ζ) against sinkage ζ, for the nonlinear heave term of reference §3.
#[derive(Debug, Clone, PartialEq)]
pub struct AreaTable {
    /// Sinkage ζ (m), strictly increasing, spanning 0.
    pub sinkage: Vec<f64>,
    /// A_wp at each sinkage (m²).
    pub area: Vec<f64>,
}

impl AreaTable {
    /// δ∇(z) = ∫₀^z A_wp(ζ) dζ with A_wp linear between rows (exact for that
    /// interpolation) and constant beyond the ends of the table (wall-sided).
    pub fn volume_change(&self, z: f64) -> f64 {
        let (lo, hi) = if z >= 0.0 { (0.0, z) } else { (z, 0.0) };
        let sign = if z >= 0.0 { 1.0 } else { -1.0 };
        // Integrate the piecewise-linear A over [lo, hi] segment by segment.
        let mut breaks: Vec<f64> = vec![lo];
        breaks.extend(self.sinkage.iter().copied().filter(|&s| s > lo && s < hi));
        breaks.push(hi);
        let mut sum = 0.0;
        for w in breaks.windows(2) {
            sum += 0.5 * (w[1] - w[0]) * (self.area_at(w[0]) + self.area_at(w[1]));
        }
        sign * sum
    }

    /// A_wp(ζ), linear between rows, held constant beyond the ends.
    pub fn area_at(&self, zeta: f64) -> f64 {
        let s = &self.sinkage;
        let n = s.len();
        if zeta <= s[0] {
            return self.area[0];
        }
        if zeta >= s[n - 1] {
            return self.area[n - 1];
        }
        let k = s.partition_point(|&v| v <= zeta).clamp(1, n - 1);
        let t = (zeta - s[k - 1]) / (s[k] - s[k - 1]);
        self.area[k - 1] + t * (self.area[k] - self.area[k - 1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rectangle(x0: f64, x1: f64, y0: f64, y1: f64) -> Vec<[f64; 2]> {
        vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
    }

    #[test]
    fn offset_rectangle_matches_closed_form() {
        // L = 10 along x in [-2, 8], B = 4 along y in [1, 5]: centroid (3, 3),
        // I about the centroid B L³/12 and L B³/12, product zero.
        let wp = from_polygon(&rectangle(-2.0, 8.0, 1.0, 5.0)).unwrap();
        assert!((wp.area - 40.0).abs() < 1e-12);
        assert!((wp.lcf - 3.0).abs() < 1e-12 && (wp.tcf - 3.0).abs() < 1e-12);
        assert!((wp.longitudinal_inertia - 4.0 * 1000.0 / 12.0).abs() < 1e-9);
        assert!((wp.transverse_inertia - 10.0 * 64.0 / 12.0).abs() < 1e-9);
        assert!(wp.product_inertia.abs() < 1e-9);
        assert!((wp.product_inertia_about_co() - 40.0 * 9.0).abs() < 1e-9);
    }

    #[test]
    fn clockwise_equals_counterclockwise() {
        let mut pts = vec![[0.0, 0.0], [6.0, 0.0], [4.0, 3.0], [1.0, 2.0]];
        let a = from_polygon(&pts).unwrap();
        pts.reverse();
        let b = from_polygon(&pts).unwrap();
        assert!((a.area - b.area).abs() < 1e-12);
        assert!((a.product_inertia - b.product_inertia).abs() < 1e-12);
    }

    #[test]
    fn right_triangle_product_of_inertia() {
        // Right triangle legs a (x) and b (y) at the origin: about its centroid
        // I_xy = −a²b²/72, I_x(about x-axis, ∬y²) = a b³/36 (standard tables).
        let (a, b) = (6.0, 3.0);
        let wp = from_polygon(&[[0.0, 0.0], [a, 0.0], [0.0, b]]).unwrap();
        assert!((wp.product_inertia + a * a * b * b / 72.0).abs() < 1e-9);
        assert!((wp.transverse_inertia - a * b.powi(3) / 36.0).abs() < 1e-9);
        assert!((wp.longitudinal_inertia - b * a.powi(3) / 36.0).abs() < 1e-9);
    }

    #[test]
    fn mirrored_half_equals_full_outline() {
        let half = vec![[-5.0, 0.0], [-5.0, 2.0], [3.0, 2.0], [5.0, 0.0]];
        let full = mirror_starboard_half(&half);
        assert_eq!(full.len(), 6);
        let wp = from_polygon(&full).unwrap();
        // Rectangle 8 × 4 plus a triangle of base 4 and height 2.
        assert!((wp.area - (32.0 + 4.0)).abs() < 1e-12);
        assert!(wp.tcf.abs() < 1e-12);
    }

    #[test]
    fn bow_tie_is_rejected() {
        let pts = vec![[0.0, 0.0], [4.0, 4.0], [4.0, 0.0], [0.0, 4.0]];
        assert!(matches!(
            from_polygon(&pts),
            Err(PhysicsError::SelfIntersectingPolygon { .. })
        ));
    }

    #[test]
    fn coefficient_factor_is_one_for_rectangle() {
        assert!((transverse_inertia_factor(1.0) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn area_table_integral_of_linear_flare() {
        // A(ζ) = 100 + 10 ζ, tabulated at -2, 0, 3: ∫₀^z = 100 z + 5 z².
        let t = AreaTable {
            sinkage: vec![-2.0, 0.0, 3.0],
            area: vec![80.0, 100.0, 130.0],
        };
        for z in [-1.5, 0.7, 2.9] {
            assert!((t.volume_change(z) - (100.0 * z + 5.0 * z * z)).abs() < 1e-9);
        }
        // Beyond the table the hull is wall-sided: ∫₀^4 = 100·3 + 45 + 130·1.
        assert!((t.volume_change(4.0) - (300.0 + 45.0 + 130.0)).abs() < 1e-9);
    }
}
