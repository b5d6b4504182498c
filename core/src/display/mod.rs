//! Where strips go: the embedded-graphics adapter, the intensity-to-colour
//! palette, ordered dithering, and a hashing target for bit-exact checks.

#[cfg(feature = "embedded-graphics")]
pub mod dither;
#[cfg(feature = "embedded-graphics")]
pub mod embedded_graphics;
#[cfg(feature = "embedded-graphics")]
pub mod fine;
#[cfg(feature = "hash-target")]
pub mod hash;
#[cfg(feature = "embedded-graphics")]
pub mod highlight;
mod palette;

pub use palette::Palette;
#[cfg(feature = "embedded-graphics")]
pub use palette::{lit_palette, palette};
