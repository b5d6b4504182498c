//! Whole frames of the built-in scenes (bunny, an icosphere, the torus) at
//! 240x240 and 640x480 in every main mode: projection, lighting of every
//! node, every strip of 16 rows into Rgb565. Throughput is the covered
//! pixels of the frame, so time per element is ns per covered pixel.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use embedded_graphics::pixelcolor::{Rgb565, RgbColor};
use quadshade::display::palette;
use quadshade::mode::ShadingMode;
use quadshade::span::SpanMethod;
use quadshade_harness::peer_euc::EucFrame;
use quadshade_harness::render::{prepare, render_frame, render_strips, HostStorage, ProbeMap};
use quadshade_harness::scenes::built_in;
use std::hint::black_box;

fn frames(c: &mut Criterion) {
    let modes = [
        ("flat", ShadingMode::Flat),
        ("gouraud", ShadingMode::Gouraud),
        ("phong", ShadingMode::Phong),
        ("adaptive", ShadingMode::ADAPTIVE),
        ("direct", ShadingMode::Quadric(SpanMethod::Direct)),
        (
            "second-diff",
            ShadingMode::Quadric(SpanMethod::SecondDifference),
        ),
        ("cubic-shift", ShadingMode::Quadric(SpanMethod::CubicShift)),
        (
            "forward-diff",
            ShadingMode::Quadric(SpanMethod::ForwardDifference),
        ),
        (
            "segments-4",
            ShadingMode::Quadric(SpanMethod::Segments { k: 4 }),
        ),
        (
            "bisection-4",
            ShadingMode::Quadric(SpanMethod::Bisection { k: 4 }),
        ),
    ];
    for name in ["bunny", "icosphere-3", "torus"] {
        let scene = built_in(name).unwrap();
        for (w, h) in [(240u32, 240u32), (640, 480)] {
            let camera = scene.camera(w, h).unwrap();
            let mut storage = HostStorage::for_scene(&scene);
            let covered = {
                let mut frame = prepare(&scene, &camera, &mut storage).unwrap();
                let (probe, _) = render_frame(&mut frame, ShadingMode::Flat, &ProbeMap, 16);
                probe.iter().filter(|p| p.is_some()).count() as u64
            };
            let mut group = c.benchmark_group(format!("frame/{name}/{w}x{h}"));
            group.throughput(Throughput::Elements(covered));
            for (mode_name, mode) in modes {
                group.bench_function(BenchmarkId::from_parameter(mode_name), |b| {
                    b.iter(|| {
                        let mut frame = prepare(&scene, &camera, &mut storage).unwrap();
                        let map = palette(frame.lighting().material().colour, Rgb565::BLACK);
                        let mut sum = 0u32;
                        render_strips(&mut frame, black_box(mode), &map, 16, |s| {
                            sum = sum.wrapping_add(u32::from(s[s.len() / 2].g()))
                        });
                        sum
                    })
                });
            }
            let mut peer = EucFrame::new(&scene, w, h);
            group.bench_function(BenchmarkId::from_parameter("peer-euc"), |b| {
                b.iter(|| peer.render()[0])
            });
            group.finish();
        }
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).warm_up_time(std::time::Duration::from_millis(300)).measurement_time(std::time::Duration::from_secs(1));
    targets = frames
}
criterion_main!(benches);
