//! Tanks from their geometry: a tank is a closed mesh (a box, a vertical or
//! horizontal cylinder, a prism of a section polygon, or a mesh file), and its
//! liquid is the part of it below a free surface that stays parallel to the
//! sea whatever the heel φ and trim θ: the mesh's hydrostatics below a plane
//! ([`crate::physics::mesh::hydrostatics`], exact for planar faces), the free
//! surface being the "waterplane". The liquid's centroid, and the free
//! surface's area and second moments (i_T, i_L about its own centroid, earth
//! axes) give the loading computer's sounding tables and the free-surface
//! moment ρ i_T.
//!
//! A box tank of breadth b filled to s and heeled φ: its liquid's centroid
//! moves by y = b² tan φ/(12 s) across and z = b² tan² φ/(24 s) up, while the
//! free surface meets neither the top nor the bottom:
//!
//! ```
//! use hydro::physics::loading::tanks::{TankShape, liquid_at, tank_mesh};
//! use nalgebra::Vector3;
//!
//! let shape = TankShape::Box { length: 10.0, breadth: 8.0, height: 6.0 };
//! let mesh = tank_mesh(&shape, &Vector3::zeros()).unwrap();
//! let (b, s, phi) = (8.0_f64, 3.0_f64, 10f64.to_radians());
//! let liquid = liquid_at(&mesh, 10.0 * b * s, phi, 0.0).unwrap();
//! // Upright the liquid's centroid is s/2 above the bottom (z = 3 − 1.5).
//! assert!((liquid.centroid.y - b * b * phi.tan() / (12.0 * s)).abs() < 1e-9);
//! assert!((liquid.centroid.z - (1.5 - b * b * phi.tan().powi(2) / (24.0 * s))).abs() < 1e-9);
//! ```

use crate::physics::PhysicsError;
use crate::physics::mesh::{Mesh, Position, Quadrature, hydrostatics};
use nalgebra::{Matrix3, Vector3};

/// Facets of a cylinder's round side: the circle's area is the polygon's
/// within (2π/N)²/6 = 2.0e-5 (N = 180).
pub const CYLINDER_FACETS: usize = 180;

/// A tank's shape, about its centre (BODY axes: x forward, y to starboard,
/// z down).
#[derive(Debug, Clone, PartialEq)]
pub enum TankShape {
    Box {
        length: f64,
        breadth: f64,
        height: f64,
    },
    /// Axis vertical.
    VerticalCylinder { diameter: f64, height: f64 },
    /// Axis along x.
    HorizontalCylinder { diameter: f64, length: f64 },
    /// A section polygon (y, z) about the centre, extruded along x.
    Prism {
        length: f64,
        section: Vec<(f64, f64)>,
    },
    /// A closed mesh of any shape (from an STL or GDF file), its vertices
    /// about the centroid of the volume it encloses ([`mesh_tank`]).
    Mesh { mesh: Mesh },
}

/// A tank's shape and the share of its volume the liquid can take.
#[derive(Debug, Clone, PartialEq)]
pub struct TankGeometry {
    pub shape: TankShape,
    /// μ in (0, 1].
    pub permeability: f64,
}

impl TankShape {
    /// The shape's extent about its centre: the lowest and highest x, y, z
    /// (BODY axes, m).
    pub fn extent(&self) -> (Vector3<f64>, Vector3<f64>) {
        let half = match self {
            TankShape::Box {
                length,
                breadth,
                height,
            } => Vector3::new(*length, *breadth, *height) / 2.0,
            TankShape::VerticalCylinder { diameter, height } => {
                Vector3::new(*diameter, *diameter, *height) / 2.0
            }
            TankShape::HorizontalCylinder { diameter, length } => {
                Vector3::new(*length, *diameter, *diameter) / 2.0
            }
            TankShape::Mesh { mesh } => return mesh.extent(),
            TankShape::Prism { length, section } => {
                let (lo, hi) = section.iter().fold(
                    (
                        Vector3::new(-length / 2.0, f64::INFINITY, f64::INFINITY),
                        Vector3::new(length / 2.0, f64::NEG_INFINITY, f64::NEG_INFINITY),
                    ),
                    |(lo, hi), &(y, z)| {
                        (
                            Vector3::new(lo.x, lo.y.min(y), lo.z.min(z)),
                            Vector3::new(hi.x, hi.y.max(y), hi.z.max(z)),
                        )
                    },
                );
                return (lo, hi);
            }
        };
        (-half, half)
    }
}

/// A closed prism: the polygon `section` (in the plane of the two axes `a`,
/// `b`, as (u, v) pairs) extruded by `length` along the third axis `c`,
/// about `centre`; the faces outward.
fn prism(
    section: &[(f64, f64)],
    length: f64,
    axes: (usize, usize, usize),
    centre: &Vector3<f64>,
) -> Mesh {
    let (a, b, c) = axes;
    // Counter-clockwise in (u, v) for the (a, b, c) right-handed order.
    let signed: f64 = section
        .iter()
        .zip(section.iter().cycle().skip(1))
        .map(|(p, q)| p.0 * q.1 - q.0 * p.1)
        .sum();
    let mut ring: Vec<(f64, f64)> = section.to_vec();
    if signed < 0.0 {
        ring.reverse();
    }
    let n = ring.len();
    let point = |(u, v): (f64, f64), w: f64| {
        let mut p = Vector3::zeros();
        p[a] = u;
        p[b] = v;
        p[c] = w;
        p + centre
    };
    let mut vertices: Vec<Vector3<f64>> = ring.iter().map(|&q| point(q, -length / 2.0)).collect();
    vertices.extend(ring.iter().map(|&q| point(q, length / 2.0)));
    let mut faces: Vec<Vec<usize>> = Vec::with_capacity(n + 2);
    // The end at −length/2 faces −c: its ring clockwise seen from −c.
    faces.push((0..n).rev().collect());
    faces.push((n..2 * n).collect());
    for i in 0..n {
        let j = (i + 1) % n;
        faces.push(vec![i, j, n + j, n + i]);
    }
    Mesh::new(vertices, faces)
}

/// A circle of diameter `d` as a polygon of [`CYLINDER_FACETS`] sides.
fn circle(d: f64) -> Vec<(f64, f64)> {
    (0..CYLINDER_FACETS)
        .map(|k| {
            let t = 2.0 * std::f64::consts::PI * k as f64 / CYLINDER_FACETS as f64;
            (0.5 * d * t.cos(), 0.5 * d * t.sin())
        })
        .collect()
}

/// The faces a tank mesh may have: every re-levelling of its liquid (each
/// step of a GZ curve's free trim) is a few passes over them.
pub const TANK_FACES: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 20_000,
    each: "a tank mesh's face, passed over at every re-levelling of its liquid",
};

/// A tank of a closed mesh given in BODY axes: the shape about the centroid
/// of the volume it encloses, and that centroid. Faces turned inward (a
/// negative volume) are turned out. A mesh that is open, whose faces
/// disagree across an edge, that encloses no volume or has more than
/// [`TANK_FACES`] faces is an error saying so.
pub fn mesh_tank(mesh: &Mesh) -> Result<(TankShape, Vector3<f64>), PhysicsError> {
    let bad = |expected: &str, got: String| PhysicsError::InvalidValue {
        what: "tank mesh".into(),
        expected: expected.into(),
        got,
    };
    if mesh.face_count() > TANK_FACES.most {
        return Err(bad(
            &format!(
                "at most {} faces ({}): coarsen it",
                TANK_FACES.most, TANK_FACES.each
            ),
            format!("{} faces", mesh.face_count()),
        ));
    }
    let report = mesh.check();
    if report.open_edges > 0 {
        let at = report.first_open_at.unwrap_or_default();
        return Err(bad(
            "a closed mesh: a tank holds its liquid",
            format!(
                "{} open edges, one near x = {:.3}, y = {:.3}, z = {:.3} m",
                report.open_edges, at.x, at.y, at.z
            ),
        ));
    }
    if report.inconsistent_edges > 0 {
        let at = report.first_inconsistent_at.unwrap_or_default();
        return Err(bad(
            "faces ordered the same way round",
            format!(
                "{} edges where they disagree, one near x = {:.3}, y = {:.3}, z = {:.3} m",
                report.inconsistent_edges, at.x, at.y, at.z
            ),
        ));
    }
    let (top, _) = top_and_bottom(mesh);
    let enclosed = |m: &Mesh| {
        liquid_with_sinkage(m, 1.0 - top, 0.0, 0.0)
            .ok()
            .filter(|l| l.volume > 1e-12 * mesh.size().powi(3))
    };
    let turned = || {
        Mesh::new(
            mesh.vertices.clone(),
            mesh.faces()
                .map(|f| f.iter().rev().map(|&i| i as usize).collect())
                .collect(),
        )
    };
    let (outward, whole) = match enclosed(mesh) {
        Some(whole) => (mesh.clone(), Some(whole)),
        None => {
            let turned = turned();
            let whole = enclosed(&turned);
            (turned, whole)
        }
    };
    let Some(whole) = whole else {
        return Err(bad(
            "a mesh enclosing a volume",
            "none, its faces turned either way".into(),
        ));
    };
    let centroid = whole.centroid;
    Ok((
        TankShape::Mesh {
            mesh: translated(&outward, &-centroid),
        },
        centroid,
    ))
}

/// The mesh moved by `offset`.
fn translated(mesh: &Mesh, offset: &Vector3<f64>) -> Mesh {
    Mesh::new(
        mesh.vertices.iter().map(|v| v + offset).collect(),
        mesh.faces()
            .map(|f| f.iter().map(|&i| i as usize).collect())
            .collect(),
    )
}

/// The tank's closed mesh in BODY axes, its centre at `centre` from CO; a
/// size that is not positive and finite, or a section of fewer than three
/// corners or no area, is an error naming it.
pub fn tank_mesh(shape: &TankShape, centre: &Vector3<f64>) -> Result<Mesh, PhysicsError> {
    let positive = |what: &str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(PhysicsError::InvalidValue {
                what: what.into(),
                expected: "a positive size (m)".into(),
                got: format!("{v}"),
            })
        }
    };
    Ok(match shape {
        TankShape::Box {
            length,
            breadth,
            height,
        } => {
            let half = Vector3::new(
                positive("length", *length)?,
                positive("breadth", *breadth)?,
                positive("height", *height)?,
            ) / 2.0;
            Mesh::cuboid(centre - half, centre + half)
        }
        TankShape::VerticalCylinder { diameter, height } => prism(
            &circle(positive("diameter", *diameter)?),
            positive("height", *height)?,
            (0, 1, 2),
            centre,
        ),
        TankShape::HorizontalCylinder { diameter, length } => prism(
            &circle(positive("diameter", *diameter)?),
            positive("length", *length)?,
            (1, 2, 0),
            centre,
        ),
        TankShape::Prism { length, section } => {
            let area: f64 = section
                .iter()
                .zip(section.iter().cycle().skip(1))
                .map(|(p, q)| p.0 * q.1 - q.0 * p.1)
                .sum::<f64>()
                / 2.0;
            if section.len() < 3
                || !section.iter().all(|p| p.0.is_finite() && p.1.is_finite())
                || area.abs() < 1e-12
            {
                return Err(PhysicsError::InvalidValue {
                    what: "section".into(),
                    expected: "a polygon of three or more (y, z) corners enclosing an area".into(),
                    got: format!("{} corners, area {area} m²", section.len()),
                });
            }
            prism(section, positive("length", *length)?, (1, 2, 0), centre)
        }
        TankShape::Mesh { mesh } => translated(mesh, centre),
    })
}

/// The liquid of a tank at one attitude.
#[derive(Debug, Clone, PartialEq)]
pub struct Liquid {
    /// m³.
    pub volume: f64,
    /// The liquid's centroid (BODY axes from CO, m).
    pub centroid: Vector3<f64>,
    /// The free surface's area (m²) and second moments about its own
    /// centroid (m⁴): about the earth axis along the ship (i_T, for heel)
    /// and across it (i_L, for trim).
    pub surface_area: f64,
    pub i_t: f64,
    pub i_l: f64,
}

/// R(φ, θ): BODY to earth axes for a heel φ and trim θ (z down).
fn rotation(phi: f64, theta: f64) -> Matrix3<f64> {
    crate::physics::frames::rotation_from_euler(phi, theta, 0.0)
}

/// The liquid below the free surface through the point `through` (BODY
/// axes) at heel φ and trim θ (rad).
pub fn liquid_through(
    mesh: &Mesh,
    through: &Vector3<f64>,
    phi: f64,
    theta: f64,
) -> Result<Liquid, PhysicsError> {
    let r = rotation(phi, theta);
    // The free surface is earth z = 0 when the mesh sinks by z.
    let z = -(r * through).z;
    liquid_with_sinkage(mesh, z, phi, theta)
}

/// The liquid below earth z = 0 with the mesh at `z`, φ, θ.
fn liquid_with_sinkage(mesh: &Mesh, z: f64, phi: f64, theta: f64) -> Result<Liquid, PhysicsError> {
    let r = rotation(phi, theta);
    let depth = |v: &Vector3<f64>| (r * v).z;
    let deepest = mesh
        .vertices
        .iter()
        .map(depth)
        .fold(f64::NEG_INFINITY, f64::max);
    if deepest + z <= 0.0 {
        // The free surface at or below the tank's lowest point: empty, the
        // first drop's place the mean of the lowest vertices (a flat
        // bottom's middle upright).
        let tie = 1e-9 * mesh.size();
        let lowest: Vec<&Vector3<f64>> = mesh
            .vertices
            .iter()
            .filter(|v| depth(v) >= deepest - tie)
            .collect();
        let centroid = lowest.iter().fold(Vector3::zeros(), |a, v| a + **v) / lowest.len() as f64;
        return Ok(Liquid {
            volume: 0.0,
            centroid,
            surface_area: 0.0,
            i_t: 0.0,
            i_l: 0.0,
        });
    }
    let h = hydrostatics(mesh, &Position { z, phi, theta }, Quadrature::Exact)?;
    let centroid = if h.volume > 0.0 {
        r.transpose() * (h.centre_of_buoyancy - Vector3::new(0.0, 0.0, z))
    } else {
        Vector3::zeros()
    };
    Ok(Liquid {
        volume: h.volume.max(0.0),
        centroid,
        surface_area: h.waterplane.area,
        i_t: h.waterplane.transverse_inertia,
        i_l: h.waterplane.longitudinal_inertia,
    })
}

/// The tank's top and bottom (BODY z, m; z down: top < bottom).
pub fn top_and_bottom(mesh: &Mesh) -> (f64, f64) {
    mesh.vertices
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v.z), hi.max(v.z))
        })
}

/// The volume the mesh encloses (m³).
pub fn enclosed_volume(mesh: &Mesh) -> Result<f64, PhysicsError> {
    let (top, _) = top_and_bottom(mesh);
    Ok(liquid_with_sinkage(mesh, 1.0 - top, 0.0, 0.0)?.volume)
}

/// One row of a sounding table: the liquid whose free surface passes
/// `sounding` m above the tank's bottom at its reference point (the tank's
/// centre in x and y), measured along the ship's vertical, at one attitude.
#[derive(Debug, Clone, PartialEq)]
pub struct SoundingRow {
    /// m above the bottom, and below the top (the ullage).
    pub sounding: f64,
    pub ullage: f64,
    /// The liquid, its volume times the permeability.
    pub liquid: Liquid,
}

/// Soundings a table may be asked for: each one pass over the tank's faces.
pub const SOUNDINGS: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 100_000,
    each: "a sounding",
};

/// The sounding table of a tank at heel φ and trim θ (rad): at each of
/// `soundings` (m above the bottom at `reference`, BODY x and y) the liquid
/// below the free surface through that point ([`liquid_through`]), its
/// volume times `permeability`.
pub fn sounding_table(
    mesh: &Mesh,
    permeability: f64,
    reference: (f64, f64),
    soundings: &[f64],
    (phi, theta): (f64, f64),
) -> Result<Vec<SoundingRow>, PhysicsError> {
    let (top, bottom) = top_and_bottom(mesh);
    soundings
        .iter()
        .map(|&s| {
            let through = Vector3::new(reference.0, reference.1, bottom - s);
            let mut liquid = liquid_through(mesh, &through, phi, theta)?;
            liquid.volume *= permeability;
            Ok(SoundingRow {
                sounding: s,
                ullage: (bottom - top) - s,
                liquid,
            })
        })
        .collect()
}

/// What `hydro tanks` asks: tables of tanks (their geometry and centre,
/// BODY axes from CO) at heel φ and trim θ (rad), every `step` m of
/// sounding (else twenty steps a tank).
#[derive(Debug, Clone, PartialEq)]
pub struct TanksRequest<'a> {
    pub tanks: &'a [(&'a TankGeometry, Vector3<f64>)],
    pub heel: f64,
    pub trim: f64,
    pub step: Option<f64>,
}

/// Faces × soundings of all the tables a request may take: each a face of
/// a tank cut at a sounding.
pub const TANK_TABLES_WORK: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 20_000_000,
    each: "a tank's face at a sounding",
};

/// Each tank's sounding table from its bottom to its top, in the request's
/// order. The soundings are counted before any is made: at most
/// [`SOUNDINGS`] a tank, and [`TANK_TABLES_WORK`] faces × soundings in
/// all, else an error naming the step.
pub fn tank_tables(request: &TanksRequest) -> Result<Vec<Vec<SoundingRow>>, PhysicsError> {
    let mut planned = Vec::with_capacity(request.tanks.len());
    let mut work = 0.0;
    for (g, centre) in request.tanks {
        let mesh = tank_mesh(&g.shape, centre)?;
        let (top, bottom) = top_and_bottom(&mesh);
        let height = bottom - top;
        let step = request.step.unwrap_or(height / 20.0);
        // Counted in floating point: a step of 1e-20 m would overflow a count.
        let steps = (height / step * (1.0 + 1e-12)).floor();
        if !(steps.is_finite() && steps + 1.0 <= SOUNDINGS.most as f64) {
            return Err(PhysicsError::InvalidValue {
                what: "sounding step".into(),
                expected: format!(
                    "at most {} soundings a tank (each {})",
                    SOUNDINGS.most, SOUNDINGS.each
                ),
                got: format!("{:.3e} for a tank {height} m high", steps + 1.0),
            });
        }
        work += (steps + 2.0) * mesh.face_count() as f64;
        planned.push((mesh, steps as usize, step, height, g, centre));
    }
    if work > TANK_TABLES_WORK.most as f64 {
        return Err(PhysicsError::InvalidValue {
            what: "sounding step".into(),
            expected: format!(
                "at most {} faces × soundings over all {} tanks (each {})",
                TANK_TABLES_WORK.most,
                request.tanks.len(),
                TANK_TABLES_WORK.each
            ),
            got: format!("{work:.3e}"),
        });
    }
    planned
        .into_iter()
        .map(|(mesh, n, step, height, g, centre)| {
            let mut soundings: Vec<f64> = (0..=n).map(|i| i as f64 * step).collect();
            if height - soundings[n] > 1e-9 * height {
                soundings.push(height);
            }
            sounding_table(
                &mesh,
                g.permeability,
                (centre.x, centre.y),
                &soundings,
                (request.heel, request.trim),
            )
        })
        .collect()
}

/// Steps of the free surface's height: Newton's steps kept inside the
/// bracket, else halvings of it, so 200 reach the last bit of any tank.
const LEVEL_ITERATIONS: usize = 200;

/// The liquid of `volume` m³ in the tank at heel φ and trim θ (rad): the free
/// surface's height z solved from V(z) = volume by Newton's method with
/// dV/dz = A, the free surface's area, each step kept inside the bracket of
/// heights known to hold too little and too much (else the bracket is
/// halved), to 1e-14 of the tank's volume or 200 steps. A volume above the
/// tank's, or not a finite positive number, is an error.
pub fn liquid_at(mesh: &Mesh, volume: f64, phi: f64, theta: f64) -> Result<Liquid, PhysicsError> {
    Ok(liquid_level(mesh, volume, phi, theta)?.1)
}

/// [`liquid_at`] with the level it finds: the sinkage z (m) at which the
/// tank's mesh, at heel φ and trim θ, has `volume` below earth z = 0, so
/// that the liquid is the mesh's part below the water at
/// `Position { z, phi, theta }`.
pub fn liquid_level(
    mesh: &Mesh,
    volume: f64,
    phi: f64,
    theta: f64,
) -> Result<(f64, Liquid), PhysicsError> {
    let r = rotation(phi, theta);
    let depths: Vec<f64> = mesh.vertices.iter().map(|v| (r * v).z).collect();
    let (top, bottom) = depths
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &d| {
            (lo.min(d), hi.max(d))
        });
    // Sinkage −bottom: nothing below the plane; −top: all of it.
    let (mut empty, mut full) = (-bottom, -top);
    let whole = liquid_with_sinkage(mesh, full, phi, theta)?;
    if !(volume.is_finite() && volume >= 0.0 && volume <= whole.volume * (1.0 + 1e-12)) {
        return Err(PhysicsError::InvalidValue {
            what: "liquid volume".into(),
            expected: format!("from 0 to the tank's {:.6} m³", whole.volume),
            got: format!("{volume} m³"),
        });
    }
    if volume >= whole.volume {
        return Ok((full, whole));
    }
    if volume == 0.0 {
        return Ok((empty, liquid_with_sinkage(mesh, empty, phi, theta)?));
    }
    let tolerance = 1e-14 * whole.volume;
    let mut z = empty + (full - empty) * volume / whole.volume;
    let mut liquid = liquid_with_sinkage(mesh, z, phi, theta)?;
    for _ in 0..LEVEL_ITERATIONS {
        let error = liquid.volume - volume;
        if error.abs() <= tolerance {
            break;
        }
        if error < 0.0 {
            empty = z;
        } else {
            full = z;
        }
        let newton = z - error / liquid.surface_area;
        let next = if newton > empty && newton < full {
            newton
        } else {
            0.5 * (empty + full)
        };
        if next == z || !next.is_finite() {
            break;
        }
        z = next;
        liquid = liquid_with_sinkage(mesh, z, phi, theta)?;
    }
    Ok((z, liquid))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_are_closed_and_hold_their_volumes() {
        let c = Vector3::new(5.0, -2.0, 3.0);
        for (shape, volume) in [
            (
                TankShape::Box {
                    length: 4.0,
                    breadth: 3.0,
                    height: 2.0,
                },
                24.0,
            ),
            (
                TankShape::Prism {
                    length: 2.0,
                    section: vec![(0.0, 0.0), (0.0, 2.0), (3.0, 2.0)],
                },
                6.0,
            ),
        ] {
            let mesh = tank_mesh(&shape, &c).unwrap();
            assert!(mesh.is_closed());
            let full = liquid_at(&mesh, volume, 0.0, 0.0).unwrap();
            assert!((full.volume - volume).abs() < 1e-9, "{shape:?}");
        }
        // A polygon of N sides holds (N/2) R² sin(2π/N) a unit length.
        let n = CYLINDER_FACETS as f64;
        let mesh = tank_mesh(
            &TankShape::HorizontalCylinder {
                diameter: 2.0,
                length: 1.0,
            },
            &c,
        )
        .unwrap();
        let polygon = n / 2.0 * (2.0 * std::f64::consts::PI / n).sin();
        let l = liquid_at(&mesh, polygon * 0.999_999, 0.3, 0.1).unwrap();
        assert!((l.volume / polygon - 0.999_999).abs() < 1e-12);
        assert!(liquid_at(&mesh, polygon * 1.01, 0.0, 0.0).is_err());
        assert!(
            tank_mesh(
                &TankShape::Prism {
                    length: 1.0,
                    section: vec![(0.0, 0.0), (1.0, 1.0)],
                },
                &c,
            )
            .is_err()
        );
    }
}
