//! Size probe baseline: the runtime and an opaque grasp, no kernel call.
//! `size-*` images minus this one = what the kernel adds.
#![no_std]
#![no_main]

graspspan_firmware::size_probe!(|g| g);
