//! Hydrodynamic data from other codes, a file a format: WAMIT (`wamit`, the
//! run put together in `wamit_run`), ShipX/VERES, NEMOH, Capytaine (its
//! NetCDF through `netcdf_classic`) and added-mass tables. Each fills the one
//! format-neutral type here, `HydrodynamicRun`: what a run gives a vessel.
//!
//! WAMIT's `.1` file is non-dimensional: A_ij = ρ L^k Ā_ij with k = 3 for two
//! translations (and B_ij = ρ L^k ω B̄_ij). Read and made dimensional, it is the
//! frequency table every reader fills:
//!
//! ```
//! use hydro::input::hydrodynamic::wamit::{dimensional_table, parse_added_mass};
//! use std::path::Path;
//!
//! let text = "\
//!  -1.000000E+00   3   3  3.000000E+00
//!   0.000000E+00   3   3  1.500000E+00
//!   6.283185E+00   3   3  2.000000E+00  5.000000E-01
//! ";
//! let file = parse_added_mass(Path::new("run.1"), text).unwrap();
//! let (rho, ulen) = (1025.0, 2.0);
//! let table = dimensional_table(&file, rho, ulen);
//! // ω = 0, then the period of 2π s; A(∞) apart from the table.
//! assert!((table.omega[1] - 1.0).abs() < 1e-6);
//! assert!((table.infinite_frequency.unwrap()[(2, 2)] - rho * 8.0 * 1.5).abs() < 1e-9);
//! // WAMIT's z is up and BODY's down: heave-heave keeps its sign.
//! assert!((table.added_mass[1][(2, 2)] - rho * 8.0 * 2.0).abs() < 1e-9);
//! assert!((table.damping[1][(2, 2)] - rho * 8.0 * table.omega[1] * 0.5).abs() < 1e-6);
//! ```

pub mod added_mass_table;
pub(crate) mod capytaine;
mod capytaine_excitation;
pub mod nemoh;
pub mod nemoh_excitation;
pub mod netcdf_classic;
pub mod veres;
pub mod veres_excitation;
mod veres_format;
pub mod wamit;
pub mod wamit_excitation;
pub(crate) mod wamit_run;

use crate::physics::motion::periods::FrequencyTable;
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
    /// Where the run's X(ω, β) per unit wave amplitude is, or why it has none.
    pub(crate) excitation: ExcitationSource,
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
        self.table.infinite_frequency = self.table.infinite_frequency.as_ref().map(to_co);
        self.external_damping = to_co(&self.external_damping);
        self.external_stiffness = to_co(&self.external_stiffness);
        if let ExcitationSource::Wamit(x) = &mut self.excitation {
            x.origin = *origin;
        }
        self.cg = self.cg.map(|p| p + origin);
        self.cb = self.cb.map(|p| p + origin);
        self
    }
}

/// Where a run's wave excitation is, read when a command asks for it (the
/// tanker's `.3` is 600 kB, five times the work of the rest of the run), or
/// why the run has none.
#[derive(Debug, Clone, PartialEq)]
pub enum ExcitationSource {
    /// A WAMIT-format run's `.3` (WAMIT's own, or Capytaine's export).
    Wamit(wamit_excitation::ExcitationFile),
    /// A VERES run's `.re8`.
    Veres(veres_excitation::Re8File),
    /// A NEMOH run's `ExcitationForce.tec` (or its two parts).
    Nemoh(nemoh_excitation::NemohExcitationFiles),
    /// Read with the rest of the run (Capytaine's dataset holds it).
    Read(Box<crate::physics::waves::Excitation>),
    /// The run would have it in this file, which is not there.
    Missing(std::path::PathBuf),
    /// The run's files hold none, for this reason.
    Absent(String),
    /// This format's reader does not read excitation yet.
    NotRead(&'static str),
}

impl ExcitationSource {
    /// X(ω, β), dimensional, BODY axes about CO; a source without one is
    /// refused, naming the file it would need (`vessel`: the vessel file).
    pub fn read(
        &self,
        vessel: &std::path::Path,
    ) -> Result<crate::physics::waves::Excitation, crate::input::InputError> {
        use crate::input::InputError;
        let none = |why: String| {
            Err(
                InputError::new(vessel, format!("no wave excitation: {why}"))
                    .in_field("hydrodynamics"),
            )
        };
        match self {
            ExcitationSource::Wamit(f) => f.read(),
            ExcitationSource::Veres(f) => f.read(),
            ExcitationSource::Nemoh(f) => f.read(),
            ExcitationSource::Read(x) => Ok((**x).clone()),
            ExcitationSource::Absent(why) => none(why.clone()),
            ExcitationSource::Missing(path) => none(format!(
                "it is read from {}, which does not exist",
                path.display()
            )),
            ExcitationSource::NotRead(format) => none(format!(
                "the {format} reader does not read it yet (WAMIT-format runs give theirs in the .3 beside the .1, VERES runs in the .re8 beside the .re7, NEMOH runs in Results/ExcitationForce.tec)"
            )),
        }
    }
}
