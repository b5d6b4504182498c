//! The owned-storage API on any bytes: any positions, normals and indices
//! into `Object::new`, any material, lights, camera and placement, drawn
//! by a `Renderer`; a one-line refusal, or a frame that writes every
//! pixel of the target once ([`quadshade_harness::hostile_input::object_bytes`]).
#![no_main]

use libfuzzer_sys::fuzz_target;
use quadshade_harness::hostile_input;

fuzz_target!(|data: &[u8]| {
    if let Err(e) = hostile_input::object_bytes(data) {
        panic!("{e}");
    }
});
