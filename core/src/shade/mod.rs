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
use crate::raster::{cull, Cull, Reject, Setup, Walker};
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

/// One triangle ready to shade rows, top to bottom.
#[derive(Clone, Copy, Debug)]
pub struct ShadedTriangle {
    /// The edges at the current row.
    walker: Walker,
    /// The first candidate pixel: local coordinates count from it.
    origin: (i32, i32),
    depth: DepthPlane,
    fill: Fill,
    /// What the surface fell back to, if anything.
    pub fallback: Fallback,
}

/// What another layer of the same triangle lights its surface from: its
/// vertex intensities, its midpoints (asked only by quadrics) and its
/// lighting. Positions, normals and depths are the triangle's own.
#[derive(Clone, Copy, Debug)]
pub struct OverNodes<'l, F> {
    /// The layer's vertex intensities.
    pub vertex: [Intensity; 3],
    /// The layer's midpoint intensities, asked only by quadrics.
    pub midpoints: F,
    /// The layer's lighting (Phong lights every pixel with it).
    pub lighting: &'l Lighting,
}

/// The second layer of a setup: none (`()`, which sets nothing up and
/// costs no stack), or the nodes of one ([`OverNodes`]), perhaps none.
pub trait SecondLayer {
    /// What its setup gives.
    type Surface;
    /// Its surface over the corners' raster and fit frame.
    fn set_up(
        self,
        corners: &Corners,
        surface: Surface,
        raster: (&Setup, Result<FitFrame, crate::quadric::FitError>),
    ) -> Self::Surface;
}

/// No second layer.
impl SecondLayer for () {
    type Surface = ();
    #[inline(always)]
    fn set_up(
        self,
        _: &Corners,
        _: Surface,
        _: (&Setup, Result<FitFrame, crate::quadric::FitError>),
    ) {
    }
}

/// A second layer, where a triangle has one.
impl<F: FnOnce() -> [Intensity; 3]> SecondLayer for Option<OverNodes<'_, F>> {
    type Surface = Option<OverSurface>;
    #[inline(always)]
    fn set_up(
        self,
        corners: &Corners,
        surface: Surface,
        raster: (&Setup, Result<FitFrame, crate::quadric::FitError>),
    ) -> Option<OverSurface> {
        self.map(|o| over_surface(corners, o, surface, raster))
    }
}

/// A second surface over a [`ShadedTriangle`]'s pixels: the same raster,
/// fit frame and depth, another layer's intensities (the specular layer
/// of white highlights), set up without a second raster setup.
#[derive(Clone, Copy, Debug)]
pub struct OverSurface {
    fill: Fill,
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
    c: &Corners,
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
    let mean = || Fill::Flat(mean_intensity(&c.vertex));
    let Ok(frame) = frame else {
        return match surface {
            Surface::Flat => (flat(), Fallback::None),
            Surface::Phong => (flat(), Fallback::Flat),
            Surface::Gouraud | Surface::Quadric(_) => (mean(), Fallback::Flat),
        };
    };
    let gouraud = || {
        Quadric::fit_linear_in(&frame, &c.vertex)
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
                vertex: c.vertex,
                midpoint: mids(),
            };
            match Quadric::fit_wide_in(&frame, &six) {
                Ok(q) => (Fill::Wide(q), Fallback::None),
                Err(_) => gouraud_or_flat(),
            }
        }
        Surface::Quadric(method) => {
            let six = Nodes {
                vertex: c.vertex,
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

/// The surface of `over` on the corners' raster and fit frame. Out of
/// line, so that a setup without a second layer does not hold its frame
/// (the micro:bit's stack budget, `docs/design.md`).
#[inline(never)]
fn over_surface<F: FnOnce() -> [Intensity; 3]>(
    corners: &Corners,
    over: OverNodes<'_, F>,
    surface: Surface,
    (raster, frame): (&Setup, Result<FitFrame, crate::quadric::FitError>),
) -> OverSurface {
    let c = Corners {
        vertex: over.vertex,
        ..*corners
    };
    let (fill, _) = build_fill(&c, over.midpoints, surface, (raster, frame), over.lighting);
    OverSurface { fill }
}

impl ShadedTriangle {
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
        ShadedTriangle::with_over(nodes, midpoints, lighting, surface, window, ())
            .map(|(shaded, _)| shaded)
    }

    /// Sets up one whole triangle as [`ShadedTriangle::new`] does and, from
    /// the same raster and fit frame, the surface of `over`: the same
    /// triangle lit by another layer, drawn over it pixel for pixel.
    ///
    /// Out of line on ARMv6-M, so that its frame is paid for only here
    /// (the micro:bit's stack budget, `docs/design.md`).
    ///
    /// # Errors
    /// [`Reject`] when the triangle has no pixels.
    #[cfg_attr(thumb_v6m, inline(never))]
    pub fn with_over<S: SecondLayer>(
        nodes: &TriangleNodes,
        midpoints: impl FnOnce() -> [Intensity; 3],
        lighting: &Lighting,
        surface: Surface,
        window: Window,
        over: S,
    ) -> Result<(ShadedTriangle, S::Surface), Reject> {
        let corners = Corners::of(nodes);
        let (w, h) = window.size;
        let raster = Setup::of(
            &corners.position,
            cull(&corners.position, w, h, window.cull)?,
        );
        let origin = (raster.x_first, raster.y_first);
        // One frame, one reciprocal: the depth plane and the surfaces share it.
        let frame = FitFrame::new(&corners.position, origin);
        let depth = match &frame {
            Ok(f) => DepthPlane::of(nodes, f),
            Err(_) => DepthPlane::nearest(nodes, origin),
        };
        let over = over.set_up(&corners, surface, (&raster, frame));
        let (fill, fallback) = build_fill(&corners, midpoints, surface, (&raster, frame), lighting);
        let shaded = ShadedTriangle {
            walker: raster.walker_at(window.rows.0),
            origin,
            depth,
            fill,
            fallback,
        };
        Ok((shaded, over))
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
        let piece = (corners, depth);
        ShadedTriangle::piece_with_over(piece, midpoints, surface, lighting, window, ())
            .map(|(shaded, _)| shaded)
    }

    /// Sets up one piece as [`ShadedTriangle::piece`] does and, from the
    /// same raster and fit frame, the surface of `over` (the piece of the
    /// triangle's other layer).
    ///
    /// Out of line on ARMv6-M, so that its frame is paid for only here
    /// (the micro:bit's stack budget, `docs/design.md`).
    ///
    /// # Errors
    /// [`Reject`] when the piece has no pixels in the target.
    #[cfg_attr(thumb_v6m, inline(never))]
    pub fn piece_with_over<S: SecondLayer>(
        (corners, depth): (&Corners, DepthPlane),
        midpoints: impl FnOnce() -> [Intensity; 3],
        surface: Surface,
        lighting: &Lighting,
        window: Window,
        over: S,
    ) -> Result<(ShadedTriangle, S::Surface), Reject> {
        let (w, h) = window.size;
        let raster = Setup::of(
            &corners.position,
            cull(&corners.position, w, h, Cull::None)?,
        );
        let origin = (raster.x_first, raster.y_first);
        let frame = FitFrame::new(&corners.position, origin);
        let over = over.set_up(corners, surface, (&raster, frame));
        let (fill, fallback) = build_fill(corners, midpoints, surface, (&raster, frame), lighting);
        let shaded = ShadedTriangle {
            walker: raster.walker_at(window.rows.0),
            origin,
            depth,
            fill,
            fallback,
        };
        Ok((shaded, over))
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

    /// Shades the current row into `out[..len]`; `None` when it is empty.
    /// `out` must hold the target's width.
    pub fn shade_row(&self, lighting: &Lighting, out: &mut [Intensity]) -> Option<Row> {
        let (x0, x1) = self.walker.span()?;
        let py = self.walker.row();
        let len = (x1 - x0 + 1) as usize;
        let out = out.get_mut(..len)?;
        // Local coordinates stay within the target, so the domain holds.
        let path = self.fill_row(&self.fill, lighting, (x0, py), out).ok()?;
        Some(Row {
            x: x0,
            len,
            depth: self.depth.at(x0, py),
            depth_step: self.depth.plane.d,
            path,
        })
    }

    /// Shades the current row of `over`, this triangle's other layer,
    /// into `out[..row.len]`, `row` being what [`ShadedTriangle::shade_row`]
    /// gave; `None` when its span guard refuses the row (the layer then
    /// adds nothing to it).
    pub fn shade_over_row(
        &self,
        over: &OverSurface,
        lighting: &Lighting,
        row: &Row,
        out: &mut [Intensity],
    ) -> Option<SpanPath> {
        let out = out.get_mut(..row.len)?;
        self.fill_row(&over.fill, lighting, (row.x, self.walker.row()), out)
            .ok()
    }

    /// Shades the current row into `out` as [`ShadedTriangle::shade_row`]
    /// does, and the same row of `over` (this triangle's other layer, lit
    /// by `over_lighting`) into `over_out`, its span path `None` when its
    /// span guard refuses the row. Two per-pixel Phong surfaces of the
    /// same normals share each pixel's normal: one normalisation, two
    /// lightings.
    pub fn shade_rows(
        &self,
        lighting: &Lighting,
        out: &mut [Intensity],
        (over, over_lighting, over_out): (&OverSurface, &Lighting, &mut [Intensity]),
    ) -> Option<(Row, Option<SpanPath>)> {
        match (&self.fill, &over.fill) {
            (Fill::Phong(planes), Fill::Phong(same)) if planes == same => {
                let (x0, x1) = self.walker.span()?;
                let py = self.walker.row();
                let len = (x1 - x0 + 1) as usize;
                let (out, over_out) = (out.get_mut(..len)?, over_out.get_mut(..len)?);
                let (u0, v) = (x0 - self.origin.0, py - self.origin.1);
                phong_rows(planes, (lighting, over_lighting), u0, v, (out, over_out));
                let row = Row {
                    x: x0,
                    len,
                    depth: self.depth.at(x0, py),
                    depth_step: self.depth.plane.d,
                    path: SpanPath::Fast,
                };
                Some((row, Some(SpanPath::Fast)))
            }
            _ => {
                let row = self.shade_row(lighting, out)?;
                let path = self.shade_over_row(over, over_lighting, &row, over_out);
                Some((row, path))
            }
        }
    }

    /// Fills `out` from pixel `(x0, py)` on with `fill`.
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
        }
    }
}
