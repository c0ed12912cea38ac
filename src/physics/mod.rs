//! The physics: pure functions over plain data. No file access, no printing.
//!
//! Frames and signs follow the reference page: BODY axes x forward, y starboard,
//! z down; DOF order surge, sway, heave, roll, pitch, yaw; SI units, angles in radians.

pub mod ballast;
pub mod conditions;
pub mod damped_modes;
pub mod error;
pub mod frames;
pub mod large_angle;
pub mod linalg;
pub mod mesh;
pub mod periods;
pub mod restoring;
pub mod retardation;
pub mod simulate;
pub mod stability;
pub mod vessel;
pub mod waterplane;

pub use error::PhysicsError;
pub use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};
