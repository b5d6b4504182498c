//! An additive layer (a highlight, a further light) draws no triangle
//! whose light is 0 at every pixel, and the picture stays the same bits.

use embedded_graphics::pixelcolor::{Rgb888, RgbColor};
use quadshade::display::highlight::LayerMap;
use quadshade::intensity::Intensity;
use quadshade::mode::ShadingMode;
use quadshade::render::ColourMap;
use quadshade_harness::modes;
use quadshade_harness::scene_file::{self, FramePlan};

mod two_lights;

/// A layer map that draws every triangle: the render before the skip.
struct DrawsAll(LayerMap<Rgb888>);

impl ColourMap for DrawsAll {
    type Colour = Rgb888;
    fn colour(&self, i: Intensity, t: u32, x: u32, y: u32) -> Rgb888 {
        self.0.colour(i, t, x, y)
    }
    fn background(&self) -> Rgb888 {
        self.0.background()
    }
    fn draws_over(&self) -> bool {
        self.0.draws_over()
    }
    fn over(&self, below: Rgb888, i: Intensity, t: u32, x: u32, y: u32) -> Rgb888 {
        self.0.over(below, i, t, x, y)
    }
}

fn same_bits_fewer_triangles(path: &str, size: (u32, u32)) {
    let file = scene_file::load(path).unwrap();
    let camera = file.camera(size.0, size.1).unwrap();
    let bg = Rgb888::new(10, 20, 30);
    let names = [
        "flat",
        "gouraud",
        "forward-diff",
        "segments-3",
        "bisection-3",
        "wide",
        "adaptive",
        "adaptive-0.25",
        "phong",
    ];
    for name in names {
        let mode: ShadingMode = modes::parse(name).unwrap();
        let skip = |f: &FramePlan| f.colouring.map(bg);
        let all = |f: &FramePlan| DrawsAll(f.colouring.map(bg));
        let (fast, fast_stats) =
            scene_file::render_mapped(&file, &camera, mode, skip, bg, 8).unwrap();
        let (slow, slow_stats) =
            scene_file::render_mapped(&file, &camera, mode, all, bg, 8).unwrap();
        assert_eq!(slow_stats.dark, 0, "{name}");
        assert!(fast_stats.dark > 0, "{path} {name}: nothing skipped");
        // The specular layer is drawn in the same pass: the same
        // setups, fewer pixels shaded.
        assert!(fast_stats.pixels < slow_stats.pixels, "{name}");
        let differ = fast.iter().zip(&slow).filter(|(a, b)| a != b).count();
        assert_eq!(differ, 0, "{path} {name}: {differ} pixels differ");
        // The highlights are there: the skip did not blank the layers.
        if name == "phong" {
            let whitish = fast
                .iter()
                .filter(|c| c.r().min(c.g()).min(c.b()) > 80)
                .count();
            assert!(whitish > 0, "{path} {name}: no highlight");
        }
    }
}

#[test]
fn white_highlights_skip_their_dark_triangles() {
    same_bits_fewer_triangles("assets/scenes/two-objects.json", (160, 120));
}

#[test]
fn coloured_lights_skip_their_dark_triangles() {
    // The second light faces away from much of both objects.
    let (_, path) = two_lights::write(
        "dark",
        r#"{"directional": [-0.5, 0.8, 1.0], "colour": [1, 1, 1]},
           {"directional": [0.9, -0.2, -0.4], "colour": [0.3, 0.4, 0.9]}"#,
    );
    same_bits_fewer_triangles(&path, (160, 120));
}

mod faint_nodes {
    use proptest::prelude::*;
    use quadshade::frame::TriangleNodes;
    use quadshade::intensity::Intensity;
    use quadshade::light::{Lighting, Material, ReflectionModel};
    use quadshade::mode::{ShadingMode, Surface, SurfaceRule};
    use quadshade::point::SubpixelPoint;
    use quadshade::raster::Cull;
    use quadshade::render::DARK_EXTENT_PX;
    use quadshade::shade::{ShadedTriangle, Window};
    use quadshade::vector::{Vec3q, VEC_ONE};

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]
        /// Nodes of at most 1/8 LSB on a triangle under the dark extent
        /// shade every pixel below 1/2 LSB, in Gouraud and every quadric
        /// method: such a triangle of an additive layer changes nothing.
        #[test]
        fn faint_nodes_shade_below_half_an_lsb(
            corners in proptest::array::uniform3((0i32..DARK_EXTENT_PX * 256 - 1, 0i32..DARK_EXTENT_PX * 256 - 1)),
            values in proptest::array::uniform6(0i32..=(1 << 13)),
        ) {
            let position = corners.map(|(x, y)| SubpixelPoint::new(x + 256, y + 256));
            let vertex = [0, 1, 2].map(|k| Intensity::from_bits(values[k]));
            let midpoint = [3, 4, 5].map(|k| Intensity::from_bits(values[k]));
            let nodes = TriangleNodes {
                position,
                depth: [1 << 20; 3],
                normal: [Vec3q([0, 0, VEC_ONE]); 3],
                vertex,
            };
            let material = Material::new(0.0, 0.0, 0.5, 40.0, [255; 3]).unwrap();
            let lighting = Lighting::new(Vec3q([0, 0, VEC_ONE]), ReflectionModel::Blinn, material).unwrap();
            let window = Window { size: (DARK_EXTENT_PX as u32 + 2, DARK_EXTENT_PX as u32 + 2), cull: Cull::None, rows: (0, i32::MAX) };
            let mut row = [Intensity::ZERO; DARK_EXTENT_PX as usize + 2];
            for mode in ShadingMode::NAMED {
                let surface = match mode.rule() {
                    SurfaceRule::Fixed(s @ (Surface::Gouraud | Surface::Quadric(_))) => s,
                    _ => continue,
                };
                let Ok(mut shaded) = ShadedTriangle::new(&nodes, || midpoint, &lighting, surface, window) else {
                    continue;
                };
                while !shaded.is_done() {
                    if let Some(r) = shaded.shade_row(&lighting, &mut row) {
                        for i in &row[..r.len] {
                            prop_assert_eq!(i.to_u8(), 0, "{} {:?}", mode, i);
                        }
                    }
                    shaded.advance();
                }
            }
        }
    }
}

mod faint_highlights {
    use proptest::prelude::*;
    use quadshade::intensity::Intensity;
    use quadshade::light::{Lighting, Material, ReflectionModel};
    use quadshade::vector::Vec3q;

    fn unit(v: [f32; 3]) -> Option<Vec3q> {
        Vec3q::from_f32(v).and_then(Vec3q::normalised)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]
        /// When the highlight is proven faint over three normals, every
        /// normalised convex combination of them lights at most the limit.
        #[test]
        fn a_faint_highlight_is_faint_between_its_normals(
            centre in proptest::array::uniform3(-1.0f32..1.0),
            offsets in proptest::array::uniform3(proptest::array::uniform3(-0.4f32..0.4)),
            light in proptest::array::uniform3(-1.0f32..1.0),
            shininess in 1.0f32..200.0,
            ks in 0.05f32..1.0,
            weights in proptest::collection::vec(proptest::array::uniform3(0.0f32..1.0), 16),
        ) {
            let Some(c) = unit(centre) else { return Ok(()) };
            let normals = offsets.map(|o| [c.0[0] as f32 / (1 << 28) as f32 + o[0], c.0[1] as f32 / (1 << 28) as f32 + o[1], c.0[2] as f32 / (1 << 28) as f32 + o[2]]);
            let Some(n) = normals.iter().map(|&v| unit(v)).collect::<Option<Vec<_>>>() else { return Ok(()) };
            let n = [n[0], n[1], n[2]];
            let Some(l) = unit(light) else { return Ok(()) };
            let material = Material::new(0.0, 0.0, ks, shininess, [255; 3]).unwrap();
            let lighting = Lighting::new(l, ReflectionModel::Blinn, material).unwrap();
            let limit = Intensity::from_bits(1 << 13);
            if !lighting.is_faint_across(&n, limit) {
                return Ok(());
            }
            for w in weights.iter().chain([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].iter()) {
                let s: f32 = w.iter().sum();
                if s <= 0.0 {
                    continue;
                }
                let m = [0, 1, 2].map(|k| (0..3).map(|i| w[i] / s * n[i].0[k] as f32 / (1 << 28) as f32).sum::<f32>());
                let Some(m) = unit(m) else { continue };
                let i = lighting.intensity(m);
                // The lighting's own rounding: 0.003 LSB (light.rs).
                prop_assert!(i.to_bits() <= limit.to_bits() + 200, "{:?} at {:?}", i, w);
            }
        }
    }
}
