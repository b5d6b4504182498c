//! Lighting at a point, formula (1), in fixed point.
//!
//! `I = ka + kd max(0, N.L) + ks max(0, c)^n`, the specular term only where
//! `N.L > 0`, with `c = N.H` (Blinn, `H` once per frame) or `c = R.V`
//! (Phong, `R.V = 2 (N.L) N_z - L_z` for the viewer at `V = (0, 0, 1)`).
//! Vectors are in the screen frame: x right, y down, z towards the viewer.
//!
//! # Accuracy against f64
//!
//! - directions are unit vectors in Q4.28 ([`crate::vector`]), each
//!   component within 2^-27 of the f64 unit vector;
//! - a dot product of two of them is then within `eps = 2^-24` of f64
//!   (three products of two errors each, plus truncation);
//! - `c^n` amplifies that: `|d(c^n)| <= n c^(n-1) eps <= n eps`, and the
//!   repeated squaring truncates at most `2 log2(n) + 2` times by 2^-28;
//! - the sum is rounded once to Q16.16 LSB units (2^-17 LSB).
//!
//! So `|I - I_f64| <= 255 ((kd + ks n) 2^-24 + ks (2 log2 n + 2) 2^-28) +
//! 2^-16` LSB: below 0.003 LSB for `n <= 200`, below 0.016 LSB at
//! `n = 1000`; node intensities are effectively exact at 8-bit output.
//! `tests/lighting_reference.rs` checks this bound on random cases.
//!
//! No float runs here once a [`Material`] exists (its constructor converts
//! from `f32` once), so this runs on FPU-less cores with the same bits.

mod lights;
mod material;

pub use lights::{grey_level, Light, Lights, Lit, Tint};
pub use material::{Layer, Material, MaterialBuilder, ReflectionModel, MAX_SHININESS};

use crate::intensity::{Intensity, FRAC_BITS};
use crate::num::mul_full;
use crate::vector::{Vec3q, VEC_FRAC, VEC_ONE};

/// `c^n` for `c` in [0, 1] Q4.28, by repeated squaring.
#[must_use]
pub fn power(c: i32, n: u16) -> i32 {
    // Both factors stay in [0, 1] Q4.28: every product fits in 56 bits.
    let mut base = c.clamp(0, VEC_ONE);
    let mut acc = VEC_ONE;
    let mut e = n;
    while e > 0 {
        if e & 1 == 1 {
            acc = (mul_full(acc, base) >> VEC_FRAC) as i32;
        }
        e >>= 1;
        if e > 0 {
            base = (mul_full(base, base) >> VEC_FRAC) as i32;
        }
    }
    acc
}

/// How far, Q4.28, every normal of a dark triangle faces away
/// ([`Lighting::is_dark_across`]): 2^-10, far above the 2^-20 steps of the
/// interpolated normals.
pub const DARK_MARGIN: i32 = VEC_ONE >> 10;

/// A Q4.28 sum of `[0, 3]` (`|i| < 2^31`) in Q16.16 LSB units: times
/// 255, shifted right by 12, rounded.
#[inline(always)]
fn to_raw(i: i64) -> i32 {
    #[cfg(thumb_v6m)]
    {
        to_raw_halves(i)
    }
    #[cfg(not(thumb_v6m))]
    {
        let shift = VEC_FRAC - FRAC_BITS;
        ((i * 255 + (1 << (shift - 1))) >> shift) as i32
    }
}

/// [`to_raw`] in two 32-bit parts, for ARMv6-M, where a 64-bit multiply
/// (which LLVM makes of `(i << 8) - i` too) is a library call: with `i = q
/// 2^12 + f`, `f` in `[0, 2^12)`, `(i 255 + 2^11) >> 12 = q 255 + (f 255 +
/// 2^11) >> 12` exactly.
#[cfg(any(thumb_v6m, test))]
#[inline(always)]
fn to_raw_halves(i: i64) -> i32 {
    let shift = VEC_FRAC - FRAC_BITS;
    let i = i as i32;
    let (q, f) = (i >> shift, i & ((1 << shift) - 1));
    q * 255 + ((f * 255 + (1 << (shift - 1))) >> shift)
}

/// The most directional lights one [`Lighting`] sums.
pub const MAX_LIGHTS: usize = 2;

/// One light of a [`Lighting`]: its direction and half vector (unit,
/// screen frame) and the material's diffuse and specular coefficients
/// scaled by its level (Q4.28).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LightTerm {
    /// Towards the light.
    pub light: Vec3q,
    /// The half vector of the light and the viewer.
    pub half: Vec3q,
    /// `kd` times the light's level.
    pub kd: i32,
    /// `ks` times the light's level.
    pub ks: i32,
    /// The light's level, Q4.28 in [0, 1].
    level: i32,
}

impl LightTerm {
    const NONE: LightTerm = LightTerm {
        light: Vec3q::ZERO,
        half: Vec3q::ZERO,
        kd: 0,
        ks: 0,
        level: 0,
    };

    /// The term of a light towards `light` at `level` on `material`.
    fn new(light: Vec3q, level: i32, material: &Material) -> Option<LightTerm> {
        let light = light.normalised()?;
        let half = light
            .saturating_add(Vec3q([0, 0, VEC_ONE]))
            .normalised()
            // L = -V: no half vector; N.H is then taken as 0.
            .unwrap_or(Vec3q::ZERO);
        Some(LightTerm {
            light,
            half,
            kd: scaled(material.kd, level),
            ks: scaled(material.ks, level),
            level,
        })
    }
}

/// `k level`, both Q4.28 in [0, 1]: exactly `k` at level 1.
fn scaled(k: i32, level: i32) -> i32 {
    (mul_full(k, level) >> VEC_FRAC) as i32
}

/// One frame's lighting: formula (1) summed over up to [`MAX_LIGHTS`]
/// grey directional lights, each at its own level, and an ambient level,
/// on one material.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Lighting {
    terms: [LightTerm; MAX_LIGHTS],
    count: u8,
    /// `ka` times the ambient level.
    ambient: i32,
    /// The ambient level, Q4.28 in [0, 1].
    ambient_level: i32,
    model: ReflectionModel,
    material: Material,
}

/// The bound of the module docs, raw Q16.16 (2^-16 LSB), rounded up:
/// `255 ((kd + ks n) 2^-24 + ks (2 log2 n + 2) 2^-28) + 2^-16` LSB, each
/// light's `kd` and `ks` at its level and rounded up to 1/256, summed over
/// the lights (the sum is rounded once). `log2 n` is taken as `n`'s bit
/// length, at least it. In `u32`: no 64-bit multiply, a library call on
/// ARMv6-M.
// The sum of `arithmetic_error_of` fits `u32` for every lighting.
const _: () = assert!((MAX_LIGHTS as u64) * 255 * (256 + 256 * MAX_SHININESS as u64) < 1 << 32);

fn arithmetic_error_of(terms: &[LightTerm], shininess: u16) -> i32 {
    let n = u32::from(shininess);
    let log2 = u32::BITS - n.leading_zeros();
    let q8 = |k: i32| (k.max(0) as u32).div_ceil(1 << (VEC_FRAC - 8));
    let (first, second) = terms.iter().fold((0u32, 0u32), |(f, g), t| {
        let (kd, ks) = (q8(t.kd), q8(t.ks));
        (f + 255 * (kd + ks * n), g + 255 * ks * (2 * log2 + 2))
    });
    // 2^-24 LSB is 2^-8 raw, 2^-28 LSB 2^-12 raw; kd and ks in 1/256.
    (first.div_ceil(1 << 16) + second.div_ceil(1 << 20) + 1) as i32
}

impl Lighting {
    /// Lighting by one directional light towards `light` (screen frame,
    /// any length) at level 1, under ambient level 1. `None` for a zero
    /// direction.
    #[must_use]
    pub fn new(light: Vec3q, model: ReflectionModel, material: Material) -> Option<Lighting> {
        let mut terms = [LightTerm::NONE; MAX_LIGHTS];
        terms[0] = LightTerm::new(light, VEC_ONE, &material)?;
        Some(Lighting {
            terms,
            count: 1,
            ambient: material.ka,
            ambient_level: VEC_ONE,
            model,
            material,
        })
    }

    /// How far [`Lighting::intensity`] may be from formula (1) in f64 at
    /// the same unit normal, raw Q16.16 (2^-16 LSB), rounded up: the bound
    /// of the module docs for this material and these lights (about
    /// 1/250 LSB at shininess 100, 0.15 LSB at 10,000).
    #[must_use]
    pub fn arithmetic_error(&self) -> i32 {
        arithmetic_error_of(self.terms(), self.material.shininess())
    }

    /// The same lighting with the first light at `level` (Q4.28, clamped
    /// to [0, 1]).
    #[must_use]
    pub fn with_level(mut self, level: i32) -> Lighting {
        let t = &mut self.terms[0];
        t.level = level.clamp(0, VEC_ONE);
        t.kd = scaled(self.material.kd, t.level);
        t.ks = scaled(self.material.ks, t.level);
        self
    }

    /// The same lighting and one more light towards `light` (screen
    /// frame) at `level` (Q4.28, clamped to [0, 1]). `None` for a zero
    /// direction or a lighting of [`MAX_LIGHTS`] lights already.
    #[must_use]
    pub fn with_light(mut self, light: Vec3q, level: i32) -> Option<Lighting> {
        let slot = self.terms.get_mut(usize::from(self.count))?;
        *slot = LightTerm::new(light, level.clamp(0, VEC_ONE), &self.material)?;
        self.count += 1;
        Some(self)
    }

    /// The same lighting under ambient level `level` (Q4.28, clamped to
    /// [0, 1]).
    #[must_use]
    pub fn with_ambient(mut self, level: i32) -> Lighting {
        self.ambient_level = level.clamp(0, VEC_ONE);
        self.ambient = scaled(self.material.ka, self.ambient_level);
        self
    }

    /// The same lights and model with another material (another layer of
    /// the same frame).
    #[must_use]
    pub fn with_material(self, material: Material) -> Lighting {
        let mut terms = self.terms;
        for t in &mut terms[..usize::from(self.count)] {
            t.kd = scaled(material.kd, t.level);
            t.ks = scaled(material.ks, t.level);
        }
        Lighting {
            terms,
            ambient: scaled(material.ka, self.ambient_level),
            material,
            ..self
        }
    }

    /// The lights.
    #[must_use]
    pub fn terms(&self) -> &[LightTerm] {
        &self.terms[..usize::from(self.count)]
    }

    /// The material.
    #[must_use]
    pub const fn material(&self) -> &Material {
        &self.material
    }

    /// The first light's unit direction and half vector, screen frame.
    #[must_use]
    pub const fn directions(&self) -> (Vec3q, Vec3q) {
        (self.terms[0].light, self.terms[0].half)
    }

    /// The reflection model.
    #[must_use]
    pub const fn model(&self) -> ReflectionModel {
        self.model
    }

    /// Formula (1) at the unit normal `n`. A zero normal (no direction)
    /// gets the ambient term only.
    #[must_use]
    pub fn intensity(&self, n: Vec3q) -> Intensity {
        // The first light unrolled: one light pays no loop.
        let mut i = i64::from(self.ambient) + self.term_at(&self.terms[0], n);
        for t in &self.terms[1..usize::from(self.count)] {
            i += self.term_at(t, n);
        }
        Intensity::from_bits(to_raw(i))
    }

    /// Light `t`'s diffuse and specular terms at the unit normal `n`,
    /// Q4.28.
    #[inline(always)]
    fn term_at(&self, t: &LightTerm, n: Vec3q) -> i64 {
        let nl = n.dot(t.light);
        if nl <= 0 {
            return 0;
        }
        let mut i = mul_full(t.kd, nl) >> VEC_FRAC;
        // Without a specular term (a diffuse layer) the highlight adds 0.
        if t.ks == 0 {
            return i;
        }
        let shininess = self.material.shininess;
        let c = match self.model {
            ReflectionModel::Blinn => n.dot(t.half),
            ReflectionModel::Phong => {
                // N.L <= 1 and |N_z| <= 1: 2 N.L fits `i32`.
                let two_nl_nz = mul_full(2 * nl, n.0[2]) >> VEC_FRAC;
                (two_nl_nz - i64::from(t.light.0[2])) as i32
            }
        };
        if c > 0 || shininess == 0 {
            i += mul_full(t.ks, power(c, shininess)) >> VEC_FRAC;
        }
        i
    }

    /// Whether formula (1) is 0 at every normal between `normals`: at
    /// their normalised convex combinations, which is what every surface
    /// of a triangle is built from (its midpoints, its Phong planes, the
    /// pieces of a split). True only without an ambient term, when every
    /// normal faces away from the light, or (Blinn, no diffuse term,
    /// `n > 0`) away from the half vector, by at least [`DARK_MARGIN`]:
    /// a dot product is linear in the normal, so the combinations face
    /// away too, and the margin covers the rounding of the interpolated
    /// normals. An additive layer skips such triangles
    /// ([`crate::render::ColourMap::keeps_below_at_zero`]).
    ///
    /// ```
    /// use quadshade::light::{Lighting, Material, ReflectionModel};
    /// use quadshade::vector::{Vec3q, VEC_ONE};
    /// let shiny = Material::new(0.1, 0.6, 0.4, 30.0, [255; 3]).unwrap();
    /// let towards_z = Vec3q([0, 0, VEC_ONE]);
    /// let lit = Lighting::new(towards_z, ReflectionModel::Blinn, shiny.specular_part()).unwrap();
    /// let away = [Vec3q([0, 0, -VEC_ONE]), Vec3q([VEC_ONE, 0, -VEC_ONE]), Vec3q([0, VEC_ONE, -VEC_ONE])];
    /// assert!(lit.is_dark_across(&away.map(|n| n.normalised().unwrap())));
    /// assert!(!lit.is_dark_across(&[towards_z; 3]));
    /// // With an ambient term nothing is dark.
    /// let ambient = Lighting::new(towards_z, ReflectionModel::Blinn, shiny).unwrap();
    /// assert!(!ambient.is_dark_across(&away.map(|n| n.normalised().unwrap())));
    /// ```
    #[must_use]
    pub fn is_dark_across(&self, normals: &[Vec3q; 3]) -> bool {
        if self.ambient != 0 {
            return false;
        }
        let away = |d: Vec3q| normals.iter().all(|n| n.dot(d) <= -DARK_MARGIN);
        let blinn = self.material.shininess > 0 && self.model == ReflectionModel::Blinn;
        self.terms()
            .iter()
            .all(|t| away(t.light) || (t.kd == 0 && blinn && away(t.half)))
    }

    /// Whether the specular term alone (no ambient, no diffuse term, Blinn,
    /// `n > 0`) stays at most `limit` at every normal between `normals`:
    /// at a normalised convex combination `m` of unit normals, `N.H <=
    /// max(n_i.H) / |m|` and `|m|^2 >= min(n_i.n_j)`, so `N.H <= c =
    /// max(n_i.H) / min(n_i.n_j)` (as `|m| <= 1`); true when `ks c^n` is at
    /// most `limit`. The corners must be within 60 degrees of each other.
    #[must_use]
    pub fn is_faint_across(&self, normals: &[Vec3q; 3], limit: Intensity) -> bool {
        let m = &self.material;
        let diffuse = self.terms().iter().any(|t| t.kd != 0);
        if self.ambient != 0 || diffuse || m.shininess == 0 || self.model != ReflectionModel::Blinn
        {
            return false;
        }
        let [a, b, c] = normals;
        let spread = a.dot(*b).min(b.dot(*c)).min(c.dot(*a));
        // The sum of every light's bound.
        let mut s = 0i64;
        for t in self.terms() {
            let c_max = normals.iter().map(|n| n.dot(t.half)).max().unwrap_or(0);
            if c_max <= 0 {
                continue;
            }
            if spread < VEC_ONE / 2 {
                return false;
            }
            // Rounded up: a bound.
            let bound =
                ((i64::from(c_max) << VEC_FRAC) + i64::from(spread) - 1) / i64::from(spread);
            let bound = bound.min(i64::from(VEC_ONE)) as i32;
            s += mul_full(t.ks, power(bound, m.shininess)) >> VEC_FRAC;
        }
        let shift = VEC_FRAC - FRAC_BITS;
        // Rounded up too, into Q16.16 LSB units.
        let lsb = (s * 255 + (1 << shift) - 1) >> shift;
        lsb <= i64::from(limit.to_bits())
    }

    /// The intensity at an edge midpoint: the normal is the normalised sum
    /// of the two vertex normals (docs/method.md section 2).
    #[must_use]
    pub fn midpoint_intensity(&self, a: Vec3q, b: Vec3q) -> Intensity {
        self.intensity(a.saturating_add(b).normalised().unwrap_or(Vec3q::ZERO))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_raw_intensity_in_halves_is_the_product() {
        let shift = VEC_FRAC - FRAC_BITS;
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let edges = [
            0i64,
            1,
            4095,
            4096,
            4097,
            (3 << 28) - 1,
            3 << 28,
            -1,
            -4096,
            -(3 << 28),
        ];
        let random = (0..100_000).map(|_| {
            let x = crate::num::xorshift::xorshift64(&mut seed);
            (x % (3 << 29)) as i64 - (3 << 28)
        });
        for i in edges.into_iter().chain(random) {
            let product = ((i * 255 + (1 << (shift - 1))) >> shift) as i32;
            assert_eq!(to_raw_halves(i), product, "{i}");
            assert_eq!(to_raw(i), product, "{i}");
        }
    }
}
