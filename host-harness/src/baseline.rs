//! Baselines that are not part of the core: per-pixel Phong in `f32`, the
//! float path a shader with an FPU would take. Same formula (1), same
//! screen-space interpolation of normals as the core's fixed-point Phong.

/// Fills `out` with 8-bit intensities of per-pixel Blinn-Phong in `f32`
/// along a row: the normal starts at `n0`, steps by `dn` per pixel, is
/// normalised and lit (`light` and `half` unit vectors; `k` = ka, kd, ks;
/// integer exponent `shininess` by repeated squaring, as the core does).
pub fn phong_f32_span(
    n0: [f32; 3],
    dn: [f32; 3],
    light: [f32; 3],
    half: [f32; 3],
    k: [f32; 3],
    shininess: u32,
    out: &mut [u8],
) {
    let mut n = n0;
    for slot in out.iter_mut() {
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        let inv = if len > 0.0 { 1.0 / len } else { 0.0 };
        let u = [n[0] * inv, n[1] * inv, n[2] * inv];
        let nl = u[0] * light[0] + u[1] * light[1] + u[2] * light[2];
        let mut i = k[0];
        if nl > 0.0 {
            i += k[1] * nl;
            let c = (u[0] * half[0] + u[1] * half[1] + u[2] * half[2]).max(0.0);
            let (mut base, mut acc, mut e) = (c, 1.0f32, shininess);
            while e > 0 {
                if e & 1 == 1 {
                    acc *= base;
                }
                base *= base;
                e >>= 1;
            }
            i += k[2] * acc;
        }
        *slot = (i.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
        for c in 0..3 {
            n[c] += dn[c];
        }
    }
}
