//! Method names on the command line: `flat`, `gouraud`, `phong`, and the
//! span methods of the core (`direct`, ..., `segments-K`, `bisection-K`).

use quadshade::shade::ShadingMode;
use quadshade::span::SpanMethod;

/// The name of a mode.
#[must_use]
pub fn name(mode: ShadingMode) -> String {
    match mode {
        ShadingMode::Flat => "flat".into(),
        ShadingMode::Gouraud => "gouraud".into(),
        ShadingMode::Phong => "phong".into(),
        ShadingMode::Quadric(m) => m.to_string(),
        ShadingMode::Adaptive { budget } if budget == ShadingMode::ADAPTIVE_BUDGET => {
            "adaptive".into()
        }
        ShadingMode::Adaptive { budget } => {
            format!("adaptive-{}", f64::from(budget.to_bits()) / 65536.0)
        }
    }
}

/// Parses a method name.
///
/// # Errors
/// An unknown name, with the list of known ones.
pub fn parse(s: &str) -> Result<ShadingMode, String> {
    match s {
        "flat" => Ok(ShadingMode::Flat),
        "gouraud" => Ok(ShadingMode::Gouraud),
        "phong" => Ok(ShadingMode::Phong),
        "adaptive" => Ok(ShadingMode::ADAPTIVE),
        _ => SpanMethod::parse(s).map(ShadingMode::Quadric).ok_or_else(|| {
            format!(
                "unknown method '{s}' (flat, gouraud, phong, adaptive, direct, horner, first-diff, second-diff, \
                 third-diff, cubic, cubic-shift, forward-diff, segments-K, bisection-K with K in 0..=12)"
            )
        }),
    }
}

/// Every mode the report runs: the baselines, every fixed span method, and
/// the segment methods for `k` in `ks`.
#[must_use]
pub fn report_modes(ks: &[u8]) -> Vec<ShadingMode> {
    let mut m = vec![
        ShadingMode::Flat,
        ShadingMode::Gouraud,
        ShadingMode::Phong,
        ShadingMode::ADAPTIVE,
    ];
    m.extend(SpanMethod::FIXED.iter().map(|&s| ShadingMode::Quadric(s)));
    for &k in ks {
        m.push(ShadingMode::Quadric(SpanMethod::Segments { k }));
    }
    for &k in ks {
        m.push(ShadingMode::Quadric(SpanMethod::Bisection { k }));
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_report_name_parses_back() {
        for m in report_modes(&[0, 3, 12]) {
            assert_eq!(parse(&name(m)), Ok(m));
        }
        assert!(parse("segments-13").is_err());
        assert!(parse("gooraud").is_err());
    }
}
