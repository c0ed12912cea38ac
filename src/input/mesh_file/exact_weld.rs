//! A weld by exact coordinates, built while a file is still being parsed.
//!
//! The tolerance weld of [`super::weld`] needs the largest coordinate before
//! it can place the first point in its grid, so a reader using it must hold
//! every coordinate until the file has been read. Welding by the exact values
//! instead needs nothing in advance: each half of a file is welded as it is
//! parsed, and only vertex numbers are kept. Points with equal values fall in
//! the same grid cell, so the tolerance weld can only join further what the
//! exact weld has joined; when the grid keeps every exact vertex in its own
//! cell (checked at the end), the two welds give the same mesh, numbering and
//! faces. When it does not, or the file asks for mirror copies, the tolerance
//! weld runs over the points rebuilt from the exact one: the same mesh again.

use super::InputError;
use super::weld::{EMPTY, cell, cell_hash, face_vertices, prefetch, renumber_onto, weld};
use crate::physics::mesh::{MAX_VERTICES, Mesh};
use nalgebra::Vector3;
use rayon::prelude::*;
use std::path::Path;

/// The bits a point is welded by: −0 and +0 are one value.
#[inline]
fn key(p: &Vector3<f64>) -> [u64; 3] {
    [p.x, p.y, p.z].map(|c| (c + 0.0).to_bits())
}

#[inline]
fn key_hash(k: &[u64; 3]) -> u64 {
    (k[0].wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ k[1].rotate_left(21).wrapping_mul(0xC2B2_AE3D_27D4_EB4F)
        ^ k[2].rotate_left(42).wrapping_mul(0x1656_67B1_9E37_79F9))
    .rotate_left(29)
    .wrapping_mul(0xD6E8_FEB8_6659_FD93)
}

/// An open-addressing table from a point's hash to its vertex number, linear
/// probing at a load of at most ½. An entry is 8 bytes: 32 bits of the hash
/// (the others place it) and the number; a match is confirmed against the
/// vertex itself, so the table never joins two points that merely share bits
/// of a hash.
struct PointTable {
    entries: Vec<(u32, u32)>,
    mask: usize,
    len: usize,
}

impl PointTable {
    fn with_capacity(n: usize) -> Self {
        let slots = (2 * n.max(8)).next_power_of_two();
        PointTable {
            entries: vec![(0, EMPTY); slots],
            mask: slots - 1,
            len: 0,
        }
    }
    #[inline]
    fn slot(&self, hash: u64) -> usize {
        hash as usize & self.mask
    }
    /// Makes room for one more entry (call before the `find` that precedes
    /// an `insert_at`); `hash_of` gives a stored number's hash again.
    fn reserve_one(&mut self, hash_of: impl Fn(u32) -> u64) {
        if 2 * (self.len + 1) > self.entries.len() {
            let old = std::mem::take(&mut self.entries);
            *self = PointTable::with_capacity(old.len());
            for (_, value) in old.into_iter().filter(|e| e.1 != EMPTY) {
                let hash = hash_of(value);
                if let Err(slot) = self.find(hash, |_| false) {
                    self.insert_at(slot, hash, value);
                }
            }
        }
    }
    /// The number stored for the point of `hash` that `same` confirms, or the
    /// empty slot where it would go.
    #[inline]
    fn find(&self, hash: u64, same: impl Fn(u32) -> bool) -> Result<u32, usize> {
        let fragment = (hash >> 32) as u32;
        let mut slot = self.slot(hash);
        loop {
            let e = self.entries[slot];
            if e.1 == EMPTY {
                return Err(slot);
            }
            if e.0 == fragment && same(e.1) {
                return Ok(e.1);
            }
            slot = (slot + 1) & self.mask;
        }
    }
    fn insert_at(&mut self, slot: usize, hash: u64, value: u32) {
        self.entries[slot] = ((hash >> 32) as u32, value);
        self.len += 1;
    }
    fn prefetch(&self, hash: u64) {
        prefetch(&self.entries[self.slot(hash)]);
    }
}

/// Entries of the direct-mapped cache in front of the table (a power of two,
/// 512 KiB): panels listed in order share their vertices with panels shortly
/// before them, and the cache spares those lookups a trip to the large table.
/// It holds whole keys, so a hit reads nothing else.
const CACHE: usize = 16384;

/// Points looked ahead: their table slots are fetched while the points before
/// them are welded, so the table's cache misses overlap.
const LOOK_AHEAD: usize = 48;

/// The exact weld of one stretch of a point stream (file axes).
pub(super) struct ExactWelder {
    table: PointTable,
    cache: Vec<([u64; 3], u32)>,
    /// The distinct points, in order of first appearance.
    vertices: Vec<Vector3<f64>>,
    /// The vertex number of every point of the stream.
    ids: Vec<u32>,
    /// Scratch: the keys and hashes of a batch.
    keys: Vec<([u64; 3], u64)>,
}

impl ExactWelder {
    /// A welder whose table is sized for `distinct` vertices, with room for
    /// `vertices` vertices and `points` points in all (stretches joined on
    /// after it with [`ExactWelder::then`] included: reserving is free until
    /// written, where growing would copy).
    pub(super) fn new(distinct: usize, vertices: usize, points: usize) -> Self {
        ExactWelder {
            table: PointTable::with_capacity(distinct + 16),
            // NaN bits: no finite coordinate's key.
            cache: vec![([u64::MAX; 3], EMPTY); CACHE],
            vertices: Vec::with_capacity(vertices + 16),
            ids: Vec::with_capacity(points),
            keys: Vec::new(),
        }
    }

    /// The points welded so far.
    pub(super) fn points(&self) -> usize {
        self.ids.len()
    }

    /// Welds the points of `coordinates` (3 numbers a point, in order).
    pub(super) fn add(&mut self, coordinates: &[f64]) {
        // A batch's keys stay in the nearest caches.
        for batch in coordinates.chunks(3 * 512) {
            self.add_batch(batch);
        }
    }

    fn add_batch(&mut self, coordinates: &[f64]) {
        let ExactWelder {
            table,
            cache,
            vertices,
            ids,
            keys,
        } = self;
        keys.clear();
        keys.extend(coordinates.chunks_exact(3).map(|p| {
            let k = key(&Vector3::new(p[0], p[1], p[2]));
            (k, key_hash(&k))
        }));
        let line = |h: u64| (h >> (64 - CACHE.trailing_zeros())) as usize;
        for j in 0..keys.len() {
            if let Some((k, h)) = keys.get(j + LOOK_AHEAD)
                && cache[line(*h)].0 != *k
            {
                table.prefetch(*h);
            }
            let (k, h) = keys[j];
            let (cached, id) = cache[line(h)];
            let id = if cached == k {
                id
            } else {
                table.reserve_one(|id| key_hash(&key(&vertices[id as usize])));
                let id = match table.find(h, |id| key(&vertices[id as usize]) == k) {
                    Ok(id) => id,
                    Err(slot) => {
                        vertices.push(Vector3::new(
                            coordinates[3 * j],
                            coordinates[3 * j + 1],
                            coordinates[3 * j + 2],
                        ));
                        // Beyond 2^31 the mesh is refused (MAX_VERTICES).
                        let id = (vertices.len() - 1).min(EMPTY as usize - 1) as u32;
                        table.insert_at(slot, h, id);
                        id
                    }
                };
                cache[line(h)] = (k, id);
                id
            };
            ids.push(id);
        }
    }

    /// The weld without its last `dropped` points (and the vertices only they
    /// had: numbered by first appearance, those are the last), `None` if the
    /// weld is left without a point.
    pub(super) fn keep_points(mut self, dropped: usize) -> Option<ExactWelder> {
        let kept = self.ids.len().checked_sub(dropped)?;
        self.ids.truncate(kept);
        let used = self.ids.iter().max().map_or(0, |&m| m as usize + 1);
        self.vertices.truncate(used);
        (kept > 0).then_some(self)
    }

    /// This stretch followed by `next` (welded apart) as one exact weld: `next`'s
    /// first `points` points, its vertices numbered on after this one's in
    /// their order of first appearance, those this stretch has taking its
    /// numbers: the numbering one welder over both would give.
    pub(super) fn then(mut self, mut next: ExactWelder, points: usize) -> ExactWelder {
        next.ids.truncate(points);
        let used = next.ids.iter().max().map_or(0, |&m| m as usize + 1);
        next.vertices.truncate(used);
        let table = &self.table;
        let vertices = &self.vertices;
        let found: Vec<u32> = next
            .vertices
            .par_chunks(4096)
            .flat_map_iter(|chunk| {
                let keys: Vec<([u64; 3], u64)> = chunk
                    .iter()
                    .map(|v| {
                        let k = key(v);
                        (k, key_hash(&k))
                    })
                    .collect();
                (0..keys.len()).map(move |j| {
                    if let Some(&(_, ahead)) = keys.get(j + LOOK_AHEAD) {
                        table.prefetch(ahead);
                    }
                    let (k, h) = keys[j];
                    table
                        .find(h, |id| key(&vertices[id as usize]) == k)
                        .unwrap_or(EMPTY)
                })
            })
            .collect();
        let renumber = renumber_onto(&found, &next.vertices, &mut self.vertices);
        // The table no longer covers every vertex: it is not used again.
        self.table = PointTable::with_capacity(0);
        self.ids
            .extend(next.ids.iter().map(|&i| renumber[i as usize]));
        self
    }

    /// The mesh (BODY axes) of the stream's panels, `per_panel` points each,
    /// `mirrors` as for [`weld`]: the mesh the tolerance weld gives.
    pub(super) fn into_mesh(
        self,
        path: &Path,
        per_panel: usize,
        mirrors: &[usize],
    ) -> Result<Mesh, InputError> {
        let ExactWelder {
            mut vertices,
            mut ids,
            ..
        } = self;
        if vertices.len() >= MAX_VERTICES {
            return Err(InputError::new(
                path,
                format!("more than {MAX_VERTICES} vertices"),
            ));
        }
        let size = vertices
            .par_iter()
            .map(|p| p.iter().fold(0.0f64, |m, c| m.max(c.abs())))
            .reduce(|| 0.0, f64::max);
        if size == 0.0 {
            return Err(InputError::new(path, "all vertices are at the origin"));
        }
        let panels = ids.len() / per_panel;
        if !mirrors.is_empty() || !cells_distinct(&vertices, 1.0 / (1e-9 * size)) {
            let point = |k: usize, v: usize| {
                let p = vertices[ids[per_panel * k + v] as usize];
                [p.x, p.y, p.z]
            };
            return weld(path, panels, per_panel, &point, size, mirrors);
        }
        // The faces written over the points' numbers, each half of the panels
        // on its own core, the second half's then moved up behind the first's.
        let mid = per_panel * (panels / 2);
        let (head, tail) = ids.split_at_mut(mid);
        let mut offsets = Vec::with_capacity(panels + 1);
        offsets.push(0);
        let (head_len, (tail_ends, tail_len)) = if panels >= 1 << 15 {
            rayon::join(
                || compact_faces(head, per_panel, &mut offsets),
                || {
                    let mut ends = Vec::with_capacity(panels - panels / 2);
                    let len = compact_faces(tail, per_panel, &mut ends);
                    (ends, len)
                },
            )
        } else {
            let head_len = compact_faces(head, per_panel, &mut offsets);
            let mut ends = Vec::new();
            let tail_len = compact_faces(tail, per_panel, &mut ends);
            (head_len, (ends, tail_len))
        };
        ids.copy_within(mid..mid + tail_len, head_len);
        ids.truncate(head_len + tail_len);
        offsets.extend(tail_ends.iter().map(|&e| e + head_len as u32));
        if offsets.len() == 1 {
            return Err(InputError::new(
                path,
                "no panel with three distinct vertices",
            ));
        }
        // BODY axes (x, −y, −z), in place.
        vertices.par_iter_mut().with_min_len(1 << 15).for_each(|v| {
            v.y = -v.y;
            v.z = -v.z;
        });
        Ok(Mesh::from_flat(vertices, offsets, ids))
    }
}

/// Writes the faces of `ids` (`per_panel` numbers a panel, kept by
/// [`face_vertices`]) over `ids` itself from its start, appending where each
/// ends to `ends`; returns the numbers written.
fn compact_faces(ids: &mut [u32], per_panel: usize, ends: &mut Vec<u32>) -> usize {
    let mut written = 0;
    for k in 0..ids.len() / per_panel {
        // A face never has more numbers than its panel: writing stays behind reading.
        let (kept, len) = face_vertices(&ids[per_panel * k..per_panel * (k + 1)]);
        if len > 0 {
            ids[written..written + len].copy_from_slice(&kept[..len]);
            written += len;
            ends.push(written as u32);
        }
    }
    written
}

/// Whether every vertex lies in a grid cell of its own (cells of side
/// 1/`inverse_tolerance`): then the tolerance weld joins no two of them.
/// The cells are split between the two cores by a bit of their hash; each
/// side's set holds 8-byte entries (32 bits of the hash and the vertex
/// number, its cell recomputed when the hash bits match).
fn cells_distinct(vertices: &[Vector3<f64>], inverse_tolerance: f64) -> bool {
    let n = vertices.len();
    let cell_of = |j: usize| {
        let v = &vertices[j];
        cell([v.x, v.y, v.z], inverse_tolerance)
    };
    let hashes: Vec<u64> = (0..n)
        .into_par_iter()
        .with_min_len(1 << 15)
        .map(|j| cell_hash(&cell_of(j)))
        .collect();
    let side = |half: u64| -> bool {
        // More slots than vertices: one is always empty.
        let slots = (n + 64).next_power_of_two();
        let mask = slots - 1;
        let mut entries = vec![0u64; slots];
        for (j, &h) in hashes.iter().enumerate() {
            if let Some(&ahead) = hashes.get(j + LOOK_AHEAD)
                && ahead >> 63 == half
            {
                prefetch(&entries[ahead as usize & mask]);
            }
            if h >> 63 != half {
                continue;
            }
            let fragment = h >> 32;
            let mut slot = h as usize & mask;
            while entries[slot] != 0 {
                let e = entries[slot];
                if e >> 32 == fragment && cell_of((e & 0xFFFF_FFFF) as usize - 1) == cell_of(j) {
                    return false;
                }
                slot = (slot + 1) & mask;
            }
            entries[slot] = fragment << 32 | (j as u64 + 1);
        }
        true
    };
    if n < 1 << 15 {
        side(0) && side(1)
    } else {
        let (a, b) = rayon::join(|| side(0), || side(1));
        a && b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn welder_over(points: &[[f64; 3]]) -> ExactWelder {
        let mut w = ExactWelder::new(4, 4, points.len());
        let flat: Vec<f64> = points.iter().flatten().copied().collect();
        // In two batches, so the state carried between them counts.
        let cut = 3 * (points.len() / 2);
        w.add(&flat[..cut]);
        w.add(&flat[cut..]);
        w
    }

    #[test]
    fn equal_values_share_a_number_and_signed_zeros_are_one() {
        let w = welder_over(&[[1.0, 0.0, 2.0], [1.0, -0.0, 2.0], [1.0, 1e-300, 2.0]]);
        assert_eq!(w.ids, vec![0, 0, 1]);
        assert_eq!(w.vertices.len(), 2);
    }

    #[test]
    fn a_stream_welded_in_two_stretches_numbers_as_one_welder() {
        let pts: Vec<[f64; 3]> = (0..5000)
            .map(|k| [((k * 7919) % 613) as f64, (k % 3) as f64, 0.5])
            .collect();
        let whole = welder_over(&pts);
        let cut = 2222;
        let joined = welder_over(&pts[..cut]).then(welder_over(&pts[cut..]), pts.len() - cut);
        assert_eq!(joined.ids, whole.ids);
        assert_eq!(joined.vertices, whole.vertices);
        // Keeping fewer points of the second stretch drops the vertices only
        // the dropped points had.
        let part = welder_over(&pts[..cut]).then(welder_over(&pts[cut..]), 10);
        assert_eq!(part.ids, whole.ids[..cut + 10]);
        assert_eq!(part.vertices, whole.vertices[..part.vertices.len()]);
        let used = *part.ids.iter().max().unwrap() as usize + 1;
        assert_eq!(part.vertices.len(), used);
    }

    #[test]
    fn cells_shared_only_by_nearly_equal_points() {
        let p = Vector3::new(1.0, 2.0, 3.0);
        let apart = [p, p + Vector3::new(1e-6, 0.0, 0.0)];
        assert!(cells_distinct(&apart, 1.0 / 3e-9));
        let near = [p, p + Vector3::new(1e-12, 0.0, 0.0)];
        assert!(!cells_distinct(&near, 1.0 / 3e-9));
        // Many vertices, on both cores, one pair near: found wherever it is.
        let grid: Vec<Vector3<f64>> = (0..40_000)
            .map(|k| Vector3::new((k % 200) as f64, (k / 200) as f64, 0.25))
            .collect();
        assert!(cells_distinct(&grid, 1.0 / 1e-7));
        for at in [1, 20_000, 39_999] {
            let mut g = grid.clone();
            g.push(grid[at] + Vector3::new(0.0, 1e-9, 0.0));
            assert!(!cells_distinct(&g, 1.0 / 1e-7), "{at}");
        }
    }

    #[test]
    fn faces_written_in_place_equal_faces_appended() {
        // Panels of 4 numbers from few vertices: many repeats and drops.
        let ids: Vec<u32> = (0..4000u32)
            .map(|k| ((k * 2654435761u32) >> 7) % 5)
            .collect();
        let mut appended = Vec::new();
        let mut appended_ends = Vec::new();
        for panel in ids.chunks_exact(4) {
            let (kept, len) = face_vertices(panel);
            appended.extend_from_slice(&kept[..len]);
            if len > 0 {
                appended_ends.push(appended.len() as u32);
            }
        }
        assert!(appended_ends.len() > 100 && appended_ends.len() < 1000);
        let mut in_place = ids.clone();
        let mut ends = Vec::new();
        let len = compact_faces(&mut in_place, 4, &mut ends);
        assert_eq!(&in_place[..len], &appended[..]);
        assert_eq!(ends, appended_ends);
    }
}
