//! A loading condition assessed end to end: where it floats, its GZ curve at
//! free trim with the Code's free-surface correction, the angles at which the
//! curve vanishes, the deck edge and each opening immerse, and the IS Code
//! criteria. Also the KN cross curves of a hull.
//!
//! A box barge's condition: GM = KB + BM_T − KG and the IS Code's rules judged:
//!
//! ```
//! use hydro::physics::loading::large_angle::{FreeSurface, LoadItem, StabilityRequest, analyse};
//! use hydro::physics::mesh::{Mesh, hull_datum};
//! use hydro::physics::Vector3;
//!
//! let (l, b, t, kg, rho) = (60.0, 12.0, 3.0, 4.0, 1025.0);
//! let mesh = Mesh::cuboid(Vector3::new(-l / 2.0, -b / 2.0, -4.0), Vector3::new(l / 2.0, b / 2.0, t));
//! let items = [LoadItem {
//!     name: "lightship".into(),
//!     mass: rho * l * b * t,
//!     centre: Vector3::new(0.0, 0.0, t - kg),
//!     free_surface_moments: [0.0; 2],
//! }];
//! let heels: Vec<f64> = (0..=80).map(|d| (d as f64).to_radians()).collect();
//! let a = analyse(&StabilityRequest {
//!     mesh: &mesh,
//!     rho,
//!     g: 9.81,
//!     datum: hull_datum(&mesh, None, None).unwrap(),
//!     items: &items,
//!     liquids: &[],
//!     free_surface: FreeSurface::Shift,
//!     openings: &[],
//!     wind: None,
//!     heels: &heels,
//!     criteria: &hydro::physics::loading::large_angle::is_code_2008(),
//! })
//! .unwrap();
//! let gm = t / 2.0 + b * b / (12.0 * t) - kg;
//! assert!((a.gm_corrected - gm).abs() < 1e-9);
//! assert!((a.kg - kg).abs() < 1e-12);
//! let gm_rule = a.results.iter().find(|r| r.id == "2.2.4").unwrap();
//! assert!((gm_rule.attained.unwrap() - gm).abs() < 1e-9);
//! assert_eq!(gm_rule.pass, Some(gm >= 0.15));
//! ```

use super::criteria::{
    Assessment, RuleResult, ShipData, Weather, WeatherInput, roll_angle, weather_criterion,
};
use super::curve::GzCurve;
use super::gz::{GzPoint, StabilityCase, deck_vertices, deepest_of, depth_of, level_sinkage};
use super::loading::{
    ConditionTotals, FreeSurface, Gravity, LoadItem, ShiftingLiquid, condition_totals,
};
use super::rules::{Criterion, apply};
use crate::physics::PhysicsError;
use crate::physics::mesh::{
    Datum, Equilibrium, Mesh, MeshHydrostatics, Position, find_equilibrium,
};
use crate::physics::plausibility::{Verdict, displacement_against_hull};
use nalgebra::Vector3;

/// Wind and bilge data for the weather criterion.
#[derive(Debug, Clone, PartialEq)]
pub struct Wind {
    /// A (m²) and Z (m).
    pub lateral_area: f64,
    pub lateral_lever: f64,
    /// P (N/m²).
    pub wind_pressure: f64,
    /// A_k (m²).
    pub bilge_keel_area: f64,
    pub sharp_bilges: bool,
}

/// What to assess.
#[derive(Debug, Clone, Copy)]
pub struct StabilityRequest<'a> {
    pub mesh: &'a Mesh,
    pub rho: f64,
    pub g: f64,
    /// The baseline (BODY z) from which draughts and KG are measured, and
    /// the draught marks (BODY x: the perpendiculars, or the hull's ends).
    pub datum: Datum,
    pub items: &'a [LoadItem],
    /// The slack tanks' liquids whose shape is known (each also among the
    /// items, at its upright centroid).
    pub liquids: &'a [ShiftingLiquid],
    /// Whether those liquids move in the GZ curve or are corrected by their
    /// moments.
    pub free_surface: FreeSurface,
    /// Openings: name and BODY point.
    pub openings: &'a [(String, Vector3<f64>)],
    pub wind: Option<&'a Wind>,
    /// Heel angles (rad, increasing, from 0 or above).
    pub heels: &'a [f64],
    /// The criteria to judge (the IS Code's 2.2 and 2.3 by default:
    /// [`super::rules::is_code_2008`]).
    pub criteria: &'a [Criterion],
}

/// Draughts at the marks (the perpendiculars, or the hull's ends) and
/// midway between them, read as a draught mark reads them: along the ship's
/// vertical from the baseline to the water (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Draughts {
    pub aft: f64,
    pub mean: f64,
    pub fore: f64,
    /// Trim by the stern, T_aft − T_fore (m).
    pub trim: f64,
}

/// An angle where something meets the water, with the floating position there.
#[derive(Debug, Clone, PartialEq)]
pub struct Immersion {
    pub name: String,
    pub point: Option<GzPoint>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StabilityAnalysis {
    pub totals: ConditionTotals,
    /// How the curve took the free surfaces, and the liquids it moved (none
    /// with [`FreeSurface::Code`]).
    pub free_surface: FreeSurface,
    pub shifted: Vec<String>,
    /// Slack tanks corrected by their moment although the liquids shift:
    /// those of no known shape.
    pub unshifted: Vec<String>,
    /// KG: the CG's height above the datum's baseline (m).
    pub kg: f64,
    /// The free floating position (heel free, loll searched).
    pub floating: Equilibrium,
    pub draughts: Draughts,
    /// Upright at free trim: the curve's start.
    pub upright: GzPoint,
    pub upright_draughts: Draughts,
    /// GM₀ = I_T/∇ − BG at the upright position (m), and with FSM/Δ taken off.
    pub gm_solid: f64,
    pub gm_corrected: f64,
    /// The curve's points, by heel (negative heels only for the weather criterion).
    pub points: Vec<GzPoint>,
    /// The corrected curve.
    pub curve: GzCurve,
    pub maximum: Option<GzPoint>,
    pub vanishing: Option<GzPoint>,
    pub deck_edge: Option<GzPoint>,
    pub openings: Vec<Immersion>,
    pub flooding_angle: Option<f64>,
    pub weather_input: Option<WeatherInput>,
    pub weather: Option<Result<Weather, PhysicsError>>,
    pub assessment: Assessment,
    pub results: Vec<RuleResult>,
    /// Whether the criteria include the weather criterion (IS Code 2.3).
    pub weather_judged: bool,
}

impl StabilityAnalysis {
    /// What the user should know: negative corrected GM, an angle of loll,
    /// no weather criterion (no wind given), or one that could not be
    /// assessed.
    pub fn notices(&self) -> Vec<crate::physics::Notice> {
        use crate::physics::Notice;
        let mut notices = vec![];
        if self.gm_corrected < 0.0 {
            notices.push(Notice::Warning(format!(
                "GM corrected for free surfaces is {:.4} m: unstable upright",
                self.gm_corrected
            )));
        }
        if !self.unshifted.is_empty() {
            notices.push(Notice::Note(format!(
                "no shape given for {}: corrected by the upright moment, FSM sin φ/Δ, while the other liquids shift",
                self.unshifted.join(", ")
            )));
        }
        if self.floating.loll {
            notices.push(Notice::Warning(format!(
                "the condition floats at an angle of loll, φ = {:.3}°",
                self.floating.position.phi.to_degrees()
            )));
        }
        match &self.weather {
            _ if !self.weather_judged => {}
            None => notices.push(Notice::Note(
                "no [weather] section: the weather criterion (IS Code 2.3) is not assessed".into(),
            )),
            Some(Err(e)) => notices.push(Notice::Warning(format!("weather criterion: {e}"))),
            Some(Ok(_)) => {}
        }
        notices
    }

    /// Whether no criterion failed (those not assessed do not fail).
    pub fn passed(&self) -> bool {
        self.results.iter().all(|r| r.pass != Some(false))
    }
}

/// KN = GZ + KG sin φ: the righting lever with G at the baseline (m).
pub fn kn(gz: f64, kg: f64, heel: f64) -> f64 {
    gz + kg * heel.sin()
}

/// Draughts on the datum's baseline at its aft and fore marks (BODY x: the
/// perpendiculars, or the hull's ends) and midway between them.
/// The draughts at a floating position: the depth d of the keel point (on
/// the baseline at the mark's x, on the centreline) below the water, over
/// cos φ cos θ, the cosine between the ship's vertical and the earth's, so
/// that the reading is the length of the mark from the keel to the water
/// (exact for the plane water surface).
pub fn draughts(datum: &Datum, position: &Position) -> Draughts {
    let along_marks = position.phi.cos() * position.theta.cos();
    let at = |x: f64| depth_of(&Vector3::new(x, 0.0, datum.baseline_z), position) / along_marks;
    let [aft_x, fore_x] = datum.marks;
    let (aft, fore) = (at(aft_x), at(fore_x));
    Draughts {
        aft,
        mean: at(0.5 * (aft_x + fore_x)),
        fore,
        trim: aft - fore,
    }
}

/// The first index k at which f changes sign between points k and k + 1:
/// from below zero to zero or above when `rising`, else from above zero to
/// zero or below.
fn first_crossing(points: &[GzPoint], f: &dyn Fn(&GzPoint) -> f64, rising: bool) -> Option<usize> {
    points.windows(2).position(|w| {
        let (a, b) = (f(&w[0]), f(&w[1]));
        if rising {
            a < 0.0 && b >= 0.0
        } else {
            a > 0.0 && b <= 0.0
        }
    })
}

/// The grid the criteria are judged on (degrees: first, step, last): the
/// IS Code's angles (30°, 40°, θ₂ ≤ 50°, GZ_max at 25° or more) all lie
/// within it, and the maximum, vanishing, deck-edge and flooding angles are
/// refined between its samples.
pub const CRITERIA_HEELS_DEG: (f64, f64, f64) = (0.0, 1.0, 80.0);

/// Assesses a loading condition on its hull: the floating position, the GZ curve
/// at free trim (GZ − FSM sin φ/Δ), its maximum and vanishing angle, the
/// deck-edge and downflooding angles (each solved at the angle itself), and
/// the IS Code 2008 criteria 2.2 and, with wind data, 2.3.
pub fn analyse(req: &StabilityRequest) -> Result<StabilityAnalysis, PhysicsError> {
    let totals = condition_totals(req.items);
    hull_can_carry(req.mesh, totals.mass, req.rho)?;
    let case = StabilityCase {
        mesh: req.mesh,
        mass: totals.mass,
        rho: req.rho,
        cg: totals.centre_of_gravity,
        free_surface_moment: totals.free_surface_moment,
        liquids: req.free_surface.moving(req.liquids),
        lost: &[],
    };
    let upright = case.upright()?;
    let upright_draughts = draughts(&req.datum, &upright.solution.position);
    let floating = floating_position(&case, upright.solution.position)?;
    let draughts_now = draughts(&req.datum, &floating.position);
    let h = &upright.solution.hydrostatics;
    let gm_solid = h.waterplane.transverse_inertia / h.volume
        - (h.centre_of_buoyancy.z - upright.solution.cg_earth.z);
    let gm_corrected = gm_solid - totals.free_surface_correction();
    let weather_input = req
        .wind
        .map(|w| weather_ship_data(req, &totals, h, upright_draughts.mean, gm_corrected, w));
    // To windward of upright as far as θ₁ (and two steps more) for area a.
    let theta1 = weather_input
        .as_ref()
        .filter(|w| w.gm > 0.0)
        .map(|w| roll_angle(w).0);
    let (points, printed_points) = criteria_and_printed_points(&case, req.heels, theta1)?;
    let curve = GzCurve::new(
        points.iter().map(|p| p.heel).collect(),
        points.iter().map(|p| p.gz_corrected).collect(),
    )?;
    let positive = points.partition_point(|p| p.heel < 0.0);
    let side = &points[positive..];
    let Landmarks {
        maximum,
        vanishing,
        deck_edge,
        openings,
    } = landmarks(&case, req, side, &upright.solution.position)?;
    let flooding_angle = openings
        .iter()
        .filter_map(|o| o.point.as_ref().map(|p| p.heel))
        .reduce(f64::min);
    let mut assessment = Assessment::of_curve(
        &curve,
        gm_corrected,
        flooding_angle,
        deck_edge.as_ref().map(|p| p.heel),
    );
    assessment.refine(
        maximum.as_ref().map(|m| (m.heel, m.gz_corrected)),
        vanishing.as_ref().map(|p| p.heel),
    );
    assessment.ship = Some(ShipData {
        mass: totals.mass,
        g: req.g,
        kg: req.datum.baseline_z - totals.centre_of_gravity.z,
        draught: upright_draughts.mean,
        waterline_length: h.waterline_length,
    });
    let weather = weather_input
        .as_ref()
        .map(|w| weather_criterion(&curve, w, flooding_angle));
    assessment.weather = weather.clone().and_then(Result::ok);
    let results = apply(req.criteria, &assessment);
    let (shifted, unshifted) = shifted_and_not(req, case.liquids);
    Ok(StabilityAnalysis {
        kg: req.datum.baseline_z - totals.centre_of_gravity.z,
        totals,
        free_surface: req.free_surface,
        shifted,
        unshifted,
        floating,
        draughts: draughts_now,
        upright,
        upright_draughts,
        gm_solid,
        gm_corrected,
        points: printed_points,
        curve,
        maximum,
        vanishing,
        deck_edge,
        openings,
        flooding_angle,
        weather_input,
        weather,
        assessment,
        results,
        weather_judged: super::rules::judges_weather(req.criteria),
    })
}

/// The liquids re-levelled in the curve, and the slack tanks corrected by
/// their moment though the others shift (no shape given).
fn shifted_and_not(
    req: &StabilityRequest,
    moving: &[ShiftingLiquid],
) -> (Vec<String>, Vec<String>) {
    let shifted: Vec<String> = moving.iter().map(|l| l.name.clone()).collect();
    let unshifted = if req.free_surface == FreeSurface::Code {
        Vec::new()
    } else {
        req.items
            .iter()
            .filter(|i| i.free_surface_moments[0] > 0.0 && !shifted.contains(&i.name))
            .map(|i| i.name.clone())
            .collect()
    };
    (shifted, unshifted)
}

/// The most rounds of [`floating_position`]: each moves the liquids to the
/// last position's level; a stable condition settles in a few.
const FLOATING_ROUNDS: usize = 100;

/// The free floating position (heel free, loll searched) of the case: with
/// its liquids held at their upright places, else found by rounds of
/// [`find_equilibrium`] with G where the liquids are at the last round's
/// heel and trim, until the position moves less than 1e-10 (rad, and m on
/// the hull's size) in a round. The rounds converge while the liquids' shift
/// is smaller than the hull's righting (GM corrected > 0); past
/// [`FLOATING_ROUNDS`] it is an error that says so.
fn floating_position(case: &StabilityCase, start: Position) -> Result<Equilibrium, PhysicsError> {
    let mut floating = find_equilibrium(case.mesh, case.mass, case.rho, &case.cg, start)?;
    if case.liquids.is_empty() {
        return Ok(floating);
    }
    let gravity = Gravity {
        mass: case.mass,
        upright: case.cg,
        liquids: case.liquids,
    };
    let size = case.mesh.size().max(1e-12);
    for _ in 0..FLOATING_ROUNDS {
        let p = floating.position;
        let cg = gravity.at(p.phi, p.theta)?.cg;
        let next = find_equilibrium(case.mesh, case.mass, case.rho, &cg, p)?;
        let q = next.position;
        let moved = ((q.z - p.z) / size)
            .abs()
            .max((q.phi - p.phi).abs())
            .max((q.theta - p.theta).abs());
        floating = next;
        if moved < 1e-10 {
            return Ok(floating);
        }
    }
    Err(PhysicsError::NoSolution(format!(
        "the liquids do not settle: after {FLOATING_ROUNDS} rounds of moving them to the floating position's level she still heels further (at {:.3}°); the slack tanks' free surfaces outweigh her righting",
        floating.position.phi.to_degrees()
    )))
}

/// The weather criterion's ship data from the upright hull at mean draught
/// `d`, with the corrected GM.
fn weather_ship_data(
    req: &StabilityRequest,
    totals: &ConditionTotals,
    h: &MeshHydrostatics,
    d: f64,
    gm_corrected: f64,
    w: &Wind,
) -> WeatherInput {
    WeatherInput {
        displacement_t: totals.mass / 1000.0,
        waterline_length: h.waterline_length,
        breadth: h.waterline_breadth,
        mean_draught: d,
        block_coefficient: h.volume / (h.waterline_length * h.waterline_breadth * d),
        kg: req.datum.baseline_z - totals.centre_of_gravity.z,
        gm: gm_corrected,
        lateral_area: w.lateral_area,
        lateral_lever: w.lateral_lever,
        wind_pressure: w.wind_pressure,
        bilge_keel_area: w.bilge_keel_area,
        sharp_bilges: w.sharp_bilges,
        g: 9.81,
    }
}

/// The GZ points the criteria are judged on ([`CRITERIA_HEELS_DEG`]) and the
/// ones printed at `heels` (the same points when the grids agree), each with
/// the heels to windward as far as θ₁ and two steps more when there is one.
/// The criteria are judged on one grid whatever the printed one, so that no
/// result moves with --heel and none is cut off by a short range.
fn criteria_and_printed_points(
    case: &StabilityCase<'_>,
    heels: &[f64],
    theta1: Option<f64>,
) -> Result<(Vec<GzPoint>, Vec<GzPoint>), PhysicsError> {
    let with_windward = |step: f64, heels: &[f64]| -> Vec<f64> {
        let mut all: Vec<f64> = Vec::new();
        if let Some(theta1) = theta1 {
            let n = (theta1 / step).ceil() as usize + 2;
            all.extend((1..=n.min(200)).rev().map(|k| -(k as f64) * step));
        }
        all.extend_from_slice(heels);
        all
    };
    let criteria_heels: Vec<f64> = (0..=CRITERIA_HEELS_DEG.2 as usize)
        .map(|k| (k as f64 * CRITERIA_HEELS_DEG.1).to_radians())
        .collect();
    let points = case.curve(&with_windward(
        CRITERIA_HEELS_DEG.1.to_radians(),
        &criteria_heels,
    ))?;
    let printed_points = if heels == criteria_heels.as_slice() {
        points.clone()
    } else {
        let step = heels
            .windows(2)
            .map(|w| w[1] - w[0])
            .next()
            .unwrap_or(1f64.to_radians());
        case.curve(&with_windward(step, heels))?
    };
    Ok((points, printed_points))
}

/// Whether the hull can carry `mass` (kg) at density `rho` at all: its
/// whole volume, deep under, must exceed the displacement (and the
/// displacement be more than a millionth of it: else the masses or the
/// density are off).
fn hull_can_carry(mesh: &Mesh, mass: f64, rho: f64) -> Result<(), PhysicsError> {
    let size = mesh.size().max(1e-12);
    let whole = crate::physics::mesh::closed_hydrostatics(
        mesh,
        &Position {
            z: 2.0 * size,
            ..Position::default()
        },
    )?
    .volume;
    let needed = mass / rho;
    if needed.is_nan() || needed >= whole {
        return Err(PhysicsError::NoSolution(format!(
            "the condition displaces {needed:.3} m³ and the whole hull only {whole:.3} m³: it sinks"
        )));
    }
    if needed < 1e-6 * whole {
        return Err(PhysicsError::NoSolution(format!(
            "the condition displaces {needed:.3e} m³, under a millionth of the hull's {whole:.3} m³: check the masses and the density"
        )));
    }
    Ok(())
}

/// The curve's landmarks: its maximum, the angle of vanishing stability,
/// the deck edge's immersion and each opening's.
struct Landmarks {
    maximum: Option<GzPoint>,
    vanishing: Option<GzPoint>,
    deck_edge: Option<GzPoint>,
    openings: Vec<Immersion>,
}

/// The landmarks of the positive side `side` of the curve of `case`, each
/// refined between the samples around it: the maximum by golden sections,
/// the crossings by bisection.
fn landmarks(
    case: &StabilityCase,
    req: &StabilityRequest,
    side: &[GzPoint],
    upright: &Position,
) -> Result<Landmarks, PhysicsError> {
    // Maximum: golden sections around the best sample.
    let maximum = match side
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.gz_corrected.total_cmp(&b.1.gz_corrected))
    {
        Some((k, _)) if side.len() >= 2 => {
            let (a, b) = (k.saturating_sub(1), (k + 1).min(side.len() - 1));
            Some(case.maximum(&side[a], &side[b])?)
        }
        _ => None,
    };
    let refine =
        |f: &dyn Fn(&GzPoint) -> f64, rising: bool| -> Result<Option<GzPoint>, PhysicsError> {
            match first_crossing(side, f, rising) {
                Some(k) => Ok(Some(case.refine(f, &side[k], &side[k + 1])?)),
                None => Ok(None),
            }
        };
    let vanishing = refine(&|p| p.gz_corrected, false)?;
    let deck = deck_vertices(req.mesh, upright);
    let deck_edge = if deck.is_empty() {
        None
    } else {
        refine(&|p| deepest_of(req.mesh, &deck, &p.solution.position), true)?
    };
    let mut openings = Vec::new();
    for (name, point) in req.openings {
        let p = *point;
        openings.push(Immersion {
            name: name.clone(),
            point: refine(&|g| depth_of(&p, &g.solution.position), true)?,
        });
    }
    Ok(Landmarks {
        maximum,
        vanishing,
        deck_edge,
        openings,
    })
}

/// KN cross curves: for each displacement Δ (kg), the GZ curve at free trim of
/// the hull with G at the keel under the level-trim centre of buoyancy, so that
/// KN = GZ + KG sin φ is that GZ (m). Rows follow `heels`, columns the
/// displacements.
pub fn cross_curves(
    mesh: &Mesh,
    rho: f64,
    keel_z: f64,
    displacements: &[f64],
    heels: &[f64],
) -> Result<Vec<Vec<f64>>, PhysicsError> {
    let points = displacements.len().saturating_mul(heels.len());
    if points > super::GZ_HEELS.most {
        return Err(PhysicsError::InvalidValue {
            what: "displacements × heels".into(),
            expected: format!(
                "at most {} points (each {}) so that the run ends in seconds; fewer displacements or a wider heel step",
                super::GZ_HEELS.most,
                super::GZ_HEELS.each
            ),
            got: format!("{} × {} = {points}", displacements.len(), heels.len()),
        });
    }
    let whole = crate::physics::mesh::enclosed_volume(mesh)?;
    let mut columns = Vec::new();
    for &mass in displacements {
        if let Verdict::Refuse(why) = displacement_against_hull(mass, rho, whole) {
            return Err(PhysicsError::InvalidValue {
                what: "displacement".into(),
                expected: "a mass the closed hull can float (kg; 2000t for tonnes)".into(),
                got: why,
            });
        }
        let z = level_sinkage(mesh, mass / rho)?;
        let h = crate::physics::mesh::hydrostatics(
            mesh,
            &Position {
                z,
                ..Position::default()
            },
            crate::physics::mesh::Quadrature::Exact,
        )?;
        let case = StabilityCase {
            mesh,
            mass,
            rho,
            cg: Vector3::new(h.centre_of_buoyancy.x, 0.0, keel_z),
            free_surface_moment: 0.0,
            liquids: &[],
            lost: &[],
        };
        columns.push(
            case.curve(heels)?
                .into_iter()
                .map(|p| p.gz)
                .collect::<Vec<f64>>(),
        );
    }
    Ok((0..heels.len())
        .map(|k| columns.iter().map(|c| c[k]).collect())
        .collect())
}
