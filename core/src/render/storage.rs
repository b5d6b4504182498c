//! What a frame's render borrows: the strip buffers, the render storage,
//! the active list's slots and the style.

use crate::error::{Storage, StorageTooSmall};
use crate::intensity::Intensity;
use crate::mode::ShadingMode;
use crate::raster::Cull;
use crate::shade::ShadedTriangle;

/// The end of a bin list.
pub(super) const NONE: u16 = u16::MAX;

/// The depth key of a pixel no triangle covers.
pub const DEPTH_CLEAR: u32 = u32::MAX;

/// The caller's buffers for one strip.
#[derive(Debug)]
pub struct StripBuffers<'b, C> {
    /// `width * rows` colours, row-major.
    pub colour: &'b mut [C],
    /// `width * rows` depth keys: depth in the high half, the triangle in
    /// the low half; smaller is nearer.
    pub depth: &'b mut [u32],
    /// `width` intensities per layer of the frames drawn: one row of a
    /// triangle in each layer, layer `k` from `k * width` on.
    pub rows: &'b mut [Intensity],
}

impl<C> StripBuffers<'_, C> {
    /// How many rows of `width` pixels these buffers hold for frames of
    /// one layer.
    #[must_use]
    pub fn rows(&self, width: u32) -> u32 {
        self.rows_for(width, 1)
    }

    /// What these buffers lack for one row of `width` pixels of frames of
    /// `layers` layers.
    pub(crate) fn too_small(&self, width: u32, layers: usize) -> StorageTooSmall {
        let w = width.max(1) as usize;
        let per_layer = self.rows.len() / layers.max(1);
        StorageTooSmall {
            storage: Storage::Strip,
            needs: w,
            has: per_layer.min(self.colour.len()).min(self.depth.len()),
        }
    }

    /// How many rows of `width` pixels these buffers hold for frames of
    /// `layers` layers.
    pub(super) fn rows_for(&self, width: u32, layers: usize) -> u32 {
        let w = width.max(1) as usize;
        if self.rows.len() < w * layers.max(1) {
            return 0;
        }
        (self.colour.len().min(self.depth.len()) / w) as u32
    }
}

/// A slot of the active list: a triangle of `L` layers set up.
#[derive(Clone, Copy, Debug)]
pub struct ActiveSlot<const L: usize = 1>(pub(super) Option<Active<L>>);

impl<const L: usize> ActiveSlot<L> {
    /// An empty slot.
    pub const EMPTY: ActiveSlot<L> = ActiveSlot(None);
}

/// An active triangle: set up, at its current row.
#[derive(Clone, Copy, Debug)]
pub(super) struct Active<const L: usize> {
    pub(super) shaded: ShadedTriangle<L>,
    pub(super) triangle: u16,
}

/// The caller's storage for one frame's render.
#[derive(Debug)]
pub struct RenderStorage<'r, const L: usize = 1> {
    /// One per triangle: the next triangle of its bin.
    pub bins: &'r mut [u16],
    /// One per target row: the first triangle of the row's bin.
    pub heads: &'r mut [u16],
    /// The active list: triangles set up and not finished. Any length
    /// works, 0 included; too short costs setups, never a wrong picture.
    pub active: &'r mut [ActiveSlot<L>],
    /// One per triangle: adaptive shading keeps each triangle's plan
    /// here, so a triangle set up again (a full active list) is not
    /// decided again. `None` decides it again (the same picture).
    pub plans: Option<&'r mut [u16]>,
}

/// How a frame is drawn: the shading mode, culling, and the colours.
#[derive(Clone, Copy, Debug)]
pub struct Style<'p, M> {
    /// The shading mode.
    pub mode: ShadingMode,
    /// Back-face culling.
    pub cull: Cull,
    /// Intensity to colour.
    pub palette: &'p M,
}
