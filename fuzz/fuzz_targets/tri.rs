//! The tri reader takes any bytes: a result that holds what it claims, or
//! a one-line error, never a panic
//! ([`quadshade_harness::hostile_input::tri_bytes`]).
#![no_main]

use libfuzzer_sys::fuzz_target;
use quadshade_harness::hostile_input;

fuzz_target!(|data: &[u8]| {
    if let Err(e) = hostile_input::tri_bytes(data) {
        panic!("{e}");
    }
});
