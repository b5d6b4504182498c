//! Stability of the recurrences along long spans: arithmetic error against
//! span length (1 to 4096 px), with seeds computed exactly from the
//! quantised coefficients and with seeds rounded independently from f64.
//!
//! The surfaces are parabolas along one row of a very large triangle:
//! `I(u) = A u^2 + D u + F` in LSB, chosen so that `I` stays in 20..235 over
//! 4096 px (curvature `|A| ~ 200 / 4096^2`, a highlight anywhere on the
//! row). The error at length `n` is the largest `|fixed - f64|` over the
//! first `n` pixels, in LSB, maximised over the surfaces.

use quadshade::alu::Wrapping;
use quadshade::intensity::Intensity;
use quadshade::quadric::WIDE_FRAC;
use quadshade::quadric::{Quadric, WideQuadric};
use quadshade::span::wide::run_wide;
use quadshade::span::SpanMethod;
use quadshade::span::{run_method, step_cubic, step_cubic_shift, step_second, step_third};
use serde::Serialize;

/// Longest span measured.
pub const MAX_N: usize = 4096;

/// One curve of the chart.
#[derive(Debug, Clone, Serialize)]
pub struct Curve {
    /// Method name.
    pub method: String,
    /// `exact` or `rounded` seeds.
    pub seeds: &'static str,
    /// Error at span length 2^j, j = 0..=12.
    pub error_at: Vec<(usize, f64)>,
    /// The first power-of-two length where the error passes 0.5 LSB.
    pub crosses_half_lsb: Option<usize>,
}

/// f64 parabola in LSB: (a, d, f).
type Parabola = (f64, f64, f64);

fn parabolas() -> Vec<Parabola> {
    // Peak or trough at `c` px, height 215 LSB over half the span; the
    // irrational-ish factors keep the coefficients off the Q16.16 grid.
    let n = MAX_N as f64;
    [
        (0.137, 1.0),
        (0.5, -1.0),
        (0.713, 1.0),
        (1.3, -1.0),
        (-0.21, 1.0),
        (0.9071, -1.0),
    ]
    .iter()
    .map(|&(c, sign)| {
        let a = -sign * 215.0 / (n * n) * 1.000_7;
        let peak = if sign > 0.0 { 235.0 } else { 20.0 };
        // I(u) = a (u - c n)^2 + peak
        let u0 = c * n;
        (a, -2.0 * a * u0, a * u0 * u0 + peak)
    })
    .filter(|&(a, d, f)| {
        (0..MAX_N).all(|u| (-1000.0..1000.0).contains(&(a * (u * u) as f64 + d * u as f64 + f)))
    })
    .collect()
}

fn value(p: Parabola, u: usize) -> f64 {
    let u = u as f64;
    p.0 * u * u + p.1 * u + p.2
}

fn raw(x: f64) -> i32 {
    (x * 65536.0).round() as i32
}

fn quantised(p: Parabola) -> Quadric {
    Quadric {
        a: raw(p.0),
        d: raw(p.1),
        f: raw(p.2),
        ..Quadric::default()
    }
}

/// The methods of the chart: the recurrences (every fixed method but
/// the direct ones and the segments), bisection, and the wide fit.
#[must_use]
pub fn methods() -> Vec<SpanMethod> {
    let recurrences = SpanMethod::FIXED.into_iter().filter(|m| {
        !matches!(
            m,
            SpanMethod::Direct | SpanMethod::Horner | SpanMethod::SegmentsAuto | SpanMethod::Wide
        )
    });
    recurrences
        .chain([SpanMethod::Bisection { k: 12 }, SpanMethod::Wide])
        .collect()
}

/// The parabola with 40 fraction bits per coefficient, as a wide fit
/// would give it.
fn wide_quantised(p: Parabola) -> WideQuadric {
    let w = |x: f64| (x * (1u64 << WIDE_FRAC) as f64).round() as i64;
    WideQuadric {
        a: w(p.0),
        d: w(p.1),
        f: w(p.2),
        ..WideQuadric::default()
    }
}

/// Fills `out` with `method` from seeds rounded independently from f64
/// (each seed its own nearest Q16.16 value); the recurrence constants come
/// from the quantised coefficients. The core's own step functions do the
/// stepping.
fn fill_rounded_seeds(method: SpanMethod, p: Parabola, out: &mut [i32]) {
    let q = quantised(p);
    let alu = &mut Wrapping;
    let seed = |u: usize| raw(value(p, u));
    match method {
        SpanMethod::SecondDifference => {
            out[0] = seed(0);
            out[1] = seed(1);
            for j in 2..out.len() {
                out[j] = step_second(alu, &q, out[j - 2], out[j - 1]);
            }
        }
        SpanMethod::ThirdDifference | SpanMethod::Cubic | SpanMethod::CubicShift => {
            for (j, slot) in out.iter_mut().enumerate().take(3) {
                *slot = seed(j);
            }
            for j in 3..out.len() {
                let (i0, i1, i2) = (out[j - 3], out[j - 2], out[j - 1]);
                out[j] = match method {
                    SpanMethod::ThirdDifference => step_third(alu, &q, i0, i1, i2),
                    SpanMethod::Cubic => step_cubic(alu, i0, i1, i2),
                    _ => step_cubic_shift(alu, i0, i1, i2),
                };
            }
        }
        SpanMethod::ForwardDifference => {
            // I and d rounded on their own; 2A from the quantised A.
            let mut i = seed(0);
            let mut d = raw(value(p, 1) - value(p, 0));
            let two_a = q.a.wrapping_mul(2);
            for slot in out.iter_mut() {
                *slot = i;
                i = i.wrapping_add(d);
                d = d.wrapping_add(two_a);
            }
        }
        _ => {
            // (3) and bisection have no second seed: the same as exact.
            let mut tmp = vec![Intensity::ZERO; out.len()];
            run_method(alu, &q, method, 0, 0, &mut tmp);
            for (o, t) in out.iter_mut().zip(tmp) {
                *o = t.to_bits();
            }
        }
    }
}

fn curve(method: SpanMethod, seeds: &'static str) -> Curve {
    let mut worst = vec![0f64; MAX_N];
    for p in parabolas() {
        let mut out = vec![0i32; MAX_N];
        if method == SpanMethod::Wide {
            // Its own wide surface; its seeds are rounded per segment by
            // construction, so both curves are this one.
            let mut tmp = vec![Intensity::ZERO; MAX_N];
            run_wide(&mut Wrapping, &wide_quantised(p), 0, 0, &mut tmp);
            out = tmp.iter().map(|i| i.to_bits()).collect();
        } else if seeds == "exact" {
            let mut tmp = vec![Intensity::ZERO; MAX_N];
            run_method(&mut Wrapping, &quantised(p), method, 0, 0, &mut tmp);
            out = tmp.iter().map(|i| i.to_bits()).collect();
        } else {
            fill_rounded_seeds(method, p, &mut out);
        }
        let mut running = 0f64;
        for (u, &o) in out.iter().enumerate() {
            running = running.max((f64::from(o) / 65536.0 - value(p, u)).abs());
            worst[u] = worst[u].max(running);
        }
    }
    let error_at: Vec<(usize, f64)> = (0..=12)
        .map(|j| (1usize << j, worst[(1 << j) - 1]))
        .collect();
    let crosses_half_lsb = error_at.iter().find(|(_, e)| *e > 0.5).map(|(n, _)| *n);
    Curve {
        method: method.to_string(),
        seeds,
        error_at,
        crosses_half_lsb,
    }
}

/// Every curve: each method with exact and with rounded seeds.
#[must_use]
pub fn curves() -> Vec<Curve> {
    methods()
        .into_iter()
        .flat_map(|m| [curve(m, "exact"), curve(m, "rounded")])
        .collect()
}
