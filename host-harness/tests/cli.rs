//! The command line: bad input gets a one-line error naming the file and
//! line and a non-zero exit, never a panic; good input gets its outputs.

use std::path::PathBuf;
use std::process::{Command, Output};

fn harness(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_quadshade-harness"))
        .args(args)
        .output()
        .expect("the harness runs")
}

fn temp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("quadshade-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Exit 1, exactly one line on stderr, containing every `needle`, no panic.
fn fails_with(out: &Output, needles: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "stderr: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    assert!(!err.contains("panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "'{n}' not in: {err}");
    }
}

const LIGHTING: &str = "light 0.4 0.5 1.0\nmodel blinn\nmaterial 0.1 0.6 0.3 20\n";

#[test]
fn malformed_obj_lines_are_named() {
    for (text, needle) in [
        ("v 0 0 0\nv 1 0 x\n", ":2:"),
        (
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
            ":4: face: vertex index 9 out of range",
        ),
        (
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n",
            ":4: face needs 3 corners",
        ),
        ("v nan 0 0\n", ":1: vertex: 'nan' is not finite"),
        ("v 0 0 0\n", "no faces"),
        (
            "v 0 0 0\nv 0.001 0 0\nv 0 0.001 0\nv 1e30 0 0\nf 1 2 3\nf 1 2 4\n",
            "vertex 3 (v line 4) lies so far out",
        ),
        (
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n",
            ":4: normal: zero vector",
        ),
    ] {
        let p = temp("bad.obj", text);
        let path = p.to_str().unwrap();
        let out = harness(&[
            "render",
            "--mesh",
            path,
            "--mode",
            "phong",
            "--out",
            "/tmp/x.png",
        ]);
        fails_with(&out, &[path, needle]);
    }
}

#[test]
fn malformed_tri_lines_are_named() {
    for (text, needle) in [
        (format!("{LIGHTING}tri 1 2 3\n"), ":4: tri needs 15 numbers"),
        (
            format!("{LIGHTING}tri 0 0 0 0 1 NaN 0 0 0 1 0 9 0 0 1\n"),
            ":4: tri: 'NaN' is not finite",
        ),
        (
            format!("{LIGHTING}tri 0 0 0 0 0 9 0 0 0 1 0 9 0 0 1\n"),
            ":4: tri normal: zero vector",
        ),
        (
            "tri 0 0 0 0 1 9 0 0 0 1 0 9 0 0 1\n".to_string(),
            ":1: tri before light",
        ),
        (format!("{LIGHTING}model toon\n"), ":4: model must be"),
        (
            "light 0.4 0.5 1.0\nmodel blinn\nmaterial 0.1 0.6 3 20\n".to_string(),
            ":3: material",
        ),
        ("bogus 1\n".to_string(), ":1: unknown keyword 'bogus'"),
    ] {
        let p = temp("bad.tri", &text);
        let path = p.to_str().unwrap();
        let out = harness(&[
            "render",
            "--tris",
            path,
            "--mode",
            "direct",
            "--out",
            "/tmp/x.png",
        ]);
        fails_with(&out, &[path, needle]);
    }
}

#[test]
fn bad_arguments_are_refused() {
    fails_with(
        &harness(&["render", "--scene", "teapot", "--out", "/tmp/x.png"]),
        &["unknown scene 'teapot'"],
    );
    fails_with(
        &harness(&[
            "render",
            "--scene",
            "torus",
            "--mode",
            "segments-13",
            "--out",
            "/tmp/x.png",
        ]),
        &["unknown mode 'segments-13'"],
    );
    fails_with(
        &harness(&[
            "render",
            "--scene",
            "torus",
            "--size",
            "0x10",
            "--out",
            "/tmp/x.png",
        ]),
        &["--size '0x10'"],
    );
    fails_with(
        &harness(&[
            "render",
            "--mesh",
            "/nonexistent.obj",
            "--out",
            "/tmp/x.png",
        ]),
        &["/nonexistent.obj"],
    );
    fails_with(&harness(&["ops", "--n", "0"]), &["--n 0"]);
}

#[test]
fn render_tris_writes_gray_and_alpha() {
    let p = temp(
        "one.tri",
        &format!("{LIGHTING}tri 4 4 0 0 1  60 8 0.5 -0.2 0.8  20 60 0.1 0.6 0.8\n"),
    );
    let out_png = p.with_extension("png");
    let out = harness(&[
        "render",
        "--tris",
        p.to_str().unwrap(),
        "--mode",
        "bisection-3",
        "--out",
        out_png.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let img = image::open(&out_png).unwrap().to_luma_alpha8();
    assert_eq!(img.dimensions(), (64, 64));
    let covered = img.pixels().filter(|p| p.0[1] == 255).count();
    assert!(covered > 1000 && covered < 64 * 64, "{covered}");
    assert!(img.pixels().all(|p| p.0[1] == 0 || p.0[1] == 255));
}

#[test]
fn report_works_for_an_obj_it_has_never_seen() {
    // A cube without normals: the harness computes them (creases kept).
    let cube =
        "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n\
                f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nf 1 5 8 4\n";
    let p = temp("cube.obj", cube);
    let dir = p.with_file_name("report");
    let out = harness(&[
        "report",
        "--mesh",
        p.to_str().unwrap(),
        "--size",
        "64x48",
        "--reps",
        "1",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("metrics.json")).unwrap()).unwrap();
    let scene = &json["scenes"][0];
    assert_eq!(scene["name"], "cube");
    assert_eq!(scene["triangles"], 12);
    assert_eq!(scene["coverage_mismatch"], 0);
    let methods = scene["methods"].as_array().unwrap();
    assert!(methods.iter().any(|m| m["method"] == "forward-diff"));
    // Flat faces: every smooth method is exact to the f64 Phong within 1 LSB.
    for m in methods {
        assert!(m["max_err"].as_f64().unwrap() <= 1.0, "{m}");
        assert!(m["ns_per_px"].as_f64().unwrap() > 0.0);
    }
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.contains("<svg") && html.contains("data:image/png;base64,"));
}
