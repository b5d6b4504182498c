//! The report's charts, as SVG strings (plotters): speed against accuracy
//! with the Pareto front, stability of the recurrences along long spans,
//! and the segment methods against their exponent k.

use crate::stability::Curve;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;

/// One method as a point of the speed/accuracy chart.
#[derive(Debug, Clone)]
pub struct SpeedPoint {
    /// Method name.
    pub method: String,
    /// Nanoseconds per covered pixel.
    pub ns_per_px: f64,
    /// Max error, LSB.
    pub max_err: f64,
    /// Mean error, LSB.
    pub mean_err: f64,
}

const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Indices of the Pareto-optimal points (no other point is both faster and
/// at most as wrong), sorted by speed.
#[must_use]
pub fn pareto(points: &[(f64, f64)]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..points.len()).collect();
    idx.sort_by(|&a, &b| {
        points[a]
            .0
            .total_cmp(&points[b].0)
            .then(points[a].1.total_cmp(&points[b].1))
    });
    let mut best = f64::INFINITY;
    idx.into_iter()
        .filter(|&i| {
            let keep = points[i].1 < best;
            if keep {
                best = points[i].1;
            }
            keep
        })
        .collect()
}

fn err_axis(e: f64) -> f64 {
    e.max(0.01)
}

/// Speed against max and mean error, one panel each; the Pareto front of
/// each panel drawn as a line.
#[must_use]
pub fn speed_accuracy(title: &str, points: &[SpeedPoint]) -> String {
    two_panels((1100, 460), |panels| {
        let x_max = points.iter().map(|p| p.ns_per_px).fold(1.0, f64::max) * 1.1;
        let y_max = points.iter().map(|p| p.max_err).fold(1.0, f64::max) * 2.0;
        for (panel, (label, pick)) in panels.iter().zip([
            (
                "max error (LSB)",
                (|p: &SpeedPoint| p.max_err) as fn(&SpeedPoint) -> f64,
            ),
            ("mean error (LSB)", |p: &SpeedPoint| p.mean_err),
        ]) {
            let Ok(mut chart) = ChartBuilder::on(panel)
                .caption(
                    format!("{title}: ns/px against {label}"),
                    ("sans-serif", 16),
                )
                .margin(10)
                .x_label_area_size(36)
                .y_label_area_size(52)
                .build_cartesian_2d(0.0..x_max, (0.01..y_max).log_scale())
            else {
                continue;
            };
            chart
                .configure_mesh()
                .x_desc("ns per covered pixel (host, median)")
                .y_desc(label)
                .draw()
                .ok();
            let xy: Vec<(f64, f64)> = points
                .iter()
                .map(|p| (p.ns_per_px, err_axis(pick(p))))
                .collect();
            let front: Vec<(f64, f64)> = pareto(&xy).into_iter().map(|i| xy[i]).collect();
            chart
                .draw_series(LineSeries::new(
                    front,
                    ShapeStyle::from(&RED).stroke_width(2),
                ))
                .ok();
            for (k, (p, &(x, y))) in points.iter().zip(&xy).enumerate() {
                let c = PALETTE[k % PALETTE.len()];
                chart.draw_series([Circle::new((x, y), 4, c.filled())]).ok();
                chart
                    .draw_series([Text::new(
                        p.method.clone(),
                        (x, y),
                        ("sans-serif", 11).into_font().color(&c),
                    )])
                    .ok();
            }
        }
    })
}

/// Arithmetic error against span length, log-log, per recurrence; solid
/// for exact seeds, thin for rounded seeds; the 0.5 LSB line.
#[must_use]
pub fn stability(curves: &[Curve]) -> String {
    let mut svg = String::new();
    draw_stability(&mut svg, curves);
    svg
}

fn draw_stability(svg: &mut String, curves: &[Curve]) {
    {
        let root = SVGBackend::with_string(svg, (1000, 560)).into_drawing_area();
        root.fill(&WHITE).ok();
        let Ok(mut chart) = ChartBuilder::on(&root)
            .caption(
                "arithmetic error against span length (exact seeds: thick, rounded seeds: thin)",
                ("sans-serif", 16),
            )
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(60)
            .build_cartesian_2d((1.0..4096.0f64).log_scale(), (1e-6..1e5f64).log_scale())
        else {
            return;
        };
        chart
            .configure_mesh()
            .x_desc("span length (px)")
            .y_desc("max |fixed - f64 quadric| (LSB)")
            .draw()
            .ok();
        chart
            .draw_series(LineSeries::new(
                [(1.0, 0.5), (4096.0, 0.5)],
                ShapeStyle::from(&BLACK).stroke_width(1),
            ))
            .ok();
        let methods: Vec<&str> = {
            let mut m: Vec<&str> = curves.iter().map(|c| c.method.as_str()).collect();
            m.dedup();
            m
        };
        for c in curves {
            let k = methods.iter().position(|m| *m == c.method).unwrap_or(0);
            let colour = PALETTE[k % PALETTE.len()];
            let width = if c.seeds == "exact" { 3 } else { 1 };
            let pts = c
                .error_at
                .iter()
                .map(|&(n, e)| (n as f64, e.clamp(1e-6, 1e5)));
            let series = chart
                .draw_series(LineSeries::new(
                    pts,
                    ShapeStyle::from(&colour).stroke_width(width),
                ))
                .ok();
            if let Some(s) = series {
                s.label(format!("{} ({})", c.method, c.seeds))
                    .legend(move |(x, y)| {
                        PathElement::new(
                            [(x, y), (x + 16, y)],
                            ShapeStyle::from(&colour).stroke_width(width),
                        )
                    });
            }
        }
        legend(&mut chart);
        root.present().ok();
    }
}

/// One segment exponent of the segment chart.
#[derive(Debug, Clone)]
pub struct SegmentPoint {
    /// Exponent.
    pub k: u8,
    /// `segments-k` max error and ns/px.
    pub segments: (f64, f64),
    /// `bisection-k` max error and ns/px.
    pub bisection: (f64, f64),
}

/// Error and ns/px against k for `segments-K` and `bisection-K`.
#[must_use]
pub fn segments(title: &str, points: &[SegmentPoint]) -> String {
    two_panels((1100, 420), |panels| {
        let k_max = f64::from(points.iter().map(|p| p.k).max().unwrap_or(1));
        type Pick = fn(&SegmentPoint) -> (f64, f64);
        let panels_spec: [(&str, Pick, bool); 2] = [
            ("max error (LSB)", |p| (p.segments.0, p.bisection.0), true),
            (
                "ns per covered pixel",
                |p| (p.segments.1, p.bisection.1),
                false,
            ),
        ];
        for (panel, (label, pick, log)) in panels.iter().zip(panels_spec) {
            let y_max = points
                .iter()
                .map(|p| pick(p).0.max(pick(p).1))
                .fold(1.0, f64::max)
                * 1.3;
            let caption = format!("{title}: {label} against k");
            let builder = |c: &mut ChartBuilder<'_, '_, SVGBackend<'_>>| {
                c.caption(caption.clone(), ("sans-serif", 16))
                    .margin(10)
                    .x_label_area_size(36)
                    .y_label_area_size(52);
            };
            let mut cb = ChartBuilder::on(panel);
            builder(&mut cb);
            let series = |pts: Vec<(f64, f64)>, c: RGBColor| {
                LineSeries::new(pts, ShapeStyle::from(&c).stroke_width(2))
            };
            let seg: Vec<(f64, f64)> = points
                .iter()
                .map(|p| (f64::from(p.k), err_axis(pick(p).0)))
                .collect();
            let bis: Vec<(f64, f64)> = points
                .iter()
                .map(|p| (f64::from(p.k), err_axis(pick(p).1)))
                .collect();
            let (seg, bis) = (series(seg, PALETTE[0]), series(bis, PALETTE[1]));
            if log {
                if let Ok(mut chart) = cb.build_cartesian_2d(0.0..k_max, (0.01..y_max).log_scale())
                {
                    draw_pair(&mut chart, label, seg, bis);
                }
            } else if let Ok(mut chart) = cb.build_cartesian_2d(0.0..k_max, 0.0..y_max) {
                draw_pair(&mut chart, label, seg, bis);
            }
        }
    })
}

/// An SVG of `size` px on white in two panels side by side, drawn by
/// `draw`.
fn two_panels(
    size: (u32, u32),
    draw: impl FnOnce(&[DrawingArea<SVGBackend<'_>, plotters::coord::Shift>]),
) -> String {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).ok();
        draw(&root.split_evenly((1, 2)));
        root.present().ok();
    }
    svg
}

/// The axes, the two series of the segment chart and their legend.
fn draw_pair<'a, DB, X, Y, S>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    y_label: &str,
    seg: S,
    bis: S,
) where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
    S: IntoIterator,
    S::Item: Drawable<DB>,
    for<'b> &'b S::Item: PointCollection<'b, (f64, f64)>,
{
    chart
        .configure_mesh()
        .x_desc("k (segments of 2^k px)")
        .y_desc(y_label)
        .draw()
        .ok();
    if let Ok(s) = chart.draw_series(seg) {
        s.label("segments-k")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 16, y)], PALETTE[0]));
    }
    if let Ok(s) = chart.draw_series(bis) {
        s.label("bisection-k")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 16, y)], PALETTE[1]));
    }
    legend(chart);
}

/// The series' legend, upper left on a light box.
fn legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(chart: &mut ChartContext<'a, DB, CT>) {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .ok();
}
