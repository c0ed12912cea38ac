//! `hydro cross-curves`' result: KN against heel for each displacement, at
//! free trim (reference §7).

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
    /// displacement, as [`crate::physics::large_angle::cross_curves`] gives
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
