//! Operation counts of every span filler, beside the paper's cost table.
//!
//! The counts come from running the core's own span fillers with the
//! counting arithmetic ([`quadshade::alu::Counting`]) on one span of `n` pixels;
//! the paper's figures come from its per-n formulas (docs/method.md section 4),
//! which give Table 1 at n = 16.

use quadshade::alu::{Counting, OpCounts};
use quadshade::intensity::Intensity;
use quadshade::point::SubpixelPoint;
use quadshade::quadric::{Nodes, Quadric};
use quadshade::span::run_method;
use quadshade::span::SpanMethod;
use serde::Serialize;

/// The paper's counts for its formulas at `n` points: (mul, add, shift).
#[must_use]
pub fn paper_counts(method: SpanMethod, n: u64) -> Option<(u64, u64, u64)> {
    Some(match method {
        SpanMethod::Direct => (10 * n, 5 * n, 0),
        SpanMethod::Horner => (5 * n, 5 * n, 0),
        SpanMethod::FirstDifference => (n + 4, 4 * n + 1, n - 1),
        SpanMethod::SecondDifference => (6, 2 * n + 5, 2 * n - 3),
        SpanMethod::ThirdDifference => (6, 3 * n + 2, 2 * n - 3),
        SpanMethod::Cubic => (2 * n, 2 * n + 5, 3),
        SpanMethod::CubicShift => (6, 4 * n - 1, 2 * n - 3),
        _ => return None,
    })
}

/// One row of the table.
#[derive(Debug, Serialize)]
pub struct OpsRow {
    /// Command-line name of the method.
    pub method: String,
    /// The paper's formula number, if any.
    pub formula: Option<&'static str>,
    /// Multiplies counted.
    pub mul: u64,
    /// Adds, subtracts and compares counted.
    pub add: u64,
    /// Shift instructions counted.
    pub shift: u64,
    /// Shift steps counted (shift by k counts k).
    pub shift_steps: u64,
    /// The paper's cost model on our counts: 8 mul + add + shift steps.
    pub cycles: u64,
    /// The paper's (mul, add, shift) for its formula.
    pub paper: Option<(u64, u64, u64)>,
    /// The paper's total cycles.
    pub paper_cycles: Option<u64>,
}

/// The quadric the counts are taken on: a fit of a real lit triangle. Only
/// the DDA of `segments-K` has a data-dependent branch.
fn sample_quadric() -> Quadric {
    let tri = [
        SubpixelPoint::new(0, 0),
        SubpixelPoint::new(64 * 256, 8 * 256),
        SubpixelPoint::new(16 * 256, 64 * 256),
    ];
    let lsb = |x: i16| Intensity::from_lsb(x);
    let nodes = Nodes {
        vertex: [lsb(40), lsb(180), lsb(90)],
        midpoint: [lsb(150), lsb(200), lsb(110)],
    };
    Quadric::fit(&tri.into(), (0, 0), &nodes).expect("the sample triangle has area")
}

/// Counts one span of `n` pixels.
#[must_use]
pub fn count(method: SpanMethod, n: usize) -> OpCounts {
    let q = sample_quadric();
    let mut alu = Counting::default();
    let mut out = vec![Intensity::ZERO; n];
    run_method(&mut alu, &q, method, 0, 3, &mut out);
    alu.counts
}

/// The methods of the table: the fixed ones, then segments and bisection
/// with k = 2, 3, 4. `wide` is left out: its per-segment work is in
/// `i128`, which the 32-bit operation counts do not express.
#[must_use]
pub fn table_methods() -> Vec<SpanMethod> {
    let mut m: Vec<SpanMethod> = SpanMethod::FIXED
        .into_iter()
        .filter(|&m| m != SpanMethod::Wide)
        .collect();
    for k in 2..=4 {
        m.push(SpanMethod::Segments { k });
    }
    for k in 2..=4 {
        m.push(SpanMethod::Bisection { k });
    }
    m
}

/// Every row for spans of `n` pixels.
#[must_use]
pub fn table(n: usize) -> Vec<OpsRow> {
    table_methods()
        .into_iter()
        .map(|method| {
            let c = count(method, n);
            let paper = paper_counts(method, n as u64);
            OpsRow {
                method: method.to_string(),
                formula: method.formula(),
                mul: c.mul,
                add: c.add,
                shift: c.shift,
                shift_steps: c.shift_steps,
                cycles: c.paper_cycles(),
                paper,
                paper_cycles: paper.map(|(m, a, s)| 8 * m + a + s),
            }
        })
        .collect()
}

/// The table as text.
#[must_use]
pub fn render_text(rows: &[OpsRow], n: usize) -> String {
    let mut s = format!(
        "operations for one span of n = {n} pixels (multiply = 8 cycles, add and 1-bit shift = 1)\n\
         {:<13} {:>8} | {:>5} {:>5} {:>5} {:>6} {:>6} | {:>5} {:>5} {:>5} {:>6}\n",
        "method", "formula", "mul", "add", "shift", "steps", "cycles", "p.mul", "p.add", "p.sh", "paper"
    );
    let opt = |v: Option<u64>| v.map_or("-".to_string(), |v| v.to_string());
    for r in rows {
        let (pm, pa, ps) = match r.paper {
            Some((m, a, sh)) => (Some(m), Some(a), Some(sh)),
            None => (None, None, None),
        };
        s += &format!(
            "{:<13} {:>8} | {:>5} {:>5} {:>5} {:>6} {:>6} | {:>5} {:>5} {:>5} {:>6}\n",
            r.method,
            r.formula.unwrap_or("-"),
            r.mul,
            r.add,
            r.shift,
            r.shift_steps,
            r.cycles,
            opt(pm),
            opt(pa),
            opt(ps),
            opt(r.paper_cycles)
        );
    }
    s
}
