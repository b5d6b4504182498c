//! The adaptive bound against dense sampling: over random triangles and
//! pieces of normals (spreads from a hundredth of a radian to most of
//! one), lights and materials (shininess 0 to 256), Gouraud's plane and
//! the six-node quadric, both computed in f64 from the f64 lighting of the
//! same normals, never stray further from that lighting than the bound
//! says, wherever the bound is given; nor does the quadric of each of a
//! piece's four children through its own nodes, nor a surface the
//! estimate proves from its samples.

use quadshade::adaptive::bound::{
    bound, regularity, regularity_within, ErrorBound, Regularity, Within,
};
use quadshade::adaptive::estimate::{choose, sample_slack, Basis, Candidate, Decision};
use quadshade::adaptive::split::blend;
use quadshade::adaptive::Choice;
use quadshade::light::{Lighting, Material, ReflectionModel};
use quadshade::vector::{Vec3q, VEC_ONE};

use quadshade_harness::xorshift::Xorshift as Stream;

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn q(v: [f64; 3]) -> Vec3q {
    Vec3q(v.map(|c| (c * f64::from(VEC_ONE)).round() as i32))
}

/// The largest distances of Gouraud's plane and the quadric from the f64
/// lighting over the piece of corner normals `unit`, sampled densely, and
/// the bound, where it is given.
fn sampled_errors(unit: &[Vec3q; 3], lighting: &Lighting) -> Option<(f64, f64, ErrorBound)> {
    let b = bound(unit, lighting)?;
    let (e_g, e_q) = quadshade_harness::bound_tightness::sampled_errors(unit, lighting, 24);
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

/// The corners of the four children of a split at the edge midpoints,
/// twice their blends (exact; the lighting normalises them).
fn children_of(p: &[Vec3q; 3]) -> [[Vec3q; 3]; 4] {
    let sum = |i: usize, j: usize| Vec3q([0, 1, 2].map(|c| p[i].0[c] + p[j].0[c]));
    let (m01, m12, m20) = (sum(0, 1), sum(1, 2), sum(2, 0));
    [
        [sum(0, 0), m01, m20],
        [m01, sum(1, 1), m12],
        [m20, m12, sum(2, 2)],
        [m01, m12, m20],
    ]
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
        let children = b.children as f64 + 1e-6;
        for child in children_of(&unit) {
            let (_, e_c) =
                quadshade_harness::bound_tightness::sampled_errors(&child, &lighting, 12);
            assert!(
                e_c <= children,
                "case {case}: child {e_c} > {children} ({unit:?})"
            );
        }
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

/// The bound computed only up to an allowance admits exactly what the
/// whole bound admits, and is the whole bound wherever that is admitted.
#[test]
fn a_bound_within_an_allowance_decides_as_the_whole_bound() {
    let mut s = Stream(0x51a7_3c0d_e1f2_9b48);
    let mut cut = 0;
    for case in 0..4000 {
        let unit = corners(&mut s, case);
        let lighting = Lighting::new(
            q(s.direction_f64()),
            ReflectionModel::Blinn,
            material(&mut s),
        )
        .unwrap();
        let whole = regularity(&unit, &lighting);
        // Allowances from 1/64 to 4 LSB; the children's none (negative)
        // every other case, else from 1/64 to 32 LSB.
        let allowance = (1i64 << 10) << (s.unit_f64() * 8.0) as u32;
        let children = (1i64 << 10) << (s.unit_f64() * 11.0) as u32;
        let children = if case % 2 == 0 { -1 } else { children };
        let within = Within {
            surfaces: allowance,
            children,
        };
        match (whole, regularity_within(&unit, &lighting, within)) {
            (Regularity::Bounded(w), Regularity::Bounded(b)) => {
                for (w, b, allowance) in [
                    (w.gouraud, b.gouraud, allowance),
                    (w.quadric, b.quadric, allowance),
                    (w.children, b.children, children),
                ] {
                    assert_eq!(w <= allowance, b <= allowance, "case {case}");
                    assert!(b <= w, "case {case}: {b} > {w}");
                    if w <= allowance {
                        assert_eq!(b, w, "case {case}");
                    }
                }
                cut += usize::from(w != b);
            }
            (w, b) => assert_eq!(w, b, "case {case}"),
        }
    }
    assert!(cut > 100, "only {cut} bounds cut short");
}

/// A surface the estimate proves from its samples is within the
/// allowance of the f64 lighting, sampled densely: the samples' margin
/// holds. And samples prove something often enough to matter.
#[test]
fn samples_prove_only_what_holds() {
    let mut s = Stream(0x0bad_5eed_1234_5678);
    let (mut sampled, mut proven) = (0, 0);
    for case in 0..20_000 {
        let p = corners(&mut s, case);
        let lighting = Lighting::new(
            q(s.direction_f64()),
            ReflectionModel::Blinn,
            material(&mut s),
        )
        .unwrap();
        // Allowances from 1/16 to 4 LSB.
        let allowance = (1i64 << 12) << (s.unit_f64() * 7.0) as u32;
        let lit = |w: [i64; 3]| lighting.intensity(blend(&p, w, 4));
        let c = Candidate {
            vertex: [[12, 0, 0], [0, 12, 0], [0, 0, 12]].map(lit),
            regularity: regularity_within(
                &p,
                &lighting,
                Within {
                    surfaces: allowance,
                    children: allowance,
                },
            ),
            allowance,
            area_px: 1000,
            splits_left: 0,
            slack: sample_slack(lighting.arithmetic_error()),
        };
        let e = choose(&c, || [[6, 6, 0], [0, 6, 6], [6, 0, 6]].map(lit), lit);
        if e.basis != Basis::Samples {
            continue;
        }
        sampled += 1;
        let (e_g, e_q) = quadshade_harness::bound_tightness::sampled_errors(&p, &lighting, 48);
        let a = allowance as f64 + 1e-6;
        match e.decision {
            Decision::Surface(Choice::Gouraud) => {
                assert!(e_g <= a, "case {case}: plane {e_g} > {a} ({p:?})");
                proven += 1;
            }
            Decision::Surface(Choice::Quadric) => {
                assert!(e_q <= a, "case {case}: quadric {e_q} > {a} ({p:?})");
                proven += 1;
            }
            _ => {}
        }
    }
    assert!(
        sampled > 200 && proven > 100,
        "{sampled} sampled, {proven} proven"
    );
}
