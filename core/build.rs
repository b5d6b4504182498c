//! Tells the core whether its target has a 32 x 32 -> 64-bit multiply:
//! ARMv6-M and ARMv8-M Baseline (`muls` keeps the low half) build their
//! products from 16-bit halves instead (`num::mul_full`), with the same
//! result.

fn main() {
    println!("cargo:rustc-check-cfg=cfg(thumb_v6m)");
    println!("cargo:rerun-if-changed=build.rs");
    let target = std::env::var("TARGET").unwrap_or_default();
    if target.starts_with("thumbv6m") || target.starts_with("thumbv8m.base") {
        println!("cargo:rustc-cfg=thumb_v6m");
    }
}
