//! Lights as a program gives them, in `f32` world directions, and the
//! one conversion of them into a [`Lighting`] in the screen frame.

use super::{Lighting, Material, ReflectionModel, MAX_LIGHTS};
use crate::error::LightError;
use crate::vector::{Vec3q, VEC_ONE};
use heapless::Vec;

/// A directional light: the direction towards it in world space, its
/// colour, and the reflection model of its highlights.
///
/// ```
/// use quadshade::light::{Light, ReflectionModel};
/// let light = Light::directional([0.5, 0.6, 1.0]).with_model(ReflectionModel::Phong);
/// assert_eq!(light.model, ReflectionModel::Phong);
/// assert_eq!(light.colour, [1.0; 3]);
/// let fill = Light::directional([-1.0, 0.2, 0.5]).with_colour([0.4; 3]);
/// assert_eq!(fill.level(), Some(0.4));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Towards the light, world space; any length but zero.
    pub direction: [f32; 3],
    /// Red, green and blue, each in [0, 1].
    pub colour: [f32; 3],
    /// The specular term's model.
    pub model: ReflectionModel,
}

impl Light {
    /// A white light from `direction` (towards it, world space), Blinn's
    /// highlights.
    #[must_use]
    pub const fn directional(direction: [f32; 3]) -> Light {
        Light {
            direction,
            colour: [1.0; 3],
            model: ReflectionModel::Blinn,
        }
    }

    /// The same light with another reflection model.
    #[must_use]
    pub const fn with_model(self, model: ReflectionModel) -> Light {
        Light { model, ..self }
    }

    /// The same light in another colour.
    #[must_use]
    pub const fn with_colour(self, colour: [f32; 3]) -> Light {
        Light { colour, ..self }
    }

    /// The level of a grey light (its three channels equal, in [0, 1]);
    /// `None` for a coloured one.
    #[must_use]
    pub fn level(&self) -> Option<f32> {
        grey_level(self.colour)
    }
}

/// The level of a grey colour (three equal channels in [0, 1]); `None`
/// for a coloured one, or one outside [0, 1] or NaN.
///
/// ```
/// use quadshade::light::grey_level;
/// assert_eq!(grey_level([0.5; 3]), Some(0.5));
/// assert_eq!(grey_level([1.0, 0.9, 0.8]), None);
/// ```
#[must_use]
pub fn grey_level(c: [f32; 3]) -> Option<f32> {
    (c[0] == c[1] && c[1] == c[2] && (0.0..=1.0).contains(&c[0])).then_some(c[0])
}

/// What lights a frame: directional lights and an ambient colour.
pub trait Lit {
    /// The lights.
    fn lights(&self) -> &[Light];
    /// The ambient light's colour, which the material's `ka` scales.
    fn ambient(&self) -> [f32; 3];
}

/// One light under a white ambient.
impl Lit for Light {
    fn lights(&self) -> &[Light] {
        core::slice::from_ref(self)
    }

    fn ambient(&self) -> [f32; 3] {
        [1.0; 3]
    }
}

/// The lights of a scene: up to `N` directional lights (`N` at most
/// [`MAX_LIGHTS`]) and an ambient colour.
///
/// ```
/// use quadshade::light::{Light, Lights, Lit};
/// let lights = Lights::<2>::new()
///     .ambient([0.08; 3])
///     .with(Light::directional([-0.5, 0.8, 1.0]))?
///     .with(Light::directional([1.0, 0.3, 0.6]).with_colour([0.35; 3]))?;
/// assert_eq!(lights.lights().len(), 2);
/// // A third is more than the storage holds.
/// assert!(lights.with(Light::directional([0.0, 1.0, 0.0])).is_err());
/// # Ok::<(), quadshade::error::LightError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Lights<const N: usize> {
    lights: heapless::Vec<Light, N>,
    ambient: [f32; 3],
}

impl<const N: usize> Lights<N> {
    /// No lights, under a white ambient. `N` is 1 or 2
    /// ([`MAX_LIGHTS`]); any other does not compile:
    ///
    /// ```compile_fail,E0080
    /// let three = quadshade::light::Lights::<3>::new();
    /// ```
    #[must_use]
    pub const fn new() -> Self {
        const {
            assert!(
                N >= 1 && N <= MAX_LIGHTS,
                "Lights<N> holds 1 to 2 lights (MAX_LIGHTS): N must be 1 or 2"
            )
        };
        Lights {
            lights: heapless::Vec::new(),
            ambient: [1.0; 3],
        }
    }

    /// The same lights under an ambient light of `colour`.
    #[must_use]
    pub fn ambient(mut self, colour: [f32; 3]) -> Self {
        self.ambient = colour;
        self
    }

    /// The same lights and `light`.
    ///
    /// # Errors
    /// [`LightError::TooMany`] when `N` lights are there already.
    pub fn with(mut self, light: Light) -> Result<Self, LightError> {
        self.lights.push(light).map_err(|_| LightError::TooMany {
            lights: N + 1,
            max: N,
        })?;
        Ok(self)
    }
}

impl<const N: usize> Default for Lights<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> Lit for Lights<N> {
    fn lights(&self) -> &[Light] {
        &self.lights
    }

    fn ambient(&self) -> [f32; 3] {
        self.ambient
    }
}

/// Whether the three channels are one value (NaN counts as one value):
/// a grey colour, whatever its level.
fn same_channels(c: [f32; 3]) -> bool {
    let same = |a: f32, b: f32| a == b || (a.is_nan() && b.is_nan());
    same(c[0], c[1]) && same(c[1], c[2])
}

// The message of `Lights::new`'s assertion names the maximum.
const _: () = assert!(MAX_LIGHTS == 2);

/// A level in [0, 1] as Q4.28.
fn level_q28(level: f32) -> i32 {
    libm::roundf(level * VEC_ONE as f32) as i32
}

impl Lighting {
    /// The lighting of `lit` on `material`, its light directions already
    /// in the screen frame (`screen` turns a world direction into one):
    /// grey lights and a grey ambient, at most [`MAX_LIGHTS`], the first
    /// light's reflection model.
    ///
    /// # Errors
    /// [`LightError`]: no light, more than [`MAX_LIGHTS`], a zero or
    /// non-finite direction, a coloured light or ambient (three channel
    /// intensities, drawn by layers of their own).
    pub fn of_lit(
        lit: &(impl Lit + ?Sized),
        screen: impl Fn([f32; 3]) -> Option<Vec3q>,
        material: Material,
    ) -> Result<Lighting, LightError> {
        let lights = lit.lights();
        if lights.len() > MAX_LIGHTS {
            return Err(LightError::TooMany {
                lights: lights.len(),
                max: MAX_LIGHTS,
            });
        }
        let ambient = grey_level(lit.ambient()).ok_or(if same_channels(lit.ambient()) {
            LightError::AmbientLevel
        } else {
            LightError::AmbientColour
        })?;
        let mut lighting: Option<Lighting> = None;
        for (k, light) in lights.iter().enumerate() {
            let level = level_q28(light.level().ok_or(if same_channels(light.colour) {
                LightError::Level { light: k }
            } else {
                LightError::Colour { light: k }
            })?);
            let direction = LightError::Direction { light: k };
            let unit = screen(light.direction).ok_or(direction)?;
            lighting = Some(match lighting {
                None => Lighting::new(unit, light.model, material)
                    .ok_or(direction)?
                    .with_level(level),
                Some(l) => l.with_light(unit, level).ok_or(direction)?,
            });
        }
        Ok(lighting
            .ok_or(LightError::NoLight)?
            .with_ambient(level_q28(ambient)))
    }
}

/// The colours a lighting of grey levels is drawn in
/// ([`Lighting::of_lit_tinted`]): every light's colour is its level times
/// `light`, and the ambient term, constant, is drawn in `ambient`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tint {
    /// The lights' one colour, its largest channel 1.
    pub light: [f32; 3],
    /// The ambient light's colour, each channel in [0, 1].
    pub ambient: [f32; 3],
}

/// How far a light's channel may lie from its level times the common
/// colour and still count as that colour: 1/512, under half an 8-bit
/// step.
const SAME_COLOUR: f32 = 1.0 / 512.0;

/// Grey lights for [`Lighting::of_lit`].
struct GreyLit {
    lights: Vec<Light, MAX_LIGHTS>,
    ambient: [f32; 3],
}

impl Lit for GreyLit {
    fn lights(&self) -> &[Light] {
        &self.lights
    }

    fn ambient(&self) -> [f32; 3] {
        self.ambient
    }
}

impl Lighting {
    /// The lighting of `lit` on `material` as [`Lighting::of_lit`] gives
    /// it, and, when a light or the ambient is coloured, the [`Tint`] its
    /// intensities are drawn in: lights of one colour at any levels (each
    /// a multiple of the first coloured light's colour), lit at their
    /// levels without the ambient term, which the tint's ambient colour
    /// adds as a constant. `None` for grey lights under a grey ambient.
    ///
    /// ```
    /// use quadshade::light::{Light, Lighting, Lights, Material, ReflectionModel};
    /// use quadshade::vector::Vec3q;
    /// let warm = [1.0, 0.8, 0.6];
    /// let lit = Lights::<2>::new()
    ///     .ambient([0.1, 0.1, 0.3])
    ///     .with(Light::directional([0.0, 0.0, 1.0]).with_colour(warm))?
    ///     .with(Light::directional([1.0, 0.0, 1.0]).with_colour(warm.map(|c| c / 2.0)))?;
    /// let screen = |d: [f32; 3]| Vec3q::from_f32(d);
    /// let material = Material::builder().build()?;
    /// let (_, tint) = Lighting::of_lit_tinted(&lit, screen, material)?;
    /// assert_eq!(tint.unwrap().light, warm);
    /// # Ok::<(), quadshade::error::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`Lighting::of_lit`]; [`LightError::Colours`] for a light whose
    /// colour is not a multiple of the first coloured light's,
    /// [`LightError::Level`] or [`LightError::AmbientLevel`] for a
    /// channel that is NaN or outside [0, 1].
    pub fn of_lit_tinted(
        lit: &(impl Lit + ?Sized),
        screen: impl Fn([f32; 3]) -> Option<Vec3q>,
        material: Material,
    ) -> Result<(Lighting, Option<Tint>), LightError> {
        let lights = lit.lights();
        let all_grey = lights.iter().all(|l| same_channels(l.colour));
        if all_grey && same_channels(lit.ambient()) {
            return Ok((Lighting::of_lit(lit, screen, material)?, None));
        }
        if lights.len() > MAX_LIGHTS {
            return Err(LightError::TooMany {
                lights: lights.len(),
                max: MAX_LIGHTS,
            });
        }
        let unit = |c: [f32; 3]| c.iter().all(|x| (0.0..=1.0).contains(x));
        if !unit(lit.ambient()) {
            return Err(LightError::AmbientLevel);
        }
        let top = |c: [f32; 3]| c[0].max(c[1]).max(c[2]);
        // The common colour: the first light's that is not black.
        let colour = lights
            .iter()
            .map(|l| l.colour)
            .find(|&c| unit(c) && top(c) > 0.0)
            .map_or([1.0; 3], |c| c.map(|x| x / top(c)));
        let mut grey = GreyLit {
            lights: Vec::new(),
            ambient: [0.0; 3],
        };
        for (k, light) in lights.iter().enumerate() {
            if !unit(light.colour) {
                return Err(LightError::Level { light: k });
            }
            let level = top(light.colour);
            let same = (0..3).all(|c| (light.colour[c] - level * colour[c]).abs() <= SAME_COLOUR);
            if !same {
                return Err(LightError::Colours { light: k });
            }
            let _ = grey.lights.push(light.with_colour([level; 3]));
        }
        let lighting = Lighting::of_lit(&grey, screen, material)?;
        let tint = Tint {
            light: colour,
            ambient: lit.ambient(),
        };
        Ok((lighting, Some(tint)))
    }
}
