//! Line charts as SVG (plotters), for every command with a curve: one or more
//! panels stacked on a shared x axis, each with its lines, step lines
//! (setpoints), vertical event marks and an optional horizontal band. The
//! colours are Okabe and Ito's colour-blind-safe set, each line also with its
//! own dash pattern; the legend sits to the right of the data, never on it.
//!
//! A figure is plain data, written atomically as SVG; a file that cannot be
//! written is an error naming it, never a partial file:
//!
//! ```
//! use hydro::output::plot::write_svg;
//! use hydro::output::results::response::ResponseOutput;
//! use hydro::physics::motion::periods::forced_response_curve;
//!
//! let ratios: Vec<f64> = (0..=40).map(|k| 0.05 * k as f64).collect();
//! let curve = forced_response_curve(0.5, 0.1, &ratios).unwrap();
//! let output = ResponseOutput::new("barge", "roll", (0.5, 12.566), 0.1, &curve);
//! let dir = std::env::temp_dir().join(format!("hydro-doc-plot-{}", std::process::id()));
//! std::fs::create_dir_all(&dir).unwrap();
//! let path = dir.join("response.svg");
//! write_svg(&path, &output.figure()).unwrap();
//! let svg = std::fs::read_to_string(&path).unwrap();
//! assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
//! let missing = dir.join("no-such-folder").join("response.svg");
//! assert!(write_svg(&missing, &output.figure()).unwrap_err().contains("no-such-folder"));
//! std::fs::remove_dir_all(&dir).unwrap();
//! ```

use plotters::prelude::*;
use std::path::Path;

/// Okabe–Ito colours in the order lines take them (yellow, too pale on white,
/// left out): blue, vermillion, bluish green, reddish purple, orange, sky blue,
/// black.
pub const PALETTE: [RGBColor; 7] = [
    RGBColor(0x00, 0x72, 0xB2),
    RGBColor(0xD5, 0x5E, 0x00),
    RGBColor(0x00, 0x9E, 0x73),
    RGBColor(0xCC, 0x79, 0xA7),
    RGBColor(0xE6, 0x9F, 0x00),
    RGBColor(0x56, 0xB4, 0xE9),
    RGBColor(0x00, 0x00, 0x00),
];

/// Dash patterns (dash, gap in pixels; none: solid), one a line after the colour.
const DASHES: [Option<(u32, u32)>; 4] = [None, Some((10, 5)), Some((3, 4)), Some((16, 5))];

/// One line: a label (with its unit where the panel mixes them) and points.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// (colour, dash) indices; `None`: by the line's place in its panel.
    pub style: Option<(usize, usize)>,
}

/// One panel.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Chart {
    /// The y axis, with its unit: "φ, θ (°)".
    pub y_label: String,
    pub lines: Vec<Line>,
    /// Piecewise-constant targets (setpoints), drawn thin and dashed in the
    /// colour of the line with the same index.
    pub targets: Vec<Line>,
    /// Vertical marks at x with a label (load events).
    pub events: Vec<(f64, String)>,
    /// A band of ± half width about each target (about 0 when there are
    /// none), e.g. a settling band about the setpoints.
    pub band: Option<Band>,
}

/// A tolerance band: ± `half_width` about a target.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    pub half_width: f64,
    pub label: String,
}

/// Lines of one panel that lie on an earlier one (every point within 1e-6 of
/// the panel's y range): (the later, the earlier) indices, so that the legend
/// can say that a line hides another.
fn coinciding(lines: &[Line], y_range: f64) -> Vec<(usize, usize)> {
    let same = |a: &Line, b: &Line| {
        a.points.len() == b.points.len()
            && !a.points.is_empty()
            && a.points.iter().zip(&b.points).all(|(p, q)| {
                p.0 == q.0 && (p.1 - q.1).abs() <= 1e-6 * y_range.max(f64::MIN_POSITIVE)
            })
    };
    (1..lines.len())
        .filter_map(|k| (0..k).find(|&j| same(&lines[k], &lines[j])).map(|j| (k, j)))
        .collect()
}

/// The band's outline about one target: the target + half width forward,
/// then − half width back.
fn band_outline(target: &[(f64, f64)], half_width: f64) -> Vec<(f64, f64)> {
    target
        .iter()
        .map(|p| (p.0, p.1 + half_width))
        .chain(target.iter().rev().map(|p| (p.0, p.1 - half_width)))
        .collect()
}

/// A figure: title, the shared x axis with its unit, the panels top to bottom.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    pub title: String,
    pub x_label: String,
    pub charts: Vec<Chart>,
}

impl Figure {
    /// A figure of a report's table: x from column `x`, one panel a
    /// (y label, [(column, line label)]) entry; empty cells are left out.
    pub fn of_table(
        title: &str,
        table: &super::Table,
        x: (&str, &str),
        panels: &[(&str, &[(&str, &str)])],
    ) -> Figure {
        let charts = panels
            .iter()
            .map(|(y_label, columns)| Chart {
                y_label: y_label.to_string(),
                lines: columns
                    .iter()
                    .filter_map(|(column, label)| {
                        Some(Line {
                            style: None,
                            label: label.to_string(),
                            points: table.column_pairs(x.0, column)?,
                        })
                    })
                    .collect(),
                ..Chart::default()
            })
            .collect();
        Figure {
            title: title.to_string(),
            x_label: x.1.to_string(),
            charts,
        }
    }
}

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

/// A tick label: as few digits as the tick spacing needs, no trailing `.0`.
pub fn tick_label(v: f64, step: f64) -> String {
    let decimals = if step > 0.0 && step.is_finite() {
        (-(step.log10().floor()) as i32).clamp(0, 8) as usize
    } else {
        3
    };
    let text = format!("{:.*}", decimals, v + 0.0);
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    };
    if text == "-0" { "0".into() } else { text }
}

/// The range of a set of values, padded by 5 % (a flat set gets a unit span).
pub(super) fn padded_range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(v), h.max(v))
        });
    if !lo.is_finite() {
        return None;
    }
    let span = hi - lo;
    let pad = if span > 1e-12 * hi.abs().max(lo.abs()).max(1e-300) {
        0.05 * span
    } else {
        0.5 * hi.abs().max(1.0)
    };
    Some((lo - pad, hi + pad))
}

/// A style for line k: its colour and dash pattern.
fn style(k: usize, chosen: Option<(usize, usize)>) -> (RGBColor, Option<(u32, u32)>) {
    let (c, d) = chosen.unwrap_or((k, k));
    (PALETTE[c % PALETTE.len()], DASHES[d % DASHES.len()])
}

/// The title's font size: 20 px, smaller for a long title so that it fits.
fn title_size(title: &str, width: u32) -> u32 {
    let chars = title.chars().count().max(1) as f64;
    (width as f64 / (0.56 * chars)).clamp(11.0, 20.0) as u32
}

/// A legend row: label, colour, dash pattern, stroke width.
type LegendEntry = (String, RGBColor, Option<(u32, u32)>, u32);

/// Drawn at this many times the figure's size and shown at 1/S by the SVG's
/// viewBox: plotters places points on whole pixels, and at 1 a smooth curve
/// comes out visibly jagged.
const S: u32 = 4;

/// Draws the figure into an SVG file at `path`.
pub fn write_svg(path: &Path, figure: &Figure) -> Result<(), String> {
    let panels = figure.charts.len().max(1);
    let (width, height) = (1000u32, 300 * panels as u32 + 40);
    let mut svg = String::new();
    draw(&mut svg, figure, (width, height)).map_err(|e| format!("{}: {e}", path.display()))?;
    // The canvas stays at its size; the drawing inside is S times finer.
    let head = format!("<svg width=\"{}\" height=\"{}\"", width * S, height * S);
    let svg = svg.replacen(
        &head,
        &format!("<svg width=\"{width}\" height=\"{height}\""),
        1,
    );
    super::file_write::write_atomically(path, svg.as_bytes()).map_err(|e| e.to_string())
}

/// Draws the figure of canvas size (width, height) into `svg`, at S times
/// that size.
fn draw(svg: &mut String, figure: &Figure, (width, height): (u32, u32)) -> Result<(), String> {
    let panels = figure.charts.len().max(1);
    let (width, legend_width) = (width * S, 230 * S);
    let root = SVGBackend::with_string(svg, (width, height * S)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let size = title_size(&figure.title, width / S) * S;
    let root = root
        .titled(&figure.title, ("sans-serif", size))
        .map_err(err)?;
    let rows = root.split_evenly((panels, 1));
    for (chart, area) in figure.charts.iter().zip(rows.iter()) {
        let (plot_area, legend_area) = area.split_horizontally(width - legend_width);
        let Some(((x0, x1), (y0, y1))) = chart_ranges(chart) else {
            continue;
        };
        let mut c = ChartBuilder::on(&plot_area)
            .margin_top(10 * S)
            .margin_bottom(4 * S)
            .margin_left(8 * S)
            .margin_right(28 * S)
            .x_label_area_size(40 * S)
            .y_label_area_size(80 * S)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        let (x_step, y_step) = ((x1 - x0) / 10.0, (y1 - y0) / 8.0);
        let x_fmt = move |v: &f64| tick_label(*v, x_step);
        let y_fmt = move |v: &f64| tick_label(*v, y_step);
        c.configure_mesh()
            .x_desc(figure.x_label.as_str())
            .y_desc(chart.y_label.as_str())
            .x_labels(10)
            .y_labels(8)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .label_style(("sans-serif", 14 * S))
            .axis_desc_style(("sans-serif", 16 * S))
            .light_line_style(RGBColor(0xEE, 0xEE, 0xEE).stroke_width(S))
            .bold_line_style(BLACK.mix(0.2).stroke_width(S))
            .axis_style(BLACK.stroke_width(S))
            .set_all_tick_mark_size(5 * S)
            .draw()
            .map_err(err)?;
        let mut legend: Vec<LegendEntry> = Vec::new();
        if let Some(band) = &chart.band {
            let grey = RGBColor(0x99, 0x99, 0x99);
            let about: Vec<(RGBColor, Vec<(f64, f64)>)> = if chart.targets.is_empty() {
                vec![(grey, vec![(x0, 0.0), (x1, 0.0)])]
            } else {
                chart
                    .targets
                    .iter()
                    .enumerate()
                    .map(|(k, t)| {
                        let (colour, _) = style(k, chart.lines.get(k).and_then(|l| l.style));
                        (colour, t.points.clone())
                    })
                    .collect()
            };
            for (colour, target) in &about {
                c.draw_series(std::iter::once(Polygon::new(
                    band_outline(target, band.half_width),
                    colour.mix(0.14).filled(),
                )))
                .map_err(err)?;
            }
            legend.push((band.label.clone(), grey, None, 8));
        }
        for (x, _) in &chart.events {
            c.draw_series(DashedLineSeries::new(
                vec![(*x, y0), (*x, y1)],
                4 * S,
                4 * S,
                RGBColor(0x66, 0x66, 0x66).stroke_width(S),
            ))
            .map_err(err)?;
        }
        let hidden = coinciding(&chart.lines, y1 - y0);
        for (k, line) in chart.lines.iter().enumerate() {
            let (colour, dash) = style(k, line.style);
            draw_line(&mut c, &line.points, colour, dash, 2)?;
            legend.push((legend_label(&chart.lines, &hidden, k), colour, dash, 2));
        }
        // Targets thin and dotted, in the colour of their line.
        for (k, target) in chart.targets.iter().enumerate() {
            let (colour, _) = style(k, chart.lines.get(k).and_then(|l| l.style));
            draw_line(&mut c, &target.points, colour, Some((1, 3)), 1)?;
            legend.push((target.label.clone(), colour, Some((1, 3)), 1));
        }
        draw_legend(&legend_area, &legend, &chart.events, x_step)?;
    }
    root.present().map_err(err)
}

/// Line `k`'s legend label; a line that lies on an earlier one
/// (`hidden`: (later, earlier) pairs) says so within the legend's width (26
/// characters): by the earlier one's name, or by its row.
fn legend_label(lines: &[Line], hidden: &[(usize, usize)], k: usize) -> String {
    let line = &lines[k];
    match hidden.iter().find(|(later, _)| *later == k) {
        Some((_, earlier)) => {
            let named = format!("{} (on {})", line.label, lines[*earlier].label);
            if named.chars().count() <= 26 {
                named
            } else {
                format!("{} (on row {})", line.label, earlier + 1)
            }
        }
        None => line.label.clone(),
    }
}

/// The x and y ranges of a chart: x the lines' own (no padding left of
/// curves from 0), y padded around lines, targets and bands; `None` for a
/// chart with nothing to draw.
fn chart_ranges(chart: &Chart) -> Option<((f64, f64), (f64, f64))> {
    let xs = chart
        .lines
        .iter()
        .chain(&chart.targets)
        .flat_map(|l| l.points.iter().map(|p| p.0))
        .chain(chart.events.iter().map(|e| e.0));
    let (x0, x1) = padded_range(xs)?;
    // The data's own x range, without padding on the left for curves from 0.
    let x_lo = chart
        .lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p.0))
        .fold(f64::INFINITY, f64::min);
    let x_hi = chart
        .lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p.0))
        .fold(f64::NEG_INFINITY, f64::max);
    let (x0, x1) = if x_lo.is_finite() && x_hi > x_lo {
        (x_lo, x_hi)
    } else {
        (x0, x1)
    };
    let ys = chart
        .lines
        .iter()
        .chain(&chart.targets)
        .flat_map(|l| l.points.iter().map(|p| p.1))
        .chain(chart.band.iter().flat_map(|b| {
            let about: Vec<f64> = if chart.targets.is_empty() {
                vec![0.0]
            } else {
                chart
                    .targets
                    .iter()
                    .flat_map(|t| t.points.iter().map(|p| p.1))
                    .collect()
            };
            about
                .into_iter()
                .flat_map(move |v| [v - b.half_width, v + b.half_width])
        }));
    let (y0, y1) = padded_range(ys)?;
    Some(((x0, x1), (y0, y1)))
}

/// The legend beside the data: one entry a row, and the events below.
fn draw_legend(
    legend_area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    legend: &[LegendEntry],
    events: &[(f64, String)],
    x_step: f64,
) -> Result<(), String> {
    // The legend, beside the data: one entry a row, and the events below.
    let s = S as i32;
    let mut y = 16 * s;
    for (label, colour, dash, width) in legend {
        let shape = match dash {
            None => vec![((8 * s, y), (38 * s, y))],
            Some((on, off)) => {
                let mut segments = Vec::new();
                let mut x = 8 * s;
                while x < 38 * s {
                    segments.push(((x, y), ((x + *on as i32 * s).min(38 * s), y)));
                    x += (on + off) as i32 * s;
                }
                segments
            }
        };
        for (a, b) in shape {
            legend_area
                .draw(&PathElement::new(
                    vec![a, b],
                    colour.stroke_width((*width + 1) * S),
                ))
                .map_err(err)?;
        }
        legend_area
            .draw(&Text::new(
                label.clone(),
                (46 * s, y - 8 * s),
                ("sans-serif", 15 * S),
            ))
            .map_err(err)?;
        y += 22 * s;
    }
    for (x, label) in events {
        legend_area
            .draw(&Text::new(
                format!("┆ {} at {}", label, tick_label(*x, x_step)),
                (8 * s, y - 8 * s),
                ("sans-serif", 13 * S)
                    .into_font()
                    .color(&RGBColor(0x44, 0x44, 0x44)),
            ))
            .map_err(err)?;
        y += 18 * s;
    }
    Ok(())
}

fn draw_line<DB: DrawingBackend>(
    c: &mut ChartContext<
        '_,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    points: &[(f64, f64)],
    colour: RGBColor,
    dash: Option<(u32, u32)>,
    width: u32,
) -> Result<(), String> {
    let pts = points
        .iter()
        .copied()
        .filter(|p| p.0.is_finite() && p.1.is_finite());
    match dash {
        None => c
            .draw_series(LineSeries::new(pts, colour.stroke_width(width * S)))
            .map(|_| ())
            .map_err(err),
        Some((on, off)) => c
            .draw_series(DashedLineSeries::new(
                pts,
                on * S,
                off * S,
                colour.stroke_width(width * S),
            ))
            .map(|_| ())
            .map_err(err),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_band_follows_its_target() {
        // A setpoint stepping from 0 to 1 at t = 5: the band ±0.1 about it.
        let target = [(0.0, 0.0), (5.0, 0.0), (5.0, 1.0), (10.0, 1.0)];
        assert_eq!(
            band_outline(&target, 0.1),
            vec![
                (0.0, 0.1),
                (5.0, 0.1),
                (5.0, 1.1),
                (10.0, 1.1),
                (10.0, 0.9),
                (5.0, 0.9),
                (5.0, -0.1),
                (0.0, -0.1)
            ]
        );
    }

    #[test]
    fn a_line_on_an_earlier_one_is_found() {
        let line = |label: &str, ys: &[f64]| Line {
            label: label.into(),
            points: ys.iter().enumerate().map(|(i, &y)| (i as f64, y)).collect(),
            style: None,
        };
        let lines = [
            line("p1", &[0.0, 1.0, 2.0]),
            line("p2", &[0.0, -1.0, -2.0]),
            line("p3", &[0.0, 1.0 + 1e-9, 2.0]),
            line("p4", &[0.0, 1.1, 2.0]),
        ];
        assert_eq!(coinciding(&lines, 4.0), vec![(2, 0)]);
    }

    #[test]
    fn tick_labels_have_no_needless_zeros() {
        assert_eq!(tick_label(100.0, 20.0), "100");
        assert_eq!(tick_label(0.30000000000000004, 0.1), "0.3");
        assert_eq!(tick_label(-0.0, 0.1), "0");
        assert_eq!(tick_label(2.5, 0.25), "2.5");
        assert_eq!(tick_label(1e-13, 0.05), "0");
    }
}
