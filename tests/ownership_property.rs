//! Shading changes a pixel's intensity, never its owner: on random small
//! meshes, every mode the report runs (adaptive shading at every budget
//! of its dial included) gives each pixel to the same triangle as
//! Gouraud with a long active list, at several strip heights and
//! active-list sizes.
//!
//! The meshes are made for ties: corners on a coarse grid (shared edges,
//! collinear corners, pixel-centre corners), triangles repeated with the
//! other winding (the same depths in two fit frames), depth 0 at the
//! nearest corner, normals of any length.

use std::cell::Cell;

use proptest::prelude::*;
use proptest::test_runner::{RngAlgorithm, TestRng, TestRunner};
use quadshade_harness::modes::report_modes;
use quadshade_harness::ownership::{check_modes, Agreed, ArbitraryScene};

fn coordinate() -> impl Strategy<Value = f32> {
    prop_oneof![
        4 => (-24i8..=24).prop_map(|k| f32::from(k) / 8.0),
        1 => -3.0f32..3.0,
    ]
}

/// Depths from a few planes: corners often share the nearest one, where
/// the depth is 0 and the plane rounds a little below it.
fn depth() -> impl Strategy<Value = f32> {
    prop_oneof![
        4 => prop::sample::select(vec![-2.5f32, -0.5, 0.5, 1.0, 2.0]),
        1 => -3.0f32..2.0,
    ]
}

fn position() -> impl Strategy<Value = [f32; 3]> {
    (coordinate(), coordinate(), depth()).prop_map(|(x, y, z)| [x, y, z])
}

fn vector() -> impl Strategy<Value = [f32; 3]> {
    [coordinate(), coordinate(), coordinate()]
}

fn scene() -> impl Strategy<Value = ArbitraryScene> {
    (3usize..10).prop_flat_map(|nv| {
        let index = 0..nv as u16;
        (
            (1u32..40, 1u32..40),
            prop::sample::select(vec![1u32, 2, 3, 5, 8, 16]),
            prop::sample::select(vec![0usize, 1, 2, 3, 5, 64]),
            prop::collection::vec(position(), nv),
            prop::collection::vec(vector(), nv),
            prop::collection::vec(([index.clone(), index.clone(), index], any::<bool>()), 1..8),
            prop::sample::select(vec![0.0f32, 1.0, 20.0, 200.0]),
            vector(),
            prop::sample::select(vec![3.0f32, 3.0, 1.5, 0.5, -0.5]),
        )
            .prop_map(
                |(
                    (width, height),
                    strip_rows,
                    active,
                    positions,
                    normals,
                    tris,
                    shininess,
                    light,
                    eye_z,
                )| {
                    // A triangle marked is drawn again wound the other way.
                    let mut triangles = Vec::new();
                    for ([a, b, c], twice) in tris {
                        triangles.push([a, b, c]);
                        if twice {
                            triangles.push([c, b, a]);
                        }
                    }
                    ArbitraryScene {
                        width,
                        height,
                        strip_rows,
                        active,
                        positions,
                        normals,
                        triangles,
                        shininess,
                        light,
                        eye_z,
                    }
                },
            )
    })
}

/// Cases run; at least half of them draw, and some of those overdraw.
const CASES: u32 = 2000;

#[test]
fn every_mode_gives_each_pixel_to_gourauds_triangle() {
    let modes = report_modes(&[0, 3, 12]);
    let (drawn, overdrawn) = (Cell::new(0u32), Cell::new(0u32));
    // A fixed seed: the same cases on every run.
    let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let mut runner = TestRunner::new_with_rng(ProptestConfig::with_cases(CASES), rng);
    let result = runner.run(&scene(), |scene| {
        match check_modes(&scene, &modes) {
            Err(e) => prop_assert!(false, "{e}"),
            Ok(Agreed::Drawn {
                pixels,
                overdrawn: o,
            }) if pixels > 0 => {
                drawn.set(drawn.get() + 1);
                overdrawn.set(overdrawn.get() + u32::from(o > 0));
            }
            Ok(_) => {}
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    // The meshes reach the pixels and their depth tests: the property
    // was tested, not passed by refusals.
    let (drawn, overdrawn) = (drawn.get(), overdrawn.get());
    assert!(drawn >= CASES / 2, "{drawn} of {CASES} cases drew");
    assert!(
        overdrawn >= CASES / 5,
        "{overdrawn} of {CASES} cases overdrew"
    );
}
