//! How firmware draws a lit, smooth-shaded mesh on an embedded-graphics
//! display: owned storage, strips of 240 x 16, no frame buffer of ours.
//!
//! Run on the host with `cargo run -p quadshade --example draw_mesh`; on a
//! device, draw into the display driver (any `DrawTarget<Color = Rgb565>`
//! of 240 x 240) instead of the host's frame buffer.

use embedded_graphics::framebuffer::{buffer_size, Framebuffer};
use embedded_graphics::pixelcolor::raw::{LittleEndian, RawU16};
use embedded_graphics::pixelcolor::Rgb565;
use embedded_graphics::prelude::*;
use quadshade::prelude::*;

// An octahedron, counter-clockwise from outside; on a unit octahedron the
// vertex normal is the position.
#[rustfmt::skip]
const POSITIONS: [[f32; 3]; 6] = [[1., 0., 0.], [-1., 0., 0.], [0., 1., 0.], [0., -1., 0.], [0., 0., 1.], [0., 0., -1.]];
#[rustfmt::skip]
const TRIANGLES: [[u16; 3]; 8] = [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]];

type Panel =
    Framebuffer<Rgb565, RawU16, LittleEndian, 240, 240, { buffer_size::<Rgb565>(240, 240) }>;

fn main() -> Result<(), Error> {
    let orange = Material::builder().colour([255, 170, 60]).build()?;
    let mut octahedron = Object::<6, 8, 12>::new(&POSITIONS, &POSITIONS, &TRIANGLES, orange)?;
    let camera = Camera::builder()
        .eye([1.2, 1.5, 3.0])
        .viewport(240, 240)
        .build()?;
    let light = Light::directional([0.5, 0.6, 1.0]);
    let mut renderer = Renderer::<Rgb565, 240, 240, 16, 32, 1>::new(Rgb565::BLACK);
    let mut panel = Panel::new();

    let stats = renderer.draw(&mut panel, &camera, &light, &mut octahedron)?;
    let lit = panel.data().chunks(2).filter(|p| p != &[0, 0]).count();
    println!(
        "{lit} pixels lit, {} shaded, {} setups",
        stats.pixels, stats.setups
    );
    Ok(())
}
