//! Hydrodynamic coefficients as the natural-period, motion and Cummins
//! problems read them: added mass A(ω) and potential damping B(ω) over
//! frequency (with A(∞) where the run states it), or constant (reference §5).
//!
//! A table of two frequencies is linear between them and refused outside:
//!
//! ```
//! use hydro::physics::motion::added_mass::{AddedMass, FrequencyTable};
//! use hydro::physics::Matrix6;
//!
//! let table = AddedMass::Table(FrequencyTable {
//!     omega: vec![0.5, 1.5],
//!     added_mass: vec![Matrix6::identity() * 2.0e6, Matrix6::identity() * 1.0e6],
//!     damping: Vec::new(),
//!     infinite_frequency: None,
//! });
//! let a = table.added_mass_at(1.0).unwrap();
//! assert!((a[(2, 2)] - 1.5e6).abs() < 1e-6);
//! assert_eq!(table.added_mass_at(2.0), None);
//! // A table without damping has B = 0.
//! assert_eq!(table.damping_at(1.0), Matrix6::zeros());
//! ```

use crate::physics::frames::matrix_about_point;
use nalgebra::{Matrix6, Vector3};

/// Added mass A(ω) and potential damping B(ω) at strictly increasing finite
/// frequencies (rad/s), in BODY axes about CO; linear between rows.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyTable {
    pub omega: Vec<f64>,
    pub added_mass: Vec<Matrix6<f64>>,
    /// Empty when the table has no damping.
    pub damping: Vec<Matrix6<f64>>,
    /// A(∞) as the run states it (WAMIT's PER = 0 rows), apart from the
    /// table: it has no finite frequency to interpolate at.
    pub infinite_frequency: Option<Matrix6<f64>>,
}

impl FrequencyTable {
    fn interpolate(&self, values: &[Matrix6<f64>], omega: f64) -> Option<Matrix6<f64>> {
        let w = &self.omega;
        let n = w.len();
        if values.is_empty() || !(omega >= w[0] && omega <= w[n - 1]) {
            return None;
        }
        if n == 1 {
            return Some(values[0]);
        }
        let k = w.partition_point(|&v| v <= omega).clamp(1, n - 1);
        let t = (omega - w[k - 1]) / (w[k] - w[k - 1]);
        Some(values[k - 1] * (1.0 - t) + values[k] * t)
    }
}

/// Where the added mass comes from.
#[derive(Debug, Clone, PartialEq)]
#[allow(clippy::large_enum_variant)] // one per problem; boxing buys nothing
pub enum AddedMass {
    /// Frequency-dependent, from a hydrodynamic code or a table.
    Table(FrequencyTable),
    /// The same at every frequency (with optional constant damping).
    Constant {
        added_mass: Matrix6<f64>,
        damping: Matrix6<f64>,
    },
}

impl AddedMass {
    /// A(ω), or `None` outside the table's frequency range (no silent extrapolation).
    pub fn added_mass_at(&self, omega: f64) -> Option<Matrix6<f64>> {
        match self {
            AddedMass::Table(t) => t.interpolate(&t.added_mass, omega),
            AddedMass::Constant { added_mass, .. } => Some(*added_mass),
        }
    }
    /// B(ω) (potential damping), zero when the data have none.
    pub fn damping_at(&self, omega: f64) -> Matrix6<f64> {
        match self {
            AddedMass::Table(t) => t
                .interpolate(&t.damping, omega)
                .unwrap_or_else(Matrix6::zeros),
            AddedMass::Constant { damping, .. } => *damping,
        }
    }
    /// The same data about the point at r from CO (§3's transport rule).
    pub fn about_point(&self, r: &Vector3<f64>) -> AddedMass {
        match self {
            AddedMass::Table(t) => AddedMass::Table(FrequencyTable {
                omega: t.omega.clone(),
                added_mass: t
                    .added_mass
                    .iter()
                    .map(|a| matrix_about_point(a, r))
                    .collect(),
                damping: t.damping.iter().map(|b| matrix_about_point(b, r)).collect(),
                infinite_frequency: t.infinite_frequency.map(|a| matrix_about_point(&a, r)),
            }),
            AddedMass::Constant {
                added_mass,
                damping,
            } => AddedMass::Constant {
                added_mass: matrix_about_point(added_mass, r),
                damping: matrix_about_point(damping, r),
            },
        }
    }
}
