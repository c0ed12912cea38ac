//! The loading computer: tanks and their sounding tables, the spaces of
//! tanks and compartments inside the hull, large-angle stability of a
//! loading condition at free trim (the GZ curve and the criteria), damage
//! stability, still-water longitudinal strength, and ballast (the trim of
//! Fossen's §4.4 and the pretrimming simulation).
//!
//! May use: the base modules of `physics`, `hydrostatics` and `mesh` (a
//! condition stands on its closed hull).

pub mod ballast;
pub mod damage;
pub mod large_angle;
pub mod spaces;
pub mod strength;
pub mod tanks;
