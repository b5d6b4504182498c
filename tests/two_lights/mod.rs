//! The scene file of two lit objects that several tests draw: a red
//! icosphere and a blue torus under a blue-tinted ambient and the lights
//! each test gives.

use std::path::PathBuf;

/// Writes the scene under `lights` (the JSON array's items) to
/// `NAME.json` in a directory of its own; the directory and the file's
/// path.
pub fn write(name: &str, lights: &str) -> (PathBuf, String) {
    let dir = std::env::temp_dir().join(format!("quadshade-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{name}.json"));
    let scene = format!(
        r#"{{"camera": {{"eye": [0, 0.6, 3.6]}}, "ambient": [0.06, 0.06, 0.12],
            "lights": [{lights}],
            "objects": [
              {{"mesh": "builtin:icosphere-3", "scale": 0.7, "translate": [-0.6, 0, 0],
               "material": {{"colour": [0.9, 0.2, 0.1], "kd": 0.6, "ks": 0.3, "shininess": 40}}}},
              {{"mesh": "builtin:torus", "scale": 0.5, "rotate_deg": [70, 0, 0], "translate": [0.6, 0, -0.4],
               "material": {{"colour": [0.2, 0.6, 0.9], "kd": 0.5, "ks": 0.4, "shininess": 30}}}}]}}"#
    );
    std::fs::write(&path, scene).unwrap();
    (dir, path.to_string_lossy().to_string())
}
