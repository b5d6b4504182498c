//! Admission: a triangle set up as its first row's strip starts (the
//! whole, or adaptive shading's pieces), with a surface for each layer,
//! drawn at once or kept in the active list.

use super::dark::is_dark;
use super::rows::{draw_rows, StripRows};
use super::storage::{Active, StripBuffers};
use super::{FrameRenderer, LayerColours, Phase, PhaseClock};
use crate::adaptive::plan::Plan;
use crate::adaptive::{self, AdaptiveCounts, Choice, TriangleLayers};
use crate::frame::TriangleNodes;
use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::mode::{ShadingMode, Surface, SurfaceRule};
use crate::raster::Reject;
use crate::shade::{CornerSource, Fallback, LayerLight, ShadedTriangle, Window};

impl<M, K, const L: usize> FrameRenderer<'_, '_, '_, M, K, L>
where
    M: LayerColours<L>,
    K: PhaseClock,
{
    /// Sets up triangle `t` (or its pieces) at the strip `rows`, with a
    /// surface for each of its layers. A piece that ends in the strip is
    /// drawn at once; one that goes on joins the active list if the list
    /// has room for every piece the mode can make, else it is drawn for
    /// this strip alone and the triangle is binned again at the next
    /// strip's first row. A triangle cut at the near plane is set up as
    /// its one or two pieces in front of it ([`Frame::near_pieces`]).
    ///
    /// Out of line on ARMv6-M, so its frame is not added to its caller's
    /// (the micro:bit's stack budget, `docs/design.md`).
    #[cfg_attr(thumb_v6m, inline(never))]
    pub(super) fn admit(
        &mut self,
        t: u16,
        rows: (i32, i32),
        buf: &mut StripBuffers<'_, M::Colour>,
    ) {
        let Some(nodes) = self.frames[0].triangle(usize::from(t)) else {
            return self.admit_cut(t, rows, buf);
        };
        let mut listing = Listing::new(0);
        match self.set_up(t, (&nodes, None), &mut listing, rows, buf) {
            Ok(()) => self.bin_again(t, listing.again, rows),
            Err(_) => self.stats.rejected += 1,
        }
    }

    /// [`FrameRenderer::admit`] of a triangle with a corner that does not
    /// project: its pieces in front of the near plane, their midpoints lit
    /// per piece and decided afresh at each setup (one plan cannot hold
    /// two). Out of line, so that the common path's frame does not hold
    /// them.
    #[inline(never)]
    fn admit_cut(&mut self, t: u16, rows: (i32, i32), buf: &mut StripBuffers<'_, M::Colour>) {
        let pieces = self.frames[0].near_pieces(usize::from(t));
        let Some(first) = pieces.first() else {
            self.stats.rejected += 1;
            return;
        };
        // Every layer's light at the pieces' corners: the first frame's
        // with the pieces, each later layer's from the same unit normals
        // (its vertices lit from the first frame's normals, so a corner
        // that is a vertex gets the bits of its node), without cutting
        // the triangle again.
        let mut vertex = [[first.vertex; L]; 2];
        for (p, piece) in pieces.iter().enumerate() {
            vertex[p][0] = piece.vertex;
            for (k, frame) in self.frames.iter().enumerate().skip(1) {
                vertex[p][k] = piece.normal.map(|n| frame.lighting().intensity(n));
            }
        }
        // The pieces go to the list together: room for the most surfaces
        // each can have.
        let most = match self.style.mode.rule() {
            SurfaceRule::Adaptive { .. } => Plan::MOST_SURFACES,
            SurfaceRule::Fixed(_) => 1,
        };
        let mut listing = Listing::new(pieces.len() * most);
        let mut shown = false;
        for (nodes, light) in pieces.iter().zip(&vertex) {
            shown |= self
                .set_up(t, (nodes, Some(light)), &mut listing, rows, buf)
                .is_ok();
        }
        match shown {
            true => self.bin_again(t, listing.again, rows),
            false => self.stats.rejected += 1,
        }
    }

    /// Bins triangle `t` again at the next strip's first row when `again`
    /// of its surfaces were drawn for this strip alone (no room in the
    /// active list): the rest from a new setup.
    #[inline(always)]
    fn bin_again(&mut self, t: u16, again: u32, rows: (i32, i32)) {
        let next = rows.1 + 1;
        if again > 0 && (next as u32) < self.frames[0].height() {
            self.stats.resetups += again;
            self.bins[usize::from(t)] = self.heads[next as usize];
            self.heads[next as usize] = t;
        }
    }

    /// Sets up `nodes`, triangle `t` or a piece of it, with a surface for
    /// each layer, drawing or listing each as `listing` decides. A piece
    /// (`light`: every layer's light at its corners) has its midpoints
    /// lit from its nodes and keeps no plan.
    ///
    /// # Errors
    /// [`Reject`] when it has no pixels.
    #[inline(always)]
    fn set_up(
        &mut self,
        t: u16,
        (nodes, piece): (&TriangleNodes, Option<&[[Intensity; 3]; L]>),
        listing: &mut Listing,
        rows: (i32, i32),
        buf: &mut StripBuffers<'_, M::Colour>,
    ) -> Result<(), Reject> {
        let FrameRenderer {
            frames,
            style,
            active,
            active_len,
            plans,
            stats,
            decisions,
            clock,
            ..
        } = self;
        let t_index = usize::from(t);
        let (width, height) = (frames[0].width(), frames[0].height());
        let window = Window {
            size: (width, height),
            cull: style.cull,
            rows: (rows.0, i32::MAX),
        };
        // Each later layer's nodes (the same corners, its own light), and
        // whether it is drawn: a layer 0 at every pixel is decided with,
        // not drawn, so the others keep their bits. A piece is never
        // proven dark.
        let count = frames.len();
        let mut vertex = piece.copied().unwrap_or([nodes.vertex; L]);
        let mut drawn = 1u32;
        for k in 1..count {
            if piece.is_some() {
                drawn |= 1 << k;
                continue;
            }
            let Some(n) = frames[k].triangle(t_index) else {
                continue;
            };
            vertex[k] = n.vertex;
            if !(style.palette.skips_dark_layer(k) && is_dark(frames[k], t_index, style.mode)) {
                drawn |= 1 << k;
            }
        }
        let mut lit: heapless::Vec<_, L> = frames.iter_mut().map(|f| f.split_lighting()).collect();
        let lightings: [&Lighting; L] = core::array::from_fn(|k| lit.get(k).unwrap_or(&lit[0]).0);
        let free = active.len() - *active_len;
        let strip = StripRows {
            top: rows.0,
            bottom: rows.1,
            width: width as usize,
        };
        let Listing {
            to_list,
            again,
            reserve,
        } = listing;
        let mut place = |shaded: &mut ShadedTriangle<L>, choice: Option<Choice>, total: usize| {
            stats.setups += 1;
            if shaded.fallback != Fallback::None {
                stats.fallbacks += 1;
            }
            if let Some(c) = choice {
                stats.adaptive.count(c);
            }
            let list = *to_list.get_or_insert(free >= total.max(*reserve));
            if list && shaded.last_row() > rows.1 {
                active[*active_len].0 = Some(Active {
                    shaded: *shaded,
                    triangle: t,
                });
                *active_len += 1;
                return;
            }
            clock.enter(Phase::Spans);
            draw_rows((shaded, t), &lightings, style.palette, strip, buf, stats);
            clock.enter(Phase::Setup);
            if !shaded.is_done() {
                *again += 1;
            }
        };
        let plan = match piece {
            None => plans.as_deref_mut().and_then(|p| p.get_mut(t_index)),
            Some(_) => None,
        };
        let light = core::array::from_fn(|k| LayerLight {
            vertex: vertex[k],
            lighting: lightings[k],
        });
        // Adaptive shading decides once for every layer, on their
        // lighting together.
        let adaptive_layers =
            count > 1 && matches!(style.mode.rule(), SurfaceRule::Adaptive { .. });
        let whole = adaptive_layers.then(|| {
            (1..count).fold(*lightings[0], |w, k| {
                let both = w.material().with_specular_of(lightings[k].material());
                w.with_material(both)
            })
        });
        let layers = TriangleLayers {
            light,
            count,
            drawn,
            whole: whole.as_ref().unwrap_or(lightings[0]),
        };
        let midpoints = |k: usize| match lit.get_mut(k) {
            Some((_, mids)) if piece.is_some() => mids.of_piece(nodes),
            Some((_, mids)) => mids.lit(t_index, nodes),
            None => [Intensity::ZERO; 3],
        };
        shade_layers(
            (nodes, CornerSource::Projected),
            &layers,
            midpoints,
            (style.mode, window),
            (plan, decisions),
            &mut place,
        )
    }
}

/// Whether a triangle's surfaces go to the active list: all of them or
/// none, decided at the first, which knows how many the triangle has
/// (`reserve`: how many its pieces may have); and how many were drawn
/// for the strip alone, to set up again.
#[derive(Debug)]
struct Listing {
    to_list: Option<bool>,
    again: u32,
    reserve: usize,
}

impl Listing {
    const fn new(reserve: usize) -> Listing {
        Listing {
            to_list: None,
            again: 0,
            reserve,
        }
    }
}

/// What a setup hands each surface to: the triangle's surfaces, adaptive
/// shading's choice, and how many surfaces the triangle has.
type Place<'p, const L: usize> = dyn FnMut(&mut ShadedTriangle<L>, Option<Choice>, usize) + 'p;

/// Shades one triangle of `layers` in `mode`, handing every surface it is
/// drawn with to `place`.
fn shade_layers<const L: usize>(
    (nodes, source): (&TriangleNodes, CornerSource),
    layers: &TriangleLayers<'_, L>,
    midpoints: impl FnMut(usize) -> [Intensity; 3],
    (mode, window): (ShadingMode, Window),
    (kept, counts): (Option<&mut u16>, &mut AdaptiveCounts),
    place: &mut Place<'_, L>,
) -> Result<(), Reject> {
    match mode.rule() {
        SurfaceRule::Fixed(surface) => {
            shade_fixed((nodes, source), layers, midpoints, (surface, window), place)
        }
        SurfaceRule::Adaptive { budget } => adaptive::shade_triangle(
            nodes,
            layers,
            midpoints,
            budget,
            window,
            kept,
            counts,
            &mut |shaded, choice, total| place(shaded, Some(choice), total),
        ),
    }
}

/// Sets up and draws one triangle in a fixed `surface`, a surface for
/// each drawn layer. Out of line on ARMv6-M, so that adaptive shading's
/// deeper frames do not sit on its triangle (the micro:bit's stack
/// budget, `docs/design.md`).
#[cfg_attr(thumb_v6m, inline(never))]
fn shade_fixed<const L: usize>(
    nodes: (&TriangleNodes, CornerSource),
    layers: &TriangleLayers<'_, L>,
    midpoints: impl FnMut(usize) -> [Intensity; 3],
    (surface, window): (Surface, Window),
    place: &mut Place<'_, L>,
) -> Result<(), Reject> {
    let drawn = layers.drawn_lights();
    // Borrowed in place: a triangle is too big to move for free.
    match &mut ShadedTriangle::layered_from(nodes, &drawn, midpoints, surface, window) {
        Ok(shaded) => place(shaded, None, 1),
        Err(e) => return Err(*e),
    }
    Ok(())
}

/// Shades one triangle in `mode`, handing every surface it is drawn with
/// (and, in adaptive shading, its choice and how many surfaces the
/// triangle has) to `draw`: the whole triangle, or the pieces adaptive
/// shading split it into. `midpoints` is asked only where a surface or a
/// decision needs them; `kept` is the triangle's plan and `counts`
/// adaptive shading's tally (adaptive shading only).
///
/// # Errors
/// [`Reject`] when the triangle has no pixels.
pub fn shade_triangle(
    nodes: &TriangleNodes,
    midpoints: impl FnOnce() -> [Intensity; 3],
    lighting: &Lighting,
    mode: ShadingMode,
    window: Window,
    (kept, counts): (Option<&mut u16>, &mut AdaptiveCounts),
    draw: &mut dyn FnMut(&mut ShadedTriangle, Option<Choice>, usize),
) -> Result<(), Reject> {
    let layers = TriangleLayers {
        light: [LayerLight {
            vertex: nodes.vertex,
            lighting,
        }],
        count: 1,
        drawn: 1,
        whole: lighting,
    };
    let mut once = Some(midpoints);
    let midpoints = move |_| once.take().map_or([Intensity::ZERO; 3], |f| f());
    shade_layers(
        (nodes, CornerSource::Given),
        &layers,
        midpoints,
        (mode, window),
        (kept, counts),
        draw,
    )
}
