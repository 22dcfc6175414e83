//! Size probe: all five tests with certificates (`graspspan::filter_report`).
#![no_std]
#![no_main]

graspspan_firmware::size_probe!(|g| graspspan::filter_report(&g));
