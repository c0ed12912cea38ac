//! Hydrostatics from a hull surface mesh: the mesh and its topology, clipping
//! at the waterplane and the surface integrals, restoring matrices, tables over
//! drafts, and the floating equilibrium.
//!
//! The mesh is in BODY axes (x forward, y starboard, z down) with outward
//! normals. A floating position is the heave z (down), heel φ and trim θ of the
//! body frame; earth-fixed points are p_e = R(φ, θ) p + [0, 0, z] with
//! R = R_y(θ) R_x(φ) (Fossen's zyx convention at ψ = 0), water where z_e > 0.
//!
//! A closed box 40 × 10 m, 4 m below the waterline and 2 m above: ∇ = L B T,
//! the centre of buoyancy T/2 down, BM_T = B²/(12 T).
//!
//! ```
//! use hydro::physics::mesh::{Mesh, Position, closed_hydrostatics};
//! use hydro::physics::Vector3;
//!
//! let (l, b, t, f) = (40.0, 10.0, 4.0, 2.0);
//! // From the keel (z = t, BODY z is down) to the deck (z = −f).
//! let mesh = Mesh::cuboid(Vector3::new(-l / 2.0, -b / 2.0, -f), Vector3::new(l / 2.0, b / 2.0, t));
//! assert!(mesh.is_closed());
//! let h = closed_hydrostatics(&mesh, &Position::default()).unwrap();
//! assert!((h.volume - l * b * t).abs() < 1e-9);
//! assert!((h.centre_of_buoyancy.z - t / 2.0).abs() < 1e-9);
//! let bm_t = h.waterplane.transverse_inertia / h.volume;
//! assert!((bm_t - b * b / (12.0 * t)).abs() < 1e-9);
//! ```

mod clip;
mod datum;
mod equilibrium;
mod hull_state;
mod integrals;
mod lid;
mod restoring;
mod slabs;
mod tables;
mod topology;

use nalgebra::Vector3;
use rayon::prelude::*;

/// Below this many vertices the per-vertex work is done on the calling thread:
/// handing a small job to rayon's pool costs a futex wake and wait a call, more
/// than it saves, and a time integration or GZ curve makes thousands of calls.
const PARALLEL_VERTICES: usize = 32_768;

/// `f` of every vertex, in order: in parallel for a large mesh.
fn map_vertices<R: Send>(
    vertices: &[Vector3<f64>],
    f: impl Fn(&Vector3<f64>) -> R + Sync + Send,
) -> Vec<R> {
    if vertices.len() < PARALLEL_VERTICES {
        vertices.iter().map(f).collect()
    } else {
        vertices.par_iter().map(f).collect()
    }
}

/// `f` of every chunk index 0..n, in order: in parallel when there are several.
fn map_chunks<T: Send>(n: usize, f: impl Fn(usize) -> T + Sync + Send) -> Vec<T> {
    if n <= 1 {
        (0..n).map(f).collect()
    } else {
        (0..n).into_par_iter().map(f).collect()
    }
}

pub use clip::{HalfSpace, clip_closed, clip_to_convex, convex_region};
pub use datum::{Datum, hull_datum};
pub use equilibrium::{Equilibrium, find_equilibrium};
pub use hull_state::{HullNotice, HullRequest, HullRestoring, HullState, hull_state};
pub use integrals::{
    MeshHydrostatics, Position, Quadrature, hydrostatics, hydrostatics_and_areas, rotation,
    waterplane_areas,
};
pub use lid::{closed_hydrostatics, enclosed_volume};
pub use restoring::{fossen_restoring_matrix, mesh_restoring_forces, wamit_restoring_matrix};
pub use slabs::{Slab, slabs_below_water};
pub use tables::{HydrostaticRow, TABLE_ROWS, hydrostatic_row, hydrostatic_table};
pub use topology::{MAX_VERTICES, Mesh, MeshReport, triangle_solid_angle};
