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

use crate::frame::TriangleNodes;
use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::raster::{self, Reject};
use crate::shade::{Corners, DepthPlane, OverNodes, OverSurface, ShadedTriangle, Window};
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

/// A triangle's other layer, drawn in the same pass (the specular layer
/// of white highlights): its vertex intensities, its edge midpoints (lit
/// when asked), its lighting, and the lighting of both layers' material
/// together. Every decision is made once, for both layers, on that
/// whole lighting and the sum of the layers' nodes; each piece is then
/// drawn with a surface per layer.
#[derive(Debug)]
pub struct AdaptiveOver<'a, G> {
    /// The layer's vertex intensities.
    pub vertex: [Intensity; 3],
    /// The layer's edge midpoints, lit when asked.
    pub midpoints: G,
    /// The layer's lighting.
    pub lighting: &'a Lighting,
    /// Both layers' lighting together, for the decisions.
    pub whole: &'a Lighting,
    /// Whether the layer gets surfaces: `false` for a layer 0 at every
    /// pixel ([`crate::render::ColourMap::keeps_below_at_zero`]), decided
    /// as if it were drawn, so the other layer keeps its bits.
    pub drawn: bool,
}

/// Where a piece's corners lie, for lighting them in each layer: a
/// corner on a vertex or an edge midpoint of the whole triangle takes
/// that node's intensity (as the decisions did); any other the layer's
/// lighting at its interpolated normal.
struct Layers<'a> {
    /// Whether the second layer gets surfaces.
    drawn: bool,
    lighting: [&'a Lighting; 2],
    vertex: [[Intensity; 3]; 2],
    midpoint: [[Intensity; 3]; 2],
}

impl Layers<'_> {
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
        let vertex = [0, 1, 2].map(|c| {
            let w = p.weight[c];
            if let Some(v) = (0..3).find(|&v| w[v] == one) {
                return self.vertex[k][v];
            }
            let half = |a: usize, b: usize| one > 1 && w[a] == one / 2 && w[b] == one / 2;
            match (half(0, 1), half(1, 2), half(2, 0)) {
                (true, _, _) => self.midpoint[k][0],
                (_, true, _) => self.midpoint[k][1],
                (_, _, true) => self.midpoint[k][2],
                _ => p.truth(n, self.lighting[k], own[c]),
            }
        });
        let midpoint = match quadric {
            true => [3, 4, 5].map(|j| p.truth(n, self.lighting[k], own[j])),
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
struct Context<'a> {
    normal: &'a [Vec3q; 3],
    lighting: &'a Lighting,
    budget: Intensity,
    depth: DepthPlane,
    window: Window,
    /// Both layers, when a second is drawn in the same pass.
    layers: Option<&'a Layers<'a>>,
}

/// What a piece is handed to: its surface (and its second layer's), its
/// choice, and how many surfaces the triangle has.
pub type Draw<'d> = dyn FnMut(&mut ShadedTriangle, Option<OverSurface>, Choice, usize) + 'd;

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
/// Out of line, so that its frame is paid for only here (the micro:bit's stack budget,
/// `docs/design.md`).
///
/// # Errors
/// [`Reject`] when the triangle has no pixels.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
pub fn shade_triangle<G: FnOnce() -> [Intensity; 3]>(
    nodes: &TriangleNodes,
    midpoints: impl FnOnce() -> [Intensity; 3],
    lighting: &Lighting,
    budget: Intensity,
    window: Window,
    kept: Option<&mut u16>,
    counts: &mut AdaptiveCounts,
    over: Option<AdaptiveOver<'_, G>>,
    draw: &mut Draw<'_>,
) -> Result<(), Reject> {
    // The whole triangle's culling decides rejection; its depth plane
    // serves every piece of a split.
    let corners = Corners::of(nodes);
    let (w, h) = window.size;
    let origin =
        raster::cull(&corners.position, w, h, window.cull).map(|b| (b.x_first, b.y_first))?;
    let (decide, over_vertex, over_lighting, drawn) = match &over {
        Some(o) => (o.whole, Some(o.vertex), Some(o.lighting), o.drawn),
        None => (lighting, None, None, false),
    };
    let mut cx = Context {
        normal: &nodes.normal,
        lighting: decide,
        budget,
        depth: DepthPlane::nearest(nodes, origin),
        window,
        layers: None,
    };
    let mut mids = Midpoints {
        light: Some(midpoints),
        value: None,
    };
    let mut over_mids = over.map(|o| Midpoints {
        light: Some(o.midpoints),
        value: None,
    });
    // The decisions see the layers' sum.
    let mut decision_mids = || {
        let first = mids.get();
        match &mut over_mids {
            Some(m) => sum(first, m.get()),
            None => first,
        }
    };
    let decision_vertex = over_vertex.map_or(corners.vertex, |v| sum(corners.vertex, v));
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
            let over_nodes = match (over_vertex, over_lighting, &mut over_mids) {
                (Some(vertex), Some(lighting), Some(m)) if drawn => Some(OverNodes {
                    vertex,
                    midpoints: || m.get(),
                    lighting,
                }),
                _ => None,
            };
            let whole = (nodes, lighting, window);
            draw_whole(whole, || mids.get(), over_nodes, (c, total), draw);
        }
        Plan::Split(children) => {
            cx.depth = DepthPlane::of_triangle(nodes, origin);
            // The children's corners include the root's midpoints.
            root.midpoint = decision_mids();
            counts.splits[0] += 1;
            let split = (&root, children, samples.as_ref());
            match (over_vertex, over_lighting, &mut over_mids) {
                (Some(vertex), Some(second), Some(m)) => {
                    let first = (lighting, &nodes.vertex, &mut mids);
                    let layers = (drawn, first, (second, &vertex, m));
                    draw_children_layers(split, &cx, layers, counts, (total, draw));
                }
                _ => draw_children(split, &cx, counts, (total, draw)),
            }
        }
    }
    Ok(())
}

/// Draws the children of the split `root` as `children` plans them: a
/// surface, or another split. Out of line, so that the decisions' frame
/// does not hold the four children (the micro:bit's stack budget, `docs/design.md`).
#[inline(never)]
fn draw_children(
    (root, children, samples): (&Piece, [Child; 4], Option<&[Intensity; 13]>),
    cx: &Context<'_>,
    counts: &mut AdaptiveCounts,
    (total, draw): (usize, &mut Draw<'_>),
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

/// [`draw_children`] with a surface for each of two layers: each layer's
/// lighting, vertex intensities and whole-triangle midpoints. Out of
/// line, so that a triangle of one layer does not hold the layers.
#[inline(never)]
#[allow(clippy::type_complexity)]
fn draw_children_layers<F: FnOnce() -> [Intensity; 3], G: FnOnce() -> [Intensity; 3]>(
    split: (&Piece, [Child; 4], Option<&[Intensity; 13]>),
    cx: &Context<'_>,
    (drawn, first, second): (
        bool,
        (&Lighting, &[Intensity; 3], &mut Midpoints<F>),
        (&Lighting, &[Intensity; 3], &mut Midpoints<G>),
    ),
    counts: &mut AdaptiveCounts,
    draw: (usize, &mut Draw<'_>),
) {
    let layers = Layers {
        drawn,
        lighting: [first.0, second.0],
        vertex: [*first.1, *second.1],
        midpoint: [first.2.get(), second.2.get()],
    };
    let cx = Context {
        layers: Some(&layers),
        ..*cx
    };
    draw_children(split, &cx, counts, draw);
}

/// Sets up the whole triangle `nodes` with choice `c` (and its other
/// layer, `over`) and draws it. Out of line, so that the decisions'
/// frame does not hold a [`ShadedTriangle`] (the micro:bit's stack budget, `docs/design.md`).
#[inline(never)]
fn draw_whole<F: FnOnce() -> [Intensity; 3]>(
    (nodes, lighting, window): (&TriangleNodes, &Lighting, Window),
    midpoints: impl FnOnce() -> [Intensity; 3],
    over: Option<OverNodes<'_, F>>,
    (c, total): (Choice, usize),
    draw: &mut Draw<'_>,
) {
    let shaded = ShadedTriangle::with_over(nodes, midpoints, lighting, c.surface(), window, over);
    if let Ok((mut s, o)) = shaded {
        draw(&mut s, o, c, total);
    }
}

/// Decides the root and, when it splits, each child (their midpoints
/// taken from the root's samples when it was sampled); `samples` keeps the
/// root's. Every child is decided now, so the plan is the same whichever
/// strip asked first.
#[inline(never)]
fn make_plan(
    root: &mut Piece,
    mids: &mut dyn FnMut() -> [Intensity; 3],
    cx: &Context<'_>,
    counts: &mut AdaptiveCounts,
    samples: &mut Option<[Intensity; 13]>,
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
fn split_and_emit(
    piece: &Piece,
    cx: &Context<'_>,
    counts: &mut AdaptiveCounts,
    total: usize,
    draw: &mut Draw<'_>,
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
fn emit(piece: &Piece, choice: Choice, cx: &Context<'_>, total: usize, draw: &mut Draw<'_>) {
    match cx.layers {
        Some(layers) => emit_layers(piece, choice, cx, layers, (total, draw)),
        None => emit_one(piece, choice, cx, total, draw),
    }
}

/// [`emit`] of one layer.
#[inline(never)]
fn emit_one(piece: &Piece, choice: Choice, cx: &Context<'_>, total: usize, draw: &mut Draw<'_>) {
    let corners = piece.corners(cx.normal);
    // Borrowed in place: a triangle is too big to move for free.
    let shaded = &mut ShadedTriangle::piece_with_over(
        (&corners, cx.depth),
        || piece.midpoint,
        choice.surface(),
        cx.lighting,
        cx.window,
        (),
    );
    if let Ok((s, ())) = shaded {
        draw(s, None, choice, total);
    }
}

/// [`emit`] with a surface for each of `layers`. Out of line, so that a
/// leaf of one layer does not hold this frame.
#[inline(never)]
fn emit_layers(
    piece: &Piece,
    choice: Choice,
    cx: &Context<'_>,
    layers: &Layers<'_>,
    (total, draw): (usize, &mut Draw<'_>),
) {
    let corners = piece.corners(cx.normal);
    let quadric = choice == Choice::Quadric;
    let first = layers.relit(piece, cx.normal, 0, quadric);
    let second = layers
        .drawn
        .then(|| layers.relit(piece, cx.normal, 1, quadric));
    let over = second.map(|(vertex, midpoint)| OverNodes {
        vertex,
        midpoints: move || midpoint,
        lighting: layers.lighting[1],
    });
    let shaded = ShadedTriangle::piece_with_over(
        (
            &Corners {
                vertex: first.0,
                ..corners
            },
            cx.depth,
        ),
        || first.1,
        choice.surface(),
        layers.lighting[0],
        cx.window,
        over,
    );
    if let Ok((mut s, o)) = shaded {
        draw(&mut s, o, choice, total);
    }
}
