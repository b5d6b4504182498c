//! Rendering a tri file with the core: each triangle shaded by the same
//! `ShadedTriangle` the mesh renderer uses, nodes lit by the core's
//! fixed-point lighting, no depth test (later triangles draw over earlier
//! ones), both windings drawn.

use crate::reference::{Model, ScreenTri};
use crate::trifile::TriFile;
use quadshade::adaptive::AdaptiveCounts;
use quadshade::frame::TriangleNodes;
use quadshade::intensity::Intensity;
use quadshade::light::{Lighting, Material, ReflectionModel};
use quadshade::mode::ShadingMode;
use quadshade::point::SubpixelPoint;
use quadshade::raster::Cull;
use quadshade::render::shade_triangle;
use quadshade::shade::ShadedTriangle;
use quadshade::shade::Window;
use quadshade::vector::{Vec3q, VEC_ONE};

/// One rendered pixel of a tri file: the raw intensity, or uncovered.
pub type TriPixel = Option<Intensity>;

fn q(v: [f64; 3]) -> Vec3q {
    Vec3q(v.map(|c| (c * f64::from(VEC_ONE)).round() as i32))
}

/// The core's lighting for the file's f64 lighting.
///
/// # Errors
/// A material the core refuses.
pub fn core_lighting(file: &TriFile) -> Result<Lighting, String> {
    let l = &file.lighting;
    let model = match l.model {
        Model::Blinn => ReflectionModel::Blinn,
        Model::Phong => ReflectionModel::Phong,
    };
    let material = Material::new(
        l.ka as f32,
        l.kd as f32,
        l.ks as f32,
        l.shininess as f32,
        [255; 3],
    )
    .map_err(|e| format!("material: {e:?}"))?;
    Lighting::new(q(l.light), model, material).ok_or_else(|| "light: zero direction".to_string())
}

/// The core's nodes of one tri-file triangle; `None` when a vertex is
/// outside the guard band.
#[must_use]
pub fn core_nodes(t: &ScreenTri, lighting: &Lighting) -> Option<(TriangleNodes, [Intensity; 3])> {
    let mut position = [SubpixelPoint::default(); 3];
    for (p, src) in position.iter_mut().zip(&t.p) {
        *p = SubpixelPoint::snap(src[0] as f32, src[1] as f32)?;
    }
    let normal = t.n.map(|n| q(n).normalised().unwrap_or(Vec3q::ZERO));
    let nodes = TriangleNodes {
        position,
        depth: [0; 3],
        normal,
        vertex: normal.map(|n| lighting.intensity(n)),
    };
    let mid = [0, 1, 2].map(|k| lighting.midpoint_intensity(normal[k], normal[(k + 1) % 3]));
    Some((nodes, mid))
}

/// Renders `file` into `width x height` pixels with `mode`; also returns
/// the triangle of each pixel.
///
/// # Errors
/// As [`core_lighting`].
pub fn render(
    file: &TriFile,
    mode: ShadingMode,
    width: u32,
    height: u32,
) -> Result<(Vec<TriPixel>, Vec<Option<usize>>), String> {
    let lighting = core_lighting(file)?;
    let mut pixels = vec![None; (width * height) as usize];
    let mut owner = vec![None; (width * height) as usize];
    let mut row = vec![Intensity::ZERO; width as usize];
    for (index, t) in file.tris.iter().enumerate() {
        let Some((nodes, mid)) = core_nodes(t, &lighting) else {
            continue;
        };
        let mut draw = |s: &mut ShadedTriangle, _, _| {
            while !s.is_done() {
                let py = s.row();
                if let Some(r) = s.shade_row(&lighting, &mut row) {
                    let base = (py as u32 * width) as usize + r.x as usize;
                    for (j, &i) in row[..r.len].iter().enumerate() {
                        pixels[base + j] = Some(i);
                        owner[base + j] = Some(index);
                    }
                }
                s.advance();
            }
        };
        let window = Window {
            size: (width, height),
            cull: Cull::None,
            rows: (0, height as i32 - 1),
        };
        // A triangle with no pixels draws nothing.
        let mut counts = AdaptiveCounts::default();
        let _ = shade_triangle(
            &nodes,
            || mid,
            &lighting,
            mode,
            window,
            (None, &mut counts),
            &mut draw,
        );
    }
    Ok((pixels, owner))
}

/// The 8-bit gray + alpha image of a render.
#[must_use]
pub fn to_image(pixels: &[TriPixel], width: u32, height: u32) -> image::GrayAlphaImage {
    image::GrayAlphaImage::from_fn(width, height, |x, y| {
        match pixels[(y * width + x) as usize] {
            Some(i) => image::LumaA([i.to_u8(), 255]),
            None => image::LumaA([0, 0]),
        }
    })
}
