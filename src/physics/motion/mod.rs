//! The body in motion: its added mass and damping A(ω), B(ω), the natural
//! periods (decoupled and coupled), the damped modes, the forced response,
//! the retardation functions of the Cummins equation, loading conditions
//! interpolated in draught, and motion in time (the integrators and the
//! time-domain runs).
//!
//! May use: the base modules of `physics` (vessel, frames, linalg,
//! plausibility, error) and `hydrostatics` (the restoring matrix), `mesh`
//! (a hull's exact restoring in time). Not `waves` or `loading`, which use
//! this.

pub mod added_mass;
pub mod conditions;
pub mod damped_modes;
pub mod period_study;
pub mod periods;
pub mod retardation;
pub mod simulate;
pub mod time_domain;
