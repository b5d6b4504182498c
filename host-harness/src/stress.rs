//! Screen-space stress cases where methods fail: a narrow
//! highlight inside a large triangle, the terminator's kink, slivers with
//! edge-on normals, fits beyond Q16.16. Shared by `tests/stability.rs` and
//! the report; each case is rendered through the `render --tris` path and
//! measured against the f64 references.

use crate::reference::{covers, normalise, phong_value, Lighting, Model, ScreenTri};
use crate::tri_render;
use crate::trifile::TriFile;
use quadshade::mode::ShadingMode;
use quadshade::span::SpanMethod;
use serde::Serialize;

/// Target side of every case.
pub const SIZE: u32 = 64;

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

/// The cases, by name.
#[must_use]
pub fn cases() -> Vec<(&'static str, TriFile)> {
    let edge_on = [[0.05, 0.0, 0.05], [-0.9, 0.4, 0.05], [0.3, -0.95, 0.05]];
    vec![
        (
            "narrow highlight (n = 200)",
            // H = normalise(L + V) lies inside the cone of the vertex normals.
            file(
                vec![tri(
                    [[2.0, 2.0], [62.0, 6.0], [20.0, 62.0]],
                    [[-0.5, -0.4, 0.8], [0.7, -0.1, 0.7], [0.0, 0.8, 0.6]],
                )],
                200.0,
            ),
        ),
        (
            "terminator",
            // N.L runs from below 0 to above 0.6 across the triangle.
            file(
                vec![tri(
                    [[2.0, 2.0], [62.0, 2.0], [32.0, 62.0]],
                    [[-0.9, -0.3, 0.3], [0.4, 0.5, 0.77], [-0.6, 0.2, 0.77]],
                )],
                20.0,
            ),
        ),
        (
            "slivers, edge-on normals",
            file(
                vec![
                    tri([[1.0, 10.0], [63.0, 10.3], [1.0, 10.6]], edge_on),
                    tri([[5.0, 20.0], [6.0, 60.0], [5.4, 61.0]], edge_on),
                    tri(
                        [[2.0, 40.0], [60.0, 41.0], [30.0, 40.5]],
                        [[0.0, 0.0, 1.0], [0.3, 0.3, 0.9], [-0.2, 0.1, 0.97]],
                    ),
                ],
                20.0,
            ),
        ),
        (
            "fits beyond Q16.16",
            // Sub-pixel triangles with opposite normals: curvature of
            // thousands of LSB per px^2; the fit refuses, the triangle falls
            // back, never wraps.
            file(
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
            ),
        ),
    ]
}

/// The modes every case is run with.
#[must_use]
pub fn modes() -> Vec<ShadingMode> {
    vec![
        ShadingMode::Gouraud,
        ShadingMode::Phong,
        ShadingMode::ADAPTIVE,
        ShadingMode::Quadric(SpanMethod::ForwardDifference),
        ShadingMode::Quadric(SpanMethod::CubicShift),
        ShadingMode::Quadric(SpanMethod::SegmentsAuto),
        ShadingMode::Quadric(SpanMethod::Segments { k: 4 }),
        ShadingMode::Quadric(SpanMethod::Bisection { k: 4 }),
    ]
}

/// One case under one mode.
#[derive(Debug, Clone, Serialize)]
pub struct Outcome {
    /// Case name.
    pub case: String,
    /// Mode name.
    pub method: String,
    /// Largest |8-bit output - 255 f64 Phong|, LSB.
    pub max_err: f64,
    /// Pixels whose coverage differs from the f64 top-left rule.
    pub coverage_mismatch: usize,
}

/// Runs one case under one mode.
///
/// # Errors
/// What the core refuses about the case's lighting.
pub fn measure(name: &str, f: &TriFile, mode: ShadingMode) -> Result<Outcome, String> {
    let (px, owner) = tri_render::render(f, mode, SIZE, SIZE)?;
    let mut worst = 0f64;
    let mut mismatch = 0;
    for y in 0..SIZE {
        for x in 0..SIZE {
            let idx = (y * SIZE + x) as usize;
            let c = [f64::from(x) + 0.5, f64::from(y) + 0.5];
            if f.tris.iter().any(|t| covers(&t.p, c)) != px[idx].is_some() {
                mismatch += 1;
            }
            if let (Some(i), Some(t)) = (px[idx], owner[idx]) {
                if let Some(truth) = phong_value(&f.tris[t], &f.lighting, c) {
                    worst = worst.max((f64::from(i.to_u8()) - 255.0 * truth.clamp(0.0, 1.0)).abs());
                }
            }
        }
    }
    Ok(Outcome {
        case: name.to_string(),
        method: crate::modes::name(mode),
        max_err: worst,
        coverage_mismatch: mismatch,
    })
}

/// Every case under every mode.
///
/// # Errors
/// As [`measure`].
pub fn all() -> Result<Vec<Outcome>, String> {
    let mut out = Vec::new();
    for (name, f) in cases() {
        for mode in modes() {
            out.push(measure(name, &f, mode)?);
        }
    }
    Ok(out)
}
