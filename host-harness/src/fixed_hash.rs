//! Hash maps that behave the same on every run: std's SipHash with its
//! fixed default keys instead of a random seed per process. The same
//! input then probes the same buckets, so a fuzzer sees the same coverage
//! from the same input (its runs repeat), and iterating a map gives the
//! same order every time.

use std::collections::hash_map::DefaultHasher;
use std::collections::HashMap;
use std::hash::BuildHasherDefault;

/// A [`HashMap`] with a fixed hasher.
pub type FixedHashMap<K, V> = HashMap<K, V, BuildHasherDefault<DefaultHasher>>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_maps_of_the_same_keys_iterate_alike() {
        let build = || {
            let mut m = FixedHashMap::default();
            for k in 0..1000u32 {
                m.insert(k.wrapping_mul(2_654_435_761), k);
            }
            m.into_iter().collect::<Vec<_>>()
        };
        assert_eq!(build(), build());
    }
}
