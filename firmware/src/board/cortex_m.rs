//! Cortex-M: cortex-m-rt's entry, SysTick as the clock (its wraps counted
//! by its exception), ARM semihosting.

use core::sync::atomic::{AtomicU32, Ordering};
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m::peripheral::SYST;
use cortex_m_rt::{entry, exception};
use cortex_m_semihosting::debug;
pub use cortex_m_semihosting::hprintln;
use panic_semihosting as _;

#[entry]
fn main() -> ! {
    crate::firmware_main()
}

const RELOAD: u32 = 0x00FF_FFFF;
static WRAPS: AtomicU32 = AtomicU32::new(0);

#[exception]
fn SysTick() {
    // Only this handler writes WRAPS: a load and a store are enough.
    WRAPS.store(WRAPS.load(Ordering::Relaxed) + 1, Ordering::Relaxed);
}

/// Starts SysTick on the core clock, counting down from [`RELOAD`].
pub fn start_clock() {
    let mut core = cortex_m::Peripherals::take().expect("first take");
    core.SYST.set_clock_source(SystClkSource::Core);
    core.SYST.set_reload(RELOAD);
    core.SYST.clear_current();
    core.SYST.enable_interrupt();
    core.SYST.enable_counter();
    // The counter starts at 0 and reloads on the first tick: wait for it.
    while SYST::get_current() == 0 {}
}

/// Ticks since SysTick started, 64 bit.
pub fn now() -> u64 {
    loop {
        let w1 = WRAPS.load(Ordering::Relaxed);
        let current = SYST::get_current();
        let w2 = WRAPS.load(Ordering::Relaxed);
        if w1 == w2 {
            return u64::from(w1) * u64::from(RELOAD + 1) + u64::from(RELOAD - current);
        }
    }
}

/// A loop of exactly `2 n` instructions (`subs`, `bne`), for calibration.
pub fn spin(n: u32) {
    #[allow(unsafe_code)]
    // SAFETY: a register-only countdown loop; it touches no memory.
    unsafe {
        core::arch::asm!("2:", "subs {0}, #1", "bne 2b", inout(reg) n => _, options(nomem, nostack));
    }
}

/// The stack pointer.
pub fn stack_pointer() -> usize {
    cortex_m::register::msp::read() as usize
}

/// Ends the run: QEMU exits with success.
pub fn exit() -> ! {
    debug::exit(debug::EXIT_SUCCESS);
    loop {
        cortex_m::asm::bkpt();
    }
}
