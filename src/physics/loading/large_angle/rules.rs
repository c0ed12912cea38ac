//! Stability criteria as data: each [`Criterion`] is a quantity of the GZ
//! curve (an area between angles, GZ at an angle, the largest GZ, its angle,
//! the range, GM, the heel of equilibrium under a heeling lever, the weather
//! criterion's two parts), a bound and a value. The built-in library states
//! the IMO 2008 IS Code Part A 2.2 and 2.3 and the passenger ship's 3.1 in
//! these terms; a criteria file (`--criteria`) chooses from it and adds its
//! own in the same terms, so that a rule restated by a user and the built-in
//! one are evaluated by the same code.
//!
//! The first rule of IS Code 2.2.1 on GZ = 0.5 sin 2φ: an area to 30° of
//! (1 − cos 60°)/4 = 0.125 m·rad against the 0.055 required; a heeling lever
//! of 0.25 cos φ holds her at sin φ = 0.25:
//!
//! ```
//! use hydro::physics::loading::large_angle::GzCurve;
//! use hydro::physics::loading::large_angle::criteria::{Assessment, Bound};
//! use hydro::physics::loading::large_angle::rules::{Criterion, Heeling, Measure, apply, is_code_2008};
//!
//! let angles: Vec<f64> = (0..=90).map(|d| (d as f64).to_radians()).collect();
//! let levers: Vec<f64> = angles.iter().map(|a| 0.5 * (2.0 * a).sin()).collect();
//! let curve = GzCurve::new(angles, levers).unwrap();
//! let a = Assessment::of_curve(&curve, 1.0, None, None);
//! let results = apply(&is_code_2008(), &a);
//! let first = &results[0];
//! assert_eq!((first.id.as_str(), first.unit), ("2.2.1", "m_rad"));
//! assert!((first.attained.unwrap() - 0.125).abs() < 1e-7);
//! assert_eq!((first.required, first.pass), (Some(0.055), Some(true)));
//! let heel = Criterion::new(
//!     "A",
//!     "heel under 0.25 cos φ",
//!     Measure::Heel { heeling: Heeling::Lever { upright: 0.25, cosine: true }, deck_edge_fraction: None },
//!     Bound::AtMost,
//!     20.0,
//! );
//! let r = &apply(&[heel], &a)[0];
//! assert!((r.attained.unwrap() - 0.25f64.asin().to_degrees()).abs() < 1e-4);
//! ```

use super::criteria::{Assessment, Bound, HeelingLever, RuleResult};

/// What heels her: a lever at upright, constant or falling as cos φ, or one
/// that follows from a moment, a wind or a turn.
#[derive(Debug, Clone, PartialEq)]
pub enum Heeling {
    /// l(φ) = upright (m), × cos φ when `cosine`.
    Lever { upright: f64, cosine: bool },
    /// A heeling moment (N·m) at upright, × cos φ.
    Moment(f64),
    /// A mass (kg) moved `lever` m off the centreline, × cos φ: passengers
    /// crowding to one side, a crane's load at its outreach: m y/Δ.
    Weight { mass: f64, lever: f64 },
    /// A transverse force (N) `height` m above the centre of lateral
    /// resistance, × cos φ: a tow line's pull, F h/(g Δ).
    Force { force: f64, height: f64 },
    /// A steady wind: P A Z/(g Δ), constant (as IS Code 2.3's l_w1), P in
    /// N/m², A in m², Z in m.
    Wind {
        pressure: f64,
        area: f64,
        height: f64,
    },
    /// Turning at the service speed v₀ (m/s), IS Code 3.1: M_R = 0.200
    /// (v₀²/L_WL) Δ (KG − d/2), × cos φ.
    Turning { speed: f64 },
}

/// The quantity a criterion judges. Angles in rad.
#[derive(Debug, Clone, PartialEq)]
pub enum Measure {
    /// ∫ GZ dφ from `from` to `to` (m·rad), `to` no further than the
    /// curve's end and, when `or_flooding`, the flooding angle θ_f.
    Area {
        from: f64,
        to: f64,
        or_flooding: bool,
    },
    /// GZ at an angle (m).
    GzAt { angle: f64 },
    /// The largest GZ at `from` or beyond (m).
    GzMax { from: f64 },
    /// The angle of the largest GZ (deg).
    AngleOfGzMax,
    /// The range of positive GZ (deg): from where GZ is first positive to
    /// where it vanishes, or to the curve's end.
    Range,
    /// GM₀, free-surface corrected (m).
    Gm,
    /// The angle of equilibrium under a heeling lever (deg): the first
    /// crossing of GZ and the lever; the bound also at most
    /// `deck_edge_fraction` of the deck-edge immersion angle where given.
    Heel {
        heeling: Heeling,
        deck_edge_fraction: Option<f64>,
    },
    /// IS Code 2.3: the steady-wind heel θ₀, at most 16° and 80 % of the
    /// deck-edge angle (the value is the 16°).
    WeatherHeel,
    /// IS Code 2.3: area b at least area a (the value is unused).
    WeatherAreas,
}

impl Measure {
    /// The unit of its required and attained values.
    pub fn unit(&self) -> &'static str {
        match self {
            Measure::Area { .. } | Measure::WeatherAreas => "m_rad",
            Measure::GzAt { .. } | Measure::GzMax { .. } | Measure::Gm => "m",
            _ => "deg",
        }
    }
}

/// One criterion: its id and text as reports show them, what it measures,
/// and the bound on it (in the measure's unit).
#[derive(Debug, Clone, PartialEq)]
pub struct Criterion {
    pub id: String,
    pub text: String,
    pub measure: Measure,
    pub bound: Bound,
    pub value: f64,
}

impl Criterion {
    pub fn new(id: &str, text: &str, measure: Measure, bound: Bound, value: f64) -> Criterion {
        Criterion {
            id: id.to_string(),
            text: text.to_string(),
            measure,
            bound,
            value,
        }
    }
}

/// IMO 2008 IS Code Part A 2.2, the general criteria (is-code.md).
pub fn is_code_2_2() -> Vec<Criterion> {
    let d = f64::to_radians;
    let area = |from: f64, to: f64, or_flooding| Measure::Area {
        from: d(from),
        to: d(to),
        or_flooding,
    };
    vec![
        Criterion::new(
            "2.2.1",
            "area under GZ 0-30 deg",
            area(0.0, 30.0, false),
            Bound::AtLeast,
            0.055,
        ),
        Criterion::new(
            "2.2.1",
            "area under GZ 0-40 deg (or to flooding)",
            area(0.0, 40.0, true),
            Bound::AtLeast,
            0.090,
        ),
        Criterion::new(
            "2.2.1",
            "area under GZ 30-40 deg (or to flooding)",
            area(30.0, 40.0, true),
            Bound::AtLeast,
            0.030,
        ),
        Criterion::new(
            "2.2.2",
            "GZ at 30 deg or more",
            Measure::GzMax { from: d(30.0) },
            Bound::AtLeast,
            0.20,
        ),
        Criterion::new(
            "2.2.3",
            "angle of maximum GZ",
            Measure::AngleOfGzMax,
            Bound::AtLeast,
            25.0,
        ),
        Criterion::new(
            "2.2.4",
            "initial GM (free surface corrected)",
            Measure::Gm,
            Bound::AtLeast,
            0.15,
        ),
    ]
}

/// IMO 2008 IS Code Part A 2.3, the severe wind and rolling criterion.
pub fn is_code_2_3() -> Vec<Criterion> {
    vec![
        Criterion::new(
            "2.3",
            "weather: steady wind heel theta0 <= 16 deg and 80 % of deck edge",
            Measure::WeatherHeel,
            Bound::AtMost,
            16.0,
        ),
        Criterion::new(
            "2.3",
            "weather: area b >= area a",
            Measure::WeatherAreas,
            Bound::AtLeast,
            0.0,
        ),
    ]
}

/// The default rule set's name.
pub const IS_CODE_NAME: &str = "IMO 2008 Intact Stability Code, Part A 2.2 and 2.3";

/// The default rule set: IS Code 2.2 and 2.3.
pub fn is_code_2008() -> Vec<Criterion> {
    let mut rules = is_code_2_2();
    rules.extend(is_code_2_3());
    rules
}

/// IS Code Part A 3.1 (passenger ships): the heel from passengers crowding to one side
/// (their heeling moment, or their mass and transverse shift) at most 10°.
pub fn is_code_3_1_crowding(heeling: Heeling) -> Criterion {
    Criterion::new(
        "3.1",
        "heel from passengers crowding to one side",
        Measure::Heel {
            heeling,
            deck_edge_fraction: None,
        },
        Bound::AtMost,
        10.0,
    )
}

/// IS Code Part A 3.1 (passenger ships): the heel from turning at the service speed (m/s)
/// at most 10°.
pub fn is_code_3_1_turning(speed: f64) -> Criterion {
    Criterion::new(
        "3.1",
        "heel from turning at the service speed",
        Measure::Heel {
            heeling: Heeling::Turning { speed },
            deck_edge_fraction: None,
        },
        Bound::AtMost,
        10.0,
    )
}

/// Whether a rule set includes the weather criterion (IS Code 2.3), whose
/// data the vessel file may lack.
pub fn judges_weather(rules: &[Criterion]) -> bool {
    rules
        .iter()
        .any(|c| matches!(c.measure, Measure::WeatherHeel | Measure::WeatherAreas))
}

/// The heeling lever l(φ) (m) a heeling gives her, where the ship's data it
/// needs are known.
fn lever_of(heeling: &Heeling, a: &Assessment) -> Option<HeelingLever> {
    let (upright, cosine) = match heeling {
        Heeling::Lever { upright, cosine } => Some((*upright, *cosine)),
        Heeling::Moment(m) => a.ship.map(|s| (m / (s.g * s.mass), true)),
        Heeling::Weight { mass, lever } => a.ship.map(|s| (mass * lever / s.mass, true)),
        Heeling::Force { force, height } => a.ship.map(|s| (force * height / (s.g * s.mass), true)),
        Heeling::Wind {
            pressure,
            area,
            height,
        } => a
            .ship
            .map(|s| (pressure * area * height / (s.g * s.mass), false)),
        Heeling::Turning { speed } => a.ship.map(|s| {
            let moment =
                0.200 * speed * speed / s.waterline_length * s.mass * (s.kg - s.draught / 2.0);
            (moment / (s.g * s.mass), true)
        }),
    }?;
    Some(HeelingLever { upright, cosine })
}

/// The required and attained values of a criterion on an assessment (in its
/// unit), and whether it fails though unmeasured (no equilibrium under its
/// heeling lever: she capsizes).
fn measured(c: &Criterion, a: &Assessment) -> (Option<f64>, Option<f64>, bool) {
    let lever = match &c.measure {
        Measure::Heel { heeling, .. } => lever_of(heeling, a),
        _ => None,
    };
    let deg = f64::to_degrees;
    let end = a.curve.range().1;
    let attained = match &c.measure {
        Measure::Area {
            from,
            to,
            or_flooding,
        } => {
            let mut limit = to.min(end);
            if *or_flooding {
                limit = limit.min(a.flooding_angle.unwrap_or(f64::INFINITY));
            }
            Some(a.curve.area(*from, limit))
        }
        Measure::GzAt { angle } => (*angle <= end).then(|| a.curve.value(*angle)),
        Measure::GzMax { from } => (end >= *from).then(|| {
            let on_curve = a.curve.maximum(*from, end).1;
            match a.maximum {
                Some((heel, gz)) if heel >= *from => on_curve.max(gz),
                _ => on_curve,
            }
        }),
        Measure::AngleOfGzMax => Some(deg(a
            .maximum
            .map_or_else(|| a.curve.maximum(0.0, end).0, |m| m.0))),
        Measure::Range => {
            let start = if a.curve.value(0.0) >= 0.0 {
                0.0
            } else {
                a.curve
                    .crossings(0.0, 0.0, end)
                    .first()
                    .copied()
                    .unwrap_or(end)
            };
            let peak = a
                .maximum
                .map_or_else(|| a.curve.maximum(start, end).0, |m| m.0);
            let vanishing = a
                .vanishing_angle
                .or_else(|| {
                    a.curve
                        .crossings(0.0, peak.max(start), end)
                        .first()
                        .copied()
                })
                .unwrap_or(end);
            Some(deg((vanishing - start).max(0.0)))
        }
        Measure::Gm => Some(a.gm0),
        Measure::Heel { .. } => {
            let Some(lever) = lever else {
                return (Some(c.value), None, false);
            };
            if a.curve.value(0.0) >= lever.at(0.0) {
                Some(0.0)
            } else {
                match a.curve.crossings_of(&|phi| lever.at(phi), 0.0, end).first() {
                    Some(heel) => Some(deg(*heel)),
                    None => return (Some(c.value), None, true),
                }
            }
        }
        Measure::WeatherHeel => a.weather.as_ref().map(|w| deg(w.theta0)),
        Measure::WeatherAreas => a.weather.as_ref().map(|w| w.area_b),
    };
    let required = match &c.measure {
        Measure::Heel {
            deck_edge_fraction: Some(f),
            ..
        } => Some(
            a.deck_edge_angle
                .map_or(c.value, |d| c.value.min(f * deg(d))),
        ),
        Measure::WeatherHeel => a.weather.as_ref().map(|_| {
            let deck = a.deck_edge_angle.map_or(f64::INFINITY, |d| 0.8 * deg(d));
            deck.min(c.value)
        }),
        Measure::WeatherAreas => a.weather.as_ref().map(|w| w.area_a),
        _ => Some(c.value),
    };
    (required, attained, false)
}

/// Applies criteria to an assessment: each required against its attained
/// value by its bound; `pass` is `None` when the assessment lacks what a
/// criterion needs (no weather data), false when she finds no equilibrium
/// under a heeling lever.
pub fn apply(rules: &[Criterion], a: &Assessment) -> Vec<RuleResult> {
    rules
        .iter()
        .map(|c| {
            let (required, attained, capsizes) = measured(c, a);
            let pass = match (required, attained) {
                _ if capsizes => Some(false),
                (Some(q), Some(v)) => Some(match c.bound {
                    Bound::AtLeast => v >= q,
                    Bound::AtMost => v <= q,
                }),
                _ => None,
            };
            RuleResult {
                id: c.id.clone(),
                text: c.text.clone(),
                unit: c.measure.unit(),
                bound: c.bound,
                required,
                attained,
                pass,
                lever: match &c.measure {
                    Measure::Heel { heeling, .. } => lever_of(heeling, a),
                    _ => None,
                },
            }
        })
        .collect()
}
