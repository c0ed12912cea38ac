//! The mesh itself: vertices and polygonal faces in flat arrays (no allocation
//! per face), and its edge topology, found once when the mesh is made and
//! shared by every check.

use nalgebra::Vector3;
use rayon::prelude::*;
use std::sync::atomic::{AtomicU32, Ordering};

/// A surface mesh in BODY axes: vertices and planar-or-nearly-planar faces,
/// outward normal by the right-hand rule on the vertex order. Faces are stored
/// in compressed rows: face k is `indices[offsets[k]..offsets[k + 1]]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    pub vertices: Vec<Vector3<f64>>,
    offsets: Vec<u32>,
    indices: Vec<u32>,
    /// The largest extent of the vertices.
    size: f64,
    /// The highest level (smallest BODY z).
    top: f64,
    /// Edges used by one face only, as (lower, higher) vertex index, sorted.
    open_edges: Vec<[u32; 2]>,
    /// Edges two faces run the same way (or more than two faces share), sorted.
    inconsistent_edges: Vec<[u32; 2]>,
    /// Vertices of the open edges along the highest level.
    open_top: Vec<usize>,
    /// What another module derives from the mesh once and keeps with it (the
    /// lid's planar pieces, for closed-hull hydrostatics), made when first
    /// asked for. Typed by the module that makes it, so that this one names
    /// none (no import circle).
    derived: DerivedCache,
}

/// A lazily made value of one type derived from a mesh, ignored by the
/// mesh's comparisons (it is a function of the mesh).
#[derive(Debug, Default)]
struct DerivedCache(std::sync::OnceLock<Box<dyn std::any::Any + Send + Sync>>);

impl Clone for DerivedCache {
    // A clone makes its own when asked: the value is a function of the mesh.
    fn clone(&self) -> Self {
        DerivedCache::default()
    }
}

impl PartialEq for DerivedCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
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
    /// The midpoint of the first open edge of all.
    pub first_open_at: Option<Vector3<f64>>,
    /// Faces with (nearly) zero area, by index.
    pub degenerate_faces: Vec<usize>,
    /// The lowest z (highest point, BODY axes) of any open edge, if there are any.
    pub open_edge_top: Option<f64>,
    /// The deepest z of any open edge.
    pub open_edge_bottom: Option<f64>,
}

/// Newell's area vector of a polygon: exact for planar polygons, the mean
/// plane's otherwise; its z component is the shoelace area of the projection.
pub(super) fn area_vector(points: &[Vector3<f64>]) -> Vector3<f64> {
    let n = points.len();
    let mut a = Vector3::zeros();
    for i in 0..n {
        let j = if i + 1 == n { 0 } else { i + 1 };
        a += points[i].cross(&points[j]);
    }
    a * 0.5
}

/// The most vertices a mesh may have: an edge entry packs an index and a
/// direction bit in 32 bits.
pub const MAX_VERTICES: usize = 1 << 31;

impl Mesh {
    /// A mesh from vertices and faces (indices into `vertices`).
    pub fn new(vertices: Vec<Vector3<f64>>, faces: Vec<Vec<usize>>) -> Mesh {
        let mut offsets = Vec::with_capacity(faces.len() + 1);
        let mut indices = Vec::with_capacity(faces.iter().map(Vec::len).sum());
        offsets.push(0);
        for f in &faces {
            indices.extend(f.iter().map(|&i| i as u32));
            offsets.push(indices.len() as u32);
        }
        Mesh::from_flat(vertices, offsets, indices)
    }

    /// The box lo ≤ r ≤ hi (BODY axes, z down) as six quadrilaterals, each
    /// counter-clockwise seen from outside: a closed mesh with outward normals,
    /// the primitive a box barge or a box tank is made of.
    pub fn cuboid(lo: Vector3<f64>, hi: Vector3<f64>) -> Mesh {
        let corner = |i: usize| {
            Vector3::new(
                if i & 1 == 0 { lo.x } else { hi.x },
                if i & 2 == 0 { lo.y } else { hi.y },
                if i & 4 == 0 { lo.z } else { hi.z },
            )
        };
        let faces = vec![
            vec![5, 7, 6, 4], // bottom (z = hi.z)
            vec![2, 3, 1, 0], // top (z = lo.z)
            vec![1, 5, 4, 0], // port (y = lo.y)
            vec![6, 7, 3, 2], // starboard (y = hi.y)
            vec![4, 6, 2, 0], // aft (x = lo.x)
            vec![3, 7, 5, 1], // fore (x = hi.x)
        ];
        Mesh::new((0..8).map(corner).collect(), faces)
    }

    /// A mesh from flat arrays: `offsets` starts at 0 and ends at
    /// `indices.len()`, every index is below `vertices.len()`, which is below
    /// [`MAX_VERTICES`] (the readers ensure all three).
    pub fn from_flat(vertices: Vec<Vector3<f64>>, offsets: Vec<u32>, indices: Vec<u32>) -> Mesh {
        let (mut lo, mut hi) = (
            Vector3::repeat(f64::INFINITY),
            Vector3::repeat(f64::NEG_INFINITY),
        );
        for v in &vertices {
            lo = lo.inf(v);
            hi = hi.sup(v);
        }
        let size = (hi - lo).max().max(0.0);
        let mut mesh = Mesh {
            vertices,
            offsets,
            indices,
            size: if size.is_finite() { size } else { 0.0 },
            top: lo.z,
            open_edges: Vec::new(),
            inconsistent_edges: Vec::new(),
            open_top: Vec::new(),
            derived: DerivedCache::default(),
        };
        mesh.find_edges();
        let (top, tolerance) = mesh.top_level();
        let mut open: Vec<usize> = mesh
            .open_edges
            .iter()
            .flat_map(|e| [e[0] as usize, e[1] as usize])
            .collect();
        open.sort_unstable();
        open.dedup();
        mesh.open_top = open
            .into_iter()
            .filter(|&i| mesh.vertices[i].z <= top + tolerance)
            .collect();
        mesh
    }

    /// Whether every edge is shared by two faces (no open boundary).
    pub fn is_closed(&self) -> bool {
        self.open_edges.is_empty()
    }

    /// The value `make` derives from the mesh, made once and kept. One type
    /// a mesh: the lid's planar pieces are the only one.
    pub(super) fn derived<T: std::any::Any + Send + Sync>(
        &self,
        make: impl FnOnce(&Mesh) -> T,
    ) -> &T {
        self.derived
            .0
            .get_or_init(|| Box::new(make(self)))
            .downcast_ref::<T>()
            .expect("one type of value derived from a mesh")
    }

    /// The number of faces.
    pub fn face_count(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }

    /// Face k's vertex indices.
    pub fn face(&self, k: usize) -> &[u32] {
        &self.indices[self.offsets[k] as usize..self.offsets[k + 1] as usize]
    }

    /// Every face's vertex indices, in order.
    pub fn faces(&self) -> impl ExactSizeIterator<Item = &[u32]> + '_ {
        self.offsets
            .windows(2)
            .map(|w| &self.indices[w[0] as usize..w[1] as usize])
    }

    /// The vertices' bounding box: the lowest and highest x, y, z (BODY
    /// axes, m).
    pub fn extent(&self) -> (Vector3<f64>, Vector3<f64>) {
        self.vertices.iter().fold(
            (
                Vector3::repeat(f64::INFINITY),
                Vector3::repeat(f64::NEG_INFINITY),
            ),
            |(lo, hi), v| (lo.inf(v), hi.sup(v)),
        )
    }

    /// A characteristic size: the largest extent of the vertices.
    pub fn size(&self) -> f64 {
        self.size
    }

    /// The mesh's highest level (smallest BODY z) and the tolerance for lying on it.
    fn top_level(&self) -> (f64, f64) {
        (self.top, 1e-6 * self.size)
    }

    /// Calls `each(a, b)` for every directed edge a → b (a ≠ b) of the faces in `range`.
    #[inline]
    fn each_edge(&self, range: std::ops::Range<usize>, mut each: impl FnMut(u32, u32)) {
        for w in self.offsets[range.start..=range.end].windows(2) {
            let f = &self.indices[w[0] as usize..w[1] as usize];
            let Some(&last) = f.last() else { continue };
            let mut a = last;
            for &b in f {
                if a != b {
                    each(a, b);
                }
                a = b;
            }
        }
    }

    /// Buckets every directed edge by its lower vertex (a counting sort), then
    /// counts each edge's two directions within its small bucket: used once is
    /// open, the same way twice is inconsistent. The edges come out sorted by
    /// (lower, higher) vertex. Each half of the faces is counted and scattered
    /// on its own core into its own part of every bucket, and the buckets are
    /// scanned in parallel blocks joined in order, so the result is that of
    /// one serial pass.
    fn find_edges(&mut self) {
        let n = self.vertices.len();
        let faces = self.face_count();
        let halves = [0..faces / 2, faces / 2..faces];
        let count = |range: std::ops::Range<usize>| {
            let mut counts = vec![0u32; n];
            self.each_edge(range, |a, b| counts[a.min(b) as usize] += 1);
            counts
        };
        let (first, second) = rayon::join(|| count(halves[0].clone()), || count(halves[1].clone()));
        // Bucket v holds the first half's edges, then the second's, from start[v].
        let mut start = vec![0u32; n + 1];
        for v in 0..n {
            start[v + 1] = start[v] + first[v] + second[v];
        }
        // Entries: higher vertex << 1 | direction (vertex indices are below 2^31).
        // Relaxed atomic stores are plain stores; the halves write apart.
        let entries: Vec<AtomicU32> = (0..start[n]).map(|_| AtomicU32::new(0)).collect();
        let scatter = |range: std::ops::Range<usize>, mut fill: Vec<u32>| {
            self.each_edge(range, |a, b| {
                let (lo, hi, dir) = if a < b { (a, b, 0) } else { (b, a, 1) };
                entries[fill[lo as usize] as usize].store(hi << 1 | dir, Ordering::Relaxed);
                fill[lo as usize] += 1;
            })
        };
        let fill_second: Vec<u32> = (0..n).map(|v| start[v] + first[v]).collect();
        drop((first, second));
        let fill_first = start[..n].to_vec();
        rayon::join(
            || scatter(halves[0].clone(), fill_first),
            || scatter(halves[1].clone(), fill_second),
        );
        let mut entries: Vec<u32> = entries.into_iter().map(AtomicU32::into_inner).collect();
        // Blocks of buckets scanned in parallel, their findings joined in order.
        const BLOCK: usize = 1 << 14;
        let mut blocks: Vec<(usize, &mut [u32])> = Vec::with_capacity(n.div_ceil(BLOCK));
        let mut rest = entries.as_mut_slice();
        for b in 0..n.div_ceil(BLOCK) {
            let (from, to) = (b * BLOCK, ((b + 1) * BLOCK).min(n));
            let (head, tail) = rest.split_at_mut((start[to] - start[from]) as usize);
            blocks.push((from, head));
            rest = tail;
        }
        type OpenAndInconsistent = (Vec<[u32; 2]>, Vec<[u32; 2]>);
        let found: Vec<OpenAndInconsistent> = blocks
            .into_par_iter()
            .map(|(from, block)| {
                let (mut open, mut inconsistent) = (Vec::new(), Vec::new());
                let base = start[from];
                for lo in from..(from + BLOCK).min(n) {
                    let bucket =
                        &mut block[(start[lo] - base) as usize..(start[lo + 1] - base) as usize];
                    bucket.sort_unstable();
                    let mut k = 0;
                    while k < bucket.len() {
                        let hi = bucket[k] >> 1;
                        let (mut forward, mut backward) = (0usize, 0usize);
                        while k < bucket.len() && bucket[k] >> 1 == hi {
                            if bucket[k] & 1 == 0 {
                                forward += 1;
                            } else {
                                backward += 1;
                            }
                            k += 1;
                        }
                        let pair = [lo as u32, hi];
                        if forward + backward == 1 {
                            open.push(pair);
                        } else if forward > 1 || backward > 1 {
                            inconsistent.push(pair);
                        }
                    }
                }
                (open, inconsistent)
            })
            .collect();
        for (open, inconsistent) in found {
            self.open_edges.extend(open);
            self.inconsistent_edges.extend(inconsistent);
        }
    }

    /// Open edges, inconsistent normals and degenerate faces (from the edge
    /// topology found when the mesh was made).
    pub fn check(&self) -> MeshReport {
        let mut report = MeshReport::default();
        let tiny = 1e-12 * self.size.powi(2);
        report.degenerate_faces = (0..self.face_count())
            .into_par_iter()
            .filter(|&k| self.face_area_vector(self.face(k)).norm() <= tiny)
            .collect();
        let (top, tolerance) = self.top_level();
        let at = |e: &[u32; 2]| (self.vertices[e[0] as usize] + self.vertices[e[1] as usize]) / 2.0;
        for e in &self.open_edges {
            let (a, b) = (self.vertices[e[0] as usize], self.vertices[e[1] as usize]);
            if a.z > top + tolerance || b.z > top + tolerance {
                report.open_edges_below_top += 1;
                if report.first_open_below_top_at.is_none() {
                    report.first_open_below_top_at = Some(at(e));
                }
            }
            report.open_edges += 1;
            if report.first_open_at.is_none() {
                report.first_open_at = Some(at(e));
            }
            for z in [a.z, b.z] {
                report.open_edge_top = Some(report.open_edge_top.map_or(z, |t: f64| t.min(z)));
                report.open_edge_bottom =
                    Some(report.open_edge_bottom.map_or(z, |t: f64| t.max(z)));
            }
        }
        report.inconsistent_edges = self.inconsistent_edges.len();
        report.first_inconsistent_at = self.inconsistent_edges.first().map(at);
        report
    }

    /// Newell's area vector of face k: its outward normal times its area.
    pub fn face_area_vector_of(&self, k: usize) -> Vector3<f64> {
        self.face_area_vector(self.face(k))
    }

    /// Newell's area vector of a face (see [`area_vector`]).
    fn face_area_vector(&self, f: &[u32]) -> Vector3<f64> {
        let mut a = Vector3::zeros();
        let next = f.iter().skip(1).chain(f.first());
        for (&p, &q) in f.iter().zip(next) {
            a += self.vertices[p as usize].cross(&self.vertices[q as usize]);
        }
        a * 0.5
    }

    /// The vertices of the open edges that run along the mesh's highest level: an
    /// open top such as WAMIT's wetted-hull meshes have. Other open edges are gaps
    /// or T-junctions between panels of different sizes, which the check reports.
    pub fn open_top_vertices(&self) -> &[usize] {
        &self.open_top
    }
}

/// The solid angle of the triangle whose vertices lie at `a`, `b`, `c` from
/// the viewpoint, signed (positive when they run counter-clockwise seen
/// from it): Van Oosterom & Strackee's tan(Ω/2) (1983, IEEE Trans. Biomed.
/// Eng. 30, 125–126).
pub fn triangle_solid_angle(a: &Vector3<f64>, b: &Vector3<f64>, c: &Vector3<f64>) -> f64 {
    let (la, lb, lc) = (a.norm(), b.norm(), c.norm());
    let numerator = a.dot(&b.cross(c));
    let denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    2.0 * numerator.atan2(denominator)
}
