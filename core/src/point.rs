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
    /// use quadshade::point::SubpixelPoint;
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

/// A sub-pixel grid: `1 / (256 * 2^k)` px for `k` in `0..=`[`Grid::MAX_EXTRA_BITS`].
///
/// Triangles sit on the base grid (`k = 0`, [`SUBPIXEL_BITS`] bits). Each
/// split of a triangle at its edge midpoints halves the grid, so every
/// midpoint of a triangle on grid `k` is an exact point of grid `k + 1`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Grid(u8);

impl Grid {
    /// Extra bits the finest grid has over the base grid: three splits.
    /// Coordinates within the guard band then need 26 bits, edge function
    /// terms 56: still `i64`.
    pub const MAX_EXTRA_BITS: u32 = 3;

    /// The base grid, 1/256 px.
    pub const BASE: Grid = Grid(0);

    /// The grid with `extra` bits below the base grid's, if there is one.
    #[must_use]
    pub const fn with_extra_bits(extra: u32) -> Option<Grid> {
        if extra <= Grid::MAX_EXTRA_BITS {
            Some(Grid(extra as u8))
        } else {
            None
        }
    }

    /// The grid twice as fine, if there is one.
    #[must_use]
    pub const fn finer(self) -> Option<Grid> {
        Grid::with_extra_bits(self.0 as u32 + 1)
    }

    /// Bits below the base grid.
    #[must_use]
    pub const fn extra_bits(self) -> u32 {
        self.0 as u32
    }

    /// Bits below one pixel.
    #[must_use]
    pub const fn bits(self) -> u32 {
        SUBPIXEL_BITS + self.0 as u32
    }

    /// One pixel in units of this grid.
    #[must_use]
    pub const fn one(self) -> i64 {
        1 << self.bits()
    }
}

/// Three corners of a triangle on one sub-pixel [`Grid`]; the
/// [`SubpixelPoint`]s count that grid's units.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct GridTriangle {
    /// The corners, in units of `grid`.
    pub corners: [SubpixelPoint; 3],
    /// The grid of the corners.
    pub grid: Grid,
}

impl GridTriangle {
    /// Corners on the base grid, 1/256 px.
    #[must_use]
    pub const fn new(corners: [SubpixelPoint; 3]) -> GridTriangle {
        GridTriangle {
            corners,
            grid: Grid::BASE,
        }
    }
}

impl From<[SubpixelPoint; 3]> for GridTriangle {
    fn from(corners: [SubpixelPoint; 3]) -> GridTriangle {
        GridTriangle::new(corners)
    }
}
