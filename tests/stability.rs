//! Stability where methods fail (issue 6, item 3), on screen-space
//! triangles rendered through the `render --tris` path and measured
//! against the f64 references: what every method does, and that the core
//! stays defined (coverage exact, values in range, nothing wraps).

use quadshade::shade::ShadingMode;
use quadshade::span::SpanMethod;
use quadshade_harness::reference::{covers, normalise, phong_value, Lighting, Model, ScreenTri};
use quadshade_harness::tri_render;
use quadshade_harness::trifile::TriFile;

const SIZE: u32 = 64;

fn file(tris: Vec<ScreenTri>, shininess: f64) -> TriFile {
    TriFile {
        lighting: Lighting {
            light: normalise([0.4, 0.5, 1.0]),
            model: Model::Blinn,
            ka: 0.1,
            kd: 0.6,
            ks: 0.3,
            shininess,
        },
        tris,
    }
}

fn tri(p: [[f64; 2]; 3], n: [[f64; 3]; 3]) -> ScreenTri {
    ScreenTri {
        p,
        n: n.map(normalise),
    }
}

/// Largest |8-bit output - 255 * f64 Phong| of a mode, and the number of
/// pixels whose coverage differs from the f64 top-left rule.
fn measure(f: &TriFile, mode: ShadingMode) -> (f64, usize) {
    let (px, owner) = tri_render::render(f, mode, SIZE, SIZE).unwrap();
    let mut worst = 0f64;
    let mut mismatch = 0;
    for y in 0..SIZE {
        for x in 0..SIZE {
            let idx = (y * SIZE + x) as usize;
            let c = [f64::from(x) + 0.5, f64::from(y) + 0.5];
            let covered = f.tris.iter().any(|t| covers(&t.p, c));
            if covered != px[idx].is_some() {
                mismatch += 1;
            }
            if let (Some(i), Some(t)) = (px[idx], owner[idx]) {
                let truth = 255.0
                    * phong_value(&f.tris[t], &f.lighting, c)
                        .unwrap()
                        .clamp(0.0, 1.0);
                worst = worst.max((f64::from(i.to_u8()) - truth).abs());
            }
        }
    }
    (worst, mismatch)
}

fn modes() -> Vec<(&'static str, ShadingMode)> {
    vec![
        ("gouraud", ShadingMode::Gouraud),
        ("phong", ShadingMode::Phong),
        ("adaptive", ShadingMode::ADAPTIVE),
        (
            "forward-diff",
            ShadingMode::Quadric(SpanMethod::ForwardDifference),
        ),
        ("cubic-shift", ShadingMode::Quadric(SpanMethod::CubicShift)),
        (
            "segments-4",
            ShadingMode::Quadric(SpanMethod::Segments { k: 4 }),
        ),
        (
            "bisection-4",
            ShadingMode::Quadric(SpanMethod::Bisection { k: 4 }),
        ),
    ]
}

/// Runs every mode; coverage must be exact and Phong and adaptive within
/// 1 LSB; returns the errors by mode for the case's own assertions.
fn check(name: &str, f: &TriFile) -> Vec<(&'static str, f64)> {
    let mut out = Vec::new();
    for (m, mode) in modes() {
        let (err, mismatch) = measure(f, mode);
        eprintln!("{name:<22} {m:<13} max {err:7.3} LSB");
        assert_eq!(mismatch, 0, "{name} {m}: coverage");
        if matches!(mode, ShadingMode::Phong | ShadingMode::Adaptive { .. }) {
            assert!(err <= 1.0, "{name} {m}: {err} LSB");
        }
        out.push((m, err));
    }
    out
}

fn err(of: &[(&str, f64)], m: &str) -> f64 {
    of.iter().find(|x| x.0 == m).unwrap().1
}

#[test]
fn a_narrow_highlight_inside_a_large_triangle() {
    // H = normalise(L + V) lies inside the cone of the vertex normals.
    let f = file(
        vec![tri(
            [[2.0, 2.0], [62.0, 6.0], [20.0, 62.0]],
            [[-0.5, -0.4, 0.8], [0.7, -0.1, 0.7], [0.0, 0.8, 0.6]],
        )],
        200.0,
    );
    let e = check("narrow highlight n=200", &f);
    // No single quadric follows it: the method's model error, measured.
    assert!(err(&e, "forward-diff") > 10.0);
    assert!(err(&e, "gouraud") > 10.0);
}

#[test]
fn the_terminator_kink() {
    // N.L runs from below 0 to above 0.6 across the triangle.
    let f = file(
        vec![tri(
            [[2.0, 2.0], [62.0, 2.0], [32.0, 62.0]],
            [[-0.9, -0.3, 0.3], [0.4, 0.5, 0.77], [-0.6, 0.2, 0.77]],
        )],
        20.0,
    );
    let e = check("terminator", &f);
    assert!(err(&e, "forward-diff") > err(&e, "phong"));
}

#[test]
fn slivers_and_edge_on_normals() {
    let n = [[0.05, 0.0, 0.05], [-0.9, 0.4, 0.05], [0.3, -0.95, 0.05]];
    let f = file(
        vec![
            tri([[1.0, 10.0], [63.0, 10.3], [1.0, 10.6]], n),
            tri([[5.0, 20.0], [6.0, 60.0], [5.4, 61.0]], n),
            tri(
                [[2.0, 40.0], [60.0, 41.0], [30.0, 40.5]],
                [[0.0, 0.0, 1.0], [0.3, 0.3, 0.9], [-0.2, 0.1, 0.97]],
            ),
        ],
        20.0,
    );
    check("slivers, edge-on", &f);
}

#[test]
fn coefficients_beyond_q16_16_fall_back_defined() {
    // Sub-pixel triangles with opposite normals: curvature of thousands of
    // LSB per px^2; the fit refuses and the triangle is drawn Gouraud or
    // flat, never wrapped: every value stays an 8-bit intensity of the
    // right triangle and the coverage exact.
    let f = file(
        vec![
            tri(
                [[10.2, 10.2], [11.1, 10.4], [10.4, 11.3]],
                [[1.0, 0.0, 0.05], [-1.0, 0.0, 0.05], [0.0, 1.0, 0.05]],
            ),
            tri(
                [[30.45, 30.45], [30.55, 30.52], [30.5, 30.6]],
                [[0.0, 0.0, 1.0], [-1.0, 0.2, 0.05], [0.0, -1.0, 0.05]],
            ),
        ],
        20.0,
    );
    for (_, mode) in modes() {
        let (_, mismatch) = measure(&f, mode);
        assert_eq!(mismatch, 0);
    }
}
