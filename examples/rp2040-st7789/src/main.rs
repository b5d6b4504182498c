//! A rotating lit torus on an ST7789 240x240 panel over SPI, on an RP2040
//! (a Raspberry Pi Pico), drawn strip by strip: no frame buffer.
//!
//! Wiring (SPI0): SCK GPIO18, MOSI GPIO19, CS GPIO17, DC GPIO16, RST
//! GPIO20, backlight GPIO21. `README.md` says what it costs.
#![no_std]
#![no_main]

use embedded_graphics::pixelcolor::Rgb565;
use embedded_graphics::prelude::*;
use embedded_hal::digital::OutputPin;
use embedded_hal_bus::spi::ExclusiveDevice;
use hal::clocks::Clock;
use hal::fugit::RateExtU32;
use hal::gpio::PinState;
use mipidsi::interface::SpiInterface;
use mipidsi::models::ST7789;
use mipidsi::options::ColorInversion;
use panic_halt as _;
use quadshade::prelude::*;
use rp2040_hal as hal;

/// The second-stage boot loader, for the Pico's W25Q080 flash.
#[link_section = ".boot2"]
#[used]
pub static BOOT2: [u8; 256] = rp2040_boot2::BOOT_LOADER_W25Q080;

const XTAL_FREQ_HZ: u32 = 12_000_000;
/// The panel's SPI clock: the RP2040's fastest, half its 125 MHz
/// peripheral clock.
const SPI_HZ: u32 = 62_500_000;

/// The torus: `RING` segments around, `TUBE` around the tube.
const RING: usize = 32;
const TUBE: usize = 16;
const VERTICES: usize = RING * TUBE;
const TRIANGLES: usize = 2 * RING * TUBE;
const EDGES: usize = 3 * RING * TUBE;

type Torus = Object<VERTICES, TRIANGLES, EDGES>;
/// 240 x 240 in strips of 16 rows, 64 triangles kept set up.
type Panel = Renderer<Rgb565, 240, 240, 16, 64, 1>;

/// A torus of radii 1 and 0.4 around the y axis, normals exact.
fn torus(material: Material) -> Result<Torus, Error> {
    let mut positions = [[0.0f32; 3]; VERTICES];
    let mut normals = [[0.0f32; 3]; VERTICES];
    let mut triangles = [[0u16; 3]; TRIANGLES];
    let tau = core::f32::consts::TAU;
    for i in 0..RING {
        let u = i as f32 / RING as f32 * tau;
        for j in 0..TUBE {
            let v = j as f32 / TUBE as f32 * tau;
            let n = [
                libm::cosf(u) * libm::cosf(v),
                libm::sinf(v),
                libm::sinf(u) * libm::cosf(v),
            ];
            positions[i * TUBE + j] = [
                libm::cosf(u) + 0.4 * n[0],
                0.4 * n[1],
                libm::sinf(u) + 0.4 * n[2],
            ];
            normals[i * TUBE + j] = n;
        }
    }
    let id = |i: usize, j: usize| ((i % RING) * TUBE + j % TUBE) as u16;
    for i in 0..RING {
        for j in 0..TUBE {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            triangles[2 * (i * TUBE + j)] = [a, c, b];
            triangles[2 * (i * TUBE + j) + 1] = [a, d, c];
        }
    }
    Object::new(&positions, &normals, &triangles, material)
}

#[hal::entry]
fn main() -> ! {
    let mut pac = hal::pac::Peripherals::take().unwrap();
    let mut watchdog = hal::Watchdog::new(pac.WATCHDOG);
    let clocks = hal::clocks::init_clocks_and_plls(
        XTAL_FREQ_HZ,
        pac.XOSC,
        pac.CLOCKS,
        pac.PLL_SYS,
        pac.PLL_USB,
        &mut pac.RESETS,
        &mut watchdog,
    )
    .unwrap();
    let mut timer = hal::Timer::new(pac.TIMER, &mut pac.RESETS, &clocks);
    let sio = hal::Sio::new(pac.SIO);
    let pins = hal::gpio::Pins::new(
        pac.IO_BANK0,
        pac.PADS_BANK0,
        sio.gpio_bank0,
        &mut pac.RESETS,
    );

    let sck = pins.gpio18.into_function::<hal::gpio::FunctionSpi>();
    let mosi = pins.gpio19.into_function::<hal::gpio::FunctionSpi>();
    let bus = hal::spi::Spi::<_, _, _, 8>::new(pac.SPI0, (mosi, sck)).init(
        &mut pac.RESETS,
        clocks.peripheral_clock.freq(),
        SPI_HZ.Hz(),
        embedded_hal::spi::MODE_3,
    );
    let cs = pins.gpio17.into_push_pull_output_in_state(PinState::High);
    let dc = pins.gpio16.into_push_pull_output();
    let rst = pins.gpio20.into_push_pull_output();
    let mut backlight = pins.gpio21.into_push_pull_output();
    let spi = ExclusiveDevice::new(bus, cs, timer).unwrap();
    let mut buffer = [0u8; 512];
    let mut display = mipidsi::Builder::new(ST7789, SpiInterface::new(spi, dc, &mut buffer))
        .display_size(240, 240)
        .invert_colors(ColorInversion::Inverted)
        .reset_pin(rst)
        .init(&mut timer)
        .unwrap();
    display.clear(Rgb565::BLACK).unwrap();
    backlight.set_high().unwrap();

    let material = Material::builder()
        .colour([80, 160, 255])
        .diffuse(0.6)
        .specular(0.3)
        .shininess(40.0)
        .build()
        .unwrap();
    let mut torus = torus(material).unwrap();
    let light = Light::directional([0.5, 0.6, 1.0]);
    let mut renderer = Panel::new(Rgb565::BLACK);
    renderer.set_mode(ShadingMode::Quadric(SpanMethod::ForwardDifference));

    let mut angle = 0.0f32;
    loop {
        let eye = [3.2 * libm::sinf(angle), 1.2, 3.2 * libm::cosf(angle)];
        let camera = Camera::builder()
            .eye(eye)
            .fov_y_deg(45.0)
            .depth_range(1.0, 8.0)
            .viewport(240, 240)
            .build()
            .unwrap();
        // Every strip goes to the panel as one address window and burst.
        let _ = renderer.draw(&mut display, &camera, &light, &mut torus);
        angle += 0.05;
    }
}
