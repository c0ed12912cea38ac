//! Hull meshes: WAMIT low-order `.gdf`, STL (ASCII or binary) and NEMOH's `.dat`
//! ([`parse_nemoh_dat`]), read in the z-up
//! convention of WAMIT and most CAD programs (x forward, y to port, z up, origin at
//! CO on the still waterline) and turned into BODY axes (x, −y, −z), a rotation
//! that keeps the outward normals outward.
//!
//! Every format is read in two halves at once, a few MiB at a time, each half
//! welded by exact coordinates as it is parsed (`exact_weld`), so neither the
//! file nor its coordinates are held whole; the result is the tolerance weld's
//! (`weld`). No allocation per panel; the mesh's edge topology is then found
//! once, by a counting sort of its edges.
//!
//! An ASCII STL tetrahedron, z up as CAD writes it: welded into 4 vertices and 4
//! faces, closed, and in BODY axes (y and z turned over):
//!
//! ```
//! use hydro::input::mesh_file::parse_stl;
//! use std::path::Path;
//!
//! let facet = |a: &str, b: &str, c: &str| {
//!     format!("facet normal 0 0 0\n outer loop\n  vertex {a}\n  vertex {b}\n  vertex {c}\n endloop\nendfacet\n")
//! };
//! let (o, x, y, z) = ("0 0 0", "1 0 0", "0 1 0", "0 0 1");
//! let text = format!(
//!     "solid t\n{}{}{}{}endsolid t\n",
//!     facet(o, y, x), facet(o, x, z), facet(o, z, y), facet(x, y, z)
//! );
//! let mesh = parse_stl(Path::new("t.stl"), text.as_bytes()).unwrap();
//! assert_eq!((mesh.vertices.len(), mesh.faces().count()), (4, 4));
//! assert!(mesh.is_closed());
//! assert!(mesh.vertices.iter().any(|v| v.z == -1.0 && v.x == 0.0));
//! ```

mod exact_weld;
mod gdf;
mod nemoh_dat;
mod stl;
mod weld;

pub use gdf::parse_gdf;
pub use nemoh_dat::parse_nemoh_dat;
pub use stl::parse_stl;

use super::InputError;
#[cfg(not(unix))]
use super::file_access::read_bytes;
use super::file_access::{SizeLimit, open_regular};
use crate::physics::mesh::Mesh;
use std::path::Path;

/// Where a file's bytes come from: read at an offset, so that two threads can
/// read its two halves at once.
trait ReadAt: Sync {
    fn read_at(&self, buf: &mut [u8], offset: u64) -> std::io::Result<usize>;
}

impl ReadAt for [u8] {
    fn read_at(&self, buf: &mut [u8], offset: u64) -> std::io::Result<usize> {
        let from = (offset as usize).min(self.len());
        let n = buf.len().min(self.len() - from);
        buf[..n].copy_from_slice(&self[from..from + n]);
        Ok(n)
    }
}

#[cfg(unix)]
impl ReadAt for std::fs::File {
    fn read_at(&self, buf: &mut [u8], offset: u64) -> std::io::Result<usize> {
        std::os::unix::fs::FileExt::read_at(self, buf, offset)
    }
}

/// Memory a mesh takes at most while it is read, welded and measured, a
/// corner point (a 2-million-triangle STL peaked at 36 bytes a point, 218 MB).
const PEAK_BYTES_PER_POINT: usize = 64;

/// Refuses up front, naming the file, a mesh of `points` corner points that
/// the machine cannot hold: the memory is asked for fallibly (and given back)
/// before any is used, so that a lack of it is exit 2, not an abort halfway.
fn ensure_room(path: &Path, points: usize) -> Result<(), InputError> {
    let refuse = |bytes: f64| {
        InputError::new(
            path,
            format!(
                "a mesh of {points} corner points needs about {:.1} GB of memory, which this machine does not give",
                bytes / 1e9
            ),
        )
    };
    let bytes = points
        .checked_mul(PEAK_BYTES_PER_POINT)
        .ok_or_else(|| refuse(points as f64 * PEAK_BYTES_PER_POINT as f64))?;
    let mut probe: Vec<u8> = Vec::new();
    probe
        .try_reserve_exact(bytes)
        .map_err(|_| refuse(bytes as f64))
}

fn cannot_read(path: &Path, e: std::io::Error) -> InputError {
    InputError::new(path, format!("cannot read file: {e}"))
}

/// Reads `len` bytes at `offset` (fewer at the end of the file) onto `buf`.
fn read_onto(
    path: &Path,
    source: &(impl ReadAt + ?Sized),
    buf: &mut Vec<u8>,
    offset: u64,
    len: usize,
) -> Result<usize, InputError> {
    let start = buf.len();
    buf.resize(start + len, 0);
    let mut got = 0;
    while got < len {
        match source.read_at(&mut buf[start + got..], offset + got as u64) {
            Ok(0) => break,
            Ok(n) => got += n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(cannot_read(path, e)),
        }
    }
    buf.truncate(start + got);
    Ok(got)
}

/// Where a file may be split in two halves near `at`: the offset just after
/// the first line, of those ending within 64 KiB of it, that `split_after`
/// takes (given the line, or `None` for the first, which began before `at`).
fn split_near(
    path: &Path,
    source: &(impl ReadAt + ?Sized),
    at: u64,
    split_after: impl Fn(Option<&[u8]>) -> bool,
) -> Result<Option<u64>, InputError> {
    let mut window = Vec::new();
    read_onto(path, source, &mut window, at, 64 << 10)?;
    let mut start = None;
    let mut from = 0;
    while let Some(k) = window[from..].iter().position(|&b| b == b'\n') {
        let line = start.map(|s: usize| &window[s..from + k]);
        from += k + 1;
        if split_after(line) {
            return Ok(Some(at + from as u64));
        }
        start = Some(from);
    }
    Ok(None)
}

/// Reads a mesh file, the extension (`.gdf`, `.stl` or `.dat`) deciding the format,
/// welded as it is read.
pub fn read_mesh(path: &Path) -> Result<Mesh, InputError> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .as_deref()
    {
        #[cfg(unix)]
        Some("gdf") => {
            let (file, length) = open_regular(path, SizeLimit::Mesh)?;
            gdf::read_gdf(path, &file, length)
        }
        #[cfg(not(unix))]
        Some("gdf") => {
            let bytes = read_bytes(path, SizeLimit::Mesh)?;
            gdf::read_gdf(path, bytes.as_slice(), bytes.len() as u64)
        }
        #[cfg(unix)]
        Some("stl") => {
            let (file, length) = open_regular(path, SizeLimit::Mesh)?;
            let mut head = Vec::new();
            read_onto(path, &file, &mut head, 0, 84)?;
            match stl::binary_triangles(&head, length) {
                Some(n) => stl::read_binary_stl(path, &file, n),
                None => stl::read_ascii_stl(path, &file, length),
            }
        }
        #[cfg(not(unix))]
        Some("stl") => parse_stl(path, &read_bytes(path, SizeLimit::Mesh)?),
        Some("dat") => parse_nemoh_dat(
            path,
            &super::file_access::read_regular(path, SizeLimit::Mesh)?,
        ),
        other => Err(InputError::new(
            path,
            format!(
                "unknown mesh extension '{}': expected .gdf, .stl or NEMOH's .dat",
                other.unwrap_or("")
            ),
        )),
    }
}
