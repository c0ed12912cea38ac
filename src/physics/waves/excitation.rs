//! The first-order wave excitation of a body: X(ω, β) per unit wave
//! amplitude at the frequencies and headings of a hydrodynamic run.

use super::{Complex, ComplexVector3, ComplexVector6};
use crate::physics::PhysicsError;
use crate::physics::motion::periods::{AddedMass, OscillationProblem};
use nalgebra::{Matrix6, Vector3};

/// X(ω, β): the wave excitation force and moment per metre of wave amplitude
/// (N/m, N·m/m), BODY axes about CO, in the module's phase and heading
/// conventions.
#[derive(Debug, Clone, PartialEq)]
pub struct Excitation {
    /// ω (rad/s), strictly increasing, finite and positive.
    pub omega: Vec<f64>,
    /// β (rad) in [0, 2π), strictly increasing.
    pub headings: Vec<f64>,
    /// `force[h][k]`: X at heading h and frequency k.
    pub force: Vec<Vec<ComplexVector6>>,
}

/// S = diag(1, −1, 1, −1, 1, −1): the reflection y → −y of a 6-vector.
const REFLECTION: [f64; 6] = [1.0, -1.0, 1.0, -1.0, 1.0, -1.0];

impl Excitation {
    /// The data checked: ω increasing and positive, β increasing in [0, 2π),
    /// one finite vector a heading and frequency.
    pub fn new(
        omega: Vec<f64>,
        headings: Vec<f64>,
        force: Vec<Vec<ComplexVector6>>,
    ) -> Result<Excitation, PhysicsError> {
        let increasing = |v: &[f64]| v.windows(2).all(|w| w[0] < w[1]);
        let bad = |what: &str, expected: &str, got: String| PhysicsError::InvalidValue {
            what: what.into(),
            expected: expected.into(),
            got,
        };
        if omega.is_empty()
            || !increasing(&omega)
            || !omega.iter().all(|w| w.is_finite() && *w > 0.0)
        {
            return Err(bad(
                "excitation frequencies",
                "positive, finite and increasing",
                format!("{omega:?}"),
            ));
        }
        let full_turn = 2.0 * std::f64::consts::PI;
        if headings.is_empty()
            || !increasing(&headings)
            || !headings.iter().all(|b| (0.0..full_turn).contains(b))
        {
            return Err(bad(
                "excitation headings",
                "increasing, in [0°, 360°)",
                format!("{headings:?}"),
            ));
        }
        let shape =
            force.len() == headings.len() && force.iter().all(|row| row.len() == omega.len());
        if !shape {
            return Err(bad(
                "excitation table",
                "one vector a heading and frequency",
                format!("{} headings", force.len()),
            ));
        }
        if !force
            .iter()
            .flatten()
            .flat_map(|x| x.iter())
            .all(|c| c.re.is_finite() && c.im.is_finite())
        {
            return Err(PhysicsError::NonFinite("a wave excitation value".into()));
        }
        Ok(Excitation {
            omega,
            headings,
            force,
        })
    }

    /// The same excitation about CO when it is about the point P at `origin`
    /// from CO, with the incident wave's crest at P at t = 0. The moments gain
    /// r × F (X_CO = H(r)ᵀ X_P, reference §3), and the phase reference moves
    /// to CO: the wave whose crest is at CO is e^{−i k·r} times the one whose
    /// crest is at P, k = k (cos β, sin β, 0) the wave-number vector along the
    /// waves' travel (a point above or below CO keeps its phases).
    /// `wave_number(ω)` gives k (rad/m) from the dispersion relation.
    pub fn moved_to_co(
        &self,
        origin: &Vector3<f64>,
        wave_number: impl Fn(f64) -> Result<f64, PhysicsError>,
    ) -> Result<Excitation, PhysicsError> {
        let r = origin.map(|v| Complex::new(v, 0.0));
        let horizontal = origin.x != 0.0 || origin.y != 0.0;
        let k: Vec<f64> = if horizontal {
            self.omega
                .iter()
                .map(|&w| wave_number(w))
                .collect::<Result<_, _>>()?
        } else {
            vec![0.0; self.omega.len()]
        };
        let force = self
            .headings
            .iter()
            .zip(&self.force)
            .map(|(beta, row)| {
                let along = origin.x * beta.cos() + origin.y * beta.sin();
                row.iter()
                    .zip(&k)
                    .map(|(x, k)| {
                        let f = ComplexVector3::new(x[0], x[1], x[2]);
                        let m = ComplexVector3::new(x[3], x[4], x[5]) + r.cross(&f);
                        let shift = Complex::from_polar(1.0, -k * along);
                        ComplexVector6::new(f[0], f[1], f[2], m[0], m[1], m[2]) * shift
                    })
                    .collect()
            })
            .collect();
        Excitation::new(self.omega.clone(), self.headings.clone(), force)
    }

    /// The same excitation with its moments about the point P at `point`
    /// from the present reference: the forces stay and M_P = M − r × F
    /// (X_P = H(−r)ᵀ X, reference §3). The phases stay: they are the
    /// incident wave's at its own reference, which does not move with the
    /// point the moments are taken about (WAMIT manual §3: relative to the
    /// wave at X = Y = 0 whatever the body origin).
    pub fn moments_about(&self, point: &Vector3<f64>) -> Excitation {
        let r = point.map(|v| Complex::new(v, 0.0));
        let force = self
            .force
            .iter()
            .map(|row| {
                row.iter()
                    .map(|x| {
                        let f = ComplexVector3::new(x[0], x[1], x[2]);
                        let m = ComplexVector3::new(x[3], x[4], x[5]) - r.cross(&f);
                        ComplexVector6::new(f[0], f[1], f[2], m[0], m[1], m[2])
                    })
                    .collect()
            })
            .collect();
        Excitation {
            omega: self.omega.clone(),
            headings: self.headings.clone(),
            force,
        }
    }

    /// The same excitation at the frequencies `omega` (rad/s), linear in the
    /// real and imaginary parts between the data's ([`super::statistics::rao_at`],
    /// as MSS interpolates); a frequency outside the data's is an error
    /// naming their range.
    pub fn at_frequencies(&self, omega: &[f64]) -> Result<Excitation, PhysicsError> {
        let (lo, hi) = (self.omega[0], self.omega[self.omega.len() - 1]);
        let force = self
            .force
            .iter()
            .map(|row| {
                omega
                    .iter()
                    .map(|&w| {
                        super::statistics::rao_at(&self.omega, row, w).ok_or_else(|| {
                            PhysicsError::InvalidValue {
                                what: "frequency".into(),
                                expected: format!(
                                    "a frequency within the excitation's, {lo} to {hi} rad/s"
                                ),
                                got: format!("{w} rad/s"),
                            }
                        })
                    })
                    .collect::<Result<Vec<_>, _>>()
            })
            .collect::<Result<Vec<_>, _>>()?;
        Excitation::new(omega.to_vec(), self.headings.clone(), force)
    }

    /// X at every frequency for the heading β (rad): the data's own at one of
    /// its headings (within 1e-6 rad), else linear in the real and imaginary
    /// parts between the two headings either side (as MSS interpolates RAOs
    /// in direction), going round through 360° where the data cover the
    /// circle (the gap across 0° no wider than the widest between them).
    /// `None` outside the headings of data that do not go round; else the
    /// force and the data's headings it was taken from (one, or the two
    /// either side).
    pub fn at_heading(&self, beta: f64) -> Option<(Vec<ComplexVector6>, Vec<f64>)> {
        let full_turn = 2.0 * std::f64::consts::PI;
        let beta = beta.rem_euclid(full_turn);
        let h = &self.headings;
        let close = |a: f64, b: f64| {
            let d = (a - b).rem_euclid(full_turn);
            d.min(full_turn - d) < 1e-6
        };
        if let Some(k) = h.iter().position(|&b| close(b, beta)) {
            return Some((self.force[k].clone(), vec![h[k]]));
        }
        let n = h.len();
        let widest = h.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        let across_zero = h[0] + full_turn - h[n - 1];
        let round = n >= 2 && across_zero <= widest + 1e-9;
        let (lo, hi, t) = match h.iter().position(|&b| b > beta) {
            Some(0) | None if !round => return None,
            Some(0) => (n - 1, 0, (beta + full_turn - h[n - 1]) / across_zero),
            None => (n - 1, 0, (beta - h[n - 1]) / across_zero),
            Some(k) => (k - 1, k, (beta - h[k - 1]) / (h[k] - h[k - 1])),
        };
        let (a, b) = (Complex::new(1.0 - t, 0.0), Complex::new(t, 0.0));
        let force = self.force[lo]
            .iter()
            .zip(&self.force[hi])
            .map(|(x, y)| x * a + y * b)
            .collect();
        Some((force, vec![h[lo], h[hi]]))
    }

    /// The headings with, for each heading β the data lack, the mirror image
    /// of −β: X(−β) = S X(β), S = diag(1, −1, 1, −1, 1, −1). Valid for a body
    /// symmetric about its centreline plane ([`is_port_starboard_symmetric`]).
    pub fn mirrored(&self) -> Excitation {
        let full_turn = 2.0 * std::f64::consts::PI;
        let same = |a: f64, b: f64| {
            let d = (a - b).rem_euclid(full_turn);
            d.min(full_turn - d) < 1e-9
        };
        let mut all: Vec<(f64, Vec<ComplexVector6>)> = self
            .headings
            .iter()
            .copied()
            .zip(self.force.iter().cloned())
            .collect();
        for (beta, row) in self.headings.iter().zip(&self.force) {
            let mirror = (-beta).rem_euclid(full_turn) + 0.0;
            if !all.iter().any(|(b, _)| same(*b, mirror)) {
                let reflected = row
                    .iter()
                    .map(|x| ComplexVector6::from_fn(|i, _| x[i] * REFLECTION[i]))
                    .collect();
                all.push((mirror, reflected));
            }
        }
        all.sort_by(|a, b| a.0.total_cmp(&b.0));
        Excitation {
            omega: self.omega.clone(),
            headings: all.iter().map(|a| a.0).collect(),
            force: all.into_iter().map(|a| a.1).collect(),
        }
    }
}

/// Whether a problem is symmetric about the centreline plane: no matrix of it
/// (M_RB, G, B_ext, A(ω) and B(ω) at every frequency) couples the symmetric
/// DOFs (surge, heave, pitch) with the antisymmetric ones (sway, roll, yaw)
/// by more than 1e-9 of its largest entry.
pub fn is_port_starboard_symmetric(problem: &OscillationProblem) -> bool {
    let decoupled = |m: &Matrix6<f64>| {
        let scale = m.amax().max(f64::MIN_POSITIVE);
        (0..6).all(|i| (0..6).all(|j| (i % 2 == j % 2) || m[(i, j)].abs() <= 1e-9 * scale))
    };
    let coefficients: Vec<&Matrix6<f64>> = match &problem.added_mass {
        AddedMass::Table(t) => t
            .added_mass
            .iter()
            .chain(&t.damping)
            .chain(t.infinite_frequency.as_ref())
            .collect(),
        AddedMass::Constant {
            added_mass,
            damping,
        } => vec![added_mass, damping],
    };
    [
        &problem.rigid_body_mass,
        &problem.restoring,
        &problem.external_damping,
    ]
    .into_iter()
    .chain(coefficients)
    .all(decoupled)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vector(values: [f64; 6]) -> ComplexVector6 {
        ComplexVector6::from_fn(|i, _| Complex::new(values[i], -values[i]))
    }

    #[test]
    fn mirroring_adds_the_missing_side_with_the_antisymmetric_dofs_reversed() {
        let x = vector([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        let e = Excitation::new(
            vec![0.5],
            vec![0.0, 1.0, std::f64::consts::PI],
            vec![vec![x]; 3],
        )
        .unwrap();
        let m = e.mirrored();
        // 0 and π are their own mirrors; 1 rad gains 2π − 1.
        assert_eq!(m.headings.len(), 4);
        assert!((m.headings[3] - (2.0 * std::f64::consts::PI - 1.0)).abs() < 1e-15);
        let r = m.force[3][0];
        for i in 0..6 {
            assert_eq!(r[i], x[i] * REFLECTION[i]);
        }
    }

    #[test]
    fn a_force_below_co_adds_its_moment() {
        // A surge force of 1 N at 2 m below CO (z down) pitches the bow up:
        // M_y = (r × F)_y = r_z F_x = 2 N·m.
        let mut x = ComplexVector6::zeros();
        x[0] = Complex::new(1.0, 0.5);
        let e = Excitation::new(vec![0.5], vec![0.0], vec![vec![x]]).unwrap();
        let never = |_: f64| -> Result<f64, PhysicsError> { unreachable!() };
        let moved = e.moved_to_co(&Vector3::new(0.0, 0.0, 2.0), never).unwrap();
        assert_eq!(moved.force[0][0][4], x[0] * 2.0);
    }

    #[test]
    fn moments_about_a_point_are_the_transport_matrix_s_and_undo_each_other() {
        // X_P = H(−r)ᵀ X_CO with Fossen's H (frames::transport), on a
        // vector with all six parts; then back about CO from P.
        let x = ComplexVector6::from_fn(|i, _| Complex::new(1.0 + i as f64, 0.5 - i as f64));
        let e = Excitation::new(vec![0.7], vec![1.0], vec![vec![x]]).unwrap();
        let r = Vector3::new(3.0, -1.5, 2.0);
        let about = e.moments_about(&r).force[0][0];
        let h = crate::physics::frames::transport(&(-r)).transpose();
        let re = h * x.map(|c| c.re);
        let im = h * x.map(|c| c.im);
        for i in 0..6 {
            assert!((about[i] - Complex::new(re[i], im[i])).norm() < 1e-12);
        }
        let back = e.moments_about(&r).moments_about(&(-r)).force[0][0];
        assert!((back - x).norm() < 1e-12);
    }

    #[test]
    fn a_reference_aft_of_co_moves_the_phase_by_the_wave_travel_between() {
        // Heave force 1 with its crest at P, 10 m aft of CO. In head seas
        // (β = π, waves travelling aft) the crest reaches CO first, 10 m
        // sooner along the travel: referred to CO the force lags by k·10.
        let mut x = ComplexVector6::zeros();
        x[2] = Complex::new(1.0, 0.0);
        let pi = std::f64::consts::PI;
        let e = Excitation::new(vec![1.0], vec![0.5 * pi, pi], vec![vec![x]; 2]).unwrap();
        let k = 0.1;
        let moved = e
            .moved_to_co(&Vector3::new(-10.0, 0.0, 0.0), |_| Ok(k))
            .unwrap();
        let head = moved.force[1][0][2];
        assert!((head - Complex::from_polar(1.0, -k * 10.0)).norm() < 1e-15);
        // Beam seas: the crest lies along x, no shift; the moment of the
        // heave force 10 m aft about CO: M_y = r_z F_x − r_x F_z = 10.
        let beam = moved.force[0][0];
        assert!((beam[2] - Complex::new(1.0, 0.0)).norm() < 1e-15);
        assert!((beam[4] - Complex::new(10.0, 0.0)).norm() < 1e-15);
    }

    #[test]
    fn headings_between_the_datas_are_linear_and_go_round_when_the_data_do() {
        let deg = |d: f64| d.to_radians();
        let x = |v: f64| vec![ComplexVector6::from_element(Complex::new(v, -v))];
        // Every 90°: the circle is covered, 315° lies between 270° and 0°.
        let e = Excitation::new(
            vec![0.5],
            vec![0.0, deg(90.0), deg(180.0), deg(270.0)],
            vec![x(1.0), x(2.0), x(3.0), x(4.0)],
        )
        .unwrap();
        let (f, from) = e.at_heading(deg(135.0)).unwrap();
        assert_eq!(from, [deg(90.0), deg(180.0)]);
        assert!((f[0][0] - Complex::new(2.5, -2.5)).norm() < 1e-12);
        let (f, _) = e.at_heading(deg(315.0)).unwrap();
        assert!((f[0][0] - Complex::new(2.5, -2.5)).norm() < 1e-12);
        assert_eq!(
            e.at_heading(deg(-90.0)).unwrap(),
            (x(4.0), vec![deg(270.0)])
        );
        // 0°–180° only: nothing beyond.
        let half = Excitation::new(
            vec![0.5],
            vec![0.0, deg(90.0), deg(180.0)],
            vec![x(1.0), x(2.0), x(3.0)],
        )
        .unwrap();
        assert!(half.at_heading(deg(200.0)).is_none());
        assert!(half.at_heading(deg(45.0)).is_some());
    }

    #[test]
    fn bad_tables_are_refused() {
        let x = vector([1.0; 6]);
        assert!(Excitation::new(vec![1.0, 0.5], vec![0.0], vec![vec![x; 2]]).is_err());
        assert!(Excitation::new(vec![0.5], vec![7.0], vec![vec![x]]).is_err());
        assert!(Excitation::new(vec![0.5], vec![0.0], vec![vec![x; 2]]).is_err());
        let nan = vector([f64::NAN; 6]);
        assert!(Excitation::new(vec![0.5], vec![0.0], vec![vec![nan]]).is_err());
    }
}
