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

use crate::intensity::{Intensity, FRAC_BITS};
use crate::num::mul_full;
use crate::vector::{Vec3q, VEC_FRAC, VEC_ONE};

/// The reflection model of the specular term.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ReflectionModel {
    /// `N . H`, H the half vector of L and V.
    Blinn,
    /// `R . V`, R the reflection of L about N.
    Phong,
}

/// Why a material was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MaterialError {
    /// A coefficient is NaN or outside [0, 1].
    Coefficient,
    /// The shininess is NaN or outside [0, 10000].
    Shininess,
}

/// Largest accepted specular exponent.
pub const MAX_SHININESS: u16 = 10_000;

/// A material: ambient, diffuse, specular coefficients (each Q4.28 in
/// [0, 1]), an integer specular exponent, and an RGB colour that the light
/// intensity scales.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Material {
    ka: i32,
    kd: i32,
    ks: i32,
    shininess: u16,
    /// Colour at full intensity, 8 bits per channel.
    pub colour: [u8; 3],
}

impl Material {
    /// A material from `f32` coefficients; the exponent is rounded to the
    /// nearest integer.
    ///
    /// # Errors
    /// A coefficient outside [0, 1] or an exponent outside [0, 10000].
    ///
    /// ```
    /// use quadshade::light::{Material, MaterialError};
    /// assert!(Material::new(0.1, 0.6, 0.3, 20.0, [255, 255, 255]).is_ok());
    /// assert_eq!(Material::new(f32::NAN, 0.6, 0.3, 20.0, [0; 3]), Err(MaterialError::Coefficient));
    /// assert_eq!(Material::new(0.1, 0.6, 0.3, 1e5, [0; 3]), Err(MaterialError::Shininess));
    /// ```
    pub fn new(
        ka: f32,
        kd: f32,
        ks: f32,
        shininess: f32,
        colour: [u8; 3],
    ) -> Result<Material, MaterialError> {
        let coef = |k: f32| {
            if (0.0..=1.0).contains(&k) {
                Ok(libm::roundf(k * VEC_ONE as f32) as i32)
            } else {
                Err(MaterialError::Coefficient)
            }
        };
        if !(0.0..=f32::from(MAX_SHININESS)).contains(&shininess) {
            return Err(MaterialError::Shininess);
        }
        Ok(Material {
            ka: coef(ka)?,
            kd: coef(kd)?,
            ks: coef(ks)?,
            shininess: libm::roundf(shininess) as u16,
            colour,
        })
    }

    /// The ambient and diffuse terms alone (`ks = 0`): the diffuse layer
    /// of white highlights (the display's `highlight` module).
    #[must_use]
    pub const fn diffuse_part(&self) -> Material {
        Material { ks: 0, ..*self }
    }

    /// The specular term alone (`ka = kd = 0`): the specular layer.
    #[must_use]
    pub const fn specular_part(&self) -> Material {
        Material {
            ka: 0,
            kd: 0,
            ..*self
        }
    }

    /// Whether the material has a specular term.
    #[must_use]
    pub const fn is_shiny(&self) -> bool {
        self.ks > 0
    }

    /// The specular exponent.
    #[must_use]
    pub const fn shininess(&self) -> u16 {
        self.shininess
    }

    /// The diffuse coefficient, Q4.28.
    #[must_use]
    pub const fn kd(&self) -> i32 {
        self.kd
    }

    /// The specular coefficient, Q4.28.
    #[must_use]
    pub const fn ks(&self) -> i32 {
        self.ks
    }
}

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
/// ([`Lighting::is_dark_over`]): 2^-10, far above the 2^-20 steps of the
/// interpolated normals.
pub const DARK_MARGIN: i32 = VEC_ONE >> 10;

/// One frame's lighting: the light, the half vector, the material.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Lighting {
    light: Vec3q,
    half: Vec3q,
    model: ReflectionModel,
    material: Material,
}

impl Lighting {
    /// Lighting by a directional light towards `light` (screen frame, any
    /// length). `None` for a zero direction.
    #[must_use]
    pub fn new(light: Vec3q, model: ReflectionModel, material: Material) -> Option<Lighting> {
        let light = light.normalised()?;
        let half = light
            .saturating_add(Vec3q([0, 0, VEC_ONE]))
            .normalised()
            // L = -V: no half vector; N.H is then taken as 0.
            .unwrap_or(Vec3q::ZERO);
        Some(Lighting {
            light,
            half,
            model,
            material,
        })
    }

    /// The same light and model with another material (another layer of
    /// the same frame).
    #[must_use]
    pub const fn with_material(self, material: Material) -> Lighting {
        Lighting { material, ..self }
    }

    /// The material.
    #[must_use]
    pub const fn material(&self) -> &Material {
        &self.material
    }

    /// The unit light direction and half vector, screen frame.
    #[must_use]
    pub const fn directions(&self) -> (Vec3q, Vec3q) {
        (self.light, self.half)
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
        let m = &self.material;
        let nl = n.dot(self.light);
        let mut i = i64::from(m.ka);
        if nl > 0 {
            i += mul_full(m.kd, nl) >> VEC_FRAC;
        }
        // Without a specular term (a diffuse layer) the highlight adds 0.
        if nl > 0 && m.ks != 0 {
            let c = match self.model {
                ReflectionModel::Blinn => n.dot(self.half),
                ReflectionModel::Phong => {
                    // N.L <= 1 and |N_z| <= 1: 2 N.L fits `i32`.
                    let two_nl_nz = mul_full(2 * nl, n.0[2]) >> VEC_FRAC;
                    (two_nl_nz - i64::from(self.light.0[2])) as i32
                }
            };
            if c > 0 || m.shininess == 0 {
                i += mul_full(m.ks, power(c, m.shininess)) >> VEC_FRAC;
            }
        }
        // Q4.28 of [0, 3] -> Q16.16 LSB units: * 255, >> 12, rounded.
        let shift = VEC_FRAC - FRAC_BITS;
        Intensity::from_bits(((i * 255 + (1 << (shift - 1))) >> shift) as i32)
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
    /// assert!(lit.is_dark_over(&away.map(|n| n.normalised().unwrap())));
    /// assert!(!lit.is_dark_over(&[towards_z; 3]));
    /// // With an ambient term nothing is dark.
    /// let ambient = Lighting::new(towards_z, ReflectionModel::Blinn, shiny).unwrap();
    /// assert!(!ambient.is_dark_over(&away.map(|n| n.normalised().unwrap())));
    /// ```
    #[must_use]
    pub fn is_dark_over(&self, normals: &[Vec3q; 3]) -> bool {
        let m = &self.material;
        if m.ka != 0 {
            return false;
        }
        let away = |d: Vec3q| normals.iter().all(|n| n.dot(d) <= -DARK_MARGIN);
        let highlight_only = m.kd == 0 && m.shininess > 0 && self.model == ReflectionModel::Blinn;
        away(self.light) || (highlight_only && away(self.half))
    }

    /// Whether the specular term alone (no ambient, no diffuse term, Blinn,
    /// `n > 0`) stays at most `limit` at every normal between `normals`:
    /// at a normalised convex combination `m` of unit normals, `N.H <=
    /// max(n_i.H) / |m|` and `|m|^2 >= min(n_i.n_j)`, so `N.H <= c =
    /// max(n_i.H) / min(n_i.n_j)` (as `|m| <= 1`); true when `ks c^n` is at
    /// most `limit`. The corners must be within 60 degrees of each other.
    #[must_use]
    pub fn is_faint_over(&self, normals: &[Vec3q; 3], limit: Intensity) -> bool {
        let m = &self.material;
        if m.ka != 0 || m.kd != 0 || m.shininess == 0 || self.model != ReflectionModel::Blinn {
            return false;
        }
        let c_max = normals.iter().map(|n| n.dot(self.half)).max().unwrap_or(0);
        if c_max <= 0 {
            return true;
        }
        let [a, b, c] = normals;
        let spread = a.dot(*b).min(b.dot(*c)).min(c.dot(*a));
        if spread < VEC_ONE / 2 {
            return false;
        }
        // Rounded up: a bound.
        let bound = ((i64::from(c_max) << VEC_FRAC) + i64::from(spread) - 1) / i64::from(spread);
        let bound = bound.min(i64::from(VEC_ONE)) as i32;
        let s = mul_full(m.ks, power(bound, m.shininess)) >> VEC_FRAC;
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

/// Builds a [`Material`] by named parts.
///
/// ```
/// use quadshade::light::{Material, MaterialError};
/// let plastic = Material::builder()
///     .colour([255, 170, 60])
///     .ambient(0.1)
///     .diffuse(0.6)
///     .specular(0.3)
///     .shininess(40.0)
///     .build()
///     .unwrap();
/// assert_eq!(plastic.shininess(), 40);
/// assert_eq!(Material::builder().diffuse(1.5).build(), Err(MaterialError::Coefficient));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialBuilder {
    ka: f32,
    kd: f32,
    ks: f32,
    shininess: f32,
    colour: [u8; 3],
}

impl Material {
    /// A builder: by default white, ambient 0.1, diffuse 0.7, specular
    /// 0.2, shininess 32.
    #[must_use]
    pub const fn builder() -> MaterialBuilder {
        MaterialBuilder {
            ka: 0.1,
            kd: 0.7,
            ks: 0.2,
            shininess: 32.0,
            colour: [255; 3],
        }
    }
}

impl MaterialBuilder {
    /// The colour at full intensity, 8 bits per channel.
    #[must_use]
    pub const fn colour(self, colour: [u8; 3]) -> Self {
        MaterialBuilder { colour, ..self }
    }

    /// The ambient coefficient, in [0, 1].
    #[must_use]
    pub const fn ambient(self, ka: f32) -> Self {
        MaterialBuilder { ka, ..self }
    }

    /// The diffuse coefficient, in [0, 1].
    #[must_use]
    pub const fn diffuse(self, kd: f32) -> Self {
        MaterialBuilder { kd, ..self }
    }

    /// The specular coefficient, in [0, 1].
    #[must_use]
    pub const fn specular(self, ks: f32) -> Self {
        MaterialBuilder { ks, ..self }
    }

    /// The specular exponent, in [0, 10000], rounded to an integer.
    #[must_use]
    pub const fn shininess(self, shininess: f32) -> Self {
        MaterialBuilder { shininess, ..self }
    }

    /// The material.
    ///
    /// # Errors
    /// As [`Material::new`].
    pub fn build(self) -> Result<Material, MaterialError> {
        Material::new(self.ka, self.kd, self.ks, self.shininess, self.colour)
    }
}

/// A white directional light: the direction towards it in world space,
/// and the reflection model of its highlights.
///
/// ```
/// use quadshade::light::{Light, ReflectionModel};
/// let light = Light::directional([0.5, 0.6, 1.0]).with_model(ReflectionModel::Phong);
/// assert_eq!(light.model, ReflectionModel::Phong);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Towards the light, world space; any length but zero.
    pub direction: [f32; 3],
    /// The specular term's model.
    pub model: ReflectionModel,
}

impl Light {
    /// A light from `direction` (towards it, world space), Blinn's
    /// highlights.
    #[must_use]
    pub const fn directional(direction: [f32; 3]) -> Light {
        Light {
            direction,
            model: ReflectionModel::Blinn,
        }
    }

    /// The same light with another reflection model.
    #[must_use]
    pub const fn with_model(self, model: ReflectionModel) -> Light {
        Light { model, ..self }
    }
}

/// Which layer of a shiny material a frame draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layer {
    /// Ambient and diffuse, tinted by the material: replaces what is
    /// below where nearer.
    Diffuse,
    /// The specular term in white, added over the diffuse layer.
    Specular,
}

impl Layer {
    /// The layers a material is drawn in, each with its part of the
    /// material: two for a shiny coloured one; one, the whole material,
    /// for a dull one or a white one (`col_c D + S = col_c (D + S)` when
    /// `col_c = 1`, with one rounding instead of two).
    ///
    /// ```
    /// use quadshade::light::Layer;
    /// use quadshade::light::Material;
    /// let red = Material::builder().colour([230, 20, 20]).specular(0.3).build().unwrap();
    /// assert_eq!(Layer::of(red).count(), 2);
    /// let white = Material::builder().colour([255; 3]).specular(0.3).build().unwrap();
    /// assert_eq!(Layer::of(white).count(), 1);
    /// ```
    pub fn of(material: Material) -> impl Iterator<Item = (Layer, Material)> {
        let two = material.is_shiny() && material.colour != [255; 3];
        let diffuse = if two {
            material.diffuse_part()
        } else {
            material
        };
        let specular = two.then(|| (Layer::Specular, material.specular_part()));
        core::iter::once((Layer::Diffuse, diffuse)).chain(specular)
    }
}
