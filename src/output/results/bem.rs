//! `hydro bem`'s result: what the panel solver solved and the files it
//! wrote (a WAMIT run and a vessel file that reads it, as `hydro export`
//! writes them).

use crate::output::Table;
use crate::output::results::CommandOutput;
use crate::output::results::export::{ExportedFileRow, file_rows};
use crate::output::wamit_export::ExportPlan;
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro bem` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct BemOutput {
    pub vessel: String,
    /// The point the files are about (`--about`), from CO, BODY axes (m):
    /// the `.out`'s body origin.
    pub about_point_m: [f64; 3],
    pub run: BemRunRow,
    pub files: Vec<ExportedFileRow>,
}

/// The run's size and its own check.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct BemRunRow {
    /// The hull's wetted panels.
    pub hull_panels: usize,
    /// The interior lid's panels (0 with `--lid none` or no waterplane).
    pub lid_panels: usize,
    pub frequencies: usize,
    pub omega_min_rad_s: f64,
    pub omega_max_rad_s: f64,
    pub headings: usize,
    /// The planes of symmetry used: `none`, `xz`, `yz` or `xz,yz`.
    pub symmetry: String,
    /// The water depth (m); `null` for deep water.
    pub depth_m: Option<f64>,
    /// The largest difference between the excitation by diffraction and by
    /// Haskind's relation, relative to the largest excitation of its DOF.
    pub haskind_difference: f64,
    /// The largest difference between the damping B_jj from the pressure
    /// and from the energy flux far away (the Kochin function), relative
    /// to the largest B_jj of its DOF.
    pub far_field_difference: f64,
}

impl BemOutput {
    pub fn new(vessel: &str, about: [f64; 3], run: BemRunRow, plan: &ExportPlan) -> BemOutput {
        BemOutput {
            vessel: vessel.to_string(),
            about_point_m: about,
            run,
            files: file_rows(plan),
        }
    }
}

impl CommandOutput for BemOutput {
    fn tables(&self) -> Vec<Table> {
        vec![
            Table::of_rows(
                format!(
                    "{} — radiation and diffraction, {}, about {} (BODY axes)",
                    self.vessel,
                    match self.run.depth_m {
                        Some(h) => format!("water {h} m deep"),
                        None => "deep water".to_string(),
                    },
                    match self.about_point_m {
                        [0.0, 0.0, 0.0] => "CO".to_string(),
                        [x, y, z] => format!("({x}, {y}, {z}) m from CO"),
                    }
                ),
                std::slice::from_ref(&self.run),
            ),
            Table::of_rows("Files written (WAMIT axes, ULEN = 1)", &self.files),
        ]
    }
}
