//! The shading modes, all through the one rasteriser so comparisons are
//! fair: per triangle a [`ShadedTriangle`] (raster setup, depth plane and
//! the mode's surface), per row [`ShadedTriangle::shade_row`].
//!
//! | mode                | setup per triangle            | per pixel                       |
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

use crate::adaptive::{choose, Choice};
use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::point::SubpixelPoint;
use crate::quadric::{Nodes, Plane, Quadric, WideQuadric};
use crate::raster::{Cull, Reject, Setup};
use crate::scene::TriangleNodes;
use crate::span::wide::fill_wide;
use crate::span::{fill_span, CheckedQuadric, SpanMethod, SpanPath};
use crate::subdivide::Piece;
use crate::vector::Vec3q;

/// Fraction bits dropped from the vertex normals before the per-pixel
/// Phong planes are fitted (Q4.28 to Q4.20).
pub const PHONG_PLANE_SHIFT: u32 = 8;

/// How triangles are shaded.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ShadingMode {
    /// One intensity per triangle, lit at the normalised mean normal.
    Flat,
    /// Vertex intensities interpolated linearly.
    Gouraud,
    /// Per-pixel normal interpolation, normalisation and lighting.
    Phong,
    /// The six-node quadric, filled by a span method.
    Quadric(SpanMethod),
    /// Per triangle the cheapest of Gouraud, quadric (forward difference)
    /// and Phong that the estimate of [`crate::adaptive`] puts within
    /// `budget` of per-pixel Phong.
    Adaptive {
        /// The error budget, one output LSB by default.
        budget: Intensity,
    },
}

impl ShadingMode {
    /// The default adaptive budget: one output LSB.
    pub const ADAPTIVE_BUDGET: Intensity = Intensity::from_lsb(1);
    /// Adaptive shading with the default budget.
    pub const ADAPTIVE: ShadingMode = ShadingMode::Adaptive {
        budget: ShadingMode::ADAPTIVE_BUDGET,
    };
}

/// What a triangle's surface ended up as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fallback {
    /// The mode's own surface.
    None,
    /// The fit left Q16.16: Gouraud instead.
    Linear,
    /// No plane either: flat instead.
    Constant,
}

#[derive(Clone, Copy, Debug)]
enum Surface {
    Constant(Intensity),
    Linear(CheckedQuadric),
    /// Proven in range over the triangle's rectangle: no per-span guard.
    Checked(CheckedQuadric, SpanMethod),
    /// Not proven (for example a tiny triangle whose last segment reaches
    /// far outside it): every span guarded.
    Guarded(Quadric, SpanMethod),
    /// The wide fit of [`SpanMethod::Wide`], every span guarded.
    Wide(WideQuadric),
    Phong([Plane; 3]),
}

/// One triangle ready to shade rows.
#[derive(Clone, Copy, Debug)]
pub struct ShadedTriangle {
    /// The raster setup.
    pub raster: Setup,
    origin: (i32, i32),
    depth: Plane,
    /// The depth plane's origin (the whole triangle's, for a piece).
    depth_origin: (i32, i32),
    surface: Surface,
    /// What the surface fell back to, if anything.
    pub fallback: Fallback,
    /// What the adaptive mode chose (`None` in the other modes).
    pub choice: Option<Choice>,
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
/// unit normals and intensities (a whole triangle, or a piece of one).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Corners {
    /// Positions in `1 / (256 * 2^fine)` px.
    pub(crate) position: [SubpixelPoint; 3],
    /// Extra sub-pixel bits.
    pub(crate) fine: u32,
    /// Normals: unit at a triangle's vertices, interpolated (shorter) at
    /// a piece's; only their directions are used after interpolation.
    pub(crate) normal: [Vec3q; 3],
    /// Intensities.
    pub(crate) vertex: [Intensity; 3],
}

fn flat_intensity(n: &[Vec3q; 3], lighting: &Lighting) -> Intensity {
    let sum = n[0].saturating_add(n[1]).saturating_add(n[2]);
    lighting.intensity(sum.normalised().unwrap_or(Vec3q::ZERO))
}

/// The mode a choice of [`crate::adaptive`] shades with. A split that
/// cannot be carried out (a lone [`ShadedTriangle`]) is shaded by Phong,
/// the mode that is always within budget.
pub(crate) const fn chosen_mode(choice: Choice) -> ShadingMode {
    match choice {
        Choice::Gouraud => ShadingMode::Gouraud,
        Choice::Quadric => ShadingMode::Quadric(SpanMethod::ForwardDifference),
        Choice::Phong | Choice::Split => ShadingMode::Phong,
    }
}

/// The surface of `mode` (adaptive already resolved) over `c`, local to
/// `raster`'s clipped corner.
fn build_surface(
    c: &Corners,
    mids: Option<[Intensity; 3]>,
    mode: ShadingMode,
    raster: &Setup,
    lighting: &Lighting,
) -> (Surface, Fallback) {
    let origin = (raster.x_first, raster.y_first);
    let (v, fine) = (&c.position, c.fine);
    let (w, h) = (
        raster.x_last - raster.x_first,
        raster.y_last - raster.y_first,
    );
    let linear = || {
        Quadric::fit_linear_fine(v, fine, origin, &c.vertex)
            .ok()
            .and_then(|q| CheckedQuadric::new(q, w + 1, h))
    };
    let constant = || Surface::Constant(flat_intensity(&c.normal, lighting));
    match mode {
        ShadingMode::Flat => (constant(), Fallback::None),
        ShadingMode::Gouraud => match linear() {
            Some(q) => (Surface::Linear(q), Fallback::None),
            None => (constant(), Fallback::Constant),
        },
        // Adaptive has been resolved by the caller; were it not, Phong is
        // the mode that is always within budget.
        ShadingMode::Phong | ShadingMode::Adaptive { .. } => {
            // Planes of Q4.20 normals: 2^8 more gradient range than Q4.28,
            // so slivers a fraction of a pixel across still fit in `i32`;
            // normalising per pixel restores the length, and 2^-20 per
            // component costs under 0.02 LSB at n = 200.
            let plane = |k: usize| {
                Plane::fit_fine(
                    v,
                    fine,
                    origin,
                    c.normal.map(|n| n.0[k] >> PHONG_PLANE_SHIFT),
                )
                .ok()
            };
            match (plane(0), plane(1), plane(2)) {
                (Some(x), Some(y), Some(z)) => (Surface::Phong([x, y, z]), Fallback::None),
                _ => (constant(), Fallback::Constant),
            }
        }
        ShadingMode::Quadric(SpanMethod::Wide) => {
            let six = Nodes {
                vertex: c.vertex,
                midpoint: mids.unwrap_or_default(),
            };
            match Quadric::fit_wide_fine(v, fine, origin, &six) {
                Ok(q) => (Surface::Wide(q), Fallback::None),
                Err(_) => match linear() {
                    Some(q) => (Surface::Linear(q), Fallback::Linear),
                    None => (constant(), Fallback::Constant),
                },
            }
        }
        ShadingMode::Quadric(method) => {
            let six = Nodes {
                vertex: c.vertex,
                midpoint: mids.unwrap_or_default(),
            };
            match Quadric::fit_fine(v, fine, origin, &six) {
                // + 1: the last segment's end point lies one past the span.
                Ok(q) => match CheckedQuadric::new(q, w + 1, h) {
                    Some(c) => (Surface::Checked(c, method), Fallback::None),
                    None => (Surface::Guarded(q, method), Fallback::None),
                },
                Err(_) => match linear() {
                    Some(q) => (Surface::Linear(q), Fallback::Linear),
                    None => (constant(), Fallback::Constant),
                },
            }
        }
    }
}

/// The depth plane of a whole triangle, local to `origin`.
pub(crate) fn depth_plane(nodes: &TriangleNodes, origin: (i32, i32)) -> Plane {
    Plane::fit(&nodes.position, origin, nodes.depth).unwrap_or(Plane {
        d: 0,
        e: 0,
        f: nodes.depth[0].min(nodes.depth[1]).min(nodes.depth[2]),
    })
}

impl ShadedTriangle {
    /// Sets up one triangle. `midpoints` is asked only by quadric modes.
    ///
    /// In [`ShadingMode::Adaptive`] a lone triangle cannot be split: where
    /// the estimate asks for a split it is shaded by Phong. To split, go
    /// through [`crate::subdivide::shade_triangle`], as the renderers do.
    ///
    /// # Errors
    /// [`Reject`] when the triangle has no pixels.
    pub fn new(
        nodes: &TriangleNodes,
        midpoints: impl FnOnce() -> [Intensity; 3],
        lighting: &Lighting,
        mode: ShadingMode,
        size: (u32, u32),
        cull: Cull,
    ) -> Result<ShadedTriangle, Reject> {
        let raster = Setup::new(&nodes.position, size.0, size.1, cull)?;
        let origin = (raster.x_first, raster.y_first);
        let depth = depth_plane(nodes, origin);
        // The midpoints are lit (or looked up) once, and only by the modes
        // that use them.
        let mids =
            matches!(mode, ShadingMode::Quadric(_) | ShadingMode::Adaptive { .. }).then(midpoints);
        let corners = Corners {
            position: nodes.position,
            fine: 0,
            normal: nodes.normal,
            vertex: nodes.vertex,
        };
        let (mode, choice) = match (mode, mids) {
            (ShadingMode::Adaptive { budget }, Some(mids)) => {
                let piece = Piece::whole(&corners, mids);
                let choice = choose(&piece.candidate(false), budget, |w| {
                    piece.truth(&nodes.normal, lighting, w)
                })
                .choice;
                (chosen_mode(choice), Some(choice))
            }
            (other, _) => (other, None),
        };
        let (surface, fallback) = build_surface(&corners, mids, mode, &raster, lighting);
        Ok(ShadedTriangle {
            raster,
            origin,
            depth,
            depth_origin: origin,
            surface,
            fallback,
            choice,
        })
    }

    /// Sets up one piece of a split triangle with the surface `choice`
    /// (not [`Choice::Split`]); depth comes from the whole triangle's plane
    /// `depth` local to `depth_origin`, so a split changes no depth bit.
    ///
    /// # Errors
    /// [`Reject`] when the piece has no pixels in the target.
    pub(crate) fn piece(
        piece: &Piece,
        normal: &[Vec3q; 3],
        choice: Choice,
        (depth, depth_origin): (Plane, (i32, i32)),
        lighting: &Lighting,
        size: (u32, u32),
    ) -> Result<ShadedTriangle, Reject> {
        // The whole triangle passed the cull; its pieces share its winding.
        let raster = Setup::new_fine(&piece.position, piece.level, size.0, size.1, Cull::None)?;
        let corners = Corners {
            position: piece.position,
            fine: piece.level,
            normal: piece.normals(normal),
            vertex: piece.vertex,
        };
        let (surface, fallback) = build_surface(
            &corners,
            Some(piece.midpoint),
            chosen_mode(choice),
            &raster,
            lighting,
        );
        Ok(ShadedTriangle {
            raster,
            origin: (raster.x_first, raster.y_first),
            depth,
            depth_origin,
            surface,
            fallback,
            choice: Some(choice),
        })
    }

    /// Shades row `py` into `out[..len]`; `None` when the row is empty.
    /// `out` must hold the target's width.
    pub fn shade_row(&self, py: i32, lighting: &Lighting, out: &mut [Intensity]) -> Option<Row> {
        let (x0, x1) = self.raster.row_span(py)?;
        let len = (x1 - x0 + 1) as usize;
        let out = out.get_mut(..len)?;
        let (u0, v) = (x0 - self.origin.0, py - self.origin.1);
        let path = match &self.surface {
            Surface::Constant(i) => {
                out.fill(*i);
                Ok(SpanPath::Fast)
            }
            Surface::Linear(q) => q.fill_linear(u0, v, out),
            Surface::Checked(q, method) => q.fill(*method, u0, v, out),
            Surface::Guarded(q, method) => fill_span(q, *method, u0, v, out),
            Surface::Wide(q) => fill_wide(q, u0, v, out),
            Surface::Phong(planes) => {
                phong_row(planes, lighting, u0, v, out);
                Ok(SpanPath::Fast)
            }
        };
        // Local coordinates stay within the target, so the domain holds.
        let path = path.ok()?;
        let depth = self
            .depth
            .value_wide(x0 - self.depth_origin.0, py - self.depth_origin.1)
            .clamp(0, i64::from(i32::MAX)) as i32;
        Some(Row {
            x: x0,
            len,
            depth,
            depth_step: self.depth.d,
            path,
        })
    }
}

/// Per-pixel Phong: each normal component stepped linearly along the row,
/// normalised, lit.
fn phong_row(planes: &[Plane; 3], lighting: &Lighting, u0: i32, v: i32, out: &mut [Intensity]) {
    let mut n = planes.map(|p| {
        p.value_wide(u0, v)
            .clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32
    });
    let step = planes.map(|p| p.d);
    for slot in out.iter_mut() {
        let unit = Vec3q(n).normalised().unwrap_or(Vec3q::ZERO);
        *slot = lighting.intensity(unit);
        for c in 0..3 {
            n[c] = n[c].saturating_add(step[c]);
        }
    }
}
