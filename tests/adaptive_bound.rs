//! The adaptive bound against dense sampling: over random triangles and
//! pieces of normals (spreads from a hundredth of a radian to most of
//! one), lights and materials (shininess 0 to 256), Gouraud's plane and
//! the six-node quadric, both computed in f64 from the f64 lighting of the
//! same normals, never stray further from that lighting than the bound
//! says, wherever the bound is given.

use quadshade::adaptive::bound::{bound, ErrorBound};
use quadshade::light::{LightTerm, Lighting, Material, ReflectionModel};
use quadshade::vector::{Vec3q, VEC_ONE};

use quadshade_harness::xorshift::Xorshift as Stream;

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn q(v: [f64; 3]) -> Vec3q {
    Vec3q(v.map(|c| (c * f64::from(VEC_ONE)).round() as i32))
}

fn f(v: Vec3q) -> [f64; 3] {
    v.0.map(|c| f64::from(c) / f64::from(VEC_ONE))
}

/// Formula (1), Blinn, in f64 at the normalised `m`, in raw Q16.16.
fn truth(m: [f64; 3], l: [f64; 3], h: [f64; 3], (ka, kd, ks, n): (f64, f64, f64, i32)) -> f64 {
    let len = dot(m, m).sqrt();
    let nn = m.map(|c| c / len);
    let nl = dot(nn, l);
    let mut i = ka;
    if nl > 0.0 {
        i += kd * nl;
        let c = dot(nn, h);
        if c > 0.0 || n == 0 {
            i += ks * c.max(0.0).powi(n);
        }
    }
    i * 255.0 * 65536.0
}

/// The largest distances of Gouraud's plane and the quadric from the f64
/// lighting (every light of `lighting`, at its level; the ambient, a
/// constant both reproduce, left out) over the piece of corner normals
/// `unit`, sampled densely, and the bound, where it is given.
fn sampled_errors(unit: &[Vec3q; 3], lighting: &Lighting) -> Option<(f64, f64, ErrorBound)> {
    let b = bound(unit, lighting)?;
    let n = i32::from(lighting.material().shininess());
    let p = unit.map(f);
    let at = |w: [f64; 3]| {
        let mix = [0, 1, 2].map(|c| (0..3).map(|k| w[k] * p[k][c]).sum::<f64>());
        let one = |t: &LightTerm| {
            let k = |x: i32| f64::from(x) / f64::from(VEC_ONE);
            truth(mix, f(t.light), f(t.half), (0.0, k(t.kd), k(t.ks), n))
        };
        lighting.terms().iter().map(one).sum::<f64>()
    };
    let vertex = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].map(at);
    let mid = [[0.5, 0.5, 0.0], [0.0, 0.5, 0.5], [0.5, 0.0, 0.5]].map(at);
    let (mut e_g, mut e_q) = (0.0f64, 0.0f64);
    let steps = 24;
    for i in 0..=steps {
        for j in 0..=steps - i {
            let w = [i, j, steps - i - j].map(|x| f64::from(x) / f64::from(steps));
            let t = at(w);
            let plane: f64 = (0..3).map(|k| vertex[k] * w[k]).sum();
            let quad: f64 = (0..3)
                .map(|k| {
                    vertex[k] * w[k] * (2.0 * w[k] - 1.0) + 4.0 * mid[k] * w[k] * w[(k + 1) % 3]
                })
                .sum();
            e_g = e_g.max((t - plane).abs());
            e_q = e_q.max((t - quad).abs());
        }
    }
    Some((e_g, e_q, b))
}

/// Random corner normals around one axis, spread by up to `spread`; every
/// other case a piece, its corners blended from the whole's.
fn corners(s: &mut Stream, case: usize) -> [Vec3q; 3] {
    let axis = s.direction_f64();
    let spread = [0.01, 0.05, 0.15, 0.4, 0.9][case % 5] * s.unit_f64();
    let corner = |s: &mut Stream| {
        let d = s.direction_f64();
        let v = [0, 1, 2].map(|k| axis[k] + spread * d[k]);
        let n = dot(v, v).sqrt();
        v.map(|c| c / n)
    };
    let unit = [corner(s), corner(s), corner(s)].map(q);
    if case.is_multiple_of(2) {
        return unit;
    }
    let blend = |w: [i64; 3]| {
        Vec3q(
            [0, 1, 2]
                .map(|c| ((0..3).map(|k| i64::from(unit[k].0[c]) * w[k]).sum::<i64>() >> 2) as i32),
        )
    };
    [blend([2, 1, 1]), blend([1, 3, 0]), blend([1, 1, 2])]
}

/// A random shininess and material.
fn material(s: &mut Stream) -> Material {
    let n = [0, 1, 2, 3, 5, 10, 20, 40, 100, 256][(s.unit_f64() * 10.0) as usize % 10];
    let (ka, kd, ks) = (0.1 * s.unit_f64(), s.unit_f64() * 0.7, s.unit_f64() * 0.5);
    Material::new(ka as f32, kd as f32, ks as f32, n as f32, [255; 3]).unwrap()
}

/// Checks the bound on `cases` random pieces lit as `lighting` makes them
/// (from the stream), and that it is given (and under 1/2 LSB) often
/// enough: at least `min` times (and `min / 5`).
fn check_cases(
    seed: u64,
    cases: usize,
    min: usize,
    lighting: impl Fn(&mut Stream, usize, Material) -> Lighting,
) {
    let mut s = Stream(seed);
    let (mut checked, mut proven_quadric) = (0, 0);
    for case in 0..cases {
        let unit = corners(&mut s, case);
        let m = material(&mut s);
        let lighting = lighting(&mut s, case, m);
        let Some((e_g, e_q, b)) = sampled_errors(&unit, &lighting) else {
            continue;
        };
        // f64's own rounding: far below a raw step.
        let (g, q) = (b.gouraud as f64 + 1e-6, b.quadric as f64 + 1e-6);
        assert!(e_g <= g, "case {case}: plane {e_g} > {g} ({unit:?})");
        assert!(e_q <= q, "case {case}: quadric {e_q} > {q} ({unit:?})");
        checked += 1;
        // 0.5 LSB: the bound decides something.
        proven_quadric += usize::from(b.quadric < 1 << 15);
    }
    assert!(
        checked > min && proven_quadric > min / 5,
        "{checked} bounded, {proven_quadric} under 0.5 LSB"
    );
}

#[test]
fn the_bound_holds_against_dense_sampling() {
    check_cases(0x2545_f491_4f6c_dd1d, 4000, 1500, |s, _, m| {
        Lighting::new(q(s.direction_f64()), ReflectionModel::Blinn, m).unwrap()
    });
}

/// Two to `MAX_LIGHTS` lights at random levels: the bound summed over
/// the lights holds too.
#[test]
fn the_bound_of_several_lights_holds_against_dense_sampling() {
    check_cases(0x9e37_79b9_7f4a_7c15, 3000, 800, |s, case, m| {
        let level = |s: &mut Stream| (s.unit_f64() * f64::from(VEC_ONE)) as i32;
        let mut lighting = Lighting::new(q(s.direction_f64()), ReflectionModel::Blinn, m)
            .unwrap()
            .with_level(level(s));
        let max = quadshade::light::MAX_LIGHTS;
        for _ in 0..1 + case % (max - 1) {
            let (d, l) = (s.direction_f64(), level(s));
            lighting = lighting.with_light(q(d), l).unwrap();
        }
        lighting
    });
}
