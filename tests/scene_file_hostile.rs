//! Hostile scene files: each gets an error of one line that names the
//! field (or the file), never a panic, and a file that passes draws.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use quadshade_harness::hostile_input::scene_bytes;
use quadshade_harness::scene_file::{self, MAX_FILE_BYTES};

/// A folder of its own for each call (tests run in parallel).
fn folder(name: &str) -> PathBuf {
    static CALLS: AtomicUsize = AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!(
        "quadshade-hostile-{}-{name}-{call}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// What loading `json` from a file in `dir` gives.
fn load_in(dir: &Path, json: &str) -> Result<scene_file::FileScene, String> {
    let path = dir.join("scene.json");
    std::fs::write(&path, json).unwrap();
    scene_file::load(&path.to_string_lossy())
}

/// `json` is refused with one line that names `field`.
#[track_caller]
fn refused(json: &str, field: &str) {
    let dir = folder("refused");
    let e = load_in(&dir, json)
        .err()
        .unwrap_or_else(|| panic!("accepted: {json}"));
    assert!(!e.contains('\n'), "{e}");
    assert!(e.contains(field), "'{field}' not named: {e}");
    // The fuzz target's check agrees: an error of one line, no panic.
    let mut bytes = vec![7, 7];
    bytes.extend_from_slice(json.as_bytes());
    assert_eq!(scene_bytes(&bytes), Ok(()));
}

const OBJECT: &str = r#"{"mesh": "builtin:icosphere-1"}"#;

fn with_object(fields: &str) -> String {
    format!(r#"{{"objects": [{{"mesh": "builtin:icosphere-1", {fields}}}]}}"#)
}

#[test]
fn a_well_formed_file_loads_and_draws() {
    let dir = folder("well-formed");
    let json = format!(r#"{{"objects": [{OBJECT}], "lights": [{{"directional": [0, 0, 1]}}]}}"#);
    let scene = load_in(&dir, &json).unwrap();
    assert_eq!(scene.objects.len(), 1);
    let mut bytes = vec![15, 15];
    bytes.extend_from_slice(json.as_bytes());
    assert_eq!(scene_bytes(&bytes), Ok(()));
}

#[test]
fn nan_and_infinite_numbers_are_refused_by_field() {
    // JSON has no NaN: the parser names where it stopped.
    refused(r#"{"ambient": [NaN, 0, 0]}"#, "line 1");
    // Past f64: out of range.
    refused(r#"{"ambient": [1e999, 0, 0]}"#, "ambient");
    // Past f32: infinite once read.
    refused(r#"{"camera": {"eye": [3.5e38, 0, 3]}}"#, "camera.eye");
    refused(
        &with_object(r#""translate": [0, -3.5e38, 0]"#),
        "objects[0].translate",
    );
    refused(
        &with_object(r#""rotate_deg": [0, 0, 1e39]"#),
        "objects[0].rotate_deg",
    );
    refused(
        r#"{"lights": [{"directional": [1e39, 0, 1]}]}"#,
        "lights[0].directional",
    );
}

#[test]
fn huge_negative_and_zero_sizes_are_refused() {
    refused(&with_object(r#""scale": 1e30"#), "objects[0].scale");
    refused(&with_object(r#""scale": -1"#), "objects[0].scale");
    refused(&with_object(r#""scale": 0"#), "objects[0].scale");
    refused(
        &with_object(r#""translate": [1e30, 0, 0]"#),
        "objects[0].translate",
    );
    refused(r#"{"camera": {"eye": [0, 0, -1e30]}}"#, "camera.eye");
    refused(r#"{"camera": {"fov_y_deg": 0}}"#, "camera.fov_y_deg");
    refused(r#"{"camera": {"fov_y_deg": 180}}"#, "camera.fov_y_deg");
    refused(r#"{"camera": {"fov_y_deg": -30}}"#, "camera.fov_y_deg");
    refused(r#"{"camera": {"up": [0, 0, 0]}}"#, "camera.up");
}

#[test]
fn deep_nesting_is_refused() {
    // Typed fields stop at the first level that has the wrong type, before
    // any recursion limit: the error names that field.
    let deep = format!(
        r#"{{"objects": {}{}}}"#,
        "[".repeat(10_000),
        "]".repeat(10_000)
    );
    refused(&deep, "objects[0]");
    let deep = format!(r#"{}{}"#, "[".repeat(100_000), "]".repeat(100_000));
    refused(&deep, "[0][0]");
    let deep = format!(
        r#"{{"camera": {}1{}}}"#,
        "{\"eye\": ".repeat(5_000),
        "}".repeat(5_000)
    );
    refused(&deep, "camera.eye");
}

#[test]
fn unknown_and_missing_fields_are_named() {
    refused(r#"{"objects": [], "shadows": true}"#, "shadows");
    refused(r#"{"objects": []} {"objects": []}"#, "after the scene");
    // Text from the file, line breaks and all, on one line.
    refused(r#"{"model": "bli\nnn"}"#, r"bli\nnn");
    refused(
        r#"{"objects": [{"mesh": "builtin:icosphere-6"}]}"#,
        "icosphere-0 to icosphere-5",
    );
    refused(
        r#"{"objects": [{"mesh": "builtin:icosphere-99"}]}"#,
        "objects[0].mesh",
    );
    refused(r#"{"camera": {"fov_\nt": 3}}"#, r"fov_\nt");
    refused(
        &with_object(r#""material": {"gloss": 3}"#),
        "objects[0].material",
    );
    refused(r#"{"objects": [{"fit": true}]}"#, "objects[0]");
    refused(
        r#"{"objects": [{"mesh": "missing.obj"}]}"#,
        "objects[0].mesh",
    );
    refused(r#"{"objects": [{"mesh": ""}]}"#, "objects[0].mesh");
    refused(
        r#"{"objects": [{"mesh": "builtin:teapot"}]}"#,
        "objects[0].mesh",
    );
}

#[test]
fn a_mesh_outside_the_scene_folder_is_refused_even_when_it_exists() {
    let dir = folder("outside");
    let inner = dir.join("scene");
    std::fs::create_dir_all(&inner).unwrap();
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::fs::write(dir.join("outside.obj"), obj).unwrap();
    std::fs::write(inner.join("inside.obj"), obj).unwrap();
    assert!(load_in(&inner, r#"{"objects": [{"mesh": "inside.obj"}]}"#).is_ok());
    assert!(load_in(&inner, r#"{"objects": [{"mesh": "./inside.obj"}]}"#).is_ok());
    let absolute = dir.join("outside.obj").to_string_lossy().replace('\\', "/");
    for mesh in ["../outside.obj", "sub/../../outside.obj", absolute.as_str()] {
        let json = format!(r#"{{"objects": [{{"mesh": "{mesh}"}}]}}"#);
        let e = load_in(&inner, &json)
            .err()
            .unwrap_or_else(|| panic!("{mesh} loaded"));
        assert!(!e.contains('\n'), "{e}");
        assert!(
            e.contains("objects[0].mesh") && e.contains("inside the scene"),
            "{e}"
        );
    }
}

#[test]
fn a_file_over_the_size_limit_is_refused_before_it_is_read() {
    let dir = folder("large");
    let path = dir.join("large.json");
    let file = std::fs::File::create(&path).unwrap();
    // 50 MB, sparse: the limit is checked on the length.
    file.set_len(50_000_000).unwrap();
    let e = scene_file::load(&path.to_string_lossy()).unwrap_err();
    assert!(!e.contains('\n'), "{e}");
    assert!(
        e.contains("50000000 bytes") && e.contains(&MAX_FILE_BYTES.to_string()),
        "{e}"
    );
}

#[test]
fn a_light_of_zero_length_is_refused() {
    refused(
        r#"{"lights": [{"directional": [0, 0, 0]}]}"#,
        "lights[0].directional",
    );
    refused(
        r#"{"lights": [{"directional": [0, 0, 1]}, {"directional": [0, 0, 0]}]}"#,
        "lights[1].directional",
    );
    refused(r#"{"lights": [{"colour": [1, 1, 1]}]}"#, "lights[0]");
    refused(r#"{"lights": []}"#, "lights");
    let many = [r#"{"directional": [0, 0, 1]}"#; 9].join(", ");
    refused(&format!(r#"{{"lights": [{many}]}}"#), "lights");
}

/// Each material field given, in an object, is refused and named.
fn material_refused(fields: &[&str], field: &str) {
    for f in fields {
        refused(&with_object(&format!(r#""material": {{{f}}}"#)), field);
    }
}

#[test]
fn colours_out_of_range_are_refused() {
    let colours = [r#""colour": [1.5, 0, 0]"#, r#""colour": [0, -0.1, 0]"#];
    material_refused(&colours, "objects[0].material.colour");
    refused(
        r#"{"lights": [{"directional": [0, 0, 1], "colour": [-1, 0, 0]}]}"#,
        "lights[0].colour",
    );
    refused(r#"{"ambient": [0, 2, 0]}"#, "ambient");
    material_refused(&[r#""ks": 1.5"#], "objects[0].material.ks");
}

#[test]
fn exponents_zero_and_very_large() {
    // Zero is a defined material: the highlight is ks everywhere it faces.
    let dir = folder("exponents");
    let zero = with_object(r#""material": {"shininess": 0}"#);
    assert!(load_in(&dir, &zero).is_ok());
    let mut bytes = vec![9, 9];
    bytes.extend_from_slice(zero.as_bytes());
    assert_eq!(scene_bytes(&bytes), Ok(()));
    let shininess = [
        r#""shininess": 1e9"#,
        r#""shininess": -2"#,
        r#""shininess": 1e999"#,
    ];
    material_refused(&shininess, "objects[0].material.shininess");
}

#[test]
fn too_many_objects_are_refused() {
    let many = [OBJECT; 65].join(", ");
    refused(&format!(r#"{{"objects": [{many}]}}"#), "objects");
}
