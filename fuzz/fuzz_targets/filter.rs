//! `graspspan::filter` and `graspspan_filter` (C) on any 112 bytes: the
//! contract's error for bad input (same status from C) and an answer for
//! every valid one — finite positions whose differences overflow f32
//! included —, no panic, the same verdict from Rust, C and `filter_report`,
//! and a false verdict backed by a report certificate that passes the exact
//! check.
#![no_main]

use graspspan::capi::graspspan_filter;
use graspspan::{filter, filter_report};
use graspspan_fuzz::*;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some(g) = Reader::new(data).grasp() else {
        return;
    };
    let verdict = filter(&g);
    assert_contract("filter", &verdict, contacts_error(&g.contacts));

    let cg = c_grasp(&g);
    let mut passes = 7u8; // sentinel: a bool written by C must be 0 or 1
                          // SAFETY: valid pointers; the out-pointer is a byte the callee may
                          // overwrite with a bool.
    let status = unsafe { graspspan_filter(&cg, (&mut passes as *mut u8).cast()) };
    assert_eq!(code(status), status_for(verdict.map(|_| ())), "C status");
    match verdict {
        Ok(v) => assert_eq!(passes, v as u8, "C verdict"),
        Err(_) => assert_eq!(passes, 7, "C wrote its output on error"),
    }

    if let Ok(v) = verdict {
        let report = match filter_report(&g) {
            Ok(r) => r,
            Err(e) => panic!(
                "report refuses ({e:?}) what filter accepted: {:#x?}",
                grasp_bits(&g)
            ),
        };
        assert_eq!(report.passes(), v, "filter and filter_report disagree");
        if !v {
            let certified = report
                .forces
                .certificate()
                .is_some_and(|c| force_certificate_ok(&g.contacts, c))
                || report.torques.iter().zip(&g.contacts).any(|(t, k)| {
                    t.certificate()
                        .is_some_and(|c| torque_certificate_ok(&g.contacts, k.position, c))
                });
            assert!(
                certified,
                "rejection without a valid certificate: {:#x?}",
                grasp_bits(&g)
            );
        }
    }
});
