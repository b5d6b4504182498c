//! What a frame's render borrows: the strip buffers, the render storage,
//! the active list's slots and the style.

use crate::error::{Storage, StorageTooSmall};
use crate::frame::Frame;
use crate::intensity::Intensity;
use crate::mode::ShadingMode;
use crate::raster::Cull;
use crate::shade::{OverSurface, ShadedTriangle};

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
    /// `width` intensities: one row of a triangle.
    pub row: &'b mut [Intensity],
    /// `width` intensities for a frame drawn with an [`OverLayer`] (one
    /// row of the layer over it), else empty.
    pub over_row: &'b mut [Intensity],
}

impl<C> StripBuffers<'_, C> {
    /// How many rows of `width` pixels these buffers hold.
    #[must_use]
    pub fn rows(&self, width: u32) -> u32 {
        let w = width.max(1) as usize;
        if self.row.len() < w {
            return 0;
        }
        (self.colour.len().min(self.depth.len()) / w) as u32
    }

    /// What these buffers lack for one row of `width` pixels.
    /// `over`: a frame drawn with an over layer, which needs its row too.
    pub(crate) fn too_small(&self, width: u32, over: bool) -> StorageTooSmall {
        let w = width.max(1) as usize;
        let has = self.row.len().min(self.colour.len()).min(self.depth.len());
        let has = match over {
            true => has.min(self.over_row.len()),
            false => has,
        };
        StorageTooSmall {
            storage: Storage::Strip,
            needs: w,
            has,
        }
    }

    /// How many rows of `width` pixels these buffers hold for a frame
    /// drawn with an over layer or without.
    pub(super) fn rows_for(&self, width: u32, over: bool) -> u32 {
        if over && self.over_row.len() < width.max(1) as usize {
            return 0;
        }
        self.rows(width)
    }
}

/// A slot of the active list.
#[derive(Clone, Copy, Debug)]
pub struct ActiveSlot(pub(super) Option<Active>);

impl ActiveSlot {
    /// An empty slot.
    pub const EMPTY: ActiveSlot = ActiveSlot(None);
}

/// A slot of an [`OverLayer`]'s surfaces: the layer's surface of the
/// active triangle in the same slot of the active list.
#[derive(Clone, Copy, Debug)]
pub struct OverSlot(pub(super) Option<OverSurface>);

impl OverSlot {
    /// An empty slot.
    pub const EMPTY: OverSlot = OverSlot(None);
}

/// A second layer of the same triangles drawn in the same pass: the
/// specular layer of white highlights over the diffuse one. Every
/// triangle is set up once, raster, fit frame and depth shared, with a
/// surface for each layer; a pixel that passes the depth test takes the
/// first layer's colour with this layer's drawn over it
/// ([`super::ColourMap::combine`]). In a fixed surface the picture is the one
/// two frames drawn one after the other give, at about the cost of one
/// frame and a second surface; adaptive shading decides once for both
/// layers ([`crate::adaptive::AdaptiveOver`]).
#[derive(Debug)]
pub struct OverLayer<'a, 'm, 's, M> {
    /// The layer's frame: the same mesh seen the same way
    /// ([`Frame::layer_of`]), lit its own way. Its vertices take the
    /// normals the first frame lit.
    pub frame: &'a mut Frame<'m, 's>,
    /// The layer's map, drawn over the first's.
    pub palette: &'a M,
    /// One per slot of the active list.
    pub surfaces: &'a mut [OverSlot],
}

/// An active triangle: set up, at its current row.
#[derive(Clone, Copy, Debug)]
pub(super) struct Active {
    pub(super) shaded: ShadedTriangle,
    pub(super) triangle: u16,
}

/// The caller's storage for one frame's render.
#[derive(Debug)]
pub struct RenderStorage<'r> {
    /// One per triangle: the next triangle of its bin.
    pub bins: &'r mut [u16],
    /// One per target row: the first triangle of the row's bin.
    pub heads: &'r mut [u16],
    /// The active list: triangles set up and not finished. Any length
    /// works, 0 included; too short costs setups, never a wrong picture.
    pub active: &'r mut [ActiveSlot],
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
