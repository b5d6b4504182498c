//! Materials: formula (1)'s coefficients, shininess and colour, checked
//! once from `f32`; and the layers a shiny coloured material is drawn in.

use crate::error::MaterialError;
use crate::vector::VEC_ONE;

/// The reflection model of the specular term.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ReflectionModel {
    /// `N . H`, H the half vector of L and V.
    Blinn,
    /// `R . V`, R the reflection of L about N.
    Phong,
}

/// Largest accepted specular exponent.
pub const MAX_SHININESS: u16 = 10_000;

/// A material: ambient, diffuse, specular coefficients (each Q4.28 in
/// [0, 1]), an integer specular exponent, and an RGB colour that the light
/// intensity scales.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Material {
    pub(super) ka: i32,
    pub(super) kd: i32,
    pub(super) ks: i32,
    pub(super) shininess: u16,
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
    /// use quadshade::error::MaterialError;
    /// use quadshade::light::Material;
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

    /// The ambient and diffuse terms of this material with the specular
    /// term of `specular`: the whole material of two layers.
    #[must_use]
    pub const fn with_specular_of(&self, specular: &Material) -> Material {
        Material {
            ks: specular.ks,
            shininess: specular.shininess,
            ..*self
        }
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

    /// The ambient coefficient, Q4.28.
    #[must_use]
    pub const fn ka(&self) -> i32 {
        self.ka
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

/// Builds a [`Material`] by named parts.
///
/// ```
/// use quadshade::error::MaterialError;
/// use quadshade::light::Material;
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
