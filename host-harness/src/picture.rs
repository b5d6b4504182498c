//! The comparison picture: a scene shaded by several modes side by side,
//! each above its error heat map against f64 per-pixel Phong, labelled
//! with the mode and its largest error. `quadshade-harness picture` writes
//! it; the README shows it.

use crate::framebuffer::FrameBuffer;
use crate::images;
use crate::metrics::{accuracy, pixel_errors, FrameReference};
use crate::render::{prepare, render_frame, HostStorage, ProbeMap};
use crate::scenes::Scene;
use embedded_graphics::mono_font::ascii::FONT_6X10;
use embedded_graphics::mono_font::MonoTextStyle;
use embedded_graphics::pixelcolor::{Rgb888, RgbColor};
use embedded_graphics::prelude::*;
use embedded_graphics::text::{Baseline, Text};
use image::RgbImage;
use quadshade::display::palette;
use quadshade::mode::ShadingMode;

/// Pixels between panels.
const GAP: u32 = 4;

/// Height of a label row.
const LABEL: u32 = 14;

/// The picture of `scene` at `size` per panel, one column per mode: the
/// render on top, its heat map below (black 0, blue 0.5, green 1, yellow
/// 2, red 4 LSB and above).
///
/// # Errors
/// What the core refuses about the scene.
pub fn comparison(
    scene: &Scene,
    size: (u32, u32),
    modes: &[ShadingMode],
) -> Result<RgbImage, String> {
    let (w, h) = size;
    let camera = scene.camera(w, h).map_err(|e| format!("camera: {e}"))?;
    let mut storage = HostStorage::for_scene(scene);
    let mut frame = prepare(scene, &camera, &mut storage).map_err(|e| format!("{e:?}"))?;
    let reference = FrameReference::new(scene, &camera, &frame);
    let columns = modes.len() as u32;
    let (cw, ch) = (columns * w + (columns + 1) * GAP, LABEL + 2 * h + 3 * GAP);
    let mut canvas = FrameBuffer::new(cw, ch, Rgb888::WHITE);
    let map = palette(scene.colour, Rgb888::BLACK);
    let text = MonoTextStyle::new(&FONT_6X10, Rgb888::BLACK);
    for (k, &mode) in modes.iter().enumerate() {
        let x0 = GAP + k as u32 * (w + GAP);
        let (colours, _) = render_frame(&mut frame, mode, &map, 16);
        let (probe, _) = render_frame(&mut frame, mode, &ProbeMap, 16);
        let errors = pixel_errors(&reference, &probe);
        let max = accuracy(&reference, &probe, false).max_err;
        let label = match mode {
            ShadingMode::Quadric(method) => format!("quadric {method} {max:.2} LSB"),
            _ => format!("{mode} {max:.2} LSB"),
        };
        Text::with_baseline(&label, Point::new(x0 as i32, 2), text, Baseline::Top)
            .draw(&mut canvas)
            .map_err(|e| format!("{e:?}"))?;
        let heat = images::heat_map(w, h, &errors);
        for y in 0..h {
            for x in 0..w {
                let c = colours[(y * w + x) as usize];
                let top = ((LABEL + GAP + y) * cw + x0 + x) as usize;
                canvas.pixels[top] = c;
                let [r, g, b] = heat.get_pixel(x, y).0;
                let bottom = ((LABEL + 2 * GAP + h + y) * cw + x0 + x) as usize;
                canvas.pixels[bottom] = Rgb888::new(r, g, b);
            }
        }
    }
    let rgb: Vec<[u8; 3]> = canvas
        .pixels
        .iter()
        .map(|c| [c.r(), c.g(), c.b()])
        .collect();
    Ok(images::rgb(cw, ch, &rgb))
}
