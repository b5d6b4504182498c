//! The OBJ reader takes any bytes: a mesh or a one-line error naming its
//! line, never a panic; a mesh it accepts has every index in range.
#![no_main]

use libfuzzer_sys::fuzz_target;
use quadshade_harness::obj;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    match obj::parse(&text, "fuzz.obj") {
        Ok(m) => {
            for &(p, n) in m.triangles.iter().flatten() {
                assert!(p < m.positions.len());
                assert!(n.is_none_or(|n| n < m.normals.len()));
            }
        }
        Err(e) => assert!(!e.to_string().contains('\n')),
    }
});
