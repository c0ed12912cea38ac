//! `hydro cross-curves`' result: KN against heel for each displacement, at
//! free trim (reference §7).
//!
//! A box is wall-sided, so with G on the keel KN = sin φ (KB + BM + ½ BM tan² φ):
//!
//! ```
//! use hydro::output::results::cross_curves::CrossCurvesOutput;
//! use hydro::physics::loading::large_angle::cross_curves;
//! use hydro::physics::mesh::Mesh;
//! use hydro::physics::Vector3;
//!
//! let (l, b, t, rho) = (40.0, 10.0, 4.0, 1025.0);
//! let mesh = Mesh::cuboid(Vector3::new(-l / 2.0, -b / 2.0, -3.0), Vector3::new(l / 2.0, b / 2.0, 5.0));
//! // The keel is at z = 5: this displacement floats at 4 m.
//! let (keel_z, mass) = (5.0, rho * l * b * t);
//! let heels_deg = [10.0, 20.0];
//! let heels: Vec<f64> = heels_deg.iter().map(|d: &f64| d.to_radians()).collect();
//! let kn = cross_curves(&mesh, rho, keel_z, &[mass], &heels).unwrap();
//! let output = CrossCurvesOutput::new("box", &[mass], &heels_deg, &kn);
//! let json = serde_json::to_value(&output).unwrap();
//! let (kb, bm) = (t / 2.0, b * b / (12.0 * t));
//! for (k, phi) in heels.iter().enumerate() {
//!     let wall_sided = phi.sin() * (kb + bm + 0.5 * bm * phi.tan().powi(2));
//!     let printed = json["curves"][0]["KN_m"][k].as_f64().unwrap();
//!     assert!((printed - wall_sided).abs() < 1e-9);
//! }
//! assert_eq!(json["curves"][0]["displacement_t"], mass / 1000.0);
//! ```

use crate::output::results::CommandOutput;
use crate::output::{Cell, Table};
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro cross-curves` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct CrossCurvesOutput {
    pub vessel: String,
    pub heel_deg: Vec<f64>,
    pub curves: Vec<CrossCurve>,
}

/// KN at each heel of `heel_deg` for one displacement.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct CrossCurve {
    pub displacement_t: f64,
    #[serde(rename = "KN_m")]
    pub kn_m: Vec<f64>,
}

impl CrossCurvesOutput {
    /// From the displacements (kg), the heels (degrees) and KN by heel then
    /// displacement, as [`crate::physics::loading::large_angle::cross_curves`] gives
    /// them.
    pub fn new(
        vessel: &str,
        masses: &[f64],
        heels_deg: &[f64],
        kn_by_heel: &[Vec<f64>],
    ) -> CrossCurvesOutput {
        CrossCurvesOutput {
            vessel: vessel.to_string(),
            heel_deg: heels_deg.to_vec(),
            curves: masses
                .iter()
                .enumerate()
                .map(|(k, m)| CrossCurve {
                    displacement_t: m / 1000.0,
                    kn_m: kn_by_heel.iter().map(|row| row[k]).collect(),
                })
                .collect(),
        }
    }
}

impl CommandOutput for CrossCurvesOutput {
    /// A row a heel, a column a displacement.
    fn tables(&self) -> Vec<Table> {
        let columns: Vec<String> = std::iter::once("heel_deg".to_string())
            .chain(
                self.curves
                    .iter()
                    .map(|c| format!("KN_m_at_{}t", c.displacement_t)),
            )
            .collect();
        let column_refs: Vec<&str> = columns.iter().map(String::as_str).collect();
        let mut table = Table::new(
            format!(
                "{} — KN cross curves at free trim (G at the keel under the level-trim LCB; KN = GZ + KG sin φ)",
                self.vessel
            ),
            &column_refs,
        );
        for (i, h) in self.heel_deg.iter().enumerate() {
            let mut cells = vec![Cell::from(*h)];
            cells.extend(self.curves.iter().map(|c| Cell::from(c.kn_m[i])));
            table.push(cells);
        }
        vec![table]
    }
}
