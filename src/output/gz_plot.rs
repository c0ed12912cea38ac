//! The GZ curve and the weather criterion as an SVG figure (plotters).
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
//! let figure = stability_figure("barge", &a);
//! assert!(figure.weather.is_none());
//! assert!((figure.gm - a.gm_corrected).abs() < 1e-12);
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

// Okabe–Ito, as every plot: blue for GZ, vermillion for the weather levers
// and flooding, bluish green for the deck edge, and the fourth colour for a
// curve compared with GZ.
const LINE: RGBColor = PALETTE[0];
const ACCENT: RGBColor = PALETTE[1];
const DECK: RGBColor = PALETTE[2];
const COMPARED: RGBColor = PALETTE[3];
use std::path::Path;

/// What the figure shows (angles in degrees, levers in metres).
pub struct GzFigure {
    pub title: String,
    /// (heel, corrected GZ) samples, and what they are.
    pub points: Vec<(f64, f64)>,
    pub label: String,
    /// Another corrected curve drawn beside it for comparison (the Code's
    /// GZ − FSM sin φ/Δ beside the liquids' true shift): its label and
    /// samples.
    pub comparison: Option<(String, Vec<(f64, f64)>)>,
    /// GM corrected (m): the slope at 57.3°.
    pub gm: f64,
    pub flooding_deg: Option<f64>,
    pub deck_edge_deg: Option<f64>,
    pub maximum: Option<(f64, f64)>,
    pub weather: Option<Weather>,
    /// The corrected curve (radians), for the weather panel's areas.
    pub curve: GzCurve,
}

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

/// Draws the GZ curve (with the GM slope, the 30° and 40° marks, the deck-edge
/// and flooding angles, the area to 40° or flooding shaded) and, when assessed,
/// the weather criterion (l_w1, l_w2, areas a and b) below it.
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
    let mut chart = ChartBuilder::on(area)
        .margin(14)
        .margin_right(30)
        .x_label_area_size(36)
        .y_label_area_size(64)
        .caption(caption, ("sans-serif", 16))
        .build_cartesian_2d(x, y)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("heel φ (°)")
        .y_desc(y_desc)
        .x_label_formatter(&|v| tick_label(*v, 10.0))
        .y_label_formatter(&|v| tick_label(*v, 0.1))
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
        .draw()
        .map_err(err)
}

/// The GZ curve with the GM slope, the 30° and 40° marks, the deck-edge and
/// flooding angles, and the area to 40° or flooding shaded.
fn draw_curve_panel(area: &Area, fig: &GzFigure) -> Result<(), String> {
    let on_the_side = |points: &[(f64, f64)]| -> Vec<(f64, f64)> {
        points.iter().copied().filter(|p| p.0 >= 0.0).collect()
    };
    let positive = on_the_side(&fig.points);
    let compared = fig
        .comparison
        .as_ref()
        .map(|(label, points)| (label, on_the_side(points)));
    let x_max = positive.last().map_or(90.0, |p| p.0);
    let (mut y_lo, mut y_hi) = positive
        .iter()
        .chain(compared.iter().flat_map(|(_, c)| c.iter()))
        .fold((0.0f64, 0.0f64), |(l, h), p| (l.min(p.1), h.max(p.1)));
    y_hi = y_hi.max(fig.gm.min(2.0 * y_hi.max(0.1)));
    let pad = 0.08 * (y_hi - y_lo).max(0.05);
    y_lo -= pad;
    y_hi += pad;
    let mut chart = panel_chart(
        area,
        "righting lever at free trim",
        (0.0..x_max, y_lo..y_hi),
        "GZ corrected (m)",
    )?;
    let limit = fig.flooding_deg.unwrap_or(40.0).min(40.0);
    let shaded: Vec<(f64, f64)> = (0..=200)
        .map(|k| limit * k as f64 / 200.0)
        .map(|d| (d, fig.curve.value(d.to_radians())))
        .collect();
    chart
        .draw_series(AreaSeries::new(shaded, 0.0, LINE.mix(0.12)))
        .map_err(err)?
        .label(format!("area 0–{limit:.1}°"))
        .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 18, y + 5)], LINE.mix(0.2).filled()));
    chart
        .draw_series(LineSeries::new(
            positive.iter().copied(),
            LINE.stroke_width(2),
        ))
        .map_err(err)?
        .label(fig.label.as_str())
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], LINE.stroke_width(2)));
    if let Some((label, points)) = &compared {
        chart
            .draw_series(LineSeries::new(
                points.iter().copied(),
                COMPARED.stroke_width(2),
            ))
            .map_err(err)?
            .label(label.as_str())
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], COMPARED.stroke_width(2)));
    }
    let slope_end = 57.3f64.min(x_max);
    chart
        .draw_series(DashedLineSeries::new(
            vec![(0.0, 0.0), (slope_end, fig.gm * slope_end / 57.3)],
            6,
            4,
            BLACK.stroke_width(1),
        ))
        .map_err(err)?
        .label(format!("GM = {:.3} m at 57.3°", fig.gm))
        // The legend's sample dashed as the line is: 6 on, 4 off over 18 px.
        .legend(|(x, y)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (6, 0)], BLACK)
                + PathElement::new(vec![(10, 0), (16, 0)], BLACK)
        });
    draw_marks(&mut chart, fig, x_max, (y_lo, y_hi))?;
    if let Some((x, y)) = fig.maximum {
        chart
            .draw_series(std::iter::once(Circle::new((x, y), 4, ACCENT.filled())))
            .map_err(err)?
            .label(format!("GZ max {y:.3} m at {x:.1}°"))
            .legend(|(x, y)| Circle::new((x + 9, y), 4, ACCENT.filled()));
    }
    draw_series_labels(&mut chart, SeriesLabelPosition::LowerLeft)?;

    Ok(())
}

/// The 30° and 40° marks and the deck-edge and flooding angles, as
/// vertical lines labelled one under another (so that close marks do not
/// overprint).
fn draw_marks(
    chart: &mut Panel,
    fig: &GzFigure,
    x_max: f64,
    (y_lo, y_hi): (f64, f64),
) -> Result<(), String> {
    let mut marks = vec![
        (30.0, "30°".to_string(), RGBColor(120, 120, 120)),
        (40.0, "40°".to_string(), RGBColor(120, 120, 120)),
    ];
    if let Some(d) = fig.deck_edge_deg {
        marks.push((d, format!("deck edge {d:.1}°"), DECK));
    }
    if let Some(f) = fig.flooding_deg {
        marks.push((f, format!("flooding {f:.1}°"), ACCENT));
    }
    for (i, (x, label, colour)) in marks.into_iter().enumerate() {
        if x <= x_max {
            chart
                .draw_series(LineSeries::new(
                    vec![(x, y_lo), (x, y_hi)],
                    colour.stroke_width(1),
                ))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    label,
                    (x + 0.5, y_hi - (0.05 + 0.06 * i as f64) * (y_hi - y_lo)),
                    ("sans-serif", 13).into_font().color(&colour),
                )))
                .map_err(err)?;
        }
    }
    Ok(())
}

/// The weather criterion: l_w1, l_w2, the areas a and b, and θ0 − θ1, θ0, θ2.
fn draw_weather_panel(area: &Area, fig: &GzFigure, w: &Weather) -> Result<(), String> {
    let (start, end) = fig.curve.range();
    let from = (w.theta0 - w.theta1 - 3f64.to_radians()).max(start);
    let to = (w.theta2 + 10f64.to_radians()).min(end);
    let line: Vec<(f64, f64)> = (0..=400)
        .map(|k| from + (to - from) * k as f64 / 400.0)
        .map(|r| (r.to_degrees(), fig.curve.value(r)))
        .collect();
    let (lo, hi) = line
        .iter()
        .fold((0.0f64, w.lw2), |(l, h), p| (l.min(p.1), h.max(p.1)));
    let pad = 0.08 * (hi - lo).max(0.05);
    let mut chart = panel_chart(
        area,
        "severe wind and rolling (IS Code 2.3)",
        (from.to_degrees()..to.to_degrees(), (lo - pad)..(hi + pad)),
        "lever (m)",
    )?;
    let band = |a: f64, b: f64| -> Vec<(f64, f64)> {
        let mut poly: Vec<(f64, f64)> = (0..=100)
            .map(|k| a + (b - a) * k as f64 / 100.0)
            .map(|r| (r.to_degrees(), fig.curve.value(r)))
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
        .label(format!("area a = {:.4} m rad", w.area_a))
        .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 18, y + 5)], ACCENT.mix(0.3).filled()));
    chart
        .draw_series(std::iter::once(Polygon::new(
            band(w.theta_r, w.theta2),
            DECK.mix(0.25),
        )))
        .map_err(err)?
        .label(format!("area b = {:.4} m rad", w.area_b))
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
                label.to_string(),
                (x + 0.4, lo - pad + 0.05 * (hi - lo)),
                ("sans-serif", 13).into_font(),
            )))
            .map_err(err)?;
    }
    draw_series_labels(&mut chart, SeriesLabelPosition::UpperLeft)?;
    Ok(())
}

fn draw_gz(svg: &mut String, fig: &GzFigure) -> Result<(), String> {
    let panels = if fig.weather.is_some() { 2 } else { 1 };
    let root = SVGBackend::with_string(svg, (960, 420 * panels)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(&fig.title, ("sans-serif", 22)).map_err(err)?;
    let areas = root.split_evenly((panels as usize, 1));
    draw_curve_panel(&areas[0], fig)?;
    if let Some(w) = &fig.weather {
        draw_weather_panel(&areas[1], fig, w)?;
    }
    root.present().map_err(err)
}
