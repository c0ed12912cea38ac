//! A righting-lever curve given as samples GZ(φ_k): values between the samples,
//! areas, intercepts with a heeling lever, and the maximum, from the piecewise
//! cubic through each interval's four nearest samples.
//!
//! GZ = sin 2φ sampled every degree: its area to 30° is (1 − cos 60°)/2 and
//! its maximum 1 at 45°:
//!
//! ```
//! use hydro::physics::loading::large_angle::GzCurve;
//!
//! let angles: Vec<f64> = (0..=90).map(|d| (d as f64).to_radians()).collect();
//! let levers: Vec<f64> = angles.iter().map(|a| (2.0 * a).sin()).collect();
//! let curve = GzCurve::new(angles, levers).unwrap();
//! let area = curve.area(0.0, 30f64.to_radians());
//! assert!((area - 0.25).abs() < 1e-7);
//! let (at, largest) = curve.maximum(0.0, 90f64.to_radians());
//! assert!((at - 45f64.to_radians()).abs() < 1e-4 && (largest - 1.0).abs() < 1e-7);
//! ```

use crate::physics::PhysicsError;

/// A GZ curve: heel angles (rad, strictly increasing) and levers (m).
#[derive(Debug, Clone, PartialEq)]
pub struct GzCurve {
    angles: Vec<f64>,
    levers: Vec<f64>,
}

/// Three-point Gauss–Legendre nodes and weights on [−1, 1]: exact for the
/// cubic of an interval (and any polynomial up to degree 5).
const GAUSS: [(f64, f64); 3] = [
    (-0.774_596_669_241_483_4, 5.0 / 9.0),
    (0.0, 8.0 / 9.0),
    (0.774_596_669_241_483_4, 5.0 / 9.0),
];

impl GzCurve {
    /// A curve from samples; at least two, angles strictly increasing, all finite.
    pub fn new(angles: Vec<f64>, levers: Vec<f64>) -> Result<GzCurve, PhysicsError> {
        if angles.len() != levers.len() || angles.len() < 2 {
            return Err(PhysicsError::InvalidValue {
                what: "a GZ curve".into(),
                expected: "at least two (angle, lever) samples".into(),
                got: format!("{} angles and {} levers", angles.len(), levers.len()),
            });
        }
        if angles.iter().chain(&levers).any(|v| !v.is_finite()) {
            return Err(PhysicsError::NonFinite("a GZ curve sample".into()));
        }
        if angles.windows(2).any(|w| w[1] <= w[0]) {
            return Err(PhysicsError::InvalidValue {
                what: "GZ curve angles".into(),
                expected: "strictly increasing".into(),
                got: "a repeated or decreasing angle".into(),
            });
        }
        Ok(GzCurve { angles, levers })
    }

    pub fn angles(&self) -> &[f64] {
        &self.angles
    }

    pub fn levers(&self) -> &[f64] {
        &self.levers
    }

    /// The range of angles covered.
    pub fn range(&self) -> (f64, f64) {
        (self.angles[0], self.angles[self.angles.len() - 1])
    }

    /// The interval [φ_i, φ_i+1] that holds φ (clamped to the ends).
    fn interval(&self, phi: f64) -> usize {
        let n = self.angles.len();
        match self.angles.partition_point(|&a| a <= phi) {
            0 => 0,
            k if k >= n => n - 2,
            k => k - 1,
        }
    }

    /// The cubic of interval i (Lagrange through samples i−1..i+2, fewer at the
    /// ends) at φ.
    fn on_interval(&self, i: usize, phi: f64) -> f64 {
        let n = self.angles.len();
        let from = i.saturating_sub(1);
        let to = (i + 2).min(n - 1);
        let (a, g) = (&self.angles[from..=to], &self.levers[from..=to]);
        let mut value = 0.0;
        for j in 0..a.len() {
            let mut basis = 1.0;
            for m in 0..a.len() {
                if m != j {
                    basis *= (phi - a[m]) / (a[j] - a[m]);
                }
            }
            value += g[j] * basis;
        }
        value
    }

    /// GZ(φ), interpolated; outside the samples, the end intervals' cubics.
    pub fn value(&self, phi: f64) -> f64 {
        self.on_interval(self.interval(phi), phi)
    }

    /// ∫_a^b GZ dφ (m·rad), exact for the piecewise cubic.
    pub fn area(&self, a: f64, b: f64) -> f64 {
        if b < a {
            return -self.area(b, a);
        }
        let mut total = 0.0;
        let mut x = a;
        while x < b {
            let i = self.interval(x);
            let end = if i + 1 < self.angles.len() - 1 {
                self.angles[i + 1].min(b)
            } else {
                b
            };
            let end = if end <= x { b } else { end };
            let (mid, half) = ((x + end) / 2.0, (end - x) / 2.0);
            total += GAUSS
                .iter()
                .map(|(t, w)| w * self.on_interval(i, mid + half * t))
                .sum::<f64>()
                * half;
            x = end;
        }
        total
    }

    /// The angles in (from, to] at which GZ crosses `level`, in order: each
    /// interval's cubic sampled at 8 points and each sign change bisected to
    /// adjacent doubles (at most 200 halvings).
    pub fn crossings(&self, level: f64, from: f64, to: f64) -> Vec<f64> {
        self.crossings_of(&|_| level, from, to)
    }

    /// The angles in (from, to] at which GZ crosses the lever curve h(φ),
    /// as [`GzCurve::crossings`] finds them.
    pub fn crossings_of(&self, lever: &dyn Fn(f64) -> f64, from: f64, to: f64) -> Vec<f64> {
        let mut found = Vec::new();
        let f = |phi: f64| self.value(phi) - lever(phi);
        let mut edges: Vec<f64> = vec![from];
        edges.extend(self.angles.iter().copied().filter(|&a| a > from && a < to));
        edges.push(to);
        for w in edges.windows(2) {
            let steps = 8;
            for k in 0..steps {
                let a = w[0] + (w[1] - w[0]) * k as f64 / steps as f64;
                let b = w[0] + (w[1] - w[0]) * (k + 1) as f64 / steps as f64;
                let (fa, fb) = (f(a), f(b));
                if fb == 0.0 {
                    if found.last().is_none_or(|&l: &f64| l < b) {
                        found.push(b);
                    }
                } else if fa != 0.0 && fa.signum() != fb.signum() {
                    found.push(bisect(&f, a, b, fa));
                }
            }
        }
        found
    }

    /// The largest GZ in [from, to] and its angle: each interval's cubic sampled
    /// at 32 points, then the best bracket narrowed by golden sections.
    pub fn maximum(&self, from: f64, to: f64) -> (f64, f64) {
        let samples = 32 * (self.angles.len() - 1).max(1);
        let step = (to - from) / samples as f64;
        let (mut best, mut best_value) = (from, self.value(from));
        for k in 1..=samples {
            let phi = from + step * k as f64;
            let v = self.value(phi);
            if v > best_value {
                best = phi;
                best_value = v;
            }
        }
        let (mut a, mut b) = ((best - step).max(from), (best + step).min(to));
        let ratio = (5f64.sqrt() - 1.0) / 2.0;
        for _ in 0..100 {
            if b - a < 1e-12 {
                break;
            }
            let c = b - ratio * (b - a);
            let d = a + ratio * (b - a);
            if self.value(c) > self.value(d) {
                b = d;
            } else {
                a = c;
            }
        }
        let phi = (a + b) / 2.0;
        let v = self.value(phi);
        if v >= best_value {
            (phi, v)
        } else {
            (best, best_value)
        }
    }
}

/// A root of f in [a, b] given f(a) = fa with the other sign at b, to adjacent
/// doubles (at most 200 halvings).
pub(super) fn bisect(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64, mut fa: f64) -> f64 {
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        let fm = f(m);
        if fm == 0.0 {
            return m;
        }
        if fm.signum() == fa.signum() {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}
