//! The whole render path on arbitrary meshes (any f32, any index, any
//! size, any strip height and active list): no panic (every strip and
//! target write is bounds-checked), and no overdraw or gap from
//! subdivision: the triangle that owns each pixel is the same in every
//! mode and with any active list, so adaptive's pieces cover exactly what
//! their triangle covers and re-setups change nothing.
#![no_main]

use libfuzzer_sys::fuzz_target;
use quadshade::parts::*;
use quadshade::render::ColourMap;

/// Stores the triangle that wrote each pixel.
struct Owner;

impl ColourMap for Owner {
    type Colour = u32;
    fn colour(&self, _i: Intensity, triangle: u32, _x: u32, _y: u32) -> u32 {
        triangle
    }
    fn background(&self) -> u32 {
        u32::MAX
    }
}

/// Reads the input as little-endian fields, zero past its end.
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
    fn small_f32(&mut self) -> f32 {
        // Half the coordinates in a visible range, the rest any bits.
        match self.u8() % 2 {
            0 => f32::from(self.u8()) / 64.0 - 2.0,
            _ => self.f32(),
        }
    }
}

fn owners(frame: &mut Frame<'_, '_>, mode: ShadingMode, rows: u32, active: usize) -> Vec<u32> {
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
        palette: &Owner,
    };
    let storage = RenderStorage {
        bins: &mut bins,
        heads: &mut heads,
        active: &mut slots,
        plans: Some(&mut plans),
    };
    let mut renderer = FrameRenderer::new::<()>(frame, style, storage, ()).expect("storage fits");
    let mut out = Vec::with_capacity((w * h) as usize);
    let mut buf = StripBuffers {
        colour: &mut colour,
        depth: &mut depth,
        row: &mut row,
        over_row: &mut [],
    };
    while let Some(strip) = renderer.next_strip(&mut buf) {
        out.extend_from_slice(&buf.colour[..(w * strip.rows) as usize]);
    }
    assert_eq!(out.len(), (w * h) as usize);
    let stats = renderer.stats();
    assert!(stats.pixels <= u64::from(w * h) * nt as u64 * 4);
    out
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let (w, h, rows) = (
        1 + u32::from(b.u8() % 48),
        1 + u32::from(b.u8() % 48),
        1 + u32::from(b.u8() % 8),
    );
    let active = usize::from(b.u8() % 6);
    let nv = 3 + usize::from(b.u8() % 10);
    let positions: Vec<[f32; 3]> = (0..nv)
        .map(|_| [b.small_f32(), b.small_f32(), b.small_f32() - 0.5])
        .collect();
    let normals: Vec<[f32; 3]> = (0..nv)
        .map(|_| [b.small_f32(), b.small_f32(), b.small_f32()])
        .collect();
    let nt = 1 + usize::from(b.u8() % 12);
    let triangles: Vec<[u16; 3]> = (0..nt)
        .map(|_| [b.u8(), b.u8(), b.u8()].map(|i| u16::from(i) % nv as u16))
        .collect();
    let shininess = [0.0, 1.0, 20.0, 200.0, 10_000.0][usize::from(b.u8() % 5)];
    let (mut packed, mut packed_normals) = (vec![[0i16; 3]; nv], vec![[0i16; 3]; nv]);
    let Ok(bounds) = pack_positions(&positions, &mut packed) else {
        return;
    };
    if pack_normals(&normals, &mut packed_normals).is_err() {
        return;
    }
    let Ok(mesh) = Mesh::new(&packed, &packed_normals, &triangles, bounds) else {
        return;
    };
    let Ok(material) = Material::new(0.1, 0.6, 0.3, shininess, [255; 3]) else {
        return;
    };
    let camera = Camera::look_at(
        [0.0, 0.0, 3.0],
        [0.0; 3],
        [0.0, 1.0, 0.0],
        1.0,
        0.1,
        10.0,
        w,
        h,
    );
    let mut vertices = vec![VertexNode::default(); nv];
    let storage = FrameStorage {
        vertices: &mut vertices,
        edges: None,
    };
    let light = [b.small_f32(), b.small_f32(), b.small_f32()];
    let Ok(mut frame) = Frame::prepare(
        mesh,
        &camera,
        light,
        ReflectionModel::Blinn,
        material,
        storage,
    ) else {
        return;
    };
    let reference = owners(&mut frame, ShadingMode::Gouraud, rows, 64);
    for mode in [
        ShadingMode::Flat,
        ShadingMode::Gouraud,
        ShadingMode::Phong,
        ShadingMode::ADAPTIVE,
        ShadingMode::Quadric(SpanMethod::ForwardDifference),
        ShadingMode::Quadric(SpanMethod::SegmentsAuto),
        ShadingMode::Quadric(SpanMethod::Wide),
    ] {
        assert_eq!(
            owners(&mut frame, mode, rows, active),
            reference,
            "{mode:?}"
        );
    }
});
