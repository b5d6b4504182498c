//! Shading mode names on the command line: the core's one table
//! ([`ShadingMode::parse`], its `Display`), and the list the report runs.

use quadshade::intensity::Intensity;
use quadshade::mode::ShadingMode;
use quadshade::span::SpanMethod;

/// The name of a mode.
#[must_use]
pub fn name(mode: ShadingMode) -> String {
    mode.to_string()
}

/// Parses a mode name.
///
/// # Errors
/// An unknown name, with the list of known ones.
pub fn parse(s: &str) -> Result<ShadingMode, String> {
    ShadingMode::parse(s).map_err(|e| format!("unknown mode '{s}' ({e})"))
}

/// Every mode the report runs: every mode without a parameter, and the
/// segment methods for `k` in `ks`.
#[must_use]
pub fn report_modes(ks: &[u8]) -> Vec<ShadingMode> {
    let mut m = ShadingMode::NAMED.to_vec();
    for &k in ks {
        m.push(ShadingMode::Quadric(SpanMethod::Segments { k }));
    }
    for &k in ks {
        m.push(ShadingMode::Quadric(SpanMethod::Bisection { k }));
    }
    m.extend(ADAPTIVE_DIAL.map(|b| ShadingMode::Adaptive {
        budget: Intensity::from_bits((b * 65536.0) as i32),
    }));
    m
}

/// The budgets of the report's speed-accuracy dial, LSB (`adaptive-B`;
/// plain `adaptive` is budget 1).
pub const ADAPTIVE_DIAL: [f64; 4] = [0.25, 0.5, 2.0, 4.0];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_report_name_parses_back() {
        for m in report_modes(&[0, 3, 12]) {
            assert_eq!(parse(&name(m)), Ok(m));
        }
        assert!(parse("segments-13").is_err());
        let err = parse("gooraud").unwrap_err();
        // The message lists every name, from the core's table.
        for m in ShadingMode::NAMED {
            assert!(err.contains(&name(m)), "{err}");
        }
    }
}
