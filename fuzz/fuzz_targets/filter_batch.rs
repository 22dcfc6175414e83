//! `graspspan::filter_batch` and `graspspan_filter_batch` (C): 0 to 4
//! grasps (count 0 with NULL arrays in C), every grasp processed, invalid
//! ones answered false, the first error returned (the contract's error of
//! the first invalid grasp: every valid grasp is answered, finite positions
//! whose differences overflow f32 included), each answer equal to `filter`;
//! Rust slices of different lengths refused.
#![no_main]

use graspspan::capi::graspspan_filter_batch;
use graspspan::{filter, filter_batch, Error};
use graspspan_fuzz::*;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut r = Reader::new(data);
    let Some(head) = r.u8() else {
        return;
    };
    let count = usize::from(head % 5);
    let Some(grasps) = r.grasps(count) else {
        return;
    };
    let singles: Vec<Result<bool, Error>> = grasps.iter().map(filter).collect();
    for (g, s) in grasps.iter().zip(&singles) {
        assert_contract("filter", s, contacts_error(&g.contacts));
    }
    let first_error = grasps.iter().find_map(|g| contacts_error(&g.contacts));
    assert_eq!(singles.iter().find_map(|s| s.err()), first_error);

    let mut passes = vec![true; count];
    let batch = filter_batch(&grasps, &mut passes);
    assert_eq!(batch.err(), first_error, "batch error");
    for (p, s) in passes.iter().zip(&singles) {
        assert_eq!(*p, s.unwrap_or(false), "batch answer differs from filter");
    }
    // Mismatched lengths are refused before anything is written.
    let mut longer = vec![true; count + 1];
    assert_eq!(
        filter_batch(&grasps, &mut longer),
        Err(Error::LengthMismatch {
            inputs: count,
            outputs: count + 1
        })
    );
    assert!(longer.iter().all(|&p| p));

    let cg: Vec<_> = grasps.iter().map(c_grasp).collect();
    let mut out = vec![7u8; count];
    let (gp, pp) = if count == 0 && head & 0x80 != 0 {
        (std::ptr::null(), std::ptr::null_mut())
    } else {
        (cg.as_ptr(), out.as_mut_ptr().cast::<bool>())
    };
    // SAFETY: `count` grasps and `count` bytes (NULL only with count 0).
    let status = unsafe { graspspan_filter_batch(gp, count, pp) };
    assert_eq!(
        code(status),
        status_for(first_error.map_or(Ok(()), Err)),
        "C status"
    );
    for (o, p) in out.iter().zip(&passes) {
        assert_eq!(*o, *p as u8, "C batch answer");
    }
});
