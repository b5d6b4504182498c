//! RV32I without a multiplier, on QEMU's `virt` machine: a start-up of
//! its own (stack, `.bss`, trap vector), `minstret` as the clock, and
//! RISC-V semihosting (the ARM calls behind an `ebreak` between two
//! marker instructions).

use core::fmt::{self, Write as _};
use core::sync::atomic::{AtomicUsize, Ordering};

core::arch::global_asm!(
    ".option arch, +zicsr",
    ".section .init, \"ax\"",
    ".global _start",
    "_start:",
    "    la sp, _stack_start",
    "    la t0, __sbss",
    "    la t1, __ebss",
    "1:  bgeu t0, t1, 2f",
    "    sw zero, 0(t0)",
    "    addi t0, t0, 4",
    "    j 1b",
    "2:  la t0, firmware_trap_entry",
    "    csrw mtvec, t0",
    "    call firmware_entry",
    "3:  j 3b",
    ".balign 4",
    "firmware_trap_entry:",
    "    call firmware_trap",
);

#[no_mangle]
extern "C" fn firmware_entry() -> ! {
    crate::firmware_main()
}

/// Any trap ends the run: nothing here enables an interrupt, so a trap
/// is a fault (an instruction the core lacks, a bad address).
#[no_mangle]
extern "C" fn firmware_trap() -> ! {
    let (cause, pc): (usize, usize);
    // SAFETY: reads of two machine CSRs.
    unsafe {
        core::arch::asm!(
            ".option arch, +zicsr",
            "csrr {0}, mcause",
            "csrr {1}, mepc",
            out(reg) cause,
            out(reg) pc,
            options(nomem, nostack)
        );
    }
    print_line(format_args!("trap mcause={cause:#x} mepc={pc:#x}"));
    stop(ADP_STOPPED_RUN_TIME_ERROR)
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    print_line(format_args!("{info}"));
    stop(ADP_STOPPED_RUN_TIME_ERROR)
}

/// Semihosting operation: open a file (`:tt`, the host's standard streams).
const SYS_OPEN: usize = 0x01;
/// `SYS_OPEN`'s mode "w": `:tt` opened so is the host's standard output.
const OPEN_W: usize = 4;
/// Semihosting operation: write to an open file.
const SYS_WRITE: usize = 0x05;
/// Semihosting operation: the application stops.
const SYS_EXIT: usize = 0x18;
/// `SYS_EXIT`'s reason for a normal end (QEMU exits with 0).
const ADP_STOPPED_APPLICATION_EXIT: usize = 0x20026;
/// `SYS_EXIT`'s reason for an error (QEMU exits with 1).
const ADP_STOPPED_RUN_TIME_ERROR: usize = 0x20023;

/// One semihosting call: `op` in `a0`, `arg` in `a1`, the result in
/// `a0`. The three instructions must be uncompressed and in one page.
fn semihost(op: usize, arg: usize) -> usize {
    let result;
    // SAFETY: QEMU handles the call; it reads only what `arg` points at.
    unsafe {
        core::arch::asm!(
            ".balign 16",
            ".option push",
            ".option norvc",
            "slli x0, x0, 0x1f",
            "ebreak",
            "srai x0, x0, 7",
            ".option pop",
            inout("a0") op => result,
            in("a1") arg,
            options(nostack)
        );
    }
    result
}

/// The host's standard output as a semihosting handle, plus one (0: not
/// open yet), as the ARM boards' `hprintln!` writes to it.
static STDOUT: AtomicUsize = AtomicUsize::new(0);

/// The handle of the host's standard output, opened at first use.
fn stdout() -> usize {
    match STDOUT.load(Ordering::Relaxed) {
        0 => {
            let name = b":tt\0";
            let args = [name.as_ptr() as usize, OPEN_W, name.len() - 1];
            let handle = semihost(SYS_OPEN, args.as_ptr() as usize);
            STDOUT.store(handle + 1, Ordering::Relaxed);
            handle
        }
        h => h - 1,
    }
}

/// A line's bytes, sent in pieces of at most 128.
struct Console {
    buf: [u8; 128],
    len: usize,
}

impl Console {
    fn flush(&mut self) {
        let args = [stdout(), self.buf.as_ptr() as usize, self.len];
        semihost(SYS_WRITE, args.as_ptr() as usize);
        self.len = 0;
    }
}

impl fmt::Write for Console {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for &b in s.as_bytes() {
            if self.len == self.buf.len() {
                self.flush();
            }
            self.buf[self.len] = b;
            self.len += 1;
        }
        Ok(())
    }
}

/// Writes `args` and a newline to the host's console.
pub fn print_line(args: fmt::Arguments) {
    let mut c = Console {
        buf: [0; 128],
        len: 0,
    };
    let _ = c.write_fmt(args);
    let _ = c.write_str("\n");
    c.flush();
}

/// A line to the host over semihosting, as `println!` formats it.
macro_rules! hprintln {
    ($($arg:tt)*) => {
        $crate::board::print_line(format_args!($($arg)*))
    };
}
pub(crate) use hprintln;

/// Nothing to start: `minstret` counts from reset.
pub fn start_clock() {}

/// Instructions retired since reset (`minstret`, 64 bit). Under QEMU's
/// `-icount` it is the instruction count, read exactly.
pub fn now() -> u64 {
    loop {
        let (hi, lo, hi2): (u32, u32, u32);
        // SAFETY: reads of the machine counter CSRs.
        unsafe {
            core::arch::asm!(
                ".option arch, +zicsr",
                "csrr {0}, minstreth",
                "csrr {1}, minstret",
                "csrr {2}, minstreth",
                out(reg) hi,
                out(reg) lo,
                out(reg) hi2,
                options(nomem, nostack)
            );
        }
        if hi == hi2 {
            return (u64::from(hi) << 32) | u64::from(lo);
        }
    }
}

/// A loop of exactly `2 n` instructions (`addi`, `bnez`), for calibration.
pub fn spin(n: u32) {
    // SAFETY: a register-only countdown loop; it touches no memory.
    unsafe {
        core::arch::asm!("2:", "addi {0}, {0}, -1", "bnez {0}, 2b", inout(reg) n => _, options(nomem, nostack));
    }
}

/// The stack pointer.
pub fn stack_pointer() -> usize {
    let sp: usize;
    // SAFETY: a register move.
    unsafe {
        core::arch::asm!("mv {0}, sp", out(reg) sp, options(nomem, nostack));
    }
    sp
}

/// Asks QEMU to stop with `reason`; waits for interrupts should it not.
fn stop(reason: usize) -> ! {
    semihost(SYS_EXIT, reason);
    loop {
        // SAFETY: waits for an interrupt; none is enabled.
        unsafe { core::arch::asm!("wfi", options(nomem, nostack)) };
    }
}

/// Ends the run: QEMU exits with success.
pub fn exit() -> ! {
    stop(ADP_STOPPED_APPLICATION_EXIT)
}
