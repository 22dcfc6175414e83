//! Size probe baseline: the runtime and an opaque grasp, no kernel call.
//! `size-*` images minus this one = what the kernel adds.
#![no_std]
#![no_main]

graspspan_firmware::unlinkable_panic_handler!();

#[cfg_attr(target_arch = "arm", cortex_m_rt::entry)]
#[cfg_attr(target_arch = "riscv32", riscv_rt::entry)]
fn main() -> ! {
    loop {
        core::hint::black_box(graspspan_firmware::opaque_grasp());
    }
}
