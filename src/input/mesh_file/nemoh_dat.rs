//! NEMOH's mesh format (`.dat`, the mesh a NEMOH or Capytaine run reads):
//! a header `2 ISYM` (ISYM = 1: the half y ≥ 0 of a hull symmetric about
//! its centreline is given), then one line `ID X Y Z` a node (file axes, z
//! up, origin on the waterline), closed by a line whose ID is 0, then one
//! line `N1 N2 N3 N4` a panel (a triangle repeats a node), closed by
//! `0 0 0 0` or the end of the file. The panels are welded as every mesh
//! format is ([`super::weld`]), the mirrored half's order reversed.
//!
//! A unit square panel on the bottom of the sea, 2 m down:
//!
//! ```
//! use hydro::input::mesh_file::parse_nemoh_dat;
//! use std::path::Path;
//!
//! let text = "2 0\n1 0 0 -2\n2 1 0 -2\n3 1 1 -2\n4 0 1 -2\n0 0 0 0\n1 2 3 4\n0 0 0 0\n";
//! let mesh = parse_nemoh_dat(Path::new("plate.dat"), text.as_bytes()).unwrap();
//! assert_eq!((mesh.vertices.len(), mesh.faces().count()), (4, 1));
//! assert!(mesh.vertices.iter().all(|v| v.z == 2.0)); // BODY z is down
//! ```

use super::weld::weld;
use crate::input::{InputError, finite_number};
use crate::physics::mesh::Mesh;
use std::collections::HashMap;
use std::path::Path;

/// A line as an error quotes it: its first 60 characters.
fn shown(line: &str) -> String {
    line.chars().take(60).collect()
}

/// A line's words.
fn words(line: &str) -> Vec<&str> {
    line.split_whitespace().collect()
}

/// A node's ID → its place in the list of points.
type NodeIds = HashMap<usize, usize>;

/// Whole numbers as NEMOH writes its IDs.
fn whole(t: &str) -> Option<usize> {
    t.parse::<usize>().ok()
}

/// The mesh of a NEMOH `.dat` file's bytes: see the module's text.
pub fn parse_nemoh_dat(path: &Path, bytes: &[u8]) -> Result<Mesh, InputError> {
    let text =
        std::str::from_utf8(bytes).map_err(|e| InputError::new(path, format!("not text: {e}")))?;
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(k, l)| (k + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty());
    let mirrors = read_header(path, &mut lines)?;
    let (ids, nodes) = read_nodes(path, &mut lines)?;
    let panels = read_panels(path, lines, &ids)?;
    super::ensure_room(path, (4 * panels.len()) << mirrors.len())?;
    let size = nodes
        .iter()
        .flat_map(|p| p.iter())
        .fold(0.0f64, |m, c| m.max(c.abs()));
    let point = |k: usize, v: usize| nodes[panels[k][v]];
    weld(path, panels.len(), 4, &point, size, &mirrors)
}

/// `2 ISYM`: the mirror planes it asks for (y = 0 when ISYM = 1).
fn read_header<'a>(
    path: &Path,
    lines: &mut impl Iterator<Item = (usize, &'a str)>,
) -> Result<Vec<usize>, InputError> {
    let (at, header) = lines
        .next()
        .ok_or_else(|| InputError::new(path, "empty file: expected the header `2 ISYM`"))?;
    match words(header)[..] {
        ["2", "0", ..] => Ok(Vec::new()),
        ["2", "1", ..] => Ok(vec![1usize]),
        _ => Err(InputError::new(
            path,
            format!(
                "expected NEMOH's header `2 ISYM` (ISYM 0 or 1), got '{}'",
                shown(header)
            ),
        )
        .at_line(at)),
    }
}

/// The nodes up to the line whose ID is 0: each ID's place, and the points.
fn read_nodes<'a>(
    path: &Path,
    lines: &mut impl Iterator<Item = (usize, &'a str)>,
) -> Result<(NodeIds, Vec<[f64; 3]>), InputError> {
    let mut ids = NodeIds::new();
    let mut nodes: Vec<[f64; 3]> = Vec::new();
    for (at, line) in lines {
        let w = words(line);
        let id = w.first().and_then(|t| whole(t));
        if id == Some(0) {
            return Ok((ids, nodes));
        }
        let point: Option<Vec<f64>> = w
            .get(1..4)
            .map(|c| c.iter().map(|t| finite_number(t.as_bytes())).collect())
            .unwrap_or(None);
        let (Some(id), Some(p), 4) = (id, point, w.len()) else {
            return Err(InputError::new(
                path,
                format!(
                    "expected a node `ID X Y Z` (a whole ID and three finite numbers) or `0 0. 0. 0.` closing the nodes, got '{}'",
                    shown(line)
                ),
            )
            .at_line(at));
        };
        if ids.insert(id, nodes.len()).is_some() {
            return Err(InputError::new(path, format!("node {id} given twice")).at_line(at));
        }
        nodes.push([p[0], p[1], p[2]]);
    }
    Err(InputError::new(
        path,
        "file ends in its nodes: expected `0 0. 0. 0.` and then the panels",
    ))
}

/// The panels up to `0 0 0 0` or the end, as the nodes' places.
fn read_panels<'a>(
    path: &Path,
    lines: impl Iterator<Item = (usize, &'a str)>,
    ids: &NodeIds,
) -> Result<Vec<[usize; 4]>, InputError> {
    let mut panels: Vec<[usize; 4]> = Vec::new();
    for (at, line) in lines {
        let corners: Option<Vec<usize>> = words(line).iter().map(|t| whole(t)).collect();
        let Some(corners) = corners.filter(|c| c.len() == 4) else {
            return Err(InputError::new(
                path,
                format!(
                    "expected a panel `N1 N2 N3 N4` of four node IDs, got '{}'",
                    shown(line)
                ),
            )
            .at_line(at));
        };
        if corners.iter().all(|&c| c == 0) {
            break;
        }
        let mut panel = [0; 4];
        for (slot, id) in panel.iter_mut().zip(&corners) {
            *slot = *ids.get(id).ok_or_else(|| {
                InputError::new(path, format!("panel names node {id}, which is not given"))
                    .at_line(at)
            })?;
        }
        panels.push(panel);
    }
    if panels.is_empty() {
        return Err(InputError::new(
            path,
            "no panels: expected `N1 N2 N3 N4` lines after the nodes",
        ));
    }
    Ok(panels)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_half_box_mirrored_is_the_whole_open_box() {
        // The half y ≥ 0 of a box 2 × 2 × 1 deep, open at the waterline:
        // its bottom half, two end halves and one side.
        let text = "2 1\n\
            1 -1 0 -1\n2 1 0 -1\n3 1 1 -1\n4 -1 1 -1\n\
            5 -1 0 0\n6 1 0 0\n7 1 1 0\n8 -1 1 0\n0 0 0 0\n\
            1 4 3 2\n4 8 7 3\n1 5 8 4\n2 3 7 6\n0 0 0 0\n";
        let mesh = parse_nemoh_dat(Path::new("box.dat"), text.as_bytes()).unwrap();
        assert_eq!(mesh.faces().count(), 8);
        assert_eq!(mesh.vertices.len(), 12);
        assert!(
            mesh.vertices.iter().any(|v| v.y == 1.0) && mesh.vertices.iter().any(|v| v.y == -1.0)
        );
    }

    #[test]
    fn bad_lines_are_named() {
        let cases = [
            ("3 0\n", "header", 1),
            ("2 0\n1 0 0 x\n", "node", 2),
            ("2 0\n1 0 0 0\n", "ends in its nodes", 0),
            ("2 0\n1 0 0 0\n0 0 0 0\n1 2 3\n", "four node IDs", 4),
            ("2 0\n1 0 0 0\n0 0 0 0\n1 1 1 9\n", "node 9", 4),
            ("2 0\n1 0 0 0\n1 1 0 0\n", "twice", 3),
        ];
        for (text, says, line) in cases {
            let e = parse_nemoh_dat(Path::new("m.dat"), text.as_bytes()).unwrap_err();
            assert!(e.message.contains(says), "{text:?}: {}", e.message);
            assert_eq!(e.line.unwrap_or(0), line, "{text:?}");
        }
    }
}
