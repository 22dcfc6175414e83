//! Support code shared by the firmware binaries: console output and exit
//! status for each QEMU machine, the compiled-in reference table, an
//! independent f64 check of certificates, and stack painting.
//!
//! The kernel under test is `graspspan` (the paper's Section III filter with
//! the Section IV force and Section V torque tests). Ground truth is the
//! reference labels in `tests/data/labels.txt`, never the kernel itself.
#![no_std]

pub mod check;
pub mod oracle;
pub mod platform;
pub mod stack;
pub mod table;

/// Console writer: `write!(Console, ...)` goes to the host over semihosting
/// (Arm) or to the UART (RISC-V `virt`).
pub struct Console;

impl core::fmt::Write for Console {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        platform::write_str(s);
        Ok(())
    }
}

/// Prints to the [`Console`].
#[macro_export]
macro_rules! println {
    ($($arg:tt)*) => {{
        use core::fmt::Write as _;
        let _ = writeln!($crate::Console, $($arg)*);
    }};
}
