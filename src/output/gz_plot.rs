//! Righting-lever figures as SVG (plotters): `hydro stability`'s GZ curve
//! with the weather criterion, and `hydro damage`'s residual curves, one
//! panel a case. Each panel draws what its criteria judge (the heeling
//! levers and the angles they give, the equilibrium, the residual range,
//! the openings' immersion) and lists each criterion with its verdict
//! beside the data, so that a failing condition reads as one.
//!
//! The figure of a box barge's condition: the curve drawn is the analysis's own,
//! and with no wind data there is no weather panel.
//!
//! ```
//! use hydro::output::gz_plot::write_gz_svg;
//! use hydro::output::results::stability::stability_figure;
//! use hydro::physics::loading::large_angle::{FreeSurface, LoadItem, StabilityRequest, analyse};
//! use hydro::physics::mesh::{Mesh, hull_datum};
//! use hydro::physics::Vector3;
//!
//! let mesh = Mesh::cuboid(Vector3::new(-30.0, -6.0, -4.0), Vector3::new(30.0, 6.0, 3.0));
//! let items = [LoadItem {
//!     name: "lightship".into(),
//!     mass: 1025.0 * 60.0 * 12.0 * 3.0,
//!     centre: Vector3::new(0.0, 0.0, -1.0),
//!     free_surface_moments: [0.0; 2],
//! }];
//! let heels: Vec<f64> = (0..=60).map(|d| (d as f64).to_radians()).collect();
//! let datum = hull_datum(&mesh, None, None).unwrap();
//! let request = StabilityRequest { mesh: &mesh, rho: 1025.0, g: 9.81, datum, items: &items, liquids: &[], free_surface: FreeSurface::Shift, openings: &[], wind: None, heels: &heels, criteria: &hydro::physics::loading::large_angle::is_code_2008() };
//! let a = analyse(&request).unwrap();
//! let figure = stability_figure("barge", "IS Code", &a);
//! assert!(figure.weather.is_none());
//! assert_eq!(figure.panels[0].gm, Some(a.gm_corrected));
//! let path = std::env::temp_dir().join(format!("hydro-doc-gz-{}.svg", std::process::id()));
//! write_gz_svg(&path, &figure).unwrap();
//! let svg = std::fs::read_to_string(&path).unwrap();
//! assert!(svg.contains("righting lever at free trim") && !svg.contains("severe wind"));
//! std::fs::remove_file(&path).unwrap();
//! ```

use super::plot::{PALETTE, tick_label};
use crate::physics::loading::large_angle::GzCurve;
use crate::physics::loading::large_angle::criteria::Weather;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

// Okabe–Ito, as every plot: blue for GZ, vermillion for the weather levers,
// flooding and failures, bluish green for the deck edge, the fourth colour
// for a curve compared with GZ, and the rest for heeling levers.
const LINE: RGBColor = PALETTE[0];
const ACCENT: RGBColor = PALETTE[1];
const DECK: RGBColor = PALETTE[2];
const COMPARED: RGBColor = PALETTE[3];
const GREY: RGBColor = RGBColor(120, 120, 120);
const HEELING: [RGBColor; 3] = [PALETTE[4], PALETTE[5], PALETTE[6]];

/// A figure: its title, the lever panels top to bottom, and the weather
/// criterion below them (drawn on its curve, radians).
pub struct GzFigure {
    pub title: String,
    pub panels: Vec<GzPanel>,
    pub weather: Option<(Weather, GzCurve)>,
}

/// One panel: heel (°) against lever (m), with what its criteria judge.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GzPanel {
    /// Above the panel, with the verdict: "case fore peak: pass".
    pub caption: String,
    pub lines: Vec<GzLine>,
    /// GM (m) drawn as the slope reaching GM at 57.3°.
    pub gm: Option<f64>,
    /// The area under the first line between two heels (°), shaded.
    pub shaded: Option<Shade>,
    /// Vertical marks at a heel (°), labelled on the data.
    pub marks: Vec<Mark>,
    /// The largest lever (heel °, lever m), dotted and labelled.
    pub maximum: Option<(f64, f64)>,
    /// Above the verdicts: the criteria's name.
    pub criteria: String,
    pub verdicts: Vec<Verdict>,
    /// A line under the verdicts (why a curve ends early).
    pub note: Option<String>,
}

/// A curve of a panel.
#[derive(Debug, Clone, PartialEq)]
pub struct GzLine {
    pub label: String,
    /// (heel °, lever m).
    pub points: Vec<(f64, f64)>,
    pub kind: LineKind,
}

/// What a curve is, which sets how it is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LineKind {
    /// The righting lever judged (blue, solid).
    Righting,
    /// Another righting lever beside it (purple).
    Compared,
    /// The righting lever past where the criteria stop reading it (grey,
    /// dashed): beyond an opening's immersion.
    Beyond,
    /// The k-th heeling lever (orange, sky blue, black, dashed).
    Heeling(usize),
}

/// A shaded area under the judged curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Shade {
    pub from_deg: f64,
    pub to_deg: f64,
    pub label: String,
}

/// A vertical mark.
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    pub at_deg: f64,
    pub label: String,
    pub kind: MarkKind,
}

/// What a mark is, which sets its colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MarkKind {
    /// A reference angle (30°, 40°): grey.
    Reference,
    DeckEdge,
    /// An opening immersed: vermillion.
    Flooding,
    /// An angle a criterion judges, in the colour of the k-th heeling lever
    /// (`None`: black).
    Judged(Option<usize>),
}

/// A criterion as the panel lists it.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    pub rule: String,
    pub criterion: String,
    /// `>=` or `<=`.
    pub bound: String,
    pub required: Option<f64>,
    pub attained: Option<f64>,
    /// As the tables write it: `m`, `m_rad`, `deg`, `1`.
    pub unit: String,
    pub pass: Option<bool>,
}

impl Verdict {
    /// "pass", "FAIL" or "not assessed".
    pub fn word(&self) -> &'static str {
        match self.pass {
            Some(true) => "pass",
            Some(false) => "FAIL",
            None => "not assessed",
        }
    }

    /// "4.614° ≤ 5°": the attained value against the required one.
    fn values(&self) -> String {
        let unit = match self.unit.as_str() {
            "deg" => "°",
            "m_rad" => " m·rad",
            "m" => " m",
            _ => "",
        };
        let bound = if self.bound == "<=" { "≤" } else { "≥" };
        let value = |v: Option<f64>| v.map_or("–".to_string(), |v| format!("{}{unit}", short(v)));
        format!("{} {bound} {}", value(self.attained), value(self.required))
    }
}

/// Four significant figures, no trailing zeros: 0.1258874 → 0.1259.
fn short(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return "0".into();
    }
    let decimals = (3 - v.abs().log10().floor() as i32).clamp(0, 8) as usize;
    let text = format!("{v:.decimals$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    };
    if text == "-0" { "0".into() } else { text }
}

/// The words of `text` in lines of at most `width` characters.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split_whitespace() {
        match lines.last_mut() {
            Some(line) if line.chars().count() + 1 + word.chars().count() <= width => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

/// The lever of a polyline at heel `x` (linear between its points; `None`
/// outside them).
pub fn lever_at(points: &[(f64, f64)], x: f64) -> Option<f64> {
    let k = points.windows(2).position(|w| w[0].0 <= x && x <= w[1].0)?;
    let (a, b) = (points[k], points[k + 1]);
    let t = if b.0 > a.0 {
        (x - a.0) / (b.0 - a.0)
    } else {
        0.0
    };
    Some(a.1 + t * (b.1 - a.1))
}

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

/// The figure's width, the verdict column's within it, and a panel's
/// height: enough for its verdicts.
const WIDTH: u32 = 1280;
const VERDICT_WIDTH: u32 = 330;
const LINE_HEIGHT: u32 = 15;

/// The rows of a panel's verdict column: (text, colour, size) each.
fn verdict_rows(panel: &GzPanel) -> Vec<(String, RGBColor, u32)> {
    let mut rows = vec![];
    for line in wrap(&panel.criteria, 44) {
        rows.push((line, BLACK, 14));
    }
    for v in &panel.verdicts {
        let colour = match v.pass {
            Some(false) => ACCENT,
            Some(true) => BLACK,
            None => GREY,
        };
        rows.push((
            format!("{} {}: {}", v.word(), v.rule, v.values()),
            colour,
            13,
        ));
        for line in wrap(&v.criterion, 52) {
            rows.push((format!("    {line}"), GREY, 11));
        }
    }
    if let Some(note) = &panel.note {
        rows.push((String::new(), BLACK, 11));
        for line in wrap(note, 50) {
            rows.push((line, BLACK, 12));
        }
    }
    rows
}

fn panel_height(panel: &GzPanel) -> u32 {
    (60 + LINE_HEIGHT * verdict_rows(panel).len() as u32).max(400)
}

/// Draws the figure into an SVG file at `path`.
pub fn write_gz_svg(path: &Path, fig: &GzFigure) -> Result<(), String> {
    let mut svg = String::new();
    draw_gz(&mut svg, fig).map_err(|e| format!("{}: {e}", path.display()))?;
    super::file_write::write_atomically(path, svg.as_bytes()).map_err(|e| e.to_string())
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

type Panel<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A panel's chart: its caption, its ranges (heel in degrees, lever in
/// metres), and its grid labelled every 10° and 0.1 m.
fn panel_chart<'a, 'b>(
    area: &'a Area<'b>,
    caption: &str,
    (x, y): (std::ops::Range<f64>, std::ops::Range<f64>),
    y_desc: &str,
) -> Result<Panel<'a, 'b>, String> {
    let (x_step, y_step) = ((x.end - x.start) / 10.0, (y.end - y.start) / 10.0);
    let mut chart = ChartBuilder::on(area)
        .margin(14)
        .margin_right(30)
        .x_label_area_size(36)
        .y_label_area_size(64)
        .caption(caption, ("sans-serif", 17))
        .build_cartesian_2d(x, y)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("heel φ (°)")
        .y_desc(y_desc)
        .x_label_formatter(&|v| tick_label(*v, x_step))
        .y_label_formatter(&|v| tick_label(*v, y_step))
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
        .draw()
        .map_err(err)?;
    Ok(chart)
}

/// The panel's legend at `position`, on a near-white ground.
fn draw_series_labels<'a, 'b: 'a>(
    chart: &mut Panel<'a, 'b>,
    position: SeriesLabelPosition,
) -> Result<(), String> {
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(err)
}

/// A line's colour and dash (on, off px; `None` solid).
fn line_style(kind: LineKind) -> (RGBColor, Option<(u32, u32)>, u32) {
    match kind {
        LineKind::Righting => (LINE, None, 2),
        LineKind::Compared => (COMPARED, None, 2),
        LineKind::Beyond => (GREY, Some((6, 4)), 2),
        LineKind::Heeling(k) => (HEELING[k % HEELING.len()], Some((10, 4)), 2),
    }
}

fn mark_colour(kind: MarkKind) -> RGBColor {
    match kind {
        MarkKind::Reference => GREY,
        MarkKind::DeckEdge => DECK,
        MarkKind::Flooding => ACCENT,
        MarkKind::Judged(Some(k)) => HEELING[k % HEELING.len()],
        MarkKind::Judged(None) => BLACK,
    }
}

/// The heel and lever ranges of a panel: heels from 0 to the last point,
/// levers over the lines (and 0, and the GM slope within twice the curve).
fn panel_ranges(panel: &GzPanel) -> (f64, f64, f64, f64) {
    let points = || panel.lines.iter().flat_map(|l| l.points.iter());
    let x_max = points()
        .map(|p| p.0)
        .chain(panel.marks.iter().map(|m| m.at_deg))
        .fold(0.0f64, f64::max)
        .max(1.0);
    let (mut y_lo, mut y_hi) = points()
        .filter(|p| p.0 >= 0.0)
        .fold((0.0f64, 0.0f64), |(l, h), p| (l.min(p.1), h.max(p.1)));
    if let Some(gm) = panel.gm {
        y_hi = y_hi.max(gm.min(2.0 * y_hi.max(0.1)));
    }
    let pad = 0.08 * (y_hi - y_lo).max(0.05);
    y_lo -= pad;
    y_hi += pad;
    (0.0, x_max, y_lo, y_hi)
}

/// One lever panel: its lines, GM slope, shading, marks and maximum, the
/// legend inside, the verdicts to the right.
fn draw_lever_panel(area: &Area, panel: &GzPanel) -> Result<(), String> {
    let (plot_area, verdict_area) = area.split_horizontally(WIDTH - VERDICT_WIDTH);
    let (x0, x_max, y_lo, y_hi) = panel_ranges(panel);
    let mut chart = panel_chart(
        &plot_area,
        &panel.caption,
        (x0..x_max, y_lo..y_hi),
        "lever (m)",
    )?;
    if let (Some(shade), Some(judged)) = (&panel.shaded, panel.lines.first()) {
        let (from, to) = (shade.from_deg, shade.to_deg);
        let shaded: Vec<(f64, f64)> = (0..=200)
            .map(|k| from + (to - from) * k as f64 / 200.0)
            .filter_map(|d| Some((d, lever_at(&judged.points, d)?)))
            .collect();
        chart
            .draw_series(AreaSeries::new(shaded, 0.0, LINE.mix(0.12)))
            .map_err(err)?
            .label(shade.label.as_str())
            .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 18, y + 5)], LINE.mix(0.2).filled()));
    }
    for line in &panel.lines {
        let (colour, dash, width) = line_style(line.kind);
        let points = line.points.iter().copied().filter(|p| p.0 >= 0.0);
        let style = colour.stroke_width(width);
        let drawn = match dash {
            None => chart.draw_series(LineSeries::new(points, style)),
            Some((on, off)) => chart.draw_series(DashedLineSeries::new(points, on, off, style)),
        }
        .map_err(err)?;
        // The legend's sample: solid, or with a gap as the line's dashes.
        let (a, b) = if dash.is_some() { (7, 11) } else { (9, 9) };
        drawn.label(line.label.as_str()).legend(move |(x, y)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (a, 0)], style)
                + PathElement::new(vec![(b, 0), (18, 0)], style)
        });
    }
    if let Some(gm) = panel.gm {
        let slope_end = 57.3f64.min(x_max);
        chart
            .draw_series(DashedLineSeries::new(
                vec![(0.0, 0.0), (slope_end, gm * slope_end / 57.3)],
                6,
                4,
                BLACK.stroke_width(1),
            ))
            .map_err(err)?
            .label(format!("GM = {gm:.3} m at 57.3°"))
            .legend(|(x, y)| {
                EmptyElement::at((x, y))
                    + PathElement::new(vec![(0, 0), (6, 0)], BLACK)
                    + PathElement::new(vec![(10, 0), (16, 0)], BLACK)
            });
    }
    draw_marks(&mut chart, &panel.marks, x_max, (y_lo, y_hi))?;
    if let Some((x, y)) = panel.maximum {
        chart
            .draw_series(std::iter::once(Circle::new((x, y), 4, ACCENT.filled())))
            .map_err(err)?
            .label(format!("GZ max {y:.3} m at {x:.1}°"))
            .legend(|(x, y)| Circle::new((x + 9, y), 4, ACCENT.filled()));
    }
    // The legend where the curve is not: under a rising curve (the lower
    // right) when it ends high, else the lower left.
    let ends_high = panel
        .lines
        .first()
        .and_then(|l| l.points.last())
        .is_some_and(|p| p.1 > 0.5 * (y_lo + y_hi));
    draw_series_labels(
        &mut chart,
        if ends_high {
            SeriesLabelPosition::LowerRight
        } else {
            SeriesLabelPosition::LowerLeft
        },
    )?;
    draw_verdicts(&verdict_area, panel)
}

/// The criteria and their verdicts, one under another, in the column right
/// of the data.
fn draw_verdicts(area: &Area, panel: &GzPanel) -> Result<(), String> {
    let mut y = 40;
    for (text, colour, size) in verdict_rows(panel) {
        area.draw(&Text::new(
            text,
            (4, y),
            ("sans-serif", size).into_font().color(&colour),
        ))
        .map_err(err)?;
        y += LINE_HEIGHT as i32;
    }
    Ok(())
}

/// The marks as vertical lines labelled one under another (so that close
/// marks do not overprint), each in its colour.
fn draw_marks(
    chart: &mut Panel,
    marks: &[Mark],
    x_max: f64,
    (y_lo, y_hi): (f64, f64),
) -> Result<(), String> {
    let drawn = marks.iter().filter(|m| m.at_deg <= x_max + 1e-9);
    for (i, mark) in drawn.enumerate() {
        let colour = mark_colour(mark.kind);
        let x = mark.at_deg;
        let series = match mark.kind {
            MarkKind::Judged(_) => chart.draw_series(DashedLineSeries::new(
                vec![(x, y_lo), (x, y_hi)],
                5,
                3,
                colour.stroke_width(2),
            )),
            _ => chart.draw_series(LineSeries::new(
                vec![(x, y_lo), (x, y_hi)],
                colour.stroke_width(1),
            )),
        };
        series.map_err(err)?;
        // Labels right of their line, or left of it near the right edge.
        let right = x < 0.75 * x_max;
        let at = (
            if right {
                x + 0.006 * x_max
            } else {
                x - 0.006 * x_max
            },
            y_hi - (0.04 + 0.055 * i as f64) * (y_hi - y_lo),
        );
        let pos = if right {
            Pos::new(HPos::Left, VPos::Top)
        } else {
            Pos::new(HPos::Right, VPos::Top)
        };
        chart
            .draw_series(std::iter::once(Text::new(
                mark.label.clone(),
                at,
                ("sans-serif", 13).into_font().color(&colour).pos(pos),
            )))
            .map_err(err)?;
    }
    Ok(())
}

/// The weather criterion: l_w1, l_w2, the areas a and b, and θ0 − θ1, θ0, θ2.
fn draw_weather_panel(area: &Area, w: &Weather, curve: &GzCurve) -> Result<(), String> {
    let (area, _) = area.split_horizontally(WIDTH - VERDICT_WIDTH);
    let (start, end) = curve.range();
    let from = (w.theta0 - w.theta1 - 3f64.to_radians()).max(start);
    let to = (w.theta2 + 10f64.to_radians()).min(end);
    let line: Vec<(f64, f64)> = (0..=400)
        .map(|k| from + (to - from) * k as f64 / 400.0)
        .map(|r| (r.to_degrees(), curve.value(r)))
        .collect();
    let (lo, hi) = line
        .iter()
        .fold((0.0f64, w.lw2), |(l, h), p| (l.min(p.1), h.max(p.1)));
    let pad = 0.08 * (hi - lo).max(0.05);
    let mut chart = panel_chart(
        &area,
        "severe wind and rolling (IS Code 2.3)",
        (from.to_degrees()..to.to_degrees(), (lo - pad)..(hi + pad)),
        "lever (m)",
    )?;
    let band = |a: f64, b: f64| -> Vec<(f64, f64)> {
        let mut poly: Vec<(f64, f64)> = (0..=100)
            .map(|k| a + (b - a) * k as f64 / 100.0)
            .map(|r| (r.to_degrees(), curve.value(r)))
            .collect();
        poly.push((b.to_degrees(), w.lw2));
        poly.push((a.to_degrees(), w.lw2));
        poly
    };
    chart
        .draw_series(std::iter::once(Polygon::new(
            band(w.theta0 - w.theta1, w.theta_r),
            ACCENT.mix(0.25),
        )))
        .map_err(err)?
        .label(format!("area a = {:.4} m·rad", w.area_a))
        .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 18, y + 5)], ACCENT.mix(0.3).filled()));
    chart
        .draw_series(std::iter::once(Polygon::new(
            band(w.theta_r, w.theta2),
            DECK.mix(0.25),
        )))
        .map_err(err)?
        .label(format!("area b = {:.4} m·rad", w.area_b))
        .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 18, y + 5)], DECK.mix(0.3).filled()));
    chart
        .draw_series(LineSeries::new(line.iter().copied(), LINE.stroke_width(2)))
        .map_err(err)?
        .label("GZ")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], LINE.stroke_width(2)));
    let (x0, x1) = (from.to_degrees(), to.to_degrees());
    for (level, label, style) in [
        (
            w.lw1,
            format!("lw1 = {:.3} m", w.lw1),
            BLACK.stroke_width(1),
        ),
        (
            w.lw2,
            format!("lw2 = {:.3} m", w.lw2),
            ACCENT.stroke_width(1),
        ),
    ] {
        chart
            .draw_series(LineSeries::new(vec![(x0, level), (x1, level)], style))
            .map_err(err)?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
    }
    for (angle, label) in [
        (w.theta0 - w.theta1, "θ0 − θ1"),
        (w.theta0, "θ0"),
        (w.theta2, "θ2"),
    ] {
        let x = angle.to_degrees();
        chart
            .draw_series(DashedLineSeries::new(
                vec![(x, lo - pad), (x, hi + pad)],
                4,
                4,
                RGBColor(90, 90, 90).stroke_width(1),
            ))
            .map_err(err)?;
        chart
            .draw_series(std::iter::once(Text::new(
                format!("{label} = {x:.1}°"),
                (x + 0.4, lo - pad + 0.05 * (hi - lo)),
                ("sans-serif", 13).into_font(),
            )))
            .map_err(err)?;
    }
    draw_series_labels(&mut chart, SeriesLabelPosition::UpperLeft)?;
    Ok(())
}

fn draw_gz(svg: &mut String, fig: &GzFigure) -> Result<(), String> {
    const WEATHER_HEIGHT: u32 = 400;
    let heights: Vec<u32> = fig.panels.iter().map(panel_height).collect();
    let title = 40;
    let height = title
        + heights.iter().sum::<u32>()
        + if fig.weather.is_some() {
            WEATHER_HEIGHT
        } else {
            0
        };
    let root = SVGBackend::with_string(svg, (WIDTH, height.max(title + 1))).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(&fig.title, ("sans-serif", 22)).map_err(err)?;
    let mut rest = root;
    for (panel, h) in fig.panels.iter().zip(&heights) {
        let (this, below) = rest.split_vertically(*h);
        draw_lever_panel(&this, panel)?;
        rest = below;
    }
    if let Some((w, curve)) = &fig.weather {
        draw_weather_panel(&rest, w, curve)?;
    }
    rest.present().map_err(err)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_read_with_four_figures_and_their_unit() {
        let v = Verdict {
            rule: "crane".into(),
            criterion: "heel under the crane lever".into(),
            bound: "<=".into(),
            required: Some(5.0),
            attained: Some(4.614067),
            unit: "deg".into(),
            pass: Some(true),
        };
        assert_eq!(v.values(), "4.614° ≤ 5°");
        assert_eq!(short(0.1258874), "0.1259");
        assert_eq!(short(-9.398880), "-9.399");
        assert_eq!(short(0.0175), "0.0175");
        assert_eq!(short(1234.5678), "1235");
    }

    #[test]
    fn words_wrap_within_the_width() {
        let lines = wrap("final waterline below openings of progressive flooding", 20);
        assert!(lines.iter().all(|l| l.chars().count() <= 20));
        assert_eq!(
            lines.join(" "),
            "final waterline below openings of progressive flooding"
        );
    }

    #[test]
    fn a_polyline_is_read_between_its_points() {
        let p = [(0.0, 0.0), (10.0, 1.0), (20.0, 0.0)];
        assert_eq!(lever_at(&p, 5.0), Some(0.5));
        assert_eq!(lever_at(&p, 15.0), Some(0.5));
        assert_eq!(lever_at(&p, 25.0), None);
    }
}
