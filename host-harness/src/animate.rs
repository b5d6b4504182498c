//! Pictures that move: a turning camera over a built-in scene or a scene
//! file, one panel per method side by side, written as a looping GIF.

use crate::images;
use crate::render;
use crate::scene_file::{self, FileScene};
use crate::scenes::Scene;
use embedded_graphics::pixelcolor::{Rgb888, RgbColor};
use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbaImage};
use quadshade::display::palette;
use quadshade::mode::ShadingMode;
use std::path::Path;

/// What turns: a built-in scene or a scene file.
#[derive(Debug)]
pub enum Source {
    /// A built-in scene, seen by its standard camera.
    Scene(Scene),
    /// A scene file, seen by its camera.
    File(FileScene),
}

/// `eye` turned by `angle` radians about the vertical line through
/// `target` (world y up): the camera orbits, its distance kept.
fn orbit(eye: [f32; 3], target: [f32; 3], angle: f32) -> [f32; 3] {
    let (s, c) = angle.sin_cos();
    let (x, z) = (eye[0] - target[0], eye[2] - target[2]);
    [target[0] + c * x + s * z, eye[1], target[2] - s * x + c * z]
}

/// One `w x h` picture of `source` in `mode`, the camera turned by
/// `angle` radians, on black.
///
/// # Errors
/// What the core refuses.
pub fn picture(
    source: &Source,
    mode: ShadingMode,
    (w, h): (u32, u32),
    angle: f32,
) -> Result<Vec<Rgb888>, String> {
    match source {
        Source::Scene(scene) => {
            let mut params = scene.camera_builder();
            params.eye = orbit(params.eye, params.target, angle);
            let camera = params
                .viewport(w, h)
                .build()
                .map_err(|e| format!("camera: {e}"))?;
            let mut storage = render::HostStorage::for_scene(scene);
            let mut frame =
                render::prepare(scene, &camera, &mut storage).map_err(|e| format!("{e:?}"))?;
            let map = palette(scene.colour, Rgb888::BLACK);
            Ok(render::render_frame(&mut frame, mode, &map, 16).0)
        }
        Source::File(file) => {
            let mut spec = file.camera.clone();
            spec.eye = orbit(spec.eye, spec.target, angle);
            let camera = file
                .camera_seen_from(&spec, w, h)?
                .build()
                .map_err(|e| format!("camera: {e}"))?;
            Ok(scene_file::render(file, &camera, mode, Rgb888::BLACK, 16)?.0)
        }
    }
}

/// `frames` pictures of a full turn, each the methods `modes` side by
/// side in `w x h` panels 4 px apart.
///
/// # Errors
/// What the core refuses; no mode or no frame.
pub fn frames(
    source: &Source,
    modes: &[ShadingMode],
    (w, h): (u32, u32),
    frames: u32,
) -> Result<Vec<RgbaImage>, String> {
    if modes.is_empty() || frames == 0 {
        return Err("an animation needs a method and a frame".into());
    }
    let gap = 4;
    let width = modes.len() as u32 * (w + gap) - gap;
    (0..frames)
        .map(|k| {
            let angle = core::f32::consts::TAU * k as f32 / frames as f32;
            let mut img = RgbaImage::from_pixel(width, h, image::Rgba([0, 0, 0, 255]));
            for (i, &mode) in modes.iter().enumerate() {
                let px = picture(source, mode, (w, h), angle)?;
                let rgb: Vec<[u8; 3]> = px.iter().map(|c| [c.r(), c.g(), c.b()]).collect();
                let panel = image::DynamicImage::ImageRgb8(images::rgb(w, h, &rgb)).to_rgba8();
                image::imageops::replace(&mut img, &panel, i64::from(i as u32 * (w + gap)), 0);
            }
            Ok(img)
        })
        .collect()
}

/// Writes `frames` to `path` as a GIF that loops, `delay_ms` per frame.
///
/// # Errors
/// A file that cannot be written or encoded.
pub fn write_gif(path: &Path, frames: Vec<RgbaImage>, delay_ms: u32) -> Result<(), String> {
    let io = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let file = std::fs::File::create(path).map_err(|e| io(&e))?;
    let mut gif = GifEncoder::new_with_speed(std::io::BufWriter::new(file), 10);
    gif.set_repeat(Repeat::Infinite).map_err(|e| io(&e))?;
    let delay = Delay::from_numer_denom_ms(delay_ms, 1);
    gif.encode_frames(
        frames
            .into_iter()
            .map(|f| Frame::from_parts(f, 0, 0, delay)),
    )
    .map_err(|e| io(&e))
}
