//! The tri reader takes any bytes: a file or a one-line error, never a
//! panic; what it accepts renders in every mode without a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use quadshade::mode::ShadingMode;
use quadshade::span::SpanMethod;
use quadshade_harness::{tri_render, trifile};

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    match trifile::parse(&text, "fuzz.tri") {
        Ok(file) => {
            for mode in [
                ShadingMode::Gouraud,
                ShadingMode::Phong,
                ShadingMode::ADAPTIVE,
                ShadingMode::Quadric(SpanMethod::ForwardDifference),
                ShadingMode::Quadric(SpanMethod::Wide),
            ] {
                let _ = tri_render::render(&file, mode, 16, 16);
            }
        }
        Err(e) => assert!(!e.to_string().contains('\n')),
    }
});
