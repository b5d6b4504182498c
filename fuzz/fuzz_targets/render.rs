//! The whole render path on arbitrary meshes (any f32, any index, any
//! size, any strip height and active list): no panic (every strip and
//! target write is bounds-checked), and no overdraw or gap from
//! subdivision: the triangle that owns each pixel is the same in every
//! mode and with any active list
//! ([`quadshade_harness::ownership::check`]).
#![no_main]

use libfuzzer_sys::fuzz_target;
use quadshade_harness::ownership;

fuzz_target!(|data: &[u8]| {
    if let Err(e) = ownership::check(data) {
        panic!("{e}");
    }
});
