//! The conformance vectors (`tests/vectors`, see its README): every case
//! rendered with `render --tris`'s code path must match the reference
//! alpha exactly and each gray within 1 LSB of the reference for the same
//! method. A missing case fails the test, it never skips.

use quadshade::mode::ShadingMode;
use quadshade::span::SpanMethod;
use quadshade_harness::{modes, tri_render, trifile};
use std::path::{Path, PathBuf};

fn vectors_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/vectors")
}

fn cases() -> Vec<PathBuf> {
    let dir = vectors_dir();
    let mut cases: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("conformance vectors not found at {}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "tri"))
        .collect();
    cases.sort();
    assert!(
        cases.len() >= 10,
        "expected the 10 cases, found {}",
        cases.len()
    );
    cases
}

/// Worst gray difference and alpha mismatches of one render against one
/// reference image.
fn compare(case: &Path, mode: ShadingMode, reference: &str) -> (u8, usize) {
    let file = trifile::load(case.to_str().unwrap()).unwrap();
    let want = image::open(case.with_extension(format!("{reference}.png")))
        .unwrap_or_else(|e| panic!("{}: {e}", case.display()))
        .to_luma_alpha8();
    let (w, h) = want.dimensions();
    let (pixels, _) = tri_render::render(&file, mode, w, h).unwrap();
    let got = tri_render::to_image(&pixels, w, h);
    let mut worst = 0u8;
    let mut alpha_mismatch = 0;
    for (g, r) in got.pixels().zip(want.pixels()) {
        if g.0[1] != r.0[1] {
            alpha_mismatch += 1;
        } else if r.0[1] == 255 {
            worst = worst.max(g.0[0].abs_diff(r.0[0]));
        }
    }
    (worst, alpha_mismatch)
}

fn exact_quadric_modes() -> Vec<ShadingMode> {
    let mut m: Vec<ShadingMode> = SpanMethod::FIXED
        .iter()
        .map(|&s| ShadingMode::Quadric(s))
        .collect();
    // Segments of 2^0 = 1 pixel are exact; longer ones interpolate
    // linearly and carry their own model error (measured by the report).
    m.push(ShadingMode::Quadric(SpanMethod::Segments { k: 0 }));
    for k in 0..=12 {
        m.push(ShadingMode::Quadric(SpanMethod::Bisection { k }));
    }
    m
}

#[test]
fn every_case_matches_its_references() {
    let mut failures = Vec::new();
    for case in cases() {
        let mut check = |mode: ShadingMode, reference: &str| {
            let (worst, alpha) = compare(&case, mode, reference);
            if alpha != 0 || worst > 1 {
                failures.push(format!(
                    "{} {}: {alpha} alpha mismatches, worst gray {worst} LSB",
                    case.file_name().unwrap().to_string_lossy(),
                    modes::name(mode)
                ));
            }
        };
        check(ShadingMode::Gouraud, "gouraud");
        check(ShadingMode::Phong, "phong");
        // Adaptive promises the Phong picture within its 1 LSB budget.
        check(ShadingMode::ADAPTIVE, "phong");
        for mode in exact_quadric_modes() {
            check(mode, "quadric");
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
