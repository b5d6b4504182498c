//! What a strip pixel holds: the colour of its layers' intensities.
//!
//! [`ColourMap`] maps one layer's intensity; [`LayerColours`] the `L`
//! intensities a pixel of a frame of `L` layers gets. Every colour map is
//! a [`LayerColours`] of one layer; [`TwoLayers`] puts a second map's
//! layer over a first's.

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
    /// ([`TwoLayers`]): this map's layer, at intensity `i`,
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

/// The colour of a pixel from the intensities of its `L` layers, drawn in
/// one pass. Layers whose bit in `drawn` is clear have no surface at the
/// pixel's triangle (a layer dark there, or a row its span guard refused)
/// and their intensity is 0.
pub trait LayerColours<const L: usize> {
    /// What a strip pixel holds.
    type Colour: Copy;

    /// The stored value of pixel `(x, y)` of triangle `triangle` with
    /// layer intensities `i`, the layers in `drawn` (bit `k`: layer `k`)
    /// drawn.
    fn pixel(&self, i: &[Intensity; L], drawn: u32, triangle: u32, x: u32, y: u32) -> Self::Colour;

    /// The value where no triangle covers a pixel.
    fn uncovered(&self) -> Self::Colour;

    /// Whether the frame draws over a frame below rather than replacing
    /// it ([`ColourMap::draws_over`]): a pixel is then written only where
    /// the depth key equals the strip's, through
    /// [`LayerColours::pixel_over`].
    fn is_overlay(&self) -> bool {
        false
    }

    /// Whether a frame of this map leaves out every triangle that shows 0
    /// at every pixel ([`ColourMap::keeps_below_at_zero`] of a map that
    /// draws over).
    fn skips_dark_triangles(&self) -> bool {
        false
    }

    /// Whether layer `k` (at least 1) adds nothing where it rounds to 0,
    /// so a triangle whose layer `k` shows 0 at every pixel gets no
    /// surface of it (decided with, not drawn).
    fn skips_dark_layer(&self, k: usize) -> bool {
        let _ = k;
        false
    }

    /// The stored value of a pixel that held `below`, for a map that
    /// [`LayerColours::is_overlay`].
    fn pixel_over(
        &self,
        below: Self::Colour,
        i: &[Intensity; L],
        triangle: u32,
        x: u32,
        y: u32,
    ) -> Self::Colour {
        let _ = below;
        self.pixel(i, (1 << L) - 1, triangle, x, y)
    }
}

/// A colour map is the map of a frame of one layer.
impl<M: ColourMap> LayerColours<1> for M {
    type Colour = M::Colour;

    #[inline(always)]
    fn pixel(&self, i: &[Intensity; 1], _: u32, triangle: u32, x: u32, y: u32) -> M::Colour {
        self.colour(i[0], triangle, x, y)
    }

    fn uncovered(&self) -> M::Colour {
        self.background()
    }

    fn is_overlay(&self) -> bool {
        self.draws_over()
    }

    fn skips_dark_triangles(&self) -> bool {
        ColourMap::draws_over(self) && self.keeps_below_at_zero()
    }

    #[inline(always)]
    fn pixel_over(
        &self,
        below: M::Colour,
        i: &[Intensity; 1],
        triangle: u32,
        x: u32,
        y: u32,
    ) -> M::Colour {
        self.over(below, i[0], triangle, x, y)
    }
}

/// Two layers in one pass: `second`'s drawn over `first`'s
/// ([`ColourMap::combine`]), as the white highlights' specular layer over
/// the diffuse one. Without a `second` (a frame of one layer among frames
/// of two) it is `first`, drawing over a frame below if `first` does.
#[derive(Debug)]
pub struct TwoLayers<'a, M, O = M> {
    /// The first layer's map: replaces what is below where nearer.
    pub first: &'a M,
    /// The second layer's map, drawn over the first.
    pub second: Option<&'a O>,
}

impl<M, O> Clone for TwoLayers<'_, M, O> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<M, O> Copy for TwoLayers<'_, M, O> {}

impl<M: ColourMap, O: ColourMap<Colour = M::Colour>> LayerColours<2> for TwoLayers<'_, M, O> {
    type Colour = M::Colour;

    #[inline(always)]
    fn pixel(&self, i: &[Intensity; 2], drawn: u32, triangle: u32, x: u32, y: u32) -> M::Colour {
        match self.second {
            Some(second) if drawn & 2 != 0 => {
                second.combine(self.first, i[0], i[1], triangle, x, y)
            }
            _ => self.first.colour(i[0], triangle, x, y),
        }
    }

    fn uncovered(&self) -> M::Colour {
        self.first.background()
    }

    fn is_overlay(&self) -> bool {
        self.first.draws_over()
    }

    fn skips_dark_triangles(&self) -> bool {
        self.second.is_none() && self.first.draws_over() && self.first.keeps_below_at_zero()
    }

    #[inline(always)]
    fn pixel_over(
        &self,
        below: M::Colour,
        i: &[Intensity; 2],
        triangle: u32,
        x: u32,
        y: u32,
    ) -> M::Colour {
        let c = self.first.over(below, i[0], triangle, x, y);
        match self.second {
            Some(second) => second.over(c, i[1], triangle, x, y),
            None => c,
        }
    }

    fn skips_dark_layer(&self, k: usize) -> bool {
        k == 1 && self.second.is_some_and(ColourMap::keeps_below_at_zero)
    }
}
