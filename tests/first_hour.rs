//! A new user's first hour, from the prelude alone: two placed objects
//! under one light into a 320 x 240 target, `?` into `Box<dyn Error>`;
//! every refusal a sentence that names its cause; no input that draws
//! nothing and says nothing.

use embedded_graphics::pixelcolor::{Rgb565, Rgb888};
use embedded_graphics::prelude::*;
use quadshade::error::{CameraError, LightError, MeshError};
use quadshade::light::Lighting;
use quadshade::mesh::{edges_at_most, edges_of_closed};
use quadshade::prelude::*;
use std::error::Error as StdError;
use std::f32::consts::TAU;

const W: usize = 320;
const H: usize = 240;

/// A 320 x 240 target that keeps its pixels.
struct Screen<C = Rgb565> {
    pixels: Vec<C>,
}

impl<C: RgbColor> Screen<C> {
    fn new() -> Screen<C> {
        Screen {
            pixels: vec![C::BLACK; W * H],
        }
    }

    fn lit(&self) -> usize {
        self.pixels.iter().filter(|&&p| p != C::BLACK).count()
    }
}

impl<C> OriginDimensions for Screen<C> {
    fn size(&self) -> Size {
        Size::new(W as u32, H as u32)
    }
}

impl<C: PixelColor> DrawTarget for Screen<C> {
    type Color = C;
    type Error = core::convert::Infallible;

    fn draw_iter<I: IntoIterator<Item = Pixel<C>>>(
        &mut self,
        pixels: I,
    ) -> Result<(), Self::Error> {
        for Pixel(p, c) in pixels {
            if (0..W as i32).contains(&p.x) && (0..H as i32).contains(&p.y) {
                self.pixels[p.y as usize * W + p.x as usize] = c;
            }
        }
        Ok(())
    }
}

/// A mesh as a user writes one: positions, normals, triangles.
struct Mesh {
    positions: Vec<[f32; 3]>,
    normals: Vec<[f32; 3]>,
    triangles: Vec<[u16; 3]>,
}

/// A grid of `u x v` quads wrapped by `at` (a point and its normal at
/// angles `(a, b)`), two triangles a quad, counter-clockwise outside.
fn wrapped(u: usize, v: usize, at: impl Fn(f32, f32) -> ([f32; 3], [f32; 3])) -> Mesh {
    let mut m = Mesh {
        positions: Vec::new(),
        normals: Vec::new(),
        triangles: Vec::new(),
    };
    for j in 0..=v {
        for i in 0..=u {
            let (p, n) = at(TAU * i as f32 / u as f32, j as f32 / v as f32);
            m.positions.push(p);
            m.normals.push(n);
        }
    }
    let index = |i: usize, j: usize| (j * (u + 1) + i) as u16;
    for j in 0..v {
        for i in 0..u {
            let (a, b, c, d) = (
                index(i, j),
                index(i + 1, j),
                index(i + 1, j + 1),
                index(i, j + 1),
            );
            m.triangles.push([a, c, b]);
            m.triangles.push([a, d, c]);
        }
    }
    m
}

/// A UV sphere of radius 1: 16 slices, 8 stacks.
fn sphere() -> Mesh {
    wrapped(16, 8, |a, t| {
        let polar = std::f32::consts::PI * t;
        let n = [polar.sin() * a.cos(), polar.cos(), polar.sin() * a.sin()];
        (n, n)
    })
}

/// A torus of radii 1 and 0.35: 24 by 12.
fn torus() -> Mesh {
    wrapped(24, 12, |a, t| {
        let b = TAU * t;
        let n = [b.cos() * a.cos(), b.sin(), b.cos() * a.sin()];
        let r = 1.0 + 0.35 * b.cos();
        ([r * a.cos(), 0.35 * b.sin(), r * a.sin()], n)
    })
}

type Sphere = Object<153, 256, { edges_at_most(256) }>;
type Torus = Object<325, 576, { edges_at_most(576) }>;

fn objects() -> Result<(Sphere, Torus), Box<dyn StdError>> {
    let s = sphere();
    let red = Material::builder()
        .colour([220, 40, 40])
        .shininess(40.0)
        .build()?;
    let mut ball = Sphere::new(&s.positions, &s.normals, &s.triangles, red)?;
    ball.placement = Placement::IDENTITY.scaled(0.6).translated([-0.9, 0.0, 0.0]);
    let t = torus();
    let blue = Material::builder().colour([40, 80, 230]).build()?;
    let mut ring = Torus::new(&t.positions, &t.normals, &t.triangles, blue)?;
    ring.placement = Placement::IDENTITY
        .scaled(0.6)
        .rotated_deg([60.0, 0.0, 0.0])
        .translated([0.9, 0.0, 0.0]);
    Ok((ball, ring))
}

fn camera() -> Result<Camera, CameraError> {
    Camera::builder()
        .eye([0.0, 0.5, 4.0])
        .viewport(W as u32, H as u32)
        .build()
}

/// The first program: two objects, one light, `?` on every call.
fn first_picture() -> Result<(Screen, RenderStats), Box<dyn StdError>> {
    let (mut ball, mut ring) = objects()?;
    let camera = camera()?;
    let light = Light::directional([0.4, 0.7, 1.0]);
    let mut renderer = Renderer::<Rgb565, W, H>::new(Rgb565::BLACK);
    let mut screen = Screen::<Rgb565>::new();
    let stats = renderer.draw_scene(&mut screen, &camera, &light, &mut [&mut ball, &mut ring])?;
    Ok((screen, stats))
}

#[test]
fn the_first_program_draws_both_objects() {
    let (screen, stats) = first_picture().unwrap();
    // Both objects in view: the sphere left of the centre, the torus right.
    let column_lit = |x: usize| (0..H).any(|y| screen.pixels[y * W + x] != Rgb565::BLACK);
    assert!(column_lit(W / 2 - 60), "the sphere");
    assert!(column_lit(W / 2 + 60), "the torus");
    assert!(screen.lit() > 10_000, "{} px", screen.lit());
    assert_eq!((stats.beyond_far, stats.invalid), (0, 0));
}

/// `e`'s sentence, which must name `part`.
fn says(e: &dyn StdError, part: &str) {
    let text = e.to_string();
    assert!(text.contains(part), "'{text}' does not say '{part}'");
}

fn triangle_object(
    positions: &[[f32; 3]],
    normals: &[[f32; 3]],
    triangles: &[[u16; 3]],
) -> Result<Object<4, 2, 6>, Error> {
    let material = Material::builder().build()?;
    Object::<4, 2, 6>::new(positions, normals, triangles, material)
}

const SQUARE: [[f32; 3]; 4] = [
    [-1.0, -1.0, 0.0],
    [1.0, -1.0, 0.0],
    [1.0, 1.0, 0.0],
    [-1.0, 1.0, 0.0],
];
const UP: [[f32; 3]; 4] = [[0.0, 0.0, 1.0]; 4];

/// Draws `object` under `lit` into a fresh 320 x 240 screen.
fn draw(
    object: &mut Object<4, 2, 6>,
    lit: &(impl quadshade::light::Lit + ?Sized),
) -> Result<RenderStats, Error> {
    let camera = camera()?;
    let mut renderer = Renderer::<Rgb565, W, H>::new(Rgb565::BLACK);
    renderer.draw(&mut Screen::<Rgb565>::new(), &camera, lit, object)
}

#[test]
fn each_light_error_names_its_cause() {
    let mut square = triangle_object(&SQUARE, &UP, &[[0, 1, 2], [0, 2, 3]]).unwrap();
    let white = Light::directional([0.0, 0.0, 1.0]);
    let cases: [(Lights<2>, LightError, &str); 4] = [
        (
            Lights::new().with(white.with_colour([1.5; 3])).unwrap(),
            LightError::Level { light: 0 },
            "level is NaN or outside [0, 1]",
        ),
        (Lights::new(), LightError::NoLight, "no light"),
        (
            Lights::new()
                .with(white)
                .unwrap()
                .with(Light::directional([0.0; 3]))
                .unwrap(),
            LightError::Direction { light: 1 },
            "light 1: its direction is zero",
        ),
        (
            Lights::new()
                .with(Light::directional([f32::NAN, 0.0, 1.0]))
                .unwrap(),
            LightError::Direction { light: 0 },
            "not finite",
        ),
    ];
    for (lights, error, sentence) in cases {
        let e = draw(&mut square, &lights).unwrap_err();
        assert_eq!(e, Error::Light(error));
        says(&e, sentence);
    }
    assert!(draw(&mut square, &white).unwrap().pixels > 0);
    // The renderer draws a coloured light and ambient; the one grey
    // lighting of the caller-storage parts refuses each, by name.
    let screen = |d: [f32; 3]| quadshade::vector::Vec3q::from_f32(d);
    let material = Material::builder().build().unwrap();
    let of_lit = |l: &Lights<2>| Lighting::of_lit(l, screen, material).unwrap_err();
    let reddish = Lights::new()
        .with(white.with_colour([1.0, 0.5, 0.5]))
        .unwrap();
    assert_eq!(of_lit(&reddish), LightError::Colour { light: 0 });
    says(&of_lit(&reddish), "light 0: its channels differ");
    let blue_sky = Lights::new().ambient([0.2, 0.1, 0.1]).with(white).unwrap();
    assert_eq!(of_lit(&blue_sky), LightError::AmbientColour);
    says(&of_lit(&blue_sky), "ambient light's channels differ");
    assert!(draw(&mut square, &reddish).unwrap().pixels > 0);
    assert!(draw(&mut square, &blue_sky).unwrap().pixels > 0);
}

#[test]
fn each_camera_error_names_its_cause() {
    let builder = Camera::builder().viewport(W as u32, H as u32);
    let cases = [
        (
            builder.eye([1.0, 2.0, 3.0]).target([1.0, 2.0, 3.0]),
            CameraError::EyeOnTarget,
            "the eye is on the target",
        ),
        (
            builder.eye([f32::NAN, 0.0, 3.0]),
            CameraError::NotFinite,
            "NaN or infinite",
        ),
        (
            builder.eye([0.0, 3.0, 0.0]),
            CameraError::UpAlongView,
            "up is zero or along the view direction",
        ),
        (builder.up([0.0; 3]), CameraError::UpAlongView, "up is zero"),
    ];
    for (b, error, sentence) in cases {
        let e = b.build().unwrap_err();
        assert_eq!(e, error);
        says(&e, sentence);
        // Through the crate's error and through `Box<dyn Error>` alike.
        let boxed: Box<dyn StdError> = Box::new(Error::<()>::from(e));
        says(boxed.as_ref(), sentence);
    }
}

#[test]
fn each_mesh_error_names_its_vertex_or_triangle() {
    let quad = [[0u16, 1, 2], [0, 2, 3]];
    let mut nan = SQUARE;
    nan[2][1] = f32::NAN;
    let e = triangle_object(&nan, &UP, &quad).unwrap_err();
    assert_eq!(e, Error::Mesh(MeshError::Position { vertex: 2 }));
    says(&e, "vertex 2: its position is NaN or infinite");

    let mut flat = UP;
    flat[3] = [0.0; 3];
    let e = triangle_object(&SQUARE, &flat, &quad).unwrap_err();
    assert_eq!(e, Error::Mesh(MeshError::Normal { vertex: 3 }));
    says(&e, "vertex 3: its normal is zero");
    let mut inf = UP;
    inf[0] = [f32::INFINITY, 0.0, 1.0];
    assert_eq!(
        triangle_object(&SQUARE, &inf, &quad).unwrap_err(),
        Error::Mesh(MeshError::Normal { vertex: 0 })
    );

    // One far outlier would pack every other vertex onto a line.
    let mut far = SQUARE;
    far[3] = [1e30, 0.0, 0.0];
    let e = triangle_object(&far, &UP, &quad).unwrap_err();
    assert_eq!(
        e,
        Error::Mesh(MeshError::Collapsed {
            triangle: 0,
            vertex: 3
        })
    );
    says(&e, "vertex 3 lies so far out");
    // Far, but not so far: drawn.
    let mut wide = SQUARE;
    wide[3] = [-1e3, 1.0, 0.0];
    assert!(triangle_object(&wide, &UP, &quad).is_ok());

    let e = triangle_object(&SQUARE, &UP, &[[0, 1, 2], [0, 2, 7]]).unwrap_err();
    says(&e, "triangle 1 names vertex 7");
}

#[test]
fn a_degenerate_triangle_is_dropped_and_counted() {
    let object = triangle_object(&SQUARE, &UP, &[[0, 1, 2], [3, 3, 3], [0, 2, 3]]).unwrap();
    assert_eq!(object.triangles(), 2);
    assert_eq!(object.dropped_triangles(), 1);
    // It takes no edge: E = 5 holds the square's five.
    let material = Material::builder().build().unwrap();
    let tight =
        Object::<4, 2, 5>::new(&SQUARE, &UP, &[[0, 1, 2], [3, 3, 3], [0, 2, 3]], material).unwrap();
    assert_eq!(tight.edges(), 5);
}

#[test]
fn a_placement_that_stands_nowhere_is_refused() {
    let light = Light::directional([0.0, 0.0, 1.0]);
    for placement in [
        Placement::IDENTITY.scaled(0.0),
        Placement::IDENTITY.translated([f32::NAN, 0.0, 0.0]),
        Placement::IDENTITY.rotated_deg([f32::INFINITY, 0.0, 0.0]),
    ] {
        let mut square = triangle_object(&SQUARE, &UP, &[[0, 1, 2], [0, 2, 3]]).unwrap();
        square.placement = placement;
        let e = draw(&mut square, &light).unwrap_err();
        assert_eq!(e, Error::Placement);
        says(
            &e,
            "placement is NaN or infinite, or its scale is not positive",
        );
    }
}

#[test]
fn storage_too_small_says_which_generic_and_how_large() {
    let material = Material::builder().build().unwrap();
    let e = Object::<4, 2, 4>::new(&SQUARE, &UP, &[[0, 1, 2], [0, 2, 3]], material).unwrap_err();
    says(&e, "edge storage (E) holds 4, 5 are needed");
    let e = Object::<3, 2, 6>::new(&SQUARE, &UP, &[[0, 1, 2], [0, 2, 3]], material).unwrap_err();
    says(&e, "vertex storage (V) holds 3, 4 are needed");
    assert_eq!(edges_of_closed(20), 30);
}

/// A floor of 2 x 2 squares from z = 0 to z = -8, seen from above its
/// near end with the far plane at `far`.
fn floor_pixels(far: f32) -> RenderStats {
    let mut positions = Vec::new();
    for j in 0..=4 {
        for i in 0..=1 {
            positions.push([2.0 * i as f32 - 1.0, -1.0, -2.0 * j as f32]);
        }
    }
    let mut triangles = Vec::new();
    for j in 0..4u16 {
        let (a, b, c, d) = (2 * j, 2 * j + 1, 2 * j + 3, 2 * j + 2);
        triangles.push([a, b, c]);
        triangles.push([a, c, d]);
    }
    let normals = vec![[0.0, 1.0, 0.0]; positions.len()];
    let material = Material::builder().build().unwrap();
    let mut floor = Object::<10, 8, 24>::new(&positions, &normals, &triangles, material).unwrap();
    let camera = Camera::builder()
        .eye([0.0, 0.0, 1.0])
        .target([0.0, -0.5, -4.0])
        .viewport(W as u32, H as u32)
        .depth_range(0.1, far)
        .build()
        .unwrap();
    let mut renderer = Renderer::<Rgb565, W, H>::new(Rgb565::BLACK);
    renderer
        .draw(
            &mut Screen::new(),
            &camera,
            &Light::directional([0.0, 1.0, 0.5]),
            &mut floor,
        )
        .unwrap()
}

#[test]
fn the_far_plane_drops_what_lies_beyond_it_and_says_so() {
    let all = floor_pixels(100.0);
    let near = floor_pixels(3.6);
    assert_eq!(all.beyond_far, 0);
    assert!(near.beyond_far >= 2, "{near:?}");
    assert!(
        near.pixels < all.pixels,
        "{} against {}",
        near.pixels,
        all.pixels
    );
    assert!(near.pixels > 0);
}

/// The sphere of [`objects`] drawn alone per-pixel Phong into an Rgb888
/// screen, in `material`'s colour, under `lit`.
fn sphere_picture(
    material: Material,
    lit: &(impl quadshade::light::Lit + ?Sized),
) -> Result<Screen<Rgb888>, Error> {
    let (mut ball, _) = objects().map_err(|_| Error::MixedSizes)?;
    ball.material = material;
    let mut renderer = Box::new(Renderer::<Rgb888, W, H>::new(Rgb888::BLACK));
    renderer.set_mode(ShadingMode::Phong);
    let mut screen = Screen::<Rgb888>::new();
    renderer.draw(&mut screen, &camera()?, lit, &mut ball)?;
    Ok(screen)
}

#[test]
fn a_coloured_light_and_ambient_draw_in_their_colours() {
    let warm = [1.0, 0.75, 0.5];
    let (key, fill) = (
        Light::directional([0.4, 0.7, 1.0]),
        Light::directional([-1.0, 0.2, 0.6]),
    );
    let coloured = Lights::<2>::new()
        .ambient([0.05, 0.1, 0.3])
        .with(key.with_colour(warm))
        .unwrap()
        .with(fill.with_colour(warm.map(|c| c * 0.4)))
        .unwrap();
    let (ka, colour) = (0.6, [230u8, 180, 90]);
    let material = Material::new(ka, 0.7, 0.3, 40.0, colour).unwrap();
    let shown = sphere_picture(material, &coloured).unwrap();
    // The same lights grey at their levels, no ambient, on white: each
    // pixel's channel is the 8-bit intensity the coloured picture maps.
    let grey = Lights::<2>::new()
        .ambient([0.0; 3])
        .with(key)
        .unwrap()
        .with(fill.with_colour([0.4; 3]))
        .unwrap();
    let white = Material::new(ka, 0.7, 0.3, 40.0, [255; 3]).unwrap();
    let intensity = sphere_picture(white, &grey).unwrap();
    let ambient = [0.05, 0.1, 0.3];
    let mut drawn = 0;
    for (s, i) in shown.pixels.iter().zip(&intensity.pixels) {
        if *i == Rgb888::BLACK && *s == Rgb888::BLACK {
            continue;
        }
        drawn += 1;
        let i = f64::from(i.r());
        let expect = |c: usize, got: u8| {
            let base = (f64::from(ka) * ambient[c] * f64::from(colour[c])).round();
            let tint = (f64::from(colour[c]) * f64::from(warm[c])).round();
            let want = (base + ((tint * i + 127.0) / 255.0).floor()).min(255.0);
            assert_eq!(f64::from(got), want, "channel {c} at intensity {i}");
        };
        expect(0, s.r());
        expect(1, s.g());
        expect(2, s.b());
    }
    assert!(drawn > 5_000, "{drawn} px");
    // Lights of two colours are two intensities per pixel: refused, by name.
    let two = Lights::<2>::new()
        .with(key.with_colour(warm))
        .unwrap()
        .with(fill.with_colour([0.2, 0.4, 1.0]))
        .unwrap();
    let e = sphere_picture(material, &two).err().unwrap();
    assert_eq!(e, Error::Light(LightError::Colours { light: 1 }));
    says(
        &e,
        "light 1: its colour is not a multiple of the other lights' colour",
    );
}
