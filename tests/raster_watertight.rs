//! The rasteriser against the independent f64 coverage of the harness,
//! dEQP-style watertightness, and clipping.

use proptest::prelude::*;
use quadshade::point::SUBPIXEL_ONE;
use quadshade::raster::{Cull, Setup};
use quadshade::{GridTriangle, SubpixelPoint};
use quadshade_harness::reference::covers;

const W: u32 = 48;
const H: u32 = 40;

/// Per-pixel hit counts of a set of triangles, by the core.
fn core_counts(tris: &[[SubpixelPoint; 3]], w: u32, h: u32) -> Vec<u8> {
    let mut counts = vec![0u8; (w * h) as usize];
    for t in tris {
        let Ok(s) = Setup::new(&GridTriangle::new(*t), w, h, Cull::None) else {
            continue;
        };
        for y in s.y_first..=s.y_last {
            if let Some((a, b)) = s.row_span(y) {
                assert!(
                    a >= 0 && b < w as i32 && y >= 0 && y < h as i32,
                    "span outside the target"
                );
                for x in a..=b {
                    counts[(y as u32 * w + x as u32) as usize] += 1;
                }
            }
        }
    }
    counts
}

/// The same by the f64 reference, pixel by pixel.
fn reference_counts(tris: &[[SubpixelPoint; 3]], w: u32, h: u32) -> Vec<u8> {
    let px = |p: SubpixelPoint| [f64::from(p.x) / 256.0, f64::from(p.y) / 256.0];
    let mut counts = vec![0u8; (w * h) as usize];
    for t in tris {
        let p = t.map(px);
        for y in 0..h {
            for x in 0..w {
                if covers(&p, [f64::from(x) + 0.5, f64::from(y) + 0.5]) {
                    counts[(y * w + x) as usize] += 1;
                }
            }
        }
    }
    counts
}

fn sub(v: i32) -> i32 {
    v * SUBPIXEL_ONE
}

/// A grid of quads over the rectangle [x0, x0 + cols*cell] x ..., inner
/// points jittered by up to a seventh of a cell per axis (below a sixth
/// every quad stays convex, so either diagonal splits it without overlap),
/// each quad split along a random diagonal.
fn grid() -> impl Strategy<Value = (Vec<[SubpixelPoint; 3]>, [i32; 4])> {
    (2usize..6, 2usize..6, 3i32..9, 0i32..8, 0i32..8).prop_flat_map(|(cols, rows, cell, x0, y0)| {
        let jitter = cell * SUBPIXEL_ONE / 7;
        (
            prop::collection::vec(
                (-jitter..=jitter, -jitter..=jitter),
                (cols + 1) * (rows + 1),
            ),
            prop::collection::vec(any::<bool>(), cols * rows),
        )
            .prop_map(move |(jit, diag)| {
                let point = |i: usize, j: usize| {
                    let (mut x, mut y) = (sub(x0 + i as i32 * cell), sub(y0 + j as i32 * cell));
                    if i > 0 && i < cols && j > 0 && j < rows {
                        x += jit[j * (cols + 1) + i].0;
                        y += jit[j * (cols + 1) + i].1;
                    }
                    SubpixelPoint::new(x, y)
                };
                let mut tris = Vec::new();
                for j in 0..rows {
                    for i in 0..cols {
                        let (a, b, c, d) = (
                            point(i, j),
                            point(i + 1, j),
                            point(i + 1, j + 1),
                            point(i, j + 1),
                        );
                        if diag[j * cols + i] {
                            tris.push([a, b, c]);
                            tris.push([a, c, d]);
                        } else {
                            tris.push([a, b, d]);
                            tris.push([b, c, d]);
                        }
                    }
                }
                let rect = [
                    sub(x0),
                    sub(y0),
                    sub(x0 + cols as i32 * cell),
                    sub(y0 + rows as i32 * cell),
                ];
                (tris, rect)
            })
    })
}

/// A fan around a centre: a star-shaped polygon, consecutive rim points
/// sharing edges, in either winding.
fn fan() -> impl Strategy<Value = Vec<[SubpixelPoint; 3]>> {
    (
        (8 * 256..40 * 256, 8 * 256..32 * 256),
        prop::collection::vec((0.0f64..0.8, 2.0f64..20.0), 4..16),
        any::<bool>(),
    )
        .prop_map(|((cx, cy), rim, reverse)| {
            // Angles (k + jitter) / m: consecutive gaps stay below half a
            // turn, so the fan's triangles do not overlap.
            let m = rim.len() as f64;
            let pts: Vec<SubpixelPoint> = rim
                .iter()
                .enumerate()
                .map(|(k, &(jitter, r))| {
                    let a = (k as f64 + jitter) / m * std::f64::consts::TAU;
                    SubpixelPoint::new(
                        cx + (r * a.cos() * 256.0) as i32,
                        cy + (r * a.sin() * 256.0) as i32,
                    )
                })
                .collect();
            let c = SubpixelPoint::new(cx, cy);
            (0..pts.len())
                .map(|k| {
                    let (a, b) = (pts[k], pts[(k + 1) % pts.len()]);
                    if reverse {
                        [c, b, a]
                    } else {
                        [c, a, b]
                    }
                })
                .collect()
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    #[test]
    fn grids_are_covered_exactly_once((tris, rect) in grid()) {
        let core = core_counts(&tris, W, H);
        prop_assert_eq!(&core, &reference_counts(&tris, W, H));
        for y in 0..H as i32 {
            for x in 0..W as i32 {
                let c = core[(y as u32 * W + x as u32) as usize];
                prop_assert!(c <= 1, "pixel ({x},{y}) hit {c} times");
                let (sx, sy) = (x * 256 + 128, y * 256 + 128);
                let inside = sx > rect[0] && sx < rect[2] && sy > rect[1] && sy < rect[3];
                prop_assert!(!inside || c == 1, "hole at ({x},{y})");
            }
        }
    }

    #[test]
    fn fans_are_covered_exactly_once(tris in fan()) {
        let core = core_counts(&tris, W, H);
        prop_assert_eq!(&core, &reference_counts(&tris, W, H));
        prop_assert!(core.iter().all(|&c| c <= 1));
    }

    /// Any triangle, anywhere in the guard band: the core's coverage inside
    /// the target equals the f64 coverage, and no span leaves the target.
    #[test]
    fn triangles_across_borders_and_far_outside_are_clipped(
        pts in prop::array::uniform3((-64 * 256..112 * 256, -64 * 256..104 * 256)),
        far in prop::array::uniform3((-32767 * 256..=32767 * 256, -32767 * 256..=32767 * 256)),
        use_far in prop::array::uniform3(prop::bool::weighted(0.2)),
    ) {
        let tri: [SubpixelPoint; 3] = core::array::from_fn(|k| {
            let (x, y) = if use_far[k] { far[k] } else { pts[k] };
            SubpixelPoint::new(x, y)
        });
        prop_assert_eq!(core_counts(&[tri], W, H), reference_counts(&[tri], W, H));
    }
}

#[test]
fn ties_on_pixel_centres_follow_the_top_left_rule() {
    // Two triangles of a square whose corners sit on pixel centres: every
    // centre on the square's top and left edges and on the diagonal is
    // owned by exactly one triangle, those on the right and bottom by none.
    let c = |x: i32, y: i32| SubpixelPoint::new(x * 256 + 128, y * 256 + 128);
    let tris = [
        [c(2, 2), c(10, 2), c(10, 10)],
        [c(2, 2), c(10, 10), c(2, 10)],
    ];
    let counts = core_counts(&tris, W, H);
    assert_eq!(counts, reference_counts(&tris, W, H));
    for y in 0..H {
        for x in 0..W {
            let want = u8::from((2..10).contains(&x) && (2..10).contains(&y));
            assert_eq!(counts[(y * W + x) as usize], want, "({x},{y})");
        }
    }
}
