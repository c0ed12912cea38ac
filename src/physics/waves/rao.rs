//! Motion RAOs: the steady response of the linear equation of motion to a
//! harmonic wave of unit amplitude.

use super::{ComplexVector3, ComplexVector6, Excitation, is_port_starboard_symmetric};
use crate::physics::PhysicsError;
use crate::physics::motion::periods::OscillationProblem;
use nalgebra::{Complex, Matrix6, Vector3};

/// The motion RAO ξ(ω) of `problem` under the excitation `x` (per unit wave
/// amplitude): [−ω² (M_RB + A(ω)) + iω (B(ω) + B_ext) + G] ξ = X (Fossen
/// 2021, eq. 10.66 with the frequency-dependent coefficients of §5; G holds
/// the external springs K_p). Translations in m/m, rotations in rad/m. An
/// ω outside the added-mass data is an error, not an extrapolation.
pub fn motion_rao(
    problem: &OscillationProblem,
    omega: f64,
    x: &ComplexVector6,
) -> Result<ComplexVector6, PhysicsError> {
    let added = problem.added_mass.added_mass_at(omega).ok_or_else(|| {
        PhysicsError::NoSolution(format!(
            "ω = {omega} rad/s lies outside the added-mass data"
        ))
    })?;
    let mass = problem.rigid_body_mass + added;
    let damping = problem.added_mass.damping_at(omega) + problem.external_damping;
    let h: Matrix6<Complex<f64>> = Matrix6::from_fn(|i, j| {
        Complex::new(
            problem.restoring[(i, j)] - omega * omega * mass[(i, j)],
            omega * damping[(i, j)],
        )
    });
    let xi = h.lu().solve(x).ok_or_else(|| {
        PhysicsError::Singular(format!(
            "the equation of motion at ω = {omega} rad/s is singular (an unrestored, undamped DOF at resonance)"
        ))
    })?;
    if xi.iter().all(|c| c.re.is_finite() && c.im.is_finite()) {
        Ok(xi)
    } else {
        Err(PhysicsError::NonFinite(format!(
            "the RAO at ω = {omega} rad/s"
        )))
    }
}

/// Motion RAOs at every frequency and heading of an excitation table.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionRaos {
    pub omega: Vec<f64>,
    pub headings: Vec<f64>,
    /// `motion[h][k]`: ξ at heading h and frequency k.
    pub motion: Vec<Vec<ComplexVector6>>,
}

/// [`motion_rao`] at each (β, ω) of `excitation`.
pub fn motion_raos(
    problem: &OscillationProblem,
    excitation: &Excitation,
) -> Result<MotionRaos, PhysicsError> {
    let motion = excitation
        .force
        .iter()
        .map(|row| {
            row.iter()
                .zip(&excitation.omega)
                .map(|(x, &omega)| motion_rao(problem, omega, x))
                .collect::<Result<Vec<_>, _>>()
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(MotionRaos {
        omega: excitation.omega.clone(),
        headings: excitation.headings.clone(),
        motion,
    })
}

/// Frequencies a RAO table may be asked for: each heading's a complex 6 × 6
/// solve at each.
pub const RAO_FREQUENCIES: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 10_000,
    each: "a frequency of RAOs",
};

/// Headings × frequencies a RAO table may take: each a complex 6 × 6 solve
/// and a row of the table printed.
pub const RAO_TABLE_WORK: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 1_000_000,
    each: "a heading at a frequency",
};

/// Headings a RAO table may be asked for (a degree apart round the circle).
pub const RAO_HEADINGS: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 360,
    each: "a heading",
};

/// What a RAO table is asked for: the headings (rad, in [0, 2π)) or all the
/// data's, and the frequencies (rad/s) or all the data's.
#[derive(Debug, Clone, PartialEq)]
pub struct RaoRequest<'a> {
    pub problem: &'a OscillationProblem,
    pub excitation: &'a Excitation,
    pub headings: Option<&'a [f64]>,
    pub omegas: Option<&'a [f64]>,
}

/// The motion RAOs of a request, and whether any of its headings is the
/// mirror image of one of the data's (a hull symmetric about its centreline).
#[derive(Debug, Clone, PartialEq)]
pub struct RaoStudy {
    pub raos: MotionRaos,
    pub mirrored: bool,
    /// The headings (rad) asked for that lie between the data's: their
    /// excitation is interpolated ([`Excitation::at_heading`]).
    pub interpolated: Vec<f64>,
    /// How the excitation's frequencies met A and B's
    /// (`on_common_frequencies`).
    pub notices: Vec<crate::physics::Notice>,
}

/// The excitation at the frequencies where A(ω) and B(ω) are known too: a
/// frequency of the excitation outside the added-mass table's range is left
/// out, and where the excitation's frequencies are not the table's, A and B
/// are interpolated at them (a note says each); an excitation with no
/// frequency inside the table is an error naming both ranges. Constant
/// added mass holds at every frequency.
pub fn on_common_frequencies(
    problem: &OscillationProblem,
    excitation: &Excitation,
) -> Result<(Excitation, Vec<crate::physics::Notice>), PhysicsError> {
    use crate::physics::Notice;
    let crate::physics::motion::added_mass::AddedMass::Table(table) = &problem.added_mass else {
        return Ok((excitation.clone(), Vec::new()));
    };
    let (Some(&lo), Some(&hi)) = (table.omega.first(), table.omega.last()) else {
        return Err(PhysicsError::NoSolution(
            "the added-mass table is empty".into(),
        ));
    };
    let inside = |w: f64| w >= lo * (1.0 - 1e-9) && w <= hi * (1.0 + 1e-9);
    let keep: Vec<usize> = (0..excitation.omega.len())
        .filter(|&k| inside(excitation.omega[k]))
        .collect();
    let (x_lo, x_hi) = (
        excitation.omega[0],
        excitation.omega[excitation.omega.len() - 1],
    );
    if keep.is_empty() {
        return Err(PhysicsError::NoSolution(format!(
            "the excitation's frequencies ({x_lo:.4} to {x_hi:.4} rad/s) lie outside the added mass and damping's ({lo:.4} to {hi:.4} rad/s)"
        )));
    }
    let mut notices = Vec::new();
    let left_out = excitation.omega.len() - keep.len();
    if left_out > 0 {
        notices.push(Notice::Note(format!(
            "{left_out} of the excitation's {} frequencies lie outside the added mass and damping's ({lo:.4} to {hi:.4} rad/s): left out",
            excitation.omega.len()
        )));
    }
    let omega: Vec<f64> = keep.iter().map(|&k| excitation.omega[k]).collect();
    let own = |w: f64| table.omega.iter().any(|t| (t - w).abs() <= 1e-6 * w);
    let between = omega.iter().filter(|&&w| !own(w)).count();
    if between > 0 {
        notices.push(Notice::Note(format!(
            "{between} of the excitation's {} frequencies are not the added mass and damping's: A and B are interpolated there (linear in ω)",
            omega.len()
        )));
    } else if omega.len() < table.omega.iter().filter(|&&w| w > 0.0).count() {
        notices.push(Notice::Note(format!(
            "the excitation holds {} of the added mass and damping's {} frequencies: the RAOs are at those",
            omega.len(),
            table.omega.iter().filter(|&&w| w > 0.0).count()
        )));
    }
    let force = excitation
        .force
        .iter()
        .map(|row| keep.iter().map(|&k| row[k]).collect())
        .collect();
    Ok((
        Excitation::new(omega, excitation.headings.clone(), force)?,
        notices,
    ))
}

/// The excitation of one heading, and where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct HeadingExcitation {
    /// β (rad) in [0, 2π).
    pub heading: f64,
    /// X at each of the data's frequencies.
    pub force: Vec<ComplexVector6>,
    /// Taken from, or interpolated from, a mirror image of the data's.
    pub mirrored: bool,
    /// Interpolated between two of the data's headings.
    pub interpolated: bool,
}

/// What a study of one heading says about where its excitation came from:
/// interpolated between the data's headings, taken from their mirror images.
pub fn heading_notices(mirrored: bool, interpolated: bool) -> Vec<crate::physics::Notice> {
    use crate::physics::Notice;
    let mut notices = Vec::new();
    if interpolated {
        notices.push(Notice::Note(
            "the heading lies between the data's: the excitation interpolated there (linear in its real and imaginary parts)".into(),
        ));
    }
    if mirrored {
        notices.push(Notice::Note(
            "the hull is symmetric about its centreline: the heading is taken from the mirror images of the data's".into(),
        ));
    }
    notices
}

/// The headings of `excitation` completed, for a hull symmetric about its
/// centreline ([`is_port_starboard_symmetric`]), by their mirror images
/// ([`Excitation::mirrored`]).
fn completed(problem: &OscillationProblem, excitation: &Excitation) -> Excitation {
    if is_port_starboard_symmetric(problem) {
        excitation.mirrored()
    } else {
        excitation.clone()
    }
}

/// X(ω, β) at every frequency of the data for the heading β (rad): the
/// data's headings completed by their mirror images (`completed`), then
/// the heading's own or interpolated between its neighbours
/// ([`Excitation::at_heading`]); a heading outside them is an error naming
/// the headings there are.
pub fn heading_excitation(
    problem: &OscillationProblem,
    excitation: &Excitation,
    beta: f64,
) -> Result<HeadingExcitation, PhysicsError> {
    at_heading(&completed(problem, excitation), &excitation.headings, beta)
}

/// [`heading_excitation`] on data already completed; `original` are the
/// data's own headings.
fn at_heading(
    completed: &Excitation,
    original: &[f64],
    beta: f64,
) -> Result<HeadingExcitation, PhysicsError> {
    let Some((force, from)) = completed.at_heading(beta) else {
        let there: Vec<String> = completed
            .headings
            .iter()
            .map(|b| format!("{}", (b.to_degrees() * 1e6).round() / 1e6))
            .collect();
        return Err(PhysicsError::InvalidValue {
            what: "heading".into(),
            expected: format!("a heading within the data's ({}°)", there.join(", ")),
            got: format!("{}°", beta.to_degrees()),
        });
    };
    let own = |b: &f64| original.iter().any(|d| (d - b).abs() < 1e-9);
    Ok(HeadingExcitation {
        heading: beta.rem_euclid(2.0 * std::f64::consts::PI),
        force,
        mirrored: !from.iter().all(own),
        interpolated: from.len() > 1,
    })
}

/// The RAOs of `request`: all the data's headings completed by their mirror
/// images (`completed`), or those asked for ([`heading_excitation`]); at
/// the data's frequencies, or those asked for with the excitation
/// interpolated there ([`Excitation::at_frequencies`]) and A(ω), B(ω) as the
/// problem interpolates them.
pub fn rao_study(request: &RaoRequest) -> Result<RaoStudy, PhysicsError> {
    let (common, mut notices) = on_common_frequencies(request.problem, request.excitation)?;
    let headings = request
        .headings
        .map_or(2 * request.excitation.headings.len(), <[f64]>::len);
    let frequencies = request.omegas.map_or(common.omega.len(), <[f64]>::len);
    if headings * frequencies > RAO_TABLE_WORK.most {
        return Err(PhysicsError::InvalidValue {
            what: "RAO table".into(),
            expected: format!(
                "at most {} headings × frequencies (each {}): fewer --heading or --omegas",
                RAO_TABLE_WORK.most, RAO_TABLE_WORK.each
            ),
            got: format!("{headings} headings × {frequencies} frequencies"),
        });
    }
    notices.extend(
        crate::physics::hydrostatics::restoring::negative_restoring_warning(
            &request.problem.restoring,
        ),
    );
    let excitation = completed(request.problem, &common);
    let original = &request.excitation.headings;
    let mut interpolated = Vec::new();
    let mut mirrored = false;
    let chosen = match request.headings {
        None => {
            mirrored = excitation.headings.len() > original.len();
            excitation
        }
        Some(wanted) => {
            let mut rows = Vec::new();
            for &beta in wanted {
                let h = at_heading(&excitation, original, beta)?;
                if h.interpolated {
                    interpolated.push(h.heading);
                }
                mirrored |= h.mirrored;
                rows.push((h.heading, h.force));
            }
            // In increasing heading, each once (the excitation's order),
            // whatever order the headings were asked in.
            rows.sort_by(|a, b| a.0.total_cmp(&b.0));
            rows.dedup_by(|a, b| (a.0 - b.0).abs() < 1e-9);
            interpolated.sort_by(f64::total_cmp);
            interpolated.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
            let (headings, force) = rows.into_iter().unzip();
            Excitation {
                omega: excitation.omega.clone(),
                headings,
                force,
            }
        }
    };
    let chosen = match request.omegas {
        Some(omega) => chosen.at_frequencies(omega)?,
        None => chosen,
    };
    Ok(RaoStudy {
        raos: motion_raos(request.problem, &chosen)?,
        mirrored,
        interpolated,
        notices,
    })
}

/// The motion of the point at `r` from CO (BODY axes) for small rotations:
/// s_P = s + θ × r, θ = (φ, θ, ψ) (Fossen 2021, eq. 10.118). Velocity and
/// acceleration are iω and −ω² times it.
pub fn point_motion(xi: &ComplexVector6, r: &Vector3<f64>) -> ComplexVector3 {
    let s = ComplexVector3::new(xi[0], xi[1], xi[2]);
    let theta = ComplexVector3::new(xi[3], xi[4], xi[5]);
    let r = r.map(|v| Complex::new(v, 0.0));
    s + theta.cross(&r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::motion::added_mass::AddedMass;

    fn oscillator(m: f64, b: f64, c: f64) -> OscillationProblem {
        OscillationProblem {
            restoring: Matrix6::identity() * c,
            rigid_body_mass: Matrix6::identity() * m,
            added_mass: AddedMass::Constant {
                added_mass: Matrix6::zeros(),
                damping: Matrix6::identity() * b,
            },
            external_damping: Matrix6::zeros(),
        }
    }

    #[test]
    fn a_damped_oscillator_lags_by_its_closed_form_phase() {
        // ξ = X / (c − ω² m + iω b): |ξ| = X/√((c − ω²m)² + (ωb)²),
        // arg ξ = −atan2(ωb, c − ω²m).
        let (m, b, c, x) = (2.0, 0.6, 8.0, 3.0);
        let p = oscillator(m, b, c);
        for omega in [0.5, 2.0, 3.5] {
            let xi = motion_rao(
                &p,
                omega,
                &ComplexVector6::from_element(Complex::new(x, 0.0)),
            )
            .unwrap();
            let (re, im) = (c - omega * omega * m, omega * b);
            assert!((xi[3].norm() - x / re.hypot(im)).abs() < 1e-12);
            assert!((xi[3].arg() + im.atan2(re)).abs() < 1e-12);
        }
    }

    #[test]
    fn between_the_data_the_rao_is_the_interpolated_force_over_the_impedance() {
        // X linear in ω between 0.5 and 2 rad/s (exactly what the
        // interpolation makes of two points): ξ = X(ω) / (c − ω²m + iωb).
        let (m, b, c) = (2.0, 0.6, 8.0);
        let p = oscillator(m, b, c);
        let (x0, x1) = (Complex::new(3.0, -1.0), Complex::new(-0.5, 2.0));
        let excitation = Excitation::new(
            vec![0.5, 2.0],
            vec![std::f64::consts::PI],
            vec![vec![
                ComplexVector6::from_element(x0),
                ComplexVector6::from_element(x1),
            ]],
        )
        .unwrap();
        let omegas = [0.5, 0.8, 1.3, 2.0];
        let request = |omegas| RaoRequest {
            problem: &p,
            excitation: &excitation,
            headings: None,
            omegas,
        };
        let study = rao_study(&request(Some(&omegas))).unwrap();
        for (k, &w) in omegas.iter().enumerate() {
            let x = x0 + (x1 - x0) * Complex::new((w - 0.5) / 1.5, 0.0);
            let xi = x / Complex::new(c - w * w * m, w * b);
            let got = study.raos.motion[0][k][2];
            assert!((got - xi).norm() < 1e-12 * xi.norm(), "{w}: {got} {xi}");
        }
        // At the data's own frequencies, the data's RAOs exactly.
        let own = rao_study(&request(None)).unwrap();
        let asked = rao_study(&request(Some(&[0.5, 2.0]))).unwrap();
        assert_eq!(own.raos, asked.raos);
        // Outside them, refused with the range.
        let e = rao_study(&request(Some(&[2.5]))).unwrap_err();
        assert!(e.to_string().contains("0.5 to 2 rad/s"), "{e}");
    }

    #[test]
    fn an_undamped_resonance_is_an_error() {
        let p = oscillator(2.0, 0.0, 8.0);
        let x = ComplexVector6::from_element(Complex::new(1.0, 0.0));
        assert!(motion_rao(&p, 2.0, &x).is_err());
    }

    #[test]
    fn a_point_ahead_of_co_pitches_down_by_x_theta() {
        // A pitch θ (bow up) moves a point x ahead by −x θ in z: up, z being down.
        let mut xi = ComplexVector6::zeros();
        xi[4] = Complex::new(0.01, 0.002);
        let s = point_motion(&xi, &Vector3::new(50.0, 0.0, 0.0));
        assert_eq!(s[2], -xi[4] * 50.0);
        assert_eq!(s[0], Complex::new(0.0, 0.0));
    }
}
