//! What a hydrodynamic run (WAMIT, ShipX/VERES) gives a vessel: the one
//! format-neutral type its readers fill.

use crate::physics::periods::FrequencyTable;
use nalgebra::{Matrix6, Vector3};

/// A run's data, SI units, BODY axes about CO.
pub(super) struct HydrodynamicRun {
    pub(super) rho: f64,
    pub(super) g: f64,
    /// The mass and displaced volume, where the run states them (a WAMIT-format
    /// export with only `.1` and `.hst` does not).
    pub(super) mass: Option<f64>,
    pub(super) volume: Option<f64>,
    /// The centres of gravity and buoyancy, where the run states them.
    pub(super) cg: Option<Vector3<f64>>,
    pub(super) cb: Option<Vector3<f64>>,
    pub(super) restoring: Matrix6<f64>,
    pub(super) rigid_body_mass: Option<Matrix6<f64>>,
    pub(super) table: FrequencyTable,
    pub(super) external_damping: Matrix6<f64>,
    pub(super) external_stiffness: Matrix6<f64>,
    /// Defaults taken, for the user.
    pub(super) notes: Vec<String>,
}
