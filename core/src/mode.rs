//! How triangles are shaded, and the one table of mode names that the
//! command line, the firmware, the benches and the tests share.
//!
//! | name            | mode                                         |
//! |-----------------|----------------------------------------------|
//! | `flat`          | [`ShadingMode::Flat`]                        |
//! | `gouraud`       | [`ShadingMode::Gouraud`]                     |
//! | `phong`         | [`ShadingMode::Phong`]                       |
//! | `adaptive`      | [`ShadingMode::ADAPTIVE`] (budget 1 LSB)     |
//! | `adaptive-B`    | [`ShadingMode::Adaptive`] with budget B LSB  |
//! | any span method | [`ShadingMode::Quadric`] ([`SpanMethod::parse`]) |

use crate::intensity::Intensity;
use crate::span::{SpanMethod, MAX_K};
use core::fmt;

/// A surface a triangle is drawn with: every mode but adaptive names one,
/// adaptive chooses one per triangle (or per piece of one).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Surface {
    /// One intensity per triangle, lit at the normalised mean normal.
    Flat,
    /// Vertex intensities interpolated linearly.
    Gouraud,
    /// Per-pixel normal interpolation, normalisation and lighting.
    Phong,
    /// The six-node quadric (2), filled by a span method.
    Quadric(SpanMethod),
}

/// How triangles are shaded.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ShadingMode {
    /// One intensity per triangle, lit at the normalised mean normal.
    Flat,
    /// Vertex intensities interpolated linearly.
    Gouraud,
    /// Per-pixel normal interpolation, normalisation and lighting.
    Phong,
    /// The six-node quadric, filled by a span method.
    Quadric(SpanMethod),
    /// Per triangle the cheapest of Gouraud, quadric (forward difference)
    /// and Phong that the estimate of [`crate::adaptive`] puts within
    /// `budget` of per-pixel Phong.
    Adaptive {
        /// The error budget, one output LSB by default.
        budget: Intensity,
    },
}

/// What decides the surface of each triangle of a mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SurfaceRule {
    /// Every triangle gets this surface.
    Fixed(Surface),
    /// Adaptive shading chooses per triangle within this budget.
    Adaptive {
        /// The error budget.
        budget: Intensity,
    },
}

/// A name that is no mode; its `Display` lists the names there are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnknownMode;

impl ShadingMode {
    /// The default adaptive budget: one output LSB.
    pub const ADAPTIVE_BUDGET: Intensity = Intensity::from_lsb(1);

    /// Adaptive shading with the default budget.
    pub const ADAPTIVE: ShadingMode = ShadingMode::Adaptive {
        budget: ShadingMode::ADAPTIVE_BUDGET,
    };

    /// Every mode without a parameter: the baselines, adaptive with its
    /// default budget, and every span method without a segment exponent.
    pub const NAMED: [ShadingMode; 4 + SpanMethod::FIXED.len()] = {
        let mut all = [ShadingMode::Flat; 4 + SpanMethod::FIXED.len()];
        all[1] = ShadingMode::Gouraud;
        all[2] = ShadingMode::Phong;
        all[3] = ShadingMode::ADAPTIVE;
        let mut k = 0;
        while k < SpanMethod::FIXED.len() {
            all[4 + k] = ShadingMode::Quadric(SpanMethod::FIXED[k]);
            k += 1;
        }
        all
    };

    /// What decides each triangle's surface.
    #[must_use]
    pub const fn rule(self) -> SurfaceRule {
        match self {
            ShadingMode::Flat => SurfaceRule::Fixed(Surface::Flat),
            ShadingMode::Gouraud => SurfaceRule::Fixed(Surface::Gouraud),
            ShadingMode::Phong => SurfaceRule::Fixed(Surface::Phong),
            ShadingMode::Quadric(m) => SurfaceRule::Fixed(Surface::Quadric(m)),
            ShadingMode::Adaptive { budget } => SurfaceRule::Adaptive { budget },
        }
    }

    /// Parses a name of the table in the module docs.
    ///
    /// # Errors
    /// [`UnknownMode`] for any other name, or a budget that is not a
    /// positive number of LSB.
    ///
    /// ```
    /// use quadshade::mode::ShadingMode;
    /// use quadshade::intensity::Intensity;
    /// use quadshade::span::SpanMethod;
    /// assert_eq!(ShadingMode::parse("gouraud"), Ok(ShadingMode::Gouraud));
    /// assert_eq!(ShadingMode::parse("segments-4"), Ok(ShadingMode::Quadric(SpanMethod::Segments { k: 4 })));
    /// let half = ShadingMode::Adaptive { budget: Intensity::from_bits(1 << 15) };
    /// assert_eq!(ShadingMode::parse("adaptive-0.5"), Ok(half));
    /// for mode in ShadingMode::NAMED.into_iter().chain([half]) {
    ///     assert_eq!(ShadingMode::parse(&mode.to_string()), Ok(mode));
    /// }
    /// assert!(ShadingMode::parse("gooraud").is_err());
    /// ```
    pub fn parse(name: &str) -> Result<ShadingMode, UnknownMode> {
        match name {
            "flat" => return Ok(ShadingMode::Flat),
            "gouraud" => return Ok(ShadingMode::Gouraud),
            "phong" => return Ok(ShadingMode::Phong),
            "adaptive" => return Ok(ShadingMode::ADAPTIVE),
            _ => {}
        }
        if let Some(budget) = name.strip_prefix("adaptive-") {
            let budget: fixed::types::I16F16 = budget.parse().map_err(|_| UnknownMode)?;
            return if budget > 0 {
                Ok(ShadingMode::Adaptive {
                    budget: Intensity(budget),
                })
            } else {
                Err(UnknownMode)
            };
        }
        SpanMethod::parse(name)
            .map(ShadingMode::Quadric)
            .ok_or(UnknownMode)
    }
}

impl fmt::Display for ShadingMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ShadingMode::Flat => f.write_str("flat"),
            ShadingMode::Gouraud => f.write_str("gouraud"),
            ShadingMode::Phong => f.write_str("phong"),
            ShadingMode::Quadric(m) => m.fmt(f),
            ShadingMode::Adaptive { budget } if *budget == ShadingMode::ADAPTIVE_BUDGET => {
                f.write_str("adaptive")
            }
            ShadingMode::Adaptive { budget } => write!(f, "adaptive-{}", budget.0),
        }
    }
}

impl fmt::Display for UnknownMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("known modes: ")?;
        for mode in ShadingMode::NAMED {
            write!(f, "{mode}, ")?;
        }
        write!(
            f,
            "adaptive-B (budget B LSB), segments-K, bisection-K (K in 0..={MAX_K})"
        )
    }
}

impl From<Surface> for ShadingMode {
    fn from(s: Surface) -> ShadingMode {
        match s {
            Surface::Flat => ShadingMode::Flat,
            Surface::Gouraud => ShadingMode::Gouraud,
            Surface::Phong => ShadingMode::Phong,
            Surface::Quadric(m) => ShadingMode::Quadric(m),
        }
    }
}
