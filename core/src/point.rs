//! Screen positions with sub-pixel bits.

/// Sub-pixel fraction bits of a snapped vertex (D3D11 uses 8 as well).
pub const SUBPIXEL_BITS: u32 = 8;

/// One pixel in sub-pixel units.
pub const SUBPIXEL_ONE: i32 = 1 << SUBPIXEL_BITS;

/// Largest magnitude of a snapped coordinate, in pixels: the guard band.
///
/// Edge functions of coordinates within it need 2 * (16 + 8) + 2 = 50 bits,
/// so they are evaluated in `i64`.
pub const GUARD_BAND_PX: i32 = 32767;

/// A screen position in 1/256 pixel, x right, y down.
///
/// Pixel `(px, py)` covers `[px, px + 1) x [py, py + 1)`; its sample is
/// its centre, `(256 px + 128, 256 py + 128)` in these units.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct SubpixelPoint {
    /// x in 1/256 px.
    pub x: i32,
    /// y in 1/256 px.
    pub y: i32,
}

impl SubpixelPoint {
    /// A point from sub-pixel units.
    #[must_use]
    pub const fn new(x: i32, y: i32) -> Self {
        SubpixelPoint { x, y }
    }

    /// Snaps a position in pixels to the nearest 1/256 pixel.
    ///
    /// Returns `None` for NaN or infinite input and for positions outside
    /// [`GUARD_BAND_PX`], so that nothing downstream can overflow.
    ///
    /// ```
    /// use quadshade::SubpixelPoint;
    /// assert_eq!(SubpixelPoint::snap(1.5, -2.0), Some(SubpixelPoint::new(384, -512)));
    /// assert_eq!(SubpixelPoint::snap(f32::NAN, 0.0), None);
    /// assert_eq!(SubpixelPoint::snap(1e9, 0.0), None);
    /// ```
    #[must_use]
    pub fn snap(x: f32, y: f32) -> Option<Self> {
        let limit = GUARD_BAND_PX as f32;
        if !(x.abs() <= limit && y.abs() <= limit) {
            return None;
        }
        let scale = SUBPIXEL_ONE as f32;
        Some(SubpixelPoint {
            x: libm::roundf(x * scale) as i32,
            y: libm::roundf(y * scale) as i32,
        })
    }

    /// The sample point (pixel centre) of pixel `(px, py)`.
    #[must_use]
    pub const fn pixel_centre(px: i32, py: i32) -> Self {
        SubpixelPoint {
            x: px * SUBPIXEL_ONE + SUBPIXEL_ONE / 2,
            y: py * SUBPIXEL_ONE + SUBPIXEL_ONE / 2,
        }
    }
}
