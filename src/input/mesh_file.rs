//! Hull meshes: WAMIT low-order `.gdf` and STL (ASCII or binary), read in the z-up
//! convention of WAMIT and most CAD programs (x forward, y to port, z up, origin at
//! CO on the still waterline) and turned into BODY axes (x, −y, −z), a rotation
//! that keeps the outward normals outward.

use super::InputError;
use crate::physics::mesh::Mesh;
use nalgebra::Vector3;
use std::collections::HashMap;
use std::path::Path;

/// Joins vertices closer than a tolerance (GDF and STL list every panel's
/// vertices apart) and drops repeated vertices within a face (WAMIT writes
/// triangles as quadrilaterals with a repeated vertex).
struct Welder {
    tolerance: f64,
    index: HashMap<(i64, i64, i64), usize>,
    vertices: Vec<Vector3<f64>>,
}

impl Welder {
    fn new(tolerance: f64) -> Self {
        Welder {
            tolerance,
            index: HashMap::new(),
            vertices: Vec::new(),
        }
    }
    fn add(&mut self, p: Vector3<f64>) -> usize {
        let key = (
            (p.x / self.tolerance).round() as i64,
            (p.y / self.tolerance).round() as i64,
            (p.z / self.tolerance).round() as i64,
        );
        *self.index.entry(key).or_insert_with(|| {
            self.vertices.push(p);
            self.vertices.len() - 1
        })
    }
    fn face(&mut self, points: &[Vector3<f64>]) -> Option<Vec<usize>> {
        let mut f: Vec<usize> = Vec::with_capacity(points.len());
        for p in points {
            let i = self.add(*p);
            if f.last() != Some(&i) {
                f.push(i);
            }
        }
        while f.len() > 1 && f.first() == f.last() {
            f.pop();
        }
        (f.len() >= 3).then_some(f)
    }
}

fn to_body(p: Vector3<f64>) -> Vector3<f64> {
    Vector3::new(p.x, -p.y, -p.z)
}

fn weld(path: &Path, panels: Vec<Vec<Vector3<f64>>>) -> Result<Mesh, InputError> {
    let size = panels.iter().flatten().fold(0.0f64, |m, p| m.max(p.amax()));
    if size == 0.0 {
        return Err(InputError::new(path, "all vertices are at the origin"));
    }
    let mut w = Welder::new(1e-9 * size);
    let mut faces = Vec::with_capacity(panels.len());
    for panel in &panels {
        let body: Vec<Vector3<f64>> = panel.iter().map(|&p| to_body(p)).collect();
        if let Some(f) = w.face(&body) {
            faces.push(f);
        }
    }
    if faces.is_empty() {
        return Err(InputError::new(
            path,
            "no panel with three distinct vertices",
        ));
    }
    Ok(Mesh::new(w.vertices, faces))
}

/// A WAMIT low-order geometry file: title, `ULEN GRAV`, `ISX ISY`, `NPAN`, then
/// 4 vertices (12 numbers, free format) a panel. ISX = 1 / ISY = 1 mirror the
/// panels about x = 0 / y = 0 into the full hull. The coordinates are dimensional:
/// ULEN only scales WAMIT's non-dimensional outputs, not its geometry (WAMIT
/// manual; Capytaine and meshmagick read GDF files the same way).
pub fn parse_gdf(path: &Path, text: &str) -> Result<Mesh, InputError> {
    let lines: Vec<&str> = text.lines().collect();
    let header = |k: usize, want: usize, what: &str| -> Result<Vec<f64>, InputError> {
        let line = lines.get(k).ok_or_else(|| {
            InputError::new(path, format!("file ends early: expected {what}")).at_line(k + 1)
        })?;
        let v: Vec<f64> = line
            .split_whitespace()
            .take(want)
            .map_while(|t| t.parse::<f64>().ok())
            .filter(|v| v.is_finite())
            .collect();
        if v.len() < want {
            return Err(
                InputError::new(path, format!("expected {what} ({want} numbers)")).at_line(k + 1),
            );
        }
        Ok(v)
    };
    if text.trim().is_empty() {
        return Err(InputError::new(
            path,
            "empty file: expected a WAMIT .gdf geometry",
        ));
    }
    // ULEN is checked, not applied (see above).
    let ulen = header(1, 2, "ULEN GRAV")?[0];
    if ulen.is_nan() || ulen <= 0.0 {
        return Err(InputError::new(
            path,
            format!("ULEN = {ulen}: expected a positive length scale"),
        )
        .at_line(2));
    }
    let sym = header(2, 2, "ISX ISY")?;
    let npan = header(3, 1, "the number of panels NPAN")?[0];
    if !(npan >= 1.0 && npan.fract() == 0.0 && npan < 1e8) {
        return Err(InputError::new(
            path,
            format!("NPAN = {npan}: expected a positive whole number"),
        )
        .at_line(4));
    }
    let npan = npan as usize;
    // A header may claim more panels than the file holds: reserve no more than
    // the text could hold (a number takes at least two bytes with its separator).
    let mut numbers: Vec<f64> = Vec::with_capacity((12 * npan).min(text.len() / 2));
    'lines: for (k, line) in lines.iter().enumerate().skip(4) {
        for tok in line.split_whitespace() {
            if numbers.len() == 12 * npan {
                break 'lines;
            }
            let v = tok
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    InputError::new(path, format!("expected a vertex coordinate, got '{tok}'"))
                        .at_line(k + 1)
                })?;
            numbers.push(v);
        }
    }
    if numbers.len() < 12 * npan {
        return Err(InputError::new(
            path,
            format!(
                "file ends early: NPAN = {npan} needs {} coordinates, found {}",
                12 * npan,
                numbers.len()
            ),
        )
        .at_line(lines.len()));
    }
    let mut panels: Vec<Vec<Vector3<f64>>> = numbers
        .chunks(12)
        .map(|c| {
            (0..4)
                .map(|i| Vector3::new(c[3 * i], c[3 * i + 1], c[3 * i + 2]))
                .collect()
        })
        .collect();
    // Mirror images are reflections: reverse the vertex order to keep normals out.
    for (flag, axis) in [(sym[0], 0usize), (sym[1], 1usize)] {
        if flag == 1.0 {
            let mirrored: Vec<Vec<Vector3<f64>>> = panels
                .iter()
                .map(|p| {
                    p.iter()
                        .rev()
                        .map(|v| {
                            let mut m = *v;
                            m[axis] = -m[axis];
                            m
                        })
                        .collect()
                })
                .collect();
            panels.extend(mirrored);
        } else if flag != 0.0 {
            return Err(
                InputError::new(path, format!("symmetry flag {flag}: expected 0 or 1")).at_line(3),
            );
        }
    }
    weld(path, panels)
}

/// An STL file, ASCII (`solid … facet … vertex …`) or binary (80-byte header,
/// triangle count, 50 bytes a triangle). Facet normals are ignored; the vertex
/// order gives the outward normal, as the format requires.
pub fn parse_stl(path: &Path, bytes: &[u8]) -> Result<Mesh, InputError> {
    let looks_binary = bytes.len() >= 84 && {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
        bytes.len() == 84 + 50 * n
    };
    if looks_binary {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
        let mut panels = Vec::with_capacity(n);
        for t in 0..n {
            let base = 84 + 50 * t + 12;
            let f = |k: usize| {
                f32::from_le_bytes([
                    bytes[base + 4 * k],
                    bytes[base + 4 * k + 1],
                    bytes[base + 4 * k + 2],
                    bytes[base + 4 * k + 3],
                ]) as f64
            };
            let tri: Vec<Vector3<f64>> = (0..3)
                .map(|i| Vector3::new(f(3 * i), f(3 * i + 1), f(3 * i + 2)))
                .collect();
            if tri.iter().any(|p| !p.iter().all(|v| v.is_finite())) {
                return Err(InputError::new(
                    path,
                    format!("triangle {}: a vertex is not a finite number", t + 1),
                ));
            }
            panels.push(tri);
        }
        return weld(path, panels);
    }
    let text = std::str::from_utf8(bytes).map_err(|_| {
        InputError::new(
            path,
            "neither binary STL (size does not match its triangle count) nor ASCII STL",
        )
    })?;
    if !text.trim_start().starts_with("solid") {
        return Err(InputError::new(
            path,
            "expected an STL file: ASCII starting with 'solid', or binary",
        ));
    }
    let mut panels = Vec::new();
    let mut current: Vec<Vector3<f64>> = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let mut tokens = line.split_whitespace();
        match tokens.next() {
            Some("vertex") => {
                let v: Vec<f64> = tokens
                    .map_while(|t| t.parse::<f64>().ok())
                    .filter(|v| v.is_finite())
                    .collect();
                if v.len() != 3 {
                    return Err(
                        InputError::new(path, "vertex: expected 3 finite numbers").at_line(k + 1)
                    );
                }
                current.push(Vector3::new(v[0], v[1], v[2]));
            }
            Some("endloop") => {
                if current.len() != 3 {
                    return Err(InputError::new(
                        path,
                        format!("a facet has {} vertices: expected 3", current.len()),
                    )
                    .at_line(k + 1));
                }
                panels.push(std::mem::take(&mut current));
            }
            _ => {}
        }
    }
    if panels.is_empty() {
        return Err(InputError::new(path, "no facets found"));
    }
    weld(path, panels)
}

/// Reads a mesh file, the extension (`.gdf` or `.stl`) deciding the format.
pub fn read_mesh(path: &Path) -> Result<Mesh, InputError> {
    let bytes =
        std::fs::read(path).map_err(|e| InputError::new(path, format!("cannot read file: {e}")))?;
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .as_deref()
    {
        Some("gdf") => {
            let text =
                String::from_utf8(bytes).map_err(|_| InputError::new(path, "not a text file"))?;
            parse_gdf(path, &text)
        }
        Some("stl") => parse_stl(path, &bytes),
        other => Err(InputError::new(
            path,
            format!(
                "unknown mesh extension '{}': expected .gdf or .stl",
                other.unwrap_or("")
            ),
        )),
    }
}
