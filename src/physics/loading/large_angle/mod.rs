//! Large-angle stability: a loading condition, the GZ curve of a hull mesh at
//! free trim, KN cross curves, and stability criteria (the IMO 2008 IS Code).
//!
//! KN = GZ + KG sin φ is the hull's alone: two centres of gravity on a box
//! barge give two GZ at 20° and one KN.
//!
//! ```
//! use hydro::physics::loading::large_angle::{StabilityCase, kn};
//! use hydro::physics::mesh::{Mesh, Position};
//! use hydro::physics::Vector3;
//!
//! let (l, b, t, freeboard, rho) = (60.0, 12.0, 3.0, 3.0, 1025.0);
//! let mesh = Mesh::cuboid(Vector3::new(-l / 2.0, -b / 2.0, -freeboard), Vector3::new(l / 2.0, b / 2.0, t));
//! let heel = 20f64.to_radians();
//! let kn_of = |kg: f64| {
//!     let case = StabilityCase {
//!         mesh: &mesh,
//!         mass: rho * l * b * t,
//!         rho,
//!         cg: Vector3::new(0.0, 0.0, t - kg),
//!         free_surface_moment: 0.0,
//!         liquids: &[],
//!         lost: &[],
//!     };
//!     let p = case.at(heel, Position::default()).unwrap();
//!     kn(p.gz, kg, heel)
//! };
//! assert!((kn_of(3.0) - kn_of(5.0)).abs() < 1e-9);
//! ```

pub mod analysis;
pub mod buoyancy;
pub mod criteria;
pub mod curve;
pub mod free_trim;
pub mod gz;
pub mod loading;
pub mod rules;

pub use analysis::{
    Draughts, Immersion, StabilityAnalysis, StabilityRequest, Wind, analyse, cross_curves,
    draughts, kn,
};
pub use buoyancy::{Buoyancy, LostBuoyancy};
pub use criteria::{Assessment, RuleResult, ShipData, WeatherInput, weather_criterion};
pub use curve::GzCurve;
pub use free_trim::{FreeTrim, free_trim};
pub use gz::{GzPoint, StabilityCase, deck_vertices, deepest_of, depth_of, level_sinkage};
pub use loading::{
    CentreAt, ConditionTotals, FreeSurface, Gravity, LoadItem, ShiftingLiquid, box_liquid_centre,
    condition_totals,
};
pub use rules::{Criterion, Heeling, Measure, apply, is_code_2008};

/// Heels of one GZ curve: each is a free-trim solve, about 0.5 ms on the
/// 10 000-panel coaster (5 000 heels: 2.5 s).
pub const GZ_HEELS: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 5_000,
    each: "a GZ solve at free trim",
};
