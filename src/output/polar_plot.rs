//! A polar chart as SVG (plotters): a share from 0 to 1 against the wave
//! heading, the ship drawn pointing up and each heading's point placed on
//! the side the waves come from (180°, head seas, at the top; 90°, waves
//! travelling to starboard, from port on the left). Rings at 25, 50, 75 and
//! 100 %, spokes every 30° labelled with the heading β. Each heading's point
//! is coloured by the limit that fails in the largest share there (the
//! legend names it as the user wrote it); hollow where every limit holds.
//!
//! ```
//! use hydro::output::polar_plot::{PolarFigure, write_polar_svg};
//!
//! let figure = PolarFigure {
//!     title: "operability".into(),
//!     label: "all limits".into(),
//!     points: (0..12).map(|k| (30.0 * k as f64, 0.5 + 0.04 * k as f64)).collect(),
//!     limiting: (0..12).map(|k| (k < 6).then_some(0)).collect(),
//!     limits: vec!["roll significant ≤ 6deg".into()],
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
    /// Per point, the limit (an index into `limits`) that fails in the
    /// largest share there; `None` where every limit holds.
    pub limiting: Vec<Option<usize>>,
    /// The limits as the user wrote them.
    pub limits: Vec<String>,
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

/// A legend entry under the chart: what its sample is, colour, label.
enum Sample {
    Line,
    Filled,
    Hollow,
}

/// The share the curve has at heading β: its nearest point's, round the
/// circle.
fn share_near(points: &[(f64, f64)], beta: f64) -> Option<f64> {
    let gap = |b: f64| {
        let d = (b - beta).rem_euclid(360.0);
        d.min(360.0 - d)
    };
    points
        .iter()
        .min_by(|p, q| gap(p.0).total_cmp(&gap(q.0)))
        .map(|p| p.1)
}

/// Where a ring's label goes: between two spokes (15°, 45°, …), at the
/// heading where the curve passes farthest from the ring, so that neither
/// hides the other.
fn ring_label_heading(points: &[(f64, f64)], ring: f64) -> f64 {
    (0..12)
        .map(|k| 165.0 - 30.0 * k as f64)
        .max_by(|a, b| {
            let clear = |beta: f64| share_near(points, beta).map_or(1.0, |s| (s - ring).abs());
            // Ties go to the first (165°, beside head seas).
            clear(*a)
                .total_cmp(&clear(*b))
                .then(std::cmp::Ordering::Greater)
        })
        .unwrap_or(165.0)
}

/// The legend's entries: the curve, each limit that limits somewhere, and
/// the hollow mark when some heading is limited by none.
fn legend_of(figure: &PolarFigure) -> Vec<(Sample, RGBColor, String)> {
    let colour = PALETTE[0];
    let mut legend = vec![(Sample::Line, colour, figure.label.clone())];
    for (k, name) in figure.limits.iter().enumerate() {
        if figure.limiting.contains(&Some(k)) {
            legend.push((Sample::Filled, marker(k), format!("limited by {name}")));
        }
    }
    if figure.limiting.contains(&None) || figure.limiting.len() < figure.points.len() {
        legend.push((Sample::Hollow, colour, "every limit holds".into()));
    }
    legend
}

/// The colour of the points a limit limits.
fn marker(k: usize) -> RGBColor {
    PALETTE[(k + 1) % PALETTE.len()]
}

/// The legend and the notes, under the chart.
fn draw_notes(
    notes: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    legend: &[(Sample, RGBColor, String)],
    figure: &PolarFigure,
) -> Result<(), String> {
    for (k, (sample, c, label)) in legend.iter().enumerate() {
        let y = 8 + 20 * k as i32;
        match sample {
            Sample::Line => {
                notes.draw(&PathElement::new(vec![(30, y), (52, y)], c.stroke_width(2)))
            }
            Sample::Filled => notes.draw(&Circle::new((41, y), 5, c.filled())),
            Sample::Hollow => notes.draw(&Circle::new((41, y), 5, c.stroke_width(2))),
        }
        .map_err(err)?;
        notes
            .draw(&Text::new(label.clone(), (62, y - 8), ("sans-serif", 14)))
            .map_err(err)?;
    }
    for (k, note) in figure.notes.iter().enumerate() {
        notes
            .draw(&Text::new(
                note.clone(),
                (30, 12 + 20 * (legend.len() + k) as i32),
                ("sans-serif", 13),
            ))
            .map_err(err)?;
    }
    Ok(())
}

fn draw(svg: &mut String, figure: &PolarFigure) -> Result<(), String> {
    let colour = PALETTE[0];
    let legend = legend_of(figure);
    let below = 20 * (legend.len() + figure.notes.len()) as u32 + 16;
    let root = SVGBackend::with_string(svg, (760, 740 + 30 + below)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root
        .titled(&figure.title, ("sans-serif", 16))
        .map_err(err)?;
    let (root, notes) = root.split_vertically(740);
    draw_notes(&notes, &legend, figure)?;
    let mut c = ChartBuilder::on(&root)
        .margin(30)
        .build_cartesian_2d(-1.3f64..1.3f64, -1.3f64..1.3f64)
        .map_err(err)?;
    let grey = RGBColor(0xBB, 0xBB, 0xBB);
    for ring in [0.25, 0.5, 0.75, 1.0] {
        let circle: Vec<(f64, f64)> = (0..=360).map(|d| place(d as f64, ring)).collect();
        c.draw_series(LineSeries::new(circle, grey.stroke_width(1)))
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
    c.draw_series(LineSeries::new(line.clone(), colour.stroke_width(2)))
        .map_err(err)?;
    // The points coloured by what limits them; hollow where nothing does.
    for (k, &(b, r)) in figure.points.iter().enumerate() {
        let p = place(b, r);
        match figure.limiting.get(k).copied().flatten() {
            Some(limit) => {
                c.draw_series(std::iter::once(Circle::new(p, 5, marker(limit).filled())))
            }
            None => c.draw_series(std::iter::once(Circle::new(p, 5, colour.stroke_width(2)))),
        }
        .map_err(err)?;
    }
    // The rings' labels on a white ground, each where the curve is far.
    for ring in [0.25, 0.5, 0.75, 1.0] {
        let (x, y) = place(ring_label_heading(&figure.points, ring), ring);
        c.draw_series(std::iter::once(Rectangle::new(
            [(x - 0.055, y + 0.035), (x + 0.055, y - 0.03)],
            WHITE.mix(0.85).filled(),
        )))
        .map_err(err)?;
        c.draw_series(std::iter::once(Text::new(
            format!("{:.0} %", 100.0 * ring),
            (x - 0.045, y + 0.025),
            ("sans-serif", 12)
                .into_font()
                .color(&RGBColor(0x55, 0x55, 0x55)),
        )))
        .map_err(err)?;
    }
    root.present().map_err(err)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ring_label_goes_where_the_curve_is_far() {
        // Every heading at 100 % but a dip to 40 % at 45°: the 100 % ring's
        // label goes to 45°, the 50 % ring's anywhere else (the first, 165°).
        let points: Vec<(f64, f64)> = (0..36)
            .map(|k| (10.0 * k as f64, if k == 4 || k == 5 { 0.4 } else { 1.0 }))
            .collect();
        assert_eq!(ring_label_heading(&points, 1.0), 45.0);
        assert_eq!(ring_label_heading(&points, 0.25), 165.0);
        assert_eq!(share_near(&points, 44.0), Some(0.4));
        assert_eq!(share_near(&points, 358.0), Some(1.0));
    }
}
