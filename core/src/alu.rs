//! The arithmetic the span fillers are written in.
//!
//! Every span filler is generic over [`Alu`], so that the one implementation
//! of each formula runs both at full speed ([`Wrapping`], a zero-sized type
//! whose methods inline to single machine instructions) and instrumented
//! (`Counting`, feature `op-count`, for the operation tables of the
//! harness). The counts are therefore those of the code that runs, not
//! hand-typed numbers.
//!
//! All operations are on raw Q16.16 bits as `i32` and wrap: adds,
//! subtracts, left shifts and multiplies are exact modulo 2^32, so a result
//! whose true value fits is bit-exact (see [`crate::intensity`]).

/// Adds, subtracts, shifts and multiplies on raw `i32` bits.
pub trait Alu {
    /// `a + b`, wrapping.
    fn add(&mut self, a: i32, b: i32) -> i32;
    /// `a - b`, wrapping.
    fn sub(&mut self, a: i32, b: i32) -> i32;
    /// `a << k`, wrapping (multiplication by 2^k).
    fn shl(&mut self, a: i32, k: u32) -> i32;
    /// `a >> k`, arithmetic (floor division by 2^k).
    fn shr(&mut self, a: i32, k: u32) -> i32;
    /// `a * b`, wrapping.
    fn mul(&mut self, a: i32, b: i32) -> i32;
    /// `a >= b`; counted as one add (a subtract and a sign test).
    fn ge(&mut self, a: i32, b: i32) -> bool;
}

/// The real arithmetic: plain wrapping machine operations.
#[derive(Clone, Copy, Debug, Default)]
pub struct Wrapping;

impl Alu for Wrapping {
    #[inline(always)]
    fn add(&mut self, a: i32, b: i32) -> i32 {
        a.wrapping_add(b)
    }
    #[inline(always)]
    fn sub(&mut self, a: i32, b: i32) -> i32 {
        a.wrapping_sub(b)
    }
    #[inline(always)]
    fn shl(&mut self, a: i32, k: u32) -> i32 {
        a.wrapping_shl(k)
    }
    #[inline(always)]
    fn shr(&mut self, a: i32, k: u32) -> i32 {
        a >> k
    }
    #[inline(always)]
    fn mul(&mut self, a: i32, b: i32) -> i32 {
        a.wrapping_mul(b)
    }
    #[inline(always)]
    fn ge(&mut self, a: i32, b: i32) -> bool {
        a >= b
    }
}

/// Operation counts of one run of a span filler.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCounts {
    /// Multiplies.
    pub mul: u64,
    /// Adds, subtracts and compares.
    pub add: u64,
    /// Shift instructions (any distance is one instruction on a barrel
    /// shifter such as the Cortex-M's).
    pub shift: u64,
    /// Shift steps: a shift by k counts k (the paper's one-bit shift unit).
    pub shift_steps: u64,
}

impl OpCounts {
    /// The paper's cost model: multiply 8 cycles, add and one-bit shift 1.
    #[must_use]
    pub const fn paper_cycles(&self) -> u64 {
        8 * self.mul + self.add + self.shift_steps
    }
}

/// Arithmetic that computes like [`Wrapping`] and counts every operation.
#[cfg(feature = "op-count")]
#[derive(Clone, Copy, Debug, Default)]
pub struct Counting {
    /// What has been counted so far.
    pub counts: OpCounts,
}

#[cfg(feature = "op-count")]
impl Alu for Counting {
    fn add(&mut self, a: i32, b: i32) -> i32 {
        self.counts.add += 1;
        a.wrapping_add(b)
    }
    fn sub(&mut self, a: i32, b: i32) -> i32 {
        self.counts.add += 1;
        a.wrapping_sub(b)
    }
    fn shl(&mut self, a: i32, k: u32) -> i32 {
        self.counts.shift += 1;
        self.counts.shift_steps += u64::from(k);
        a.wrapping_shl(k)
    }
    fn shr(&mut self, a: i32, k: u32) -> i32 {
        self.counts.shift += 1;
        self.counts.shift_steps += u64::from(k);
        a >> k
    }
    fn mul(&mut self, a: i32, b: i32) -> i32 {
        self.counts.mul += 1;
        a.wrapping_mul(b)
    }
    fn ge(&mut self, a: i32, b: i32) -> bool {
        self.counts.add += 1;
        a >= b
    }
}
