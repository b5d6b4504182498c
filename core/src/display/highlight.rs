//! White highlights: the specular layer drawn over the diffuse one.
//!
//! With white lights, channel `c` of a pixel is `col_c D + S`: the
//! diffuse intensity `D` (ambient and diffuse) tinted by the material, and
//! the specular intensity `S` in white. The diffuse layer is drawn with
//! the material's [`super::palette`]; the specular layer, the same
//! geometry lit by the specular term alone, is drawn over it with a
//! [`Highlight`]: a table of `S` in each channel's own units and a
//! saturating add, no multiply per pixel.

use super::Palette;
use crate::intensity::Intensity;
use crate::light::{Layer, Material, Tint};
use crate::render::ColourMap;
use embedded_graphics::pixelcolor::{Bgr565, Bgr888, Rgb565, Rgb888, RgbColor};

/// A colour whose channels can be added to one by one.
pub trait Channels: RgbColor {
    /// The colour of channel values `[r, g, b]` (each at most its
    /// maximum).
    fn from_channels(c: [u8; 3]) -> Self;
}

macro_rules! channels {
    ($($t:ty),*) => {$(
        impl Channels for $t {
            fn from_channels(c: [u8; 3]) -> Self {
                <$t>::new(c[0], c[1], c[2])
            }
        }
    )*};
}
channels!(Rgb565, Bgr565, Rgb888, Bgr888);

/// The specular layer's map: adds white `S` to the pixel below,
/// saturating each channel.
#[derive(Clone, Debug)]
pub struct Highlight<C> {
    /// `add[s]`: white intensity `s` in each channel's units.
    add: [[u8; 3]; 256],
    background: C,
}

/// The highlight map of colour type `C`.
///
/// ```
/// use embedded_graphics::pixelcolor::{Rgb565, RgbColor};
/// use quadshade::display::highlight::highlight;
/// use quadshade::intensity::Intensity;
/// use quadshade::render::ColourMap;
/// let h = highlight(Rgb565::BLACK);
/// let below = Rgb565::new(20, 10, 2);
/// // Half white on top: 16 of 31, 32 of 63; red saturates.
/// let c = h.over(below, Intensity::from_lsb(128), 0, 0, 0);
/// assert_eq!((c.r(), c.g(), c.b()), (31, 42, 18));
/// ```
#[must_use]
pub fn highlight<C: Channels>(background: C) -> Highlight<C> {
    let max = [C::MAX_R, C::MAX_G, C::MAX_B];
    Highlight {
        add: core::array::from_fn(|s| max.map(|m| ((u32::from(m) * s as u32 + 127) / 255) as u8)),
        background,
    }
}

/// The additive map of a light of colour `tint`: intensity `s` adds
/// `tint s / 255` in each channel's units (a coloured light's highlight,
/// or its diffuse light on a material, tint = material times light).
/// White is [`highlight`].
#[must_use]
pub fn tinted<C: Channels>(tint: [u8; 3], background: C) -> Highlight<C> {
    let max = [C::MAX_R, C::MAX_G, C::MAX_B];
    Highlight {
        add: core::array::from_fn(|s| {
            core::array::from_fn(|k| {
                let m = u32::from(max[k]) * u32::from(tint[k]);
                ((m * s as u32 + 255 * 127) / (255 * 255)) as u8
            })
        }),
        background,
    }
}

impl<C: Channels> ColourMap for Highlight<C> {
    type Colour = C;

    fn draws_over(&self) -> bool {
        true
    }

    /// An intensity that rounds to 0 adds `add[0] = 0` to every channel.
    fn keeps_below_at_zero(&self) -> bool {
        true
    }

    fn colour(&self, i: Intensity, _triangle: u32, _x: u32, _y: u32) -> C {
        C::from_channels(self.add[usize::from(i.to_u8())])
    }

    fn background(&self) -> C {
        self.background
    }

    #[inline(always)]
    fn over(&self, below: C, i: Intensity, _triangle: u32, _x: u32, _y: u32) -> C {
        let add = self.add[usize::from(i.to_u8())];
        let sum = |b: u8, a: u8, m: u8| b.saturating_add(a).min(m);
        C::from_channels([
            sum(below.r(), add[0], C::MAX_R),
            sum(below.g(), add[1], C::MAX_G),
            sum(below.b(), add[2], C::MAX_B),
        ])
    }
}

/// The map of either layer, so that the frames of several objects and
/// layers share one type.
// Both are tables of 256 entries; a palette's entry is a colour (2 or 3
// bytes), a highlight's three channel values.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub enum LayerMap<C> {
    /// The diffuse layer's palette.
    Diffuse(Palette<C>),
    /// The specular layer's highlight.
    Specular(Highlight<C>),
}

impl<C: Channels> ColourMap for LayerMap<C> {
    type Colour = C;

    #[inline(always)]
    fn colour(&self, i: Intensity, triangle: u32, x: u32, y: u32) -> C {
        match self {
            LayerMap::Diffuse(p) => p.colour(i, triangle, x, y),
            LayerMap::Specular(h) => h.colour(i, triangle, x, y),
        }
    }

    fn background(&self) -> C {
        match self {
            LayerMap::Diffuse(p) => p.background(),
            LayerMap::Specular(h) => h.background(),
        }
    }

    fn draws_over(&self) -> bool {
        matches!(self, LayerMap::Specular(_))
    }

    fn keeps_below_at_zero(&self) -> bool {
        matches!(self, LayerMap::Specular(h) if h.keeps_below_at_zero())
    }

    #[inline(always)]
    fn over(&self, below: C, i: Intensity, triangle: u32, x: u32, y: u32) -> C {
        match self {
            LayerMap::Diffuse(p) => p.colour(i, triangle, x, y),
            LayerMap::Specular(h) => h.over(below, i, triangle, x, y),
        }
    }
}

impl<C: Channels + From<Rgb888>> LayerMap<C> {
    /// The map of `layer` for a material colour, on `background`.
    #[must_use]
    pub fn of(layer: Layer, colour: [u8; 3], background: C) -> LayerMap<C> {
        match layer {
            Layer::Diffuse => LayerMap::Diffuse(super::palette(colour, background)),
            Layer::Specular => LayerMap::Specular(highlight(background)),
        }
    }

    /// The map of `layer` of `material` lit in `tint`'s colours
    /// ([`crate::light::Lighting::of_lit_tinted`], whose intensities hold
    /// no ambient term), on `background`: the diffuse layer is `ka
    /// ambient col + col light i / 255` per channel (`i` the layer's
    /// 8-bit intensity), the specular layer adds `light i / 255`. Each
    /// product is rounded to 8 bits once per frame.
    ///
    /// ```
    /// use embedded_graphics::pixelcolor::{Rgb888, RgbColor};
    /// use quadshade::display::highlight::LayerMap;
    /// use quadshade::intensity::Intensity;
    /// use quadshade::light::{Layer, Material, Tint};
    /// use quadshade::render::ColourMap;
    /// let material = Material::new(0.5, 0.5, 0.0, 1.0, [200, 100, 255])?;
    /// let tint = Tint { light: [1.0, 0.5, 0.0], ambient: [0.2, 0.2, 0.4] };
    /// let map = LayerMap::tinted(Layer::Diffuse, &material, &tint, Rgb888::BLACK);
    /// // Unlit: the ambient alone, 0.5 * (0.2, 0.2, 0.4) * colour.
    /// assert_eq!(map.colour(Intensity::ZERO, 0, 0, 0), Rgb888::new(20, 10, 51));
    /// // Fully lit: 200 + 20 red, 50 + 10 green, the blue light 0.
    /// assert_eq!(map.colour(Intensity::from_lsb(255), 0, 0, 0), Rgb888::new(220, 60, 51));
    /// # Ok::<(), quadshade::error::MaterialError>(())
    /// ```
    #[must_use]
    pub fn tinted(layer: Layer, material: &Material, tint: &Tint, background: C) -> LayerMap<C> {
        let byte = |x: f32| libm::roundf(x.clamp(0.0, 255.0)) as u8;
        let colour = material.colour.map(f32::from);
        match layer {
            Layer::Diffuse => {
                let ka = material.ka() as f32 / crate::vector::VEC_ONE as f32;
                let base = core::array::from_fn(|c| byte(ka * tint.ambient[c] * colour[c]));
                let lit = core::array::from_fn(|c| byte(colour[c] * tint.light[c]));
                LayerMap::Diffuse(super::lit_palette(base, lit, background))
            }
            Layer::Specular => {
                LayerMap::Specular(tinted(tint.light.map(|c| byte(255.0 * c)), background))
            }
        }
    }
}
