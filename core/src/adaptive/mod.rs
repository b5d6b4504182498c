//! Adaptive shading: per triangle (or piece of one), the cheapest surface
//! that stays within an error budget of per-pixel Phong.
//!
//! - [`bound`] proves from the corner normals alone, without lighting,
//!   how far Gouraud and the quadric can stray from Phong;
//! - [`estimate`] decides from that bound, and samples the true lighting
//!   only where no bound settles the piece;
//! - [`split`] cuts a triangle at its edge midpoints into four pieces that
//!   cover exactly its pixels, two levels deep;
//! - [`plan`] keeps a whole triangle's decision in 16 bits, so a triangle
//!   set up again is not decided again.
//!
//! [`shade_triangle`] puts them together and hands each chosen piece, set
//! up as a [`ShadedTriangle`], to the renderer; its edge midpoints are lit
//! only when a chosen surface or a sampled decision needs them. The
//! surfaces themselves are [`crate::shade`]'s: this module only chooses
//! among them.

pub mod bound;
mod choice;
pub mod estimate;
pub mod plan;
pub mod split;

pub use choice::Choice;

use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::raster::{self, Reject};
use crate::scene::TriangleNodes;
pub use crate::shade::Window;
use crate::shade::{Corners, DepthPlane, ShadedTriangle};
use crate::vector::Vec3q;
use estimate::{choose, Basis, Decision, Estimate};
use plan::{Child, Plan};
use split::{Piece, MAX_LEVEL};

/// What adaptive shading chose and what its decisions cost, every setup
/// counted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct AdaptiveCounts {
    /// Surfaces drawn by Gouraud.
    pub gouraud: u32,
    /// Surfaces drawn by the quadric.
    pub quadric: u32,
    /// Surfaces drawn by per-pixel Phong.
    pub phong: u32,
    /// Splits at each level: whole triangles, then their children.
    pub splits: [u32; MAX_LEVEL as usize],
    /// Pieces decided by the proven bound, without lighting.
    pub bounded: u32,
    /// Pieces decided by sampling the true lighting.
    pub sampled: u32,
    /// Pieces too small to sample and not proven: Phong.
    pub small: u32,
    /// True lightings the decisions made (13 per sampled piece).
    pub lightings: u32,
}

impl core::ops::AddAssign for AdaptiveCounts {
    fn add_assign(&mut self, o: AdaptiveCounts) {
        self.gouraud += o.gouraud;
        self.quadric += o.quadric;
        self.phong += o.phong;
        for (s, o) in self.splits.iter_mut().zip(o.splits) {
            *s += o;
        }
        self.bounded += o.bounded;
        self.sampled += o.sampled;
        self.small += o.small;
        self.lightings += o.lightings;
    }
}

impl AdaptiveCounts {
    /// Counts a surface drawn.
    pub fn count(&mut self, choice: Choice) {
        match choice {
            Choice::Gouraud => self.gouraud += 1,
            Choice::Quadric => self.quadric += 1,
            Choice::Phong => self.phong += 1,
        }
    }

    /// Counts a decision.
    fn decided(&mut self, e: &Estimate) {
        match e.basis {
            Basis::Bound => self.bounded += 1,
            Basis::Samples => self.sampled += 1,
            Basis::Small => self.small += 1,
        }
        self.lightings += e.lightings();
    }

    /// All splits made.
    #[must_use]
    pub fn total_splits(&self) -> u32 {
        self.splits.iter().sum()
    }
}

/// The root's edge midpoints, lit the first time they are asked for.
struct Midpoints<F> {
    light: Option<F>,
    value: Option<[Intensity; 3]>,
}

impl<F: FnOnce() -> [Intensity; 3]> Midpoints<F> {
    fn get(&mut self) -> [Intensity; 3] {
        if let Some(v) = self.value {
            return v;
        }
        let v = self.light.take().map_or([Intensity::ZERO; 3], |f| f());
        self.value = Some(v);
        v
    }
}

/// Everything a triangle's pieces are decided and drawn with.
struct Context<'a> {
    normal: &'a [Vec3q; 3],
    lighting: &'a Lighting,
    budget: Intensity,
    depth: DepthPlane,
    window: Window,
}

/// Shades one triangle adaptively within `budget`, handing every surface,
/// its choice and the number of surfaces the triangle is drawn with (at
/// most 16) to `draw`: the whole triangle, or pieces that together cover
/// exactly its pixels. Only pieces that reach the window's rows are set
/// up and handed; which surface a piece gets does not depend on the rows,
/// so strips of any height give the same bits. `midpoints` lights the
/// triangle's edge midpoints, asked only when needed. `kept` holds the
/// triangle's [`Plan`] across calls ([`plan::UNDECIDED`]: not made yet),
/// so later setups skip the first levels' decisions.
///
/// Out of line, so that its frame is paid for only here (the M0's 16 KiB
/// count).
///
/// # Errors
/// [`Reject`] when the triangle has no pixels.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
pub fn shade_triangle(
    nodes: &TriangleNodes,
    midpoints: impl FnOnce() -> [Intensity; 3],
    lighting: &Lighting,
    budget: Intensity,
    window: Window,
    kept: Option<&mut u16>,
    counts: &mut AdaptiveCounts,
    draw: &mut dyn FnMut(&mut ShadedTriangle, Choice, usize),
) -> Result<(), Reject> {
    // The whole triangle's culling decides rejection; its depth plane
    // serves every piece of a split.
    let corners = Corners::of(nodes);
    let (w, h) = window.size;
    let origin =
        raster::cull(&corners.position, w, h, window.cull).map(|b| (b.x_first, b.y_first))?;
    let mut cx = Context {
        normal: &nodes.normal,
        lighting,
        budget,
        depth: DepthPlane::nearest(nodes, origin),
        window,
    };
    let mut mids = Midpoints {
        light: Some(midpoints),
        value: None,
    };
    let mut root = Piece::whole(&corners, [Intensity::ZERO; 3]);
    // A plan made now keeps the root's samples: its children's midpoints.
    let mut samples = None;
    let plan = match kept.as_deref().copied().and_then(Plan::decode) {
        Some(plan) => plan,
        None => {
            let plan = make_plan(&mut root, &mut mids, &cx, counts, &mut samples);
            if let Some(k) = kept {
                *k = plan.encode();
            }
            plan
        }
    };
    let total = plan.surfaces();
    match plan {
        Plan::Whole(c) => {
            // The whole triangle as the fixed modes set it up: the same
            // bits as a root piece, one setup instead of two.
            let mut shaded =
                ShadedTriangle::new(nodes, || mids.get(), lighting, c.surface(), window);
            if let Ok(s) = &mut shaded {
                draw(s, c, total);
            }
        }
        Plan::Split(children) => {
            cx.depth = DepthPlane::of_triangle(nodes, origin);
            // The children's corners include the root's midpoints.
            root.midpoint = mids.get();
            counts.splits[0] += 1;
            let Some(kids) = root.split_corners() else {
                return Ok(());
            };
            for (i, (mut kid, child)) in kids.into_iter().zip(children).enumerate() {
                let (lo, hi) = kid.rows();
                if hi < window.rows.0 || lo > window.rows.1 {
                    continue;
                }
                match child {
                    Child::Surface(c) => {
                        if c == Choice::Quadric {
                            kid.midpoint =
                                root.child_midpoints(i, cx.normal, lighting, samples.as_ref());
                        }
                        emit(&kid, c, &cx, total, draw);
                    }
                    Child::Split => {
                        kid.midpoint =
                            root.child_midpoints(i, cx.normal, lighting, samples.as_ref());
                        split_and_emit(&kid, &cx, counts, total, draw);
                    }
                }
            }
        }
    }
    Ok(())
}

/// Decides the root and, when it splits, each child (their midpoints
/// taken from the root's samples when it was sampled); `samples` keeps the
/// root's. Every child is decided now, so the plan is the same whichever
/// strip asked first.
#[inline(never)]
fn make_plan<F: FnOnce() -> [Intensity; 3]>(
    root: &mut Piece,
    mids: &mut Midpoints<F>,
    cx: &Context<'_>,
    counts: &mut AdaptiveCounts,
    samples: &mut Option<[Intensity; 13]>,
) -> Plan {
    let (n, lighting) = (cx.normal, cx.lighting);
    let candidate = root.candidate(n, lighting, cx.budget, true);
    let estimate = choose(&candidate, || mids.get(), |w| root.truth(n, lighting, w));
    counts.decided(&estimate);
    let Decision::Split = estimate.decision else {
        let Decision::Surface(c) = estimate.decision else {
            unreachable!()
        };
        return Plan::Whole(c);
    };
    if estimate.basis == Basis::Samples {
        *samples = Some(estimate.samples);
    }
    root.midpoint = mids.get();
    let Some(kids) = root.split_corners() else {
        // No finer grid to split on: Phong is always within budget.
        return Plan::Whole(Choice::Phong);
    };
    let mut plan = [Child::Surface(Choice::Phong); 4];
    for (i, (kid, slot)) in kids.iter().zip(&mut plan).enumerate() {
        let c = kid.candidate(n, lighting, cx.budget, true);
        let kid_mids = || root.child_midpoints(i, n, lighting, samples.as_ref());
        let e = choose(&c, kid_mids, |w| kid.truth(n, lighting, w));
        counts.decided(&e);
        *slot = match e.decision {
            Decision::Surface(c) => Child::Surface(c),
            Decision::Split => Child::Split,
        };
    }
    Plan::Split(plan)
}

/// Splits `piece` (the deepest split), decides each child and draws it.
/// Not kept across setups: a piece this deep is decided where it is drawn.
#[inline(never)]
fn split_and_emit(
    piece: &Piece,
    cx: &Context<'_>,
    counts: &mut AdaptiveCounts,
    total: usize,
    draw: &mut dyn FnMut(&mut ShadedTriangle, Choice, usize),
) {
    let (n, lighting) = (cx.normal, cx.lighting);
    counts.splits[(piece.level() as usize).min(MAX_LEVEL as usize - 1)] += 1;
    let Some(kids) = piece.split_corners() else {
        emit(piece, Choice::Phong, cx, total, draw);
        return;
    };
    for (i, mut kid) in kids.into_iter().enumerate() {
        let (lo, hi) = kid.rows();
        if hi < cx.window.rows.0 || lo > cx.window.rows.1 {
            continue;
        }
        let c = kid.candidate(n, lighting, cx.budget, false);
        let mut lit = None;
        let e = choose(
            &c,
            || *lit.insert(piece.child_midpoints(i, n, lighting, None)),
            |w| kid.truth(n, lighting, w),
        );
        counts.decided(&e);
        let choice = match e.decision {
            Decision::Surface(c) => c,
            // The deepest level: a split is not offered.
            Decision::Split => Choice::Phong,
        };
        if choice == Choice::Quadric {
            kid.midpoint = lit.unwrap_or_else(|| piece.child_midpoints(i, n, lighting, None));
        }
        emit(&kid, choice, cx, total, draw);
    }
}

/// Sets up one leaf and draws it, if it has pixels in the target. Out of
/// line, so the walk's frame does not hold a [`ShadedTriangle`] (the M0's
/// 16 KiB count).
#[inline(never)]
fn emit(
    piece: &Piece,
    choice: Choice,
    cx: &Context<'_>,
    total: usize,
    draw: &mut dyn FnMut(&mut ShadedTriangle, Choice, usize),
) {
    let corners = piece.corners(cx.normal);
    let mut shaded = ShadedTriangle::piece(
        &corners,
        || piece.midpoint,
        choice.surface(),
        cx.depth,
        cx.lighting,
        cx.window,
    );
    if let Ok(s) = &mut shaded {
        draw(s, choice, total);
    }
}
