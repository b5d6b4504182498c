//! The owned-storage renderer draws what the caller-storage parts draw,
//! bit for bit, and refuses targets, viewports and meshes it was not
//! sized for.

use embedded_graphics::pixelcolor::Rgb565;
use embedded_graphics::prelude::*;
use quadshade::prelude::*;
use quadshade::render::{ActiveSlot, StripBuffers};
use quadshade_harness::framebuffer::FrameBuffer;
use quadshade_harness::render::{prepare, HostStorage, RenderBuffers};
use quadshade_harness::scenes::{built_in, Scene};

const SIZE: u32 = 96;

fn by_parts(scene: &Scene, mode: ShadingMode) -> (FrameBuffer<Rgb565>, RenderStats) {
    let camera = scene.camera(SIZE, SIZE);
    let mut storage = HostStorage::for_scene(scene);
    let mut frame = prepare(scene, &camera, &mut storage).unwrap();
    let mut fb = FrameBuffer::new(SIZE, SIZE, Rgb565::BLACK);
    let n = (SIZE * 16) as usize;
    let (mut colour, mut depth) = (vec![Rgb565::BLACK; n], vec![0u32; n]);
    let mut row = vec![quadshade::Intensity::ZERO; SIZE as usize];
    let buffers = StripBuffers {
        colour: &mut colour,
        depth: &mut depth,
        row: &mut row,
    };
    let mut render = RenderBuffers::for_frame(&frame);
    let stats = quadshade::parts::draw_frame(
        &mut fb,
        &mut frame,
        mode,
        Cull::Back,
        buffers,
        render.storage(),
        Rgb565::BLACK,
    )
    .unwrap();
    (fb, stats)
}

fn object<const V: usize, const T: usize, const E: usize>(
    scene: &Scene,
) -> Result<Object<V, T, E>, Error> {
    let [ka, kd, ks, n] = scene.coefficients;
    let material = Material::builder()
        .colour(scene.colour)
        .ambient(ka)
        .diffuse(kd)
        .specular(ks)
        .shininess(n)
        .build()?;
    Object::new(
        &scene.mesh.positions,
        &scene.mesh.normals,
        &scene.mesh.triangles,
        material,
    )
}

#[test]
fn the_renderer_draws_the_parts_bits_in_every_mode() {
    let scene = built_in("icosphere-2").unwrap();
    let mut ball = object::<162, 320, 480>(&scene).unwrap();
    assert_eq!(
        (ball.vertices(), ball.triangles(), ball.edges()),
        (162, 320, 480)
    );
    let camera = scene.camera(SIZE, SIZE);
    let light = Light::directional(scene.light).with_model(scene.model);
    // Boxed: 96 x 16 strips of colour and depth are too much for a test
    // thread's stack in a debug build.
    let mut renderer = Box::new(Renderer::<Rgb565, 96, 96, 16, 64>::new(Rgb565::BLACK));
    for mode in ShadingMode::NAMED {
        let (expected, expected_stats) = by_parts(&scene, mode);
        let mut fb = FrameBuffer::new(SIZE, SIZE, Rgb565::BLACK);
        renderer.set_mode(mode);
        let stats = renderer.draw(&mut fb, &camera, &light, &mut ball).unwrap();
        assert_eq!(stats, expected_stats, "{mode:?}");
        assert!(fb.pixels == expected.pixels, "{mode:?}: pixels differ");
        assert!(
            fb.pixels.iter().any(|&c| c != Rgb565::BLACK),
            "{mode:?}: nothing drawn"
        );
    }
}

#[test]
fn sizes_it_was_not_made_for_are_refused() {
    let scene = built_in("icosphere-1").unwrap();
    let mut ball = object::<42, 80, 120>(&scene).unwrap();
    let light = Light::directional(scene.light);
    let mut renderer = Box::new(Renderer::<Rgb565, 96, 96, 4, 8>::new(Rgb565::BLACK));
    let camera = scene.camera(SIZE, SIZE);

    let mut small = FrameBuffer::new(SIZE, SIZE - 1, Rgb565::BLACK);
    let refused = renderer.draw(&mut small, &camera, &light, &mut ball);
    assert_eq!(
        refused,
        Err(Error::TargetSize {
            expected: (96, 96),
            found: (96, 95)
        })
    );
    assert_eq!(small.contiguous_fills, 0, "nothing written");

    let wide = scene.camera(SIZE + 1, SIZE);
    let mut fb = FrameBuffer::new(SIZE, SIZE, Rgb565::BLACK);
    let refused = renderer.draw(&mut fb, &wide, &light, &mut ball);
    assert_eq!(
        refused,
        Err(Error::TargetSize {
            expected: (96, 96),
            found: (97, 96)
        })
    );

    let dark = Light::directional([0.0; 3]);
    assert!(matches!(
        renderer.draw(&mut fb, &camera, &dark, &mut ball),
        Err(Error::Scene(_))
    ));

    assert_eq!(
        object::<41, 80, 120>(&scene).err(),
        Some(Error::StorageTooSmall)
    );
    assert_eq!(
        object::<42, 79, 120>(&scene).err(),
        Some(Error::StorageTooSmall)
    );
    assert_eq!(
        object::<42, 80, 119>(&scene).err(),
        Some(Error::StorageTooSmall)
    );
}

#[test]
fn the_memory_tables_hold() {
    // The renderer: 6 bytes per strip pixel (Rgb565 and the depth key),
    // 4 per column, 2 per row, one active slot per active triangle.
    let slot = core::mem::size_of::<ActiveSlot>();
    assert_eq!(
        Renderer::<Rgb565, 240, 240, 16, 64>::BYTES,
        240 * 16 * 6 + 240 * 4 + 240 * 2 + 64 * slot + 4 * 4,
        "strips, row, heads, active list, and the background, mode and cull"
    );
    // The object: 40 bytes per vertex, 22 per triangle, 4 per edge (by
    // steps of 8, so the padding does not change).
    let base = Object::<8, 8, 8>::BYTES;
    assert_eq!(Object::<16, 8, 8>::BYTES - base, 8 * 40);
    assert_eq!(Object::<8, 16, 8>::BYTES - base, 8 * 22);
    assert_eq!(Object::<8, 8, 16>::BYTES - base, 8 * 4);
}
