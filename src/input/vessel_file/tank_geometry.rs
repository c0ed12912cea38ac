//! A `[[tank]]`'s shape as the file gives it, checked: a box (its three
//! sizes, the default), a vertical or horizontal cylinder, or a prism of a
//! section polygon, with the permeability of its volume.

use super::field_check::Check;
use super::schema::{TankSection, TankShapeName};
use crate::input::InputError;
use crate::physics::loading::tanks::{TankGeometry, TankShape};

/// A shape, and the centre a mesh gives itself (`None`: as the file gives it).
type PlacedShape = (TankShape, Option<nalgebra::Vector3<f64>>);

/// A `[[tank]]` (or a `[[compartment]]`, read as one) and where its fields
/// are named: `table[i].name`.
struct Fields<'a> {
    c: &'a Check<'a>,
    table: &'a str,
    i: usize,
    t: &'a TankSection,
}

impl Fields<'_> {
    fn f(&self, name: &str) -> String {
        format!("{}[{}].{name}", self.table, self.i)
    }

    /// A size the shape needs, positive.
    fn need(&self, v: Option<f64>, name: &str, shape: &str) -> Result<f64, InputError> {
        let v = v.ok_or_else(|| {
            self.c.fail(
                &self.f(name),
                format!("missing: a {shape} tank needs its {name} (m)"),
            )
        })?;
        self.c.positive(&self.f(name), v)
    }

    /// A field the shape does not take, refused when present.
    fn refuse(&self, name: &str, present: bool, shape: &str) -> Result<(), InputError> {
        if present {
            Err(self
                .c
                .fail(&self.f(name), format!("a {shape} tank takes no {name}")))
        } else {
            Ok(())
        }
    }

    /// The centre as given: x, y and z.
    fn given_centre(&self) -> Result<nalgebra::Vector3<f64>, InputError> {
        let axis = |name: &str, v: Option<f64>| -> Result<f64, InputError> {
            let v = v.ok_or_else(|| {
                self.c.fail(
                    &self.f(name),
                    format!("missing: the tank's centre {name} (m from CO; BODY axes)"),
                )
            })?;
            self.c.finite(&self.f(name), v)
        };
        Ok(nalgebra::Vector3::new(
            axis("x", self.t.x)?,
            axis("y", self.t.y)?,
            axis("z", self.t.z)?,
        ))
    }

    /// A mesh tank's shape and centre: no sizes, no centre given.
    fn mesh(&self) -> Result<(TankShape, nalgebra::Vector3<f64>), InputError> {
        let t = self.t;
        for (name, present) in [
            ("length", t.length.is_some()),
            ("breadth", t.breadth.is_some()),
            ("height", t.height.is_some()),
            ("diameter", t.diameter.is_some()),
            ("section", t.section.is_some()),
        ] {
            self.refuse(name, present, "mesh")?;
        }
        for (name, present) in [("x", t.x), ("y", t.y), ("z", t.z)] {
            if present.is_some() {
                return Err(self.c.fail(
                    &self.f(name),
                    "a mesh tank is placed by its file's own coordinates (the hull mesh's axes): leave out x, y and z",
                ));
            }
        }
        mesh_shape(self.c, &self.f("mesh"), t)
    }

    /// A prism's section, every corner finite.
    fn prism(&self) -> Result<TankShape, InputError> {
        let t = self.t;
        self.refuse("breadth", t.breadth.is_some(), "prism")?;
        self.refuse("height", t.height.is_some(), "prism")?;
        let section = t.section.as_ref().ok_or_else(|| {
            self.c.fail(
                &self.f("section"),
                "missing: a prism tank needs its section [[y, z], …] (m)",
            )
        })?;
        for (k, p) in section.iter().enumerate() {
            self.c.finite(&self.f(&format!("section[{k}]")), p[0])?;
            self.c.finite(&self.f(&format!("section[{k}]")), p[1])?;
        }
        Ok(TankShape::Prism {
            length: self.need(t.length, "length", "prism")?,
            section: section.iter().map(|p| (p[0], p[1])).collect(),
        })
    }

    /// The shape by `shape` (a box by default when its three sizes are
    /// given), and the centre a mesh gives itself; `None` for a tank given
    /// by capacity alone.
    fn shape(&self) -> Result<Option<PlacedShape>, InputError> {
        let t = self.t;
        let boxed = t.length.is_some() && t.breadth.is_some() && t.height.is_some();
        if t.shape != Some(TankShapeName::Mesh) {
            self.refuse("mesh", t.mesh.is_some(), "box, cylinder or prism")?;
        }
        Ok(Some(match (t.shape, boxed) {
            (None, false) => {
                self.refuse("diameter", t.diameter.is_some(), "capacity-only")?;
                self.refuse("section", t.section.is_some(), "capacity-only")?;
                self.refuse("permeability", t.permeability.is_some(), "capacity-only")?;
                return Ok(None);
            }
            (Some(TankShapeName::Mesh), _) => {
                let (shape, centre) = self.mesh()?;
                (shape, Some(centre))
            }
            (None, true) | (Some(TankShapeName::Box), _) => (
                TankShape::Box {
                    length: self.need(t.length, "length", "box")?,
                    breadth: self.need(t.breadth, "breadth", "box")?,
                    height: self.need(t.height, "height", "box")?,
                },
                None,
            ),
            (Some(TankShapeName::VerticalCylinder), _) => {
                self.refuse("length", t.length.is_some(), "vertical-cylinder")?;
                self.refuse("breadth", t.breadth.is_some(), "vertical-cylinder")?;
                (
                    TankShape::VerticalCylinder {
                        diameter: self.need(t.diameter, "diameter", "vertical-cylinder")?,
                        height: self.need(t.height, "height", "vertical-cylinder")?,
                    },
                    None,
                )
            }
            (Some(TankShapeName::HorizontalCylinder), _) => {
                self.refuse("breadth", t.breadth.is_some(), "horizontal-cylinder")?;
                self.refuse("height", t.height.is_some(), "horizontal-cylinder")?;
                (
                    TankShape::HorizontalCylinder {
                        diameter: self.need(t.diameter, "diameter", "horizontal-cylinder")?,
                        length: self.need(t.length, "length", "horizontal-cylinder")?,
                    },
                    None,
                )
            }
            (Some(TankShapeName::Prism), _) => (self.prism()?, None),
        }))
    }
}

/// The tank's shape and its centre (BODY axes from CO), or `None` for a
/// tank given by capacity and i_t alone (its centre as given).
pub(super) fn tank_geometry(
    c: &Check,
    (table, i): (&str, usize),
    t: &TankSection,
) -> Result<(Option<TankGeometry>, nalgebra::Vector3<f64>), InputError> {
    let fields = Fields { c, table, i, t };
    let f = |name: &str| fields.f(name);
    let Some((shape, centre)) = fields.shape()? else {
        return Ok((None, fields.given_centre()?));
    };
    let permeability = c
        .opt(&f("permeability"), t.permeability, Check::positive)?
        .unwrap_or(1.0);
    if permeability > 1.0 {
        return Err(c.fail(
            &f("permeability"),
            format!("{permeability}: expected a share of the volume from 0 to 1"),
        ));
    }
    if t.capacity.is_some() || t.i_t.is_some() || t.i_l.is_some() {
        return Err(c.fail(
            &f("capacity"),
            "a tank given by its shape has its capacity and free-surface inertia from it: leave out capacity, i_t and i_l",
        ));
    }
    let centre = match centre {
        Some(at) => at,
        None => fields.given_centre()?,
    };
    Ok((
        Some(TankGeometry {
            shape,
            permeability,
        }),
        centre,
    ))
}

/// A mesh tank's shape about its centroid, and that centroid, from its file
/// (relative to the vessel file); the file's faults name `field`.
fn mesh_shape(
    c: &Check,
    field: &str,
    t: &TankSection,
) -> Result<(TankShape, nalgebra::Vector3<f64>), InputError> {
    let field = field.to_string();
    let name = t.mesh.as_ref().ok_or_else(|| {
        c.fail(
            &field,
            "missing: a mesh tank needs its file (mesh = \"tank.stl\", .stl or .gdf)",
        )
    })?;
    let path = crate::input::folder_of(c.path).join(name);
    if !path.exists() {
        return Err(c.fail(
            &field,
            format!("mesh file {} does not exist", path.display()),
        ));
    }
    let mesh = crate::input::mesh_file::read_mesh(&path)?;
    crate::physics::loading::tanks::mesh_tank(&mesh)
        .map_err(|e| c.fail(&field, format!("{}: {e}", path.display())))
}

/// A shaped tank's mesh, capacity (μ times its volume, m³), height (m) and
/// upright sounding table (201 levels).
pub(super) struct ShapedTank {
    mesh: crate::physics::mesh::Mesh,
    permeability: f64,
    reference: (f64, f64),
    pub(super) capacity: f64,
    pub(super) height: f64,
    pub(super) sounding: crate::physics::vessel::Sounding,
}

impl ShapedTank {
    /// The tank of tank[i]'s geometry `g` about `centre`.
    pub(super) fn new(
        c: &Check,
        i: usize,
        g: &TankGeometry,
        centre: &nalgebra::Vector3<f64>,
    ) -> Result<ShapedTank, InputError> {
        use crate::physics::loading::tanks::{enclosed_volume, tank_mesh, top_and_bottom};
        let bad =
            |e: crate::physics::PhysicsError| c.fail(&format!("tank[{i}].shape"), e.to_string());
        let mesh = tank_mesh(&g.shape, centre).map_err(bad)?;
        let capacity = enclosed_volume(&mesh).map_err(bad)? * g.permeability;
        let (top, bottom) = top_and_bottom(&mesh);
        let mut tank = ShapedTank {
            mesh,
            permeability: g.permeability,
            reference: (centre.x, centre.y),
            capacity,
            height: bottom - top,
            sounding: crate::physics::vessel::Sounding { rows: Vec::new() },
        };
        let levels: Vec<f64> = (0..=200).map(|k| tank.height * k as f64 / 200.0).collect();
        tank.sounding.rows = levels
            .iter()
            .map(|&h| tank.volume_at_level(c, i, h).map(|v| (h, v)))
            .collect::<Result<_, _>>()?;
        Ok(tank)
    }

    /// The permeable volume below a level (m above the bottom, upright).
    pub(super) fn volume_at_level(
        &self,
        c: &Check,
        i: usize,
        level: f64,
    ) -> Result<f64, InputError> {
        let bad =
            |e: crate::physics::PhysicsError| c.fail(&format!("tank[{i}].level"), e.to_string());
        let rows = crate::physics::loading::tanks::sounding_table(
            &self.mesh,
            self.permeability,
            self.reference,
            &[level],
            (0.0, 0.0),
        )
        .map_err(bad)?;
        Ok(rows[0].liquid.volume.min(self.capacity))
    }

    /// The free surface's i_T and i_L upright at `volume` (0 when full or
    /// empty).
    pub(super) fn surface_inertias(
        &self,
        c: &Check,
        i: usize,
        volume: f64,
    ) -> Result<(f64, f64), InputError> {
        if !(volume > 0.0 && volume < self.capacity) {
            return Ok((0.0, 0.0));
        }
        let bad =
            |e: crate::physics::PhysicsError| c.fail(&format!("tank[{i}].volume"), e.to_string());
        let upright = crate::physics::loading::tanks::liquid_at(
            &self.mesh,
            volume / self.permeability,
            0.0,
            0.0,
        )
        .map_err(bad)?;
        Ok((upright.i_t, upright.i_l))
    }
}

/// The space of a shape in the closed hull ([`within_hull`]): the shape's
/// own geometry and centre when it lies wholly inside; else its part inside
/// (a mesh about its centroid), with a note saying how much lay outside; a
/// shape wholly outside the hull is refused, and a mesh shape that is not
/// convex with vertices outside is a warning (it is not cut). `label`
/// names the space in messages (`tank 'ballast'`), `field` its field.
pub(super) fn cut_to_hull(
    c: &Check,
    (label, field): (&str, &str),
    (geometry, centre): (TankGeometry, nalgebra::Vector3<f64>),
    hull: &crate::physics::mesh::Mesh,
    (notes, warnings): (&mut Vec<String>, &mut Vec<String>),
) -> Result<(TankGeometry, nalgebra::Vector3<f64>), InputError> {
    use crate::physics::loading::spaces::{InsideHull, within_hull};
    match within_hull(&geometry.shape, &centre, hull).map_err(|e| c.fail(field, e.to_string()))? {
        InsideHull::Whole => Ok((geometry, centre)),
        InsideHull::Part {
            shape,
            centre,
            volume,
            outside_share,
        } => {
            notes.push(format!(
                "{label}: {:.2} % of its shape lies outside the hull: its space is the shape within the hull, {volume:.3} m³ (centroid x {:.3}, y {:.3}, z {:.3} m)",
                100.0 * outside_share,
                centre.x,
                centre.y,
                centre.z
            ));
            Ok((
                TankGeometry {
                    shape: *shape,
                    permeability: geometry.permeability,
                },
                centre,
            ))
        }
        InsideHull::Outside => Err(c.fail(
            field,
            format!("{label} lies wholly outside the hull mesh: expected a space inside it"),
        )),
        InsideHull::NotCut { vertices_outside } => {
            warnings.push(format!(
                "{label}: {vertices_outside} vertices of its mesh lie outside the hull; a mesh that is not convex is not cut to the hull: check that it is the space inside"
            ));
            Ok((geometry, centre))
        }
    }
}
