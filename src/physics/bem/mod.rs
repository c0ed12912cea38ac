//! Boundary elements: the potential flow about a body from its surface
//! panels, the panel solver (issue 35). Constant-strength source panels
//! collocated at their centroids; the Rankine part of the Green function
//! integrated exactly ([`rankine`]) and computed once a run ([`influence`]);
//! the wave part of the deep-water Green function ([`deep_water`]); the
//! radiation and diffraction problems at a frequency ([`frequency`]), with
//! the irregular frequencies removed by an interior lid ([`lid`]); the added
//! mass in the two limits of frequency, where the free surface acts as a
//! mirror ([`limits`]); meshes of shapes with known answers ([`shapes`]);
//! the wetted panels of a hull mesh ([`wetted`]); the planes of symmetry
//! that split a run into independent blocks ([`symmetry`]); the damping from
//! the far field, a check ([`far_field`]); the water of finite depth
//! ([`finite_depth`]) and the wave of a frequency in it ([`wave`]); what a run will solve and cost
//! ([`plan`]) and the run over every frequency ([`run`]).
//!
//! Frames as the rest of the physics: BODY axes x forward, y starboard, z
//! down, the calm water at z = 0 and the fluid at z > 0; panel normals point
//! out of the body, into the fluid.
//!
//! May use: `physics::mesh` (panels from a mesh), `physics::linalg`,
//! `physics::waves` (its complex types and excitation),
//! `physics::motion::added_mass` (the frequency table a run fills),
//! nalgebra, faer, rayon, libm.

pub mod deep_water;
pub mod far_field;
pub mod finite_depth;
pub mod frequency;
pub mod influence;
pub mod lid;
pub mod limits;
pub mod plan;
pub mod quadrature;
pub mod rankine;
pub mod run;
pub mod shapes;
pub mod symmetry;
pub mod wave;
pub mod wetted;
