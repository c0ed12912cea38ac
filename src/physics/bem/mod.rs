//! Boundary elements: the potential flow about a body from its surface
//! panels, the first steps of the panel solver (issue 35). Constant-strength
//! source panels collocated at their centroids; the Rankine part of the
//! Green function integrated exactly ([`rankine`]); the added mass in the two
//! limits of frequency, where the free surface acts as a mirror
//! ([`limits`]). The wave part of the Green function (finite frequency) is
//! not here yet.
//!
//! Frames as the rest of the physics: BODY axes x forward, y starboard, z
//! down, the calm water at z = 0 and the fluid at z > 0; panel normals point
//! out of the body, into the fluid.
//!
//! May use: `physics::mesh` (panels from a mesh), `physics::linalg`, nalgebra.

pub mod limits;
pub mod rankine;
