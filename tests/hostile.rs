//! Hostile input: every bad input gets a defined result or a clear error,
//! never a panic, never a write outside the target.

use embedded_graphics::pixelcolor::{Rgb565, RgbColor};
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::Rectangle;
use proptest::prelude::*;
use quadshade::camera::Camera;
use quadshade::display::embedded_graphics::draw_frame;
use quadshade::display::hash::HashTarget;
use quadshade::error::{
    Error, FrameError, LightError, MaterialError, MeshError, RenderError, Storage, StorageTooSmall,
};
use quadshade::frame::{Frame, FrameStorage, VertexNode};
use quadshade::intensity::Intensity;
use quadshade::light::{Material, ReflectionModel};
use quadshade::mesh::{pack_normals, pack_positions, Bounds, Mesh};
use quadshade::mode::ShadingMode;
use quadshade::raster::Cull;
use quadshade::render::{RenderStats, RenderStorage, StripBuffers};
use quadshade::span::SpanMethod;
use quadshade_harness::render::RenderBuffers;

/// Positions and normals packed as a firmware stores them.
struct Packed {
    positions: Vec<[i16; 3]>,
    normals: Vec<[i16; 3]>,
    bounds: Bounds,
}

fn pack(positions: &[[f32; 3]], normals: &[[f32; 3]]) -> Packed {
    let mut p = vec![[0i16; 3]; positions.len()];
    let mut n = vec![[0i16; 3]; normals.len()];
    let bounds = pack_positions(positions, &mut p).unwrap();
    pack_normals(normals, &mut n).unwrap();
    Packed {
        positions: p,
        normals: n,
        bounds,
    }
}

impl Packed {
    fn mesh<'m>(&'m self, tris: &'m [[u16; 3]]) -> Result<Mesh<'m>, MeshError> {
        Mesh::new(&self.positions, &self.normals, tris, self.bounds)
    }
}

/// `mesh` lit from `light`, its nodes in `vertices`, on a `w x h` target.
fn prepare<'m, 's>(
    mesh: Mesh<'m>,
    light: [f32; 3],
    vertices: &'s mut [VertexNode],
    (w, h): (u32, u32),
) -> Result<Frame<'m, 's>, FrameError> {
    let storage = FrameStorage {
        vertices,
        edges: None,
    };
    Frame::prepare(
        mesh,
        &camera(w, h),
        light,
        ReflectionModel::Blinn,
        material(),
        storage,
    )
}

fn material() -> Material {
    Material::new(0.1, 0.6, 0.3, 20.0, [255, 255, 255]).unwrap()
}

fn camera(w: u32, h: u32) -> Camera {
    Camera::builder()
        .fov_y(1.0)
        .depth_range(0.1, 10.0)
        .viewport(w, h)
        .build()
        .unwrap()
}

/// The modes every hostile input goes through.
const MODES: [ShadingMode; 8] = [
    ShadingMode::Flat,
    ShadingMode::Gouraud,
    ShadingMode::Phong,
    ShadingMode::Quadric(SpanMethod::ForwardDifference),
    ShadingMode::Quadric(SpanMethod::Segments { k: 12 }),
    ShadingMode::Quadric(SpanMethod::Bisection { k: 5 }),
    ShadingMode::Quadric(SpanMethod::Wide),
    ShadingMode::ADAPTIVE,
];

/// One mode's render: its statistics and the hash of what the target got.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Drawn {
    stats: RenderStats,
    hash: u32,
    pixels_out: u32,
}

/// Renders a mesh of arbitrary data through the whole path in every mode
/// of [`MODES`], strips of 4 rows; or the scene error.
fn render(
    positions: &[[f32; 3]],
    normals: &[[f32; 3]],
    tris: &[[u16; 3]],
    w: u32,
    h: u32,
) -> Result<[Drawn; MODES.len()], Error> {
    let packed = pack(positions, normals);
    let mesh = packed.mesh(tris)?;
    let mut vertices = vec![VertexNode::default(); positions.len()];
    let mut frame = prepare(mesh, [0.3, 0.5, 1.0], &mut vertices, (w, h))?;
    let rows = 4;
    let (mut colour, mut depth) = (
        vec![Rgb565::BLACK; (w * rows) as usize],
        vec![0u32; (w * rows) as usize],
    );
    let mut row = vec![Intensity::ZERO; w as usize];
    // A short active list: overflow and re-setup are part of the path.
    let mut render = RenderBuffers::new(tris.len(), h, 3);
    Ok(MODES.map(|mode| {
        let mut target = HashTarget::new(w, h);
        let buffers = StripBuffers {
            colour: &mut colour,
            depth: &mut depth,
            rows: &mut row,
        };
        let storage = render.storage();
        let stats = draw_frame(
            &mut target,
            &mut frame,
            mode,
            Cull::None,
            buffers,
            storage,
            Rgb565::BLACK,
        )
        .unwrap();
        Drawn {
            stats,
            hash: target.hash,
            pixels_out: target.pixels,
        }
    }))
}

/// The hash of a `w x h` target that received only the background.
fn background_hash(w: u32, h: u32) -> u32 {
    let mut t = HashTarget::new(w, h);
    let area = Rectangle::new(Point::zero(), Size::new(w, h));
    t.fill_contiguous(&area, std::iter::repeat_n(Rgb565::BLACK, (w * h) as usize))
        .unwrap();
    t.hash
}

const TRI: [[f32; 3]; 3] = [[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 1.0, 0.0]];
const UP: [[f32; 3]; 3] = [[0.0, 0.0, 1.0]; 3];

#[test]
fn nan_and_infinite_positions_drop_their_triangles() {
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e9, -1e30] {
        let mut p = TRI;
        p[1][0] = bad;
        for (mode, d) in MODES
            .iter()
            .zip(render(&p, &UP, &[[0, 1, 2]], 32, 32).unwrap())
        {
            assert_eq!(d.stats.pixels, 0, "{bad} {mode}");
            assert_eq!(d.stats.rejected, 1, "{bad} {mode}: one rejection per frame");
            assert_eq!(d.hash, background_hash(32, 32), "{bad} {mode}");
        }
    }
}

#[test]
fn nan_zero_and_long_normals_are_defined() {
    let good = render(&TRI, &UP, &[[0, 1, 2]], 32, 32).unwrap();
    for (mode, d) in MODES.iter().zip(&good) {
        assert!(d.stats.pixels > 0, "{mode}");
        assert_ne!(d.hash, background_hash(32, 32), "{mode}");
    }
    // Non-unit normals are normalised: same picture as unit ones.
    let long = render(&TRI, &[[0.0, 0.0, 7.5]; 3], &[[0, 1, 2]], 32, 32).unwrap();
    assert_eq!(long, good);
    // NaN and zero normals light as ambient only; still drawn, every
    // pixel at the ambient level: the flat picture, in every mode.
    for n in [
        [f32::NAN, 0.0, 1.0],
        [0.0, 0.0, 0.0],
        [f32::INFINITY, 0.0, 0.0],
    ] {
        let drawn = render(&TRI, &[n; 3], &[[0, 1, 2]], 32, 32).unwrap();
        for ((mode, d), g) in MODES.iter().zip(&drawn).zip(&good) {
            assert_eq!(d.stats.pixels, g.stats.pixels, "{n:?} {mode}");
            assert_eq!(
                d.hash, drawn[0].hash,
                "{n:?} {mode}: not the ambient picture"
            );
        }
    }
}

#[test]
fn degenerate_triangles_draw_nothing() {
    let p = [[0.0, 0.0, 0.0], [0.5, 0.5, 0.0], [1.0, 1.0, 0.0]];
    let drawn = render(&p, &UP, &[[0, 1, 2], [0, 0, 1], [2, 2, 2]], 32, 32).unwrap();
    for (mode, d) in MODES.iter().zip(drawn) {
        assert_eq!(d.stats.pixels, 0, "{mode}");
        assert_eq!(d.hash, background_hash(32, 32), "{mode}");
    }
}

#[test]
fn bad_meshes_and_lights_are_errors() {
    assert_eq!(
        render(&TRI, &UP, &[[0, 1, 3]], 32, 32),
        Err(Error::Mesh(MeshError::IndexOutOfRange {
            triangle: 0,
            index: 3,
            vertices: 3
        }))
    );
    assert_eq!(
        render(&TRI, &UP[..2], &[[0, 1, 2]], 32, 32),
        Err(Error::Mesh(MeshError::NormalCount {
            positions: 3,
            normals: 2
        }))
    );
    let packed = pack(&TRI, &UP);
    let mesh = packed.mesh(&[[0, 1, 2]]).unwrap();
    let mut v = [VertexNode::default(); 3];
    for light in [[0.0; 3], [f32::NAN, 0.0, 1.0]] {
        let r = prepare(mesh, light, &mut v, (8, 8));
        assert_eq!(
            r.err(),
            Some(FrameError::Light(LightError::Direction { light: 0 }))
        );
    }
    let r = prepare(mesh, [0.0, 0.0, 1.0], &mut v[..2], (8, 8));
    assert_eq!(
        r.err(),
        Some(FrameError::Storage(StorageTooSmall {
            storage: Storage::Vertices,
            needs: 3,
            has: 2
        }))
    );
}

#[test]
fn an_empty_mesh_draws_the_background() {
    for (mode, d) in MODES.iter().zip(render(&[], &[], &[], 16, 16).unwrap()) {
        assert_eq!((d.stats.pixels, d.stats.setups), (0, 0), "{mode}");
        // Every pixel of the target was sent, and every one is background.
        assert_eq!(d.pixels_out, 16 * 16, "{mode}");
        assert_eq!(d.hash, background_hash(16, 16), "{mode}");
    }
}

#[test]
fn shininess_limits() {
    assert!(Material::new(0.1, 0.6, 0.3, 0.0, [0; 3]).is_ok());
    assert!(Material::new(0.1, 0.6, 0.3, 10000.0, [0; 3]).is_ok());
    assert_eq!(
        Material::new(0.1, 0.6, 0.3, 10000.5, [0; 3]),
        Err(MaterialError::Shininess)
    );
    assert_eq!(
        Material::new(0.1, 0.6, -0.1, 1.0, [0; 3]),
        Err(MaterialError::Coefficient)
    );
}

#[test]
fn buffers_too_small_are_an_error() {
    let packed = pack(&TRI, &UP);
    let mesh = packed.mesh(&[[0, 1, 2]]).unwrap();
    let mut v = [VertexNode::default(); 3];
    let mut frame = prepare(mesh, [0.0, 0.0, 1.0], &mut v, (32, 32)).unwrap();
    let mut render = RenderBuffers::new(1, 32, 4);
    let (mut c, mut d, mut r) = ([Rgb565::BLACK; 16], [0u32; 16], [Intensity::ZERO; 16]);
    let buffers = StripBuffers {
        colour: &mut c,
        depth: &mut d,
        rows: &mut r,
    };
    let mut target = HashTarget::new(32, 32);
    assert_eq!(
        draw_frame(
            &mut target,
            &mut frame,
            ShadingMode::Flat,
            Cull::None,
            buffers,
            render.storage(),
            Rgb565::BLACK
        )
        .err(),
        Some(RenderError::Storage(StorageTooSmall {
            storage: Storage::Strip,
            needs: 32,
            has: 16
        }))
    );
    // Bins, row heads or plans shorter than the mesh and the target.
    let (mut bins, mut short_heads, mut heads) = ([0u16; 1], [0u16; 31], [0u16; 32]);
    let (mut no_bins, mut short_plans) = ([0u16; 0], [0u16; 0]);
    let (mut more_bins, mut more_heads) = ([0u16; 1], [0u16; 32]);
    let short = |storage, needs, has| StorageTooSmall {
        storage,
        needs,
        has,
    };
    for (bins, heads, plans, lacking) in [
        (
            &mut bins[..],
            &mut short_heads[..],
            None,
            short(Storage::Rows, 32, 31),
        ),
        (
            &mut no_bins[..],
            &mut heads[..],
            None,
            short(Storage::Triangles, 1, 0),
        ),
        (
            &mut more_bins[..],
            &mut more_heads[..],
            Some(&mut short_plans[..]),
            short(Storage::Triangles, 1, 0),
        ),
    ] {
        let (mut c, mut d, mut r) = ([Rgb565::BLACK; 64], [0u32; 64], [Intensity::ZERO; 32]);
        let buffers = StripBuffers {
            colour: &mut c,
            depth: &mut d,
            rows: &mut r,
        };
        let storage = RenderStorage {
            bins,
            heads,
            active: &mut [],
            plans,
        };
        assert_eq!(
            draw_frame(
                &mut target,
                &mut frame,
                ShadingMode::ADAPTIVE,
                Cull::None,
                buffers,
                storage,
                Rgb565::BLACK
            )
            .err(),
            Some(RenderError::Storage(lacking))
        );
    }
    assert_eq!(
        target.pixels, 0,
        "nothing is drawn before the storage is checked"
    );
}

fn any_f32() -> impl Strategy<Value = f32> {
    prop_oneof![
        4 => -3.0f32..3.0,
        1 => Just(f32::NAN),
        1 => Just(f32::INFINITY),
        1 => prop::num::f32::ANY,
        1 => -1e6f32..1e6,
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]

    /// Any mesh data at all through projection, lighting, every mode and
    /// the strips: no panic (slices are bounds-checked, so a write outside
    /// a strip or the target would panic here), and no more pixels shaded
    /// per strip than the strip holds times the triangles.
    #[test]
    fn fuzz_the_whole_path(
        p in prop::collection::vec(prop::array::uniform3(any_f32()), 3..12),
        n in prop::collection::vec(prop::array::uniform3(any_f32()), 12),
        t in prop::collection::vec(prop::array::uniform3(0u16..12), 1..10),
        w in 1u32..40,
        h in 1u32..40,
    ) {
        let tris: Vec<[u16; 3]> = t.into_iter().map(|x| x.map(|i| i % p.len() as u16)).collect();
        for (mode, d) in MODES.iter().zip(render(&p, &n[..p.len()], &tris, w, h).unwrap()) {
            prop_assert!(d.stats.pixels <= u64::from(w * h) * tris.len() as u64, "{}", mode);
            prop_assert_eq!(d.pixels_out, w * h, "{}", mode);
        }
    }

    /// The file parsers take any text of their words: an OBJ mesh whose
    /// indices are in range, a tri file that renders in every mode, or
    /// an error on one line; never a panic.
    #[test]
    fn any_text_parses_to_a_valid_mesh_or_one_line_error(lines in prop::collection::vec(
        prop::collection::vec(prop_oneof![
            Just("v".to_string()), Just("vn".to_string()), Just("f".to_string()), Just("tri".to_string()),
            Just("light".to_string()), Just("model".to_string()), Just("material".to_string()), Just("blinn".to_string()),
            Just("nan".to_string()), Just("1//2".to_string()), Just("-1".to_string()), Just("0".to_string()),
            "[0-9]{1,3}(\\.[0-9])?".prop_map(|s| s), "\\PC{0,6}".prop_map(|s| s),
        ], 0..18).prop_map(|w| w.join(" ")), 0..12)) {
        // What the fuzz targets check: an OBJ result whose indices are in
        // range, a tri file that renders in every mode, or a one-line
        // error.
        let text = lines.join("\n");
        let obj = quadshade_harness::hostile_input::obj_bytes(text.as_bytes());
        prop_assert!(obj.is_ok(), "{:?}", obj);
        let tri = quadshade_harness::hostile_input::tri_bytes(text.as_bytes());
        prop_assert!(tri.is_ok(), "{:?}", tri);
    }
}
