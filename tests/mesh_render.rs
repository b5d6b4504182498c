//! Whole meshes through the embedded-graphics adapter, strip by strip:
//! every mode draws the bunny, strips equal one pass bit for bit,
//! and small triangles match ASCII patterns on a `MockDisplay` that panics
//! on overdraw.

use embedded_graphics::mock_display::MockDisplay;
use embedded_graphics::pixelcolor::{BinaryColor, Gray8, Rgb565, Rgb888};
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::Rectangle;
use quadshade::frame::Frame;
use quadshade::intensity::Intensity;
use quadshade::mode::ShadingMode;
use quadshade::point::{GridTriangle, SubpixelPoint};
use quadshade::raster::Cull;
use quadshade::raster::Setup;
use quadshade::render::RenderStats;
use quadshade::span::SpanMethod;
use quadshade::span::MAX_K;
use quadshade_harness::framebuffer::FrameBuffer;
use quadshade_harness::render::{
    draw_onto, prepare, render_frame, render_strips_with, HostStorage, ProbeMap, HOST_ACTIVE,
};
use quadshade_harness::scenes::{built_in, Scene};

fn all_modes() -> Vec<ShadingMode> {
    let mut m = ShadingMode::NAMED.to_vec();
    for k in [0u8, 3, MAX_K as u8] {
        m.push(ShadingMode::Quadric(SpanMethod::Segments { k }));
        m.push(ShadingMode::Quadric(SpanMethod::Bisection { k }));
    }
    m
}

fn draw<C>(
    scene: &Scene,
    mode: ShadingMode,
    size: u32,
    rows: u32,
    bg: C,
) -> (FrameBuffer<C>, RenderStats)
where
    C: PixelColor + From<Rgb888> + Default,
{
    let camera = scene.camera(size, size).unwrap();
    let mut storage = HostStorage::for_scene(scene);
    let mut frame = prepare(scene, &camera, &mut storage).unwrap();
    let mut fb = FrameBuffer::new(size, size, C::default());
    let stats = draw_onto(&mut fb, &mut frame, mode, rows, bg).unwrap();
    (fb, stats)
}

#[test]
fn the_bunny_renders_in_every_mode_strip_by_strip() {
    let bunny = built_in("bunny").unwrap();
    let mut lit_set: Option<Vec<bool>> = None;
    for mode in all_modes() {
        let (fb, stats) = draw(&bunny, mode, 240, 16, Rgb565::BLACK);
        assert_eq!(
            fb.contiguous_fills, 15,
            "{mode:?}: one fill_contiguous per strip"
        );
        assert_eq!(fb.iter_pixels, 0, "{mode:?}: no per-pixel draw_iter");
        // Ambient light keeps every covered pixel above black, so the lit
        // set is the coverage, and it must not depend on the mode.
        let lit: Vec<bool> = fb.pixels.iter().map(|&c| c != Rgb565::BLACK).collect();
        let count = lit.iter().filter(|&&l| l).count();
        assert!(count > 240 * 240 / 10, "{mode:?}: only {count} pixels lit");
        assert!(
            lit_set.get_or_insert_with(|| lit.clone()) == &lit,
            "{mode:?}: coverage differs"
        );
        assert!(stats.setups > 1000, "{mode:?}: {stats:?}");
    }
}

#[test]
fn gray_and_rgb888_targets_work_too() {
    let sphere = built_in("icosphere-2").unwrap();
    let mode = ShadingMode::Quadric(SpanMethod::ForwardDifference);
    let (gray, _) = draw(&sphere, mode, 64, 8, Gray8::BLACK);
    let (rgb, _) = draw(&sphere, mode, 64, 8, Rgb888::BLACK);
    let lit = rgb.pixels.iter().filter(|&&c| c != Rgb888::BLACK).count();
    assert!(lit > 64 * 64 / 10, "only {lit} pixels drawn");
    // The same intensities through both palettes: each gray pixel is the
    // gray of the colour pixel.
    for (g, c) in gray.pixels.iter().zip(&rgb.pixels) {
        assert_eq!(*g, Gray8::from(*c));
    }
}

/// A frame in strips of `rows` rows with `active` slots.
fn strips(
    frame: &mut Frame<'_, '_>,
    mode: ShadingMode,
    rows: u32,
    active: usize,
) -> (Vec<Option<(Intensity, u32)>>, RenderStats) {
    let mut out = Vec::new();
    let stats = render_strips_with(frame, mode, &ProbeMap, (rows, active), |s| {
        out.extend_from_slice(s)
    });
    (out, stats)
}

#[test]
fn every_strip_height_gives_the_same_bits() {
    for name in ["icosphere-2", "torus", "bunny"] {
        let scene = built_in(name).unwrap();
        let camera = scene.camera(160, 120).unwrap();
        let mut storage = HostStorage::for_scene(&scene);
        let mut frame = prepare(&scene, &camera, &mut storage).unwrap();
        for mode in all_modes() {
            let (one, whole) = strips(&mut frame, mode, 120, HOST_ACTIVE);
            assert!(one.iter().any(Option::is_some));
            for rows in [1, 2, 7, 16] {
                let (picture, stats) = strips(&mut frame, mode, rows, HOST_ACTIVE);
                assert!(one == picture, "{name} {mode} rows {rows}");
                // One setup per surface per frame, whatever the strips.
                assert_eq!(stats.resetups, 0, "{name} {mode} rows {rows}");
                assert_eq!(stats.setups, whole.setups, "{name} {mode} rows {rows}");
                assert_eq!(stats.pixels, whole.pixels, "{name} {mode} rows {rows}");
            }
        }
    }
}

#[test]
fn a_short_active_list_gives_the_same_picture_and_counts_its_setups() {
    let scene = built_in("bunny").unwrap();
    let camera = scene.camera(160, 120).unwrap();
    let mut storage = HostStorage::for_scene(&scene);
    let mut frame = prepare(&scene, &camera, &mut storage).unwrap();
    for mode in all_modes() {
        let (want, full) = strips(&mut frame, mode, 4, HOST_ACTIVE);
        assert_eq!(full.resetups, 0);
        for active in [0, 1, 3, 8] {
            let (picture, stats) = strips(&mut frame, mode, 4, active);
            assert!(want == picture, "{mode} with {active} slots");
            assert!(stats.resetups > 0, "{mode} with {active} slots");
            assert_eq!(
                stats.setups,
                full.setups + stats.resetups,
                "{mode} with {active} slots"
            );
            assert_eq!(stats.pixels, full.pixels, "{mode} with {active} slots");
        }
    }
}

#[test]
fn exact_quadric_methods_agree_pixel_for_pixel() {
    let scene = built_in("torus").unwrap();
    let camera = scene.camera(200, 150).unwrap();
    let mut storage = HostStorage::for_scene(&scene);
    let mut frame = prepare(&scene, &camera, &mut storage).unwrap();
    let (reference, _) = render_frame(
        &mut frame,
        ShadingMode::Quadric(SpanMethod::Direct),
        &ProbeMap,
        32,
    );
    for method in SpanMethod::FIXED
        .into_iter()
        .filter(|m| m.is_exact())
        .chain([SpanMethod::Bisection { k: 4 }])
    {
        let (img, _) = render_frame(&mut frame, ShadingMode::Quadric(method), &ProbeMap, 32);
        assert!(img == reference, "{method} differs from direct evaluation");
    }
}

/// Draws the core's spans of `tris` on a MockDisplay, one `fill_solid` per
/// span: the display panics on any pixel drawn twice or out of bounds.
fn spans_on_mock(tris: &[[SubpixelPoint; 3]], w: u32, h: u32) -> MockDisplay<BinaryColor> {
    let mut display = MockDisplay::new();
    for t in tris {
        let Ok(s) = Setup::new(&GridTriangle::new(*t), w, h, Cull::None) else {
            continue;
        };
        for y in s.y_first..=s.y_last {
            if let Some((a, b)) = s.row_span(y) {
                let r = Rectangle::new(Point::new(a, y), Size::new((b - a + 1) as u32, 1));
                display.fill_solid(&r, BinaryColor::On).unwrap();
            }
        }
    }
    display
}

fn p(x: f32, y: f32) -> SubpixelPoint {
    SubpixelPoint::snap(x, y).unwrap()
}

#[test]
fn a_small_triangle_as_an_ascii_pattern() {
    let display = spans_on_mock(&[[p(0.0, 0.0), p(6.0, 0.0), p(0.0, 4.0)]], 8, 8);
    // Row centres at y = 0.5, 1.5, ...: the hypotenuse x/6 + y/4 = 1 ends
    // the rows at x = 5.25, 3.75, 2.25, 0.75.
    display.assert_pattern(&[
        "##### ", //
        "####  ", //
        "##    ", //
        "#     ", //
    ]);
}

#[test]
fn a_split_square_covers_every_pixel_once() {
    // The diagonal passes through pixel centres: the top-left rule gives
    // each to exactly one triangle (MockDisplay would panic on overdraw).
    let (a, b, c, d) = (p(1.0, 1.0), p(6.0, 1.0), p(6.0, 6.0), p(1.0, 6.0));
    let display = spans_on_mock(&[[a, b, c], [a, c, d]], 8, 8);
    display.assert_pattern(&[
        "        ", //
        " #####  ", //
        " #####  ", //
        " #####  ", //
        " #####  ", //
        " #####  ", //
    ]);
}

#[test]
fn vertices_on_pixel_centres() {
    // Top edge y = 0.5 and left edge x = 0.5 own their centres, the
    // hypotenuse x + y = 5 does not.
    let display = spans_on_mock(&[[p(0.5, 0.5), p(4.5, 0.5), p(0.5, 4.5)]], 8, 8);
    display.assert_pattern(&[
        "####", //
        "### ", //
        "##  ", //
        "#   ", //
    ]);
}
