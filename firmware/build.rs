//! Generates, for the board being built, the scene data (meshes packed as
//! the core packs them, edge maps, cameras as exact f32 bits, lights,
//! materials) from the host harness, so the firmware renders exactly the
//! frames the host check renders, and the linker's memory map.
//!
//! Boards: the BBC micro:bit (Cortex-M0, 16 KiB RAM; `thumbv6m-none-eabi`),
//! the MPS2 AN385 running the same ARMv6-M code on its Cortex-M3 with 4 MiB
//! of RAM (`thumbv6m-none-eabi`, feature `an385`), and the MPS2 AN386
//! (Cortex-M4F; `thumbv7em-none-eabihf`), and QEMU's RISC-V `virt`
//! machine as an RV32I core without a multiplier
//! (`riscv32i-unknown-none-elf`; its link script is `link-riscv.x`,
//! copied beside `memory.x`). Feature `stack-probe` builds
//! the micro:bit's frames with 4 MiB of RAM, to run on the AN385 and
//! measure their stack however deep it goes.

use quadshade::light::ReflectionModel;
use quadshade_harness::scenes;
use std::fmt::Write as _;
use std::path::PathBuf;

/// One frame of a board: a built-in scene at a size, drawn in strips of
/// `rows` rows with `active` slots in the active list.
#[derive(Clone, Copy)]
struct Shot {
    scene: &'static str,
    size: (u32, u32),
    rows: u32,
    active: usize,
}

impl Shot {
    /// `scene` at `size`, strips of `rows` rows, `active` slots.
    const fn at(scene: &'static str, size: (u32, u32), rows: u32, active: usize) -> Shot {
        Shot {
            scene,
            size,
            rows,
            active,
        }
    }
}

struct Board {
    memory: &'static str,
    shots: &'static [Shot],
    ram_bytes: usize,
    /// Whether the board also draws white highlights in two layers (a
    /// second set of nodes, bins and plans).
    layered: bool,
}

/// The micro:bit's frames: what its 16 KiB hold.
const SMALL: [Shot; 2] = [
    Shot::at("icosphere-1", (128, 128), 2, 3),
    Shot::at("icosphere-2", (128, 128), 2, 3),
];

/// The AN386's frames.
const LARGE: [Shot; 5] = [
    Shot::at("icosphere-2", (240, 240), 16, 128),
    Shot::at("icosphere-3", (240, 240), 16, 128),
    Shot::at("torus", (240, 240), 16, 128),
    Shot::at("bunny", (240, 240), 16, 128),
    NEAR_CUT,
];

/// A camera inside a torus's tube, its walls beside it clipped at the
/// near plane.
const NEAR_CUT: Shot = Shot::at("torus-inside", (240, 240), 16, 128);

/// What `examples/rp2040-st7789` draws, for its frame-rate prediction on
/// the M0 instruction set.
const RP2040_EXAMPLE: Shot = Shot::at("torus-32x16", (240, 240), 16, 64);

/// The colour of the span benches' palette.
const SPAN_COLOUR: [u8; 3] = [255, 200, 80];

fn board(target: &str, an385: bool, layered: bool, stack_probe: bool) -> Board {
    if target.starts_with("thumbv6m") && stack_probe {
        // The micro:bit's frames and code with the AN385's 4 MiB of RAM:
        // its stack measured however deep it goes, for what the micro:bit
        // would have left.
        Board {
            memory: "MEMORY { FLASH : ORIGIN = 0x00000000, LENGTH = 256K\n RAM : ORIGIN = 0x20000000, LENGTH = 4M }\n",
            shots: &SMALL,
            ram_bytes: 4 << 20,
            layered: false,
        }
    } else if target.starts_with("thumbv6m") && !an385 {
        // BBC micro:bit (nRF51822): 256 KiB flash, 16 KiB RAM.
        Board {
            memory: "MEMORY { FLASH : ORIGIN = 0x00000000, LENGTH = 256K\n RAM : ORIGIN = 0x20000000, LENGTH = 16K }\n",
            shots: &SMALL,
            ram_bytes: 16 << 10,
            layered: false,
        }
    } else if target.starts_with("thumbv6m") {
        // MPS2 AN385 (Cortex-M3 running ARMv6-M code): 4 MiB + 4 MiB.
        // icosphere-2 as on the micro:bit (the counts must match), the
        // bunny as on the AN386, the RP2040 example's torus, and the
        // camera inside a torus.
        Board {
            memory: "MEMORY { FLASH : ORIGIN = 0x00000000, LENGTH = 4M\n RAM : ORIGIN = 0x20000000, LENGTH = 4M }\n",
            shots: &[SMALL[1], LARGE[3], RP2040_EXAMPLE, NEAR_CUT],
            ram_bytes: 4 << 20,
            layered,
        }
    } else if target.starts_with("riscv32") {
        // QEMU virt as an RV32I core: 4 MiB of its DRAM for code and
        // read-only data, 4 MiB for data and the stack; the AN386's frames.
        Board {
            memory: "MEMORY { FLASH : ORIGIN = 0x80000000, LENGTH = 4M\n RAM : ORIGIN = 0x80400000, LENGTH = 4M }\n",
            shots: &LARGE,
            ram_bytes: 4 << 20,
            layered: true,
        }
    } else {
        // MPS2 AN386 (Cortex-M4F): 4 MiB code SRAM, 4 MiB data SRAM.
        Board {
            memory: "MEMORY { FLASH : ORIGIN = 0x00000000, LENGTH = 4M\n RAM : ORIGIN = 0x20000000, LENGTH = 4M }\n",
            shots: &LARGE,
            ram_bytes: 4 << 20,
            layered: true,
        }
    }
}

/// A `static` palette of `colour` on black, as the firmware's frames draw
/// it: 512 bytes of flash, not of RAM.
fn palette_static(name: &str, colour: [u8; 3]) -> String {
    use embedded_graphics::pixelcolor::{Rgb565, RgbColor};
    let p = quadshade::display::palette(colour, Rgb565::BLACK);
    let entries: Vec<String> = p
        .colours
        .iter()
        .map(|c| format!("Rgb565::new({}, {}, {})", c.r(), c.g(), c.b()))
        .collect();
    format!(
        "static {name}: Palette<Rgb565> = Palette {{ colours: [{}], background: Rgb565::BLACK }};",
        entries.join(", ")
    )
}

fn f(x: f32) -> String {
    format!("f32::from_bits(0x{:08x})", x.to_bits())
}

/// The firmware's `CameraBuilder` of camera `c`, its viewport set where
/// it draws.
fn camera_data(c: &quadshade::camera::CameraBuilder) -> String {
    format!(
        "Camera::builder().eye({}).target({}).up({}).fov_y({}).depth_range({}, {})",
        v3(c.eye),
        v3(c.target),
        v3(c.up),
        f(c.fov_y),
        f(c.near),
        f(c.far)
    )
}

fn v3(v: [f32; 3]) -> String {
    format!("[{}, {}, {}]", f(v[0]), f(v[1]), f(v[2]))
}

fn main() {
    let target = std::env::var("TARGET").unwrap_or_default();
    let an385 = std::env::var_os("CARGO_FEATURE_AN385").is_some();
    let layered = std::env::var_os("CARGO_FEATURE_LAYERED").is_some();
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    let stack_probe = std::env::var_os("CARGO_FEATURE_STACK_PROBE").is_some();
    let b = board(&target, an385, layered, stack_probe);
    std::fs::write(out.join("memory.x"), b.memory).expect("write memory.x");
    std::fs::copy("link-riscv.x", out.join("link-riscv.x")).expect("copy link-riscv.x");
    println!("cargo:rerun-if-changed=link-riscv.x");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-env-changed=QUADSHADE_PROFILE");
    // `scene:mode`: one frame alone, for scripts/profile-firmware.
    let profile = std::env::var("QUADSHADE_PROFILE").ok();

    let mut src = String::new();
    let (mut max_v, mut max_e, mut max_t, mut max_w, mut max_h) = (0, 0, 0, 0, 0);
    let (mut max_rows, mut max_active) = (0, 0);
    let mut list = String::new();
    for (k, shot) in b.shots.iter().enumerate() {
        let s = scenes::built_in(shot.scene).expect("a built-in scene");
        let m = &s.mesh;
        max_v = max_v.max(m.positions.len());
        max_e = max_e.max(m.edges);
        max_t = max_t.max(m.triangles.len());
        max_w = max_w.max(shot.size.0);
        max_h = max_h.max(shot.size.1);
        max_rows = max_rows.max(shot.rows);
        max_active = max_active.max(shot.active);
        let join = |items: Vec<String>| items.join(", ");
        let arrays = [
            ("POSITIONS", "[i16; 3]", &m.packed_positions),
            ("NORMALS", "[i16; 3]", &m.packed_normals),
        ];
        for (name, ty, data) in arrays {
            let _ = writeln!(
                src,
                "static {name}_{k}: [{ty}; {}] = [{}];",
                data.len(),
                join(data.iter().map(|p| format!("{p:?}")).collect())
            );
        }
        let _ = writeln!(
            src,
            "static TRIANGLES_{k}: [[u16; 3]; {}] = [{}];",
            m.triangles.len(),
            join(m.triangles.iter().map(|t| format!("{t:?}")).collect())
        );
        let _ = writeln!(
            src,
            "static EDGE_MAP_{k}: [[u32; 3]; {}] = [{}];",
            m.edge_map.len(),
            join(m.edge_map.iter().map(|t| format!("{t:?}")).collect())
        );
        let _ = writeln!(src, "{}", palette_static(&format!("PALETTE_{k}"), s.colour));
        let c = s.camera_builder();
        let [ka, kd, ks, n] = s.coefficients;
        let _ = writeln!(
            list,
            "    SceneData {{ name: {:?}, width: {}, height: {}, rows: {}, active: {}, positions: &POSITIONS_{k}, normals: &NORMALS_{k}, \
             triangles: &TRIANGLES_{k}, edge_map: &EDGE_MAP_{k}, edges: {}, centre: {}, half: {}, camera: {}, \
             light: {}, coefficients: [{}, {}, {}, {}], colour: {:?}, palette: &PALETTE_{k}, blinn: {} }},",
            shot.scene,
            shot.size.0,
            shot.size.1,
            shot.rows,
            shot.active,
            m.edges,
            v3(m.packing.centre),
            v3(m.packing.half),
            camera_data(&c),
            v3(s.light),
            f(ka),
            f(kd),
            f(ks),
            f(n),
            s.colour,
            s.model == ReflectionModel::Blinn
        );
    }
    let _ = writeln!(src, "{}", palette_static("SPAN_PALETTE", SPAN_COLOUR));
    let _ = writeln!(
        src,
        "pub static SCENES: [SceneData; {}] = [\n{list}];",
        b.shots.len()
    );
    let _ = match profile.as_deref().and_then(|p| p.split_once(':')) {
        Some((scene, mode)) => writeln!(
            src,
            "pub const PROFILE: Option<(&str, &str)> = Some(({scene:?}, {mode:?}));"
        ),
        None => writeln!(src, "pub const PROFILE: Option<(&str, &str)> = None;"),
    };
    let _ = writeln!(
        src,
        "pub const MAX_WIDTH: u32 = {max_w};\npub const MAX_HEIGHT: u32 = {max_h};"
    );
    let _ = writeln!(src, "pub const STRIP_ROWS: u32 = {max_rows};");
    let _ = writeln!(src, "pub const ACTIVE: usize = {max_active};");
    let _ = writeln!(src, "pub const RAM_BYTES: usize = {};", b.ram_bytes);
    let layer = |n: usize| if b.layered { n } else { 0 };
    let _ = writeln!(
        src,
        "pub const LAYERED: bool = {};\npub const LAYER_VERTICES: usize = {};\npub const LAYER_EDGES: usize = {};\n\
         pub const LAYER_WIDTH: usize = {};\npub const LAYER_ACTIVE: usize = {};",
        b.layered,
        layer(max_v),
        layer(max_e),
        layer(max_w as usize),
        layer(max_active)
    );
    let _ = writeln!(
        src,
        "pub const MAX_VERTICES: usize = {max_v};\npub const MAX_EDGES: usize = {max_e};\npub const MAX_TRIANGLES: usize = {max_t};"
    );
    file_scene(&mut src, b.layered);
    std::fs::write(out.join("scenes.rs"), src).expect("write scenes.rs");
}

/// The built-in scene of several objects, at 240 x 240, on boards that
/// draw layers: each object's world mesh in f32 (the firmware builds its
/// `Object` from it), material coefficients, placement parts; the
/// camera and the light. Without layers, none
/// (and no `file_scene` cfg).
fn file_scene(src: &mut String, layered: bool) {
    const NAME: &str = "two-objects";
    const SIZE: (u32, u32) = (240, 240);
    println!("cargo:rustc-check-cfg=cfg(file_scene)");
    if !layered {
        return;
    }
    println!("cargo:rustc-cfg=file_scene");
    let file = quadshade_harness::scene_file::built_in(NAME).expect("a built-in scene file");
    assert_eq!(file.objects.len(), 2, "the firmware draws two objects");
    let c = file
        .camera_seen_from(&file.camera, SIZE.0, SIZE.1)
        .expect("its camera");
    let mut objects = String::new();
    let mut types = Vec::new();
    for (k, o) in file.objects.iter().enumerate() {
        let m = &o.mesh;
        let floats = |v: &[[f32; 3]]| v.iter().map(|&p| v3(p)).collect::<Vec<_>>().join(", ");
        let _ = writeln!(
            src,
            "static OBJECT_POSITIONS_{k}: [[f32; 3]; {}] = [{}];\nstatic OBJECT_NORMALS_{k}: [[f32; 3]; {}] = [{}];\n\
             static OBJECT_TRIANGLES_{k}: [[u16; 3]; {}] = [{}];",
            m.positions.len(),
            floats(&m.positions),
            m.normals.len(),
            floats(&m.normals),
            m.triangles.len(),
            m.triangles.iter().map(|t| format!("{t:?}")).collect::<Vec<_>>().join(", ")
        );
        let (rotation, scale, translation) = o.placement.parts();
        let [ka, kd, ks, n] = o.coefficients;
        let _ = writeln!(
            objects,
            "        ObjectData {{ positions: &OBJECT_POSITIONS_{k}, normals: &OBJECT_NORMALS_{k}, triangles: &OBJECT_TRIANGLES_{k}, \
             coefficients: [{}, {}, {}, {}], colour: {:?}, rotation: [{}, {}, {}], scale: {}, translation: {} }},",
            f(ka),
            f(kd),
            f(ks),
            f(n),
            o.material.colour,
            v3(rotation[0]),
            v3(rotation[1]),
            v3(rotation[2]),
            f(scale),
            v3(translation)
        );
        types.push(format!(
            "quadshade::object::Object<{}, {}, {}, 2>",
            m.positions.len(),
            m.triangles.len(),
            m.edges
        ));
    }
    file.grey_lights()
        .expect("the firmware's scene has grey lights");
    let lights: Vec<String> = file
        .lights
        .iter()
        .map(|(direction, colour)| format!("({}, {})", v3(*direction), f(colour[0])))
        .collect();
    let _ = writeln!(
        src,
        "pub const FILE_SCENE: FileSceneData = FileSceneData {{ name: {NAME:?}, width: {}, height: {}, \
         camera: {}, lights: &[{}], ambient: {}, blinn: {}, objects: [\n{objects}    ] }};",
        SIZE.0,
        SIZE.1,
        camera_data(&c),
        lights.join(", "),
        f(file.ambient[0]),
        file.model == ReflectionModel::Blinn
    );
    let _ = writeln!(src, "pub type FileObjects = ({});", types.join(", "));
}
