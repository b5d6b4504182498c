//! Admission: a triangle set up as its first row's strip starts (the
//! whole, or adaptive shading's pieces), drawn at once or kept in the
//! active list.

use super::dark::is_dark;
use super::rows::{draw_rows, Over};
use super::storage::{Active, OverSlot, StripBuffers};
use super::{ColourMap, FrameRenderer, Phase, PhaseClock, RenderStats};
use crate::adaptive::{self, AdaptiveCounts, AdaptiveOver, Choice};
use crate::frame::{Frame, MidpointLight, TriangleNodes};
use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::mode::{ShadingMode, Surface, SurfaceRule};
use crate::raster::Reject;
use crate::shade::{Fallback, OverNodes, OverSurface, ShadedTriangle, Window};

impl<M, K, O> FrameRenderer<'_, '_, '_, M, K, O>
where
    M: ColourMap,
    K: PhaseClock,
    O: ColourMap<Colour = M::Colour>,
{
    /// Sets up triangle `t` (or its pieces) at the strip `rows`. A piece
    /// that ends in the strip is drawn at once; one that goes on joins the
    /// active list if the list has room for every piece the mode can make,
    /// else it is drawn for this strip alone and the triangle is binned
    /// again at the next strip's first row.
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
        let FrameRenderer {
            frame,
            style,
            bins,
            heads,
            active,
            active_len,
            plans,
            stats,
            clock,
            over,
            ..
        } = self;
        let Some(nodes) = frame.triangle(usize::from(t)) else {
            stats.rejected += 1;
            return;
        };
        let height = frame.height();
        let window = Window {
            size: (frame.width(), height),
            cull: style.cull,
            rows: (rows.0, i32::MAX),
        };
        let (lighting, mut mids) = frame.split_lighting();
        let free = active.len() - *active_len;
        // Whether this triangle's surfaces go to the active list: all of
        // them or none, decided at the first (which knows how many).
        let mut to_list = None;
        let mut again = 0;
        let mut adaptive = stats.adaptive;
        let mut drawn = RenderStats::default();
        let (over_frame, mut over_rest) = match over {
            Some(o) => (Some(&mut *o.frame), Some((&mut *o.surfaces, o.palette))),
            None => (None, None),
        };
        let skip_dark = over_rest
            .as_ref()
            .is_some_and(|(_, p)| p.keeps_below_at_zero());
        let mut place = |shaded: &mut ShadedTriangle,
                         over: Option<(&OverSurface, &Lighting)>,
                         choice: Option<Choice>,
                         total: usize| {
            drawn.setups += 1;
            if shaded.fallback != Fallback::None {
                drawn.fallbacks += 1;
            }
            if let Some(c) = choice {
                drawn.adaptive.count(c);
            }
            let list = *to_list.get_or_insert(free >= total);
            if list && shaded.last_row() > rows.1 {
                active[*active_len].0 = Some(Active {
                    shaded: *shaded,
                    triangle: t,
                });
                if let Some((surfaces, _)) = &mut over_rest {
                    surfaces[*active_len] = OverSlot(over.map(|(s, _)| *s));
                }
                *active_len += 1;
                return;
            }
            let layer = match (&over, &over_rest) {
                (Some((surface, lighting)), Some((_, palette))) => Some(Over {
                    surface,
                    lighting,
                    palette: *palette,
                }),
                _ => None,
            };
            clock.enter(Phase::Spans);
            draw_rows(
                shaded,
                t,
                (lighting, style.palette),
                layer,
                rows,
                buf,
                &mut drawn,
            );
            clock.enter(Phase::Setup);
            if !shaded.is_done() {
                again += 1;
            }
        };
        let t_index = usize::from(t);
        let plan = plans.as_deref_mut().and_then(|p| p.get_mut(t_index));
        let shaded = match over_frame {
            None => shade_triangle(
                &nodes,
                || mids.lit(t_index, &nodes),
                lighting,
                style.mode,
                window,
                (plan, &mut adaptive),
                &mut |shaded, choice, total| place(shaded, None, choice, total),
            ),
            Some(layer) => shade_with_over(
                (&nodes, &mut mids, lighting),
                (layer, t_index, skip_dark),
                style.mode,
                window,
                (plan, &mut adaptive),
                &mut place,
            ),
        };
        stats.adaptive = adaptive;
        stats.absorb(&drawn);
        if shaded.is_err() {
            stats.rejected += 1;
            return;
        }
        // No room: the rest from a new setup.
        let next = rows.1 + 1;
        if again > 0 && (next as u32) < height {
            stats.resetups += again;
            bins[usize::from(t)] = heads[next as usize];
            heads[next as usize] = t;
        }
    }
}

/// Sets up and draws one triangle in a fixed `surface`. Out of line on
/// ARMv6-M, so that adaptive shading's deeper frames do not sit on its
/// triangle (the micro:bit's stack budget, `docs/design.md`).
#[cfg_attr(thumb_v6m, inline(never))]
fn shade_fixed(
    (nodes, midpoints, lighting): (&TriangleNodes, impl FnOnce() -> [Intensity; 3], &Lighting),
    surface: Surface,
    window: Window,
    draw: &mut dyn FnMut(&mut ShadedTriangle, Option<Choice>, usize),
) -> Result<(), Reject> {
    // Borrowed in place: a triangle is too big to move for free.
    match &mut ShadedTriangle::with_over(nodes, midpoints, lighting, surface, window, ()) {
        Ok((shaded, ())) => draw(shaded, None, 1),
        Err(e) => return Err(*e),
    }
    Ok(())
}

/// What a setup hands each surface to: the surface, its over layer's
/// surface and lighting, adaptive shading's choice, and how many surfaces
/// the triangle has.
type Place<'p> =
    dyn FnMut(&mut ShadedTriangle, Option<(&OverSurface, &Lighting)>, Option<Choice>, usize) + 'p;

/// Shades triangle `t` (its `nodes`, the frame's midpoints and lighting)
/// with the over layer `layer` in the same pass, in `mode`: a dark layer
/// (`skip_dark`) gets no surface. Out of line, so that a frame without
/// an over layer does not hold its frame (the micro:bit's stack budget, `docs/design.md`).
#[cfg_attr(thumb_v6m, inline(never))]
fn shade_with_over(
    (nodes, mids, lighting): (&TriangleNodes, &mut MidpointLight<'_>, &Lighting),
    (layer, t, skip_dark): (&mut Frame<'_, '_>, usize, bool),
    mode: ShadingMode,
    window: Window,
    (plan, counts): (Option<&mut u16>, &mut AdaptiveCounts),
    place: &mut Place<'_>,
) -> Result<(), Reject> {
    let layer_nodes = layer.triangle(t);
    // A dark layer is decided with, not drawn: the other keeps its bits.
    let drawn = !(skip_dark && is_dark(layer, t, mode));
    let (layer_lighting, mut layer_mids) = layer.split_lighting();
    match mode.rule() {
        SurfaceRule::Fixed(surface) => {
            let over_nodes = layer_nodes.filter(|_| drawn).map(|n| OverNodes {
                vertex: n.vertex,
                midpoints: move || layer_mids.lit(t, &n),
                lighting: layer_lighting,
            });
            let (mut shaded, over) = ShadedTriangle::with_over(
                nodes,
                || mids.lit(t, nodes),
                lighting,
                surface,
                window,
                over_nodes,
            )?;
            place(
                &mut shaded,
                over.as_ref().map(|o| (o, layer_lighting)),
                None,
                1,
            );
            Ok(())
        }
        SurfaceRule::Adaptive { budget } => {
            // Both layers' lighting together, for the decisions.
            let both = lighting
                .material()
                .with_specular_of(layer_lighting.material());
            let whole = lighting.with_material(both);
            let over = layer_nodes.map(|n| AdaptiveOver {
                vertex: n.vertex,
                midpoints: move || layer_mids.lit(t, &n),
                lighting: layer_lighting,
                whole: &whole,
                drawn,
            });
            adaptive::shade_triangle(
                nodes,
                || mids.lit(t, nodes),
                lighting,
                budget,
                window,
                plan,
                counts,
                over,
                &mut |shaded, over, choice, total| {
                    place(
                        shaded,
                        over.as_ref().map(|o| (o, layer_lighting)),
                        Some(choice),
                        total,
                    );
                },
            )
        }
    }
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
    match mode.rule() {
        SurfaceRule::Fixed(surface) => {
            shade_fixed((nodes, midpoints, lighting), surface, window, draw)
        }
        SurfaceRule::Adaptive { budget } => adaptive::shade_triangle(
            nodes,
            midpoints,
            lighting,
            budget,
            window,
            kept,
            counts,
            None::<AdaptiveOver<'_, fn() -> [Intensity; 3]>>,
            &mut |shaded, _, choice, total| draw(shaded, Some(choice), total),
        ),
    }
}
