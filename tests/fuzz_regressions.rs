//! Every input a fuzzer ever failed on, run again through the check of its
//! target: `tests/fuzz-regressions/<target>/` holds the raw bytes, one
//! file an input, and `scripts/fuzz-campaign` copies new crashes there.

use std::path::Path;

use quadshade_harness::{hostile_input, ownership};

/// Runs `check` on every file of `tests/fuzz-regressions/<target>` and
/// returns how many there were; panics naming each input that fails.
fn run_all(target: &str, check: impl Fn(&[u8]) -> Result<(), String>) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz-regressions")
        .join(target);
    let mut failures = Vec::new();
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.unwrap().path();
        let data = std::fs::read(&path).unwrap();
        count += 1;
        if let Err(e) = check(&data) {
            failures.push(format!("{}: {e}", path.display()));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    count
}

#[test]
fn render_inputs_keep_every_pixels_owner() {
    // `adaptive-split-owner`: one triangle twice, wound both ways, its
    // depth 0 at a corner; adaptive shading once split one of them, and a
    // piece's span starting where the plane is just below 0 clamped its
    // depth there, moving the whole span's keys: 39 pixels changed owner.
    let n = run_all("render", |d| {
        ownership::check(d).map(|_| ()).map_err(|e| e.to_string())
    });
    assert!(n >= 1);
}

#[test]
fn obj_inputs_give_a_mesh_or_one_line() {
    run_all("obj", hostile_input::obj_bytes);
}

#[test]
fn tri_inputs_give_a_file_or_one_line() {
    run_all("tri", hostile_input::tri_bytes);
}

#[test]
fn scene_inputs_give_a_picture_or_one_line() {
    run_all("scene", hostile_input::scene_bytes);
}

#[test]
fn object_inputs_draw_every_pixel_once_or_say_why_not() {
    // `denormal-rows-*`: a placement of denormal scale made every
    // projection row denormal; scaling a row up to 2^45 overflowed the
    // f32 scale to infinity, and the depth range's sum then overflowed
    // `i64` (a panic with debug assertions, a wrap without).
    let n = run_all("object", hostile_input::object_bytes);
    assert!(n >= 3);
}
