//! The tri format: screen-space test vectors for exact host-side checks.
//!
//! ```text
//! # comment
//! light 0.4 0.5 1.0          # direction towards the light, normalised on read
//! model blinn                # or phong
//! material 0.1 0.7 0.5 20    # ka kd ks shininess
//! tri x0 y0 nx0 ny0 nz0  x1 y1 nx1 ny1 nz1  x2 y2 nx2 ny2 nz2
//! ```
//!
//! x right, y down, in pixels; normals in the same frame, z towards the
//! viewer, V = (0, 0, 1); normals are normalised on read. `light`, `model`
//! and `material` apply to the triangles after them; all three must come
//! before the first `tri`.

use crate::obj::{numbers, statements, ParseError};
use crate::reference::{normalise, Lighting, Model, ScreenTri};

/// A parsed tri file.
#[derive(Debug, Clone)]
pub struct TriFile {
    /// The lighting (the last `light`, `model`, `material` lines).
    pub lighting: Lighting,
    /// The triangles.
    pub tris: Vec<ScreenTri>,
}

fn unit(v: [f64; 3], what: &str) -> Result<[f64; 3], String> {
    let n = normalise(v);
    if n == [0.0; 3] {
        Err(format!("{what}: zero vector"))
    } else {
        Ok(n)
    }
}

/// Parses tri text; `file` names it in errors.
///
/// # Errors
/// The first bad line, with its number: unknown keywords, wrong counts,
/// non-numbers, NaN or infinity, zero normals, coefficients outside [0, 1],
/// shininess outside [0, 10000], a `tri` before the lighting is complete.
pub fn parse(text: &str, file: &str) -> Result<TriFile, ParseError> {
    let (mut light, mut model, mut material) = (None, None, None);
    let mut tris = Vec::new();
    for (n, tag, rest) in statements(text) {
        let at = |message: String| ParseError::at(file, n, message);
        let rest = rest.as_slice();
        match tag {
            "light" => {
                light = Some(
                    unit(numbers::<f64, 3>(rest, "light", true).map_err(at)?, "light")
                        .map_err(at)?,
                )
            }
            "model" => {
                model = Some(match rest {
                    ["blinn"] => Model::Blinn,
                    ["phong"] => Model::Phong,
                    _ => {
                        return Err(at(format!(
                            "model must be 'blinn' or 'phong', found '{}'",
                            rest.join(" ")
                        )))
                    }
                });
            }
            "material" => {
                let m = numbers::<f64, 4>(rest, "material", true).map_err(at)?;
                if m[..3].iter().any(|k| !(0.0..=1.0).contains(k)) {
                    return Err(at("material: ka, kd, ks must be in [0, 1]".to_string()));
                }
                if !(0.0..=10000.0).contains(&m[3]) {
                    return Err(at("material: shininess must be in [0, 10000]".to_string()));
                }
                material = Some(m);
            }
            "tri" => {
                let v = numbers::<f64, 15>(rest, "tri", true).map_err(at)?;
                let mut t = ScreenTri {
                    p: [[0.0; 2]; 3],
                    n: [[0.0; 3]; 3],
                };
                for k in 0..3 {
                    let c = &v[5 * k..5 * k + 5];
                    t.p[k] = [c[0], c[1]];
                    t.n[k] = unit([c[2], c[3], c[4]], "tri normal").map_err(at)?;
                }
                if light.is_none() || model.is_none() || material.is_none() {
                    return Err(at("tri before light, model and material".to_string()));
                }
                tris.push(t);
            }
            other => return Err(at(format!("unknown keyword '{other}'"))),
        }
    }
    let (Some(light), Some(model), Some(m)) = (light, model, material) else {
        return Err(ParseError::at(
            file,
            0,
            "needs light, model and material lines".to_string(),
        ));
    };
    Ok(TriFile {
        lighting: Lighting {
            light,
            model,
            ka: m[0],
            kd: m[1],
            ks: m[2],
            shininess: m[3],
        },
        tris,
    })
}

/// Reads a tri file.
///
/// # Errors
/// I/O or parse errors, naming the file.
pub fn load(path: &str) -> Result<TriFile, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    parse(&text, path).map_err(|e| e.to_string())
}
