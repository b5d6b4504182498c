//! Adaptive shading: per triangle (or piece of one), the cheapest surface
//! that stays within an error budget of per-pixel Phong.
//!
//! - [`bound`] proves from the corner normals alone, without lighting,
//!   how far Gouraud and the quadric can stray from Phong;
//! - [`estimate`] decides from that bound, and samples the true lighting
//!   only where no bound settles the piece;
//! - [`split`] cuts a triangle at its edge midpoints into four pieces that
//!   cover exactly its pixels, two levels deep;
//! - [`upper`] is the bound's arithmetic: integers that only round up;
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
pub mod upper;

pub use choice::Choice;

use crate::frame::TriangleNodes;
use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::raster::{self, Reject};
use crate::shade::{Corners, DepthPlane, LayerLight, ShadedTriangle, Window};
use crate::vector::Vec3q;
use estimate::{choose, Basis, Decision, Estimate, Samples};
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
    /// Pieces too small for a decision to pay: Phong, undecided.
    pub undecided: u32,
    /// True lightings the decisions made (nine per sampled piece).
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
        self.undecided += o.undecided;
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
            Basis::Undecided => self.undecided += 1,
        }
        self.lightings += e.lightings();
    }

    /// All splits made.
    #[must_use]
    pub fn total_splits(&self) -> u32 {
        self.splits.iter().sum()
    }
}

/// The root's edge midpoints in each layer, each lit the first time it
/// is asked for.
struct Midpoints<F, const L: usize> {
    light: F,
    value: [Option<[Intensity; 3]>; L],
}

impl<F: FnMut(usize) -> [Intensity; 3], const L: usize> Midpoints<F, L> {
    fn get(&mut self, k: usize) -> [Intensity; 3] {
        if let Some(v) = self.value[k] {
            return v;
        }
        let v = (self.light)(k);
        self.value[k] = Some(v);
        v
    }
}

/// The layers of a triangle drawn in one pass (the white highlights'
/// diffuse and specular, say): each layer's vertex intensities and
/// lighting. Every decision is made once, for all layers, on their
/// lighting together (`whole`) and the sum of their nodes; each piece is
/// then drawn with a surface per layer.
#[derive(Clone, Copy, Debug)]
pub struct TriangleLayers<'a, const L: usize> {
    /// Each layer's vertex intensities and lighting; those from `count`
    /// on are not read.
    pub light: [LayerLight<'a>; L],
    /// How many layers there are, 1 to `L`.
    pub count: usize,
    /// Bit `k`: layer `k` (from 1 on; the first is always drawn) gets
    /// surfaces. A layer 0 at every pixel
    /// ([`crate::render::LayerColours::skips_dark_layer`]) is decided
    /// with, as if drawn, so that the others keep their bits.
    pub drawn: u32,
    /// All layers' lighting together, for the decisions (the first
    /// layer's own, when it is alone).
    pub whole: &'a Lighting,
}

impl<'a, const L: usize> TriangleLayers<'a, L> {
    /// Whether layer `k` gets surfaces: the first always, a later one
    /// below `count` when its bit in `drawn` is set.
    #[inline]
    #[must_use]
    pub fn is_drawn(&self, k: usize) -> bool {
        k < self.count.clamp(1, L) && (k == 0 || self.drawn & (1 << k) != 0)
    }

    /// Each layer's light where it gets surfaces, `None` where not: what
    /// a setup of the whole triangle takes.
    #[inline]
    #[must_use]
    pub fn drawn_lights(&self) -> [Option<LayerLight<'a>>; L] {
        core::array::from_fn(|k| self.is_drawn(k).then_some(self.light[k]))
    }
}

/// Where a piece's corners lie, for lighting them in each layer: a
/// corner on a vertex or an edge midpoint of the whole triangle takes
/// that node's intensity (as the decisions did); any other the layer's
/// lighting at its interpolated normal.
struct Layers<'a, const L: usize> {
    /// The triangle's layers.
    of: &'a TriangleLayers<'a, L>,
    /// Each layer's whole-triangle edge midpoints.
    midpoint: [[Intensity; 3]; L],
}

impl<const L: usize> Layers<'_, L> {
    /// Piece `p`'s corner intensities in layer `k`, and its edge
    /// midpoints when `quadric` asks for them.
    fn relit(
        &self,
        p: &Piece,
        n: &[Vec3q; 3],
        k: usize,
        quadric: bool,
    ) -> ([Intensity; 3], [Intensity; 3]) {
        let own = split::OWN;
        let one = 1u8 << p.level();
        let light = &self.of.light[k];
        let vertex = [0, 1, 2].map(|c| {
            let w = p.weight[c];
            if let Some(v) = (0..3).find(|&v| w[v] == one) {
                return light.vertex[v];
            }
            let half = |a: usize, b: usize| one > 1 && w[a] == one / 2 && w[b] == one / 2;
            match (half(0, 1), half(1, 2), half(2, 0)) {
                (true, _, _) => self.midpoint[k][0],
                (_, true, _) => self.midpoint[k][1],
                (_, _, true) => self.midpoint[k][2],
                _ => p.truth(n, light.lighting, own[c]),
            }
        });
        let midpoint = match quadric {
            true => [3, 4, 5].map(|j| p.truth(n, light.lighting, own[j])),
            false => [Intensity::ZERO; 3],
        };
        (vertex, midpoint)
    }
}

/// The sum of two layers' intensities.
fn sum(a: [Intensity; 3], b: [Intensity; 3]) -> [Intensity; 3] {
    [0, 1, 2].map(|k| Intensity::from_bits(a[k].to_bits().saturating_add(b[k].to_bits())))
}

/// Everything a triangle's pieces are decided and drawn with.
struct Context<'a, const L: usize> {
    normal: &'a [Vec3q; 3],
    lighting: &'a Lighting,
    budget: Intensity,
    depth: DepthPlane,
    window: Window,
    /// Every layer, when more than one is drawn in the same pass.
    layers: Option<&'a Layers<'a, L>>,
}

/// What a piece is handed to: its surfaces (one per layer), its choice,
/// and how many surfaces the triangle has.
pub type Draw<'d, const L: usize> = dyn FnMut(&mut ShadedTriangle<L>, Choice, usize) + 'd;

/// Shades one triangle adaptively within `budget`, handing every surface,
/// its choice and the number of surfaces the triangle is drawn with (at
/// most 16) to `draw`: the whole triangle, or pieces that together cover
/// exactly its pixels, each with a surface per drawn layer of `layers`.
/// Only pieces that reach the window's rows are set up and handed; which
/// surface a piece gets does not depend on the rows, so strips of any
/// height give the same bits. `midpoints(k)` lights layer `k`'s edge
/// midpoints, asked only when needed. `kept` holds the triangle's
/// [`Plan`] across calls ([`plan::UNDECIDED`]: not made yet), so later
/// setups skip the first levels' decisions.
///
/// Out of line, so that its frame is paid for only here (the micro:bit's
/// stack budget, `docs/design.md`).
///
/// # Errors
/// [`Reject`] when the triangle has no pixels.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
pub fn shade_triangle<const L: usize>(
    nodes: &TriangleNodes,
    layers: &TriangleLayers<'_, L>,
    midpoints: impl FnMut(usize) -> [Intensity; 3],
    budget: Intensity,
    window: Window,
    kept: Option<&mut u16>,
    counts: &mut AdaptiveCounts,
    draw: &mut Draw<'_, L>,
) -> Result<(), Reject> {
    // The whole triangle's culling decides rejection; its depth plane
    // serves every piece of a split.
    let corners = Corners::of(nodes);
    let (w, h) = window.size;
    let origin =
        raster::cull(&corners.position, w, h, window.cull).map(|b| (b.x_first, b.y_first))?;
    let count = layers.count.clamp(1, L);
    let mut cx = Context {
        normal: &nodes.normal,
        lighting: layers.whole,
        budget,
        depth: DepthPlane::nearest(nodes, origin),
        window,
        layers: None,
    };
    let mut mids = Midpoints {
        light: midpoints,
        value: [None; L],
    };
    // The decisions see the layers' sum.
    let mut decision_mids = || (1..count).fold(mids.get(0), |s, k| sum(s, mids.get(k)));
    let decision_vertex = (1..count).fold(layers.light[0].vertex, |s, k| {
        sum(s, layers.light[k].vertex)
    });
    let mut root = Piece::whole(
        &Corners {
            vertex: decision_vertex,
            ..corners
        },
        [Intensity::ZERO; 3],
    );
    // A plan made now keeps the root's samples: its children's midpoints.
    let mut samples = None;
    let plan = match kept.as_deref().copied().and_then(Plan::decode) {
        Some(plan) => plan,
        None => {
            let plan = make_plan(&mut root, &mut decision_mids, &cx, counts, &mut samples);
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
            let drawn = layers.drawn_lights();
            draw_whole((nodes, &drawn, window), |k| mids.get(k), (c, total), draw);
        }
        Plan::Split(children) => {
            cx.depth = DepthPlane::of_triangle(nodes, origin);
            // The children's corners include the root's midpoints.
            root.midpoint = decision_mids();
            counts.splits[0] += 1;
            let split = (&root, children, samples.as_ref());
            if count == 1 {
                draw_children(split, &cx, counts, (total, draw));
            } else {
                let midpoint = core::array::from_fn(|k| match k < count {
                    true => mids.get(k),
                    false => [Intensity::ZERO; 3],
                });
                let every = Layers {
                    of: layers,
                    midpoint,
                };
                draw_children_layers(split, &cx, &every, counts, (total, draw));
            }
        }
    }
    Ok(())
}

/// Draws the children of the split `root` as `children` plans them: a
/// surface, or another split. Out of line, so that the decisions' frame
/// does not hold the four children (the micro:bit's stack budget, `docs/design.md`).
#[inline(never)]
fn draw_children<const L: usize>(
    (root, children, samples): (&Piece, [Child; 4], Option<&Samples>),
    cx: &Context<'_, L>,
    counts: &mut AdaptiveCounts,
    (total, draw): (usize, &mut Draw<'_, L>),
) {
    let Some(kids) = root.split_corners() else {
        return;
    };
    // By reference: an array's iterator would copy the four pieces.
    for (i, (kid, &child)) in kids.iter().zip(&children).enumerate() {
        let mut kid = *kid;
        let (lo, hi) = kid.rows();
        if hi < cx.window.rows.0 || lo > cx.window.rows.1 {
            continue;
        }
        match child {
            Child::Surface(c) => {
                if c == Choice::Quadric {
                    kid.midpoint = root.child_midpoints(i, cx.normal, cx.lighting, samples);
                }
                emit(&kid, c, cx, total, draw);
            }
            Child::Split => {
                kid.midpoint = root.child_midpoints(i, cx.normal, cx.lighting, samples);
                split_and_emit(&kid, cx, counts, total, draw);
            }
        }
    }
}

/// [`draw_children`] with a surface for each of `layers`. Out of line,
/// so that a triangle of one layer does not hold the layers.
#[inline(never)]
fn draw_children_layers<const L: usize>(
    split: (&Piece, [Child; 4], Option<&Samples>),
    cx: &Context<'_, L>,
    layers: &Layers<'_, L>,
    counts: &mut AdaptiveCounts,
    draw: (usize, &mut Draw<'_, L>),
) {
    let cx = Context {
        layers: Some(layers),
        ..*cx
    };
    draw_children(split, &cx, counts, draw);
}

/// Sets up the whole triangle `nodes` with choice `c`, a surface for each
/// of `layers`, and draws it. Out of line, so that the decisions' frame
/// does not hold a [`ShadedTriangle`] (the micro:bit's stack budget,
/// `docs/design.md`).
#[inline(never)]
fn draw_whole<const L: usize>(
    (nodes, layers, window): (&TriangleNodes, &[Option<LayerLight<'_>>; L], Window),
    midpoints: impl FnMut(usize) -> [Intensity; 3],
    (c, total): (Choice, usize),
    draw: &mut Draw<'_, L>,
) {
    // Borrowed in place: a triangle is too big to move for free.
    if let Ok(s) = &mut ShadedTriangle::layered(nodes, layers, midpoints, c.surface(), window) {
        draw(s, c, total);
    }
}

/// Decides the root and, when it splits, each child (their midpoints
/// taken from the root's samples when it was sampled); `samples` keeps the
/// root's. Every child is decided now, so the plan is the same whichever
/// strip asked first.
#[inline(never)]
fn make_plan<const L: usize>(
    root: &mut Piece,
    mids: &mut dyn FnMut() -> [Intensity; 3],
    cx: &Context<'_, L>,
    counts: &mut AdaptiveCounts,
    samples: &mut Option<Samples>,
) -> Plan {
    let (n, lighting) = (cx.normal, cx.lighting);
    let candidate = root.candidate(n, lighting, cx.budget, true);
    let estimate = choose(&candidate, &mut *mids, |w| root.truth(n, lighting, w));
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
    root.midpoint = mids();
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
fn split_and_emit<const L: usize>(
    piece: &Piece,
    cx: &Context<'_, L>,
    counts: &mut AdaptiveCounts,
    total: usize,
    draw: &mut Draw<'_, L>,
) {
    let (n, lighting) = (cx.normal, cx.lighting);
    counts.splits[(piece.level() as usize).min(MAX_LEVEL as usize - 1)] += 1;
    let Some(kids) = piece.split_corners() else {
        emit(piece, Choice::Phong, cx, total, draw);
        return;
    };
    // By reference: an array's iterator would copy the four pieces.
    for (i, kid) in kids.iter().enumerate() {
        let mut kid = *kid;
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

/// Sets up one leaf and draws it, if it has pixels in the target (with a
/// surface for each layer, when there are two), out of line, so the
/// walk's frame does not hold a [`ShadedTriangle`] (the micro:bit's stack budget,
/// `docs/design.md`).
#[inline(always)]
fn emit<const L: usize>(
    piece: &Piece,
    choice: Choice,
    cx: &Context<'_, L>,
    total: usize,
    draw: &mut Draw<'_, L>,
) {
    match cx.layers {
        Some(layers) => emit_layers(piece, choice, cx, layers, (total, draw)),
        None => emit_one(piece, choice, cx, total, draw),
    }
}

/// [`emit`] of one layer: the piece's own corner intensities, those the
/// decisions used.
#[inline(never)]
fn emit_one<const L: usize>(
    piece: &Piece,
    choice: Choice,
    cx: &Context<'_, L>,
    total: usize,
    draw: &mut Draw<'_, L>,
) {
    let corners = piece.corners(cx.normal);
    let first = LayerLight {
        vertex: corners.vertex,
        lighting: cx.lighting,
    };
    let layers = core::array::from_fn(|k| (k == 0).then_some(first));
    // Borrowed in place: a triangle is too big to move for free.
    let shaded = &mut ShadedTriangle::piece_layered(
        (&corners, cx.depth),
        &layers,
        |_| piece.midpoint,
        choice.surface(),
        cx.window,
    );
    if let Ok(s) = shaded {
        draw(s, choice, total);
    }
}

/// [`emit`] with a surface for each drawn layer of `layers`, its corners
/// lit in each. Out of line, so that a leaf of one layer does not hold
/// this frame.
#[inline(never)]
fn emit_layers<const L: usize>(
    piece: &Piece,
    choice: Choice,
    cx: &Context<'_, L>,
    layers: &Layers<'_, L>,
    (total, draw): (usize, &mut Draw<'_, L>),
) {
    let corners = piece.corners(cx.normal);
    let quadric = choice == Choice::Quadric;
    // The first layer is always relit: it is the corners' intensities.
    let lit: [Option<([Intensity; 3], [Intensity; 3])>; L] = core::array::from_fn(|k| {
        layers
            .of
            .is_drawn(k)
            .then(|| layers.relit(piece, cx.normal, k, quadric))
    });
    let light = core::array::from_fn(|k| {
        let (vertex, _) = lit[k]?;
        Some(LayerLight {
            vertex,
            lighting: layers.of.light[k].lighting,
        })
    });
    let first = lit[0].map_or(corners.vertex, |(vertex, _)| vertex);
    let shaded = &mut ShadedTriangle::piece_layered(
        (
            &Corners {
                vertex: first,
                ..corners
            },
            cx.depth,
        ),
        &light,
        |k| lit[k].map_or([Intensity::ZERO; 3], |(_, midpoint)| midpoint),
        choice.surface(),
        cx.window,
    );
    if let Ok(s) = shaded {
        draw(s, choice, total);
    }
}
