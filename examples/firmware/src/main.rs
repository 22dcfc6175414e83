//! The test firmware: runs the compiled-in reference table through the
//! kernel (Section III filter, Sections IV and V tests, and the complete
//! force-closure test), checks every answer
//! and certificate, prints `N passed, M failed` and the measured worst-case
//! stack, and exits with the status (semihosting on Arm, the test device on
//! RISC-V `virt`).
#![no_std]
#![no_main]

use graspspan_firmware::check::{check_bad, check_case, Failure, StackUse};
use graspspan_firmware::platform::{self, BACKEND, TARGET};
use graspspan_firmware::println;
use graspspan_firmware::stack::PAINTED;
use graspspan_firmware::table::{BAD, CASES};

/// Failures printed in detail (the rest are only counted).
const SHOWN: u32 = 20;

#[cfg_attr(target_arch = "arm", cortex_m_rt::entry)]
#[cfg_attr(target_arch = "riscv32", riscv_rt::entry)]
fn main() -> ! {
    println!("graspspan firmware: {} ({})", TARGET, BACKEND);
    let mut stack = StackUse::default();
    let (mut passed, mut failed) = (0u32, 0u32);
    let mut record = |what: &str, line: usize, result: Result<(), Failure>| match result {
        Ok(()) => passed += 1,
        Err(f) => {
            if failed < SHOWN {
                println!("FAIL {} line {}: {:?}", what, line, f);
            }
            failed += 1;
        }
    };
    for case in CASES.iter() {
        record(
            "grasps.txt",
            usize::from(case.line),
            check_case(case, &mut stack),
        );
    }
    for (line, bad) in BAD.iter().enumerate() {
        record("bad.txt", line, check_bad(bad));
    }
    let over = |b: usize| {
        if b >= PAINTED {
            " (painted area exhausted)"
        } else {
            ""
        }
    };
    println!(
        "stack: filter {} bytes, filter_report {} bytes{}, force_closure {} bytes{}",
        stack.early_exit,
        stack.filter,
        over(stack.filter),
        stack.complete,
        over(stack.complete)
    );
    println!("{} reference grasps, {} bad grasps", CASES.len(), BAD.len());
    println!("{} passed, {} failed", passed, failed);
    platform::exit(failed == 0)
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    println!("PANIC: {}", info);
    platform::exit(false)
}
