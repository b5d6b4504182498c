//! Where an object stands in the world: a uniform scale, a rotation and a
//! translation, `p_world = R (s p) + t`, in `f32`, folded once per frame
//! into the fixed-point projection (no per-vertex float).

/// A model transform: uniform scale, then rotation, then translation.
/// Normals turn with the rotation alone.
///
/// ```
/// use quadshade::placement::Placement;
/// // Scale 2, a quarter turn about y, then up by 1: x goes to -z.
/// let p = Placement::IDENTITY.scaled(2.0).rotated_deg([0.0, 90.0, 0.0]).translated([0.0, 1.0, 0.0]);
/// let q = p.apply([1.0, 0.0, 0.0]);
/// assert!((q[0] - 0.0).abs() < 1e-6 && (q[1] - 1.0).abs() < 1e-6 && (q[2] + 2.0).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    /// Rows of the rotation.
    rotation: [[f32; 3]; 3],
    scale: f32,
    translation: [f32; 3],
}

impl Default for Placement {
    fn default() -> Self {
        Placement::IDENTITY
    }
}

fn mul3(a: [[f32; 3]; 3], b: [[f32; 3]; 3]) -> [[f32; 3]; 3] {
    core::array::from_fn(|i| core::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

impl Placement {
    /// No scale, no turn, no move.
    pub const IDENTITY: Placement = Placement {
        rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        scale: 1.0,
        translation: [0.0; 3],
    };

    /// The placement of these parts: the rows of a rotation, a uniform
    /// scale and a translation, as [`Placement::parts`] gives them (data
    /// made on a host for firmware to place its objects with the same
    /// bits). `None` unless every part is finite and the scale positive.
    #[must_use]
    pub fn from_parts(
        rotation: [[f32; 3]; 3],
        scale: f32,
        translation: [f32; 3],
    ) -> Option<Placement> {
        let p = Placement {
            rotation,
            scale,
            translation,
        };
        (scale > 0.0 && p.is_valid()).then_some(p)
    }

    /// The rows of the rotation, the scale and the translation.
    #[must_use]
    pub const fn parts(&self) -> ([[f32; 3]; 3], f32, [f32; 3]) {
        (self.rotation, self.scale, self.translation)
    }

    /// This placement, then a uniform scale by `s` about the origin.
    #[must_use]
    pub fn scaled(self, s: f32) -> Placement {
        Placement {
            scale: self.scale * s,
            translation: self.translation.map(|t| t * s),
            ..self
        }
    }

    /// This placement, then rotations about x, then y, then z, by the
    /// given degrees (right-handed).
    #[must_use]
    pub fn rotated_deg(self, degrees: [f32; 3]) -> Placement {
        let [x, y, z] = degrees.map(|d| d * (core::f32::consts::PI / 180.0));
        let (sx, cx) = (libm::sinf(x), libm::cosf(x));
        let (sy, cy) = (libm::sinf(y), libm::cosf(y));
        let (sz, cz) = (libm::sinf(z), libm::cosf(z));
        let rx = [[1.0, 0.0, 0.0], [0.0, cx, -sx], [0.0, sx, cx]];
        let ry = [[cy, 0.0, sy], [0.0, 1.0, 0.0], [-sy, 0.0, cy]];
        let rz = [[cz, -sz, 0.0], [sz, cz, 0.0], [0.0, 0.0, 1.0]];
        let turn = mul3(rz, mul3(ry, rx));
        let t = self.translation;
        Placement {
            rotation: mul3(turn, self.rotation),
            translation: core::array::from_fn(|i| (0..3).map(|k| turn[i][k] * t[k]).sum()),
            ..self
        }
    }

    /// This placement, then a move by `t`.
    #[must_use]
    pub fn translated(self, t: [f32; 3]) -> Placement {
        Placement {
            translation: core::array::from_fn(|i| self.translation[i] + t[i]),
            ..self
        }
    }

    /// A model point in the world.
    #[must_use]
    pub fn apply(&self, p: [f32; 3]) -> [f32; 3] {
        core::array::from_fn(|i| {
            (0..3)
                .map(|k| self.rotation[i][k] * self.scale * p[k])
                .sum::<f32>()
                + self.translation[i]
        })
    }

    /// The uniform scale.
    #[must_use]
    pub const fn scale(&self) -> f32 {
        self.scale
    }

    /// The rotation's rows.
    #[must_use]
    pub const fn rotation(&self) -> [[f32; 3]; 3] {
        self.rotation
    }

    /// A world row `r` (over `(p_world, 1)`) as a row over `(p_model, 1)`.
    #[must_use]
    pub fn pull_back(&self, r: [f32; 4]) -> [f32; 4] {
        core::array::from_fn(|k| {
            if k < 3 {
                (0..3).map(|j| r[j] * self.rotation[j][k]).sum::<f32>() * self.scale
            } else {
                r[3] + (0..3).map(|j| r[j] * self.translation[j]).sum::<f32>()
            }
        })
    }

    /// Whether every part is finite and the scale positive.
    #[must_use]
    pub fn is_valid(&self) -> bool {
        self.scale > 0.0
            && self.scale.is_finite()
            && self
                .rotation
                .iter()
                .flatten()
                .chain(&self.translation)
                .all(|c| c.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::Placement;

    fn close(a: [f32; 3], b: [f32; 3]) -> bool {
        a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-5)
    }

    #[test]
    fn rotations_go_x_then_y_then_z() {
        // x by 90: y -> z; then y by 90: z -> x; then z by 90: x -> y.
        let p = Placement::IDENTITY.rotated_deg([90.0, 90.0, 90.0]);
        assert!(close(p.apply([0.0, 1.0, 0.0]), [0.0, 1.0, 0.0]));
        let x_only = Placement::IDENTITY.rotated_deg([90.0, 0.0, 0.0]);
        assert!(close(x_only.apply([0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]));
    }

    #[test]
    fn a_row_pulled_back_gives_the_same_value() {
        let p = Placement::IDENTITY
            .scaled(0.7)
            .rotated_deg([10.0, 35.0, -20.0])
            .translated([0.3, -1.0, 2.0]);
        let r = [0.2, -1.5, 0.8, 3.0];
        for q in [[0.0, 0.0, 0.0], [1.0, -2.0, 0.5], [-0.3, 0.9, 4.0]] {
            let w = p.apply(q);
            let direct = r[0] * w[0] + r[1] * w[1] + r[2] * w[2] + r[3];
            let b = p.pull_back(r);
            let pulled = b[0] * q[0] + b[1] * q[1] + b[2] * q[2] + b[3];
            assert!((direct - pulled).abs() < 1e-4, "{direct} {pulled}");
        }
        assert!(p.is_valid());
        assert!(!Placement::IDENTITY.scaled(0.0).is_valid());
        assert!(!Placement::IDENTITY
            .translated([f32::NAN, 0.0, 0.0])
            .is_valid());
    }
}
