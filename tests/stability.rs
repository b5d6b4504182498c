//! Stability where methods fail: the stress cases of
//! `quadshade_harness::stress` (also a section of the report) keep their
//! coverage exact, and Phong and adaptive stay within 1 LSB, whatever the
//! quadric methods do there.

use quadshade_harness::stress::{all, Outcome};

fn outcome<'a>(all: &'a [Outcome], case: &str, method: &str) -> &'a Outcome {
    all.iter()
        .find(|o| o.case.starts_with(case) && o.method == method)
        .unwrap()
}

#[test]
fn every_case_stays_defined() {
    let all = all().unwrap();
    for o in &all {
        eprintln!("{:<28} {:<14} max {:8.3} LSB", o.case, o.method, o.max_err);
        assert_eq!(o.coverage_mismatch, 0, "{} {}", o.case, o.method);
        if o.method == "phong" || o.method == "adaptive" {
            assert!(o.max_err <= 1.0, "{} {}: {}", o.case, o.method, o.max_err);
        }
    }
    // No single quadric follows a narrow highlight or the kink: the
    // methods' own model error, measured, not hidden.
    assert!(outcome(&all, "narrow highlight", "forward-diff").max_err > 10.0);
    assert!(outcome(&all, "narrow highlight", "gouraud").max_err > 10.0);
    let t = outcome(&all, "terminator", "forward-diff").max_err;
    assert!(t > outcome(&all, "terminator", "phong").max_err);
}
