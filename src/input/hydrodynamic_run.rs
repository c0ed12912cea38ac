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

impl HydrodynamicRun {
    /// The same run about CO when its matrices and centres are about the point
    /// at `origin` from CO (BODY axes): X_CO = H(r)ᵀ X_P H(r) (reference §3),
    /// points moved by r. For a WAMIT run whose body origin (XBODY) is not on
    /// the free surface.
    pub(super) fn moved_to_co(mut self, origin: &Vector3<f64>) -> HydrodynamicRun {
        use crate::physics::frames::matrix_about_origin;
        let to_co = |m: &Matrix6<f64>| matrix_about_origin(m, origin);
        self.restoring = to_co(&self.restoring);
        self.rigid_body_mass = self.rigid_body_mass.as_ref().map(to_co);
        self.table.added_mass = self.table.added_mass.iter().map(to_co).collect();
        self.table.damping = self.table.damping.iter().map(to_co).collect();
        self.external_damping = to_co(&self.external_damping);
        self.external_stiffness = to_co(&self.external_stiffness);
        self.cg = self.cg.map(|p| p + origin);
        self.cb = self.cb.map(|p| p + origin);
        self
    }
}
