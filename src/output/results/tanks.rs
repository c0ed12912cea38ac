//! `hydro tanks`' result: each shaped tank's sounding table at one attitude.
//!
//! ```
//! use hydro::output::results::tanks::{TankRow, TankTable, TanksOutput};
//!
//! let row = TankRow { tank: "FO1".into(), sounding_m: 1.0, ullage_m: 2.0, volume_m3: 10.0, percent: 33.3, mass_t: 9.0, lcg_m: 5.0, tcg_m: 0.0, z_m: 2.0, vcg_m: Some(1.5), fsm_t_t_m: 2.0, fsm_l_t_m: 8.0 };
//! let out = TanksOutput { vessel: "barge".into(), heel_deg: 0.0, trim_deg: 0.0, tanks: vec![TankTable { name: "FO1".into(), shape: "box".into(), capacity_m3: 30.0, permeability: 1.0, rows: vec![row] }] };
//! let json = serde_json::to_value(&out).unwrap();
//! assert_eq!(json["tanks"][0]["rows"][0]["volume_m3"], 10.0);
//! ```

use crate::output::Table;
use crate::output::results::CommandOutput;
use schemars::JsonSchema;
use serde::Serialize;

/// The sounding tables of a vessel's shaped tanks.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct TanksOutput {
    pub vessel: String,
    /// Heel (starboard down) and trim (bow up) the tables are for.
    pub heel_deg: f64,
    pub trim_deg: f64,
    pub tanks: Vec<TankTable>,
}

/// One tank's table.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct TankTable {
    pub name: String,
    /// box, vertical-cylinder, horizontal-cylinder or prism.
    pub shape: String,
    /// The permeable volume (m³).
    pub capacity_m3: f64,
    pub permeability: f64,
    pub rows: Vec<TankRow>,
}

/// One sounding: the liquid whose free surface passes that height above the
/// tank's bottom at its centre (x, y), measured along the ship's vertical.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct TankRow {
    pub tank: String,
    pub sounding_m: f64,
    /// From the tank's top.
    pub ullage_m: f64,
    pub volume_m3: f64,
    /// Of the capacity.
    pub percent: f64,
    pub mass_t: f64,
    /// The liquid's centroid: x forward of CO, y to starboard, z down from
    /// CO (BODY axes), and its height above the moulded baseline (a loading
    /// condition's, else the keel at the draft; `null` when the vessel file
    /// gives no draft).
    pub lcg_m: f64,
    pub tcg_m: f64,
    pub z_m: f64,
    pub vcg_m: Option<f64>,
    /// ρ i_T and ρ i_L of the free surface (t·m).
    pub fsm_t_t_m: f64,
    pub fsm_l_t_m: f64,
}

/// The tanks the tables are of: a vessel's or a loading condition's, and
/// the baseline's BODY z heights are measured from (none: not known).
#[derive(Debug, Clone)]
pub struct TankSet {
    pub vessel: String,
    pub tanks: Vec<crate::physics::vessel::Tank>,
    pub baseline_z: Option<f64>,
}

impl TanksOutput {
    /// The tables of `tables` (tank index, rows) of the set's tanks, at
    /// (heel, trim) in degrees.
    pub fn new(
        vessel: &TankSet,
        tables: &[(usize, Vec<crate::physics::loading::tanks::SoundingRow>)],
        (heel_deg, trim_deg): (f64, f64),
    ) -> TanksOutput {
        use crate::physics::loading::tanks::TankShape;
        let tanks = tables
            .iter()
            .map(|(k, rows)| {
                let tank = &vessel.tanks[*k];
                let (shape, permeability) = tank.geometry.as_ref().map_or(("box", 1.0), |g| {
                    let name = match g.shape {
                        TankShape::Box { .. } => "box",
                        TankShape::VerticalCylinder { .. } => "vertical-cylinder",
                        TankShape::HorizontalCylinder { .. } => "horizontal-cylinder",
                        TankShape::Prism { .. } => "prism",
                        TankShape::Mesh { .. } => "mesh",
                    };
                    (name, g.permeability)
                });
                let tonnes = tank.density / 1000.0;
                TankTable {
                    name: tank.name.clone(),
                    shape: shape.into(),
                    capacity_m3: tank.capacity,
                    permeability,
                    rows: rows
                        .iter()
                        .map(|r| TankRow {
                            tank: tank.name.clone(),
                            sounding_m: r.sounding,
                            ullage_m: r.ullage,
                            volume_m3: r.liquid.volume,
                            percent: 100.0 * r.liquid.volume / tank.capacity,
                            mass_t: tonnes * r.liquid.volume,
                            lcg_m: r.liquid.centroid.x,
                            tcg_m: r.liquid.centroid.y,
                            z_m: r.liquid.centroid.z,
                            vcg_m: vessel.baseline_z.map(|z| z - r.liquid.centroid.z),
                            fsm_t_t_m: tonnes * r.liquid.i_t,
                            fsm_l_t_m: tonnes * r.liquid.i_l,
                        })
                        .collect(),
                }
            })
            .collect();
        TanksOutput {
            vessel: vessel.vessel.clone(),
            heel_deg,
            trim_deg,
            tanks,
        }
    }
}

impl CommandOutput for TanksOutput {
    fn tables(&self) -> Vec<Table> {
        self.tanks
            .iter()
            .map(|t| {
                Table::of_rows(
                    format!(
                        "{} — tank {} ({}, {:.3} m³, permeability {}), heel {}°, trim {}°",
                        self.vessel,
                        t.name,
                        t.shape,
                        t.capacity_m3,
                        t.permeability,
                        self.heel_deg,
                        self.trim_deg
                    ),
                    &t.rows,
                )
            })
            .collect()
    }

    /// Every tank's rows in one table.
    fn csv(&self) -> Option<Table> {
        let rows: Vec<TankRow> = self.tanks.iter().flat_map(|t| t.rows.clone()).collect();
        Some(Table::of_rows(format!("{} — tanks", self.vessel), &rows))
    }
}
