//! Bit-exactness of every span filler against an exact `i128` model of the
//! same quantised coefficients.

use proptest::prelude::*;
use quadshade::alu::Wrapping;
use quadshade::intensity::Intensity;
use quadshade::quadric::Quadric;
use quadshade::span::{fill_span, SpanMethod, SpanPath};
use quadshade::span::{Jump, MAX_K};

mod common;
use common::exact as model;

fn all_methods() -> Vec<SpanMethod> {
    let mut m = SpanMethod::FIXED.to_vec();
    for k in 0..=MAX_K as u8 {
        m.push(SpanMethod::Segments { k });
        m.push(SpanMethod::Bisection { k });
    }
    m
}

/// Quadrics whose values stay near the intensity range over a span of `n`
/// pixels starting near `u0`: coefficients scaled like a real triangle of
/// that size, with random raw low bits so every bit pattern is exercised.
fn quadric_for(n: i32) -> impl Strategy<Value = (Quadric, i32, i32)> {
    let n2 = i64::from(n) * i64::from(n);
    let lim_a = ((1i64 << 25) / n2).max(1) as i32;
    let lim_d = ((1i64 << 25) / i64::from(n)).max(1) as i32;
    (
        -lim_a..=lim_a,
        -lim_a..=lim_a,
        -lim_a..=lim_a,
        -lim_d..=lim_d,
        -lim_d..=lim_d,
        -(1 << 26)..=(1 << 27),
        0..n,
        0..n.min(4096),
    )
        .prop_map(|(a, b, c, d, e, f, u0, v)| (Quadric { a, b, c, d, e, f }, u0, v))
}

fn span_case() -> impl Strategy<Value = (Quadric, i32, i32, usize)> {
    (1i32..=4096)
        .prop_flat_map(|n| quadric_for(n).prop_map(move |(q, u0, v)| (q, u0, v, n as usize)))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn exact_methods_match_the_model((q, u0, v, n) in span_case()) {
        for method in all_methods().into_iter().filter(|m| m.is_exact()) {
            let mut out = vec![Intensity::ZERO; n];
            let path = fill_span(&q, method, u0, v, &mut out).unwrap();
            for (j, got) in out.iter().enumerate() {
                let want = model(&q, u0 + j as i32, v);
                let want = want.clamp(i128::from(i32::MIN), i128::from(i32::MAX)) as i32;
                prop_assert_eq!(got.to_bits(), want, "{} ({:?}) pixel {} of {}", method, path, j, n);
            }
            if method.overhang(n) == 0 {
                // The strategy keeps |I| < 2^29 over [0, 2n): no guard may fire.
                prop_assert_eq!(path, SpanPath::Fast, "{}", method);
            }
        }
    }

    #[test]
    fn segments_interpolate_the_exact_end_points((q, u0, v, n) in span_case(), k in 0u8..=MAX_K as u8) {
        let mut out = vec![Intensity::ZERO; n];
        let path = fill_span(&q, SpanMethod::Segments { k }, u0, v, &mut out).unwrap();
        prop_assume!(path == SpanPath::Fast);
        // Segments: full 2^k pieces, then the binary pieces of the rest,
        // longest first; each linear between its exact end points.
        let mut pieces = Vec::new();
        let full = n >> k << k;
        pieces.extend((0..full).step_by(1 << k).map(|s| (s, 1usize << k)));
        let mut start = full;
        for bit in (0..k).rev() {
            if (n - full) >> bit & 1 == 1 {
                pieces.push((start, 1 << bit));
                start += 1 << bit;
            }
        }
        prop_assert_eq!(pieces.iter().map(|p| p.1).sum::<usize>(), n);
        for (s, len) in pieces {
            let left = model(&q, u0 + s as i32, v);
            let right = model(&q, u0 + (s + len) as i32, v);
            for t in 0..len {
                let want = left + ((right - left) * t as i128).div_euclid(len as i128);
                prop_assert_eq!(i128::from(out[s + t].to_bits()), want, "pixel {} of {}, k {}", s + t, n, k);
            }
        }
    }

    #[test]
    fn the_jump_lands_where_single_steps_do((q, u0, v, _n) in span_case(), k in 0u32..=MAX_K) {
        let mut alu = Wrapping;
        let cv = q.c.wrapping_mul(v);
        let jump = Jump::new(&mut alu, &q, cv, k);
        let start = model(&q, u0, v);
        prop_assume!(start.abs() < 1 << 30);
        let landed = jump.next(&mut alu, start as i32, q.a.wrapping_mul(u0));
        // 2^k single steps of formula (3).
        let mut i = start as i32;
        for x in u0..u0 + (1 << k) {
            i = quadshade::span::step_first(&mut alu, &q, i, x, cv);
        }
        prop_assert_eq!(landed, i);
        let want = model(&q, u0 + (1 << k), v);
        prop_assume!(want.abs() < 1 << 30);
        prop_assert_eq!(i128::from(landed), want);
    }
}

#[test]
fn out_of_range_spans_take_the_guarded_path_and_saturate() {
    // I = 2^14 u^2 LSB: leaves Q16.16 after a few pixels.
    let q = Quadric {
        a: 1 << 30,
        ..Quadric::default()
    };
    for method in all_methods() {
        let mut out = vec![Intensity::ZERO; 64];
        let path = fill_span(&q, method, 0, 0, &mut out).unwrap();
        assert_eq!(path, SpanPath::Guarded, "{method}");
        assert_eq!(out[0].to_bits(), 0);
        assert_eq!(
            out[63].to_bits(),
            i32::MAX,
            "{method} must saturate, not wrap"
        );
    }
}

#[test]
fn spans_outside_the_domain_are_refused() {
    let q = Quadric::default();
    let mut out = vec![Intensity::ZERO; 8];
    assert!(fill_span(&q, SpanMethod::Direct, 1 << 15, 0, &mut out).is_err());
    assert!(fill_span(&q, SpanMethod::Direct, 0, -(1 << 15), &mut out).is_err());
}
