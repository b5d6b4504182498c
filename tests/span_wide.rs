//! Long spans within 1/16 LSB: a triangle's
//! wide fit filled by `SpanMethod::Wide` stays within `WIDE_BOUND` raw of
//! the f64 quadric through the same six node values, at every pixel of
//! spans up to 4096 px; the Q16.16 fit filled by forward differences, the
//! control, does not.

use proptest::prelude::*;
use quadshade::intensity::Intensity;
use quadshade::point::{GridTriangle, SubpixelPoint};
use quadshade::quadric::{Nodes, Quadric};
use quadshade::raster::{Cull, Setup};
use quadshade::span::wide::{fill_wide, WIDE_BOUND};
use quadshade::span::AUTO_SEGMENT_BUDGET;
use quadshade::span::{fill_span, SpanMethod, SpanPath};

/// The P2 surface through `nodes` at pixel centre `(px, py)`, raw
/// Q16.16, in f64.
fn p2(tri: &[SubpixelPoint; 3], nodes: &Nodes, px: i32, py: i32) -> f64 {
    let p = tri.map(|v| (f64::from(v.x) / 256.0, f64::from(v.y) / 256.0));
    let (x, y) = (f64::from(px) + 0.5, f64::from(py) + 0.5);
    let cross = |a: (f64, f64), b: (f64, f64), c: (f64, f64)| {
        (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
    };
    let s = cross(p[0], p[1], p[2]);
    let w = [
        cross(p[1], p[2], (x, y)) / s,
        cross(p[2], p[0], (x, y)) / s,
        cross(p[0], p[1], (x, y)) / s,
    ];
    let i = |v: Intensity| f64::from(v.to_bits());
    (0..3)
        .map(|k| {
            i(nodes.vertex[k]) * w[k] * (2.0 * w[k] - 1.0)
                + 4.0 * i(nodes.midpoint[k]) * w[k] * w[(k + 1) % 3]
        })
        .sum()
}

/// The worst raw error of one row's span of `tri` under the wide fit and,
/// for the control, under the Q16.16 fit with forward differences.
fn worst_errors(tri: &[SubpixelPoint; 3], nodes: &Nodes, row: i32) -> Option<(f64, f64, usize)> {
    let grid_tri = GridTriangle::new(*tri);
    let setup = Setup::new(&grid_tri, 8192, 8192, Cull::None).ok()?;
    let (x0, x1) = setup.row_span(row)?;
    let origin = (setup.x_first, setup.y_first);
    let (u0, v) = (x0 - origin.0, row - origin.1);
    let n = (x1 - x0 + 1) as usize;
    let mut out = vec![Intensity::ZERO; n];
    let wide = Quadric::fit_wide(&grid_tri, origin, nodes).ok()?;
    assert_eq!(fill_wide(&wide, u0, v, &mut out), Ok(SpanPath::Fast));
    let err = |out: &[Intensity]| {
        out.iter()
            .enumerate()
            .map(|(j, i)| (f64::from(i.to_bits()) - p2(tri, nodes, x0 + j as i32, row)).abs())
            .fold(0f64, f64::max)
    };
    let e_wide = err(&out);
    let q = Quadric::fit(&grid_tri, origin, nodes).ok()?;
    fill_span(&q, SpanMethod::ForwardDifference, u0, v, &mut out).ok()?;
    Some((e_wide, err(&out), n))
}

fn lsb(x: u8) -> Intensity {
    Intensity::from_lsb(i16::from(x))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn wide_spans_stay_within_the_bound(
        width in 64i32..4096,
        height in 8i32..200,
        frac in proptest::array::uniform6(0i32..256),
        vertex in proptest::array::uniform3(0u8..=255),
        midpoint in proptest::array::uniform3(0u8..=255),
        row_at in 0.05f64..0.95,
    ) {
        let px = |x: i32, f: i32| x * 256 + f;
        let tri = [
            SubpixelPoint::new(px(3, frac[0]), px(2, frac[1])),
            SubpixelPoint::new(px(3 + width, frac[2]), px(2 + height / 3, frac[3])),
            SubpixelPoint::new(px(3 + width / 5, frac[4]), px(2 + height, frac[5])),
        ];
        let nodes = Nodes { vertex: vertex.map(lsb), midpoint: midpoint.map(lsb) };
        let row = 2 + (f64::from(height) * row_at) as i32;
        let found = worst_errors(&tri, &nodes, row);
        prop_assume!(found.is_some());
        let (wide, _, n) = found.unwrap();
        // f64 evaluation noise is far below one raw step.
        prop_assert!(wide <= WIDE_BOUND as f64 + 1.0, "{wide} raw on {n} px");
    }
}

#[test]
fn a_4096_px_span_needs_the_wide_fit() {
    // A long, flat triangle with a gentle curve: the Q16.16 coefficients'
    // rounding grows as u^2 along the row, the wide ones' does not.
    let tri = [
        SubpixelPoint::new(3 * 256 + 17, 2 * 256 + 101),
        SubpixelPoint::new(4100 * 256 + 3, 9 * 256 + 55),
        SubpixelPoint::new(700 * 256 + 200, 60 * 256 + 7),
    ];
    let nodes = Nodes {
        vertex: [lsb(40), lsb(200), lsb(90)],
        midpoint: [lsb(151), lsb(231), lsb(97)],
    };
    let (wide, forward, n) = worst_errors(&tri, &nodes, 8).unwrap();
    assert!(n >= 3500, "span of {n} px");
    assert!(wide <= WIDE_BOUND as f64 + 1.0, "wide {wide} raw");
    assert!(
        forward > AUTO_SEGMENT_BUDGET as f64,
        "forward difference {forward} raw"
    );
}
