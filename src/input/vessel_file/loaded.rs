//! What a vessel file gives the commands once read and checked.

use super::schema::BallastSection;
use crate::input::InputError;
use crate::input::hydrodynamic::ExcitationSource;
use crate::physics::vessel::{Dynamics, Vessel};
use crate::physics::waves::Excitation;
use nalgebra::Matrix6;
use std::path::PathBuf;

/// A vessel file read and checked: the physics description plus what the ballast
/// commands need.
#[derive(Debug, Clone)]
pub struct LoadedVessel {
    pub path: PathBuf,
    pub vessel: Vessel,
    pub dynamics: Option<Dynamics>,
    pub ballast: Option<BallastSection>,
    /// Notes for the user (estimates made, defaults taken).
    pub notes: Vec<String>,
    /// Warnings: numbers possible but unusual against the vessel's own
    /// geometry (a block coefficient of 0.02, a tank of 300 kg/m³).
    pub warnings: Vec<String>,
    /// Loading conditions (`[[hydrodynamics.condition]]`) by increasing draught;
    /// empty for a file of one condition. `vessel` and `dynamics` are then the
    /// first condition listed.
    pub conditions: Vec<LoadedCondition>,
    /// M_RB about CO: the dynamics' or, without them, from `[inertia]`.
    pub rigid_body_mass: Option<Matrix6<f64>>,
    /// The hull mesh of `[hull]`, for restoring forces exact at any attitude.
    pub hull: Option<HullMesh>,
    /// Where the hydrodynamic run's wave excitation is, read on demand
    /// ([`LoadedVessel::excitation`]); `None` without a run.
    pub excitation_source: Option<ExcitationSource>,
}

/// A vessel's hull mesh as read, and where from.
#[derive(Debug, Clone)]
pub struct HullMesh {
    /// The mesh file, as found from the vessel file.
    pub path: PathBuf,
    /// `[hull].quadrature` as the file gave it.
    pub quadrature: Option<super::schema::QuadratureName>,
    pub mesh: crate::physics::mesh::Mesh,
}

/// One loading condition of a vessel file.
#[derive(Debug, Clone)]
pub struct LoadedCondition {
    /// Its place in the file (0-based), for messages.
    pub index: usize,
    /// Draught T (m).
    pub draft: f64,
    pub vessel: Vessel,
    pub dynamics: Dynamics,
}

impl LoadedVessel {
    /// The wave excitation X(ω, β) of the vessel's hydrodynamic data
    /// (dimensional, BODY axes about CO), read now; a vessel without one is
    /// refused, naming the file it would need.
    pub fn excitation(&self) -> Result<Excitation, InputError> {
        match &self.excitation_source {
            Some(source) => source.read(&self.path),
            None => Err(InputError::new(
                &self.path,
                "no wave excitation: it comes with the hydrodynamic data (a WAMIT-format run's .3, a VERES run's .re8, a NEMOH run's Results/ExcitationForce.tec, a Capytaine dataset's excitation_force), and the vessel has none",
            )
            .in_field("hydrodynamics")),
        }
    }

    /// The ballast system of `[ballast]` and the tanks as the plant the
    /// pretrimming simulation drives, with G (about CO) of the vessel.
    pub fn ballast_plant(
        &self,
        restoring: &nalgebra::Matrix6<f64>,
    ) -> Result<crate::physics::loading::ballast::BallastPlant, crate::input::InputError> {
        use crate::input::InputError;
        use crate::physics::loading::ballast::{
            BallastPlant, Pump, ballast_matrix, heave_roll_pitch_block,
        };
        use nalgebra::{DMatrix, DVector};
        let ballast = self.ballast.as_ref().ok_or_else(|| {
            InputError::new(
                &self.path,
                "missing section; pretrimming needs pumps and a flow_matrix",
            )
            .in_field("ballast")
        })?;
        if ballast.pump.is_empty() {
            return Err(InputError::new(&self.path, "no pumps").in_field("ballast.pump"));
        }
        let flow = ballast.flow_matrix.as_ref().ok_or_else(|| {
            InputError::new(&self.path, "missing (one row a tank, one column a pump)")
                .in_field("ballast.flow_matrix")
        })?;
        let vessel = &self.vessel;
        let (n, m) = (vessel.tanks.len(), ballast.pump.len());
        Ok(BallastPlant {
            g345: heave_roll_pitch_block(restoring),
            h: ballast_matrix(
                vessel.rho_g(),
                &vessel.tanks.iter().map(|t| t.centre).collect::<Vec<_>>(),
            ),
            flow_matrix: DMatrix::from_fn(n, m, |i, j| flow[i][j]),
            pumps: ballast
                .pump
                .iter()
                .map(|p| Pump {
                    max_flow: p.max_flow,
                    max_reverse_flow: p.max_reverse_flow.unwrap_or(p.max_flow),
                    time_constant: p.time_constant,
                })
                .collect(),
            capacity: DVector::from_iterator(n, vessel.tanks.iter().map(|t| t.capacity)),
            initial_volume: DVector::from_iterator(n, vessel.tanks.iter().map(|t| t.volume)),
        })
    }
}
