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

/// The no-panic proof's panic handler: it calls a function that exists
/// nowhere, so an image in which any panic is reachable fails to link
/// (`undefined symbol: graspspan_reachable_panic`). Only images that never
/// run use it (the no-panic proof and the size probes).
#[macro_export]
macro_rules! unlinkable_panic_handler {
    () => {
        #[panic_handler]
        fn panic(_: &core::panic::PanicInfo) -> ! {
            extern "C" {
                fn graspspan_reachable_panic() -> !;
            }
            // SAFETY: never runs: the symbol does not exist, so this only
            // links when the optimizer proved no panic reachable.
            unsafe { graspspan_reachable_panic() }
        }
    };
}

/// A size probe's whole image: [`unlinkable_panic_handler!`] and an entry
/// that forever reads the opaque grasp into `g` and keeps the value of the
/// expression `$probe` opaque, so the image holds the runtime and what
/// `$probe` calls.
#[macro_export]
macro_rules! size_probe {
    (|$g:ident| $probe:expr) => {
        $crate::unlinkable_panic_handler!();

        #[cfg_attr(target_arch = "arm", cortex_m_rt::entry)]
        #[cfg_attr(target_arch = "riscv32", riscv_rt::entry)]
        fn main() -> ! {
            loop {
                let $g = $crate::opaque_grasp();
                let _ = core::hint::black_box($probe);
            }
        }
    };
}

/// A grasp the optimizer cannot see through: images that only link (the
/// no-panic proof, the size probes) read their input from here with a
/// volatile load.
pub static OPAQUE_GRASP: graspspan::Grasp = graspspan::Grasp::new(
    [graspspan::Contact::new(
        graspspan::Vec3::new(1.0, 0.0, 0.0),
        graspspan::Vec3::new(-1.0, 0.0, 0.0),
        0.5,
    ); 4],
);

/// Reads [`OPAQUE_GRASP`] so that nothing about it is known at compile time.
#[inline(always)]
pub fn opaque_grasp() -> graspspan::Grasp {
    // SAFETY: a valid, aligned static.
    unsafe { core::ptr::read_volatile(&OPAQUE_GRASP) }
}

/// An f32 the optimizer cannot see through.
#[inline(always)]
pub fn opaque<T: Copy>(x: &T) -> T {
    // SAFETY: a valid, aligned reference.
    unsafe { core::ptr::read_volatile(x) }
}
