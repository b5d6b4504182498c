//! Scene files: several objects through one depth test, RGBA output, and
//! one line naming the field for every bad file.

use embedded_graphics::pixelcolor::{Rgb888, RgbColor};
use quadshade::display::palette;
use quadshade::mode::ShadingMode;
use quadshade_harness::render::{prepare, render_frame, HostStorage};
use quadshade_harness::scene_file::{self, SceneSpec};
use quadshade_harness::scenes::built_in;
use std::path::Path;

mod two_lights;

fn spec(json: &str) -> SceneSpec {
    scene_file::parse(json).unwrap()
}

#[test]
fn the_sample_scene_draws_both_objects_over_a_clear_background() {
    let file = scene_file::load("assets/scenes/two-objects.json").unwrap();
    assert_eq!(file.objects.len(), 2);
    let camera = file.camera(160, 120).unwrap();
    let img = scene_file::render_rgba(&file, &camera, ShadingMode::ADAPTIVE, 16).unwrap();
    assert_eq!(img.get_pixel(0, 0).0[3], 0, "a corner is uncovered");
    let covered: Vec<_> = img.pixels().filter(|p| p.0[3] == 255).collect();
    let reddish = covered
        .iter()
        .filter(|p| u16::from(p.0[0]) > 2 * u16::from(p.0[2]))
        .count();
    let bluish = covered
        .iter()
        .filter(|p| u16::from(p.0[2]) > 2 * u16::from(p.0[0]))
        .count();
    assert!(
        reddish > 500 && bluish > 500,
        "{reddish} red, {bluish} blue pixels"
    );
    assert!(img.pixels().all(|p| p.0[3] == 0 || p.0[3] == 255));
}

#[test]
fn one_object_draws_what_the_single_object_path_draws() {
    // White: one layer, so the single-object path is the reference.
    let mut s = built_in("icosphere-2").unwrap();
    s.colour = [255; 3];
    let file = scene_file::from_spec(
        &spec(
            r#"{"camera": {"eye": [0.3, 0.5, 3.2]}, "ambient": [1, 1, 1],
                "lights": [{"directional": [0.5, 0.6, 1.0]}],
                "objects": [{"mesh": "builtin:icosphere-2",
                  "material": {"colour": [1, 1, 1], "ka": 0.1, "kd": 0.6, "ks": 0.3, "shininess": 40}}]}"#,
        ),
        Path::new("."),
    )
    .unwrap();
    assert_eq!(file.objects[0].material, s.material());
    let camera = file.camera(96, 96).unwrap();
    for mode in [
        ShadingMode::Gouraud,
        ShadingMode::ADAPTIVE,
        ShadingMode::Phong,
    ] {
        let (pixels, stats) = scene_file::render(&file, &camera, mode, Rgb888::BLACK, 16).unwrap();
        let mut storage = HostStorage::for_scene(&s);
        let mut frame = prepare(&s, &camera, &mut storage).unwrap();
        let (expected, expected_stats) =
            render_frame(&mut frame, mode, &palette(s.colour, Rgb888::BLACK), 16);
        assert_eq!(stats, expected_stats, "{mode:?}");
        assert!(pixels == expected, "{mode:?}: pixels differ");
        assert!(pixels.iter().any(|&c| c != Rgb888::BLACK));
    }
}

#[test]
fn a_bad_file_gets_one_line_naming_the_field() {
    let dir = std::env::temp_dir().join(format!("quadshade-scene-file-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cases = [
        (
            r#"{"objects": [{"mesh": "builtin:torus", "material": {"ks": "a"}}]}"#,
            "objects[0].material.ks",
        ),
        (
            r#"{"objects": [{"mesh": "builtin:torus", "colour": 1}]}"#,
            "objects[0].colour",
        ),
        (r#"{"objects": [{"fit": true}]}"#, "objects[0]"),
        (
            r#"{"objects": [{"mesh": "builtin:teapot"}]}"#,
            "objects[0].mesh",
        ),
        (
            r#"{"objects": [{"mesh": "missing.obj"}]}"#,
            "objects[0].mesh",
        ),
        (
            r#"{"objects": [{"mesh": "builtin:torus", "scale": -1}]}"#,
            "objects[0].scale",
        ),
        (
            r#"{"objects": [{"mesh": "builtin:torus", "material": {"kd": 2}}]}"#,
            "objects[0].material",
        ),
        (r#"{"lights": [{"point": [1, 2, 3]}]}"#, "lights[0].point"),
        (
            r#"{"lights": [{"directional": [1, 0, 0], "colour": [1, 2, 0]}]}"#,
            "lights[0].colour",
        ),
        (
            r#"{"lights": [{"directional": [1, 0, 0]}, {"colour": [1, 1, 1]}]}"#,
            "lights[1]",
        ),
        (r#"{"lights": []}"#, "lights"),
        (r#"{"ambient": [0.1, 2, 0.3]}"#, "ambient"),
        (r#"{"model": "toon"}"#, "model"),
        (r#"{"camera": {"fov": 40}}"#, "camera.fov"),
        (r#"{"objects": [ }"#, "line 1 column"),
    ];
    for (k, (json, field)) in cases.iter().enumerate() {
        let path = dir.join(format!("bad-{k}.json"));
        std::fs::write(&path, json).unwrap();
        let path = path.to_string_lossy().to_string();
        let e = scene_file::load(&path).expect_err(json);
        assert!(e.starts_with(&path), "{e}: names the file");
        assert!(e.contains(field), "{e}: names {field}");
        assert!(!e.contains('\n'), "{e}: one line");
    }
    assert!(scene_file::load("no/such/file.json")
        .unwrap_err()
        .contains("no/such/file.json"));
}

/// A scene of an icosphere and a torus turned 70 degrees about x, in
/// `colour`, written into a temporary folder.
fn two_object_file(name: &str, colour: &str) -> (std::path::PathBuf, String) {
    two_object_file_turned(name, colour, [70, 0, 0])
}

/// The same with the torus turned by `rotate_deg` (about x, y, z).
fn two_object_file_turned(
    name: &str,
    colour: &str,
    rotate_deg: [i32; 3],
) -> (std::path::PathBuf, String) {
    let dir = std::env::temp_dir().join(format!("quadshade-scene-report-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(
        &path,
        format!(
            r#"{{"camera": {{"eye": [0, 0.6, 3.6]}}, "ambient": [0.1, 0.1, 0.1],
                "objects": [
                  {{"mesh": "builtin:icosphere-3", "scale": 0.7, "translate": [-0.6, 0, 0],
                    "material": {{"colour": {colour}, "kd": 0.6, "ks": 0.3, "shininess": 40}}}},
                  {{"mesh": "builtin:torus", "scale": 0.5, "rotate_deg": {rotate_deg:?}, "translate": [0.6, 0, -0.4],
                    "material": {{"colour": {colour}, "kd": 0.7, "ks": 0.4, "shininess": 80}}}}]}}"#
        ),
    )
    .unwrap();
    (dir, path.to_string_lossy().to_string())
}

fn max_err(r: &[quadshade_harness::scene_report::MethodAccuracy], m: &str) -> f64 {
    r.iter().find(|a| a.method == m).unwrap().max_err
}

#[test]
fn the_scene_report_measures_every_channel_against_f64() {
    use quadshade_harness::scene_report;
    let modes = [ShadingMode::Gouraud, ShadingMode::Phong];
    // White materials: the core's model is the reference's.
    let (dir, white) = two_object_file("white.json", "[1, 1, 1]");
    let out = dir.join("white");
    let r = scene_report::run(&white, (120, 90), &modes, &out).unwrap();
    assert!(max_err(&r, "phong") <= 0.51, "{r:?}");
    assert!(max_err(&r, "gouraud") > 2.0, "{r:?}");
    assert!(r.iter().all(|a| a.pixels > 1000));
    for f in [
        "metrics.json",
        "report.html",
        "phong.png",
        "phong-error.png",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    // A red material: drawn in two layers in one pass, the red diffuse
    // light and the white highlight over it, added before they round
    // (the fine tables: a quarter of an LSB each, one rounding).
    let (dir, red) = two_object_file("red.json", "[0.9, 0.1, 0.1]");
    let out = dir.join("red");
    let r = scene_report::run(&red, (120, 90), &modes, &out).unwrap();
    assert!(max_err(&r, "phong") <= 0.5 + 0.25 + 0.01, "{r:?}");
    // Green comes from the highlight alone: 0.1 of the diffuse light is
    // at most 26.
    let img = image::open(out.join("phong.png")).unwrap().to_rgba8();
    let white_ish = img
        .pixels()
        .filter(|p| p.0[3] == 255 && p.0[1] > 60)
        .count();
    assert!(white_ish > 20, "{white_ish} highlight pixels");
}

/// Adaptive shading within its 1 LSB budget on the shiny torus
/// (shininess 80, white materials, 320 x 240, where most triangles are
/// decided) turned 70 degrees about x and in 12 other orientations, in
/// 8-bit LSB per channel against f64 Phong: every surface it chooses is
/// proven, by the bound or by samples with a proven margin.
#[test]
fn adaptive_on_the_turned_torus_is_within_its_budget_in_13_orientations() {
    use quadshade_harness::scene_report;
    let turns =
        std::iter::once([70, 0, 0]).chain((0..12).map(|k| [30 * k, (45 * k) % 360, 15 * k]));
    for (k, turn) in turns.enumerate() {
        let (dir, white) =
            two_object_file_turned(&format!("white-adaptive-{k}.json"), "[1, 1, 1]", turn);
        let r = scene_report::run(
            &white,
            (640, 480),
            &[ShadingMode::ADAPTIVE],
            &dir.join(format!("adaptive-{k}")),
        )
        .unwrap();
        let max = max_err(&r, "adaptive");
        assert!(max <= 1.0, "turned {turn:?}: {max} LSB: {r:?}");
        // Not Phong alone: surfaces are chosen.
        let (g, q) = r[0].surfaces;
        assert!(g + q > 50, "turned {turn:?}: {r:?}");
    }
}

/// The built-in scene of two shiny coloured objects under two grey
/// lights: adaptive shading and per-pixel Phong within 1 LSB per channel.
#[test]
fn the_built_in_scene_is_within_one_lsb_per_channel() {
    use quadshade_harness::scene_report;
    let dir = std::env::temp_dir().join(format!("quadshade-builtin-{}", std::process::id()));
    let modes = [ShadingMode::ADAPTIVE, ShadingMode::Phong];
    let r = scene_report::run("builtin:two-objects", (160, 120), &modes, &dir).unwrap();
    assert!(max_err(&r, "adaptive") <= 1.0, "{r:?}");
    assert!(max_err(&r, "phong") <= 0.5 + 0.25 + 0.01, "{r:?}");
}

#[test]
fn coloured_lights_and_ambient_add_up_per_channel() {
    use quadshade_harness::scene_report;
    let (dir, path) = two_lights::write(
        "scene-colour",
        r#"{"directional": [-0.5, 0.8, 1.0], "colour": [1, 0.9, 0.8]},
           {"directional": [0.8, 0.2, 0.6], "colour": [0.3, 0.4, 0.9]}"#,
    );
    let file = scene_file::load(&path).unwrap();
    // Per object: the ambient and the first light's diffuse term, the
    // second light's diffuse term, and each light's highlight.
    let plans = scene_file::frames_of(&file);
    assert_eq!(plans.len(), 8);
    let modes = [ShadingMode::Gouraud, ShadingMode::Phong];
    let r = scene_report::run(&path, (160, 120), &modes, &dir.join("out")).unwrap();
    // Four layers: each rounds its intensity to 8 bits (at most 1/2 LSB
    // times its tint) and its table (1/2), the ambient base once (1/2).
    assert!(max_err(&r, "phong") <= 4.5, "{r:?}");
    assert!(max_err(&r, "gouraud") > max_err(&r, "phong"), "{r:?}");
}

#[test]
fn a_red_material_shows_white_highlights() {
    use embedded_graphics::pixelcolor::{Rgb888, RgbColor};
    // ks + ka amb + kd = 0.9 + 0.1 + 0.5 saturates at the highlight.
    let file = scene_file::from_spec(
        &spec(
            r#"{"ambient": [0.1, 0.1, 0.1], "lights": [{"directional": [-0.4, 0.5, 1.0]}],
                "objects": [{"mesh": "builtin:icosphere-3",
                             "material": {"colour": [0.9, 0.1, 0.1], "ka": 1, "kd": 0.5, "ks": 0.9, "shininess": 60}}]}"#,
        ),
        std::path::Path::new("."),
    )
    .unwrap();
    let camera = file.camera(160, 120).unwrap();
    for name in ["gouraud", "forward-diff", "adaptive", "phong"] {
        let mode = quadshade_harness::modes::parse(name).unwrap();
        let (px, _) = scene_file::render(&file, &camera, mode, Rgb888::BLACK, 16).unwrap();
        let brightest = px
            .iter()
            .max_by_key(|c| u32::from(c.r()) + u32::from(c.g()) + u32::from(c.b()))
            .unwrap();
        let lowest = brightest.r().min(brightest.g()).min(brightest.b());
        println!("{name}: brightest {brightest:?}");
        // Interpolating nodes can miss a peak between them; per-pixel
        // Phong and adaptive shading (within 1 LSB of it) keep it.
        if name == "phong" || name == "adaptive" {
            assert!(lowest >= 225, "{name}: {brightest:?}");
        }
        // Away from the highlight the object stays red.
        assert!(px.iter().any(|c| c.r() > 150 && c.g() < 40), "{name}");
    }
}
