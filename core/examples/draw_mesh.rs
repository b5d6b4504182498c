//! How firmware draws a lit, smooth-shaded mesh on an embedded-graphics
//! display: fixed storage, strips of 240 x 16, no frame buffer.
//!
//! Run on the host with `cargo run -p quadshade --example draw_mesh`; on a
//! device, replace `Display` by the display driver (anything that is a
//! `DrawTarget<Color = Rgb565>`).

use core::convert::Infallible;
use embedded_graphics::pixelcolor::Rgb565;
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::Rectangle;
use quadshade::prelude::*;

/// A stand-in display that only counts what it receives.
struct Display {
    pixels: usize,
    bursts: usize,
}

impl OriginDimensions for Display {
    fn size(&self) -> Size {
        Size::new(240, 240)
    }
}

impl DrawTarget for Display {
    type Color = Rgb565;
    type Error = Infallible;
    fn draw_iter<I: IntoIterator<Item = Pixel<Rgb565>>>(&mut self, _: I) -> Result<(), Infallible> {
        unreachable!("quadshade draws whole strips with fill_contiguous")
    }
    fn fill_contiguous<I: IntoIterator<Item = Rgb565>>(
        &mut self,
        _: &Rectangle,
        colours: I,
    ) -> Result<(), Infallible> {
        self.bursts += 1;
        self.pixels += colours.into_iter().count();
        Ok(())
    }
}

// An octahedron: 6 vertices, 8 faces, counter-clockwise from outside.
const POSITIONS: [[f32; 3]; 6] = [
    [1.0, 0.0, 0.0],
    [-1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, -1.0, 0.0],
    [0.0, 0.0, 1.0],
    [0.0, 0.0, -1.0],
];
const TRIANGLES: [[u16; 3]; 8] = [
    [0, 2, 4],
    [2, 1, 4],
    [1, 3, 4],
    [3, 0, 4],
    [2, 0, 5],
    [1, 2, 5],
    [3, 1, 5],
    [0, 3, 5],
];

fn main() {
    // Once per mesh (on the host, or at start-up): packed positions and
    // normals (on a unit octahedron the vertex normal is the position),
    // and the edge map.
    let mut positions = [[0i16; 3]; POSITIONS.len()];
    let mut normals = [[0i16; 3]; POSITIONS.len()];
    let bounds = pack_positions(&POSITIONS, &mut positions).expect("storage fits");
    pack_normals(&POSITIONS, &mut normals).expect("storage fits");
    let mesh = Mesh::new(&positions, &normals, &TRIANGLES, bounds).expect("valid mesh");
    let mut scratch = [(0u16, 0u16, 0u32); 3 * TRIANGLES.len()];
    let mut edge_map = [[0u32; 3]; TRIANGLES.len()];
    let edges = build_edge_map(&TRIANGLES, &mut scratch, &mut edge_map).expect("storage fits");

    // Per frame: project every vertex.
    let camera = Camera::look_at(
        [1.2, 1.5, 3.0],
        [0.0; 3],
        [0.0, 1.0, 0.0],
        0.9,
        0.1,
        10.0,
        240,
        240,
    );
    let material = Material::new(0.1, 0.6, 0.3, 40.0, [255, 170, 60]).expect("valid material");
    let mut vertices = [VertexNode::default(); POSITIONS.len()];
    let mut midpoints = [Intensity::ZERO; 12];
    let storage = FrameStorage {
        vertices: &mut vertices,
        edges: Some(EdgeCache {
            map: &edge_map,
            midpoints: &mut midpoints[..edges],
        }),
    };
    let mut frame = Frame::prepare(
        mesh,
        &camera,
        [0.5, 0.6, 1.0],
        ReflectionModel::Blinn,
        material,
        storage,
    )
    .expect("valid frame");

    // The strip: 240 x 16 colours and depths, one row of intensities.
    let mut colour = [Rgb565::BLACK; 240 * 16];
    let mut depth = [0u32; 240 * 16];
    let mut row = [Intensity::ZERO; 240];
    let buffers = StripBuffers {
        colour: &mut colour,
        depth: &mut depth,
        row: &mut row,
    };
    // The render: triangles binned by first row, an active list, plans.
    let (mut bins, mut heads) = ([0u16; TRIANGLES.len()], [0u16; 240]);
    let mut active = [ActiveSlot::EMPTY; 8];
    let mut plans = [0u16; TRIANGLES.len()];
    let storage = RenderStorage {
        bins: &mut bins,
        heads: &mut heads,
        active: &mut active,
        plans: Some(&mut plans),
    };

    let mut display = Display {
        pixels: 0,
        bursts: 0,
    };
    let mode = ShadingMode::Quadric(SpanMethod::ForwardDifference);
    let stats = draw_frame(
        &mut display,
        &mut frame,
        mode,
        Cull::Back,
        buffers,
        storage,
        Rgb565::BLACK,
    )
    .expect("infallible");
    println!(
        "{} pixels in {} bursts; {} pixels shaded in {} spans",
        display.pixels, display.bursts, stats.pixels, stats.spans
    );
}
