//! One triangle, or one piece of one, shaded with a surface already
//! chosen, all through the one rasteriser so comparisons are fair: per
//! triangle a [`ShadedTriangle`] (raster setup, depth plane and the
//! surface's coefficients), per row [`ShadedTriangle::shade_row`].
//!
//! | surface             | setup per triangle            | per pixel                       |
//! |---------------------|-------------------------------|---------------------------------|
//! | `Flat`              | 1 lighting (mean normal)      | none (a constant)               |
//! | `Gouraud`           | plane through 3 vertex values | 1 add                           |
//! | `Phong`             | 3 planes of normal components | 3 adds, normalise, formula (1)  |
//! | `Quadric(method)`   | six-node fit (2)              | the span method                 |
//!
//! A quadric proven in range over its triangle's bounding rectangle (plus
//! the reach of its last segment) runs unguarded; any other runs every span
//! through the span guard. Only when the fit itself fails (a coefficient
//! beyond Q16.16: slivers, sub-pixel triangles) does the triangle fall
//! back, quadric to Gouraud to flat, and the fallback is counted.

mod depth_plane;
mod phong;

pub use depth_plane::DepthPlane;
use phong::{phong_row, phong_rows};

use crate::frame::TriangleNodes;
use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::mode::Surface;
use crate::point::GridTriangle;
use crate::quadric::{FitFrame, Nodes, Plane, Quadric, WideQuadric};
use crate::raster::{cull, cull_within_band, Cull, Reject, Setup, Walker};
use crate::span::wide::fill_wide;
use crate::span::{fill_span, CheckedQuadric, SpanMethod, SpanPath};
use crate::vector::Vec3q;

/// Fraction bits dropped from the vertex normals before the per-pixel
/// Phong planes are fitted (Q4.28 to Q4.20).
pub const PHONG_PLANE_SHIFT: u32 = 8;

/// What a triangle's surface ended up as, when it is not the one asked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fallback {
    /// The surface asked for.
    None,
    /// The fit left Q16.16: Gouraud instead.
    Gouraud,
    /// No plane either: flat instead.
    Flat,
}

/// A surface ready to fill rows.
#[derive(Clone, Copy, Debug)]
enum Fill {
    Flat(Intensity),
    Gouraud(CheckedQuadric),
    /// Proven in range over the triangle's rectangle: no per-span guard.
    Quadric(CheckedQuadric, SpanMethod),
    /// Not proven (for example a tiny triangle whose last segment reaches
    /// far outside it): every span guarded.
    GuardedQuadric(Quadric, SpanMethod),
    /// The wide fit of [`SpanMethod::Wide`], every span guarded.
    Wide(WideQuadric),
    Phong([Plane; 3]),
    /// No surface: a layer not drawn at this triangle.
    Absent,
}

/// Where a whole triangle's corners come from, for its cull: a frame's
/// projection, whose every vertex lies within the guard band (the check
/// left out, `raster::cull_within_band`), or anywhere (checked).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum CornerSource {
    /// [`crate::frame::Frame::triangle`]'s nodes.
    Projected,
    /// Nodes from anywhere.
    Given,
}

/// Where a triangle is drawn: the target size, culling, and the rows the
/// current strip covers.
#[derive(Clone, Copy, Debug)]
pub struct Window {
    /// Target width and height.
    pub size: (u32, u32),
    /// Back-face culling of the whole triangle.
    pub cull: Cull,
    /// First and last row of the strip: a triangle is set up at its first
    /// row or the strip's first, whichever is lower.
    pub rows: (i32, i32),
}

/// One triangle ready to shade rows, top to bottom, with a surface for
/// each of its `L` layers (intensities per pixel): one raster, fit frame
/// and depth plane, `L` surfaces.
#[derive(Clone, Copy, Debug)]
pub struct ShadedTriangle<const L: usize = 1> {
    /// The edges at the current row.
    walker: Walker,
    /// The first candidate pixel: local coordinates count from it.
    origin: (i32, i32),
    depth: DepthPlane,
    fill: [Fill; L],
    /// What the first layer's surface fell back to, if anything.
    pub fallback: Fallback,
}

/// What one layer of a triangle (or of a piece) lights its surface from:
/// its intensities at the corners and its lighting (per-pixel Phong and
/// flat surfaces light with it). Positions, normals and depths are the
/// triangle's own.
#[derive(Clone, Copy, Debug)]
pub struct LayerLight<'l> {
    /// The layer's corner intensities.
    pub vertex: [Intensity; 3],
    /// The layer's lighting.
    pub lighting: &'l Lighting,
}

/// The rows of one triangle's layers that [`ShadedTriangle::shade_layers`]
/// shaded: bit `k` of `drawn` for layer `k`, and how many took the span
/// guard's path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LayerRows {
    /// Bit `k`: layer `k` has its row.
    pub drawn: u32,
    /// How many layers have their row.
    pub count: u32,
    /// Rows that took the guarded path.
    pub guarded: u32,
}

/// One row of a triangle: the first column and the count of pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Row {
    /// First covered column.
    pub x: i32,
    /// Covered pixels.
    pub len: usize,
    /// Depth at the first pixel, Q15.16.
    pub depth: i32,
    /// Depth change per column, Q15.16.
    pub depth_step: i32,
    /// Whether the span guard fired.
    pub path: SpanPath,
}

/// What a surface is built from: three corners on a sub-pixel grid, their
/// normals and intensities (a whole triangle, or a piece of one).
#[derive(Clone, Copy, Debug)]
pub struct Corners {
    /// Positions.
    pub position: GridTriangle,
    /// Normals: unit at a triangle's vertices, interpolated (shorter) at
    /// a piece's; only their directions are used after interpolation.
    pub normal: [Vec3q; 3],
    /// Intensities.
    pub vertex: [Intensity; 3],
}

impl Corners {
    /// The corners of a whole triangle.
    #[must_use]
    pub const fn of(nodes: &TriangleNodes) -> Corners {
        Corners {
            position: GridTriangle::new(nodes.position),
            normal: nodes.normal,
            vertex: nodes.vertex,
        }
    }
}

/// The mean of three intensities, rounded down (no multiply: a division
/// by 3 once per triangle).
fn mean_intensity(i: &[Intensity; 3]) -> Intensity {
    let sum: i64 = i.iter().map(|x| i64::from(x.to_bits())).sum();
    Intensity::from_bits((sum.div_euclid(3)) as i32)
}

fn flat_intensity(n: &[Vec3q; 3], lighting: &Lighting) -> Intensity {
    let sum = n[0].saturating_add(n[1]).saturating_add(n[2]);
    lighting.intensity(sum.normalised().unwrap_or(Vec3q::ZERO))
}

/// The fill of `surface` over `c` with edge midpoints `mids` (asked only
/// by quadrics), in `frame` (local to `raster`'s clipped corner).
fn build_fill(
    (c, vertex): (&Corners, &[Intensity; 3]),
    mids: impl FnOnce() -> [Intensity; 3],
    surface: Surface,
    (raster, frame): (&Setup, Result<FitFrame, crate::quadric::FitError>),
    lighting: &Lighting,
) -> (Fill, Fallback) {
    let (w, h) = (
        raster.x_last - raster.x_first,
        raster.y_last - raster.y_first,
    );
    let flat = || Fill::Flat(flat_intensity(&c.normal, lighting));
    // A surface through the nodes falls back to their mean, so that it
    // stays within the nodes' range (an additive layer relies on it).
    let mean = || Fill::Flat(mean_intensity(vertex));
    let Ok(frame) = frame else {
        return match surface {
            Surface::Flat => (flat(), Fallback::None),
            Surface::Phong => (flat(), Fallback::Flat),
            Surface::Gouraud | Surface::Quadric(_) => (mean(), Fallback::Flat),
        };
    };
    let gouraud = || {
        Quadric::fit_linear_in(&frame, vertex)
            .ok()
            .and_then(|q| CheckedQuadric::new(q, w + 1, h))
    };
    let gouraud_or_flat = || match gouraud() {
        Some(q) => (Fill::Gouraud(q), Fallback::Gouraud),
        None => (mean(), Fallback::Flat),
    };
    match surface {
        Surface::Flat => (flat(), Fallback::None),
        Surface::Gouraud => match gouraud() {
            Some(q) => (Fill::Gouraud(q), Fallback::None),
            None => (mean(), Fallback::Flat),
        },
        Surface::Phong => {
            // Planes of Q4.20 normals: 2^8 more gradient range than Q4.28,
            // so slivers a fraction of a pixel across still fit in `i32`;
            // normalising per pixel restores the length, and 2^-20 per
            // component costs under 0.02 LSB at n = 200.
            let plane = |k: usize| {
                Plane::fit_in(&frame, c.normal.map(|n| n.0[k] >> PHONG_PLANE_SHIFT)).ok()
            };
            match (plane(0), plane(1), plane(2)) {
                (Some(x), Some(y), Some(z)) => (Fill::Phong([x, y, z]), Fallback::None),
                _ => (flat(), Fallback::Flat),
            }
        }
        Surface::Quadric(SpanMethod::Wide) => {
            let six = Nodes {
                vertex: *vertex,
                midpoint: mids(),
            };
            match Quadric::fit_wide_in(&frame, &six) {
                Ok(q) => (Fill::Wide(q), Fallback::None),
                Err(_) => gouraud_or_flat(),
            }
        }
        Surface::Quadric(method) => {
            let six = Nodes {
                vertex: *vertex,
                midpoint: mids(),
            };
            match Quadric::fit_in(&frame, &six) {
                // + 1: the last segment's end point lies one past the span.
                Ok(q) => match CheckedQuadric::new(q, w + 1, h) {
                    Some(c) => (Fill::Quadric(c, method), Fallback::None),
                    None => (Fill::GuardedQuadric(q, method), Fallback::None),
                },
                Err(_) => gouraud_or_flat(),
            }
        }
    }
}

/// The fills of `layers` over `corners` (each layer's own corner
/// intensities), in one raster and fit frame; the first layer's fallback.
#[inline(always)]
fn build_fills<const L: usize>(
    corners: &Corners,
    layers: &[Option<LayerLight<'_>>; L],
    mut midpoints: impl FnMut(usize) -> [Intensity; 3],
    surface: Surface,
    (raster, frame): (&Setup, Result<FitFrame, crate::quadric::FitError>),
) -> ([Fill; L], Fallback) {
    let mut fallback = Fallback::None;
    let mut fill = [Fill::Absent; L];
    for (k, (slot, layer)) in fill.iter_mut().zip(layers).enumerate() {
        let Some(layer) = layer else {
            continue;
        };
        let mids = || midpoints(k);
        let corners = (corners, &layer.vertex);
        let (built, fell) = build_fill(corners, mids, surface, (raster, frame), layer.lighting);
        *slot = built;
        if k == 0 {
            fallback = fell;
        }
    }
    (fill, fallback)
}

/// `midpoints` as asked per layer: lit once, by the first ask.
fn once(midpoints: impl FnOnce() -> [Intensity; 3]) -> impl FnMut(usize) -> [Intensity; 3] {
    let mut light = Some(midpoints);
    move |_| light.take().map_or([Intensity::ZERO; 3], |f| f())
}

impl ShadedTriangle<1> {
    /// Sets up one whole triangle with `surface`, at its first row in
    /// `window`. `midpoints` is asked only by quadrics, so the others never
    /// light one.
    ///
    /// # Errors
    /// [`Reject`] when the triangle has no pixels.
    #[inline]
    pub fn new(
        nodes: &TriangleNodes,
        midpoints: impl FnOnce() -> [Intensity; 3],
        lighting: &Lighting,
        surface: Surface,
        window: Window,
    ) -> Result<ShadedTriangle, Reject> {
        let layer = LayerLight {
            vertex: nodes.vertex,
            lighting,
        };
        ShadedTriangle::layered(nodes, &[Some(layer)], once(midpoints), surface, window)
    }

    /// Sets up one piece of a triangle (corners on any grid) with
    /// `surface` and the whole triangle's `depth`, at its first row in
    /// `window`. Pieces are not culled: the whole triangle was, and its
    /// pieces share its winding.
    ///
    /// # Errors
    /// [`Reject`] when the piece has no pixels in the target.
    #[inline]
    pub fn piece(
        corners: &Corners,
        midpoints: impl FnOnce() -> [Intensity; 3],
        surface: Surface,
        depth: DepthPlane,
        lighting: &Lighting,
        window: Window,
    ) -> Result<ShadedTriangle, Reject> {
        let layer = LayerLight {
            vertex: corners.vertex,
            lighting,
        };
        let layers = [Some(layer)];
        ShadedTriangle::piece_layered((corners, depth), &layers, once(midpoints), surface, window)
    }
}

impl<const L: usize> ShadedTriangle<L> {
    /// Sets up one whole triangle with `surface` for each of `layers` (a
    /// layer `None` gets no surface), at its first row in `window`: one
    /// raster setup and fit frame for all. `midpoints(k)` lights layer
    /// `k`'s edge midpoints, asked only by quadrics.
    ///
    /// # Errors
    /// [`Reject`] when the triangle has no pixels.
    #[inline]
    pub fn layered(
        nodes: &TriangleNodes,
        layers: &[Option<LayerLight<'_>>; L],
        midpoints: impl FnMut(usize) -> [Intensity; 3],
        surface: Surface,
        window: Window,
    ) -> Result<ShadedTriangle<L>, Reject> {
        let source = CornerSource::Given;
        ShadedTriangle::layered_from((nodes, source), layers, midpoints, surface, window)
    }

    /// [`ShadedTriangle::layered`] of nodes from `source`. Out of line on
    /// ARMv6-M, so that its frame is paid for only here (the micro:bit's
    /// stack budget, `docs/design.md`).
    ///
    /// # Errors
    /// [`Reject`] when the triangle has no pixels.
    #[cfg_attr(thumb_v6m, inline(never))]
    pub(crate) fn layered_from(
        (nodes, source): (&TriangleNodes, CornerSource),
        layers: &[Option<LayerLight<'_>>; L],
        midpoints: impl FnMut(usize) -> [Intensity; 3],
        surface: Surface,
        window: Window,
    ) -> Result<ShadedTriangle<L>, Reject> {
        let corners = Corners::of(nodes);
        let (w, h) = window.size;
        let culled = match source {
            CornerSource::Projected => cull_within_band(&corners.position, w, h, window.cull),
            CornerSource::Given => cull(&corners.position, w, h, window.cull),
        };
        // A match, not `?`: the bounds are read in place, not copied
        // through the operator's control flow (two copies on ARMv6-M).
        let raster = match &culled {
            Ok(bounds) => Setup::of(&corners.position, bounds),
            Err(e) => return Err(*e),
        };
        let origin = (raster.x_first, raster.y_first);
        // One frame, one reciprocal: the depth plane and the surfaces share it.
        let frame = FitFrame::new(&corners.position, origin);
        let depth = match &frame {
            Ok(f) => DepthPlane::of(nodes, f),
            Err(_) => DepthPlane::nearest(nodes, origin),
        };
        let fills = build_fills(&corners, layers, midpoints, surface, (&raster, frame));
        Ok(ShadedTriangle::assemble(&raster, window, depth, fills))
    }

    /// Sets up one piece as [`ShadedTriangle::piece`] does, with a surface
    /// for each of `layers` (the piece's corner intensities in each), from
    /// one raster setup and fit frame.
    ///
    /// Out of line on ARMv6-M, so that its frame is paid for only here
    /// (the micro:bit's stack budget, `docs/design.md`).
    ///
    /// # Errors
    /// [`Reject`] when the piece has no pixels in the target.
    #[cfg_attr(thumb_v6m, inline(never))]
    pub fn piece_layered(
        (corners, depth): (&Corners, DepthPlane),
        layers: &[Option<LayerLight<'_>>; L],
        midpoints: impl FnMut(usize) -> [Intensity; 3],
        surface: Surface,
        window: Window,
    ) -> Result<ShadedTriangle<L>, Reject> {
        let (w, h) = window.size;
        let raster = match &cull(&corners.position, w, h, Cull::None) {
            Ok(bounds) => Setup::of(&corners.position, bounds),
            Err(e) => return Err(*e),
        };
        let origin = (raster.x_first, raster.y_first);
        let frame = FitFrame::new(&corners.position, origin);
        let fills = build_fills(corners, layers, midpoints, surface, (&raster, frame));
        Ok(ShadedTriangle::assemble(&raster, window, depth, fills))
    }

    /// A triangle of `raster` at its first row in `window`, its surfaces
    /// `fills`.
    #[inline(always)]
    fn assemble(
        raster: &Setup,
        window: Window,
        depth: DepthPlane,
        (fill, fallback): ([Fill; L], Fallback),
    ) -> ShadedTriangle<L> {
        ShadedTriangle {
            walker: raster.walker_at(window.rows.0),
            origin: (raster.x_first, raster.y_first),
            depth,
            fill,
            fallback,
        }
    }

    /// The row the triangle is at.
    #[must_use]
    pub const fn row(&self) -> i32 {
        self.walker.row()
    }

    /// The triangle's last row.
    #[must_use]
    pub const fn last_row(&self) -> i32 {
        self.walker.y_last()
    }

    /// Whether every row is shaded.
    #[must_use]
    pub const fn is_done(&self) -> bool {
        self.walker.is_done()
    }

    /// Moves to the next row (adds and compares only).
    #[inline]
    pub fn advance(&mut self) {
        self.walker.advance();
    }

    /// Shades the current row of the first layer into `out[..len]`;
    /// `None` when it is empty or its span guard refuses it. `out` must
    /// hold the target's width.
    pub fn shade_row(&self, lighting: &Lighting, out: &mut [Intensity]) -> Option<Row> {
        let (x0, x1) = self.walker.span()?;
        let py = self.walker.row();
        let len = (x1 - x0 + 1) as usize;
        let out = out.get_mut(..len)?;
        // Local coordinates stay within the target, so the domain holds.
        let path = self.fill_row(&self.fill[0], lighting, (x0, py), out).ok()?;
        Some(self.row_at(x0, len, path))
    }

    /// Whether the first layer's surface is a line along each row (flat,
    /// or Gouraud), so that [`ShadedTriangle::line_row`] gives its rows.
    #[must_use]
    pub(crate) const fn is_line(&self) -> bool {
        matches!(self.fill[0], Fill::Flat(_) | Fill::Gouraud(_))
    }

    /// The current row of the first layer as a line of intensities, its
    /// values not written anywhere: the row, its first pixel's intensity
    /// and the step per pixel (wrapping adds), the bits
    /// [`ShadedTriangle::shade_row`] writes. `None` for an empty row; a
    /// surface must be a line ([`ShadedTriangle::is_line`]).
    #[inline]
    pub(crate) fn line_row(&self) -> Option<(Row, Intensity, i32)> {
        debug_assert!(self.is_line());
        let (x0, x1) = self.walker.span()?;
        let py = self.walker.row();
        let len = (x1 - x0 + 1) as usize;
        let (u0, v) = (x0 - self.origin.0, py - self.origin.1);
        let (first, step) = match &self.fill[0] {
            Fill::Flat(i) => (*i, 0),
            // The fill was checked over the triangle's candidate
            // rectangle, which holds each of its spans.
            Fill::Gouraud(q) => q.linear_span_within(u0, v, len),
            _ => return None,
        };
        Some((self.row_at(x0, len, SpanPath::Fast), first, step))
    }

    /// Shades the current row of every layer that has a surface, layer
    /// `k` lit by `lightings[k]` into `rows[k * width..][..len]`; `None`
    /// when the row is empty or the first layer's span guard refuses it
    /// (a later layer refused is left out of [`LayerRows::drawn`] and
    /// adds nothing). Two per-pixel Phong layers of the same normals share
    /// each pixel's normal: one normalisation, two lightings.
    pub fn shade_layers(
        &self,
        lightings: &[&Lighting; L],
        rows: &mut [Intensity],
        width: usize,
    ) -> Option<(Row, LayerRows)> {
        let (x0, x1) = self.walker.span()?;
        let py = self.walker.row();
        let len = (x1 - x0 + 1) as usize;
        if len > width {
            return None;
        }
        // A layer without a row in `rows` has no surface (the frame has
        // fewer layers than `L`).
        if let Some(planes) = self.shared_phong().filter(|_| rows.len() >= 2 * width) {
            let (first, rest) = rows.split_at_mut(width);
            let (u0, v) = (x0 - self.origin.0, py - self.origin.1);
            let outs = (&mut first[..len], &mut rest[..len]);
            phong_rows(planes, (lightings[0], lightings[1]), u0, v, outs);
            let shaded = LayerRows {
                drawn: 0b11,
                count: 2,
                guarded: 0,
            };
            return Some((self.row_at(x0, len, SpanPath::Fast), shaded));
        }
        let mut shaded = LayerRows {
            drawn: 0,
            count: 0,
            guarded: 0,
        };
        // The first layer as a row of one layer is shaded (its refusal
        // refuses the row), then each later layer.
        let mut first = SpanPath::Fast;
        if !matches!(self.fill[0], Fill::Absent) {
            let out = rows.get_mut(..len)?;
            first = self
                .fill_row(&self.fill[0], lightings[0], (x0, py), out)
                .ok()?;
            shaded.drawn = 1;
            shaded.count = 1;
            shaded.guarded = u32::from(first == SpanPath::Guarded);
        }
        // Layer `k`'s row starts at `k * width`, stepped by adds; an index
        // loop: an iterator's `next` is a call on ARMv6-M.
        let mut at = 0;
        let mut k = 1;
        while k < L {
            at += width;
            let fill = &self.fill[k];
            if !matches!(fill, Fill::Absent) {
                let Some(out) = rows.get_mut(at..at + len) else {
                    break;
                };
                if let Ok(path) = self.fill_row(fill, lightings[k], (x0, py), out) {
                    shaded.drawn |= 1 << k;
                    shaded.count += 1;
                    shaded.guarded += u32::from(path == SpanPath::Guarded);
                }
            }
            k += 1;
        }
        Some((self.row_at(x0, len, first), shaded))
    }

    /// The planes of two per-pixel Phong layers of the same normals, the
    /// only layers with surfaces.
    fn shared_phong(&self) -> Option<&[Plane; 3]> {
        let [Fill::Phong(planes), Fill::Phong(same), rest @ ..] = &self.fill[..] else {
            return None;
        };
        let alone = rest.iter().all(|f| matches!(f, Fill::Absent));
        (planes == same && alone).then_some(planes)
    }

    /// The current row from column `x0`, `len` pixels, its first layer's
    /// span path `path`.
    fn row_at(&self, x0: i32, len: usize, path: SpanPath) -> Row {
        let py = self.walker.row();
        Row {
            x: x0,
            len,
            depth: self.depth.at(x0, py),
            depth_step: self.depth.plane.d,
            path,
        }
    }

    /// Fills `out` from pixel `(x0, py)` on with `fill`. Out of line: one
    /// copy of every span method, called once per layer's row.
    #[inline(never)]
    fn fill_row(
        &self,
        fill: &Fill,
        lighting: &Lighting,
        (x0, py): (i32, i32),
        out: &mut [Intensity],
    ) -> Result<SpanPath, crate::span::SpanError> {
        let (u0, v) = (x0 - self.origin.0, py - self.origin.1);
        match fill {
            Fill::Flat(i) => {
                out.fill(*i);
                Ok(SpanPath::Fast)
            }
            Fill::Gouraud(q) => q.fill_linear(u0, v, out),
            Fill::Quadric(q, method) => q.fill(*method, u0, v, out),
            Fill::GuardedQuadric(q, method) => fill_span(q, *method, u0, v, out),
            Fill::Wide(q) => fill_wide(q, u0, v, out),
            Fill::Phong(planes) => {
                phong_row(planes, lighting, u0, v, out);
                Ok(SpanPath::Fast)
            }
            Fill::Absent => Ok(SpanPath::Fast),
        }
    }
}
