//! The phases of a frame, for whoever counts what each costs.

/// One phase of a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Phase {
    /// Vertices to screen positions and depths ([`crate::frame::Frame::prepare`]).
    Projection,
    /// Nodes lit: vertices and, for quadrics, edge midpoints.
    Lighting,
    /// Culling and binning, then each triangle's raster and surface setup.
    Setup,
    /// Rows: edge walkers, seeds, span fill, depth test, colour table.
    Spans,
    /// Strip buffers cleared and handed to the display.
    Output,
}

impl Phase {
    /// Every phase, in frame order.
    pub const ALL: [Phase; 5] = [
        Phase::Projection,
        Phase::Lighting,
        Phase::Setup,
        Phase::Spans,
        Phase::Output,
    ];

    /// The phase's name in logs and tables.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Phase::Projection => "projection",
            Phase::Lighting => "lighting",
            Phase::Setup => "setup",
            Phase::Spans => "spans",
            Phase::Output => "output",
        }
    }
}

/// Told when each phase starts; a phase lasts until the next one starts.
pub trait PhaseClock {
    /// `phase` starts now.
    fn enter(&mut self, phase: Phase);
}

/// Nobody counting.
impl PhaseClock for () {
    #[inline(always)]
    fn enter(&mut self, _phase: Phase) {}
}

impl<C: PhaseClock + ?Sized> PhaseClock for &mut C {
    #[inline(always)]
    fn enter(&mut self, phase: Phase) {
        (**self).enter(phase);
    }
}

/// A clock several frame renderers share (the objects of one scene):
/// each holds the reference.
impl<C: PhaseClock> PhaseClock for &core::cell::RefCell<C> {
    #[inline(always)]
    fn enter(&mut self, phase: Phase) {
        self.borrow_mut().enter(phase);
    }
}
