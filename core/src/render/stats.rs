//! What a render counts.

use crate::adaptive::AdaptiveCounts;

/// What a render did, for reports and tests.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RenderStats {
    /// Surfaces set up (each piece of a split triangle counts, and so
    /// does every setup again of [`RenderStats::resetups`]).
    pub setups: u32,
    /// Setups repeated because the active list was full.
    pub resetups: u32,
    /// Triangles dropped, once per frame: invalid vertex, zero area, back
    /// face, outside.
    pub rejected: u32,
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

/// The counts of two renders (two objects of a frame) together.
impl core::ops::AddAssign for RenderStats {
    fn add_assign(&mut self, o: RenderStats) {
        self.setups += o.setups;
        self.resetups += o.resetups;
        self.rejected += o.rejected;
        self.fallbacks += o.fallbacks;
        self.guarded_spans += o.guarded_spans;
        self.spans += o.spans;
        self.pixels += o.pixels;
        self.dark += o.dark;
        self.adaptive += o.adaptive;
    }
}
