//! Motion in waves: first-order wave excitation X(ω, β) per unit wave
//! amplitude, and the motion RAOs it drives through the frequency-domain
//! equation of motion (Fossen 2021, §10.2; reference §5's equation with a
//! wave force on its right-hand side).
//!
//! Conventions (derived in `docs/waves.md`): BODY axes about CO (x forward,
//! y starboard, z down); time dependence e^{iωt}, a quantity being
//! Re{ζ_a q e^{iωt}} with the incident wave's crest at CO at t = 0; the
//! heading β is the direction the waves travel in, measured from the bow
//! towards starboard: 0° following seas, 90° waves travelling to starboard
//! (coming from port), 180° head seas. This is MSS's convention; WAMIT's β is
//! measured towards port, so WAMIT's β is hydro's −β.
//!
//! A heaving body m + A33 = 1500 kg, C33 = 15 000 N/m, excited by 1 kN per
//! metre of wave: at ω = 1 rad/s the RAO is X / (C33 − ω²(m + A33)):
//!
//! ```
//! use hydro::physics::motion::added_mass::AddedMass;
//! use hydro::physics::motion::periods::OscillationProblem;
//! use hydro::physics::waves::{Complex, ComplexVector6, motion_rao};
//! use hydro::physics::Matrix6;
//!
//! let mut g = Matrix6::zeros();
//! g[(2, 2)] = 15_000.0;
//! let mut a = Matrix6::zeros();
//! a[(2, 2)] = 500.0;
//! let problem = OscillationProblem {
//!     restoring: g,
//!     rigid_body_mass: Matrix6::identity() * 1000.0,
//!     added_mass: AddedMass::Constant { added_mass: a, damping: Matrix6::zeros() },
//!     external_damping: Matrix6::zeros(),
//! };
//! let mut x = ComplexVector6::zeros();
//! x[2] = Complex::new(1000.0, 0.0);
//! let xi = motion_rao(&problem, 1.0, &x).unwrap();
//! assert!((xi[2].re - 1000.0 / (15_000.0 - 1500.0)).abs() < 1e-12);
//! assert!(xi[2].im.abs() < 1e-12);
//! ```

mod dispersion;
mod excitation;
pub mod irregular;
pub mod operability;
mod rao;
pub mod spectrum;
pub mod spreading;
pub mod statistics;
pub mod torsethaugen;

pub use dispersion::wave_number;
pub use excitation::{Excitation, is_port_starboard_symmetric};
pub use nalgebra::Complex;
pub use rao::{
    HeadingExcitation, MotionRaos, RAO_FREQUENCIES, RAO_HEADINGS, RAO_TABLE_WORK, RaoRequest,
    RaoStudy, heading_excitation, heading_notices, motion_rao, motion_raos, point_motion,
    rao_study,
};

/// A complex 6-vector: an amplitude and phase per DOF.
pub type ComplexVector6 = nalgebra::SVector<Complex<f64>, 6>;
/// A complex 3-vector: a point's motion.
pub type ComplexVector3 = nalgebra::SVector<Complex<f64>, 3>;
