//! What the file readers must do with any bytes: give a result that holds
//! what it claims, or an error of one line. The `obj`, `tri` and `scene`
//! fuzz targets run these checks, and so do the regression tests on every
//! input a fuzzer ever failed on.

use crate::{obj, scene_file, tri_render, trifile};
use quadshade::camera::Camera;
use quadshade::mode::ShadingMode;
use quadshade::span::SpanMethod;
use std::path::Path;

/// Largest side of a scene rendered by [`scene_bytes`]: fuzzing wants
/// many small frames, not a few large ones.
pub const SCENE_SIDE: u32 = 24;

/// Most triangles a fuzzed scene may hold, objects added up; a larger one
/// is parsed and checked but not drawn.
pub const SCENE_TRIANGLES: usize = 8_000;

fn one_line(what: &str, e: &str) -> Result<(), String> {
    if e.contains('\n') || e.is_empty() {
        Err(format!("{what}: the error is not one line: {e:?}"))
    } else {
        Ok(())
    }
}

/// The OBJ reader on `data`: every index it accepts is in range.
///
/// # Errors
/// What does not hold, in words.
pub fn obj_bytes(data: &[u8]) -> Result<(), String> {
    let text = String::from_utf8_lossy(data);
    match obj::parse(&text, "fuzz.obj") {
        Ok(m) => {
            for &(p, n) in m.triangles.iter().flatten() {
                if p >= m.positions.len() || n.is_some_and(|n| n >= m.normals.len()) {
                    return Err(format!("index out of range accepted: ({p}, {n:?})"));
                }
            }
            Ok(())
        }
        Err(e) => one_line("obj", &e.to_string()),
    }
}

/// The tri reader on `data`: what it accepts renders in every mode.
///
/// # Errors
/// What does not hold, in words.
pub fn tri_bytes(data: &[u8]) -> Result<(), String> {
    let text = String::from_utf8_lossy(data);
    match trifile::parse(&text, "fuzz.tri") {
        Ok(file) => {
            for mode in [
                ShadingMode::Gouraud,
                ShadingMode::Phong,
                ShadingMode::ADAPTIVE,
                ShadingMode::Quadric(SpanMethod::ForwardDifference),
                ShadingMode::Quadric(SpanMethod::Wide),
            ] {
                if let Err(e) = tri_render::render(&file, mode, 16, 16) {
                    one_line("tri render", &e)?;
                }
            }
            Ok(())
        }
        Err(e) => one_line("tri", &e.to_string()),
    }
}

/// A scene file's text on `data`, its first two bytes the target size:
/// parsed and checked with meshes relative to a folder that holds none
/// (only `builtin:` meshes load), then, when it has at most
/// [`SCENE_TRIANGLES`], rendered at most [`SCENE_SIDE`] square in three
/// modes.
///
/// # Errors
/// What does not hold, in words.
pub fn scene_bytes(data: &[u8]) -> Result<(), String> {
    let (size, json) = data.split_at(data.len().min(2));
    let side = |i: usize| 1 + u32::from(size.get(i).copied().unwrap_or(0)) % SCENE_SIDE;
    let (w, h) = (side(0), side(1));
    let text = String::from_utf8_lossy(json);
    let spec = match scene_file::parse(&text) {
        Ok(spec) => spec,
        Err(e) => return one_line("scene parse", &e),
    };
    let empty = Path::new("/nonexistent-scene-folder");
    let scene = match scene_file::from_spec(&spec, empty) {
        Ok(scene) => scene,
        Err(e) => return one_line("scene check", &e),
    };
    let triangles: usize = scene.objects.iter().map(|o| o.mesh.triangles.len()).sum();
    if triangles > SCENE_TRIANGLES {
        return Ok(());
    }
    let camera: Camera = match scene.camera(w, h) {
        Ok(c) => c,
        Err(e) => return one_line("scene camera", &e),
    };
    for mode in [
        ShadingMode::Gouraud,
        ShadingMode::ADAPTIVE,
        ShadingMode::Quadric(SpanMethod::ForwardDifference),
    ] {
        match scene_file::render(
            &scene,
            &camera,
            mode,
            embedded_graphics::pixelcolor::Rgb888::new(0, 0, 0),
            4,
        ) {
            Ok((px, _)) if px.len() != (w * h) as usize => {
                return Err(format!("{} pixels for {w}x{h}", px.len()))
            }
            Ok(_) => {}
            Err(e) => one_line("scene render", &e)?,
        }
    }
    Ok(())
}
