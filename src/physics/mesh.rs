//! Hydrostatics from a hull surface mesh: clipping at the waterplane, volume and
//! centre of buoyancy by the divergence theorem, waterplane moments as surface
//! integrals, restoring matrices, and the floating equilibrium.
//!
//! The mesh is in BODY axes (x forward, y starboard, z down) with outward
//! normals. A floating position is the heave z (down), heel φ and trim θ of the
//! body frame; earth-fixed points are p_e = R(φ, θ) p + [0, 0, z] with
//! R = R_y(θ) R_x(φ) (Fossen's zyx convention at ψ = 0), water where z_e > 0.

use super::PhysicsError;
use super::waterplane::Waterplane;
use nalgebra::{Matrix3, Matrix6, Vector3};
use std::collections::HashMap;

/// A surface mesh: vertices and planar-or-nearly-planar faces of 3 or 4 vertices
/// (outward normal by the right-hand rule on the vertex order).
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    pub vertices: Vec<Vector3<f64>>,
    pub faces: Vec<Vec<usize>>,
    /// Vertices of the open edges along the mesh's highest level (see
    /// [`Mesh::open_top_vertices`]), found once when the mesh is made.
    open_top: Vec<usize>,
}

/// What a mesh check found.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MeshReport {
    /// Edges used by one face only (an open boundary, e.g. an open top).
    pub open_edges: usize,
    /// Edges whose two faces run them the same way (normals flip across them).
    pub inconsistent_edges: usize,
    /// The midpoint of one such edge, to say where.
    pub first_inconsistent_at: Option<Vector3<f64>>,
    /// Open edges that do not lie along the mesh's top (gaps, T-junctions).
    pub open_edges_below_top: usize,
    /// The midpoint of one such edge.
    pub first_open_below_top_at: Option<Vector3<f64>>,
    /// Faces with (nearly) zero area, by index.
    pub degenerate_faces: Vec<usize>,
    /// The lowest z (highest point, BODY axes) of any open edge, if there are any.
    pub open_edge_top: Option<f64>,
    /// The deepest z of any open edge.
    pub open_edge_bottom: Option<f64>,
}

fn face_area_vector(points: &[Vector3<f64>]) -> Vector3<f64> {
    // Newell's formula: exact for planar polygons, the mean plane otherwise.
    let mut a = Vector3::zeros();
    for i in 0..points.len() {
        a += points[i].cross(&points[(i + 1) % points.len()]);
    }
    a * 0.5
}

impl Mesh {
    /// A mesh from vertices and faces (indices into `vertices`).
    pub fn new(vertices: Vec<Vector3<f64>>, faces: Vec<Vec<usize>>) -> Mesh {
        let mut mesh = Mesh {
            vertices,
            faces,
            open_top: Vec::new(),
        };
        mesh.open_top = mesh.find_open_top_vertices();
        mesh
    }

    /// The mesh's highest level (smallest BODY z) and the tolerance for lying on it.
    fn top_level(&self) -> (f64, f64) {
        let top = self
            .vertices
            .iter()
            .map(|v| v.z)
            .fold(f64::INFINITY, f64::min);
        (top, 1e-6 * self.size())
    }

    /// A characteristic size: the largest extent of the vertices.
    pub fn size(&self) -> f64 {
        let (mut lo, mut hi) = (
            Vector3::repeat(f64::INFINITY),
            Vector3::repeat(f64::NEG_INFINITY),
        );
        for v in &self.vertices {
            lo = lo.inf(v);
            hi = hi.sup(v);
        }
        (hi - lo).max().max(0.0)
    }

    /// Open edges, inconsistent normals and degenerate faces.
    pub fn check(&self) -> MeshReport {
        let mut edges: HashMap<(usize, usize), (usize, usize)> = HashMap::new(); // (a<b) -> (forward, backward)
        let mut report = MeshReport::default();
        let tiny = 1e-12 * self.size().powi(2);
        for (k, f) in self.faces.iter().enumerate() {
            let pts: Vec<Vector3<f64>> = f.iter().map(|&i| self.vertices[i]).collect();
            if face_area_vector(&pts).norm() <= tiny {
                report.degenerate_faces.push(k);
            }
            for i in 0..f.len() {
                let (a, b) = (f[i], f[(i + 1) % f.len()]);
                if a == b {
                    continue;
                }
                let e = edges.entry((a.min(b), a.max(b))).or_insert((0, 0));
                if a < b { e.0 += 1 } else { e.1 += 1 }
            }
        }
        let (top, tolerance) = self.top_level();
        let mut sorted: Vec<_> = edges.iter().collect();
        sorted.sort_unstable_by_key(|(k, _)| **k);
        for (&(a, b), &(forward, backward)) in sorted {
            if forward + backward == 1 {
                if self.vertices[a].z > top + tolerance || self.vertices[b].z > top + tolerance {
                    report.open_edges_below_top += 1;
                    if report.first_open_below_top_at.is_none() {
                        report.first_open_below_top_at =
                            Some((self.vertices[a] + self.vertices[b]) / 2.0);
                    }
                }
                report.open_edges += 1;
                for z in [self.vertices[a].z, self.vertices[b].z] {
                    report.open_edge_top = Some(report.open_edge_top.map_or(z, |t: f64| t.min(z)));
                    report.open_edge_bottom =
                        Some(report.open_edge_bottom.map_or(z, |t: f64| t.max(z)));
                }
            } else if forward > 1 || backward > 1 {
                report.inconsistent_edges += 1;
                if report.first_inconsistent_at.is_none() {
                    report.first_inconsistent_at =
                        Some((self.vertices[a] + self.vertices[b]) / 2.0);
                }
            }
        }
        report
    }

    /// The vertices of the open edges that run along the mesh's highest level: an
    /// open top such as WAMIT's wetted-hull meshes have. Other open edges are gaps
    /// or T-junctions between panels of different sizes, which the check reports.
    pub fn open_top_vertices(&self) -> &[usize] {
        &self.open_top
    }

    fn find_open_top_vertices(&self) -> Vec<usize> {
        let (top, tolerance) = self.top_level();
        self.open_edge_vertices()
            .into_iter()
            .filter(|&i| self.vertices[i].z <= top + tolerance)
            .collect()
    }

    /// The vertices of open edges.
    fn open_edge_vertices(&self) -> Vec<usize> {
        let mut count: HashMap<(usize, usize), usize> = HashMap::new();
        for f in &self.faces {
            for i in 0..f.len() {
                let (a, b) = (f[i], f[(i + 1) % f.len()]);
                if a != b {
                    *count.entry((a.min(b), a.max(b))).or_insert(0) += 1;
                }
            }
        }
        let mut v: Vec<usize> = count
            .into_iter()
            .filter(|(_, c)| *c == 1)
            .flat_map(|((a, b), _)| [a, b])
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    }
}

/// R = R_y(θ) R_x(φ): BODY to earth-fixed axes at heading 0 (Fossen's zyx).
pub fn rotation(phi: f64, theta: f64) -> Matrix3<f64> {
    let (sp, cp) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cp, -sp, 0.0, sp, cp);
    let ry = Matrix3::new(ct, 0.0, st, 0.0, 1.0, 0.0, -st, 0.0, ct);
    ry * rx
}

/// A floating position: heave z (m, down), heel φ and trim θ (rad).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Position {
    pub z: f64,
    pub phi: f64,
    pub theta: f64,
}

/// How waterplane moments are integrated over each panel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quadrature {
    /// Exact for the planar panels (second moments too).
    Exact,
    /// One point a panel, its centroid, as WAMIT does.
    Centroid,
}

/// Hydrostatics at one floating position, in earth-fixed axes through the
/// point above or below CO (x forward, y starboard, z down, waterplane z = 0).
#[derive(Debug, Clone, PartialEq)]
pub struct MeshHydrostatics {
    /// ∇ = ∫x n_x dS, ∫y n_y dS, ∫z n_z dS (m³); their spread is a quality figure.
    pub volumes: [f64; 3],
    pub volume: f64,
    /// Centre of buoyancy (m).
    pub centre_of_buoyancy: Vector3<f64>,
    /// Wetted surface (m²).
    pub wetted_area: f64,
    /// The waterplane: area, CF, second moments about the CF.
    pub waterplane: Waterplane,
    /// Extents of the waterline: length and breadth (m), 0 when fully submerged.
    pub waterline_length: f64,
    pub waterline_breadth: f64,
    /// Deepest point (m below the waterplane).
    pub draft: f64,
}

impl MeshHydrostatics {
    /// (max − min)/mean of the three volume estimates.
    pub fn volume_spread(&self) -> f64 {
        let (lo, hi) = self
            .volumes
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                (l.min(v), h.max(v))
            });
        (hi - lo) / self.volume.abs().max(1e-300)
    }
}

/// Clips a polygon to z ≥ 0 (the water side), exactly: a vertex on the plane is
/// kept, an edge crossing it is cut where it crosses.
fn clip_below_water(points: &[Vector3<f64>], out: &mut Vec<Vector3<f64>>) {
    out.clear();
    for i in 0..points.len() {
        let a = points[i];
        let b = points[(i + 1) % points.len()];
        let (a_in, b_in) = (a.z >= 0.0, b.z >= 0.0);
        if a_in {
            out.push(a);
        }
        if a_in != b_in && a.z != 0.0 && b.z != 0.0 {
            let t = a.z / (a.z - b.z);
            let mut p = a + (b - a) * t;
            p.z = 0.0;
            out.push(p);
        }
    }
}

/// ∫_T f dS for the quadratic monomials over a triangle: returns the integrals of
/// x, y, z, x², y², z², xy (exact) given its area A: ∫x² = A/6 Σ_{i≤j} x_i x_j.
fn triangle_moments(p: [Vector3<f64>; 3], area: f64) -> [f64; 7] {
    let lin = |k: usize| area * (p[0][k] + p[1][k] + p[2][k]) / 3.0;
    let quad = |k: usize, l: usize| {
        // Σ_i Σ_j a_i b_j + Σ_i a_i b_i, the exact quadratic rule over a triangle.
        let (sum_k, sum_l): (f64, f64) =
            (p.iter().map(|q| q[k]).sum(), p.iter().map(|q| q[l]).sum());
        let diagonal: f64 = p.iter().map(|q| q[k] * q[l]).sum();
        area * (sum_k * sum_l + diagonal) / 12.0
    };
    [
        lin(0),
        lin(1),
        lin(2),
        quad(0, 0),
        quad(1, 1),
        quad(2, 2),
        quad(0, 1),
    ]
}

/// Whether every vertex of a polygon lies within `tolerance` of the plane
/// through its first vertex with the polygon's (Newell) normal.
fn is_planar(points: &[Vector3<f64>], tolerance: f64) -> bool {
    let a = face_area_vector(points);
    let norm = a.norm();
    if norm == 0.0 {
        return true;
    }
    let n = a / norm;
    points
        .iter()
        .all(|p| (p - points[0]).dot(&n).abs() <= tolerance)
}

/// The running surface integrals over the wetted panels.
struct PanelSums {
    /// ∫x n_x, ∫y n_y, ∫z n_z.
    volumes: [f64; 3],
    /// ∫x² n_x / 2, ∫y² n_y / 2, ∫z² n_z / 2 (first moments of volume).
    moments: [f64; 3],
    wetted: f64,
    /// ∫ f n_z dS for f = 1, x, y, x², y², xy.
    waterplane: [f64; 6],
    x_range: (f64, f64),
    y_range: (f64, f64),
    deepest: f64,
}

impl PanelSums {
    fn new() -> Self {
        PanelSums {
            volumes: [0.0; 3],
            moments: [0.0; 3],
            wetted: 0.0,
            waterplane: [0.0; 6],
            x_range: (f64::INFINITY, f64::NEG_INFINITY),
            y_range: (f64::INFINITY, f64::NEG_INFINITY),
            deepest: 0.0,
        }
    }

    /// Adds the wetted part of one planar panel (earth axes).
    fn add_panel(
        &mut self,
        points: &[Vector3<f64>],
        clipped: &mut Vec<Vector3<f64>>,
        quadrature: Quadrature,
        size: f64,
    ) {
        clip_below_water(points, clipped);
        if clipped.len() < 3 {
            return;
        }
        for p in clipped.iter() {
            self.deepest = self.deepest.max(p.z);
            if p.z.abs() <= 1e-9 * size {
                self.x_range = (self.x_range.0.min(p.x), self.x_range.1.max(p.x));
                self.y_range = (self.y_range.0.min(p.y), self.y_range.1.max(p.y));
            }
        }
        let face_area = face_area_vector(clipped.as_slice());
        let a = face_area.norm();
        if a == 0.0 {
            return;
        }
        let n = face_area / a;
        self.wetted += a;
        // Fan triangulation; each triangle's moments weighted by the face normal.
        let mut m = [0.0f64; 7];
        for k in 1..clipped.len() - 1 {
            let tri = [clipped[0], clipped[k], clipped[k + 1]];
            let ta = face_area_vector(&tri).dot(&n);
            let tm = triangle_moments(tri, ta);
            for q in 0..7 {
                m[q] += tm[q];
            }
        }
        let centroid_area = Vector3::new(m[0], m[1], m[2]);
        self.volumes[0] += n.x * m[0];
        self.volumes[1] += n.y * m[1];
        self.volumes[2] += n.z * m[2];
        self.moments[0] += n.x * m[3] / 2.0;
        self.moments[1] += n.y * m[4] / 2.0;
        self.moments[2] += n.z * m[5] / 2.0;
        let nz = n.z;
        let wp = &mut self.waterplane;
        match quadrature {
            Quadrature::Exact => {
                wp[0] += nz * a;
                wp[1] += nz * m[0];
                wp[2] += nz * m[1];
                wp[3] += nz * m[3];
                wp[4] += nz * m[4];
                wp[5] += nz * m[6];
            }
            Quadrature::Centroid => {
                let c = centroid_area / a;
                wp[0] += nz * a;
                wp[1] += nz * a * c.x;
                wp[2] += nz * a * c.y;
                wp[3] += nz * a * c.x * c.x;
                wp[4] += nz * a * c.y * c.y;
                wp[5] += nz * a * c.x * c.y;
            }
        }
    }
}

/// Hydrostatics of the mesh at a floating position (see the module doc).
/// Volume and centre of buoyancy come from the divergence theorem on the wetted
/// panels (the waterplane lid adds nothing to ∫x n_x, ∫y n_y or ∫z n_z), and the
/// waterplane integrals ∬f dA = ∫_wet f n_z dS for f = 1, x, y, x², y², xy.
/// Refuses a position that puts an open edge of the mesh under water.
pub fn hydrostatics(
    mesh: &Mesh,
    position: &Position,
    quadrature: Quadrature,
) -> Result<MeshHydrostatics, PhysicsError> {
    let r = rotation(position.phi, position.theta);
    let offset = Vector3::new(0.0, 0.0, position.z);
    let earth: Vec<Vector3<f64>> = mesh.vertices.iter().map(|v| r * v + offset).collect();
    let size = mesh.size().max(1e-12);
    if let Some(&deepest) = mesh
        .open_top_vertices()
        .iter()
        .max_by(|&&a, &&b| earth[a].z.total_cmp(&earth[b].z))
    {
        let depth = earth[deepest].z;
        if depth > 1e-6 * size {
            return Err(PhysicsError::NoSolution(format!(
                "the mesh is open at its top and this position puts that edge {depth:.4} m under water: the mesh has no hull there; give a closed mesh or a shallower position"
            )));
        }
    }
    let mut sums = PanelSums::new();
    let mut pts: Vec<Vector3<f64>> = Vec::with_capacity(8);
    let mut clipped: Vec<Vector3<f64>> = Vec::with_capacity(10);
    let flat_tolerance = 1e-12 * size;
    for f in &mesh.faces {
        pts.clear();
        pts.extend(f.iter().map(|&i| earth[i]));
        // Faces wholly above the water contribute nothing.
        if pts.iter().all(|p| p.z < 0.0) {
            continue;
        }
        // A non-planar panel is integrated exactly as the triangles of a fan from
        // its first vertex (each with its own normal), not flattened onto its
        // mean plane; WAMIT's one-point rule keeps the flat panel, as WAMIT does.
        if quadrature == Quadrature::Exact && pts.len() > 3 && !is_planar(&pts, flat_tolerance) {
            for k in 1..pts.len() - 1 {
                let tri = [pts[0], pts[k], pts[k + 1]];
                sums.add_panel(&tri, &mut clipped, quadrature, size);
            }
        } else {
            sums.add_panel(&pts, &mut clipped, quadrature, size);
        }
    }
    let PanelSums {
        volumes: [vx, vy, vz],
        moments: [mx, my, mz],
        wetted,
        waterplane: wp,
        x_range: (xmin, xmax),
        y_range: (ymin, ymax),
        deepest,
    } = sums;
    let volume = (vx + vy + vz) / 3.0;
    if volume.is_nan() || volume <= 1e-12 * size.powi(3) {
        return Err(PhysicsError::NoSolution(
            "no part of the hull is under water at this position (or its normals point inwards)"
                .into(),
        ));
    }
    // The lid's outward normal is −z, so ∬_WP f dA = −∫_lid f n_z dS = ∫_wet f n_z dS.
    let area = wp[0];
    let waterplane = if area > 1e-12 * size * size {
        Waterplane::from_moments_about_co(area, wp[1], wp[2], wp[3], wp[4], wp[5])
    } else {
        // Fully submerged or clear of the water: no waterplane.
        Waterplane {
            area: 0.0,
            lcf: 0.0,
            tcf: 0.0,
            transverse_inertia: 0.0,
            longitudinal_inertia: 0.0,
            product_inertia: 0.0,
            is_upper_bound: false,
        }
    };
    let has_waterline = xmax >= xmin;
    Ok(MeshHydrostatics {
        volumes: [vx, vy, vz],
        volume,
        centre_of_buoyancy: Vector3::new(mx / volume, my / volume, mz / volume),
        wetted_area: wetted,
        waterplane,
        waterline_length: if has_waterline { xmax - xmin } else { 0.0 },
        waterline_breadth: if has_waterline { ymax - ymin } else { 0.0 },
        draft: deepest,
    })
}

/// The restoring matrix in WAMIT's convention at CO (reference §3), in BODY axes:
/// hydrostatics plus the gravity terms of a body of weight W with CG r_g:
/// C33 = ρgA, C34 = ρg∬y, C35 = −ρg∬x, C44 = ρg∬y² + W z_g − ρg∇z_b,
/// C45 = −ρg∬xy, C55 = ρg∬x² + W z_g − ρg∇z_b, C46 = ρg∇x_b − W x_g,
/// C56 = ρg∇y_b − W y_g, C64 = C65 = 0. (WAMIT's own axes: T C T.)
pub fn wamit_restoring_matrix(
    h: &MeshHydrostatics,
    rho_g: f64,
    weight: f64,
    r_g: &Vector3<f64>,
) -> Matrix6<f64> {
    let wp = &h.waterplane;
    let b = rho_g * h.volume;
    let rb = h.centre_of_buoyancy;
    let mut c = Matrix6::zeros();
    c[(2, 2)] = rho_g * wp.area;
    c[(2, 3)] = rho_g * wp.first_moment_y();
    c[(3, 2)] = c[(2, 3)];
    c[(2, 4)] = -rho_g * wp.first_moment_x();
    c[(4, 2)] = c[(2, 4)];
    c[(3, 3)] = rho_g * wp.transverse_inertia_about_co() + weight * r_g.z - b * rb.z;
    c[(4, 4)] = rho_g * wp.longitudinal_inertia_about_co() + weight * r_g.z - b * rb.z;
    c[(3, 4)] = -rho_g * wp.product_inertia_about_co();
    c[(4, 3)] = c[(3, 4)];
    c[(3, 5)] = b * rb.x - weight * r_g.x;
    c[(4, 5)] = b * rb.y - weight * r_g.y;
    c
}

/// Residual of the floating equilibrium for mass m and CG r_g (BODY axes):
/// buoyancy against weight, and CB and CG on one vertical (earth x and y).
fn equilibrium_residual(
    h: &MeshHydrostatics,
    mass: f64,
    rho: f64,
    cg_earth: &Vector3<f64>,
    size: f64,
) -> Vector3<f64> {
    Vector3::new(
        (rho * h.volume - mass) / mass,
        (h.centre_of_buoyancy.y - cg_earth.y) / size,
        (h.centre_of_buoyancy.x - cg_earth.x) / size,
    )
}

/// The result of an equilibrium search.
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibrium {
    pub position: Position,
    pub hydrostatics: MeshHydrostatics,
    pub iterations: usize,
    /// Whether a small heel from this position is righted (the roll stiffness
    /// with heave and trim free is positive).
    pub roll_stable: bool,
    /// The body is unstable upright and floats at this angle of loll instead.
    pub loll: bool,
}

/// The floating position of a body of mass m with its CG at r_g (BODY axes):
/// ρ∇ = m with CB and CG on one vertical. Newton's method on (z, φ, θ) with a
/// finite-difference Jacobian (the restoring matrix of the current position),
/// steps limited to `max_heave_step` and 5°, and backtracking on the residual;
/// where the waterplane vanishes (fully submerged) heave moves by whole steps
/// towards the surface or down.
pub fn find_equilibrium(
    mesh: &Mesh,
    mass: f64,
    rho: f64,
    r_g: &Vector3<f64>,
    start: Position,
) -> Result<Equilibrium, PhysicsError> {
    let first = newton(mesh, mass, rho, r_g, start);
    if let Ok(eq) = &first
        && eq.roll_stable
    {
        return first;
    }
    // Unstable where the search ended (or no convergence): the body floats at
    // an angle of loll. Start heeled to both sides, the side the heeling moment
    // (the CG's offset) leads to first; to starboard when there is none.
    let side = if r_g.y < 0.0 { -1.0 } else { 1.0 };
    for sign in [side, -side] {
        for degrees in [5.0f64, 10.0, 20.0, 30.0, 45.0] {
            let heeled = Position {
                phi: start.phi + sign * degrees.to_radians(),
                ..start
            };
            if let Ok(eq) = newton(mesh, mass, rho, r_g, heeled)
                && eq.roll_stable
                && eq.position.phi * sign > 0.0
            {
                return Ok(Equilibrium { loll: true, ..eq });
            }
        }
    }
    first
}

/// The roll stiffness at an equilibrium with heave and trim left free: the
/// Schur complement J_φφ − J_φ,(z,θ) J_(z,θ)⁻¹ J_(z,θ),φ of the residual's
/// Jacobian (its roll row is the lever CB_y − CG_y, which grows with φ when the
/// heel is righted).
fn roll_stiffness(jac: &Matrix3<f64>) -> Option<f64> {
    let idx = [0usize, 2];
    let a = nalgebra::Matrix2::from_fn(|i, j| jac[(idx[i], idx[j])]);
    let b = nalgebra::Vector2::new(jac[(0, 1)], jac[(2, 1)]);
    let c = nalgebra::RowVector2::new(jac[(1, 0)], jac[(1, 2)]);
    let inv = a.try_inverse()?;
    Some(jac[(1, 1)] - (c * inv * b)[0])
}

/// Newton's method for [`find_equilibrium`] from one start.
fn newton(
    mesh: &Mesh,
    mass: f64,
    rho: f64,
    r_g: &Vector3<f64>,
    start: Position,
) -> Result<Equilibrium, PhysicsError> {
    let size = mesh.size();
    let max_heave_step = 0.1 * size;
    let max_angle_step = 5f64.to_radians();
    let eval = |p: &Position| -> Result<(MeshHydrostatics, Vector3<f64>), PhysicsError> {
        let h = hydrostatics(mesh, p, Quadrature::Exact)?;
        let cg = rotation(p.phi, p.theta) * r_g + Vector3::new(0.0, 0.0, p.z);
        let r = equilibrium_residual(&h, mass, rho, &cg, size);
        Ok((h, r))
    };
    let mut p = start;
    let (mut h, mut r) = match eval(&p) {
        Ok(v) => v,
        Err(_) => {
            // Out of the water: sink until something is wet.
            let mut q = p;
            let mut found = None;
            for _ in 0..100 {
                q.z += max_heave_step;
                if let Ok(v) = eval(&q) {
                    found = Some(v);
                    break;
                }
            }
            p = q;
            found.ok_or_else(|| {
                PhysicsError::NoSolution("no wet position found from the start".into())
            })?
        }
    };
    // Jacobian by forward differences.
    let jacobian = |p: &Position, r: &Vector3<f64>| -> Result<Matrix3<f64>, PhysicsError> {
        let steps = [1e-6 * size, 1e-7, 1e-7];
        let mut jac = Matrix3::zeros();
        for k in 0..3 {
            let mut q = *p;
            match k {
                0 => q.z += steps[0],
                1 => q.phi += steps[1],
                _ => q.theta += steps[2],
            }
            let (_, rq) = eval(&q)?;
            jac.set_column(k, &((rq - r) / steps[k]));
        }
        Ok(jac)
    };
    let converged = |p: Position, h: MeshHydrostatics, iterations: usize| {
        let stable = jacobian(
            &p,
            &equilibrium_residual(
                &h,
                mass,
                rho,
                &(rotation(p.phi, p.theta) * r_g + Vector3::new(0.0, 0.0, p.z)),
                size,
            ),
        )
        .ok()
        .and_then(|j| roll_stiffness(&j))
        .is_some_and(|k| k > 0.0);
        Ok(Equilibrium {
            position: p,
            hydrostatics: h,
            iterations,
            roll_stable: stable,
            loll: false,
        })
    };
    for iteration in 0..200 {
        if !(r.iter().all(|v| v.is_finite()) && p.z.is_finite()) {
            return Err(PhysicsError::NonFinite("the equilibrium residual".into()));
        }
        if r.norm() < 1e-12 {
            return converged(p, h, iteration);
        }
        let jac = jacobian(&p, &r)?;
        let no_waterplane = h.waterplane.area <= 1e-9 * size * size;
        let mut step = match jac.try_inverse() {
            Some(inv) if !no_waterplane => -(inv * r),
            _ => {
                // No waterplane: only heave matters, by whole steps towards the surface
                // (or down, when the body is too heavy to float this high).
                Vector3::new(
                    if r.x > 0.0 {
                        -max_heave_step
                    } else {
                        max_heave_step
                    },
                    0.0,
                    0.0,
                )
            }
        };
        let scale = (step.x.abs() / max_heave_step)
            .max(step.y.abs() / max_angle_step)
            .max(step.z.abs() / max_angle_step)
            .max(1.0);
        step /= scale;
        let mut accepted = false;
        let mut factor = 1.0;
        for _ in 0..30 {
            let q = Position {
                z: p.z + factor * step.x,
                phi: p.phi + factor * step.y,
                theta: p.theta + factor * step.z,
            };
            if let Ok((hq, rq)) = eval(&q)
                && (rq.norm() < r.norm() || no_waterplane || factor < 1e-6)
            {
                p = q;
                h = hq;
                r = rq;
                accepted = true;
                break;
            }
            factor *= 0.5;
        }
        if !accepted {
            return Err(PhysicsError::NoSolution(format!(
                "no equilibrium found (residual {:.3e} after {iteration} steps)",
                r.norm()
            )));
        }
    }
    if r.norm() < 1e-9 {
        return converged(p, h, 200);
    }
    Err(PhysicsError::NoSolution(format!(
        "no equilibrium found in 200 steps (residual {:.3e})",
        r.norm()
    )))
}

/// One row of a hydrostatic table (upright, at a draft above the keel).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HydrostaticRow {
    /// T (m above the keel).
    pub draft: f64,
    pub volume: f64,
    /// Δ = ρ∇ (t).
    pub displacement_t: f64,
    pub kb: f64,
    pub lcb: f64,
    pub waterplane_area: f64,
    pub lcf: f64,
    /// Tonnes per centimetre immersion ρ A_wp / 100 (t/cm).
    pub tpc: f64,
    /// Moment to change trim 1 cm, Δ GM_L / (100 L_wl) (t·m/cm).
    pub mct_1cm: f64,
    pub bm_t: f64,
    pub bm_l: f64,
    pub km_t: f64,
    pub km_l: f64,
    /// C_b = ∇ / (L_wl B_wl T).
    pub block_coefficient: f64,
    /// C_wp = A_wp / (L_wl B_wl).
    pub waterplane_coefficient: f64,
}

/// The hydrostatics of the upright hull at draft T, its keel (deepest point, BODY
/// z) at `keel`: KB = T − z_b, KM = KB + BM (§4), TPC = ρA_wp/100, MCT 1 cm =
/// Δ GM_L/(100 L_wl) with GM_L = KB + BM_L − KG, or ≈ BM_L without a KG.
pub fn hydrostatic_row(
    mesh: &Mesh,
    draft: f64,
    keel: f64,
    rho: f64,
    kg: Option<f64>,
    quadrature: Quadrature,
) -> Result<HydrostaticRow, PhysicsError> {
    let h = hydrostatics(
        mesh,
        &Position {
            z: draft - keel,
            phi: 0.0,
            theta: 0.0,
        },
        quadrature,
    )?;
    let wp = &h.waterplane;
    let displacement_t = rho * h.volume / 1000.0;
    let kb = draft - h.centre_of_buoyancy.z;
    let (bm_t, bm_l) = (
        wp.transverse_inertia / h.volume,
        wp.longitudinal_inertia / h.volume,
    );
    let gm_l = kg.map_or(bm_l, |kg| kb + bm_l - kg);
    let (l, b) = (h.waterline_length, h.waterline_breadth);
    let ratio = |num: f64, den: f64| if den > 0.0 { num / den } else { 0.0 };
    Ok(HydrostaticRow {
        draft,
        volume: h.volume,
        displacement_t,
        kb,
        lcb: h.centre_of_buoyancy.x,
        waterplane_area: wp.area,
        lcf: wp.lcf,
        tpc: rho * wp.area / 100.0 / 1000.0,
        mct_1cm: ratio(displacement_t * gm_l, 100.0 * l),
        bm_t,
        bm_l,
        km_t: kb + bm_t,
        km_l: kb + bm_l,
        block_coefficient: ratio(h.volume, l * b * draft),
        waterplane_coefficient: ratio(wp.area, l * b),
    })
}

/// Fossen's G about CO (reference §3) of the hull at this position for a body with
/// its CG at r_g: GM = BM + z_g − z_b from the mesh's own waterplane and CB.
pub fn fossen_restoring_matrix(
    h: &MeshHydrostatics,
    rho_g: f64,
    r_g: &Vector3<f64>,
) -> (Matrix6<f64>, f64, f64) {
    let lever = r_g.z - h.centre_of_buoyancy.z;
    let gm_t = h.waterplane.transverse_inertia / h.volume + lever;
    let gm_l = h.waterplane.longitudinal_inertia / h.volume + lever;
    let g = super::restoring::surface_restoring_matrix(&super::restoring::SurfaceHydrostatics {
        rho_g,
        volume: h.volume,
        waterplane: h.waterplane,
        gm_t,
        gm_l,
        area_table: None,
    });
    (g, gm_t, gm_l)
}
