//! Hydrostatics from a hull surface mesh: the mesh and its topology, clipping
//! at the waterplane and the surface integrals, restoring matrices, tables over
//! drafts, and the floating equilibrium.
//!
//! The mesh is in BODY axes (x forward, y starboard, z down) with outward
//! normals. A floating position is the heave z (down), heel φ and trim θ of the
//! body frame; earth-fixed points are p_e = R(φ, θ) p + [0, 0, z] with
//! R = R_y(θ) R_x(φ) (Fossen's zyx convention at ψ = 0), water where z_e > 0.

mod equilibrium;
mod integrals;
mod lid;
mod restoring;
mod tables;
mod topology;

pub use equilibrium::{Equilibrium, find_equilibrium};
pub use integrals::{
    MeshHydrostatics, Position, Quadrature, hydrostatics, hydrostatics_and_areas, rotation,
    waterplane_areas,
};
pub use lid::closed_hydrostatics;
pub use restoring::{fossen_restoring_matrix, wamit_restoring_matrix};
pub use tables::{HydrostaticRow, hydrostatic_row, hydrostatic_table};
pub use topology::{MAX_VERTICES, Mesh, MeshReport};
