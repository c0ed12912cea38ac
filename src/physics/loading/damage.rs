//! Deterministic damage stability by the lost-buoyancy method at free trim:
//! the damaged equilibrium (heel, trim and sinkage with the flooded
//! compartments' buoyancy lost, mass and G kept), the damaged GZ curve to the
//! side she heels to, the margin of each opening above the final waterline,
//! and the criteria of MARPOL Annex I Reg. 28(6) and the survival factor s
//! of SOLAS II-1 Reg. 7-2 (docs/damage.md).
//!
//! A box barge L × B × T with a midship compartment of length l across her
//! whole breadth, flooded: she sinks by δT = μ l T/(L − μ l) and stays
//! upright, her GM' = KB' + BM' − KG with KB' = (T + δT)/2 and BM' =
//! (L − μ l) B³/(12 ∇):
//!
//! ```
//! use hydro::physics::loading::damage::{DamageRequest, ShipType, assess};
//! use hydro::physics::loading::large_angle::LostBuoyancy;
//! use hydro::physics::mesh::{Mesh, hull_datum};
//! use hydro::physics::Vector3;
//!
//! let (l, b, t, depth, kg, rho) = (60.0, 12.0, 3.0, 8.0, 4.0, 1025.0);
//! let mesh = Mesh::cuboid(Vector3::new(-l / 2.0, -b / 2.0, t - depth), Vector3::new(l / 2.0, b / 2.0, t));
//! let lost = [LostBuoyancy {
//!     name: "hold".into(),
//!     mesh: Mesh::cuboid(Vector3::new(-5.0, -b / 2.0, t - depth), Vector3::new(5.0, b / 2.0, t)),
//!     permeability: 1.0,
//! }];
//! let a = assess(&DamageRequest {
//!     mesh: &mesh,
//!     rho,
//!     datum: hull_datum(&mesh, None, None).unwrap(),
//!     mass: rho * l * b * t,
//!     cg: Vector3::new(0.0, 0.0, t - kg),
//!     free_surface_moment: 0.0,
//!     liquids: &[],
//!     openings: &[],
//!     ship: ShipType::Cargo,
//!     lost: &lost,
//! })
//! .unwrap();
//! let e = a.equilibrium.as_ref().unwrap();
//! let sinkage = 10.0 * t / (l - 10.0);
//! assert!((a.draughts.unwrap().mean - (t + sinkage)).abs() < 1e-9);
//! let gm = (t + sinkage) / 2.0 + (l - 10.0) * b.powi(3) / (12.0 * l * b * t) - kg;
//! assert!((a.gm.unwrap() - gm).abs() < 1e-9);
//! assert!(e.heel.abs() < 1e-12);
//! ```

use crate::physics::PhysicsError;
use crate::physics::loading::large_angle::criteria::{Bound, RuleResult};
use crate::physics::loading::large_angle::{
    Draughts, GzCurve, GzPoint, LostBuoyancy, ShiftingLiquid, StabilityCase, deck_vertices,
    deepest_of, depth_of, draughts,
};
use crate::physics::mesh::{Datum, Mesh};
use nalgebra::Vector3;

/// What a compartment holds, for its permeability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CompartmentUse {
    Stores,
    Accommodation,
    Machinery,
    Void,
    Liquid,
    DryCargo,
    Container,
    RoRo,
}

impl CompartmentUse {
    /// μ by use: SOLAS II-1 Reg. 7-3.1 (stores 0.60, accommodation 0.95,
    /// machinery 0.85, void spaces 0.95, intended for liquids 0.95, the
    /// regulation's other choice 0 being an empty compartment not flooded)
    /// and 7-3.2's cargo spaces at the deepest draught (dry cargo 0.70,
    /// container 0.70, ro-ro 0.90). MARPOL Annex I Reg. 28(5) gives the
    /// same values for the spaces it names.
    pub fn permeability(self) -> f64 {
        match self {
            CompartmentUse::Stores => 0.60,
            CompartmentUse::Accommodation => 0.95,
            CompartmentUse::Machinery => 0.85,
            CompartmentUse::Void => 0.95,
            CompartmentUse::Liquid => 0.95,
            CompartmentUse::DryCargo => 0.70,
            CompartmentUse::Container => 0.70,
            CompartmentUse::RoRo => 0.90,
        }
    }
}

/// Which of SOLAS II-1 Reg. 7-2's pairs of heels bounds K.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ShipType {
    /// θ_min = 25°, θ_max = 30°.
    #[default]
    Cargo,
    /// θ_min = 7°, θ_max = 15°.
    Passenger,
}

impl ShipType {
    /// (θ_min, θ_max) in degrees.
    pub fn heel_bounds(self) -> (f64, f64) {
        match self {
            ShipType::Cargo => (25.0, 30.0),
            ShipType::Passenger => (7.0, 15.0),
        }
    }
}

/// One damage case on an intact condition.
#[derive(Debug, Clone, Copy)]
pub struct DamageRequest<'a> {
    pub mesh: &'a Mesh,
    pub rho: f64,
    pub datum: Datum,
    /// The intact condition: Δ (kg), its CG (BODY axes, liquids upright),
    /// the slack tanks' Σ ρ_t i_T and the liquids that move.
    pub mass: f64,
    pub cg: Vector3<f64>,
    pub free_surface_moment: f64,
    pub liquids: &'a [ShiftingLiquid],
    /// Openings through which progressive flooding may take place.
    pub openings: &'a [(String, Vector3<f64>)],
    pub ship: ShipType,
    /// The compartments the case floods.
    pub lost: &'a [LostBuoyancy],
}

/// The heels the damaged curve is solved at: every degree from upright to
/// this, to the side she heels.
pub const DAMAGED_CURVE_DEG: usize = 60;

/// An opening's place against the final waterline.
#[derive(Debug, Clone, PartialEq)]
pub struct OpeningMargin {
    pub name: String,
    /// Its height above the final waterline (m; negative: under water).
    pub height: f64,
    /// The heel beyond equilibrium, to the same side, at which it is
    /// immersed (rad from upright), if within the curve.
    pub immersed_at: Option<f64>,
}

/// The residual righting lever beyond equilibrium, on the side she heels
/// (angles in rad from upright, levers in m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Residual {
    /// θ_e, the equilibrium's heel, as a magnitude.
    pub equilibrium: f64,
    /// Where the range ends: the residual lever's vanishing, the first
    /// opening's immersion or the curve's end, whichever first.
    pub end: f64,
    /// The range end − θ_e.
    pub range: f64,
    /// The largest residual lever within the range, and its angle.
    pub gz_max: f64,
    pub angle_of_gz_max: f64,
    /// Within the first 20° of the range (or the range, if shorter): the
    /// largest lever and the area (m·rad).
    pub gz_max_20: f64,
    pub area_20: f64,
}

/// A damage case assessed.
#[derive(Debug, Clone, PartialEq)]
pub struct DamageAnalysis {
    /// The damaged equilibrium at free trim; `None` when she finds none
    /// within [`DAMAGED_CURVE_DEG`]° (she capsizes).
    pub equilibrium: Option<GzPoint>,
    /// At the equilibrium, as the marks read them
    /// ([`crate::physics::loading::large_angle::draughts`]).
    pub draughts: Option<Draughts>,
    /// How much deeper she floats than intact: the mean draught at the
    /// marks, damaged at equilibrium less intact upright (m; > 0 deeper).
    pub sinkage: Option<f64>,
    /// The intact condition's mean draught at the marks, upright (m).
    pub intact_draught_mean: f64,
    /// Each curve point's sinkage, as [`DamageAnalysis::sinkage`].
    pub sinkages: Vec<f64>,
    /// GM at the equilibrium: I_T/∇ − (z_B − z_G) of the damaged waterplane,
    /// less FSM/Δ (m).
    pub gm: Option<f64>,
    /// +1 when she heels to starboard (or stays upright), −1 to port: the
    /// side of the curve.
    pub side: f64,
    /// The damaged curve at heels side × (0, 1, …, 60°): GZ_corrected is
    /// the lever against a heel to starboard, as everywhere.
    pub points: Vec<GzPoint>,
    pub openings: Vec<OpeningMargin>,
    pub deck_edge_immersed: Option<bool>,
    pub residual: Option<Residual>,
    pub results: Vec<RuleResult>,
    /// SOLAS II-1 Reg. 7-2's s_final and its K.
    pub survival: f64,
    pub k: f64,
    /// Why the curve ends before 60°, where it does.
    pub unsolved: Option<String>,
}

impl DamageAnalysis {
    /// No criterion failed.
    pub fn passed(&self) -> bool {
        self.results.iter().all(|r| r.pass != Some(false))
    }

    /// Keeps the results of the regulations chosen (a criteria file's).
    pub fn keep_rules(&mut self, rules: DamageRules) {
        self.results.retain(|r| {
            (rules.marpol && r.id.starts_with("MARPOL"))
                || (rules.solas && r.id.starts_with("SOLAS"))
        });
    }
}

/// The damage regulations judged: MARPOL Annex I Reg. 28(6), SOLAS II-1
/// Reg. 7-2's s (both by default).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DamageRules {
    pub marpol: bool,
    pub solas: bool,
}

impl DamageRules {
    /// What the criteria table's title names.
    pub fn title(self) -> &'static str {
        match (self.marpol, self.solas) {
            (true, false) => "MARPOL Annex I Reg. 28(6)",
            (false, true) => "SOLAS II-1 Reg. 7-2",
            _ => "MARPOL Annex I Reg. 28(6), SOLAS II-1 Reg. 7-2",
        }
    }
}

impl Default for DamageRules {
    fn default() -> DamageRules {
        DamageRules {
            marpol: true,
            solas: true,
        }
    }
}

/// Assesses one damage case: the equilibrium (from upright, a degree at a
/// time to the side the damaged lever turns her, then refined where it
/// vanishes with positive slope), the damaged curve to that side, the
/// openings' margins and immersion angles, and the criteria
/// ([`marpol_28_6`], [`solas_7_2`]).
pub fn assess(req: &DamageRequest) -> Result<DamageAnalysis, PhysicsError> {
    assess_with_deck(req, &intact_state(req)?)
}

impl<'a> DamageRequest<'a> {
    /// The case's body on its hull, its compartments flooded.
    fn case(&self) -> StabilityCase<'a> {
        StabilityCase {
            mesh: self.mesh,
            mass: self.mass,
            rho: self.rho,
            cg: self.cg,
            free_surface_moment: self.free_surface_moment,
            liquids: self.liquids,
            lost: self.lost,
        }
    }
}

/// What the damage cases of one intact condition share: the deck's
/// vertices and the mean draught (at the marks), found on the intact hull
/// floating upright.
struct IntactState {
    deck: Vec<usize>,
    draught_mean: f64,
}

fn intact_state(req: &DamageRequest) -> Result<IntactState, PhysicsError> {
    let intact = StabilityCase {
        lost: &[],
        ..req.case()
    }
    .upright()?;
    let position = intact.solution.position;
    Ok(IntactState {
        deck: deck_vertices(req.mesh, &position),
        draught_mean: draughts(&req.datum, &position).mean,
    })
}

/// [`assess`] with the intact condition's state known.
fn assess_with_deck(
    req: &DamageRequest,
    intact: &IntactState,
) -> Result<DamageAnalysis, PhysicsError> {
    let deck = &intact.deck[..];
    let case = req.case();
    let upright = case.upright()?;
    let side = if upright.gz_corrected > 1e-12 {
        -1.0
    } else {
        1.0
    };
    let (points, unsolved) = solved_curve(&case, upright, side)?;
    let lever = |p: &GzPoint| side * p.gz_corrected;
    let equilibrium = match points.windows(2).position(|w| {
        // Upright and stable, or where the residual lever turns positive.
        lever(&w[0]) < 0.0 && lever(&w[1]) >= 0.0
    }) {
        _ if lever(&points[0]).abs() <= 1e-12 && lever(&points[1]) > 0.0 => Some(points[0].clone()),
        Some(k) => Some(case.refine(&|p| p.gz_corrected, &points[k], &points[k + 1])?),
        None => None,
    };
    let sinkages = points
        .iter()
        .map(|p| draughts(&req.datum, &p.solution.position).mean - intact.draught_mean)
        .collect();
    let Some(eq) = equilibrium else {
        return Ok(capsized(
            req,
            side,
            (points, sinkages, intact.draught_mean),
            unsolved,
        ));
    };
    let position = eq.solution.position;
    let h = &eq.solution.hydrostatics;
    let gm = h.waterplane.transverse_inertia / h.volume
        - (h.centre_of_buoyancy.z - eq.solution.cg_earth.z)
        - req.free_surface_moment / req.mass;
    let beyond: Vec<&GzPoint> = points
        .iter()
        .filter(|p| side * p.heel > eq.heel.abs())
        .collect();
    let mut openings = Vec::new();
    for (name, point) in req.openings {
        let depth = |p: &GzPoint| depth_of(point, &p.solution.position);
        // Immersed at equilibrium already, or first beyond it (refined
        // between the last dry point and the first wet one).
        let immersed_at = if depth(&eq) >= 0.0 {
            Some(eq.heel.abs())
        } else {
            match beyond.iter().position(|p| depth(p) >= 0.0) {
                Some(k) => {
                    let dry = if k == 0 { &eq } else { beyond[k - 1] };
                    Some(case.refine(&depth, dry, beyond[k])?.heel.abs())
                }
                None => None,
            }
        };
        openings.push(OpeningMargin {
            name: name.clone(),
            height: -depth_of(point, &position),
            immersed_at,
        });
    }
    // The residual curve against the heel's magnitude, the equilibrium one
    // of its samples.
    let mut samples: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| (p.heel.abs() - eq.heel.abs()).abs() > 1e-6)
        .map(|p| (p.heel.abs(), lever(p)))
        .collect();
    samples.push((eq.heel.abs(), 0.0));
    samples.sort_by(|a, b| a.0.total_cmp(&b.0));
    let curve = GzCurve::new(
        samples.iter().map(|s| s.0).collect(),
        samples.iter().map(|s| s.1).collect(),
    )?;
    let flooding = openings
        .iter()
        .filter_map(|o| o.immersed_at)
        .reduce(f64::min);
    let residual = residual(&curve, eq.heel.abs(), flooding);
    let deck_edge_immersed =
        (!deck.is_empty()).then(|| deepest_of(req.mesh, deck, &position) > 0.0);
    let lowest = openings.iter().map(|o| o.height).reduce(f64::min);
    let (survival, k) = solas_7_2(&residual, req.ship);
    let mut results = marpol_28_6(&residual, lowest, deck_edge_immersed.unwrap_or(false));
    results.push(survival_rule(survival));
    let at_equilibrium = draughts(&req.datum, &position);
    Ok(DamageAnalysis {
        sinkage: Some(at_equilibrium.mean - intact.draught_mean),
        draughts: Some(at_equilibrium),
        sinkages,
        intact_draught_mean: intact.draught_mean,
        gm: Some(gm),
        equilibrium: Some(eq),
        side,
        points,
        openings,
        deck_edge_immersed,
        residual: Some(residual),
        results,
        survival,
        k,
        unsolved,
    })
}

/// The damaged curve at side × (0, 1, …, 60°) from `upright`, each heel
/// started from the last; where no floating position is found (she
/// plunges, or trims beyond what a position can be found for) the curve
/// ends there, with the reason, and the residual range ends with it.
fn solved_curve(
    case: &StabilityCase,
    upright: GzPoint,
    side: f64,
) -> Result<(Vec<GzPoint>, Option<String>), PhysicsError> {
    let mut points = vec![upright];
    for k in 1..=DAMAGED_CURVE_DEG {
        let heel = side * (k as f64).to_radians();
        // Started where the last two heels' positions point to.
        let last = points[k - 1].solution.position;
        let start = match k {
            1 => last,
            _ => {
                let before = points[k - 2].solution.position;
                crate::physics::mesh::Position {
                    z: 2.0 * last.z - before.z,
                    phi: heel,
                    theta: 2.0 * last.theta - before.theta,
                }
            }
        };
        match case.at(heel, start).or_else(|_| case.at(heel, last)) {
            Ok(p) => points.push(p),
            Err(PhysicsError::NoSolution(why)) if k >= 2 => return Ok((points, Some(why))),
            Err(e) => return Err(e),
        }
    }
    Ok((points, None))
}

/// A case with no equilibrium within the curve: every criterion failed, s = 0.
fn capsized(
    req: &DamageRequest,
    side: f64,
    (points, sinkages, intact_draught_mean): (Vec<GzPoint>, Vec<f64>, f64),
    unsolved: Option<String>,
) -> DamageAnalysis {
    let mut results = marpol_28_6(
        &Residual {
            equilibrium: f64::INFINITY,
            end: f64::INFINITY,
            range: 0.0,
            gz_max: 0.0,
            angle_of_gz_max: 0.0,
            gz_max_20: 0.0,
            area_20: 0.0,
        },
        None,
        true,
    );
    for r in &mut results {
        r.attained = None;
        r.pass = Some(false);
    }
    results.push(survival_rule(0.0));
    DamageAnalysis {
        equilibrium: None,
        draughts: None,
        sinkage: None,
        sinkages,
        intact_draught_mean,
        gm: None,
        side,
        points,
        openings: req
            .openings
            .iter()
            .map(|(name, _)| OpeningMargin {
                name: name.clone(),
                height: f64::NEG_INFINITY,
                immersed_at: None,
            })
            .collect(),
        deck_edge_immersed: None,
        residual: None,
        results,
        survival: 0.0,
        k: 0.0,
        unsolved,
    }
}

/// The residual lever's range, maximum and area beyond the equilibrium θ_e
/// on a curve of the residual lever against the heel's magnitude (rad),
/// the range ending where the lever vanishes, at `flooding` (the first
/// opening's immersion) or at the curve's end. The maxima are found on the
/// curve's cubics sampled every 0.01° and the area is exact for them.
pub fn residual(curve: &GzCurve, equilibrium: f64, flooding: Option<f64>) -> Residual {
    let (_, last) = curve.range();
    // Where the lever falls through zero beyond the equilibrium.
    let vanishing = curve
        .crossings(0.0, equilibrium + 1e-9, last)
        .into_iter()
        .find(|&a| curve.value((a + 1e-7).min(last)) < curve.value((a - 1e-7).max(equilibrium)))
        .unwrap_or(last);
    let end = flooding
        .map_or(vanishing, |f| f.min(vanishing))
        .max(equilibrium);
    let range = end - equilibrium;
    let maximum = |to: f64| {
        let n = ((to - equilibrium).to_degrees() * 100.0).ceil().max(1.0) as usize;
        (0..=n)
            .map(|k| equilibrium + (to - equilibrium) * k as f64 / n as f64)
            .map(|a| (a, curve.value(a)))
            .fold((equilibrium, f64::NEG_INFINITY), |best, p| {
                if p.1 > best.1 { p } else { best }
            })
    };
    let (angle_of_gz_max, gz_max) = maximum(end);
    let to_20 = equilibrium + range.min(20f64.to_radians());
    Residual {
        equilibrium,
        end,
        range,
        gz_max: gz_max.max(0.0),
        angle_of_gz_max,
        gz_max_20: maximum(to_20).1.max(0.0),
        area_20: curve.area(equilibrium, to_20),
    }
}

/// MARPOL Annex I Reg. 28(6), the final stage of flooding of an oil tanker:
/// (a) the final waterline below every opening through which progressive
/// flooding may take place (the lowest one's height above it ≥ 0; not
/// assessed without openings); (b) the heel ≤ 25°, or ≤ 30° when the deck
/// edge is not immersed; (c) a residual range ≥ 20° beyond equilibrium, the
/// largest residual lever within it ≥ 0.1 m and the area within it ≥
/// 0.0175 m·rad.
pub fn marpol_28_6(
    r: &Residual,
    lowest_opening: Option<f64>,
    deck_edge_immersed: bool,
) -> Vec<RuleResult> {
    let heel_limit = if deck_edge_immersed { 25.0 } else { 30.0 };
    let heel = r.equilibrium.to_degrees();
    let at_least = |id: &str, text: &str, unit, required: f64, attained: f64| RuleResult {
        id: id.into(),
        text: text.into(),
        unit,
        bound: Bound::AtLeast,
        required: Some(required),
        attained: Some(attained),
        pass: Some(attained >= required),
        lever: None,
    };
    vec![
        RuleResult {
            id: "MARPOL 28(6)(a)".into(),
            text: "final waterline below openings of progressive flooding".into(),
            unit: "m",
            bound: Bound::AtLeast,
            required: Some(0.0),
            attained: lowest_opening,
            pass: lowest_opening.map(|h| h >= 0.0),
            lever: None,
        },
        RuleResult {
            id: "MARPOL 28(6)(b)".into(),
            text: if deck_edge_immersed {
                "heel at equilibrium (deck edge immersed)"
            } else {
                "heel at equilibrium (deck edge not immersed)"
            }
            .into(),
            unit: "deg",
            bound: Bound::AtMost,
            required: Some(heel_limit),
            attained: Some(heel),
            pass: Some(heel <= heel_limit),
            lever: None,
        },
        at_least(
            "MARPOL 28(6)(c)",
            "residual range beyond equilibrium",
            "deg",
            20.0,
            r.range.to_degrees(),
        ),
        at_least(
            "MARPOL 28(6)(c)",
            "residual GZ max within the 20 deg range",
            "m",
            0.1,
            r.gz_max_20,
        ),
        at_least(
            "MARPOL 28(6)(c)",
            "residual area within the 20 deg range",
            "m_rad",
            0.0175,
            r.area_20,
        ),
    ]
}

/// SOLAS II-1 Reg. 7-2: s_final = K [(GZ_max/0.12)(Range/16)]^¼, GZ_max (m)
/// taken at most 0.12 and Range (°) at most 16, K = 1 for θ_e ≤ θ_min, 0
/// for θ_e ≥ θ_max, √((θ_max − θ_e)/(θ_max − θ_min)) between. Returns
/// (s, K).
pub fn solas_7_2(r: &Residual, ship: ShipType) -> (f64, f64) {
    let (min, max) = ship.heel_bounds();
    let theta = r.equilibrium.to_degrees();
    let k = if theta <= min {
        1.0
    } else if theta >= max {
        0.0
    } else {
        ((max - theta) / (max - min)).sqrt()
    };
    let gz = r.gz_max.clamp(0.0, 0.12);
    let range = r.range.to_degrees().clamp(0.0, 16.0);
    (k * ((gz / 0.12) * (range / 16.0)).powf(0.25), k)
}

/// The survival factor as a rule: s ≥ 1, she survives the case in full.
fn survival_rule(s: f64) -> RuleResult {
    RuleResult {
        id: "SOLAS II-1/7-2".into(),
        text: "survival factor s_final".into(),
        unit: "1",
        bound: Bound::AtLeast,
        required: Some(1.0),
        attained: Some(s),
        pass: Some(s >= 1.0 - 1e-12),
        lever: None,
    }
}

/// Damage cases a run may assess: each a damaged curve of
/// [`DAMAGED_CURVE_DEG`] + 1 free-trim solutions.
pub const DAMAGE_CASES: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 1000,
    each: "a damage case (its equilibrium and a 61-heel damaged curve)",
};

/// Every case of `cases` (each a list of flooded compartments) on the same
/// condition, in parallel; more than [`DAMAGE_CASES`] is refused.
pub fn assess_all(
    req: &DamageRequest,
    cases: &[Vec<LostBuoyancy>],
) -> Result<Vec<DamageAnalysis>, PhysicsError> {
    use rayon::prelude::*;
    if cases.len() > DAMAGE_CASES.most {
        return Err(PhysicsError::InvalidValue {
            what: "damage cases".into(),
            expected: format!(
                "at most {} ({}) so that the run ends in seconds",
                DAMAGE_CASES.most, DAMAGE_CASES.each
            ),
            got: format!("{}", cases.len()),
        });
    }
    let deck = intact_state(req)?;
    cases
        .par_iter()
        .map(|lost| assess_with_deck(&DamageRequest { lost, ..*req }, &deck))
        .collect()
}
