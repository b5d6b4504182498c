//! What differs between the boards' cores: the entry, the instruction
//! clock, the stack pointer, semihosting and the exit. The rest of the
//! firmware is the same code on every core.
//!
//! Each core's module gives:
//! - `hprintln!`, a line to the host over semihosting;
//! - `start_clock()` and `now()`, ticks of a counter that QEMU advances
//!   with every instruction under `-icount shift=0`;
//! - `spin(n)`, a loop of exactly `2 n` instructions, for calibration;
//! - `stack_pointer()` and `exit()`.
//!
//! The entry calls [`crate::firmware_main`].

#[cfg(target_arch = "arm")]
mod cortex_m;
#[cfg(target_arch = "arm")]
pub use self::cortex_m::*;

#[cfg(target_arch = "riscv32")]
mod riscv;
#[cfg(target_arch = "riscv32")]
pub use self::riscv::*;
