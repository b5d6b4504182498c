//! A layer drawn over a frame in the same pass (`FrameRenderer::with_over`,
//! the specular layer of white highlights): in fixed surfaces the bits of
//! two frames drawn one after the other, in adaptive shading its own
//! bits, for every strip height and active list; and its refusals.

use embedded_graphics::pixelcolor::Rgb565;
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::Rectangle;
use quadshade::display::hash::HashTarget;
use quadshade::display::highlight::{highlight, Highlight};
use quadshade::display::{palette, Palette};
use quadshade::error::{RenderError, Storage, StorageTooSmall};
use quadshade::parts::*;
use quadshade_harness::render::{layered_hash, HostStorage, Layering, RenderBuffers};
use quadshade_harness::scenes::{built_in, Scene};

const SIZE: u32 = 96;

/// The first layer's frame and the second's, a layer of it.
fn frames<'s>(
    scene: &'s Scene,
    camera: &Camera,
    (first, second): (&'s mut HostStorage, &'s mut HostStorage),
) -> (Frame<'s, 's>, Frame<'s, 's>) {
    let storage = |s: &'s mut HostStorage| FrameStorage {
        vertices: &mut s.vertices,
        edges: Some(EdgeCache {
            map: &scene.mesh.edge_map,
            midpoints: &mut s.midpoints,
        }),
    };
    let material = scene.material();
    let mesh = scene.mesh.core().unwrap();
    let diffuse = Frame::prepare(
        mesh,
        camera,
        scene.light,
        scene.model,
        material.diffuse_part(),
        storage(first),
    )
    .unwrap();
    let specular = Frame::layer_of(&diffuse, material.specular_part(), storage(second)).unwrap();
    (diffuse, specular)
}

/// A one-pass render as the renderer hands it over, or its refusal.
type OnePass<'a> =
    Result<FrameRenderer<'a, 'a, 'a, Palette<Rgb565>, (), Highlight<Rgb565>>, RenderError<()>>;

/// Sets a one-pass render of `scene` up in `mode` with `active` slots and
/// `slots` surface slots, and hands it to `f` with strip buffers of `rows`
/// rows (`over_row`: whether they hold the layer's row).
fn with_one_pass<R>(
    scene: &Scene,
    mode: ShadingMode,
    (active, slots, rows, over_row): (usize, usize, u32, bool),
    f: impl for<'a> FnOnce(OnePass<'a>, StripBuffers<'a, Rgb565>) -> R,
) -> R {
    let camera = scene.camera(SIZE, SIZE);
    let (mut a, mut b) = (HostStorage::for_scene(scene), HostStorage::for_scene(scene));
    let (mut diffuse, mut specular) = frames(scene, &camera, (&mut a, &mut b));
    let (colours, white) = (
        palette(scene.colour, Rgb565::BLACK),
        highlight(Rgb565::BLACK),
    );
    let mut buffers = RenderBuffers::new(scene.mesh.triangles.len(), SIZE, active);
    let mut surfaces = vec![OverSlot::EMPTY; slots];
    let style = Style {
        mode,
        cull: Cull::Back,
        palette: &colours,
    };
    let render = FrameRenderer::new(&mut diffuse, style, buffers.storage(), ()).unwrap();
    let over = OverLayer {
        frame: &mut specular,
        palette: &white,
        surfaces: &mut surfaces,
    };
    let n = (SIZE * rows) as usize;
    let (mut colour, mut depth) = (vec![Rgb565::BLACK; n], vec![0u32; n]);
    let width = SIZE as usize;
    let (mut row, mut layer_row) = (vec![Intensity::ZERO; width], vec![Intensity::ZERO; width]);
    let strip = StripBuffers {
        colour: &mut colour,
        depth: &mut depth,
        row: &mut row,
        over_row: if over_row { &mut layer_row } else { &mut [] },
    };
    f(render.with_over::<_, ()>(over), strip)
}

/// The hash of `scene` drawn in one pass, `rows` rows per strip, with
/// `active` slots, and what the render counted.
fn one_pass(scene: &Scene, mode: ShadingMode, rows: u32, active: usize) -> (u32, RenderStats) {
    with_one_pass(
        scene,
        mode,
        (active, active, rows, true),
        |render, strip| {
            let mut render = render.unwrap();
            let mut target = HashTarget::new(SIZE, SIZE);
            let stats = render_frames_onto(
                core::slice::from_mut(&mut render),
                strip,
                Rgb565::BLACK,
                |s, px| {
                    let area = Rectangle::new(Point::new(0, s.y0 as i32), Size::new(SIZE, s.rows));
                    target.fill_contiguous(&area, px.iter().copied())
                },
            )
            .unwrap();
            (target.hash, stats)
        },
    )
}

#[test]
fn one_pass_keeps_its_bits_at_every_strip_height_and_active_list() {
    for name in ["icosphere-2", "torus-32x16"] {
        let scene = built_in(name).unwrap();
        let camera = scene.camera(SIZE, SIZE);
        for mode in [
            ShadingMode::Gouraud,
            ShadingMode::Phong,
            ShadingMode::Quadric(SpanMethod::ForwardDifference),
            ShadingMode::ADAPTIVE,
        ] {
            let two_frames = layered_hash(&scene, &camera, mode, 16, Layering::TwoFrames);
            let reference = match mode {
                // One decision for both layers: other bits than two
                // frames deciding each layer, the same at every strip.
                ShadingMode::Adaptive { .. } => {
                    layered_hash(&scene, &camera, mode, 16, Layering::OnePass)
                }
                _ => two_frames,
            };
            let mut setups = None;
            for (rows, active) in [(1, 0), (2, 1), (7, 3), (16, 8), (SIZE, 512)] {
                let (hash, stats) = one_pass(&scene, mode, rows, active);
                assert_eq!(
                    hash, reference,
                    "{name} {mode:?} rows {rows} active {active}"
                );
                // With room for every triangle, each is set up once.
                if active == 512 {
                    setups = Some(stats.setups - stats.resetups);
                }
            }
            let setups = setups.unwrap();
            assert!(setups > 0 && setups < scene.mesh.triangles.len() as u32);
        }
    }
}

#[test]
fn a_layer_of_a_frame_has_the_nodes_of_a_frame_projected_again() {
    let scene = built_in("icosphere-2").unwrap();
    let camera = scene.camera(SIZE, SIZE);
    let (mut a, mut b) = (
        HostStorage::for_scene(&scene),
        HostStorage::for_scene(&scene),
    );
    let (_, layer) = frames(&scene, &camera, (&mut a, &mut b));
    let mut c = HostStorage::for_scene(&scene);
    let again = Frame::prepare(
        scene.mesh.core().unwrap(),
        &camera,
        scene.light,
        scene.model,
        scene.material().specular_part(),
        FrameStorage {
            vertices: &mut c.vertices,
            edges: Some(EdgeCache {
                map: &scene.mesh.edge_map,
                midpoints: &mut c.midpoints,
            }),
        },
    )
    .unwrap();
    assert_eq!(layer.vertices(), again.vertices());
    assert_eq!(layer.lighting(), again.lighting());
    assert!(layer.vertices().iter().any(|v| v.projected().is_some()));
}

#[test]
fn an_over_layer_is_refused_where_it_cannot_be_drawn() {
    let scene = built_in("icosphere-2").unwrap();
    let attempt = |mode: ShadingMode, slots: usize| {
        with_one_pass(&scene, mode, (8, slots, 4, true), |r, _| r.err())
    };
    assert_eq!(attempt(ShadingMode::ADAPTIVE, 8), None);
    // A surface slot for every active slot.
    assert_eq!(
        attempt(ShadingMode::Gouraud, 7),
        Some(RenderError::Storage(StorageTooSmall {
            storage: Storage::LayerSurfaces,
            needs: 8,
            has: 7
        }))
    );
    assert_eq!(attempt(ShadingMode::Gouraud, 8), None);
    // A strip without a row for the layer holds no row of it.
    let drawn = with_one_pass(
        &scene,
        ShadingMode::Gouraud,
        (8, 8, 4, false),
        |r, strip| {
            let mut render = r.unwrap();
            render_frames_onto(
                core::slice::from_mut(&mut render),
                strip,
                Rgb565::BLACK,
                |_, _| Ok::<(), ()>(()),
            )
        },
    );
    assert_eq!(
        drawn,
        Err(RenderError::Storage(StorageTooSmall {
            storage: Storage::Strip,
            needs: SIZE as usize,
            has: 0
        }))
    );
}
