//! Hydrostatics of a vessel described by its particulars (Fossen's Chapter
//! 4, §2–§4): the restoring forces g(η) and the matrix G, the waterplane
//! and its moments, and the metacentric heights with their free-surface and
//! suspended-load corrections.
//!
//! May use: the base modules of `physics` (vessel, frames, error). A hull
//! given as a mesh is `mesh`'s.

pub mod restoring;
pub mod stability;
pub mod waterplane;
