//! The physics: pure functions over plain data. No file access, no printing.
//!
//! Frames and signs follow the reference page: BODY axes x forward, y starboard,
//! z down; DOF order surge, sway, heave, roll, pitch, yaw; SI units, angles in radians.

pub mod added_mass;
pub mod ballast;
pub mod conditions;
pub mod damped_modes;
pub mod error;
pub mod frames;
pub mod large_angle;
pub mod linalg;
pub mod mesh;
pub mod period_study;
pub mod periods;
pub mod plausibility;
pub mod restoring;
pub mod retardation;
pub mod simulate;
pub mod stability;
pub mod time_domain;
pub mod vessel;
pub mod waterplane;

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
