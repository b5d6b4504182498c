//! What a strip pixel holds: the colour map from intensities.

use crate::intensity::Intensity;

/// Turns a shaded pixel into what the strip stores.
///
/// [`crate::display::Palette`] is the one for displays; the host harness
/// maps to raw intensities and triangle numbers to measure errors through
/// this same render path.
pub trait ColourMap {
    /// What a strip pixel holds.
    type Colour: Copy;
    /// The stored value of pixel `(x, y)` of triangle `triangle` with
    /// intensity `i`.
    fn colour(&self, i: Intensity, triangle: u32, x: u32, y: u32) -> Self::Colour;
    /// The value where no triangle covers a pixel.
    fn background(&self) -> Self::Colour;

    /// Whether this map draws over a layer below rather than replacing
    /// it: a pixel is then written only where the depth key equals the
    /// strip's (the same triangle at the same depth is on top), through
    /// [`ColourMap::over`]. A second pass of the same geometry (the
    /// specular layer over the diffuse one) uses it. Asked once per span.
    fn draws_over(&self) -> bool {
        false
    }

    /// Whether a pixel whose intensity rounds to 0 (below 1/2 LSB), drawn
    /// over, leaves the pixel below as it was (an additive layer: a
    /// highlight, a further light). The renderer then draws no triangle
    /// that shows 0 at every pixel: no setup, no span, the same picture.
    /// Only for maps that [`ColourMap::draws_over`].
    fn keeps_below_at_zero(&self) -> bool {
        false
    }

    /// The stored value of a pixel of two layers drawn in one pass
    /// ([`crate::render::OverLayer`]): this map's layer, at intensity `i`,
    /// over `below`'s at `i_below`. By default [`ColourMap::over`] of
    /// `below`'s colour; a map may combine the two intensities before it
    /// rounds.
    fn combine<B: ColourMap<Colour = Self::Colour>>(
        &self,
        below: &B,
        i_below: Intensity,
        i: Intensity,
        triangle: u32,
        x: u32,
        y: u32,
    ) -> Self::Colour {
        self.over(below.colour(i_below, triangle, x, y), i, triangle, x, y)
    }

    /// The stored value of a pixel that held `below`; replaces it unless
    /// the map says otherwise.
    fn over(
        &self,
        below: Self::Colour,
        i: Intensity,
        triangle: u32,
        x: u32,
        y: u32,
    ) -> Self::Colour {
        let _ = below;
        self.colour(i, triangle, x, y)
    }
}
