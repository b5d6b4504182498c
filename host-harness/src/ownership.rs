//! Which triangle owns each pixel, in every shading mode, for a mesh made
//! of arbitrary bytes.
//!
//! Shading may change a pixel's intensity, never its owner: adaptive
//! shading's pieces use their whole triangle's edges and depth plane,
//! setting a triangle up again (a short active list) changes nothing, and
//! a triangle cut at the near plane is cut the same way in every mode. So
//! the owner map of every mode, at every strip height and active-list
//! size, equals Gouraud's. The `render` fuzz target and the regression
//! tests run [`check`]; the property test builds [`ArbitraryScene`]s of
//! its own.

use quadshade::camera::Camera;
use quadshade::frame::{Frame, FrameStorage, VertexNode};
use quadshade::intensity::Intensity;
use quadshade::light::{Material, ReflectionModel};
use quadshade::mesh::{pack_normals, pack_positions, Mesh};
use quadshade::mode::ShadingMode;
use quadshade::raster::Cull;
use quadshade::render::DEPTH_CLEAR;
use quadshade::render::{ActiveSlot, ColourMap, FrameRenderer, RenderStorage, StripBuffers, Style};
use quadshade::span::SpanMethod;

/// A [`ColourMap`] that stores the triangle that wrote each pixel.
pub struct OwnerMap;

impl ColourMap for OwnerMap {
    type Colour = u32;
    fn colour(&self, _i: Intensity, triangle: u32, _x: u32, _y: u32) -> u32 {
        triangle
    }
    fn background(&self) -> u32 {
        u32::MAX
    }
}

/// The modes whose owner maps the fuzz target compares with Gouraud's:
/// one of each kind of surface and setup, adaptive shading at two budgets
/// (a smaller one splits more).
pub const MODES: [ShadingMode; 8] = [
    ShadingMode::Flat,
    ShadingMode::Gouraud,
    ShadingMode::Phong,
    ShadingMode::ADAPTIVE,
    ShadingMode::Adaptive {
        budget: Intensity::from_bits(1 << 14),
    },
    ShadingMode::Quadric(SpanMethod::ForwardDifference),
    ShadingMode::Quadric(SpanMethod::SegmentsAuto),
    ShadingMode::Quadric(SpanMethod::Wide),
];

/// The shininess values an arbitrary scene picks from.
const SHININESS: [f32; 5] = [0.0, 1.0, 20.0, 200.0, 10_000.0];

/// A small scene: mesh data in f32 as a user would give it, a target size,
/// a strip height, an active-list size and a light.
#[derive(Debug, Clone, PartialEq)]
pub struct ArbitraryScene {
    /// Target width, 1 to 48.
    pub width: u32,
    /// Target height, 1 to 48.
    pub height: u32,
    /// Rows per strip, 1 to 8.
    pub strip_rows: u32,
    /// Active slots of the modes compared, 0 to 5 (Gouraud's reference
    /// has 64).
    pub active: usize,
    /// Vertex positions, 3 to 12.
    pub positions: Vec<[f32; 3]>,
    /// Vertex normals, one per position, any length (zero included).
    pub normals: Vec<[f32; 3]>,
    /// Triangles, indices below `positions.len()`, 1 to 12.
    pub triangles: Vec<[u16; 3]>,
    /// Blinn exponent.
    pub shininess: f32,
    /// Direction towards the light, any length (zero included).
    pub light: [f32; 3],
    /// Where the camera stands on the z axis, looking down it: 3, in
    /// front of the small coordinates, or among them, where its near
    /// plane cuts triangles.
    pub eye_z: f32,
}

/// Reads bytes as little-endian fields, zero past their end.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn u8(&mut self) -> u8 {
        let (b, rest) = self.0.split_first().map_or((0, &[][..]), |(b, r)| (*b, r));
        self.0 = rest;
        b
    }
    fn f32(&mut self) -> f32 {
        f32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    /// Half the coordinates in a visible range, the rest any bits.
    fn small_f32(&mut self) -> f32 {
        match self.u8() % 2 {
            0 => f32::from(self.u8()) / 64.0 - 2.0,
            _ => self.f32(),
        }
    }
}

impl ArbitraryScene {
    /// The scene these bytes describe; every byte string gives one.
    pub fn from_bytes(data: &[u8]) -> Self {
        let mut b = Bytes(data);
        let (width, height) = (1 + u32::from(b.u8() % 48), 1 + u32::from(b.u8() % 48));
        let strip_rows = 1 + u32::from(b.u8() % 8);
        let active = usize::from(b.u8() % 6);
        let nv = 3 + usize::from(b.u8() % 10);
        Self {
            width,
            height,
            strip_rows,
            active,
            positions: (0..nv)
                .map(|_| [b.small_f32(), b.small_f32(), b.small_f32() - 0.5])
                .collect(),
            normals: (0..nv)
                .map(|_| [b.small_f32(), b.small_f32(), b.small_f32()])
                .collect(),
            triangles: (0..1 + usize::from(b.u8() % 12))
                .map(|_| [b.u8(), b.u8(), b.u8()].map(|i| u16::from(i) % nv as u16))
                .collect(),
            shininess: SHININESS[usize::from(b.u8() % 5)],
            light: [b.small_f32(), b.small_f32(), b.small_f32()],
            // Last, so that shorter inputs keep their meaning: 0 is 3.
            eye_z: match b.u8() {
                0 => 3.0,
                k => f32::from(k) / 32.0 - 2.0,
            },
        }
    }
}

/// What a check saw when every mode agreed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Agreed {
    /// The core refused the scene's data (a defined result).
    Refused,
    /// Every mode drew this many pixels, each to Gouraud's triangle.
    Drawn {
        /// Pixels covered.
        pixels: usize,
        /// Pixels shaded beyond one per covered pixel (Gouraud's frame):
        /// where depth tests decided the owner.
        overdrawn: usize,
    },
}

/// Two modes gave a pixel different depth keys: another owner, or the
/// same owner at another depth.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OwnerMismatch {
    /// The mode that differs from Gouraud with 64 active slots.
    pub mode: ShadingMode,
    /// The first pixel that differs.
    pub x: u32,
    /// Its row.
    pub y: u32,
    /// The key Gouraud gave it ([`DEPTH_CLEAR`]: none).
    pub expected: u32,
    /// The key the mode gave it.
    pub found: u32,
    /// How many pixels differ.
    pub pixels: usize,
}

impl core::fmt::Display for OwnerMismatch {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "{:?} gives pixel ({}, {}) {} where Gouraud gives it {} ({} pixels differ)",
            self.mode,
            self.x,
            self.y,
            Key(self.found),
            Key(self.expected),
            self.pixels
        )
    }
}

/// A depth key in words.
struct Key(u32);

impl core::fmt::Display for Key {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        if self.0 == DEPTH_CLEAR {
            write!(f, "to no triangle")
        } else {
            write!(
                f,
                "to triangle {} at depth {}",
                self.0 & 0xffff,
                self.0 >> 16
            )
        }
    }
}

/// The owner map of one mode: the depth key of every pixel, row by row
/// (its depth, 16 bits, above the number of the triangle that owns it;
/// [`DEPTH_CLEAR`] where nothing is drawn); and how many pixels were
/// shaded before the depth test. Keys compare depths as well as owners.
pub fn owners(
    frame: &mut Frame<'_, '_>,
    mode: ShadingMode,
    rows: u32,
    active: usize,
) -> (Vec<u32>, u64) {
    let (w, h) = (frame.width(), frame.height());
    let nt = frame.mesh().triangles().len();
    let mut colour = vec![0u32; (w * rows) as usize];
    let mut depth = vec![0u32; (w * rows) as usize];
    let mut row = vec![Intensity::ZERO; w as usize];
    let (mut bins, mut heads) = (vec![0u16; nt], vec![0u16; h as usize]);
    let mut slots = vec![ActiveSlot::EMPTY; active];
    let mut plans = vec![0u16; nt];
    let style = Style {
        mode,
        cull: Cull::None,
        palette: &OwnerMap,
    };
    let storage = RenderStorage {
        bins: &mut bins,
        heads: &mut heads,
        active: &mut slots,
        plans: Some(&mut plans),
    };
    let mut renderer =
        FrameRenderer::new(frame, style, storage, ()).expect("storage is sized to the mesh");
    let mut out = Vec::with_capacity((w * h) as usize);
    let mut buf = StripBuffers {
        colour: &mut colour,
        depth: &mut depth,
        rows: &mut row,
    };
    while let Some(strip) = renderer.next_strip(&mut buf) {
        // The depth key: the pixel's depth above its owner's number.
        out.extend_from_slice(&buf.depth[..(w * strip.rows) as usize]);
    }
    assert_eq!(out.len(), (w * h) as usize, "every row is drawn once");
    let stats = renderer.stats();
    assert!(
        stats.pixels <= u64::from(w * h) * nt as u64 * 4,
        "no triangle writes a pixel more than four times"
    );
    (out, stats.pixels)
}

/// Renders the scene in every mode of [`MODES`] with its strip height and
/// active list, and compares each owner map with Gouraud's (64 active
/// slots). A scene whose data the core refuses passes: refusing is a
/// defined result.
///
/// # Errors
/// The first mode whose owner map differs, and where.
pub fn check_scene(scene: &ArbitraryScene) -> Result<Agreed, OwnerMismatch> {
    check_modes(scene, &MODES)
}

/// [`check_scene`] in `modes`.
///
/// # Errors
/// The first mode whose owner map differs, and where.
pub fn check_modes(scene: &ArbitraryScene, modes: &[ShadingMode]) -> Result<Agreed, OwnerMismatch> {
    let nv = scene.positions.len();
    let (mut packed, mut packed_normals) = (vec![[0i16; 3]; nv], vec![[0i16; 3]; nv]);
    let Ok(bounds) = pack_positions(&scene.positions, &mut packed) else {
        return Ok(Agreed::Refused);
    };
    if pack_normals(&scene.normals, &mut packed_normals).is_err() {
        return Ok(Agreed::Refused);
    }
    let Ok(mesh) = Mesh::new(&packed, &packed_normals, &scene.triangles, bounds) else {
        return Ok(Agreed::Refused);
    };
    let Ok(material) = Material::new(0.1, 0.6, 0.3, scene.shininess, [255; 3]) else {
        return Ok(Agreed::Refused);
    };
    let Ok(camera) = Camera::builder()
        .eye([0.0, 0.0, scene.eye_z])
        .target([0.0, 0.0, scene.eye_z - 1.0])
        .fov_y(1.0)
        .depth_range(0.1, 10.0)
        .viewport(scene.width, scene.height)
        .build()
    else {
        return Ok(Agreed::Refused);
    };
    let mut vertices = vec![VertexNode::default(); nv];
    let storage = FrameStorage {
        vertices: &mut vertices,
        edges: None,
    };
    let Ok(mut frame) = Frame::prepare(
        mesh,
        &camera,
        scene.light,
        ReflectionModel::Blinn,
        material,
        storage,
    ) else {
        return Ok(Agreed::Refused);
    };
    let (reference, shaded) = owners(&mut frame, ShadingMode::Gouraud, scene.strip_rows, 64);
    for &mode in modes {
        let (found, _) = owners(&mut frame, mode, scene.strip_rows, scene.active);
        let mut differ = reference
            .iter()
            .zip(&found)
            .enumerate()
            .filter(|(_, (a, b))| a != b);
        if let Some((first, (&expected, &found_at))) = differ.next() {
            return Err(OwnerMismatch {
                mode,
                x: first as u32 % scene.width,
                y: first as u32 / scene.width,
                expected,
                found: found_at,
                pixels: 1 + differ.count(),
            });
        }
    }
    let pixels = reference.iter().filter(|&&k| k != DEPTH_CLEAR).count();
    Ok(Agreed::Drawn {
        pixels,
        overdrawn: shaded.saturating_sub(pixels as u64) as usize,
    })
}

/// [`check_scene`] on the scene these bytes describe.
///
/// # Errors
/// As [`check_scene`].
pub fn check(data: &[u8]) -> Result<Agreed, OwnerMismatch> {
    check_scene(&ArbitraryScene::from_bytes(data))
}
