//! Size probe: the filter followed by the complete test (`graspspan::force_closure`), as a planner uses them.
#![no_std]
#![no_main]

graspspan_firmware::unlinkable_panic_handler!();

#[cfg_attr(target_arch = "arm", cortex_m_rt::entry)]
#[cfg_attr(target_arch = "riscv32", riscv_rt::entry)]
fn main() -> ! {
    loop {
        let g = graspspan_firmware::opaque_grasp();
        if graspspan::filter(&g) == Ok(true) {
            let _ = core::hint::black_box(graspspan::force_closure(&g));
        }
    }
}
