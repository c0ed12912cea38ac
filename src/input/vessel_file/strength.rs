//! A loading condition's weights along her length, for `hydro strength`:
//! the lightship's curve or blocks (`[lightship] curve`,
//! `[[lightship.block]]`), each item at a point or spread over its `length`,
//! each tank's liquid by its shape, and `[strength]`'s read-out stations and
//! permissible values (docs/vessel-format.md).

use super::field_check::Check;
use super::loading_condition::{LoadingCondition, build_condition, parse_condition_file};
use super::schema::{LightshipSection, VesselFile};
use crate::input::{InputError, read_document_text};
use crate::physics::loading::large_angle::ShiftingLiquid;
use crate::physics::loading::strength::{Limit, Load, STATIONS};
use crate::physics::loading::tanks::tank_mesh;
use std::path::Path;

/// Read-out stations when `[strength] stations` is not given: evenly from
/// end to end of the hull mesh, both ends included.
pub const DEFAULT_STATIONS: usize = 21;

/// A loading condition with its weights along her length.
#[derive(Debug, Clone)]
pub struct StrengthCondition {
    pub condition: LoadingCondition,
    pub loads: Vec<Load>,
    pub stations: Vec<f64>,
    pub limits: Vec<Limit>,
    /// How a weight was taken (a tank without a shape as a point), for the
    /// command to show.
    pub notes: Vec<String>,
}

/// Reads a vessel file's loading condition and its weight distribution.
pub fn load_strength(path: &Path) -> Result<StrengthCondition, InputError> {
    load_strength_text(path, &read_document_text(path)?)
}

/// [`load_strength`] from vessel text as if read from `path`.
pub fn load_strength_text(path: &Path, text: &str) -> Result<StrengthCondition, InputError> {
    let (file, read_notes) = parse_condition_file(path, text)?;
    let condition = build_condition(path, file.clone(), read_notes)?;
    let c = Check { path };
    let (lo, hi) = {
        let (lo, hi) = condition.hull.mesh.extent();
        (lo.x, hi.x)
    };
    let slack = 1e-9 * (hi - lo);
    let within = |field: &str, a: f64, b: f64| -> Result<(), InputError> {
        if a < lo - slack || b > hi + slack {
            return Err(c.fail(
                field,
                format!(
                    "reaches x = {a:.3} … {b:.3} m, beyond the hull ({lo:.3} … {hi:.3} m): a weight along her length must lie within her"
                ),
            ));
        }
        Ok(())
    };
    let mut notes = Vec::new();
    let lightship = file
        .lightship
        .as_ref()
        .ok_or_else(|| c.fail("lightship", "missing"))?;
    let z = condition.items[0].centre.z;
    let mut loads = lightship_loads(&c, lightship, z, (hi - lo, &within), &mut notes)?;
    for (i, it) in file.item.iter().enumerate() {
        let item = &condition.items[1 + i];
        loads.push(match it.length {
            None => Load::Point {
                name: item.name.clone(),
                mass: item.mass,
                centre: item.centre,
            },
            Some(length) => {
                let field = format!("{}.length", it.label(i));
                let length = c.positive(&field, length)?;
                let (a, b) = (item.centre.x - length / 2.0, item.centre.x + length / 2.0);
                within(&field, a, b)?;
                Load::Curve {
                    name: item.name.clone(),
                    points: vec![(a, item.mass / length), (b, item.mass / length)],
                    z: item.centre.z,
                }
            }
        });
    }
    tank_loads(&c, &condition, 1 + file.item.len(), &mut loads, &mut notes)?;
    let (stations, limits) = strength_section(&c, &file, (lo, hi, slack))?;
    Ok(StrengthCondition {
        condition,
        loads,
        stations,
        limits,
        notes,
    })
}

/// A check that a weight's extent (field, from x, to x) lies within the hull.
type Within<'a> = dyn Fn(&str, f64, f64) -> Result<(), InputError> + 'a;

/// The lightship's weight along her length: its curve or its blocks, each at
/// the lightship's height z, checked to hold its mass and centre (0.1 % of
/// the mass and of her length `length`).
fn lightship_loads(
    c: &Check,
    lightship: &LightshipSection,
    z: f64,
    (length, within): (f64, &Within),
    notes: &mut Vec<String>,
) -> Result<Vec<Load>, InputError> {
    let loads = match (&lightship.curve, lightship.block.is_empty()) {
        (Some(_), false) => {
            return Err(c.fail(
                "lightship.block",
                "give the lightship's weight as a curve or as blocks, not both",
            ));
        }
        (None, true) => {
            return Err(c.fail(
                "lightship.curve",
                "missing: longitudinal strength needs the lightship's weight along her length: [lightship] curve = [[x, kg/m], …] or [[lightship.block]]s with x_aft, x_fore, mass",
            ));
        }
        (Some(curve), true) => vec![lightship_curve(c, curve, z, within)?],
        (None, false) => {
            let mut loads = Vec::new();
            for (k, b) in lightship.block.iter().enumerate() {
                let f = |n: &str| format!("lightship.block[{k}].{n}");
                let (a, e) = (
                    c.finite(&f("x_aft"), b.x_aft)?,
                    c.finite(&f("x_fore"), b.x_fore)?,
                );
                if e <= a || e.is_nan() {
                    return Err(c.fail(
                        &f("x_fore"),
                        format!("{e} m: expected forward of x_aft = {a} m"),
                    ));
                }
                within(&format!("lightship.block[{k}]"), a, e)?;
                let w = c.positive(&f("mass"), b.mass)? / (e - a);
                loads.push(Load::Curve {
                    name: "lightship".into(),
                    points: vec![(a, w), (e, w)],
                    z,
                });
            }
            loads
        }
    };
    let field = if lightship.curve.is_some() {
        "lightship.curve"
    } else {
        "lightship.block"
    };
    let (mass, moment) = loads.iter().fold((0.0, 0.0), |(m, mx), l| match l {
        Load::Curve { points, .. } => {
            let (a, b) = crate::physics::loading::strength::curve_mass_and_moment(points);
            (m + a, mx + b)
        }
        _ => (m, mx),
    });
    let x = moment / mass;
    if (mass - lightship.mass).abs() > 1e-3 * lightship.mass {
        return Err(c.fail(
            field,
            format!(
                "holds {mass:.6e} kg, and [lightship] mass is {:.6e} kg: they must agree within 0.1 %",
                lightship.mass
            ),
        ));
    }
    if (x - lightship.x).abs() > 1e-3 * length {
        return Err(c.fail(
            field,
            format!(
                "has its centre at x = {x:.4} m, and [lightship] x is {:.4} m: they must agree within 0.1 % of her length",
                lightship.x
            ),
        ));
    }
    if (mass - lightship.mass).abs() > 1e-6 * lightship.mass
        || (x - lightship.x).abs() > 1e-6 * length
    {
        notes.push(format!(
            "the lightship along her length holds {mass:.7e} kg at x = {x:.6} m ({field}); strength floats her on that, stability on [lightship]'s {:.7e} kg at x = {:.6} m",
            lightship.mass, lightship.x
        ));
    }
    Ok(loads)
}

/// `[lightship] curve`: at least two points, x finite and not decreasing
/// (at most two at one x), kg/m finite and not negative, within her.
fn lightship_curve(
    c: &Check,
    curve: &[[f64; 2]],
    z: f64,
    within: &Within,
) -> Result<Load, InputError> {
    if curve.len() < 2 {
        return Err(c.fail(
            "lightship.curve",
            format!(
                "{} point(s): expected at least two [x, kg/m] pairs",
                curve.len()
            ),
        ));
    }
    for (k, [x, w]) in curve.iter().enumerate() {
        c.finite(&format!("lightship.curve[{k}][0]"), *x)?;
        c.non_negative(&format!("lightship.curve[{k}][1]"), *w)?;
        if k > 0 && *x < curve[k - 1][0] {
            return Err(c.fail(
                &format!("lightship.curve[{k}][0]"),
                format!(
                    "x = {x} m after x = {} m: expected x not decreasing",
                    curve[k - 1][0]
                ),
            ));
        }
        if k > 1 && *x == curve[k - 1][0] && *x == curve[k - 2][0] {
            return Err(c.fail(
                &format!("lightship.curve[{k}][0]"),
                format!("a third point at x = {x} m: a step takes two"),
            ));
        }
    }
    within("lightship.curve", curve[0][0], curve[curve.len() - 1][0])?;
    let points: Vec<(f64, f64)> = curve.iter().map(|p| (p[0], p[1])).collect();
    if crate::physics::loading::strength::curve_mass_and_moment(&points).0 <= 0.0 {
        return Err(c.fail(
            "lightship.curve",
            "holds no mass: expected some kg/m above zero",
        ));
    }
    Ok(Load::Curve {
        name: "lightship".into(),
        points,
        z,
    })
}

/// Each tank's liquid (the condition's items from `first_tank_item` on, one
/// a tank holding any): by its shape, levelled at her trim; a tank given by
/// capacity alone as a point load at its liquid's centre, with a note.
fn tank_loads(
    c: &Check,
    condition: &LoadingCondition,
    first_tank_item: usize,
    loads: &mut Vec<Load>,
    notes: &mut Vec<String>,
) -> Result<(), InputError> {
    let tank_items = &condition.items[first_tank_item..];
    let filled = condition
        .tanks
        .iter()
        .enumerate()
        .filter(|(_, t)| t.volume > 0.0);
    for ((i, tank), item) in filled.zip(tank_items) {
        loads.push(match &tank.geometry {
            Some(g) => {
                let fail = |e: crate::physics::PhysicsError| c.fail(&format!("tank[{i}]"), e.to_string());
                let mesh = tank_mesh(&g.shape, &tank.centre).map_err(fail)?;
                Load::Liquid(Box::new(
                    ShiftingLiquid::new(
                        &item.name,
                        mesh,
                        tank.volume / g.permeability,
                        (item.mass, tank.density),
                    )
                    .map_err(fail)?,
                ))
            }
            None => {
                notes.push(format!(
                    "tank '{}' has no shape: its liquid is a point load at x = {:.3} m; give its shape to spread it along her length",
                    tank.name, item.centre.x
                ));
                Load::Point {
                    name: item.name.clone(),
                    mass: item.mass,
                    centre: item.centre,
                }
            }
        });
    }
    Ok(())
}

/// `[strength]`: the stations (increasing, within the hull's ends `lo`,
/// `hi` to `slack`; default [`DEFAULT_STATIONS`] from end to end) and the
/// permissible values (x increasing, each value positive).
fn strength_section(
    c: &Check,
    file: &VesselFile,
    (lo, hi, slack): (f64, f64, f64),
) -> Result<(Vec<f64>, Vec<Limit>), InputError> {
    let section = file.strength.as_ref();
    let stations = match section.and_then(|s| s.stations.as_ref()) {
        None => (0..DEFAULT_STATIONS)
            .map(|k| lo + (hi - lo) * k as f64 / (DEFAULT_STATIONS - 1) as f64)
            .collect(),
        Some(list) => {
            if list.is_empty() || list.len() > STATIONS.most {
                return Err(c.fail(
                    "strength.stations",
                    format!("{} stations: expected 1 to {}", list.len(), STATIONS.most),
                ));
            }
            for (k, &x) in list.iter().enumerate() {
                let field = format!("strength.stations[{k}]");
                c.finite(&field, x)?;
                if k > 0 && x <= list[k - 1] {
                    return Err(c.fail(
                        &field,
                        format!("x = {x} m: expected the stations increasing"),
                    ));
                }
                if x < lo - slack || x > hi + slack {
                    return Err(c.fail(
                        &field,
                        format!("x = {x} m is beyond the hull ({lo:.3} … {hi:.3} m)"),
                    ));
                }
            }
            list.clone()
        }
    };
    let mut limits = Vec::new();
    for (k, l) in section.map_or(&[][..], |s| &s.limit[..]).iter().enumerate() {
        let f = |n: &str| format!("strength.limit[{k}].{n}");
        let x = c.finite(&f("x"), l.x)?;
        if let Some(prev) = limits.last().map(|p: &Limit| p.x)
            && x <= prev
        {
            return Err(c.fail(
                &f("x"),
                format!("x = {x} m: expected the limits' x increasing"),
            ));
        }
        limits.push(Limit {
            x,
            shear: c.positive(&f("shear"), l.shear)?,
            hogging: c.positive(&f("hogging"), l.hogging)?,
            sagging: c.positive(&f("sagging"), l.sagging)?,
        });
    }
    Ok((stations, limits))
}
