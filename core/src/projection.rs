//! Projection in fixed point: packed mesh coordinates to sub-pixel screen
//! positions and depths, with 32-bit integer operations per vertex and no
//! float, so FPU-less cores pay tens of instructions per vertex instead of
//! thousands, with the same bits as every other target.
//!
//! Once per frame, in `f32` ([`Projection::new`]): the camera's
//! view-projection and viewport are folded with the mesh's packing box
//! into three rows over the packed coordinates `q`,
//!
//! `X = (W/2)(clip_x + clip_w)`, `Y = (H/2)(clip_w - clip_y)`, `Wc = clip_w`,
//!
//! so that the pixel position is `(X / Wc, Y / Wc)`. Each row is scaled by
//! its own power of two, the largest that keeps it within 2^45 anywhere in
//! the box, and rounded to integers: each coefficient of `q` then fits
//! `i32` and each row `i64`. A coefficient rounded to its half unit moves
//! its row by at most `3 * 32767 / 2` of the row's 2^45 (5e-10), so the
//! positions are those of the `f32` projection of the packed mesh to well
//! under 1/256 px.
//!
//! Per vertex: the three rows (nine 32 x 16-bit products, two `muls` each
//! on ARMv6-M), one reciprocal of `Wc` ([`crate::num::reciprocal`]), and
//! two products for the position, rounded to 1/256 px. Depth is
//! `(Wc - Wc_min) / Wc`, affine on screen (it is `1 - Wc_min (1 / Wc)`),
//! from the same reciprocal in two more products, mapped to Q15.15 in
//! `0 ..= 32767 << 15` over the box's range of `Wc` (0 nearest).
//! A vertex nearer than the near plane (or behind the camera) does not
//! project; a triangle with one is clipped at the near plane in these
//! homogeneous coordinates ([`Projection::near_cut`], rows rounded once).
//! A vertex beyond the guard band is invalid; its triangles are dropped.
//!
//! Normals turn by the view's rotation in Q2.30 (a 32 x 16-bit product per
//! entry), unnormalised: lighting normalises them.

use crate::camera::Camera;
use crate::mesh::{Bounds, INVALID_POSITION, PACKED_ONE};
use crate::num::{mul_32x16, mul_full_u, reciprocal, shr_u64, top32, Scaled};
use crate::placement::Placement;
use crate::point::{SubpixelPoint, GUARD_BAND_PX, SUBPIXEL_BITS};
use crate::vector::Vec3q;

/// Largest magnitude a projection row may reach in the box: 2^45, so
/// that every coefficient of a packed coordinate fits `i32` (under
/// 2^45 / 32767 / 3) and every row's sum `i64`.
const ROW_LIMIT: f32 = (1u64 << 45) as f32;

/// Largest depth, Q15.15 (exclusive): 32767 whole units.
pub const DEPTH_LIMIT: i32 = 32767 << 15;

/// A vertex on screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ProjectedVertex {
    /// Snapped position.
    pub position: SubpixelPoint,
    /// Depth, Q15.15, `0 ..`[`DEPTH_LIMIT`], 0 nearest.
    pub depth: i32,
}

/// A point in the projection's homogeneous coordinates: its rows `X`,
/// `Y` and `Wc` (each in its row's scale), on screen at `(X / Wc, Y /
/// Wc)`. Linear in the point, so a segment's points mix its ends' rows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClipPoint {
    x: i64,
    y: i64,
    w: i64,
}

/// Why a vertex has no place on screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unprojected {
    /// Nearer than the near plane, or behind the camera: its triangles
    /// are clipped there.
    Behind,
    /// An invalid position, a projection that is not finite, or beyond
    /// the guard band: its triangles are dropped.
    Outside,
    /// Beyond the camera's far plane: its triangles are dropped.
    Beyond,
}

/// One row over packed coordinates: `c0 q0 + c1 q1 + c2 q2 + constant`,
/// scaled by `2^exponent`.
#[derive(Clone, Copy, Debug)]
struct Row {
    coefficient: [i32; 3],
    constant: i64,
    exponent: i32,
}

impl Row {
    /// The row of `r` (coefficients of q, then the constant) scaled by the
    /// largest power of two that keeps it within [`ROW_LIMIT`] in the box;
    /// `None` when it is not finite.
    fn new(r: [f32; 4]) -> Option<Row> {
        let bound = (r[0].abs() + r[1].abs() + r[2].abs()) * PACKED_ONE as f32 + r[3].abs();
        if !(bound.is_finite() && r.iter().all(|c| c.is_finite())) {
            return None;
        }
        let (mut scale, mut exponent) = (1.0f32, 0i32);
        if bound > 0.0 {
            while bound * scale > ROW_LIMIT {
                scale *= 0.5;
                exponent -= 1;
            }
            // A row of denormal coefficients (a placement scaled by 1e-40,
            // say) stops where the scale itself would overflow `f32`.
            while bound * scale * 2.0 <= ROW_LIMIT && (scale * 2.0).is_finite() {
                scale *= 2.0;
                exponent += 1;
            }
        }
        Some(Row {
            coefficient: [0, 1, 2].map(|k| libm::roundf(r[k] * scale) as i32),
            constant: libm::roundf(r[3] * scale) as i64,
            exponent,
        })
    }

    /// The row at `q`: three 32 x 16-bit products, exact in `i64`.
    #[inline(always)]
    fn at(&self, q: [i16; 3]) -> i64 {
        let c = &self.coefficient;
        mul_32x16(c[0], q[0]) + mul_32x16(c[1], q[1]) + mul_32x16(c[2], q[2]) + self.constant
    }
}

/// `x / 2^s` truncated, for any `s` (a left shift below 0, saturated).
fn shift_down(x: u64, s: i32) -> u64 {
    match s {
        64.. => 0,
        0.. => shr_u64(x, s as u32),
        _ => x
            .checked_shl((-s) as u32)
            .filter(|y| y >> (-s) == x)
            .unwrap_or(u64::MAX),
    }
}

/// One frame's projection of one mesh.
#[derive(Clone, Copy, Debug)]
pub struct Projection {
    /// X, Y and Wc.
    rows: [Row; 3],
    /// The smallest `Wc` a vertex may have, in Wc's scale.
    w_floor: i64,
    /// The far plane's `Wc`, in Wc's scale: a vertex beyond it is
    /// [`Unprojected::Beyond`].
    w_far_plane: i64,
    /// `32767 2^15 Wc_far / (Wc_far - w_floor)`: depth is this times
    /// `(Wc - w_floor) / Wc`.
    depth_scale: Scaled,
    /// World directions to the screen frame, Q2.30.
    rotation: [[i32; 3]; 3],
    /// False when the camera and the box give no finite rows (hostile
    /// input): every vertex is then invalid.
    finite: bool,
}

/// `x` rounded to the nearest integer, as `i32` (saturated).
fn round_i32(x: f32) -> i32 {
    libm::roundf(x).clamp(-2147483520.0, 2147483520.0) as i32
}

/// The view depths a frame's depth keys span, in world units along the
/// view direction: objects drawn into one depth test share one range, so
/// their keys compare. Nearer vertices are dropped; farther ones take the
/// farthest key.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthRange {
    /// Nearest depth.
    pub near: f32,
    /// Farthest depth.
    pub far: f32,
}

impl DepthRange {
    /// The view depths that hold every sphere (world centre, radius) in
    /// front of `camera`, from its near plane on; `None` when no sphere
    /// is in front.
    ///
    /// ```
    /// use quadshade::camera::Camera;
    /// use quadshade::projection::DepthRange;
    /// let camera = Camera::builder().eye([0.0, 0.0, 4.0]).build().unwrap();
    /// let r = DepthRange::around(&camera, [([0.0, 0.0, 0.0], 1.0), ([0.0, 0.0, -2.0], 0.5)]).unwrap();
    /// assert!((r.near - 3.0).abs() < 1e-5 && (r.far - 6.5).abs() < 1e-5);
    /// ```
    #[must_use]
    pub fn around(
        camera: &Camera,
        spheres: impl IntoIterator<Item = ([f32; 3], f32)>,
    ) -> Option<DepthRange> {
        let mut range: Option<(f32, f32)> = None;
        for (centre, radius) in spheres {
            let d = camera.view_depth(centre);
            let (near, far) = ((d - radius).max(camera.near()), d + radius);
            if far > near {
                range = Some(range.map_or((near, far), |(a, b)| (a.min(near), b.max(far))));
            }
        }
        range.map(|(near, far)| DepthRange { near, far })
    }
}

impl Projection {
    /// The projection of a mesh packed in `bounds`, seen by `camera`, its
    /// depth keys over the box's own range of depths.
    #[must_use]
    pub fn new(camera: &Camera, bounds: &Bounds) -> Projection {
        Projection::placed(camera, bounds, &Placement::IDENTITY, None)
    }

    /// The projection of a mesh packed in `bounds`, placed in the world by
    /// `placement`, seen by `camera`, its depth keys over `depth` (the
    /// placed box's own range when `None`). A placement that is not
    /// valid makes every vertex invalid.
    #[must_use]
    pub fn placed(
        camera: &Camera,
        bounds: &Bounds,
        placement: &Placement,
        depth: Option<DepthRange>,
    ) -> Projection {
        let (w, h) = (camera.width() as f32 / 2.0, camera.height() as f32 / 2.0);
        let (cx, cy, cw) = (camera.clip_row(0), camera.clip_row(1), camera.clip_row(3));
        let world: [[f32; 4]; 3] = [
            core::array::from_fn(|j| w * (cx[j] + cw[j])),
            core::array::from_fn(|j| h * (cw[j] - cy[j])),
            cw,
        ];
        let identity = *placement == Placement::IDENTITY;
        // The identity's pull-back is exact; skipping it keeps the bits of
        // an unplaced mesh.
        let world = if identity {
            world
        } else {
            world.map(|r| placement.pull_back(r))
        };
        // Over packed q: coefficient r_k half_k / 32767, constant r . (centre, 1).
        let rows_f: [[f32; 4]; 3] = world.map(|r| {
            let mut out = [0.0; 4];
            for k in 0..3 {
                out[k] = r[k] * bounds.half[k] / PACKED_ONE as f32;
                out[3] += r[k] * bounds.centre[k];
            }
            out[3] += r[3];
            out
        });
        let screen = camera.screen_rotation();
        let turn = placement.rotation();
        let screen = if identity {
            screen
        } else {
            core::array::from_fn(|i| {
                core::array::from_fn(|j| (0..3).map(|k| screen[i][k] * turn[k][j]).sum())
            })
        };
        let rotation =
            screen.map(|r| r.map(|c| round_i32(c.clamp(-1.0, 1.0) * (1u32 << 30) as f32)));
        let rows = rows_f.map(Row::new);
        let range_valid =
            depth.is_none_or(|d| d.near >= 0.0 && d.near < d.far && d.far.is_finite());
        let (Some(x), Some(y), Some(wc), true, true) =
            (rows[0], rows[1], rows[2], placement.is_valid(), range_valid)
        else {
            let zero = Row {
                coefficient: [0; 3],
                constant: 0,
                exponent: 0,
            };
            return Projection {
                rows: [zero; 3],
                w_floor: 1,
                w_far_plane: 1,
                depth_scale: Scaled::ZERO,
                rotation,
                finite: false,
            };
        };
        let spread = wc
            .coefficient
            .iter()
            .map(|c| i64::from(c.unsigned_abs()))
            .sum::<i64>()
            * i64::from(PACKED_ONE);
        let scale = libm::ldexpf(1.0, wc.exponent);
        let (w_near, w_far) = match depth {
            None => (
                wc.constant.saturating_sub(spread),
                wc.constant.saturating_add(spread),
            ),
            Some(d) => (
                libm::roundf(d.near * scale) as i64,
                libm::roundf(d.far * scale) as i64,
            ),
        };
        let near_plane = libm::roundf(camera.near() * scale) as i64;
        // Saturated by the cast: a far plane beyond i64 drops nothing.
        let w_far_plane = libm::roundf(camera.far() * scale) as i64;
        let w_floor = w_near.max(near_plane).max(1);
        let depth_scale = if w_far > w_floor {
            let (m, e) = top32(w_far - w_floor);
            let range = reciprocal(m).map_or(Scaled::ZERO, |r| {
                Scaled::from_i64(i64::from(r.mantissa >> 1)).times_pow2(1 - r.shift as i32 - e)
            });
            Scaled::from_i64(i64::from(DEPTH_LIMIT >> 15) << 15) * Scaled::from_i64(w_far) * range
        } else {
            Scaled::ZERO
        };
        Projection {
            rows: [x, y, wc],
            w_floor,
            w_far_plane,
            depth_scale,
            rotation,
            finite: true,
        }
    }

    /// The vertex at packed coordinates `q` on screen, or `None` when it is
    /// invalid, nearer than the near plane, beyond the far plane or beyond
    /// the guard band.
    #[must_use]
    #[inline(always)]
    pub fn vertex(&self, q: [i16; 3]) -> Option<ProjectedVertex> {
        self.classify(q).ok()
    }

    /// The vertex at packed coordinates `q` on screen, or why not:
    /// [`Unprojected::Behind`] when it is nearer than the near plane (a
    /// triangle of it is clipped, [`Projection::near_cut`]),
    /// [`Unprojected::Beyond`] when it is beyond the far plane,
    /// [`Unprojected::Outside`] when it is invalid or beyond the guard
    /// band.
    ///
    /// # Errors
    /// [`Unprojected`], as above.
    #[inline(always)]
    pub fn classify(&self, q: [i16; 3]) -> Result<ProjectedVertex, Unprojected> {
        let c = self.clip_point(q).ok_or(Unprojected::Outside)?;
        if self.is_behind(&c) {
            return Err(Unprojected::Behind);
        }
        if c.w > self.w_far_plane {
            return Err(Unprojected::Beyond);
        }
        self.project(c).ok_or(Unprojected::Outside)
    }

    /// The rows at packed coordinates `q`, or `None` when `q` is the
    /// invalid position or the projection is not finite.
    #[must_use]
    #[inline(always)]
    pub fn clip_point(&self, q: [i16; 3]) -> Option<ClipPoint> {
        if q == INVALID_POSITION || !self.finite {
            return None;
        }
        let [xr, yr, wr] = &self.rows;
        Some(ClipPoint {
            x: xr.at(q),
            y: yr.at(q),
            w: wr.at(q),
        })
    }

    /// Whether `c` is nearer than the near plane (or behind the camera).
    #[must_use]
    pub const fn is_behind(&self, c: &ClipPoint) -> bool {
        c.w < self.w_floor
    }

    /// Where the segment from `front` (not behind) to `behind` meets the
    /// near plane: the point `(front (f - wb) + behind (wa - f)) / (wa -
    /// wb)` of `Wc = f`, the near plane's `Wc`, its rows rounded to the
    /// nearest integer (exact 128-bit products, one division each).
    /// Returns the point and the two weights (of `front`, of `behind`,
    /// both >= 0, summing to `wa - wb`) by which the segment's normals
    /// mix there; `None` unless `front` is in front and `behind` behind.
    #[must_use]
    pub fn near_cut(&self, front: &ClipPoint, behind: &ClipPoint) -> Option<(ClipPoint, [i64; 2])> {
        let f = self.w_floor;
        if self.is_behind(front) || !self.is_behind(behind) {
            return None;
        }
        let weights = [f - behind.w, front.w - f];
        let span = i128::from(front.w - behind.w);
        let mix = |a: i64, b: i64| -> i64 {
            let n = i128::from(a) * i128::from(weights[0]) + i128::from(b) * i128::from(weights[1]);
            // Rounded half away from zero; between a and b, so it fits.
            let q = (n.abs() + span / 2) / span;
            (if n < 0 { -q } else { q }) as i64
        };
        let cut = ClipPoint {
            x: mix(front.x, behind.x),
            y: mix(front.y, behind.y),
            w: f,
        };
        Some((cut, weights))
    }

    /// The point `c` on screen, or `None` when it is behind the near plane
    /// or beyond the guard band.
    #[must_use]
    #[inline(always)]
    pub fn project(&self, c: ClipPoint) -> Option<ProjectedVertex> {
        let [xr, yr, wr] = &self.rows;
        let wc = c.w;
        if wc < self.w_floor {
            return None;
        }
        // 1 / Wc = m 2^-(shift + e) from Wc's top 32 bits.
        let (wm, we) = top32(wc);
        let r = reciprocal(wm)?;
        // X / Wc in 1/256 px, rows' scales included: |X| m 2^(xe - shift -
        // we + 8 + e_w - e_x), rounded half away from 0.
        let snap = |v: i64, row: &Row| -> Option<i32> {
            let (xm, xe) = top32(v);
            let up = xe - r.shift as i32 - we + SUBPIXEL_BITS as i32 + wr.exponent - row.exponent;
            let p = mul_full_u(xm, r.mantissa);
            let p = if up >= 0 {
                p.checked_shl(up as u32).filter(|x| x >> up == p)?
            } else if up > -64 {
                // Half up: one bit more, its last bit added (one 64-bit
                // shift, not two).
                let twice = shr_u64(p, (-up) as u32 - 1);
                (twice >> 1) + (twice & 1)
            } else {
                0
            };
            let limit = (GUARD_BAND_PX as u64) << SUBPIXEL_BITS;
            (p <= limit).then(|| if v < 0 { -(p as i32) } else { p as i32 })
        };
        let position = SubpixelPoint::new(snap(c.x, xr)?, snap(c.y, yr)?);
        // (Wc - floor) / Wc in [0, 1) as Q0.31 from the same reciprocal,
        // then times the depth scale: two 32 x 32 products.
        let (tm, te) = top32(wc - self.w_floor);
        let fraction = mul_full_u(tm, r.mantissa);
        let down = r.shift as i32 + we - te - 31;
        let fraction = if down >= 64 {
            0
        } else if down > 0 {
            shr_u64(fraction, down as u32).min(i32::MAX as u64)
        } else {
            i32::MAX as u64
        };
        let Scaled { mantissa, exponent } = self.depth_scale;
        let depth = shift_down(
            mul_full_u(fraction as u32, mantissa.unsigned_abs()),
            31 - exponent,
        )
        .min(DEPTH_LIMIT as u64 - 1) as i32;
        Some(ProjectedVertex { position, depth })
    }

    /// The packed normal `n` turned into the screen frame, unnormalised.
    #[must_use]
    pub fn normal(&self, n: [i16; 3]) -> Vec3q {
        // |R| <= 2^30, |n| <= 2^15: each sum under 3 2^45; >> 18 fits i32.
        Vec3q(self.rotation.map(|r| {
            ((mul_32x16(r[0], n[0]) + mul_32x16(r[1], n[1]) + mul_32x16(r[2], n[2])) >> 18) as i32
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::pack_positions;

    /// A camera at the origin's side looking down -z, near plane at 1, and
    /// the projection of a box around the points.
    fn projection(points: &[[f32; 3]], packed: &mut [[i16; 3]]) -> Projection {
        let camera = Camera::builder()
            .eye([0.0, 0.0, 0.0])
            .target([0.0, 0.0, -1.0])
            .depth_range(1.0, 100.0)
            .viewport(64, 64)
            .build()
            .unwrap();
        let bounds = pack_positions(points, packed).unwrap();
        Projection::new(&camera, &bounds)
    }

    #[test]
    fn a_cut_lies_on_the_near_plane_and_on_its_segment() {
        let points = [[0.5, 0.25, -3.0], [-0.5, -0.25, 1.0], [0.0, 0.0, -2.0]];
        let mut packed = [[0i16; 3]; 3];
        let p = projection(&points, &mut packed);
        let (front, behind) = (
            p.clip_point(packed[0]).unwrap(),
            p.clip_point(packed[1]).unwrap(),
        );
        assert!(!p.is_behind(&front) && p.is_behind(&behind));
        assert_eq!(p.classify(packed[1]), Err(Unprojected::Behind));
        let (cut, [wf, wb]) = p.near_cut(&front, &behind).unwrap();
        assert_eq!(cut.w, p.w_floor);
        assert_eq!(wf + wb, front.w - behind.w);
        // On the segment: the cut's rows are its ends' mixed, to within
        // the rounding of each.
        let s = wb as f64 / (wf + wb) as f64;
        let on = |a: i64, b: i64| a as f64 + s * (b - a) as f64;
        assert!((cut.x as f64 - on(front.x, behind.x)).abs() <= 0.51);
        assert!((cut.y as f64 - on(front.y, behind.y)).abs() <= 0.51);
        // z = -1 on the segment from z = -3 to z = 1: half way, x = 0, y = 0.
        let v = p.project(cut).unwrap();
        assert_eq!(v.depth, 0, "the near plane has depth 0");
        let centre = 32 << SUBPIXEL_BITS;
        assert!((v.position.x - centre).abs() <= 1, "{v:?}");
        assert!((v.position.y - centre).abs() <= 1, "{v:?}");
        // Not a crossing: no cut.
        assert!(p.near_cut(&behind, &front).is_none());
        assert!(p.near_cut(&front, &front).is_none());
    }
}
