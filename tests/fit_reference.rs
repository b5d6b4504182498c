//! The integer six-node fit against the f64 quadric.

use proptest::prelude::*;
use quadshade::intensity::Intensity;
use quadshade::point::{GridTriangle, SubpixelPoint};
use quadshade::quadric::{FitError, Nodes, Quadric};
use quadshade_harness::reference::quadric_value;

fn to_px(p: SubpixelPoint) -> [f64; 2] {
    [f64::from(p.x) / 256.0, f64::from(p.y) / 256.0]
}

fn lsb(raw: i32) -> f64 {
    f64::from(raw) / 65536.0
}

/// A majorant of every term the fit sums for a point `q` pixels from
/// corner 0 (the block-float error is relative to it, docs in
/// core/src/quadric/fit.rs): the P2 element in corner 0's frame with each
/// of `s = s_x dx + s_y dy`, `t = t_x dx + t_y dy` replaced by the sum of
/// its parts' magnitudes, raw.
fn term_sum(p: &[[f64; 2]; 3], n: &Nodes, q: [f64; 2]) -> f64 {
    let (e1, e2) = (
        [p[1][0] - p[0][0], p[1][1] - p[0][1]],
        [p[2][0] - p[0][0], p[2][1] - p[0][1]],
    );
    let det = e1[0] * e2[1] - e1[1] * e2[0];
    let (dx, dy) = (q[0] - p[0][0], q[1] - p[0][1]);
    let s = (dx * e2[1]).abs() / det.abs() + (dy * e2[0]).abs() / det.abs();
    let t = (dy * e1[0]).abs() / det.abs() + (dx * e1[1]).abs() / det.abs();
    let i = |x: Intensity| f64::from(x.to_bits());
    let ([i0, i1, i2], [i01, i12, i20]) = (n.vertex.map(i), n.midpoint.map(i));
    let qs = 4.0 * i01 - 3.0 * i0 - i1;
    let qt = 4.0 * i20 - 3.0 * i0 - i2;
    let qss = 2.0 * i0 + 2.0 * i1 - 4.0 * i01;
    let qtt = 2.0 * i0 + 2.0 * i2 - 4.0 * i20;
    let qst = 4.0 * i0 + 4.0 * i12 - 4.0 * i01 - 4.0 * i20;
    i0.abs()
        + qs.abs() * s
        + qt.abs() * t
        + qss.abs() * s * s
        + qtt.abs() * t * t
        + qst.abs() * s * t
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// At every pixel centre of the bounding box, the quantised surface is
    /// within its bound of the f64 surface: each coefficient rounded to
    /// half an ulp, 2^-17 LSB, times its monomial (from corner 0 where the
    /// numerators are exact, from the origin where they are block float),
    /// the origin's D, E, F rounded once more, plus the
    /// block-float error, 2^-26 of the majorant of the terms at the pixel
    /// and at the origin (core/src/quadric/fit.rs).
    #[test]
    fn fit_matches_the_f64_quadric(
        xs in prop::array::uniform3(0i32..4096 * 256),
        ys in prop::array::uniform3(0i32..4096 * 256),
        size in 1i32..2048,
        nodes in prop::array::uniform6(0i32..=255 << 16),
        samples in prop::collection::vec((0.0f64..1.0, 0.0f64..1.0), 16),
    ) {
        // Shrink the triangle towards its first vertex to get all sizes.
        let tri: [SubpixelPoint; 3] = core::array::from_fn(|k| {
            let x = xs[0] + (xs[k] - xs[0]) / 4096 * size / 2;
            let y = ys[0] + (ys[k] - ys[0]) / 4096 * size / 2;
            SubpixelPoint::new(x, y)
        });
        let origin = (
            tri.iter().map(|p| p.x >> 8).min().unwrap(),
            tri.iter().map(|p| p.y >> 8).min().unwrap(),
        );
        let n = Nodes {
            vertex: [0, 1, 2].map(|k| Intensity::from_bits(nodes[k])),
            midpoint: [3, 4, 5].map(|k| Intensity::from_bits(nodes[k])),
        };
        let q = match Quadric::fit(&tri.into(), origin, &n) {
            Ok(q) => q,
            Err(FitError::ZeroArea) => {
                let s = i64::from(tri[1].x - tri[0].x) * i64::from(tri[2].y - tri[0].y)
                    - i64::from(tri[1].y - tri[0].y) * i64::from(tri[2].x - tri[0].x);
                prop_assert_eq!(s, 0);
                return Ok(());
            }
            // Tiny slivers may have coefficients beyond Q16.16: allowed, not silent.
            Err(FitError::OutOfRange) => return Ok(()),
        };
        let p = tri.map(to_px);
        let exact = [
            tri[1].x - tri[0].x,
            tri[1].y - tri[0].y,
            tri[2].x - tri[0].x,
            tri[2].y - tri[0].y,
            tri[0].x - (origin.0 * 256 + 128),
            tri[0].y - (origin.1 * 256 + 128),
        ]
        .iter()
        .all(|d| d.abs() < 1 << 15);
        let w = tri.iter().map(|p| p.x >> 8).max().unwrap() - origin.0;
        let h = tri.iter().map(|p| p.y >> 8).max().unwrap() - origin.1;
        for (fu, fv) in samples {
            let u = (fu * f64::from(w + 1)) as i32;
            let v = (fv * f64::from(h + 1)) as i32;
            let centre = [f64::from(origin.0 + u) + 0.5, f64::from(origin.1 + v) + 0.5];
            let truth = quadric_value(
                &p,
                n.vertex.map(|i| lsb(i.to_bits())),
                n.midpoint.map(|i| lsb(i.to_bits())),
                centre,
            ).unwrap();
            let got = q.value_i64(u, v) as f64 / 65536.0;
            let (uf, vf) = (f64::from(u), f64::from(v));
            let origin_centre = [f64::from(origin.0) + 0.5, f64::from(origin.1) + 0.5];
            let terms = term_sum(&p, &n, centre) + term_sum(&p, &n, origin_centre);
            // Half an ulp of each coefficient times its monomial: exact
            // numerators (every edge and corner 0's offset under 2^15 grid
            // units) round in corner 0's frame, block-float ones at the
            // origin. Half an ulp each for D, E and F moved to the origin;
            // the block-float part.
            let (du, dv) = if exact {
                ((centre[0] - p[0][0]).abs(), (centre[1] - p[0][1]).abs())
            } else {
                (uf, vf)
            };
            let rounded = du * du + dv * dv + du * dv + du + dv;
            let bound = ((rounded + uf + vf + 1.0) * 0.5 + terms * 2f64.powi(-26)) / 65536.0;
            // f64's own rounding on values that may reach 2^40 before cancelling.
            let slack = 1e-9 * (1.0 + truth.abs()) * (1.0 + uf * uf + vf * vf);
            prop_assert!((got - truth).abs() <= bound + slack,
                "at ({u},{v}): fit {got} f64 {truth} bound {bound}");
        }
    }
}

#[test]
fn zero_area_and_repeated_vertices_are_refused() {
    let n = Nodes::default();
    let p = SubpixelPoint::new;
    assert_eq!(
        Quadric::fit(
            &GridTriangle::new([p(0, 0), p(256, 256), p(512, 512)]),
            (0, 0),
            &n
        ),
        Err(FitError::ZeroArea)
    );
    assert_eq!(
        Quadric::fit(
            &GridTriangle::new([p(7, 7), p(7, 7), p(300, 9)]),
            (0, 0),
            &n
        ),
        Err(FitError::ZeroArea)
    );
    assert_eq!(
        Quadric::fit_linear(
            &GridTriangle::new([p(7, 7), p(7, 7), p(7, 7)]),
            (0, 0),
            &n.vertex
        ),
        Err(FitError::ZeroArea)
    );
}

#[test]
fn the_fit_is_independent_of_winding_and_vertex_order() {
    let p = SubpixelPoint::new;
    let t = [p(100, 40), p(9000, 700), p(3000, 8000)];
    let i = |x: i16| Intensity::from_lsb(x);
    let n = Nodes {
        vertex: [i(10), i(200), i(90)],
        midpoint: [i(120), i(180), i(60)],
    };
    let q = Quadric::fit(&t.into(), (0, 0), &n).unwrap();
    // Reversed: vertices 0, 2, 1; midpoints 02 (= 20), 21 (= 12), 10 (= 01).
    let r = Quadric::fit(
        &GridTriangle::new([t[0], t[2], t[1]]),
        (0, 0),
        &Nodes {
            vertex: [n.vertex[0], n.vertex[2], n.vertex[1]],
            midpoint: [n.midpoint[2], n.midpoint[1], n.midpoint[0]],
        },
    )
    .unwrap();
    assert_eq!(q, r);
}

#[test]
fn linear_nodes_give_a_plane_and_the_linear_fit_agrees() {
    let p = SubpixelPoint::new;
    let t = [p(0, 0), p(16 * 256, 0), p(0, 16 * 256)];
    let i = |x: i16| Intensity::from_lsb(x);
    // Midpoints exactly the averages of their vertices.
    let n = Nodes {
        vertex: [i(0), i(64), i(128)],
        midpoint: [i(32), i(96), i(64)],
    };
    let q = Quadric::fit(&t.into(), (0, 0), &n).unwrap();
    assert!(q.is_linear(), "{q:?}");
    let l = Quadric::fit_linear(&t.into(), (0, 0), &n.vertex).unwrap();
    assert_eq!(q, l);
    // I = 4 x + 8 y LSB; the origin pixel's centre is (0.5, 0.5).
    assert_eq!((q.d, q.e), (4 << 16, 8 << 16));
    assert_eq!(q.f, 6 << 16);
}

#[test]
fn huge_coordinates_do_not_overflow() {
    let p = SubpixelPoint::new;
    let big = 32767 * 256;
    let t = [p(-big, -big), p(big, -big), p(0, big)];
    let n = Nodes {
        vertex: [Intensity::FULL; 3],
        midpoint: [Intensity::ZERO; 3],
    };
    // Either a quadric or a clear error; never a panic or a wrapped value.
    match Quadric::fit(&t.into(), (0, 0), &n) {
        Ok(q) => assert!(q.value_i64(0, 0).abs() < 256 << 16),
        Err(e) => assert_eq!(e, FitError::OutOfRange),
    }
}
