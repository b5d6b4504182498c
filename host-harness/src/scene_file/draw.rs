//! A scene file drawn: every frame through one depth test, strip by
//! strip, into colours, an RGBA image or a hash.

use super::fine_maps::FineMaps;
use super::plan::{drawn_over, frames_of, FramePlan};
use super::{FileScene, SceneObject};
use crate::render::{RenderBuffers, HOST_ACTIVE};
use core::convert::Infallible;
use embedded_graphics::pixelcolor::{Rgb888, RgbColor};
use quadshade::camera::Camera;
use quadshade::frame::{screen_lighting, ObjectView};
use quadshade::frame::{EdgeCache, Frame, FrameStorage, VertexNode};
use quadshade::intensity::Intensity;
use quadshade::mode::ShadingMode;
use quadshade::projection::DepthRange;
use quadshade::raster::Cull;
use quadshade::render::{
    render_frames_onto, ColourMap, FrameRenderer, RenderStats, StripBuffers, Style, TwoLayers,
};

/// Projects every frame of `scene` ([`frames_of`]) for `camera` with one
/// shared depth range, sets up a frame renderer per frame in `mode` with
/// the map `map_of` gives it, and hands them to `draw`.
///
/// # Errors
/// What the core refuses.
pub fn with_renderers<M: ColourMap, R>(
    scene: &FileScene,
    camera: &Camera,
    mode: ShadingMode,
    map_of: impl Fn(&FramePlan) -> M,
    draw: impl FnOnce(&mut [FrameRenderer<'_, '_, '_, TwoLayers<'_, M>, (), 2>]) -> R,
) -> Result<R, String> {
    let depth = DepthRange::around(camera, scene.objects.iter().map(SceneObject::reach));
    let list = frames_of(scene);
    let mut nodes: Vec<(Vec<VertexNode>, Vec<Intensity>)> = list
        .iter()
        .map(|f| {
            let mesh = &scene.objects[f.of.object].mesh;
            (
                vec![VertexNode::default(); mesh.positions.len()],
                vec![Intensity::ZERO; mesh.edges],
            )
        })
        .collect();
    let mut frames = Vec::new();
    for (plan, (vertices, midpoints)) in list.iter().zip(&mut nodes) {
        let o = &scene.objects[plan.of.object];
        let view = ObjectView {
            camera,
            placement: o.placement,
            depth,
        };
        let storage = FrameStorage {
            vertices,
            edges: Some(EdgeCache {
                map: &o.mesh.edge_map,
                midpoints,
            }),
        };
        let mesh = o
            .mesh
            .core()
            .map_err(|e| format!("{}: {e:?}", o.mesh.name))?;
        let lighting = screen_lighting(camera, &plan.lit, plan.material)
            .map_err(|e| format!("lights: {e:?}"))?;
        let frame = Frame::prepare_lit(mesh, &view, lighting, storage)
            .map_err(|e| format!("{}: {e:?}", o.mesh.name))?;
        frames.push(frame);
    }
    let maps: Vec<M> = list.iter().map(&map_of).collect();
    // One pass per frame not drawn over another: its map, and the map of
    // the frame drawn over it in the same pass.
    let over_next = drawn_over(&list);
    let pairs: Vec<TwoLayers<'_, M>> = (0..list.len())
        .filter(|&k| k == 0 || !over_next[k - 1])
        .map(|k| TwoLayers {
            first: &maps[k],
            second: over_next[k].then(|| &maps[k + 1]),
        })
        .collect();
    let mut buffers: Vec<RenderBuffers<2>> =
        pairs.iter().map(|_| RenderBuffers::new(0, 0, 0)).collect();
    let mut renderers = Vec::new();
    let mut layers = frames.iter_mut().zip(&list).zip(&over_next);
    for (pair, b) in pairs.iter().zip(&mut buffers) {
        let Some(((frame, plan), &over)) = layers.next() else {
            break;
        };
        let mesh = &scene.objects[plan.of.object].mesh;
        *b = RenderBuffers::new(mesh.triangles.len(), camera.height(), HOST_ACTIVE);
        let style = Style {
            mode,
            cull: Cull::Back,
            palette: pair,
        };
        let mut r =
            FrameRenderer::new(frame, style, b.storage(), ()).map_err(|e| format!("{e:?}"))?;
        if over {
            let Some(((next, _), _)) = layers.next() else {
                break;
            };
            r = r
                .with_layer::<Infallible>(next)
                .map_err(|e| format!("{e:?}"))?;
        }
        renderers.push(r);
    }
    Ok(draw(&mut renderers))
}

/// Renders every frame of `scene` for `camera` in `mode` through one
/// depth test per strip of `rows`, into `background`, through the maps
/// `map_of` gives: the pixels row by row.
///
/// # Errors
/// What the core refuses.
pub fn render_mapped<M: ColourMap>(
    scene: &FileScene,
    camera: &Camera,
    mode: ShadingMode,
    map_of: impl Fn(&FramePlan) -> M,
    background: M::Colour,
    rows: u32,
) -> Result<(Vec<M::Colour>, RenderStats), String> {
    let w = camera.width();
    let n = (w * rows.max(1)) as usize;
    let (mut colour, mut depth_keys) = (vec![background; n], vec![0u32; n]);
    let mut rows = vec![Intensity::ZERO; 2 * w as usize];
    let mut out = Vec::with_capacity((w * camera.height()) as usize);
    let stats = with_renderers(scene, camera, mode, map_of, |renderers| {
        let strip = StripBuffers {
            colour: &mut colour,
            depth: &mut depth_keys,
            rows: &mut rows,
        };
        render_frames_onto(renderers, strip, background, |_, px| {
            out.extend_from_slice(px);
            Ok::<(), Infallible>(())
        })
    })?
    .map_err(|e| format!("{e:?}"))?;
    if out.is_empty() {
        // No frame to draw (no objects): the background alone.
        out = vec![background; (w * camera.height()) as usize];
    }
    Ok((out, stats))
}

/// Renders `scene` on `background`: each material's colour times its
/// diffuse light, and white highlights over it, rounded once
/// ([`super::fine_maps`]).
///
/// # Errors
/// What the core refuses.
pub fn render(
    scene: &FileScene,
    camera: &Camera,
    mode: ShadingMode,
    background: Rgb888,
    rows: u32,
) -> Result<(Vec<Rgb888>, RenderStats), String> {
    let fine = FineMaps::of(scene, &frames_of(scene), background);
    render_mapped(scene, camera, mode, |f| fine.map(f), background, rows)
}

/// Renders `scene` as an RGBA image: alpha 0 where no object covers a
/// pixel. Two renders, on black and on white: a covered pixel's colour
/// does not depend on the background.
///
/// # Errors
/// As [`render`].
pub fn render_rgba(
    scene: &FileScene,
    camera: &Camera,
    mode: ShadingMode,
    rows: u32,
) -> Result<image::RgbaImage, String> {
    let (on_black, _) = render(scene, camera, mode, Rgb888::BLACK, rows)?;
    let (on_white, _) = render(scene, camera, mode, Rgb888::WHITE, rows)?;
    let (w, h) = (camera.width(), camera.height());
    Ok(image::RgbaImage::from_fn(w, h, |x, y| {
        let i = (y * w + x) as usize;
        let (a, b) = (on_black[i], on_white[i]);
        if a == b {
            image::Rgba([a.r(), a.g(), a.b(), 255])
        } else {
            image::Rgba([0, 0, 0, 0])
        }
    }))
}

/// The hash of `scene` drawn for `camera` in `mode` in Rgb565 on black
/// ([`quadshade::display::hash::HashTarget`]): what firmware drawing the
/// same scene through [`quadshade::renderer::Renderer::draw_scene`] prints.
///
/// # Errors
/// What the core refuses.
pub fn hash(
    scene: &FileScene,
    camera: &Camera,
    mode: ShadingMode,
    rows: u32,
) -> Result<u32, String> {
    use embedded_graphics::pixelcolor::Rgb565;
    use embedded_graphics::prelude::*;
    use quadshade::display::hash::HashTarget;
    let black = Rgb565::BLACK;
    let map_of = |f: &FramePlan| f.colouring.map(black);
    let (px, _) = render_mapped(scene, camera, mode, map_of, black, rows)?;
    let mut target = HashTarget::new(camera.width(), camera.height());
    let area = embedded_graphics::primitives::Rectangle::new(
        Point::zero(),
        Size::new(camera.width(), camera.height()),
    );
    let Ok(()) = target.fill_contiguous(&area, px);
    Ok(target.hash)
}
