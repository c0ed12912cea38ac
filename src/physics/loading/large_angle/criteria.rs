//! What stability criteria judge: the [`Assessment`] of a corrected GZ curve
//! (its areas, maximum, GM, the flooding and deck-edge angles, the ship's
//! data for heeling levers) and the IMO 2008 Intact Stability Code's weather
//! criterion (Part A 2.3, as restated in the reference page `is-code.md`).
//! The criteria themselves are data (the `rules` module beside this one).
//!
//! On GZ = 0.5 sin 2φ the area to 30° is (1 − cos 60°)/4 = 0.125 m·rad and
//! the largest lever 0.5 m at 45°:
//!
//! ```
//! use hydro::physics::loading::large_angle::GzCurve;
//! use hydro::physics::loading::large_angle::criteria::Assessment;
//!
//! let angles: Vec<f64> = (0..=90).map(|d| (d as f64).to_radians()).collect();
//! let levers: Vec<f64> = angles.iter().map(|a| 0.5 * (2.0 * a).sin()).collect();
//! let curve = GzCurve::new(angles, levers).unwrap();
//! let a = Assessment::of_curve(&curve, 1.0, None, None);
//! assert!((a.area_0_30 - 0.125).abs() < 1e-7);
//! assert!((a.max_gz_from_30 - 0.5).abs() < 1e-9);
//! assert!((a.angle_of_max_gz - 45f64.to_radians()).abs() < 1e-6);
//! ```

use super::curve::GzCurve;
use crate::physics::PhysicsError;

/// Linear interpolation in a table of (x, y), the end values beyond its ends
/// (the Code's rule for its tables).
pub fn table_value(table: &[(f64, f64)], x: f64) -> f64 {
    let n = table.len();
    if x <= table[0].0 {
        return table[0].1;
    }
    if x >= table[n - 1].0 {
        return table[n - 1].1;
    }
    let k = table.partition_point(|&(a, _)| a <= x);
    let ((x0, y0), (x1, y1)) = (table[k - 1], table[k]);
    y0 + (y1 - y0) * (x - x0) / (x1 - x0)
}

/// IS Code 2.3 Table 1: X₁ against B/d.
pub const TABLE_X1: [(f64, f64); 12] = [
    (2.4, 1.00),
    (2.5, 0.98),
    (2.6, 0.96),
    (2.7, 0.95),
    (2.8, 0.93),
    (2.9, 0.91),
    (3.0, 0.90),
    (3.1, 0.88),
    (3.2, 0.86),
    (3.3, 0.84),
    (3.4, 0.82),
    (3.5, 0.80),
];
/// Table 2: X₂ against C_B.
pub const TABLE_X2: [(f64, f64); 6] = [
    (0.45, 0.75),
    (0.50, 0.82),
    (0.55, 0.89),
    (0.60, 0.95),
    (0.65, 0.97),
    (0.70, 1.00),
];
/// Table 3: k against A_k × 100 / (L B).
pub const TABLE_K: [(f64, f64); 8] = [
    (0.0, 1.00),
    (1.0, 0.98),
    (1.5, 0.95),
    (2.0, 0.88),
    (2.5, 0.79),
    (3.0, 0.74),
    (3.5, 0.72),
    (4.0, 0.70),
];
/// Table 4: s against the roll period T (s).
pub const TABLE_S: [(f64, f64); 8] = [
    (6.0, 0.100),
    (7.0, 0.098),
    (8.0, 0.093),
    (12.0, 0.065),
    (14.0, 0.053),
    (16.0, 0.044),
    (18.0, 0.038),
    (20.0, 0.035),
];

/// What the weather criterion needs of the ship and the wind.
#[derive(Debug, Clone, PartialEq)]
pub struct WeatherInput {
    /// Δ (t).
    pub displacement_t: f64,
    /// L_wl, B, d (m) and C_B.
    pub waterline_length: f64,
    pub breadth: f64,
    pub mean_draught: f64,
    pub block_coefficient: f64,
    /// KG (m above the keel) and GM corrected for free surfaces (m).
    pub kg: f64,
    pub gm: f64,
    /// A (m²): the projected lateral area above the waterline; Z (m): from its
    /// centre to the centre of the underwater lateral area (or half the draught).
    pub lateral_area: f64,
    pub lateral_lever: f64,
    /// P (N/m²), 504 unless the Administration allows less.
    pub wind_pressure: f64,
    /// A_k (m²): bilge keels, bar keel or both.
    pub bilge_keel_area: f64,
    /// Sharp bilges: k = 0.7.
    pub sharp_bilges: bool,
    /// g (m/s²) in l_w1; the Code's 9.81.
    pub g: f64,
}

/// The weather criterion's levers, angles (rad) and areas (m·rad).
#[derive(Debug, Clone, PartialEq)]
pub struct Weather {
    pub lw1: f64,
    pub lw2: f64,
    pub x1: f64,
    pub x2: f64,
    pub k: f64,
    pub r: f64,
    pub s: f64,
    /// T = 2 C B / √GM (s), C = 0.373 + 0.023 B/d − 0.043 L_wl/100.
    pub roll_period: f64,
    pub theta0: f64,
    pub theta1: f64,
    /// The first intercept of l_w2 with the curve.
    pub theta_r: f64,
    pub theta2: f64,
    pub area_a: f64,
    pub area_b: f64,
}

/// θ₁ (rad) of IS Code 2.3: 109 k X₁ X₂ √(r s) degrees, with the tables'
/// values; also returns (X₁, X₂, k, r, s, T).
pub fn roll_angle(w: &WeatherInput) -> (f64, [f64; 6]) {
    let (b, d, l) = (w.breadth, w.mean_draught, w.waterline_length);
    let x1 = table_value(&TABLE_X1, b / d);
    let x2 = table_value(&TABLE_X2, w.block_coefficient);
    let k = if w.sharp_bilges {
        0.7
    } else {
        table_value(&TABLE_K, w.bilge_keel_area * 100.0 / (l * b))
    };
    let r = 0.73 + 0.6 * (w.kg - d) / d;
    let c = 0.373 + 0.023 * (b / d) - 0.043 * (l / 100.0);
    let period = 2.0 * c * b / w.gm.sqrt();
    let s = table_value(&TABLE_S, period);
    let theta1 = (109.0 * k * x1 * x2 * (r * s).sqrt()).to_radians();
    (theta1, [x1, x2, k, r, s, period])
}

/// IS Code 2.3 on a GZ curve (corrected for free surfaces): l_w1 = P A Z /
/// (1000 g Δ), l_w2 = 1.5 l_w1, θ₀ the first upward intercept of l_w1, θ₁ from
/// [`roll_angle`], area a between l_w2 and the curve from θ₀ − θ₁ to the first
/// intercept θ_r of l_w2, area b above l_w2 from θ_r to θ₂ = min(θ_f, 50°, θ_c),
/// θ_c the second intercept. The curve must reach down to θ₀ − θ₁.
pub fn weather_criterion(
    curve: &GzCurve,
    w: &WeatherInput,
    flooding_angle: Option<f64>,
) -> Result<Weather, PhysicsError> {
    if w.gm.is_nan() || w.gm <= 0.0 {
        return Err(PhysicsError::NoSolution(format!(
            "the weather criterion needs a positive GM (corrected GM is {:.4} m)",
            w.gm
        )));
    }
    let lw1 =
        w.wind_pressure * w.lateral_area * w.lateral_lever / (1000.0 * w.g * w.displacement_t);
    let lw2 = 1.5 * lw1;
    let (theta1, [x1, x2, k, r, s, period]) = roll_angle(w);
    let (start, end) = curve.range();
    let upward = |level: f64, from: f64| -> Option<f64> {
        curve
            .crossings(level, from, end)
            .into_iter()
            .find(|&a| curve.value(a + 1e-6) > level)
    };
    let theta0 = upward(lw1, start.max(-1e-9)).ok_or_else(|| {
        PhysicsError::NoSolution(format!(
            "the steady wind lever l_w1 = {lw1:.4} m never meets the GZ curve: the ship capsizes in the wind"
        ))
    })?;
    let theta_r = upward(lw2, start.max(-1e-9)).ok_or_else(|| {
        PhysicsError::NoSolution(format!(
            "the gust lever l_w2 = {lw2:.4} m never meets the GZ curve"
        ))
    })?;
    if theta0 - theta1 < start - 1e-12 {
        return Err(PhysicsError::NoSolution(format!(
            "the GZ curve starts at {:.2}°, above θ₀ − θ₁ = {:.2}°",
            start.to_degrees(),
            (theta0 - theta1).to_degrees()
        )));
    }
    let theta_c = curve
        .crossings(lw2, theta_r + 1e-9, end)
        .into_iter()
        .find(|&a| curve.value(a + 1e-6) < lw2);
    let mut theta2 = 50f64.to_radians().min(end);
    if let Some(f) = flooding_angle {
        theta2 = theta2.min(f);
    }
    if let Some(c) = theta_c {
        theta2 = theta2.min(c);
    }
    let area_a = lw2 * (theta_r - (theta0 - theta1)) - curve.area(theta0 - theta1, theta_r);
    let area_b = if theta2 > theta_r {
        curve.area(theta_r, theta2) - lw2 * (theta2 - theta_r)
    } else {
        0.0
    };
    Ok(Weather {
        lw1,
        lw2,
        x1,
        x2,
        k,
        r,
        s,
        roll_period: period,
        theta0,
        theta1,
        theta_r,
        theta2,
        area_a,
        area_b,
    })
}

/// Everything a rule may look at, from a corrected GZ curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Assessment {
    /// Areas under GZ (m·rad): 0–30°, 0–min(40°, θ_f), 30°–min(40°, θ_f).
    pub area_0_30: f64,
    pub area_0_40: f64,
    pub area_30_40: f64,
    /// The largest GZ at 30° or more (m).
    pub max_gz_from_30: f64,
    /// The angle of the largest GZ (rad).
    pub angle_of_max_gz: f64,
    /// GM₀ corrected for free surfaces (m).
    pub gm0: f64,
    /// θ_f (rad), if any opening floods within the curve.
    pub flooding_angle: Option<f64>,
    /// The deck-edge immersion angle (rad), if found.
    pub deck_edge_angle: Option<f64>,
    pub weather: Option<Weather>,
    /// The curve itself, for the criteria at any angle.
    pub curve: GzCurve,
    /// The largest GZ refined between the curve's samples: (heel rad, GZ m).
    pub maximum: Option<(f64, f64)>,
    /// The angle of vanishing stability (rad), refined, if found.
    pub vanishing_angle: Option<f64>,
    /// What heeling levers from moments and turning need.
    pub ship: Option<ShipData>,
}

impl Assessment {
    /// Takes the maximum refined between the curve's samples (heel rad,
    /// GZ m) and the refined angle of vanishing stability, where found.
    pub fn refine(&mut self, maximum: Option<(f64, f64)>, vanishing: Option<f64>) {
        if let Some((heel, gz)) = maximum {
            self.angle_of_max_gz = heel;
            if heel >= 30f64.to_radians() {
                self.max_gz_from_30 = self.max_gz_from_30.max(gz);
            }
            self.maximum = Some((heel, gz));
        }
        self.vanishing_angle = vanishing;
    }
}

/// A condition's data for heeling levers: Δ (kg), g (m/s²), KG, the mean
/// draught d and the waterline length L_WL upright (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShipData {
    pub mass: f64,
    pub g: f64,
    pub kg: f64,
    pub draught: f64,
    pub waterline_length: f64,
}

impl Assessment {
    /// The Code's general quantities from a curve (angles of max GZ from the
    /// curve unless a refined one is given).
    pub fn of_curve(
        curve: &GzCurve,
        gm0: f64,
        flooding_angle: Option<f64>,
        deck_edge_angle: Option<f64>,
    ) -> Assessment {
        let (_, end) = curve.range();
        let d30 = 30f64.to_radians();
        let limit = 40f64
            .to_radians()
            .min(flooding_angle.unwrap_or(f64::INFINITY))
            .min(end);
        let (angle_of_max_gz, _) = curve.maximum(0.0, end);
        let max_gz_from_30 = if end >= d30 {
            curve.maximum(d30, end).1
        } else {
            f64::NAN
        };
        Assessment {
            area_0_30: curve.area(0.0, d30.min(end)),
            area_0_40: curve.area(0.0, limit),
            area_30_40: curve.area(d30, limit),
            max_gz_from_30,
            angle_of_max_gz,
            gm0,
            flooding_angle,
            deck_edge_angle,
            weather: None,
            curve: curve.clone(),
            maximum: None,
            vanishing_angle: None,
            ship: None,
        }
    }
}

/// A required value is a minimum or a maximum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bound {
    AtLeast,
    AtMost,
}

/// A rule applied: `pass` is `None` when it could not be assessed.
#[derive(Debug, Clone, PartialEq)]
pub struct RuleResult {
    pub id: String,
    pub text: String,
    pub unit: &'static str,
    pub bound: Bound,
    pub required: Option<f64>,
    pub attained: Option<f64>,
    pub pass: Option<bool>,
    /// The heeling lever a heel criterion judged against, where known.
    pub lever: Option<HeelingLever>,
}

/// A heeling lever l(φ) = `upright` (m), × cos φ when `cosine`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeelingLever {
    pub upright: f64,
    pub cosine: bool,
}

impl HeelingLever {
    /// l(φ) (m) at heel φ (rad).
    pub fn at(&self, phi: f64) -> f64 {
        if self.cosine {
            self.upright * phi.cos()
        } else {
            self.upright
        }
    }
}
