//! Scene files: any bytes, the first two a target size and the rest JSON,
//! parsed, checked and rendered small in three modes; a picture of the
//! size asked for or a one-line error naming the field, never a panic
//! ([`quadshade_harness::hostile_input::scene_bytes`]).
#![no_main]

use libfuzzer_sys::fuzz_target;
use quadshade_harness::hostile_input;

fuzz_target!(|data: &[u8]| {
    if let Err(e) = hostile_input::scene_bytes(data) {
        panic!("{e}");
    }
});
