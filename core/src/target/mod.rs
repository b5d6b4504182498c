//! Where pixels go: strips with a depth buffer, and the embedded-graphics
//! adapter.

#[cfg(feature = "embedded-graphics")]
pub mod dither;
#[cfg(feature = "embedded-graphics")]
pub mod embedded_graphics;
#[cfg(feature = "embedded-graphics")]
pub mod hash;
pub mod strip;
