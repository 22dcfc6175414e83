//! `graspspan::forces_span` and `graspspan_forces_span` (C) on 0 to 5
//! contacts: counts outside 1..=4 refused, the contract's error for bad
//! contacts, the same answer from C, every rejection certified (exact
//! check) and accepted by `verify_force_certificate`.
#![no_main]

use graspspan::capi::graspspan_forces_span;
use graspspan::{forces_span, verify_force_certificate};
use graspspan_fuzz::*;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut r = Reader::new(data);
    let Some(head) = r.u8() else {
        return;
    };
    let count = usize::from(head % 6);
    let Some(contacts) = r.contacts(count) else {
        return;
    };
    let span = forces_span(&contacts);
    assert_contract("forces_span", &span, contacts_error(&contacts));

    let cc: Vec<_> = contacts.iter().map(c_contact).collect();
    let ptr = if count == 0 {
        std::ptr::null()
    } else {
        cc.as_ptr()
    };
    let mut out = 7u8;
    // SAFETY: `count` contacts (NULL only with count 0), one output byte.
    let status = unsafe { graspspan_forces_span(ptr, count, (&mut out as *mut u8).cast()) };
    assert_eq!(code(status), status_for(span.map(|_| ())), "C status");
    match span {
        Ok(s) => assert_eq!(out, s.spans() as u8, "C answer"),
        Err(_) => assert_eq!(out, 7, "C wrote its output on error"),
    }
    if let Ok(s) = span {
        if let Some(v) = s.certificate() {
            assert!(
                force_certificate_ok(&contacts, v),
                "certificate {:#x?} fails; contacts {contacts:?}",
                bits(v)
            );
            assert_eq!(verify_force_certificate(&contacts, v), Ok(true));
        }
    }
});
