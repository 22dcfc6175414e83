//! Size probe: all five tests with certificates (`graspspan::filter_report`).
#![no_std]
#![no_main]

graspspan_firmware::unlinkable_panic_handler!();

#[cfg_attr(target_arch = "arm", cortex_m_rt::entry)]
#[cfg_attr(target_arch = "riscv32", riscv_rt::entry)]
fn main() -> ! {
    loop {
        let g = graspspan_firmware::opaque_grasp();
        let _ = core::hint::black_box(graspspan::filter_report(&g));
    }
}
