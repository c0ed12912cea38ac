//! Hull meshes: WAMIT low-order `.gdf` and STL (ASCII or binary), read in the z-up
//! convention of WAMIT and most CAD programs (x forward, y to port, z up, origin at
//! CO on the still waterline) and turned into BODY axes (x, −y, −z), a rotation
//! that keeps the outward normals outward.
//!
//! Each reader parses straight into flat arrays (no allocation per panel) and
//! welds vertices through one hash table (`weld`); the mesh's edge topology is
//! then found once, by a counting sort of its edges.

mod gdf;
mod stl;
mod weld;

pub use gdf::parse_gdf;
pub use stl::parse_stl;

use super::InputError;
use crate::physics::mesh::Mesh;
use std::path::Path;

/// A whole file; a large one read in two halves at once (on Unix), so the
/// kernel's copy and the page faults of the buffer are shared by both cores.
fn read_whole(path: &Path) -> std::io::Result<Vec<u8>> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileExt;
        let file = std::fs::File::open(path)?;
        let length = file.metadata()?.len() as usize;
        if length >= 8 << 20 {
            let mut bytes = vec![0u8; length];
            let (head, tail) = bytes.split_at_mut(length / 2);
            let (a, b) = rayon::join(
                || file.read_exact_at(head, 0),
                || file.read_exact_at(tail, (length / 2) as u64),
            );
            a?;
            b?;
            return Ok(bytes);
        }
    }
    std::fs::read(path)
}

/// Reads a mesh file, the extension (`.gdf` or `.stl`) deciding the format. A
/// GDF is parsed as it is read; an STL is read in one go.
pub fn read_mesh(path: &Path) -> Result<Mesh, InputError> {
    let cannot = |e: std::io::Error| InputError::new(path, format!("cannot read file: {e}"));
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .as_deref()
    {
        Some("gdf") => {
            let file = std::fs::File::open(path).map_err(cannot)?;
            let length = file.metadata().map_or(0, |m| m.len()) as usize;
            gdf::read_gdf_stream(path, file, length)
        }
        Some("stl") => parse_stl(path, &read_whole(path).map_err(cannot)?),
        other => Err(InputError::new(
            path,
            format!(
                "unknown mesh extension '{}': expected .gdf or .stl",
                other.unwrap_or("")
            ),
        )),
    }
}
