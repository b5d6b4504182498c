//! Triangle setup: the six node lightings plus the fit, per triangle, and
//! the whole `ShadedTriangle` setup of each mode (raster, depth plane,
//! surface).

mod common;

use criterion::{criterion_group, criterion_main, Criterion};
use quadshade::frame::TriangleNodes;
use quadshade::intensity::Intensity;
use quadshade::mode::Surface;
use quadshade::point::SubpixelPoint;
use quadshade::quadric::{Nodes, Quadric};
use quadshade::raster::Cull;
use quadshade::shade::{ShadedTriangle, Window};
use quadshade::span::SpanMethod;
use std::hint::black_box;

fn setup(c: &mut Criterion) {
    let (l, normal) = common::lit_normals();
    // A typical mesh triangle: about 12 px across.
    let position = [
        SubpixelPoint::new(1000, 900),
        SubpixelPoint::new(4100, 1700),
        SubpixelPoint::new(1900, 3900),
    ];
    let mut group = c.benchmark_group("setup");
    group.bench_function("six-node-lighting+fit", |b| {
        b.iter(|| {
            let n = black_box(normal);
            let vertex = n.map(|v| l.intensity(v));
            let midpoint = [0, 1, 2].map(|k| l.midpoint_intensity(n[k], n[(k + 1) % 3]));
            Quadric::fit(
                &black_box(position).into(),
                (3, 3),
                &Nodes { vertex, midpoint },
            )
        });
    });
    group.bench_function("three-node-lighting+plane", |b| {
        b.iter(|| {
            let vertex = black_box(normal).map(|v| l.intensity(v));
            Quadric::fit_linear(&black_box(position).into(), (3, 3), &vertex)
        });
    });
    let nodes = TriangleNodes {
        position,
        depth: [0, 1 << 20, 1 << 21],
        normal,
        vertex: normal.map(|n| l.intensity(n)),
    };
    let mid: [Intensity; 3] =
        [0, 1, 2].map(|k| l.midpoint_intensity(normal[k], normal[(k + 1) % 3]));
    let window = Window {
        size: (240, 240),
        cull: Cull::None,
        rows: (0, 239),
    };
    for (name, mode) in [
        ("flat", Surface::Flat),
        ("gouraud", Surface::Gouraud),
        ("phong", Surface::Phong),
        ("quadric", Surface::Quadric(SpanMethod::ForwardDifference)),
    ] {
        group.bench_function(format!("shaded-triangle/{name}"), |b| {
            b.iter(|| ShadedTriangle::new(black_box(&nodes), || mid, &l, mode, window))
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).warm_up_time(std::time::Duration::from_millis(300)).measurement_time(std::time::Duration::from_millis(800));
    targets = setup
}
criterion_main!(benches);
