//! Large-angle stability: a loading condition, the GZ curve of a hull mesh at
//! free trim, KN cross curves, and stability criteria (the IMO 2008 IS Code).

pub mod analysis;
pub mod criteria;
pub mod curve;
pub mod free_trim;
pub mod gz;
pub mod loading;

pub use analysis::{
    Draughts, Immersion, StabilityAnalysis, StabilityRequest, Wind, analyse, cross_curves,
    draughts, kn,
};
pub use criteria::{
    Assessment, IS_CODE_2008, Rule, RuleResult, WeatherInput, apply, weather_criterion,
};
pub use curve::GzCurve;
pub use free_trim::{FreeTrim, free_trim};
pub use gz::{GzPoint, StabilityCase, deck_vertices, deepest_of, depth_of, level_sinkage};
pub use loading::{ConditionTotals, LoadItem, box_liquid_centre, condition_totals};

/// Heels of one GZ curve: each is a free-trim solve, about 0.5 ms on the
/// 10 000-panel coaster (5 000 heels: 2.5 s).
pub const GZ_HEELS: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 5_000,
    each: "a GZ solve at free trim",
};
