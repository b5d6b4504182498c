//! The documented error bounds of the span methods hold:
//! on random quadrics and spans up to 4096 px the measured error of every
//! method against formula (2) on the same quantised coefficients never
//! exceeds `span::bounds::method_bound`, and the exponent chosen for a
//! budget keeps within it.

use proptest::prelude::*;
use quadshade::intensity::Intensity;
use quadshade::quadric::Quadric;
use quadshade::span::bounds::{method_bound, segment_exponent_for};
use quadshade::span::MAX_K;
use quadshade::span::{fill_span, SpanMethod, SpanPath};

mod common;
use common::exact;

fn methods() -> Vec<SpanMethod> {
    let mut m = SpanMethod::FIXED.to_vec();
    for k in 0..=MAX_K as u8 {
        m.push(SpanMethod::Segments { k });
        m.push(SpanMethod::Bisection { k });
    }
    m
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn measured_error_never_exceeds_the_bound(n in 1usize..=4096, a in -4000i32..4000, d in -(1i32 << 22)..(1 << 22), f in 0i32..(255 << 16), u0 in 0i32..64) {
        // Keep |I| in range over the span: scale the slope to the length.
        let d = (i64::from(d) * 64 / n as i64) as i32;
        let a = (i64::from(a) * 64 / (n as i64 * n as i64 / 64 + 1)) as i32;
        let q = Quadric { a, d, f, ..Quadric::default() };
        let mut out = vec![Intensity::ZERO; n];
        for m in methods() {
            let path = fill_span(&q, m, u0, 0, &mut out).unwrap();
            prop_assume!(path == SpanPath::Fast);
            let bound = method_bound(m, a);
            let worst = out.iter().enumerate().map(|(j, i)| (i128::from(i.to_bits()) - exact(&q, u0 + j as i32, 0)).abs()).max().unwrap();
            prop_assert!(worst <= i128::from(bound), "{m}: {worst} > {bound} (n {n}, a {a})");
        }
    }

    #[test]
    fn the_chosen_exponent_keeps_the_budget(a in -(1i32 << 20)..(1 << 20), budget in 1i64..(1 << 16)) {
        let k = segment_exponent_for(a, budget);
        let at = |k: u32| method_bound(SpanMethod::Segments { k: k as u8 }, a);
        prop_assert!(k == 0 || at(k) <= budget, "k {} bound {}", k, at(k));
        if k < MAX_K {
            prop_assert!(at(k + 1) > budget, "k + 1 = {} also fits", k + 1);
        }
    }
}

/// The bound is tight: a parabola's chord reaches |A| h^2 / 4 at the
/// middle of a piece.
#[test]
fn the_segment_bound_is_reached() {
    let q = Quadric {
        a: 1 << 10,
        ..Quadric::default()
    };
    let mut out = vec![Intensity::ZERO; 16];
    fill_span(&q, SpanMethod::Segments { k: 4 }, 0, 0, &mut out).unwrap();
    let worst = (0..16)
        .map(|j| (i128::from(out[j].to_bits()) - exact(&q, j as i32, 0)).abs())
        .max()
        .unwrap();
    assert_eq!(
        worst,
        i128::from(method_bound(SpanMethod::Segments { k: 4 }, q.a)) - 1
    );
}
