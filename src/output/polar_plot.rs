//! A polar chart as SVG (plotters): a share from 0 to 1 against the wave
//! heading, the ship drawn pointing up and each heading's point placed on
//! the side the waves come from (180°, head seas, at the top; 90°, waves
//! travelling to starboard, from port on the left). Rings at 25, 50, 75 and
//! 100 %, spokes every 30° labelled with the heading β.
//!
//! ```
//! use hydro::output::polar_plot::{PolarFigure, write_polar_svg};
//!
//! let figure = PolarFigure {
//!     title: "operability".into(),
//!     label: "all limits".into(),
//!     points: (0..12).map(|k| (30.0 * k as f64, 0.5 + 0.04 * k as f64)).collect(),
//!     notes: vec!["roll significant ≤ 6 deg".into()],
//! };
//! let path = std::env::temp_dir().join(format!("hydro-doc-polar-{}.svg", std::process::id()));
//! write_polar_svg(&path, &figure).unwrap();
//! assert!(std::fs::read_to_string(&path).unwrap().starts_with("<svg"));
//! std::fs::remove_file(&path).unwrap();
//! ```

use super::plot::PALETTE;
use plotters::prelude::*;
use std::path::Path;

/// A polar figure: (heading β in degrees, share 0 … 1) points, joined in
/// order and closed when they go round.
#[derive(Debug, Clone, PartialEq)]
pub struct PolarFigure {
    pub title: String,
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// Lines of text under the chart (what the share is of).
    pub notes: Vec<String>,
}

/// Where heading β (deg) at radius r is drawn: on the side the waves come
/// from, the bow up.
fn place(beta_deg: f64, r: f64) -> (f64, f64) {
    let b = beta_deg.to_radians();
    (-r * b.sin(), -r * b.cos())
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Writes the figure atomically to `path` (an error names the file).
pub fn write_polar_svg(path: &Path, figure: &PolarFigure) -> Result<(), String> {
    let mut svg = String::new();
    draw(&mut svg, figure).map_err(|e| format!("{}: {e}", path.display()))?;
    super::file_write::write_atomically(path, svg.as_bytes()).map_err(|e| e.to_string())
}

fn draw(svg: &mut String, figure: &PolarFigure) -> Result<(), String> {
    let root = SVGBackend::with_string(svg, (760, 820)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root
        .titled(&figure.title, ("sans-serif", 16))
        .map_err(err)?;
    let (root, notes) = root.split_vertically(740);
    for (k, note) in figure.notes.iter().enumerate() {
        notes
            .draw(&Text::new(
                note.clone(),
                (30, 4 + 18 * k as i32),
                ("sans-serif", 13),
            ))
            .map_err(err)?;
    }
    let mut c = ChartBuilder::on(&root)
        .margin(30)
        .build_cartesian_2d(-1.3f64..1.3f64, -1.3f64..1.3f64)
        .map_err(err)?;
    let grey = RGBColor(0xBB, 0xBB, 0xBB);
    for ring in [0.25, 0.5, 0.75, 1.0] {
        let circle: Vec<(f64, f64)> = (0..=360).map(|d| place(d as f64, ring)).collect();
        c.draw_series(LineSeries::new(circle, grey.stroke_width(1)))
            .map_err(err)?;
        let (x, y) = place(135.0, ring);
        c.draw_series(std::iter::once(Text::new(
            format!("{:.0} %", 100.0 * ring),
            (x + 0.02, y),
            ("sans-serif", 12)
                .into_font()
                .color(&RGBColor(0x77, 0x77, 0x77)),
        )))
        .map_err(err)?;
    }
    for k in 0..12 {
        let beta = 30.0 * k as f64;
        c.draw_series(LineSeries::new(
            vec![(0.0, 0.0), place(beta, 1.0)],
            grey.stroke_width(1),
        ))
        .map_err(err)?;
        let (x, y) = place(beta, 1.13);
        c.draw_series(std::iter::once(Text::new(
            format!("{beta:.0}°"),
            (x - 0.06, y + 0.03),
            ("sans-serif", 14),
        )))
        .map_err(err)?;
    }
    // The ship, bow up, to read the sides by.
    let hull = vec![
        (0.0, 0.18),
        (0.05, 0.08),
        (0.05, -0.16),
        (-0.05, -0.16),
        (-0.05, 0.08),
        (0.0, 0.18),
    ];
    c.draw_series(LineSeries::new(hull, BLACK.stroke_width(2)))
        .map_err(err)?;
    let mut line: Vec<(f64, f64)> = figure.points.iter().map(|&(b, r)| place(b, r)).collect();
    let goes_round = figure.points.len() > 2
        && figure
            .points
            .last()
            .is_some_and(|l| l.0 - figure.points[0].0 > 180.0);
    if goes_round {
        line.push(line[0]);
    }
    let colour = PALETTE[0];
    c.draw_series(LineSeries::new(line.clone(), colour.stroke_width(3)))
        .map_err(err)?
        .label(figure.label.as_str())
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(3)));
    c.draw_series(line.iter().map(|&p| Circle::new(p, 4, colour.filled())))
        .map_err(err)?;
    c.configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .background_style(WHITE.mix(0.9))
        .border_style(grey)
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(err)?;
    root.present().map_err(err)
}
