//! Size probe: the early-exit filter (`graspspan::filter`, Section III).
#![no_std]
#![no_main]

graspspan_firmware::size_probe!(|g| graspspan::filter(&g));
