//! What a render counts.

use crate::adaptive::AdaptiveCounts;
use crate::raster::Reject;

/// What a render did, for reports and tests.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RenderStats {
    /// Surfaces set up (each piece of a split triangle counts, and so
    /// does every setup again of [`RenderStats::resetups`]).
    pub setups: u32,
    /// Setups repeated because the active list was full.
    pub resetups: u32,
    /// Triangles dropped, once per frame: invalid vertex, zero area, back
    /// face, outside, beyond the far plane.
    pub rejected: u32,
    /// Of [`RenderStats::rejected`]: triangles with a corner beyond the
    /// camera's far plane.
    pub beyond_far: u32,
    /// Of [`RenderStats::rejected`]: triangles with a corner that does not
    /// project (beyond the guard band of 32,767 px, or a position packed
    /// as invalid).
    pub invalid: u32,
    /// Setups whose surface fell back (quadric to Gouraud or flat).
    pub fallbacks: u32,
    /// Spans that took the guarded path.
    pub guarded_spans: u32,
    /// Spans shaded.
    pub spans: u32,
    /// Pixels shaded (before the depth test).
    pub pixels: u64,
    /// Triangles of an additive layer not drawn because their light is 0
    /// at every pixel ([`super::ColourMap::keeps_below_at_zero`]), once per frame.
    pub dark: u32,
    /// Adaptive mode: what it chose.
    pub adaptive: AdaptiveCounts,
}

impl RenderStats {
    /// Counts a triangle dropped for `why`.
    pub(crate) fn count_rejected(&mut self, why: Reject) {
        self.rejected += 1;
        match why {
            Reject::BeyondFar => self.beyond_far += 1,
            Reject::BeyondGuardBand => self.invalid += 1,
            Reject::ZeroArea | Reject::BackFacing | Reject::Outside => {}
        }
    }
}

/// The counts of two renders (two objects of a frame) together.
impl core::ops::AddAssign for RenderStats {
    fn add_assign(&mut self, o: RenderStats) {
        self.setups += o.setups;
        self.resetups += o.resetups;
        self.rejected += o.rejected;
        self.beyond_far += o.beyond_far;
        self.invalid += o.invalid;
        self.fallbacks += o.fallbacks;
        self.guarded_spans += o.guarded_spans;
        self.spans += o.spans;
        self.pixels += o.pixels;
        self.dark += o.dark;
        self.adaptive += o.adaptive;
    }
}
