//! Span filling, every span method, spans of 16, 64 and 256 pixels, with
//! the baselines in the same run: a flat fill of the same span (the floor),
//! Gouraud, per-pixel fixed-point Phong (the core's) and per-pixel `f32`
//! Phong. Throughput is in pixels, so criterion's time per element is the
//! time per pixel.

mod common;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use quadshade::frame::TriangleNodes;
use quadshade::intensity::Intensity;
use quadshade::light::Lighting;
use quadshade::mode::Surface;
use quadshade::point::SubpixelPoint;
use quadshade::quadric::{Nodes, Quadric};
use quadshade::raster::{Cull, Setup};
use quadshade::shade::{ShadedTriangle, Window};
use quadshade::span::{fill_linear, MAX_K};
use quadshade::span::{fill_span, SpanMethod};
use quadshade_harness::baseline::phong_f32_span;
use std::hint::black_box;

const LENGTHS: [usize; 3] = [16, 64, 256];

/// A lit triangle 300 px wide, so every span length fits one row.
fn triangle() -> (TriangleNodes, [Intensity; 3], Lighting) {
    let (l, normal) = common::lit_normals();
    let nodes = TriangleNodes {
        position: [
            SubpixelPoint::new(0, 0),
            SubpixelPoint::new(300 * 256, 10 * 256),
            SubpixelPoint::new(20 * 256, 300 * 256),
        ],
        depth: [0; 3],
        normal,
        vertex: normal.map(|n| l.intensity(n)),
    };
    let mid = [0, 1, 2].map(|k| l.midpoint_intensity(normal[k], normal[(k + 1) % 3]));
    (nodes, mid, l)
}

fn spans(c: &mut Criterion) {
    let (nodes, mid, lighting) = triangle();
    let q = Quadric::fit(
        &nodes.position.into(),
        (0, 0),
        &Nodes {
            vertex: nodes.vertex,
            midpoint: mid,
        },
    )
    .unwrap();
    let plane = Quadric::fit_linear(&nodes.position.into(), (0, 0), &nodes.vertex).unwrap();
    let raster = Setup::new(&nodes.position.into(), 512, 512, Cull::None).unwrap();
    let phong_at = |row: i32| {
        let window = Window {
            size: (512, 512),
            cull: Cull::None,
            rows: (row, row),
        };
        ShadedTriangle::new(&nodes, || mid, &lighting, Surface::Phong, window).unwrap()
    };
    let mut methods = SpanMethod::FIXED.to_vec();
    for k in [2u8, 4, 6, MAX_K as u8] {
        methods.push(SpanMethod::Segments { k });
        methods.push(SpanMethod::Bisection { k });
    }
    let mut group = c.benchmark_group("span");
    for n in LENGTHS {
        group.throughput(Throughput::Elements(n as u64));
        let mut out = vec![Intensity::ZERO; 512];
        group.bench_with_input(BenchmarkId::new("flat-fill", n), &n, |b, &n| {
            b.iter(|| out[..n].fill(black_box(Intensity::FULL)));
        });
        group.bench_with_input(BenchmarkId::new("gouraud", n), &n, |b, &n| {
            b.iter(|| fill_linear(&plane, black_box(0), black_box(2), &mut out[..n]).unwrap());
        });
        for &m in &methods {
            group.bench_with_input(BenchmarkId::new(m.to_string(), n), &n, |b, &n| {
                b.iter(|| {
                    fill_span(&q, black_box(m), black_box(0), black_box(2), &mut out[..n]).unwrap()
                });
            });
        }
        // The row of the big triangle whose covered run is nearest n pixels;
        // its own length is the throughput.
        let (row, len) = (0..300)
            .filter_map(|y| raster.row_span(y).map(|(a, b)| (y, (b - a + 1) as usize)))
            .min_by_key(|&(_, l)| l.abs_diff(n))
            .unwrap();
        group.throughput(Throughput::Elements(len as u64));
        let at_row = phong_at(row);
        group.bench_with_input(BenchmarkId::new("phong-fixed", n), &n, |b, _| {
            b.iter(|| black_box(&at_row).shade_row(&lighting, &mut out));
        });
        group.throughput(Throughput::Elements(n as u64));
        let mut bytes = vec![0u8; 512];
        group.bench_with_input(BenchmarkId::new("phong-f32", n), &n, |b, &n| {
            b.iter(|| {
                phong_f32_span(
                    black_box([-0.4, -0.3, 0.8]),
                    [0.003, 0.0007, 0.0],
                    [0.41, 0.41, 0.82],
                    [0.22, 0.22, 0.95],
                    [0.1, 0.6, 0.3],
                    40,
                    &mut bytes[..n],
                )
            });
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).warm_up_time(std::time::Duration::from_millis(300)).measurement_time(std::time::Duration::from_millis(800));
    targets = spans
}
criterion_main!(benches);
