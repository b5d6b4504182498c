//! Integer arithmetic the per-frame path is written in: exact products of
//! 32-bit operands, 64-bit shifts, leading zeros, floor division, and
//! reciprocals without a divide.
//!
//! Every function here is exact or has a stated error, and gives the same
//! bits on every target: only integer operations, no target-specific
//! rounding. Where a core lacks the instruction (ARMv6-M: `muls` keeps the
//! low 32 bits, and there is no `clz`, no divide and no 64-bit shift), the
//! operation is built from 32-bit halves, a table or a few compares
//! instead of a library call; the result is the same integer.

mod clz;
mod floor_div;
mod product;
mod reciprocal;
mod scaled;
mod shift;
mod top;
#[cfg(test)]
pub(crate) mod xorshift;

pub use clz::{leading_zeros, leading_zeros_u64};
pub use floor_div::floor_div_rem;
pub use product::{cross, mul_32x16, mul_full, mul_full_u};
pub use reciprocal::{reciprocal, Reciprocal};
pub use scaled::Scaled;
pub use shift::{shl_u64, shr_i64, shr_u64};
pub use top::{top32, top32_u};
