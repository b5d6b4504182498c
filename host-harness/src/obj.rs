//! A small Wavefront OBJ reader: `v`, `vn` and `f` (any of `i`, `i/t`,
//! `i//n`, `i/t/n`, negative indices relative to the end), polygons fanned
//! into triangles; other statements are ignored. Every error names the
//! file and the line.
//!
//! Written here rather than taken from `tobj` so that a malformed line is
//! reported with its number, as the harness promises.

use crate::fixed_hash::FixedHashMap;
use std::fmt;

/// A parsed OBJ: positions, optional normals, triangles of
/// (position, normal) index pairs.
#[derive(Debug, Default, Clone)]
pub struct Obj {
    /// `v` lines.
    pub positions: Vec<[f32; 3]>,
    /// `vn` lines.
    pub normals: Vec<[f32; 3]>,
    /// Corners: (position index, normal index if given).
    pub triangles: Vec<[Corner; 3]>,
}

/// An error at a line of a named file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    /// File name as given.
    pub file: String,
    /// 1-based line number (0: the file as a whole).
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}: {}", self.file, self.message)
        } else {
            write!(f, "{}:{}: {}", self.file, self.line, self.message)
        }
    }
}

impl std::error::Error for ParseError {}

impl ParseError {
    /// An error at line `line` (1-based; 0 for the file as a whole).
    #[must_use]
    pub fn at(file: &str, line: usize, message: String) -> ParseError {
        ParseError {
            file: file.to_string(),
            line,
            message,
        }
    }
}

/// The statements of a line-oriented text file: for every line with
/// content, its 1-based number, its first word and the rest, with `#`
/// comments and blank lines dropped. Both readers use it.
pub(crate) fn statements(text: &str) -> impl Iterator<Item = (usize, &str, Vec<&str>)> {
    text.lines().enumerate().filter_map(|(n, raw)| {
        let line = raw.split('#').next().unwrap_or("").trim();
        let mut parts = line.split_whitespace();
        let tag = parts.next()?;
        Some((n + 1, tag, parts.collect()))
    })
}

/// A float type the readers parse.
pub(crate) trait Float: std::str::FromStr + Copy + Default {
    fn is_finite_value(self) -> bool;
}

impl Float for f32 {
    fn is_finite_value(self) -> bool {
        self.is_finite()
    }
}

impl Float for f64 {
    fn is_finite_value(self) -> bool {
        self.is_finite()
    }
}

/// The first `N` fields of a line as finite numbers, each parsed straight
/// into `T` (no double rounding); with `exact`, the line must have exactly
/// `N`.
pub(crate) fn numbers<T: Float, const N: usize>(
    parts: &[&str],
    what: &str,
    exact: bool,
) -> Result<[T; N], String> {
    if parts.len() < N || (exact && parts.len() != N) {
        return Err(format!("{what} needs {N} numbers, found {}", parts.len()));
    }
    let mut out = [T::default(); N];
    for (o, p) in out.iter_mut().zip(parts) {
        let x: T = p
            .parse()
            .map_err(|_| format!("{what}: '{p}' is not a number"))?;
        if !x.is_finite_value() {
            return Err(format!("{what}: '{p}' is not finite"));
        }
        *o = x;
    }
    Ok(out)
}

fn vec3(parts: &[&str], what: &str) -> Result<[f32; 3], String> {
    numbers::<f32, 3>(parts, what, false)
}

fn index(token: &str, count: usize, what: &str) -> Result<usize, String> {
    let i: i64 = token
        .parse()
        .map_err(|_| format!("face: '{token}' is not a {what} index"))?;
    let resolved = if i < 0 { count as i64 + i } else { i - 1 };
    if i == 0 || resolved < 0 || resolved >= count as i64 {
        return Err(format!(
            "face: {what} index {i} out of range (have {count})"
        ));
    }
    Ok(resolved as usize)
}

/// Parses OBJ text; `file` names it in errors.
///
/// # Errors
/// The first malformed line, with its number.
pub fn parse(text: &str, file: &str) -> Result<Obj, ParseError> {
    let mut obj = Obj::default();
    for (n, tag, rest) in statements(text) {
        let at = |message: String| ParseError::at(file, n, message);
        match tag {
            "v" => obj.positions.push(vec3(&rest, "vertex").map_err(at)?),
            "vn" => {
                let n = vec3(&rest, "normal").map_err(at)?;
                if n == [0.0; 3] {
                    return Err(at("normal: zero vector".to_string()));
                }
                obj.normals.push(n);
            }
            "f" => {
                if rest.len() < 3 {
                    return Err(at(format!("face needs 3 corners, found {}", rest.len())));
                }
                let mut corners = Vec::with_capacity(rest.len());
                for c in &rest {
                    let mut fields = c.split('/');
                    let p = index(fields.next().unwrap_or(""), obj.positions.len(), "vertex")
                        .map_err(at)?;
                    let _texture = fields.next();
                    let normal = match fields.next() {
                        Some(t) if !t.is_empty() => {
                            Some(index(t, obj.normals.len(), "normal").map_err(at)?)
                        }
                        _ => None,
                    };
                    corners.push((p, normal));
                }
                for k in 1..corners.len() - 1 {
                    obj.triangles.push([corners[0], corners[k], corners[k + 1]]);
                }
            }
            _ => {}
        }
    }
    if obj.triangles.is_empty() {
        return Err(ParseError::at(file, 0, "no faces".to_string()));
    }
    Ok(obj)
}

/// A face corner: position index and normal index if given.
pub type Corner = (usize, Option<usize>);

/// Unique corners as vertices: the corners, and each triangle as vertex
/// indices.
pub(crate) fn unify(obj: &Obj) -> (Vec<Corner>, Vec<[usize; 3]>) {
    let mut ids: FixedHashMap<Corner, usize> = FixedHashMap::default();
    let mut corners = Vec::new();
    let tris = obj
        .triangles
        .iter()
        .map(|t| {
            t.map(|c| {
                *ids.entry(c).or_insert_with(|| {
                    corners.push(c);
                    corners.len() - 1
                })
            })
        })
        .collect();
    (corners, tris)
}
