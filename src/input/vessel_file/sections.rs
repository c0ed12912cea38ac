//! Builders for the vessel file's geometric sections: hull mesh, waterplane,
//! area table, tanks and ballast, each checked field by field.

use super::field_check::Check;
use super::schema::{BallastSection, HullSection, QuadratureName, TankSection, WaterplaneSection};
use crate::input::InputError;
use crate::physics::hydrostatics::stability::rectangular_surface_inertia;
use crate::physics::hydrostatics::waterplane::{self, AreaTable, Waterplane};
use crate::physics::vessel::Sounding;
use crate::physics::vessel::{Particulars, Tank};
use nalgebra::Vector3;
use std::path::Path;

/// The hull mesh a vessel file names (its path, the mesh checked) and its
/// hydrostatics at rest.
pub(super) fn hull_hydrostatics(
    path: &Path,
    h: &HullSection,
) -> Result<
    (
        std::path::PathBuf,
        crate::physics::mesh::Mesh,
        crate::physics::mesh::MeshHydrostatics,
    ),
    InputError,
> {
    use crate::physics::mesh::{Position, Quadrature, hydrostatics};
    let mesh_path = crate::input::folder_of(path).join(&h.mesh);
    if !mesh_path.exists() {
        return Err(InputError::new(
            path,
            format!("mesh file {} does not exist", mesh_path.display()),
        )
        .in_field("hull.mesh"));
    }
    let mesh = crate::input::mesh_file::read_mesh(&mesh_path)?;
    let report = mesh.check();
    if report.inconsistent_edges > 0 {
        return Err(InputError::new(
            &mesh_path,
            format!(
                "the panel normals are inconsistent across {} edges",
                report.inconsistent_edges
            ),
        ));
    }
    let quadrature = match h.quadrature.unwrap_or(QuadratureName::Exact) {
        QuadratureName::Exact => Quadrature::Exact,
        QuadratureName::Wamit => Quadrature::Centroid,
    };
    let at_rest = hydrostatics(&mesh, &Position::default(), quadrature)
        .map_err(|e| InputError::new(&mesh_path, e.to_string()))?;
    Ok((mesh_path, mesh, at_rest))
}

/// The direct form: area, I_T and I_L given (LCF, TCF and I_xy optional).
fn direct_waterplane(c: &Check, w: &WaterplaneSection) -> Result<Waterplane, InputError> {
    let need = |field: &str, v: Option<f64>| {
        v.ok_or_else(|| {
            c.fail(
                &format!("waterplane.{field}"),
                "missing: the direct form needs area, i_t and i_l",
            )
        })
    };
    Ok(Waterplane {
        area: c.positive("waterplane.area", need("area", w.area)?)?,
        lcf: c
            .opt("waterplane.lcf", w.lcf, Check::finite)?
            .unwrap_or(0.0),
        tcf: c
            .opt("waterplane.tcf", w.tcf, Check::finite)?
            .unwrap_or(0.0),
        transverse_inertia: c.positive("waterplane.i_t", need("i_t", w.i_t)?)?,
        longitudinal_inertia: c.positive("waterplane.i_l", need("i_l", w.i_l)?)?,
        product_inertia: c
            .opt("waterplane.i_xy", w.i_xy, Check::finite)?
            .unwrap_or(0.0),
        is_upper_bound: false,
    })
}

/// The outline form: a polygon (x, y), or its starboard half when `half`.
fn outline_waterplane(
    c: &Check,
    points: &[[f64; 2]],
    half: bool,
) -> Result<Waterplane, InputError> {
    for (i, p) in points.iter().enumerate() {
        c.finite(&format!("waterplane.outline[{i}]"), p[0])?;
        c.finite(&format!("waterplane.outline[{i}]"), p[1])?;
        if half && p[1] < 0.0 {
            return Err(c.fail(
                &format!("waterplane.outline[{i}]"),
                format!("a starboard half needs y ≥ 0, got {}", p[1]),
            ));
        }
    }
    let full = if half {
        waterplane::mirror_starboard_half(points)
    } else {
        points.to_vec()
    };
    waterplane::from_polygon(&full).map_err(|e| c.fail("waterplane.outline", e.to_string()))
}

pub(super) fn build_waterplane(
    c: &Check,
    w: &WaterplaneSection,
    particulars: Option<Particulars>,
) -> Result<Waterplane, InputError> {
    let direct = w.area.is_some() || w.i_t.is_some() || w.i_l.is_some();
    let outline = w.outline.is_some();
    let rectangle = w.rectangle == Some(true);
    let coefficients = w.c_wp.is_some() || w.c_il.is_some();
    let forms = [direct, outline, rectangle, coefficients]
        .iter()
        .filter(|&&f| f)
        .count();
    if forms != 1 {
        return Err(c.fail(
            "waterplane",
            format!("expected exactly one form: area with i_t and i_l, outline, rectangle = true, or c_wp with c_il (found {forms})"),
        ));
    }
    let need_pp = |form: &str| {
        particulars.ok_or_else(|| {
            c.fail(
                "waterplane",
                format!("the {form} form needs particulars.lpp, beam and draft"),
            )
        })
    };
    if direct {
        return direct_waterplane(c, w);
    }
    if let Some(points) = &w.outline {
        return outline_waterplane(c, points, w.half == Some(true));
    }
    if rectangle {
        let pp = need_pp("rectangle")?;
        return Ok(waterplane::rectangular_bound(pp.length, pp.beam));
    }
    let pp = need_pp("coefficient")?;
    let c_wp = c.positive(
        "waterplane.c_wp",
        w.c_wp.ok_or_else(|| {
            c.fail(
                "waterplane.c_wp",
                "missing: the coefficient form needs c_wp and c_il",
            )
        })?,
    )?;
    let c_il = c.positive(
        "waterplane.c_il",
        w.c_il.ok_or_else(|| {
            c.fail(
                "waterplane.c_il",
                "missing: the coefficient form needs c_wp and c_il",
            )
        })?,
    )?;
    if c_wp > 1.0 {
        return Err(c.fail(
            "waterplane.c_wp",
            format!("expected a number in (0, 1], got {c_wp}"),
        ));
    }
    let lcf = c
        .opt("waterplane.lcf", w.lcf, Check::finite)?
        .unwrap_or(0.0);
    Ok(waterplane::from_coefficients(
        pp.length, pp.beam, c_wp, c_il, lcf,
    ))
}

pub(super) fn build_area_table(
    c: &Check,
    rows: &[[f64; 2]],
    waterplane: Option<&Waterplane>,
) -> Result<AreaTable, InputError> {
    if rows.len() < 2 {
        return Err(c.fail(
            "waterplane.area_table",
            "expected at least 2 rows [sinkage_m, area_m2]",
        ));
    }
    for (i, r) in rows.iter().enumerate() {
        let f = format!("waterplane.area_table[{i}]");
        c.finite(&f, r[0])?;
        c.positive(&f, r[1])?;
        if i > 0 && r[0] <= rows[i - 1][0] {
            return Err(c.fail(&f, "sinkage must increase strictly from row to row"));
        }
    }
    let table = AreaTable {
        sinkage: rows.iter().map(|r| r[0]).collect(),
        area: rows.iter().map(|r| r[1]).collect(),
    };
    if !(table.sinkage[0] <= 0.0 && *table.sinkage.last().unwrap() >= 0.0) {
        return Err(c.fail(
            "waterplane.area_table",
            "the sinkage column must span 0 (the still waterline)",
        ));
    }
    if let Some(wp) = waterplane {
        let a0 = table.area_at(0.0);
        if (a0 - wp.area).abs() > 0.01 * wp.area {
            return Err(c.fail(
                "waterplane.area_table",
                format!(
                    "A_wp(0) = {a0} m² differs from the waterplane area {} m² by more than 1 %",
                    wp.area
                ),
            ));
        }
    }
    Ok(table)
}

/// The closed hull a loading condition's tanks are cut to, and where their
/// notes and warnings go.
pub(super) struct HullSpaces<'a> {
    pub hull: &'a crate::physics::mesh::Mesh,
    pub notes: &'a mut Vec<String>,
    pub warnings: &'a mut Vec<String>,
}

pub(super) fn build_tank(
    c: &Check,
    i: usize,
    t: &TankSection,
    particulars: Option<Particulars>,
    spaces: Option<HullSpaces>,
) -> Result<Tank, InputError> {
    let f = |name: &str| format!("tank[{i}].{name}");
    let (geometry, centre) = super::tank_geometry::tank_geometry(c, ("tank", i), t)?;
    let (geometry, centre) = match (geometry, spaces) {
        (Some(g), Some(s)) => {
            let label = format!("tank '{}'", t.name);
            let field = if t.mesh.is_some() { f("mesh") } else { f("x") };
            let (g, centre) = super::tank_geometry::cut_to_hull(
                c,
                (&label, &field),
                (g, centre),
                s.hull,
                (s.notes, s.warnings),
            )?;
            (Some(g), centre)
        }
        (g, _) => (g, centre),
    };
    let density = c
        .opt(&f("density"), t.density, Check::positive)?
        .unwrap_or(1025.0);
    let (capacity, i_t, i_l, sounding, volume) = match &geometry {
        Some(g)
            if !matches!(
                g.shape,
                crate::physics::loading::tanks::TankShape::Box { .. }
            ) =>
        {
            let shaped = super::tank_geometry::ShapedTank::new(c, i, g, &centre)?;
            // Checked as any tank's filling; a level or ullage then from the
            // shape itself rather than the table.
            let mut volume =
                tank_volume(c, i, t, Some(&shaped.sounding), shaped.capacity, density)?;
            if let Some(level) = t.level.or(t.ullage.map(|u| shaped.height - u)) {
                volume = shaped.volume_at_level(c, i, level)?;
            }
            let (i_t, i_l) = shaped.surface_inertias(c, i, volume)?;
            (shaped.capacity, i_t, i_l, Some(shaped.sounding), volume)
        }
        _ => {
            let permeability = geometry.as_ref().map_or(1.0, |g| g.permeability);
            let (capacity, i_t, i_l) = tank_capacity(c, i, t)?;
            let capacity = capacity * permeability;
            let sounding = tank_sounding(c, i, t, capacity)?.map(|s| Sounding {
                rows: s
                    .rows
                    .iter()
                    .map(|&(h, v)| {
                        (
                            h,
                            if t.level_table.is_some() {
                                v
                            } else {
                                v * permeability
                            },
                        )
                    })
                    .collect(),
            });
            let volume = tank_volume(c, i, t, sounding.as_ref(), capacity, density)?;
            (capacity, i_t, i_l, sounding, volume)
        }
    };
    if let Some(pp) = particulars {
        // The shape's own extent, else the box sizes given (or the centre).
        let extent = geometry
            .as_ref()
            .map(|g| g.shape.extent())
            .unwrap_or_else(|| {
                let half = |v: Option<f64>| v.map_or(0.0, |v| v / 2.0);
                let h = Vector3::new(half(t.length), half(t.breadth), half(t.height));
                (-h, h)
            });
        check_tank_inside_hull(c, i, &t.name, (centre + extent.0, centre + extent.1), pp)?;
    }
    Ok(Tank {
        name: t.name.clone(),
        centre,
        capacity,
        volume,
        density,
        transverse_surface_inertia: i_t,
        longitudinal_surface_inertia: i_l,
        sounding,
        geometry,
    })
}

/// A tank's capacity (m³) and free-surface moments of inertia i_T, i_L
/// (m⁴): of a box from its sizes, else as given.
fn tank_capacity(c: &Check, i: usize, t: &TankSection) -> Result<(f64, f64, f64), InputError> {
    let f = |name: &str| format!("tank[{i}].{name}");
    Ok(match (t.length, t.breadth, t.height) {
        (Some(l), Some(b), Some(h)) => {
            let (l, b, h) = (
                c.positive(&f("length"), l)?,
                c.positive(&f("breadth"), b)?,
                c.positive(&f("height"), h)?,
            );
            let (it, il) = rectangular_surface_inertia(l, b);
            if t.capacity.is_some() || t.i_t.is_some() {
                return Err(c.fail(
                    &f("capacity"),
                    "give either length, breadth and height, or capacity with i_t",
                ));
            }
            (l * b * h, it, il)
        }
        (None, None, None) => {
            let cap = c.positive(
                &f("capacity"),
                t.capacity.ok_or_else(|| {
                    c.fail(
                        &f("capacity"),
                        "missing: give length, breadth and height, or capacity with i_t",
                    )
                })?,
            )?;
            let it = c.non_negative(
                &f("i_t"),
                t.i_t.ok_or_else(|| {
                    c.fail(
                        &f("i_t"),
                        "missing: the free-surface moment of inertia (m⁴)",
                    )
                })?,
            )?;
            let il = c.opt(&f("i_l"), t.i_l, Check::non_negative)?.unwrap_or(0.0);
            (cap, it, il)
        }
        _ => {
            return Err(c.fail(
                &f("length"),
                "a rectangular tank needs all of length, breadth and height",
            ));
        }
    })
}

/// A tank's level table: as given (levels increasing, volumes not
/// decreasing, from [0, 0] to the capacity), or a box's two rows.
fn tank_sounding(
    c: &Check,
    i: usize,
    t: &TankSection,
    capacity: f64,
) -> Result<Option<Sounding>, InputError> {
    let f = |name: &str| format!("tank[{i}].{name}");
    Ok(match (&t.level_table, (t.length, t.breadth, t.height)) {
        (Some(rows), _) => {
            let mut checked: Vec<(f64, f64)> = Vec::with_capacity(rows.len());
            for (k, [h, v]) in rows.iter().enumerate() {
                let row = f(&format!("level_table[{k}]"));
                let (h, v) = (c.non_negative(&row, *h)?, c.non_negative(&row, *v)?);
                if let Some(&(ph, pv)) = checked.last()
                    && (h <= ph || v < pv)
                {
                    return Err(c.fail(
                        &row,
                        "expected levels increasing and volumes not decreasing",
                    ));
                }
                checked.push((h, v));
            }
            match (checked.first(), checked.last()) {
                (Some(&(0.0, 0.0)), Some(&(_, top))) if checked.len() >= 2 => {
                    if (top - capacity).abs() > 1e-6 * capacity {
                        return Err(c.fail(
                            &f("level_table"),
                            format!("the last row holds {top} m³, not the capacity {capacity} m³"),
                        ));
                    }
                }
                _ => {
                    return Err(c.fail(
                        &f("level_table"),
                        "expected at least two rows, the first [0, 0] (the empty tank)",
                    ));
                }
            }
            Some(Sounding { rows: checked })
        }
        (None, (Some(l), Some(b), Some(h))) => Some(Sounding {
            rows: vec![(0.0, 0.0), (h, l * b * h)],
        }),
        (None, _) => None,
    })
}

/// A tank's filling (m³): by volume, percent or level (one of them), at
/// most its capacity.
fn tank_volume(
    c: &Check,
    i: usize,
    t: &TankSection,
    sounding: Option<&Sounding>,
    capacity: f64,
    density: f64,
) -> Result<f64, InputError> {
    let f = |name: &str| format!("tank[{i}].{name}");
    let given = [
        t.volume.is_some(),
        t.percent.is_some(),
        t.level.is_some(),
        t.ullage.is_some(),
        t.mass.is_some(),
    ];
    if given.iter().filter(|&&g| g).count() > 1 {
        return Err(c.fail(
            &f("level"),
            "give the filling as one of volume, percent, level, ullage and mass",
        ));
    }
    let top = sounding.and_then(|s| s.rows.last()).map(|r| r.0);
    let level = match (t.level, t.ullage) {
        (Some(l), _) => Some(c.non_negative(&f("level"), l)?),
        (_, Some(u)) => {
            let u = c.non_negative(&f("ullage"), u)?;
            let top = top.ok_or_else(|| {
                c.fail(
                    &f("ullage"),
                    "an ullage needs the tank's height: give its shape or a level_table",
                )
            })?;
            if u > top {
                return Err(c.fail(
                    &f("ullage"),
                    format!("ullage {u} m is more than the tank's height {top} m"),
                ));
            }
            Some(top - u)
        }
        _ => None,
    };
    let volume = match (t.volume, t.percent, t.mass) {
        _ if level.is_some() => {
            let level = level.unwrap_or(0.0);
            let s = sounding.ok_or_else(|| {
                c.fail(
                    &f("level"),
                    "a level needs a box tank (length, breadth, height) or a level_table",
                )
            })?;
            s.volume_at(level).ok_or_else(|| {
                c.fail(
                    &f("level"),
                    format!(
                        "level {level} m is above the tank's top ({} m)",
                        s.rows.last().map_or(0.0, |r| r.0)
                    ),
                )
            })?
        }
        (_, Some(p), _) => {
            let p = c.non_negative(&f("percent"), p)?;
            if p > 100.0 {
                return Err(c.fail(&f("percent"), format!("filling {p} % is above 100 %")));
            }
            p / 100.0 * capacity
        }
        (_, None, Some(m)) => c.non_negative(&f("mass"), m)? / density,
        (v, None, None) => c.opt(&f("volume"), v, Check::non_negative)?.unwrap_or(0.0),
    };
    if volume > capacity * (1.0 + 1e-12) {
        return Err(c.fail(
            &f("volume"),
            format!("current volume {volume} m³ is above the capacity {capacity} m³"),
        ));
    }
    Ok(volume)
}

/// The tank, from `lo` to `hi` (BODY axes), must lie within ±Lpp/2 and
/// ±B/2 and not below the keel (z = T).
fn check_tank_inside_hull(
    c: &Check,
    i: usize,
    name: &str,
    (lo, hi): (Vector3<f64>, Vector3<f64>),
    pp: Particulars,
) -> Result<(), InputError> {
    // A hair of tolerance for tanks drawn flush with the hull.
    let slack = 1e-9 * pp.length.max(pp.beam);
    let field = |name: &str| format!("tank[{i}].{name}");
    if lo.x < -pp.length / 2.0 - slack || hi.x > pp.length / 2.0 + slack {
        return Err(c.fail(
            &field("x"),
            format!(
                "tank '{name}' spans x = {} … {} m, outside the hull's length ±{} m (Lpp/2)",
                lo.x,
                hi.x,
                pp.length / 2.0
            ),
        ));
    }
    if lo.y < -pp.beam / 2.0 - slack || hi.y > pp.beam / 2.0 + slack {
        return Err(c.fail(
            &field("y"),
            format!(
                "tank '{name}' spans y = {} … {} m, outside the hull's beam ±{} m (B/2)",
                lo.y,
                hi.y,
                pp.beam / 2.0
            ),
        ));
    }
    if hi.z > pp.draft + slack {
        return Err(c.fail(
            &field("z"),
            format!(
                "tank '{name}' reaches z = {} m, below the keel at z = {} m (the draft)",
                hi.z, pp.draft
            ),
        ));
    }
    Ok(())
}

pub(super) fn check_ballast(c: &Check, b: &BallastSection, tanks: usize) -> Result<(), InputError> {
    for (j, p) in b.pump.iter().enumerate() {
        let f = |n: &str| format!("ballast.pump[{j}].{n}");
        c.non_negative(&f("max_flow"), p.max_flow)?;
        c.opt(
            &f("max_reverse_flow"),
            p.max_reverse_flow,
            Check::non_negative,
        )?;
        c.positive(&f("time_constant"), p.time_constant)?;
    }
    if let Some(l) = &b.flow_matrix {
        if l.len() != tanks {
            return Err(c.fail(
                "ballast.flow_matrix",
                format!("expected {tanks} rows (one a tank), found {}", l.len()),
            ));
        }
        for (i, row) in l.iter().enumerate() {
            if row.len() != b.pump.len() {
                return Err(c.fail(
                    &format!("ballast.flow_matrix[{i}]"),
                    format!(
                        "expected {} columns (one a pump), found {}",
                        b.pump.len(),
                        row.len()
                    ),
                ));
            }
            for v in row {
                c.finite(&format!("ballast.flow_matrix[{i}]"), *v)?;
            }
        }
    }
    Ok(())
}

/// Each tank's density judged as a liquid carried at sea's
/// (`physics::plausibility::density_verdict`): refused naming
/// `tank[i].density`, or an unusual one added to `warnings`.
pub(super) fn judge_tank_densities(
    c: &Check,
    tanks: &[crate::physics::vessel::Tank],
    warnings: &mut Vec<String>,
) -> Result<(), InputError> {
    for (i, t) in tanks.iter().enumerate() {
        let field = format!("tank[{i}].density");
        let verdict = crate::physics::plausibility::density_verdict(t.density, &field);
        c.judge(&field, verdict, warnings)?;
    }
    Ok(())
}
