//! Generates, for the target being built, the scene data (meshes as exact
//! f32 bits, edge maps, cameras, lights, materials) from the host harness,
//! so the firmware renders exactly the scenes the host check renders, and
//! the linker's memory map of the emulated board.

use quadshade::light::ReflectionModel;
use quadshade_harness::scenes;
use std::fmt::Write as _;
use std::path::PathBuf;

struct Board {
    memory: &'static str,
    scenes: &'static [&'static str],
    size: (u32, u32),
    strip_rows: u32,
    ram_bytes: usize,
}

fn board(target: &str) -> Board {
    if target.starts_with("thumbv6m") {
        // BBC micro:bit (nRF51822): 256 KiB flash, 16 KiB RAM.
        Board {
            memory: "MEMORY { FLASH : ORIGIN = 0x00000000, LENGTH = 256K\n RAM : ORIGIN = 0x20000000, LENGTH = 16K }\n",
            scenes: &["icosphere-1", "icosphere-2"],
            size: (128, 128),
            // 2 rows: 1 KiB of colour and depth, so that icosphere-2's node
            // cache (7 KiB) and adaptive shading's deepest call chain fit;
            // the firmware prints the stack it never touched.
            strip_rows: 2,
            ram_bytes: 16 << 10,
        }
    } else {
        // MPS2 AN386 (Cortex-M4F): 4 MiB code SRAM, 4 MiB data SRAM.
        Board {
            memory: "MEMORY { FLASH : ORIGIN = 0x00000000, LENGTH = 4M\n RAM : ORIGIN = 0x20000000, LENGTH = 4M }\n",
            scenes: &["icosphere-2", "icosphere-3", "torus", "bunny"],
            size: (240, 240),
            strip_rows: 16,
            ram_bytes: 4 << 20,
        }
    }
}

fn f(x: f32) -> String {
    format!("f32::from_bits(0x{:08x})", x.to_bits())
}

fn v3(v: [f32; 3]) -> String {
    format!("[{}, {}, {}]", f(v[0]), f(v[1]), f(v[2]))
}

fn main() {
    let target = std::env::var("TARGET").unwrap_or_default();
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    let b = board(&target);
    std::fs::write(out.join("memory.x"), b.memory).expect("write memory.x");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=build.rs");

    let mut src = String::new();
    let (mut max_v, mut max_e, mut max_t) = (0, 0, 0);
    let mut list = String::new();
    for (k, name) in b.scenes.iter().enumerate() {
        let s = scenes::built_in(name).expect("a built-in scene");
        let m = &s.mesh;
        max_v = max_v.max(m.positions.len());
        max_e = max_e.max(m.edges);
        max_t = max_t.max(m.triangles.len());
        let join = |items: Vec<String>| items.join(", ");
        let _ = writeln!(
            src,
            "static POSITIONS_{k}: [[f32; 3]; {}] = [{}];",
            m.positions.len(),
            join(m.positions.iter().map(|&p| v3(p)).collect())
        );
        let _ = writeln!(
            src,
            "static NORMALS_{k}: [[f32; 3]; {}] = [{}];",
            m.normals.len(),
            join(m.normals.iter().map(|&p| v3(p)).collect())
        );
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
        let c = s.camera_params();
        let [ka, kd, ks, n] = s.coefficients;
        let _ = writeln!(
            list,
            "    SceneData {{ name: {name:?}, positions: &POSITIONS_{k}, normals: &NORMALS_{k}, triangles: &TRIANGLES_{k}, \
             edge_map: &EDGE_MAP_{k}, edges: {}, eye: {}, target: {}, up: {}, fov_y: {}, near: {}, far: {}, light: {}, \
             coefficients: [{}, {}, {}, {}], colour: {:?}, blinn: {} }},",
            m.edges, v3(c.eye), v3(c.target), v3(c.up), f(c.fov_y), f(c.near), f(c.far), v3(s.light),
            f(ka), f(kd), f(ks), f(n), s.colour, s.model == ReflectionModel::Blinn
        );
    }
    let _ = writeln!(
        src,
        "pub static SCENES: [SceneData; {}] = [\n{list}];",
        b.scenes.len()
    );
    let _ = writeln!(
        src,
        "pub const WIDTH: u32 = {};\npub const HEIGHT: u32 = {};",
        b.size.0, b.size.1
    );
    let _ = writeln!(src, "pub const STRIP_ROWS: u32 = {};", b.strip_rows);
    let _ = writeln!(src, "pub const RAM_BYTES: usize = {};", b.ram_bytes);
    let _ = writeln!(src, "pub const MAX_VERTICES: usize = {max_v};\npub const MAX_EDGES: usize = {max_e};\npub const MAX_TRIANGLES: usize = {max_t};");
    std::fs::write(out.join("scenes.rs"), src).expect("write scenes.rs");
}
