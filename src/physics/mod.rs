//! The physics: pure functions over plain data. No file access, no printing.
//!
//! Frames and signs follow the reference page: BODY axes x forward, y starboard,
//! z down; DOF order surge, sway, heave, roll, pitch, yaw; SI units, angles in radians.
//!
//! The pieces chain: a box's waterplane from its mesh gives G33 = ρ g A_wp, and
//! the heave period follows, T3 = 2π √((m + A33)/(ρ g L B)):
//!
//! ```
//! use hydro::physics::motion::added_mass::AddedMass;
//! use hydro::physics::mesh::{Mesh, Position, closed_hydrostatics};
//! use hydro::physics::motion::periods::{OscillationProblem, decoupled_mode};
//! use hydro::physics::{Matrix6, Vector3};
//!
//! let (l, b, t, rho, g) = (40.0, 10.0, 4.0, 1025.0, 9.81);
//! let mesh = Mesh::cuboid(Vector3::new(-l / 2.0, -b / 2.0, -2.0), Vector3::new(l / 2.0, b / 2.0, t));
//! let h = closed_hydrostatics(&mesh, &Position::default()).unwrap();
//! let mass = rho * h.volume;
//! let a33 = 0.8 * mass;
//! let mut restoring = Matrix6::zeros();
//! restoring[(2, 2)] = rho * g * h.waterplane.area;
//! let mut added = Matrix6::zeros();
//! added[(2, 2)] = a33;
//! let problem = OscillationProblem {
//!     restoring,
//!     rigid_body_mass: Matrix6::identity() * mass,
//!     added_mass: AddedMass::Constant { added_mass: added, damping: Matrix6::zeros() },
//!     external_damping: Matrix6::zeros(),
//! };
//! let heave = decoupled_mode(&problem, 2, 0.5).unwrap();
//! let expected = 2.0 * std::f64::consts::PI * ((mass + a33) / (rho * g * l * b)).sqrt();
//! assert!((heave.period - expected).abs() < 1e-9 * expected);
//! ```

pub mod bem;
pub mod error;
pub mod frames;
pub mod hydrostatics;
pub mod linalg;
pub mod loading;
pub mod mesh;
pub mod motion;
pub mod plausibility;
pub mod vessel;
pub mod waves;

pub use error::PhysicsError;

/// Something the user should know about a result: a note (an estimate made,
/// a default taken) or a warning (the result holds, but trust it less).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Notice {
    Note(String),
    Warning(String),
}

/// How many values a computation takes before it would no longer end in a
/// few seconds, and what one value costs (for the message that refuses more).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WorkBound {
    pub most: usize,
    pub each: &'static str,
}
pub use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};
