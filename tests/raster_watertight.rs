//! The rasteriser against the independent f64 coverage of the harness,
//! dEQP-style watertightness, and clipping.

use proptest::prelude::*;
use quadshade::point::SUBPIXEL_ONE;
use quadshade::point::{GridTriangle, SubpixelPoint};
use quadshade::raster::{Cull, Setup};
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
            if let Some(span) = s.row_span(y) {
                count_span(&mut counts, (w, h), y, span);
            }
        }
    }
    counts
}

/// Counts the pixels `a..=b` of row `y` once more; every one inside the
/// `w x h` target.
fn count_span(counts: &mut [u8], (w, h): (u32, u32), y: i32, (a, b): (i32, i32)) {
    assert!(
        a >= 0 && b < w as i32 && y >= 0 && y < h as i32,
        "span outside the target"
    );
    for x in a..=b {
        counts[(y as u32 * w + x as u32) as usize] += 1;
    }
}

fn sub(v: i32) -> i32 {
    v * SUBPIXEL_ONE
}

/// The rectangle (sub-pixel units) that `cols x rows` cells of `cell` px
/// tile from `(x0, y0)` px.
fn tiled((x0, y0): (i32, i32), (cols, rows): (usize, usize), cell: i32) -> [i32; 4] {
    [
        sub(x0),
        sub(y0),
        sub(x0 + cols as i32 * cell),
        sub(y0 + rows as i32 * cell),
    ]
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
                (tris, tiled((x0, y0), (cols, rows), cell))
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
            fan_of(SubpixelPoint::new(cx, cy), &pts, reverse)
        })
}

/// The triangles from `centre` to each pair of consecutive `rim` points,
/// counter-clockwise or, `reverse`, clockwise.
fn fan_of(centre: SubpixelPoint, rim: &[SubpixelPoint], reverse: bool) -> Vec<[SubpixelPoint; 3]> {
    (0..rim.len())
        .map(|k| {
            let (a, b) = (rim[k], rim[(k + 1) % rim.len()]);
            if reverse {
                [centre, b, a]
            } else {
                [centre, a, b]
            }
        })
        .collect()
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

/// A xorshift stream for the deterministic meshes below.
use quadshade_harness::xorshift::Xorshift as Stream;

/// Hit counts by the renderer's own path: the walker at the first row,
/// stepped row by row.
fn walked_counts(tris: &[[SubpixelPoint; 3]], w: u32, h: u32) -> Vec<u8> {
    let mut counts = vec![0u8; (w * h) as usize];
    for t in tris {
        let Ok(s) = Setup::new(&GridTriangle::new(*t), w, h, Cull::None) else {
            continue;
        };
        let mut walker = s.walker_at(s.y_first);
        while !walker.is_done() {
            if let Some(span) = walker.span() {
                count_span(&mut counts, (w, h), walker.row(), span);
            }
            walker.advance();
        }
    }
    counts
}

/// The same by the f64 reference, each triangle over the pixels of its
/// bounding box in the target.
fn reference_counts(tris: &[[SubpixelPoint; 3]], w: u32, h: u32) -> Vec<u8> {
    let px = |p: SubpixelPoint| [f64::from(p.x) / 256.0, f64::from(p.y) / 256.0];
    let mut counts = vec![0u8; (w * h) as usize];
    for t in tris {
        let p = t.map(px);
        let lo = |k: usize| p.iter().map(|q| q[k]).fold(f64::INFINITY, f64::min);
        let hi = |k: usize| p.iter().map(|q| q[k]).fold(f64::NEG_INFINITY, f64::max);
        let x0 = (lo(0).floor() as i64).clamp(0, i64::from(w)) as u32;
        let x1 = (hi(0).ceil() as i64 + 1).clamp(0, i64::from(w)) as u32;
        let y0 = (lo(1).floor() as i64).clamp(0, i64::from(h)) as u32;
        let y1 = (hi(1).ceil() as i64 + 1).clamp(0, i64::from(h)) as u32;
        for y in y0..y1 {
            for x in x0..x1 {
                if covers(&p, [f64::from(x) + 0.5, f64::from(y) + 0.5]) {
                    counts[(y * w + x) as usize] += 1;
                }
            }
        }
    }
    counts
}

/// A jittered grid of `cell`-px quads from `(x0, y0)` px, and the
/// rectangle it tiles (sub-pixel units).
fn random_grid(
    s: &mut Stream,
    cell: i32,
    (x0, y0): (i32, i32),
) -> (Vec<[SubpixelPoint; 3]>, [i32; 4]) {
    let (cols, rows) = (s.range(2, 6) as usize, s.range(2, 6) as usize);
    let jitter = cell * SUBPIXEL_ONE / 7;
    let mut pts = Vec::new();
    for j in 0..=rows {
        for i in 0..=cols {
            let inner = i > 0 && i < cols && j > 0 && j < rows;
            let d = |s: &mut Stream| {
                if inner && jitter > 0 {
                    s.range(-jitter, jitter + 1)
                } else {
                    0
                }
            };
            let (dx, dy) = (d(s), d(s));
            pts.push(SubpixelPoint::new(
                sub(x0 + i as i32 * cell) + dx,
                sub(y0 + j as i32 * cell) + dy,
            ));
        }
    }
    let at = |i: usize, j: usize| pts[j * (cols + 1) + i];
    let mut tris = Vec::new();
    for j in 0..rows {
        for i in 0..cols {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            if s.next_u64() & 1 == 0 {
                tris.extend([[a, b, c], [a, c, d]]);
            } else {
                tris.extend([[a, b, d], [b, c, d]]);
            }
        }
    }
    (tris, tiled((x0, y0), (cols, rows), cell))
}

/// A fan of 4 to 16 triangles of radius up to `radius` px around a
/// sub-pixel centre, in either winding.
fn random_fan(s: &mut Stream, radius: i32, centre: (i32, i32)) -> Vec<[SubpixelPoint; 3]> {
    let m = s.range(4, 17);
    let c = SubpixelPoint::new(centre.0, centre.1);
    let rim: Vec<SubpixelPoint> = (0..m)
        .map(|k| {
            let a = (f64::from(k) + f64::from(s.range(0, 800)) / 1000.0) / f64::from(m)
                * std::f64::consts::TAU;
            let r = f64::from(s.range(256, radius * 256 + 257));
            SubpixelPoint::new(
                centre.0 + (r * a.cos()) as i32,
                centre.1 + (r * a.sin()) as i32,
            )
        })
        .collect();
    let reverse = s.next_u64() & 1 == 0;
    fan_of(c, &rim, reverse)
}

/// A strip of triangles between two x-monotone chains, each sharing two
/// edges with its neighbours.
fn random_strip(s: &mut Stream, step: i32, (x0, y0): (i32, i32)) -> Vec<[SubpixelPoint; 3]> {
    let n = s.range(3, 12) as usize;
    let mut top = Vec::new();
    let mut bottom = Vec::new();
    let (mut xt, mut xb) = (sub(x0), sub(x0) + s.range(0, step * 256));
    for _ in 0..=n {
        top.push(SubpixelPoint::new(xt, sub(y0) + s.range(0, step * 128)));
        bottom.push(SubpixelPoint::new(
            xb,
            sub(y0) + step * 256 + s.range(0, step * 128),
        ));
        xt += s.range(64, step * 256 + 64);
        xb += s.range(64, step * 256 + 64);
    }
    let mut tris = Vec::new();
    for k in 0..n {
        tris.push([top[k], bottom[k], top[k + 1]]);
        tris.push([top[k + 1], bottom[k], bottom[k + 1]]);
    }
    tris
}

/// 10,000 meshes in release builds (1,000 in debug ones): grids, fans and
/// strips of shared edges from 1 to 400 px, so edges of both walker widths
/// (`i32` under 112 px, `i64` above) meet, partly outside a 160 x 120
/// target. The walked coverage equals the f64 top-left coverage pixel for
/// pixel; grids cover their inside exactly once and fans nothing twice.
#[test]
fn ten_thousand_meshes_are_watertight_against_f64() {
    let (w, h) = (160u32, 120u32);
    let meshes = if cfg!(debug_assertions) {
        1_000
    } else {
        10_000
    };
    let mut s = Stream(0x9e37_79b9_7f4a_7c15);
    let (mut wide, mut narrow) = (0u32, 0u32);
    for n in 0..meshes {
        let scale = [2, 8, 30, 120, 400][n % 5];
        let at = (s.range(-scale, 160), s.range(-scale, 120));
        let (tris, rect) = match n / 5 % 3 {
            0 => {
                let (t, r) = random_grid(&mut s, (scale / 3).max(1), at);
                (t, Some(r))
            }
            1 => {
                let centre = (sub(at.0) + s.range(0, 256), sub(at.1) + s.range(0, 256));
                (random_fan(&mut s, scale, centre), None)
            }
            _ => (random_strip(&mut s, (scale / 4).max(1), at), None),
        };
        for t in &tris {
            if let Ok(setup) = Setup::new(&GridTriangle::new(*t), w, h, Cull::None) {
                if setup.is_narrow() {
                    narrow += 1;
                } else {
                    wide += 1;
                }
            }
        }
        let core = walked_counts(&tris, w, h);
        assert_eq!(core, reference_counts(&tris, w, h), "mesh {n}: {tris:?}");
        if n / 5 % 3 == 1 {
            assert!(core.iter().all(|&c| c <= 1), "fan {n} overlaps");
        }
        if let Some(r) = rect {
            for y in 0..h as i32 {
                for x in 0..w as i32 {
                    let (sx, sy) = (x * 256 + 128, y * 256 + 128);
                    let c = core[(y as u32 * w + x as u32) as usize];
                    let inside = sx > r[0] && sx < r[2] && sy > r[1] && sy < r[3];
                    assert!(
                        c <= 1 && (!inside || c == 1),
                        "grid {n}: ({x},{y}) hit {c} times"
                    );
                }
            }
        }
    }
    // Both walker widths were exercised.
    assert!(wide > 100 && narrow > 1000, "{wide} wide, {narrow} narrow");
}
