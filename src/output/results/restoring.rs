//! `hydro restoring`'s result: G about a point and, at an attitude, g(η)
//! (reference §2, §3), with the tanks' ballast vector g_o (§6).
//!
//! The shipped box barge's heave stiffness G33 = ρ g A_wp, about CO:
//!
//! ```
//! use hydro::input::vessel_file::load_vessel;
//! use hydro::output::results::restoring::RestoringOutput;
//! use hydro::physics::hydrostatics::restoring::restoring_at_point;
//! use hydro::physics::Vector3;
//! use std::path::Path;
//!
//! let loaded = load_vessel(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/vessels/box-barge.toml"))).unwrap();
//! let v = &loaded.vessel;
//! let co = Vector3::zeros();
//! let r = restoring_at_point(v, &co, None).unwrap();
//! let json = serde_json::to_value(RestoringOutput::new(&v.name, ("CO", &co), &r, false)).unwrap();
//! let a_wp = v.waterplane.unwrap().area;
//! let g33 = json["G_SI"][2][2].as_f64().unwrap();
//! assert!((g33 - v.rho_g() * a_wp).abs() < 1e-9 * g33);
//! ```

use crate::output::results::{Attitude, CommandOutput};
use crate::output::{Cell, Table, number_text};
use crate::physics::Vector3;
use crate::physics::hydrostatics::restoring::RestoringAtPoint;
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro restoring` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct RestoringOutput {
    pub vessel: String,
    /// CO, CF or the point as given.
    pub about: String,
    pub about_point_m: [f64; 3],
    /// G, row by row (N/m, N/rad, N, N·m/rad by block).
    #[serde(rename = "G_SI")]
    pub g_si: [[f64; 6]; 6],
    /// g(η) (N, N·m).
    #[serde(rename = "g_SI", skip_serializing_if = "Option::is_none")]
    pub forces_si: Option<[f64; 6]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub eta: Option<Attitude>,
    /// g_o of the tanks' current filling (N, N·m).
    #[serde(rename = "g_o_SI", skip_serializing_if = "Option::is_none")]
    pub ballast_si: Option<[f64; 6]>,
    /// The waterplane is the rectangular L × B bound: G is an upper bound.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub upper_bound: Option<bool>,
}

const DOF: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

/// The SI unit of G_ij: force or moment per metre or per radian.
fn unit(i: usize, j: usize) -> &'static str {
    match (i < 3, j < 3) {
        (true, true) => "N_per_m",
        (true, false) => "N_per_rad",
        (false, true) => "N",
        (false, false) => "N_m_per_rad",
    }
}

/// The unit of a generalized force's component.
fn force_unit(i: usize) -> &'static str {
    if i < 3 { "N" } else { "N_m" }
}

impl RestoringOutput {
    pub fn new(
        vessel: &str,
        (about, point): (&str, &Vector3<f64>),
        r: &RestoringAtPoint,
        upper_bound: bool,
    ) -> RestoringOutput {
        let six = |v: &crate::physics::Vector6<f64>| std::array::from_fn(|i| v[i]);
        RestoringOutput {
            vessel: vessel.to_string(),
            about: about.to_string(),
            about_point_m: [point.x, point.y, point.z],
            g_si: std::array::from_fn(|i| std::array::from_fn(|j| r.matrix[(i, j)])),
            forces_si: r.forces.as_ref().map(|(f, _)| six(f)),
            eta: r.forces.as_ref().map(|(_, [z, phi, theta])| Attitude {
                z_m: *z,
                phi_deg: phi.to_degrees(),
                theta_deg: theta.to_degrees(),
            }),
            ballast_si: r.ballast.as_ref().map(six),
            upper_bound: upper_bound.then_some(true),
        }
    }
}

impl CommandOutput for RestoringOutput {
    /// G as a 6 × 6 table, then g(η) and g_o where there are.
    fn tables(&self) -> Vec<Table> {
        let mut matrix = Table::new(
            format!(
                "{} — restoring matrix G about {} (SI: N/m, N/rad, N, N·m/rad by block){}",
                self.vessel,
                self.about,
                if self.upper_bound == Some(true) {
                    " [rectangular waterplane: upper bound]"
                } else {
                    ""
                }
            ),
            &["row", "surge", "sway", "heave", "roll", "pitch", "yaw"],
        );
        for (i, row) in self.g_si.iter().enumerate() {
            let mut cells: Vec<Cell> = vec![DOF[i].into()];
            cells.extend(row.iter().map(|&v| Cell::from(v)));
            matrix.push(cells);
        }
        let mut tables = vec![matrix];
        let vector = |title: String, column: &str, v: &[f64; 6]| {
            let mut t = Table::new(title, &["dof", column, "unit"]);
            for (i, x) in v.iter().enumerate() {
                t.push(vec![DOF[i].into(), (*x).into(), force_unit(i).into()]);
            }
            t
        };
        if let (Some(f), Some(eta)) = (&self.forces_si, &self.eta) {
            tables.push(vector(
                format!(
                    "g(eta) at z = {} m, phi = {} deg, theta = {} deg",
                    number_text(eta.z_m),
                    number_text(eta.phi_deg),
                    number_text(eta.theta_deg)
                ),
                "g",
                f,
            ));
        }
        if let Some(g_o) = &self.ballast_si {
            tables.push(vector(
                "g_o for the current tank filling (reference §6)".into(),
                "g_o",
                g_o,
            ));
        }
        tables
    }

    /// Long rows `quantity,i,j,value_SI,unit`: G's entries, then g and g_o.
    fn csv(&self) -> Option<Table> {
        let mut csv = Table::new("restoring", &["quantity", "i", "j", "value_SI", "unit"]);
        for (i, row) in self.g_si.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                csv.push(vec![
                    "G".into(),
                    Cell::Integer(i as i64 + 1),
                    Cell::Integer(j as i64 + 1),
                    (*v).into(),
                    unit(i, j).into(),
                ]);
            }
        }
        for (quantity, v) in [("g", &self.forces_si), ("g_o", &self.ballast_si)] {
            for (i, x) in v.iter().flatten().enumerate() {
                csv.push(vec![
                    quantity.into(),
                    Cell::Integer(i as i64 + 1),
                    Cell::Empty,
                    (*x).into(),
                    force_unit(i).into(),
                ]);
            }
        }
        Some(csv)
    }
}
