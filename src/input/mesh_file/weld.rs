//! The vertex weld shared by the mesh readers: panels listed apart become one
//! mesh with shared, numbered vertices.

use super::InputError;
use crate::physics::mesh::{MAX_VERTICES, Mesh};
use nalgebra::Vector3;
use rayon::prelude::*;
use std::path::Path;

/// Joins vertices closer than a tolerance (GDF and STL list every panel's
/// vertices apart) and drops repeated vertices within a face (WAMIT writes
/// triangles as quadrilaterals with a repeated vertex). Vertices are numbered
/// in order of first appearance.
struct Welder {
    inverse_tolerance: f64,
    table: CellTable,
    /// A small direct-mapped cache of the table: panels listed in order share
    /// their vertices with panels a few hundred places before them at most,
    /// and this spares most lookups a trip to the large, cache-cold table.
    cache: Vec<([i32; 3], u32)>,
    vertices: Vec<Vector3<f64>>,
    offsets: Vec<u32>,
    indices: Vec<u32>,
}

/// Entries of the direct-mapped cache (a power of two; 1 MiB, within L2).
const CACHE: usize = 65536;

/// An open-addressing table from grid cells to vertex numbers, linear probing
/// at a load of at most ½: one entry is 16 bytes (the cell and the number), so
/// a lookup is nearly always a single cache line, where a general map with
/// separate control bytes costs two. (The weld's hot path; see `weld`.)
struct CellTable {
    entries: Vec<[u32; 4]>,
    mask: usize,
    len: usize,
}

/// The vertex number no vertex has: an empty slot, a vertex not found.
pub(super) const EMPTY: u32 = u32::MAX;

/// The numbers of a second stretch's vertices (in their order) in the first's
/// numbering: `found[i]` where the first has the vertex, else the next new
/// number, the vertex then appended to the first's `vertices`. (Numbers past
/// u32 saturate; the readers refuse meshes of more than `MAX_VERTICES`.)
pub(super) fn renumber_onto(
    found: &[u32],
    second: &[Vector3<f64>],
    vertices: &mut Vec<Vector3<f64>>,
) -> Vec<u32> {
    found
        .iter()
        .zip(second)
        .map(|(&i, v)| {
            if i != EMPTY {
                return i;
            }
            vertices.push(*v);
            (vertices.len() - 1).min(EMPTY as usize - 1) as u32
        })
        .collect()
}

pub(super) fn cell_hash(cell: &[i32; 3]) -> u64 {
    let [a, b, c] = cell.map(|v| v as u32 as u64);
    (a.wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ b.wrapping_mul(0xC2B2_AE3D_27D4_EB4F)
        ^ c.wrapping_mul(0x1656_67B1_9E37_79F9))
    .rotate_left(29)
    .wrapping_mul(0xD6E8_FEB8_6659_FD93)
}

impl CellTable {
    fn with_capacity(n: usize) -> Self {
        let slots = (2 * n.max(8)).next_power_of_two();
        CellTable {
            entries: vec![[0, 0, 0, EMPTY]; slots],
            mask: slots - 1,
            len: 0,
        }
    }
    /// The number stored for `cell`, or `new()` stored and returned.
    fn get_or_insert(&mut self, cell: [i32; 3], hash: u64, new: impl FnOnce() -> u32) -> u32 {
        if 2 * (self.len + 1) > self.entries.len() {
            self.grow();
        }
        let key = cell.map(|v| v as u32);
        let mut slot = (hash >> 32) as usize & self.mask;
        loop {
            let e = &mut self.entries[slot];
            if e[3] == EMPTY {
                let value = new();
                *e = [key[0], key[1], key[2], value];
                self.len += 1;
                return value;
            }
            if e[..3] == key {
                return e[3];
            }
            slot = (slot + 1) & self.mask;
        }
    }
    /// The number stored for `cell`, or `EMPTY`.
    fn get(&self, cell: [i32; 3], hash: u64) -> u32 {
        let key = cell.map(|v| v as u32);
        let mut slot = (hash >> 32) as usize & self.mask;
        loop {
            let e = &self.entries[slot];
            if e[3] == EMPTY || e[..3] == key {
                return e[3];
            }
            slot = (slot + 1) & self.mask;
        }
    }
    /// Starts fetching the slot a lookup of `hash` will read first.
    fn prefetch(&self, hash: u64) {
        prefetch(&self.entries[(hash >> 32) as usize & self.mask]);
    }
    fn grow(&mut self) {
        let old = std::mem::take(&mut self.entries);
        *self = CellTable::with_capacity(old.len());
        for e in old.into_iter().filter(|e| e[3] != EMPTY) {
            let cell = [e[0] as i32, e[1] as i32, e[2] as i32];
            self.get_or_insert(cell, cell_hash(&cell), || e[3]);
        }
    }
}

impl Welder {
    /// A welder for about `panels` panels, its table sized for `capacity` of them.
    fn new(tolerance: f64, panels: usize, capacity: usize, per_panel: usize) -> Self {
        let mut offsets = Vec::with_capacity(panels + 1);
        offsets.push(0);
        // A closed mesh of quadrilaterals has about one vertex a panel, of
        // triangles one for two: reserving that spares the table its growth.
        let expected = if per_panel >= 4 {
            capacity
        } else {
            capacity / 2
        };
        Welder {
            inverse_tolerance: 1.0 / tolerance,
            table: CellTable::with_capacity(expected + 16),
            cache: vec![([i32::MIN; 3], 0); CACHE],
            vertices: Vec::with_capacity(expected + 16),
            offsets,
            indices: Vec::with_capacity(panels * per_panel),
        }
    }
    /// The grid cell of a point (see [`cell`]).
    fn cell(&self, p: &Vector3<f64>) -> [i32; 3] {
        cell([p.x, p.y, p.z], self.inverse_tolerance)
    }
    /// The number of the vertex at `p`, a new one if none is within a cell.
    fn vertex(&mut self, p: Vector3<f64>) -> u32 {
        let cell = self.cell(&p);
        let hash = cell_hash(&cell);
        let slot = (hash >> (64 - CACHE.trailing_zeros())) as usize;
        let cached = self.cache[slot];
        if cached.0 == cell {
            return cached.1;
        }
        let vertices = &mut self.vertices;
        let i = self.table.get_or_insert(cell, hash, || {
            vertices.push(p);
            (vertices.len() - 1) as u32
        });
        self.cache[slot] = (cell, i);
        i
    }
    /// Starts fetching what a lookup of `p` will read, unless the cache has it.
    fn prefetch(&self, p: &Vector3<f64>) {
        let cell = self.cell(p);
        let hash = cell_hash(&cell);
        if self.cache[(hash >> (64 - CACHE.trailing_zeros())) as usize].0 != cell {
            self.table.prefetch(hash);
        }
    }
    /// Adds a face from its points (BODY axes); one with fewer than three
    /// distinct vertices is dropped.
    fn face(&mut self, points: &[Vector3<f64>]) {
        let mut numbers = [0u32; 4];
        for (n, p) in numbers.iter_mut().zip(points) {
            *n = self.vertex(*p);
        }
        let (kept, len) = face_vertices(&numbers[..points.len()]);
        if len > 0 {
            self.indices.extend_from_slice(&kept[..len]);
            self.offsets.push(self.indices.len() as u32);
        }
    }
}

/// The grid cell of a point: each coordinate over the tolerance, rounded half
/// away from zero (a truncating conversion after adding ±½, which compiles to
/// one instruction where `round` is a library call). With the tolerance 1e-9
/// of the largest coordinate, a cell fits in 32 bits. A point and its mirror
/// image have opposite cells, so axes that differ by signs weld alike.
pub(super) fn cell(p: [f64; 3], inverse_tolerance: f64) -> [i32; 3] {
    p.map(|v| {
        let q = v * inverse_tolerance;
        (q + 0.5f64.copysign(q)) as i32
    })
}

/// The vertices a face keeps of a panel's (at most 4, in order) and how many:
/// repeated vertices in a row (and a last vertex equal to the first) are
/// dropped, and a face left with fewer than three is dropped whole (0). The
/// one rule every reader's weld follows (WAMIT writes triangles as
/// quadrilaterals with a repeated vertex).
pub(super) fn face_vertices(panel: &[u32]) -> ([u32; 4], usize) {
    let (mut kept, mut len) = ([0u32; 4], 0);
    for &i in panel {
        if len == 0 || kept[len - 1] != i {
            kept[len] = i;
            len += 1;
        }
    }
    while len > 1 && kept[len - 1] == kept[0] {
        len -= 1;
    }
    (kept, if len >= 3 { len } else { 0 })
}

fn to_body(p: [f64; 3]) -> Vector3<f64> {
    Vector3::new(p[0], -p[1], -p[2])
}

/// The largest |coordinate| of a list of coordinates, NaN if any is not finite
/// (a comparison that fails on NaN keeps it, where `f64::max` would drop it).
pub(super) fn largest_magnitude(coordinates: impl ParallelIterator<Item = f64>) -> f64 {
    let larger = |m: f64, x: f64| if x.abs() <= m { m } else { x.abs() };
    coordinates.fold(|| 0.0, larger).reduce(
        || 0.0,
        |a, b| {
            if a.is_nan() || b.is_nan() {
                f64::NAN
            } else {
                a.max(b)
            }
        },
    )
}

/// Panels looked ahead by the weld: their table slots are fetched from memory
/// while the panels before them are welded, so the table's cache misses
/// overlap instead of following one another.
const LOOK_AHEAD: usize = 12;

/// Asks the processor to bring the memory at `p` into its cache. A hint only:
/// it never faults and changes no value, whatever the address.
#[inline(always)]
pub(super) fn prefetch<T>(p: *const T) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: PREFETCHT0 has no architectural effect (no fault, no store) for
    // any address; the intrinsic is `unsafe` only for its target feature, SSE,
    // which every x86_64 processor has.
    unsafe {
        std::arch::x86_64::_mm_prefetch::<{ std::arch::x86_64::_MM_HINT_T0 }>(p.cast());
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = p;
}

/// The copies of the panel stream the reflections ask for, each as (sign per
/// axis, vertex order reversed): each reflection doubles them.
fn mirror_copies(mirrors: &[usize]) -> Vec<([f64; 3], bool)> {
    let mut copies: Vec<([f64; 3], bool)> = vec![([1.0; 3], false)];
    for &axis in mirrors {
        let mirrored: Vec<([f64; 3], bool)> = copies
            .iter()
            .map(|(s, rev)| {
                let mut s = *s;
                s[axis] = -s[axis];
                (s, !rev)
            })
            .collect();
        copies.extend(mirrored);
    }
    copies
}

/// The number `first` has given each of `vertices` (in order; `EMPTY`
/// where it has none, as [`Welder`]'s table answers), looked up on both
/// cores with the table's cells prefetched ahead.
fn numbers_in(first: &Welder, vertices: &[Vector3<f64>]) -> Vec<u32> {
    vertices
        .par_chunks(4096)
        .flat_map_iter(|chunk| {
            let hashes: Vec<([i32; 3], u64)> = chunk
                .iter()
                .map(|v| {
                    let cell = first.cell(v);
                    (cell, cell_hash(&cell))
                })
                .collect();
            let table = &first.table;
            (0..hashes.len()).map(move |k| {
                if let Some(&(_, ahead)) = hashes.get(k + 4 * LOOK_AHEAD) {
                    table.prefetch(ahead);
                }
                table.get(hashes[k].0, hashes[k].1)
            })
        })
        .collect()
}

/// Welds `panels` panels of `per_panel` points each, `point(panel, vertex)` in
/// file axes and no coordinate larger than `size` (> 0), into a mesh in BODY
/// axes. `mirrors` lists the reflections the file asks for (GDF symmetry
/// flags): the panels are repeated mirrored about each in turn, vertex order
/// reversed so normals stay outward.
///
/// The two halves of the panel stream are welded at once, each into its own
/// table; the second half's vertices are then looked up in the first's, in
/// order, so the numbering is exactly that of one welder run over the whole
/// stream (first appearance).
pub(super) fn weld<P>(
    path: &Path,
    panels: usize,
    per_panel: usize,
    point: &P,
    size: f64,
    mirrors: &[usize],
) -> Result<Mesh, InputError>
where
    P: Fn(usize, usize) -> [f64; 3] + Sync,
{
    if size == 0.0 {
        return Err(InputError::new(path, "all vertices are at the origin"));
    }
    let copies = mirror_copies(mirrors);
    let total = panels * copies.len();
    let tolerance = 1e-9 * size;
    // The points of panel n of the whole stream, in BODY axes.
    let panel_points = |n: usize, out: &mut [Vector3<f64>; 4]| {
        let (sign, reversed) = copies[n / panels];
        let k = n % panels;
        for (v, p) in out.iter_mut().enumerate().take(per_panel) {
            let v = if reversed { per_panel - 1 - v } else { v };
            let q = point(k, v);
            *p = to_body([q[0] * sign[0], q[1] * sign[1], q[2] * sign[2]]);
        }
    };
    // The first half's table takes the second's vertices too: sized for all.
    let weld_range = |from: usize, to: usize, capacity: usize| {
        let mut w = Welder::new(tolerance, to - from, capacity, per_panel);
        // The points of the panels looked ahead, fetched once.
        let mut ahead = [[Vector3::zeros(); 4]; LOOK_AHEAD + 1];
        let fetch = |w: &Welder, n: usize, slot: &mut [Vector3<f64>; 4]| {
            panel_points(n, slot);
            for p in &slot[..per_panel] {
                w.prefetch(p);
            }
        };
        for n in from..(from + LOOK_AHEAD).min(to) {
            fetch(&w, n, &mut ahead[n % (LOOK_AHEAD + 1)]);
        }
        for n in from..to {
            if n + LOOK_AHEAD < to {
                let next = (n + LOOK_AHEAD) % (LOOK_AHEAD + 1);
                fetch(&w, n + LOOK_AHEAD, &mut ahead[next]);
            }
            w.face(&ahead[n % (LOOK_AHEAD + 1)][..per_panel]);
        }
        w
    };
    let mid = total / 2;
    let (mut first, second) = if total >= 4096 {
        rayon::join(
            || weld_range(0, mid, total),
            || weld_range(mid, total, total - mid),
        )
    } else {
        (weld_range(0, total, total), weld_range(total, total, 0))
    };
    // The second half's vertices, in order, into the first's numbering: those
    // the first half has take its numbers (looked up on both cores), the others
    // new numbers after its own, in order.
    let found = numbers_in(&first, &second.vertices);
    // Beyond 2^31 vertices the mesh is refused below.
    let renumber = renumber_onto(&found, &second.vertices, &mut first.vertices);
    if first.vertices.len() >= MAX_VERTICES {
        return Err(InputError::new(
            path,
            format!("more than {MAX_VERTICES} vertices"),
        ));
    }
    let Welder {
        vertices,
        mut offsets,
        mut indices,
        table,
        ..
    } = first;
    drop(table);
    let base = indices.len() as u32;
    indices.extend(second.indices.iter().map(|&i| renumber[i as usize]));
    offsets.extend(second.offsets[1..].iter().map(|&o| o + base));
    if offsets.len() == 1 {
        return Err(InputError::new(
            path,
            "no panel with three distinct vertices",
        ));
    }
    Ok(Mesh::from_flat(vertices, offsets, indices))
}
