//! Size probe: the filter followed by the complete test (`graspspan::force_closure`), as a planner uses them.
#![no_std]
#![no_main]

graspspan_firmware::size_probe!(|g| if graspspan::filter(&g) == Ok(true) {
    let _ = core::hint::black_box(graspspan::force_closure(&g));
});
