//! Marsaglia's xorshift generators: the unit tests' deterministic inputs.

/// The next state of the 64-bit xorshift (13, 7, 17) from `seed`.
pub(crate) fn xorshift64(seed: &mut u64) -> u64 {
    *seed ^= *seed << 13;
    *seed ^= *seed >> 7;
    *seed ^= *seed << 17;
    *seed
}

/// The next state of the 32-bit xorshift (13, 17, 5) from `seed`.
pub(crate) fn xorshift32(seed: &mut u32) -> u32 {
    *seed ^= *seed << 13;
    *seed ^= *seed >> 17;
    *seed ^= *seed << 5;
    *seed
}
