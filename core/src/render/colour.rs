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
}
