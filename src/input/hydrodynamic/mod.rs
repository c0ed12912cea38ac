//! Hydrodynamic data from other codes, a file a format: WAMIT (`wamit`, the
//! run put together in `wamit_run`), ShipX/VERES, NEMOH, Capytaine (its
//! NetCDF through `netcdf_classic`) and added-mass tables. Each fills the one
//! format-neutral type here, `HydrodynamicRun`: what a run gives a vessel.

pub mod added_mass_table;
pub(crate) mod capytaine;
pub mod nemoh;
pub mod netcdf_classic;
pub mod veres;
pub mod wamit;
pub(crate) mod wamit_run;

use crate::physics::periods::FrequencyTable;
use nalgebra::{Matrix6, Vector3};

/// A run's data, SI units, BODY axes about CO.
pub(crate) struct HydrodynamicRun {
    pub(crate) rho: f64,
    pub(crate) g: f64,
    /// The mass and displaced volume, where the run states them (a WAMIT-format
    /// export with only `.1` and `.hst` does not).
    pub(crate) mass: Option<f64>,
    pub(crate) volume: Option<f64>,
    /// The centres of gravity and buoyancy, where the run states them.
    pub(crate) cg: Option<Vector3<f64>>,
    pub(crate) cb: Option<Vector3<f64>>,
    pub(crate) restoring: Matrix6<f64>,
    pub(crate) rigid_body_mass: Option<Matrix6<f64>>,
    pub(crate) table: FrequencyTable,
    pub(crate) external_damping: Matrix6<f64>,
    pub(crate) external_stiffness: Matrix6<f64>,
    /// Defaults taken, for the user.
    pub(crate) notes: Vec<String>,
}

impl HydrodynamicRun {
    /// The same run about CO when its matrices and centres are about the point
    /// at `origin` from CO (BODY axes): X_CO = H(r)ᵀ X_P H(r) (reference §3),
    /// points moved by r. For a WAMIT run whose body origin (XBODY) is not on
    /// the free surface.
    pub(crate) fn moved_to_co(mut self, origin: &Vector3<f64>) -> HydrodynamicRun {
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
