//! The f64 truths, written once: lighting (formula (1)), the six-node
//! quadric evaluated exactly, per-pixel Phong, and coverage by the top-left
//! rule.
//!
//! Conventions are those of the tri format and of the core: x right, y
//! down, normals in the same frame with z towards the viewer, V = (0, 0, 1),
//! intensities in [0, 1] (one output LSB is 1/255).

/// A 3-vector.
pub type Vec3 = [f64; 3];

/// `a . b`.
#[must_use]
pub fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a / |a|`, or zero for a zero vector.
#[must_use]
pub fn normalise(a: Vec3) -> Vec3 {
    let len = dot(a, a).sqrt();
    if len > 0.0 {
        [a[0] / len, a[1] / len, a[2] / len]
    } else {
        [0.0; 3]
    }
}

/// The reflection model of formula (1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Model {
    /// `N . H`, H the half vector of L and V.
    Blinn,
    /// `R . V`, R the reflection of L about N.
    Phong,
}

/// One directional light, the viewer at infinity, one material.
#[derive(Clone, Copy, Debug)]
pub struct Lighting {
    /// Unit direction towards the light.
    pub light: Vec3,
    /// Reflection model.
    pub model: Model,
    /// Ambient coefficient.
    pub ka: f64,
    /// Diffuse coefficient.
    pub kd: f64,
    /// Specular coefficient.
    pub ks: f64,
    /// Specular exponent.
    pub shininess: f64,
}

impl Lighting {
    /// Formula (1) at a unit normal: `ka + kd max(0, N.L) + ks max(0, N.H)^n`,
    /// the specular term only where `N.L > 0`. Not clamped.
    #[must_use]
    pub fn intensity(&self, n: Vec3) -> f64 {
        let v = [0.0, 0.0, 1.0];
        let nl = dot(n, self.light);
        let mut i = self.ka + self.kd * nl.max(0.0);
        if nl > 0.0 {
            let c = match self.model {
                Model::Blinn => {
                    let h = normalise([self.light[0], self.light[1], self.light[2] + 1.0]);
                    dot(n, h)
                }
                Model::Phong => {
                    let r = [
                        2.0 * nl * n[0] - self.light[0],
                        2.0 * nl * n[1] - self.light[1],
                        2.0 * nl * n[2] - self.light[2],
                    ];
                    dot(r, v)
                }
            };
            i += self.ks * c.max(0.0).powf(self.shininess);
        }
        i
    }
}

/// A screen-space triangle: positions in pixels and unit vertex normals.
#[derive(Clone, Copy, Debug)]
pub struct ScreenTri {
    /// Positions, pixels.
    pub p: [[f64; 2]; 3],
    /// Vertex normals.
    pub n: [Vec3; 3],
}

/// Barycentric weights of `q`; `None` for a zero-area triangle.
#[must_use]
pub fn barycentric(p: &[[f64; 2]; 3], q: [f64; 2]) -> Option<[f64; 3]> {
    let edge =
        |a: [f64; 2], b: [f64; 2]| (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
    let s = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
    if s == 0.0 {
        return None;
    }
    Some([
        edge(p[1], p[2]) / s,
        edge(p[2], p[0]) / s,
        edge(p[0], p[1]) / s,
    ])
}

/// The six-node quadric (P2 element) at `q`, from vertex values and
/// midpoint values (edges 01, 12, 20).
#[must_use]
pub fn quadric_value(
    p: &[[f64; 2]; 3],
    vertex: [f64; 3],
    midpoint: [f64; 3],
    q: [f64; 2],
) -> Option<f64> {
    let w = barycentric(p, q)?;
    let mut i = 0.0;
    for k in 0..3 {
        i += vertex[k] * w[k] * (2.0 * w[k] - 1.0) + 4.0 * midpoint[k] * w[k] * w[(k + 1) % 3];
    }
    Some(i)
}

/// The six node intensities of a triangle (midpoint normal = normalised
/// sum of its vertex normals).
#[must_use]
pub fn node_intensities(t: &ScreenTri, l: &Lighting) -> ([f64; 3], [f64; 3]) {
    let vertex = [0, 1, 2].map(|k| l.intensity(t.n[k]));
    let midpoint = [0, 1, 2].map(|k| {
        let (a, b) = (t.n[k], t.n[(k + 1) % 3]);
        l.intensity(normalise([a[0] + b[0], a[1] + b[1], a[2] + b[2]]))
    });
    (vertex, midpoint)
}

/// Per-pixel Phong at `q`: the normal interpolated in screen space,
/// normalised, lit.
#[must_use]
pub fn phong_value(t: &ScreenTri, l: &Lighting, q: [f64; 2]) -> Option<f64> {
    let w = barycentric(&t.p, q)?;
    let n: Vec3 = core::array::from_fn(|c| w[0] * t.n[0][c] + w[1] * t.n[1][c] + w[2] * t.n[2][c]);
    Some(l.intensity(normalise(n)))
}

/// Gouraud at `q`: vertex intensities interpolated linearly.
#[must_use]
pub fn gouraud_value(t: &ScreenTri, l: &Lighting, q: [f64; 2]) -> Option<f64> {
    let w = barycentric(&t.p, q)?;
    let (vertex, _) = node_intensities(t, l);
    Some(w[0] * vertex[0] + w[1] * vertex[1] + w[2] * vertex[2])
}

/// True when the sample `q` is covered by the triangle under the top-left
/// rule, in either winding.
#[must_use]
pub fn covers(p: &[[f64; 2]; 3], q: [f64; 2]) -> bool {
    let s = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
    if s == 0.0 || !s.is_finite() {
        return false;
    }
    let sign = s.signum();
    (0..3).all(|k| {
        let (a, b) = (p[k], p[(k + 1) % 3]);
        // Edge a->b with the winding made positive inside.
        let (dx, dy) = (sign * (b[0] - a[0]), sign * (b[1] - a[1]));
        let e = dx * (q[1] - a[1]) - dy * (q[0] - a[0]);
        e > 0.0 || (e == 0.0 && is_top_left(dx, dy))
    })
}

/// The top-left test for an edge direction `(dx, dy)` of a triangle wound
/// so that its interior is where `dx (y - ay) - dy (x - ax) > 0`; with y
/// down that is clockwise on screen. A top edge runs right (`dy = 0`,
/// `dx > 0`, interior below); a left edge runs up (`dy < 0`).
#[must_use]
pub fn is_top_left(dx: f64, dy: f64) -> bool {
    (dy == 0.0 && dx > 0.0) || dy < 0.0
}
