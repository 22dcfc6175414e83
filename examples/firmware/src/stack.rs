//! Stack painting: fill the free stack below the current stack pointer with a
//! pattern, run a call, and find the deepest word it overwrote. The result
//! is the call's stack use including its call overhead (return address,
//! saved registers), which is the number that matters for a control loop.
//!
//! No interrupts are enabled in these images, so nothing else writes below
//! the stack pointer while a measurement runs.

/// Bytes painted below the stack pointer (within every machine's RAM; a
/// measurement that reaches it reports `PAINTED`, i.e. "at least this much").
pub const PAINTED: usize = 12 * 1024;

const PATTERN: u32 = 0xC0DE_57AC;

/// Stack bytes used by `f`, measured by painting.
#[inline(never)]
pub fn stack_used(f: &mut dyn FnMut()) -> usize {
    let top = crate::platform::stack_pointer() & !3;
    let bottom = top - PAINTED;
    let mut a = bottom;
    while a < top {
        // SAFETY: free stack below our own frame, word aligned, in RAM.
        unsafe { core::ptr::write_volatile(a as *mut u32, PATTERN) };
        a += 4;
    }
    f();
    let mut a = bottom;
    // SAFETY: as above.
    while a < top && unsafe { core::ptr::read_volatile(a as *const u32) } == PATTERN {
        a += 4;
    }
    top - a
}
