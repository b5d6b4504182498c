//! What the file readers and the core's owned-storage API must do with
//! any bytes: give a result that holds what it claims, or an error of one
//! line. The `obj`, `tri`, `scene` and `object` fuzz targets run these
//! checks, and so do the regression tests on every input a fuzzer ever
//! failed on.

use crate::{obj, scene_file, tri_render, trifile};
use embedded_graphics::pixelcolor::Rgb565;
use embedded_graphics::prelude::*;
use quadshade::camera::Camera;
use quadshade::error::Error;
use quadshade::light::{Light, Lights, Lit, Material, ReflectionModel};
use quadshade::mode::ShadingMode;
use quadshade::object::Object;
use quadshade::placement::Placement;
use quadshade::renderer::Renderer;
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

/// The OBJ reader on `data`: every index it accepts is in range, and the
/// packing check on what it accepts passes or says why in one line.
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
            match crate::mesh::check_obj_packing("fuzz.obj", &m) {
                Ok(()) => Ok(()),
                Err(e) => one_line("obj packing", &e),
            }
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

/// Width and height of the target [`object_bytes`] draws into.
pub const OBJECT_TARGET: (usize, usize) = (32, 24);

/// Bytes read in order, zeros once they run out.
struct Reader<'d>(&'d [u8]);

impl Reader<'_> {
    fn byte(&mut self) -> u8 {
        let (first, rest) = self.0.split_first().map_or((0, &[][..]), |(f, r)| (*f, r));
        self.0 = rest;
        first
    }

    /// Any `f32` one time in eight (NaN, infinities, 1e38 ...), else a
    /// number of a scene's size, -8 to 8 in steps of 1/4096.
    fn value(&mut self) -> f32 {
        let raw = [self.byte(), self.byte(), self.byte(), self.byte()];
        if raw[0] & 7 == 0 {
            f32::from_le_bytes(raw)
        } else {
            f32::from(i16::from_le_bytes([raw[1], raw[2]])) / 4096.0
        }
    }

    fn vector(&mut self) -> [f32; 3] {
        [self.value(), self.value(), self.value()]
    }

    /// A coefficient in [0, 1] most times, outside or NaN sometimes.
    fn unit(&mut self) -> f32 {
        match self.byte() {
            250.. => self.value(),
            b => f32::from(b) / 249.0,
        }
    }
}

/// A target that counts its writes and refuses none: each pixel of the
/// frame must be written once, none outside.
struct Counted {
    writes: Vec<u32>,
    outside: usize,
}

impl OriginDimensions for Counted {
    fn size(&self) -> Size {
        Size::new(OBJECT_TARGET.0 as u32, OBJECT_TARGET.1 as u32)
    }
}

impl DrawTarget for Counted {
    type Color = Rgb565;
    type Error = core::convert::Infallible;

    fn draw_iter<I: IntoIterator<Item = Pixel<Rgb565>>>(
        &mut self,
        pixels: I,
    ) -> Result<(), Self::Error> {
        let (w, h) = OBJECT_TARGET;
        for Pixel(p, _) in pixels {
            if (0..w as i32).contains(&p.x) && (0..h as i32).contains(&p.y) {
                self.writes[p.y as usize * w + p.x as usize] += 1;
            } else {
                self.outside += 1;
            }
        }
        Ok(())
    }
}

/// An object from `data` through the owned-storage API: any positions,
/// normals and indices into `Object::new`, any material, lights (any
/// colours and directions), camera (any eye, target and far plane) and
/// placement, drawn by a `Renderer` of one or two layers in one of four
/// modes. A refusal is one line; a frame writes every pixel of the
/// target once and none outside it.
///
/// # Errors
/// What does not hold, in words.
pub fn object_bytes(data: &[u8]) -> Result<(), String> {
    let mut r = Reader(data);
    let vertices = 3 + usize::from(r.byte() % 6);
    let triangles = usize::from(r.byte() % 11);
    let positions: Vec<[f32; 3]> = (0..vertices).map(|_| r.vector()).collect();
    let normals: Vec<[f32; 3]> = (0..vertices).map(|_| r.vector()).collect();
    let index = |r: &mut Reader| u16::from(r.byte()) % (vertices as u16 + 2);
    let tris: Vec<[u16; 3]> = (0..triangles)
        .map(|_| [index(&mut r), index(&mut r), index(&mut r)])
        .collect();
    let (ka, kd, ks) = (r.unit(), r.unit(), r.unit());
    let shininess = f32::from(r.byte());
    let colour = [r.byte(), r.byte(), r.byte()];
    let mut lights = Lights::<2>::new().ambient([r.unit(), r.unit(), r.unit()]);
    for _ in 0..r.byte() % 3 {
        let model = match r.byte() & 1 {
            0 => ReflectionModel::Blinn,
            _ => ReflectionModel::Phong,
        };
        let light = Light::directional(r.vector())
            .with_colour([r.unit(), r.unit(), r.unit()])
            .with_model(model);
        lights = match lights.with(light) {
            Ok(l) => l,
            Err(e) => return one_line("lights", &e.to_string()),
        };
    }
    let far = 0.5 + f32::from(r.byte()) / 8.0;
    let camera = Camera::builder()
        .eye(r.vector())
        .target(r.vector())
        .depth_range(0.1, far)
        .viewport(OBJECT_TARGET.0 as u32, OBJECT_TARGET.1 as u32)
        .build();
    let placement = Placement::IDENTITY
        .scaled(r.value())
        .rotated_deg(r.vector())
        .translated(r.vector());
    let mode = match r.byte() % 4 {
        0 => ShadingMode::Gouraud,
        1 => ShadingMode::Phong,
        2 => ShadingMode::ADAPTIVE,
        _ => ShadingMode::Quadric(SpanMethod::ForwardDifference),
    };
    let two_layers = r.byte() & 1 == 1;
    let material = match Material::new(ka, kd, ks, shininess, colour) {
        Ok(m) => m,
        Err(e) => return one_line("material", &e.to_string()),
    };
    let camera = match camera {
        Ok(c) => c,
        Err(e) => return one_line("camera", &e.to_string()),
    };
    let mesh = (&positions[..], &normals[..], &tris[..]);
    let view = (&camera, &lights as &dyn Lit, mode);
    let drawn = if two_layers {
        draw_object::<2>(mesh, material, placement, view)
    } else {
        draw_object::<1>(mesh, material, placement, view)
    };
    match drawn {
        Ok(target) => {
            if target.outside > 0 {
                return Err(format!("{} writes outside the target", target.outside));
            }
            match target.writes.iter().position(|&n| n != 1) {
                Some(i) => Err(format!("pixel {i} written {} times", target.writes[i])),
                None => Ok(()),
            }
        }
        Err(e) => one_line("object", &e.to_string()),
    }
}

/// A mesh as [`object_bytes`] reads it: positions, normals, triangles.
type FuzzedMesh<'m> = (&'m [[f32; 3]], &'m [[f32; 3]], &'m [[u16; 3]]);

/// [`object_bytes`]'s object of `LAYERS` layers, drawn.
fn draw_object<const LAYERS: usize>(
    (positions, normals, triangles): FuzzedMesh<'_>,
    material: Material,
    placement: Placement,
    (camera, lit, mode): (&Camera, &dyn Lit, ShadingMode),
) -> Result<Counted, Error> {
    let mut object = Object::<8, 10, 30, LAYERS>::new(positions, normals, triangles, material)?;
    object.placement = placement;
    const W: usize = OBJECT_TARGET.0;
    const H: usize = OBJECT_TARGET.1;
    let mut renderer = Box::new(Renderer::<Rgb565, W, H, 4, 4, 2>::new(Rgb565::BLACK));
    renderer.set_mode(mode);
    let mut target = Counted {
        writes: vec![0; W * H],
        outside: 0,
    };
    renderer.draw(&mut target, camera, lit, &mut object)?;
    Ok(target)
}
