//! Per-pixel Phong along one row: each normal component stepped
//! linearly, normalised, lit.

use crate::intensity::Intensity;
use crate::light::Lighting;
use crate::quadric::Plane;
use crate::vector::Vec3q;

/// Per-pixel Phong of two layers of the same normals, as [`phong_row`]
/// for each: one normalisation per pixel, each layer's lighting.
pub(super) fn phong_rows(
    planes: &[Plane; 3],
    (first, second): (&Lighting, &Lighting),
    u0: i32,
    v: i32,
    (out, second_out): (&mut [Intensity], &mut [Intensity]),
) {
    let mut n = planes.map(|p| p.value_wrapping(u0, v));
    let step = planes.map(|p| p.d);
    for (slot, second_slot) in out.iter_mut().zip(second_out.iter_mut()) {
        let unit = Vec3q(n).normalised().unwrap_or(Vec3q::ZERO);
        *slot = first.intensity(unit);
        *second_slot = second.intensity(unit);
        for c in 0..3 {
            n[c] = n[c].saturating_add(step[c]);
        }
    }
}

/// Per-pixel Phong: each normal component stepped linearly along the row,
/// normalised, lit.
pub(super) fn phong_row(
    planes: &[Plane; 3],
    lighting: &Lighting,
    u0: i32,
    v: i32,
    out: &mut [Intensity],
) {
    // Inside the triangle each component is a convex combination of the
    // corners' (Q4.20, under 2^21): exact in wrapping i32.
    let mut n = planes.map(|p| p.value_wrapping(u0, v));
    let step = planes.map(|p| p.d);
    for slot in out.iter_mut() {
        let unit = Vec3q(n).normalised().unwrap_or(Vec3q::ZERO);
        *slot = lighting.intensity(unit);
        for c in 0..3 {
            n[c] = n[c].saturating_add(step[c]);
        }
    }
}
