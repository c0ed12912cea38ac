//! Hydrostatic curves of form as an SVG figure (plotters), as naval
//! architects draw them: the draught on the vertical axis, each curve on its
//! own horizontal scale. One small panel a curve, side by side on the same
//! draught axis, so that TPC (≈ 10) and MCT 1 cm (≈ 1000) each get a scale.
//!
//! A box's curves of form from its hydrostatic table: its waterplane area is L B
//! at every draught, so that curve is a vertical line.
//!
//! ```
//! use hydro::output::curves_of_form::write_curves_of_form_svg;
//! use hydro::output::results::hull::HullTableOutput;
//! use hydro::physics::mesh::{Mesh, Quadrature, hydrostatic_table};
//! use hydro::physics::Vector3;
//!
//! let mesh = Mesh::cuboid(Vector3::new(-20.0, -5.0, -2.0), Vector3::new(20.0, 5.0, 4.0));
//! let drafts = [2.0, 3.0, 4.0, 5.0];
//! let rows: Vec<_> = hydrostatic_table(&mesh, &drafts, 4.0, 1025.0, None, Quadrature::Exact)
//!     .into_iter()
//!     .collect::<Result<_, _>>()
//!     .unwrap();
//! let output = HullTableOutput::new("box.gdf", 1025.0, (4.0, true), &rows);
//! let figure = output.figure();
//! let area = figure.curves.iter().find(|c| c.label.starts_with("waterplane area")).unwrap();
//! assert!(area.points.iter().all(|&(_, a)| (a - 400.0).abs() < 1e-9));
//! let path = std::env::temp_dir().join(format!("hydro-doc-curves-{}.svg", std::process::id()));
//! write_curves_of_form_svg(&path, &figure).unwrap();
//! assert!(std::fs::read_to_string(&path).unwrap().contains("<svg"));
//! std::fs::remove_file(&path).unwrap();
//! ```

use super::plot::{PALETTE, padded_range, tick_label};
use plotters::prelude::*;
use std::path::Path;

/// One curve: what it is (with its unit) and its (draught, value) points.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

/// The figure: a title, the draught axis's label, the curves.
#[derive(Debug, Clone, PartialEq)]
pub struct CurvesOfForm {
    pub title: String,
    pub draught_label: String,
    pub curves: Vec<Curve>,
}

/// Panels a row.
const COLUMNS: usize = 4;
/// Drawn at this many times the figure's size (the viewBox shows it at 1/S):
/// plotters places points on whole pixels.
const S: u32 = 4;

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

/// Draws the curves of form into an SVG file at `path`.
pub fn write_curves_of_form_svg(path: &Path, figure: &CurvesOfForm) -> Result<(), String> {
    let rows = figure.curves.len().div_ceil(COLUMNS).max(1);
    let (width, height) = (1200u32, 330 * rows as u32 + 50);
    let mut svg = String::new();
    draw(&mut svg, figure, (width, height), rows)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let head = format!("<svg width=\"{}\" height=\"{}\"", width * S, height * S);
    let svg = svg.replacen(
        &head,
        &format!("<svg width=\"{width}\" height=\"{height}\""),
        1,
    );
    super::file_write::write_atomically(path, svg.as_bytes()).map_err(|e| e.to_string())
}

fn draw(
    svg: &mut String,
    figure: &CurvesOfForm,
    (width, height): (u32, u32),
    rows: usize,
) -> Result<(), String> {
    let root = SVGBackend::with_string(svg, (width * S, height * S)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root
        .titled(&figure.title, ("sans-serif", 18 * S))
        .map_err(err)?;
    let draughts = figure
        .curves
        .iter()
        .flat_map(|c| c.points.iter().map(|p| p.0));
    let Some((t0, t1)) = padded_range(draughts) else {
        return root.present().map_err(err);
    };
    let t_step = (t1 - t0) / 8.0;
    for (k, (curve, area)) in figure
        .curves
        .iter()
        .zip(root.split_evenly((rows, COLUMNS)))
        .enumerate()
    {
        let Some((v0, v1)) = padded_range(curve.points.iter().map(|p| p.1)) else {
            continue;
        };
        let mut c = ChartBuilder::on(&area)
            .caption(&curve.label, ("sans-serif", 15 * S))
            .margin(8 * S)
            .x_label_area_size(30 * S)
            .y_label_area_size(46 * S)
            .build_cartesian_2d(v0..v1, t0..t1)
            .map_err(err)?;
        let v_step = (v1 - v0) / 4.0;
        let v_fmt = move |v: &f64| tick_label(*v, v_step);
        let t_fmt = move |v: &f64| tick_label(*v, t_step);
        c.configure_mesh()
            .y_desc(figure.draught_label.as_str())
            .x_labels(4)
            .y_labels(8)
            .x_label_formatter(&v_fmt)
            .y_label_formatter(&t_fmt)
            .label_style(("sans-serif", 12 * S))
            .axis_desc_style(("sans-serif", 13 * S))
            .light_line_style(RGBColor(0xEE, 0xEE, 0xEE).stroke_width(S))
            .bold_line_style(BLACK.mix(0.2).stroke_width(S))
            .axis_style(BLACK.stroke_width(S))
            .set_all_tick_mark_size(4 * S)
            .draw()
            .map_err(err)?;
        let colour = PALETTE[k % PALETTE.len()];
        c.draw_series(LineSeries::new(
            curve
                .points
                .iter()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .map(|&(t, v)| (v, t)),
            colour.stroke_width(2 * S),
        ))
        .map_err(err)?;
    }
    root.present().map_err(err)
}
