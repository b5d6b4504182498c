//! Layers drawn in one pass (`FrameRenderer::with_layer`: the specular
//! layer of white highlights over the diffuse one, or any `L` layers): in
//! fixed surfaces the bits of the layers drawn one after the other, in
//! adaptive shading its own bits, for every strip height and active
//! list; and its refusals.

use embedded_graphics::pixelcolor::Rgb565;
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::Rectangle;
use quadshade::camera::Camera;
use quadshade::display::hash::HashTarget;
use quadshade::display::highlight::{highlight, Highlight};
use quadshade::display::{palette, Palette};
use quadshade::error::{RenderError, Storage, StorageTooSmall};
use quadshade::frame::Frame;
use quadshade::intensity::Intensity;
use quadshade::mode::ShadingMode;
use quadshade::raster::Cull;
use quadshade::render::{
    render_frames_onto, ColourMap, FrameRenderer, LayerColours, RenderStats, StripBuffers, Style,
    TwoLayers,
};
use quadshade::span::SpanMethod;
use quadshade_harness::render::{layered_hash, HostStorage, Layering, RenderBuffers};
use quadshade_harness::scenes::{built_in, Scene};

const SIZE: u32 = 96;

/// The first layer's frame and the second's, a layer of it.
fn frames<'s>(
    scene: &'s Scene,
    camera: &Camera,
    (first, second): (&'s mut HostStorage, &'s mut HostStorage),
) -> (Frame<'s, 's>, Frame<'s, 's>) {
    let material = scene.material();
    let mesh = scene.mesh.core().unwrap();
    let diffuse = Frame::prepare(
        mesh,
        camera,
        scene.light,
        scene.model,
        material.diffuse_part(),
        first.frame_storage(scene),
    )
    .unwrap();
    let specular = Frame::layer_of(
        &diffuse,
        material.specular_part(),
        second.frame_storage(scene),
    )
    .unwrap();
    (diffuse, specular)
}

/// The map of white highlights drawn in one pass.
type WhiteHighlights<'a> = TwoLayers<'a, Palette<Rgb565>, Highlight<Rgb565>>;

/// A one-pass render as the renderer hands it over, or its refusal.
type OnePass<'a, 'f> =
    Result<FrameRenderer<'a, 'f, 'f, WhiteHighlights<'a>, (), 2>, RenderError<()>>;

/// Sets a one-pass render of `scene` up in `mode` with `active` slots,
/// and hands it to `f` with strip buffers of `rows` rows
/// (`layer_row`: whether they hold the second layer's row).
fn with_one_pass<R>(
    scene: &Scene,
    mode: ShadingMode,
    (active, rows, layer_row): (usize, u32, bool),
    f: impl for<'a, 'f> FnOnce(OnePass<'a, 'f>, StripBuffers<'a, Rgb565>) -> R,
) -> R {
    let camera = scene.camera(SIZE, SIZE).unwrap();
    let (mut a, mut b) = (HostStorage::for_scene(scene), HostStorage::for_scene(scene));
    let (mut diffuse, mut specular) = frames(scene, &camera, (&mut a, &mut b));
    let (colours, white) = (
        palette(scene.colour, Rgb565::BLACK),
        highlight(Rgb565::BLACK),
    );
    let mut buffers = RenderBuffers::<2>::new(scene.mesh.triangles.len(), SIZE, active);
    let both = TwoLayers {
        first: &colours,
        second: Some(&white),
    };
    let style = Style {
        mode,
        cull: Cull::Back,
        palette: &both,
    };
    let render = FrameRenderer::new(&mut diffuse, style, buffers.storage(), ()).unwrap();
    let n = (SIZE * rows) as usize;
    let (mut colour, mut depth) = (vec![Rgb565::BLACK; n], vec![0u32; n]);
    let width = SIZE as usize;
    let mut rows = vec![Intensity::ZERO; if layer_row { 2 * width } else { width }];
    let strip = StripBuffers {
        colour: &mut colour,
        depth: &mut depth,
        rows: &mut rows,
    };
    f(render.with_layer(&mut specular), strip)
}

/// The hash of `scene` drawn in one pass, `rows` rows per strip, with
/// `active` slots, and what the render counted.
fn one_pass(scene: &Scene, mode: ShadingMode, rows: u32, active: usize) -> (u32, RenderStats) {
    with_one_pass(scene, mode, (active, rows, true), |render, strip| {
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
    })
}

#[test]
fn one_pass_keeps_its_bits_at_every_strip_height_and_active_list() {
    for name in ["icosphere-2", "torus-32x16"] {
        let scene = built_in(name).unwrap();
        let camera = scene.camera(SIZE, SIZE).unwrap();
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
    let camera = scene.camera(SIZE, SIZE).unwrap();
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
        c.frame_storage(&scene),
    )
    .unwrap();
    assert_eq!(layer.vertices(), again.vertices());
    assert_eq!(layer.lighting(), again.lighting());
    assert!(layer.vertices().iter().any(|v| v.projected().is_some()));
}

#[test]
fn a_layer_is_refused_where_it_cannot_be_drawn() {
    let scene = built_in("icosphere-2").unwrap();
    assert!(with_one_pass(
        &scene,
        ShadingMode::ADAPTIVE,
        (8, 4, true),
        |r, _| r.is_ok()
    ));
    // A render of one layer at most takes no second.
    let camera = scene.camera(SIZE, SIZE).unwrap();
    let (mut d, mut e) = (
        HostStorage::for_scene(&scene),
        HostStorage::for_scene(&scene),
    );
    let (mut first, mut second) = frames(&scene, &camera, (&mut d, &mut e));
    let colours = palette(scene.colour, Rgb565::BLACK);
    let style = Style {
        mode: ShadingMode::Gouraud,
        cull: Cull::Back,
        palette: &colours,
    };
    let mut buffers = RenderBuffers::<1>::for_frame(&first);
    let one = FrameRenderer::new(&mut first, style, buffers.storage(), ()).unwrap();
    assert_eq!(
        one.with_layer::<()>(&mut second).err(),
        Some(RenderError::Storage(StorageTooSmall {
            storage: Storage::Layers,
            needs: 2,
            has: 1
        }))
    );
    // A strip without a row for the second layer holds no row of it.
    let drawn = with_one_pass(&scene, ShadingMode::Gouraud, (8, 4, false), |r, strip| {
        let mut render = r.unwrap();
        render_frames_onto(
            core::slice::from_mut(&mut render),
            strip,
            Rgb565::BLACK,
            |_, _| Ok::<(), ()>(()),
        )
    });
    assert_eq!(
        drawn,
        Err(RenderError::Storage(StorageTooSmall {
            storage: Storage::Strip,
            needs: SIZE as usize,
            has: SIZE as usize / 2
        }))
    );
}

/// Every layer's intensity bits at a pixel (0 for a layer not drawn
/// there) and its triangle: a map of three layers that loses nothing.
struct ThreeRaw;

impl LayerColours<3> for ThreeRaw {
    type Colour = [i32; 4];

    fn pixel(&self, i: &[Intensity; 3], drawn: u32, t: u32, _: u32, _: u32) -> [i32; 4] {
        let bits = |k: usize| match drawn & (1 << k) {
            0 => 0,
            _ => i[k].to_bits(),
        };
        [bits(0), bits(1), bits(2), t as i32]
    }

    fn uncovered(&self) -> [i32; 4] {
        [-1; 4]
    }
}

/// One layer's intensity bits at a pixel and its triangle.
struct OneRaw;

impl ColourMap for OneRaw {
    type Colour = [i32; 4];

    fn colour(&self, i: Intensity, t: u32, _: u32, _: u32) -> [i32; 4] {
        [i.to_bits(), 0, 0, t as i32]
    }

    fn background(&self) -> [i32; 4] {
        [-1; 4]
    }
}

/// Renders `renderer` strip by strip, 5 rows at a time, into every
/// pixel's value.
fn pixels<M: LayerColours<L, Colour = [i32; 4]>, const L: usize>(
    renderer: FrameRenderer<'_, '_, '_, M, (), L>,
) -> Vec<[i32; 4]> {
    let width = renderer.frame().width() as usize;
    let n = width * 5;
    let (mut colour, mut depth) = (vec![[0; 4]; n], vec![0u32; n]);
    let mut rows = vec![Intensity::ZERO; L * width];
    let strip = StripBuffers {
        colour: &mut colour,
        depth: &mut depth,
        rows: &mut rows,
    };
    let mut out = Vec::new();
    render_frames_onto(&mut [renderer], strip, [-1; 4], |_, px| {
        out.extend_from_slice(px);
        Ok::<(), ()>(())
    })
    .unwrap();
    out
}

/// Three layers, a light's diffuse term, a second grey light's diffuse
/// term and both lights' specular term, drawn in one pass of a renderer of
/// `L = 3`: in every fixed surface each pixel's three intensities and its
/// triangle are, bit for bit, those of the three layers drawn one after
/// the other.
#[test]
fn three_layers_in_one_pass_are_the_layers_drawn_one_after_the_other() {
    use quadshade::frame::screen_lighting;
    use quadshade::light::{Light, Lights};
    for name in ["icosphere-2", "torus-32x16"] {
        let scene = built_in(name).unwrap();
        let camera = scene.camera(SIZE, SIZE).unwrap();
        let material = scene.material();
        let (a, b) = ([-0.5, 0.8, 1.0], [0.9, 0.2, 0.5]);
        let first = Light::directional(a).with_model(scene.model);
        let second = Light::directional(b).with_model(scene.model);
        let both = Lights::<2>::new()
            .ambient([0.0; 3])
            .with(first)
            .unwrap()
            .with(second)
            .unwrap();
        let lit = |l: &dyn quadshade::light::Lit, m| screen_lighting(&camera, l, m).unwrap();
        let lightings = [
            lit(&first, material.diffuse_part()),
            lit(
                &Lights::<1>::new().ambient([0.0; 3]).with(second).unwrap(),
                material.diffuse_part(),
            ),
            lit(&both, material.specular_part()),
        ];
        let mut storage = [(); 3].map(|_| HostStorage::for_scene(&scene));
        let [s0, s1, s2] = &mut storage;
        let mesh = scene.mesh.core().unwrap();
        let view = quadshade::frame::ObjectView {
            camera: &camera,
            placement: quadshade::placement::Placement::IDENTITY,
            depth: None,
        };
        let mut f0 =
            Frame::prepare_lit(mesh, &view, lightings[0], s0.frame_storage(&scene)).unwrap();
        let mut f1 = Frame::layer_lit(&f0, lightings[1], s1.frame_storage(&scene)).unwrap();
        let mut f2 = Frame::layer_lit(&f0, lightings[2], s2.frame_storage(&scene)).unwrap();
        for mode in [
            ShadingMode::Flat,
            ShadingMode::Gouraud,
            ShadingMode::Phong,
            ShadingMode::Quadric(SpanMethod::ForwardDifference),
            ShadingMode::Quadric(SpanMethod::Wide),
        ] {
            let style = |palette| Style {
                mode,
                cull: Cull::Back,
                palette,
            };
            let mut buffers = RenderBuffers::<3>::for_frame(&f0);
            let one_pass = FrameRenderer::new(&mut f0, style(&ThreeRaw), buffers.storage(), ())
                .unwrap()
                .with_layer::<()>(&mut f1)
                .unwrap()
                .with_layer::<()>(&mut f2)
                .unwrap();
            let together = pixels(one_pass);
            let mut apart = Vec::new();
            for f in [&mut f0, &mut f1, &mut f2] {
                let mut buffers = RenderBuffers::<1>::for_frame(f);
                let style = Style {
                    mode,
                    cull: Cull::Back,
                    palette: &OneRaw,
                };
                apart.push(pixels(
                    FrameRenderer::new(f, style, buffers.storage(), ()).unwrap(),
                ));
            }
            let mut covered = 0;
            for (p, px) in together.iter().enumerate() {
                let want = [
                    apart[0][p][0],
                    apart[1][p][0],
                    apart[2][p][0],
                    apart[0][p][3],
                ];
                let want = if apart[0][p][3] < 0 { [-1; 4] } else { want };
                assert_eq!(*px, want, "{name} {mode:?} pixel {p}");
                for layer in &apart {
                    assert_eq!(layer[p][3], apart[0][p][3], "{name} {mode:?}: one owner");
                }
                covered += usize::from(px[3] >= 0);
            }
            // The layers differ, and each lights the mesh somewhere.
            assert!(covered > 1000, "{name} {mode:?}: {covered} pixels");
            for k in 0..3 {
                assert!(
                    together.iter().any(|px| px[k] > 0),
                    "{name} {mode:?} layer {k}"
                );
            }
            assert!(together.iter().any(|px| px[0] != px[1]), "{name} {mode:?}");
        }
    }
}
