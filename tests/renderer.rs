//! The owned-storage renderer draws what the caller-storage parts draw,
//! bit for bit, and refuses targets, viewports and meshes it was not
//! sized for.

use embedded_graphics::pixelcolor::Rgb565;
use embedded_graphics::prelude::*;
use quadshade::error::{LightError, Storage, StorageTooSmall};
use quadshade::light::Lit;
use quadshade::prelude::*;
use quadshade::render::ActiveSlot;
use quadshade_harness::framebuffer::FrameBuffer;
use quadshade_harness::render::{draw_onto, prepare, HostStorage};
use quadshade_harness::scenes::{built_in, Scene};

const SIZE: u32 = 96;

fn by_parts(scene: &Scene, mode: ShadingMode) -> (FrameBuffer<Rgb565>, RenderStats) {
    let camera = scene.camera(SIZE, SIZE).unwrap();
    let mut storage = HostStorage::for_scene(scene);
    let mut frame = prepare(scene, &camera, &mut storage).unwrap();
    let mut fb = FrameBuffer::new(SIZE, SIZE, Rgb565::BLACK);
    let stats = draw_onto(&mut fb, &mut frame, mode, 16, Rgb565::BLACK).unwrap();
    (fb, stats)
}

fn object<const V: usize, const T: usize, const E: usize, const L: usize>(
    scene: &Scene,
) -> Result<Object<V, T, E, L>, Error> {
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
    let mut ball = object::<162, 320, 480, 1>(&scene).unwrap();
    assert_eq!(
        (ball.vertices(), ball.triangles(), ball.edges()),
        (162, 320, 480)
    );
    let camera = scene.camera(SIZE, SIZE).unwrap();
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
    let mut ball = object::<42, 80, 120, 1>(&scene).unwrap();
    let light = Light::directional(scene.light);
    let mut renderer = Box::new(Renderer::<Rgb565, 96, 96, 4, 8>::new(Rgb565::BLACK));
    let camera = scene.camera(SIZE, SIZE).unwrap();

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

    let wide = scene.camera(SIZE + 1, SIZE).unwrap();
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
    assert_eq!(
        renderer.draw(&mut fb, &camera, &dark, &mut ball),
        Err(Error::Light(LightError::Direction { light: 0 }))
    );

    let short = |storage, needs, has| {
        Some(Error::Storage(StorageTooSmall {
            storage,
            needs,
            has,
        }))
    };
    assert_eq!(
        object::<41, 80, 120, 1>(&scene).err(),
        short(Storage::Vertices, 42, 41)
    );
    assert_eq!(
        object::<42, 79, 120, 1>(&scene).err(),
        short(Storage::Triangles, 80, 79)
    );
    assert_eq!(
        object::<42, 80, 119, 1>(&scene).err(),
        short(Storage::Edges, 120, 119)
    );
}

#[test]
fn the_memory_tables_hold() {
    // The renderer: 6 bytes per strip pixel (Rgb565 and the depth key),
    // 8 per column (two rows of intensities), 2 per row, an active slot
    // of two layers per active triangle.
    let slot = core::mem::size_of::<ActiveSlot<2>>();
    assert_eq!(
        Renderer::<Rgb565, 240, 240, 16, 64, 1>::BYTES,
        240 * 16 * 6 + 240 * 8 + 240 * 2 + 64 * slot + 4 * 4,
        "strips, rows, heads, active list, and the background, mode and cull"
    );
    // The object: 40 bytes per vertex, 22 per triangle, 4 per edge (by
    // steps of 8, so the padding does not change).
    let base = Object::<8, 8, 8>::BYTES;
    assert_eq!(Object::<16, 8, 8>::BYTES - base, 8 * 40);
    assert_eq!(Object::<8, 16, 8>::BYTES - base, 8 * 22);
    assert_eq!(Object::<8, 8, 16>::BYTES - base, 8 * 4);
    // A second layer: nodes, midpoints, bins and plans again.
    assert_eq!(Object::<8, 8, 8, 2>::BYTES - base, 8 * (28 + 4 + 4));
}

/// Where the ray through pixel `(x, y)` of the test camera (at `(0, 0,
/// 4)`, looking down -z, 45 degrees) meets the sphere of radius 1 at
/// `centre`: the distance along the ray.
fn hit(x: u32, y: u32, centre: [f64; 3]) -> Option<f64> {
    let t = (22.5f64).to_radians().tan();
    let ndc = |p: u32| 2.0 * (f64::from(p) + 0.5) / f64::from(SIZE) - 1.0;
    let d = [ndc(x) * t, -ndc(y) * t, -1.0];
    let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    let d = d.map(|c| c / len);
    let o = [-centre[0], -centre[1], 4.0 - centre[2]];
    let b: f64 = (0..3).map(|k| o[k] * d[k]).sum();
    let c: f64 = (0..3).map(|k| o[k] * o[k]).sum::<f64>() - 1.0;
    let disc = b * b - c;
    (disc > 0.0).then(|| -b - disc.sqrt())
}

#[test]
fn objects_of_one_scene_share_one_depth_test() {
    use quadshade::object::SceneObject;
    use quadshade::placement::Placement;
    let scene = built_in("icosphere-3").unwrap();
    let paint = |colour| {
        let mut s = scene.clone();
        s.colour = colour;
        object::<642, 1280, 1920, 1>(&s).unwrap()
    };
    let (red_at, blue_at) = ([0.5f32, 0.0, 0.6], [-0.5f32, 0.2, -0.6]);
    let f64s = |v: [f32; 3]| v.map(f64::from);
    let mut red = paint([255, 0, 0]);
    red.placement = Placement::IDENTITY.translated(red_at);
    let mut blue = paint([0, 0, 255]);
    blue.placement = Placement::IDENTITY.translated(blue_at);
    let camera = Camera::builder()
        .eye([0.0, 0.0, 4.0])
        .fov_y_deg(45.0)
        .viewport(SIZE, SIZE)
        .build()
        .unwrap();
    let light = Light::directional([0.3, 0.5, 1.0]);
    let mut renderer = Box::new(Renderer::<Rgb565, 96, 96, 16, 64, 2>::new(Rgb565::BLACK));
    for order in [0, 1] {
        let mut fb = FrameBuffer::new(SIZE, SIZE, Rgb565::BLACK);
        let objects: &mut [&mut dyn SceneObject] = if order == 0 {
            &mut [&mut red, &mut blue]
        } else {
            &mut [&mut blue, &mut red]
        };
        let stats = renderer
            .draw_scene(&mut fb, &camera, &light, objects)
            .unwrap();
        assert!(stats.setups > 0);
        let (mut checked, mut both) = (0, 0);
        for y in 0..SIZE {
            for x in 0..SIZE {
                let c = fb.pixels[(y * SIZE + x) as usize];
                let (r, b) = (hit(x, y, f64s(red_at)), hit(x, y, f64s(blue_at)));
                let expected = match (r, b) {
                    // Near a silhouette the facets and the sphere differ.
                    (Some(r), Some(b)) if (r - b).abs() > 0.1 => {
                        both += 1;
                        Some(r < b)
                    }
                    (Some(_), None) => Some(true),
                    (None, Some(_)) => Some(false),
                    _ => None,
                };
                let inside = |at: [f32; 3]| {
                    let at = f64s(at);
                    hit(x, y, at).is_some()
                        && [[-1, 0], [1, 0], [0, -1], [0, 1]].iter().all(|[dx, dy]| {
                            hit((x as i32 + dx) as u32, (y as i32 + dy) as u32, at).is_some()
                        })
                };
                let clear_of_edges =
                    (r.is_none() || inside(red_at)) && (b.is_none() || inside(blue_at));
                if let (Some(red_wins), true) = (expected, clear_of_edges) {
                    checked += 1;
                    if red_wins {
                        assert!(
                            c.r() > 0 && c.b() == 0,
                            "order {order}: ({x}, {y}) should be red, is {c:?}"
                        );
                    } else {
                        assert!(
                            c.b() > 0 && c.r() == 0,
                            "order {order}: ({x}, {y}) should be blue, is {c:?}"
                        );
                    }
                }
            }
        }
        assert!(
            checked > 2000 && both > 300,
            "{checked} pixels checked, {both} in front of another"
        );
    }
}

#[test]
fn two_layers_of_storage_draw_white_highlights_in_one_pass() {
    use quadshade::display::hash::HashTarget;
    use quadshade_harness::render::{layered_hash, Layering};
    let scene = built_in("icosphere-2").unwrap();
    let mut ball = object::<162, 320, 480, 2>(&scene).unwrap();
    let camera = scene.camera(SIZE, SIZE).unwrap();
    let light = Light::directional(scene.light).with_model(scene.model);
    let mut renderer = Box::new(Renderer::<Rgb565, 96, 96, 16, 64, 2>::new(Rgb565::BLACK));
    // Every mode draws both layers in one pass, as the harness's one-pass
    // path does; in a fixed surface that is the picture of two frames
    // drawn one after the other (adaptive shading decides once for both
    // layers, so its bits are its own).
    for mode in ShadingMode::NAMED {
        renderer.set_mode(mode);
        let mut target = HashTarget::new(SIZE, SIZE);
        let both = renderer
            .draw(&mut target, &camera, &light, &mut ball)
            .unwrap();
        assert_eq!(
            target.hash,
            layered_hash(&scene, &camera, mode, 16, Layering::OnePass),
            "{mode:?}"
        );
        if mode != ShadingMode::ADAPTIVE {
            assert_eq!(
                target.hash,
                layered_hash(&scene, &camera, mode, 16, Layering::TwoFrames),
                "{mode:?}: one pass against two frames"
            );
        }
        // One layer of storage: the highlights tinted, another picture.
        let mut tinted = object::<162, 320, 480, 1>(&scene).unwrap();
        let mut one = HashTarget::new(SIZE, SIZE);
        let single = renderer
            .draw(&mut one, &camera, &light, &mut tinted)
            .unwrap();
        assert_ne!(one.hash, target.hash, "{mode:?}");
        // One pass sets every triangle up once, as one layer does.
        if mode != ShadingMode::ADAPTIVE {
            assert_eq!(both.setups, single.setups, "{mode:?}");
        }
        assert!(both.dark > 0, "{mode:?}: {both:?}");
    }
    // Two layers need two frames of renderer storage.
    let mut small = Box::new(Renderer::<Rgb565, 96, 96, 16, 64, 1>::new(Rgb565::BLACK));
    let mut target = HashTarget::new(SIZE, SIZE);
    assert_eq!(
        small.draw(&mut target, &camera, &light, &mut ball),
        Err(Error::Storage(StorageTooSmall {
            storage: Storage::Frames,
            needs: 2,
            has: 1
        }))
    );
}

/// The built-in scene of two objects drawn by `Renderer::draw_scene`
/// (what the firmware runs) hashes as the scene-file path draws it.
#[test]
fn the_renderer_draws_the_scene_file_path_bits() {
    use quadshade::display::hash::HashTarget;
    use quadshade::object::SceneObject;
    use quadshade_harness::scene_file;
    // The objects are large: a thread with room for them on its stack.
    let run = || {
        let file = scene_file::load("builtin:two-objects").unwrap();
        let object = |k: usize| {
            let o = &file.objects[k];
            let mut obj = Box::new(
                Object::<2600, 5000, 7500, 2>::new(
                    &o.mesh.positions,
                    &o.mesh.normals,
                    &o.mesh.triangles,
                    o.material,
                )
                .unwrap(),
            );
            obj.placement = o.placement;
            obj
        };
        let (mut bunny, mut torus) = (object(0), object(1));
        let camera = file.camera(120, 120).unwrap();
        let light = file.grey_lights().expect("grey lights");
        assert_eq!(light.lights().len(), 2, "the built-in scene has two lights");
        let mut renderer = Box::new(Renderer::<Rgb565, 120, 120, 8, 32, 4>::new(Rgb565::BLACK));
        for mode in [
            ShadingMode::Gouraud,
            ShadingMode::ADAPTIVE,
            ShadingMode::Phong,
        ] {
            renderer.set_mode(mode);
            let mut target = HashTarget::new(120, 120);
            let objects: &mut [&mut dyn SceneObject] = &mut [&mut *bunny, &mut *torus];
            let stats = renderer
                .draw_scene(&mut target, &camera, &light, objects)
                .unwrap();
            assert!(stats.pixels > 2000 && stats.dark > 0, "{mode:?} {stats:?}");
            assert_eq!(
                target.hash,
                scene_file::hash(&file, &camera, mode, 16).unwrap(),
                "{mode:?}"
            );
        }
    };
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(run)
        .unwrap()
        .join()
        .unwrap();
}

#[test]
fn a_scene_of_no_objects_clears_the_target_to_the_background() {
    use quadshade::object::SceneObject;
    let camera = Camera::builder()
        .eye([0.0, 0.0, 4.0])
        .viewport(SIZE, SIZE)
        .build()
        .unwrap();
    let light = Light::directional([0.3, 0.5, 1.0]);
    let mut renderer = Box::new(Renderer::<Rgb565, 96, 96, 16, 64, 2>::new(Rgb565::BLUE));
    let mut fb = FrameBuffer::new(SIZE, SIZE, Rgb565::RED);
    let objects: &mut [&mut dyn SceneObject] = &mut [];
    let stats = renderer
        .draw_scene(&mut fb, &camera, &light, objects)
        .unwrap();
    assert_eq!(stats, RenderStats::default());
    assert!(fb.pixels.iter().all(|&c| c == Rgb565::BLUE));
}
