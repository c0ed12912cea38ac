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
    /// The y axis starts at 0 (a load, a density): a quantity whose size is
    /// read against nothing.
    pub y_from_zero: bool,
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

/// A figure: title, the shared x axis with its unit, the panels top to
/// bottom (row by row when `columns` > 1: amplitude beside phase).
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    pub title: String,
    pub x_label: String,
    pub charts: Vec<Chart>,
    /// Panels a row (0 or 1: one column).
    pub columns: usize,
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
            columns: 1,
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

/// The title's lines at 18 px: one when it fits the width, else cut at its
/// dash (what it is — how it was found) or at spaces, never shrunk past
/// reading.
fn title_lines(title: &str, width: u32) -> Vec<String> {
    let fits = (width as f64 / (0.56 * 18.0)) as usize;
    if title.chars().count() <= fits {
        return vec![title.to_string()];
    }
    match title.split_once(" — ") {
        Some((what, how)) if what.chars().count() <= fits && how.chars().count() <= fits => {
            vec![what.to_string(), how.to_string()]
        }
        _ => wrapped(title, fits),
    }
}

/// The height the title takes: 40 px a line.
fn title_height(figure: &Figure, width: u32) -> u32 {
    12 + 28 * title_lines(&figure.title, width).len() as u32
}

/// A legend row: label, colour, dash pattern, stroke width.
type LegendEntry = (String, RGBColor, Option<(u32, u32)>, u32);

/// Drawn at this many times the figure's size and shown at 1/S by the SVG's
/// viewBox: plotters places points on whole pixels, and at 1 a smooth curve
/// comes out visibly jagged.
const S: u32 = 4;

/// The figure's legend when every panel has the same lines (RAOs by
/// heading, a single curve): drawn once under the title, across the figure,
/// in place of one a panel.
fn shared_legend(figure: &Figure) -> Option<Vec<LegendEntry>> {
    let first = figure.charts.first()?;
    let labels = |c: &Chart| c.lines.iter().map(|l| l.label.clone()).collect::<Vec<_>>();
    let plain = |c: &Chart| c.targets.is_empty() && c.events.is_empty() && c.band.is_none();
    let alike = figure
        .charts
        .iter()
        .all(|c| plain(c) && labels(c) == labels(first));
    // A single panel's legend says which line lies on which; across panels
    // that differs from one to the next, and is left out.
    let hidden = match (figure.charts.len(), chart_ranges(first)) {
        (1, Some((_, (y0, y1)))) => coinciding(&first.lines, y1 - y0),
        _ => vec![],
    };
    (alike && !first.lines.is_empty()).then(|| {
        first
            .lines
            .iter()
            .enumerate()
            .map(|(k, line)| {
                let (colour, dash) = style(k, line.style);
                (legend_label(&first.lines, &hidden, k), colour, dash, 2)
            })
            .collect()
    })
}

/// The width of a shared legend's entry: its sample and its label.
fn entry_width(label: &str) -> u32 {
    60 + 8 * label.chars().count() as u32
}

/// Rows a shared legend takes across `width`.
fn legend_rows(legend: &[LegendEntry], width: u32) -> u32 {
    let (mut rows, mut x) = (1, 0);
    for (label, ..) in legend {
        let w = entry_width(label);
        if x > 0 && x + w > width - 40 {
            rows += 1;
            x = 0;
        }
        x += w;
    }
    rows
}

/// Draws the figure into an SVG file at `path`.
pub fn write_svg(path: &Path, figure: &Figure) -> Result<(), String> {
    let columns = figure.columns.max(1);
    let rows = figure.charts.len().max(1).div_ceil(columns);
    let width = if columns == 1 {
        1000u32
    } else {
        700 * columns as u32
    };
    let legend_height = shared_legend(figure).map_or(0, |l| 24 * legend_rows(&l, width));
    let height = 300 * rows as u32 + title_height(figure, width) + legend_height;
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

/// The x range every panel shares: the union of theirs.
fn shared_x(figure: &Figure) -> Option<(f64, f64)> {
    figure
        .charts
        .iter()
        .filter_map(chart_ranges)
        .map(|(x, _)| x)
        .reduce(|a, b| (a.0.min(b.0), a.1.max(b.1)))
}

/// The unit of an axis label, "x (m, forward)" → "m"; none without one.
fn unit_of_label(label: &str) -> Option<&str> {
    let inside = label.rsplit_once('(')?.1.split_once(')')?.0;
    let unit = inside.split(',').next()?.trim();
    (!unit.is_empty()).then_some(unit)
}

/// Draws the figure of canvas size (width, height) into `svg`, at S times
/// that size.
fn draw(svg: &mut String, figure: &Figure, (width, height): (u32, u32)) -> Result<(), String> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let columns = figure.columns.max(1);
    let rows = figure.charts.len().max(1).div_ceil(columns);
    let shared = shared_legend(figure);
    let legend_width = if shared.is_some() { 0 } else { 230 * S };
    let root = SVGBackend::with_string(svg, (width * S, height * S)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    // The title centred by the SVG itself (text-anchor), not by an estimate
    // of the font's width.
    for (k, line) in title_lines(&figure.title, width).into_iter().enumerate() {
        root.draw(&Text::new(
            line,
            ((width * S / 2) as i32, ((8 + 28 * k as u32) * S) as i32),
            ("sans-serif", 18 * S)
                .into_font()
                .into_text_style(&root)
                .pos(Pos::new(HPos::Center, VPos::Top)),
        ))
        .map_err(err)?;
    }
    let (_, root) = root.split_vertically(title_height(figure, width) * S);
    let root = match &shared {
        Some(legend) => {
            let (top, rest) = root.split_vertically(24 * S * legend_rows(legend, width));
            draw_shared_legend(&top, legend, width)?;
            rest
        }
        None => root,
    };
    let Some((x0, x1)) = shared_x(figure) else {
        return root.present().map_err(err);
    };
    let areas = root.split_evenly((rows, columns));
    for (chart, area) in figure.charts.iter().zip(areas.iter()) {
        draw_panel(area, chart, &figure.x_label, (x0, x1), legend_width)?;
    }
    root.present().map_err(err)
}

/// One panel on `area`: its axes over the shared x range, its band, events,
/// lines and targets, and (`legend_width` > 0) its legend to the right.
fn draw_panel(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    chart: &Chart,
    x_label: &str,
    (x0, x1): (f64, f64),
    legend_width: u32,
) -> Result<(), String> {
    let panel_width = area.dim_in_pixel().0;
    let (plot_area, legend_area) = area.split_horizontally(panel_width - legend_width);
    let Some((_, (y0, y1))) = chart_ranges(chart) else {
        return Ok(());
    };
    let y0 = if chart.y_from_zero && y0 > 0.0 {
        0.0
    } else {
        y0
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
        .x_desc(x_label)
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
    if legend_width > 0 {
        let unit = unit_of_label(x_label);
        draw_legend(&legend_area, &legend, &chart.events, (x_step, unit))?;
    }
    Ok(())
}

/// A legend entry's sample: its line, dashed as drawn, from x0 to x1.
fn draw_sample(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    (x0, x1, y): (i32, i32, i32),
    colour: RGBColor,
    dash: Option<(u32, u32)>,
    width: u32,
) -> Result<(), String> {
    let s = S as i32;
    let shape = match dash {
        None => vec![((x0, y), (x1, y))],
        Some((on, off)) => {
            let mut segments = Vec::new();
            let mut x = x0;
            while x < x1 {
                segments.push(((x, y), ((x + on as i32 * s).min(x1), y)));
                x += (on + off) as i32 * s;
            }
            segments
        }
    };
    for (a, b) in shape {
        area.draw(&PathElement::new(
            vec![a, b],
            colour.stroke_width((width + 1) * S),
        ))
        .map_err(err)?;
    }
    Ok(())
}

/// The shared legend: entries side by side, as many rows as they need.
fn draw_shared_legend(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    legend: &[LegendEntry],
    width: u32,
) -> Result<(), String> {
    let s = S as i32;
    let (mut x, mut y): (i32, i32) = (90, 12);
    for (label, colour, dash, line_width) in legend {
        let w = entry_width(label) as i32;
        if x > 90 && x + w > width as i32 - 40 {
            x = 90;
            y += 24;
        }
        draw_sample(
            area,
            (x * s, (x + 30) * s, y * s),
            *colour,
            *dash,
            *line_width,
        )?;
        area.draw(&Text::new(
            label.clone(),
            ((x + 38) * s, (y - 8) * s),
            ("sans-serif", 15 * S),
        ))
        .map_err(err)?;
        x += w;
    }
    Ok(())
}

/// Line `k`'s legend label; a line that lies on an earlier one
/// (`hidden`: (later, earlier) pairs) says so by the earlier one's name (the
/// legend wraps a long label).
fn legend_label(lines: &[Line], hidden: &[(usize, usize)], k: usize) -> String {
    let line = &lines[k];
    match hidden.iter().find(|(later, _)| *later == k) {
        Some((_, earlier)) => format!("{} (on {})", line.label, lines[*earlier].label),
        None => line.label.clone(),
    }
}

/// A label cut at spaces into lines of at most `width` characters.
fn wrapped(label: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in label.split(' ') {
        match lines.last_mut() {
            Some(last) if last.chars().count() + 1 + word.chars().count() <= width => {
                last.push(' ');
                last.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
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

/// The legend beside the data: one entry a row (a long label wrapped), and
/// the events below with their position in the x axis' unit.
fn draw_legend(
    legend_area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    legend: &[LegendEntry],
    events: &[(f64, String)],
    (x_step, unit): (f64, Option<&str>),
) -> Result<(), String> {
    let s = S as i32;
    let mut y = 16 * s;
    for (label, colour, dash, width) in legend {
        draw_sample(legend_area, (8 * s, 38 * s, y), *colour, *dash, *width)?;
        for (k, part) in wrapped(label, 22).into_iter().enumerate() {
            if k > 0 {
                y += 18 * s;
            }
            legend_area
                .draw(&Text::new(
                    part,
                    (46 * s, y - 8 * s),
                    ("sans-serif", 15 * S),
                ))
                .map_err(err)?;
        }
        y += 22 * s;
    }
    for (x, label) in events {
        let at = match unit {
            Some(unit) => format!("{} {unit}", tick_label(*x, x_step)),
            None => tick_label(*x, x_step),
        };
        legend_area
            .draw(&Text::new(
                format!("┆ {label} at {at}"),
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
    // A point that is not finite breaks the line (a phase wrapping round,
    // a phase left out where the motion vanishes): no segment joins across.
    for piece in points.split(|p| !(p.0.is_finite() && p.1.is_finite())) {
        let pts = piece.iter().copied();
        match dash {
            None => c
                .draw_series(LineSeries::new(pts, colour.stroke_width(width * S)))
                .map(|_| ())
                .map_err(err)?,
            Some((on, off)) => c
                .draw_series(DashedLineSeries::new(
                    pts,
                    on * S,
                    off * S,
                    colour.stroke_width(width * S),
                ))
                .map(|_| ())
                .map_err(err)?,
        }
    }
    Ok(())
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
    fn a_long_legend_label_wraps_at_spaces() {
        assert_eq!(
            wrapped("heave, coupled (on heave, decoupled)", 22),
            vec!["heave, coupled (on", "heave, decoupled)"]
        );
        assert_eq!(wrapped("SF", 22), vec!["SF"]);
    }

    #[test]
    fn an_axis_label_gives_its_unit() {
        assert_eq!(unit_of_label("x (m, forward)"), Some("m"));
        assert_eq!(unit_of_label("wave period T (s)"), Some("s"));
        assert_eq!(unit_of_label("heel"), None);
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
