//! `graspspan::torques_span` and `graspspan_torques_span` (C) on 0 to 5
//! contacts about any origin: counts outside 1..=4 refused, contact errors
//! before origin errors, a non-finite origin refused, an answer for every
//! valid input (finite positions and origin whose differences overflow f32
//! included), the same answer from C, every rejection certified (exact
//! check) and accepted by `verify_torque_certificate`.
#![no_main]

use graspspan::capi::graspspan_torques_span;
use graspspan::{torques_span, verify_torque_certificate, Error};
use graspspan_fuzz::*;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut r = Reader::new(data);
    let (Some(head), Some(origin)) = (r.u8(), r.vec3()) else {
        return;
    };
    let count = usize::from(head % 6);
    let Some(contacts) = r.contacts(count) else {
        return;
    };
    let span = torques_span(&contacts, origin);
    let origin_finite = origin.x.is_finite() && origin.y.is_finite() && origin.z.is_finite();
    let expected = contacts_error(&contacts).or((!origin_finite).then_some(Error::NonFiniteOrigin));
    assert_contract("torques_span", &span, expected);

    let cc: Vec<_> = contacts.iter().map(c_contact).collect();
    let ptr = if count == 0 {
        std::ptr::null()
    } else {
        cc.as_ptr()
    };
    let mut out = 7u8;
    // SAFETY: `count` contacts (NULL only with count 0), one output byte.
    let status =
        unsafe { graspspan_torques_span(ptr, count, c_vec3(origin), (&mut out as *mut u8).cast()) };
    assert_eq!(code(status), status_for(span.map(|_| ())), "C status");
    match span {
        Ok(s) => assert_eq!(out, s.spans() as u8, "C answer"),
        Err(_) => assert_eq!(out, 7, "C wrote its output on error"),
    }
    if let Ok(s) = span {
        if let Some(v) = s.certificate() {
            assert!(
                torque_certificate_ok(&contacts, origin, v),
                "certificate {:#x?} fails; origin {:#x?}; contacts {contacts:?}",
                bits(v),
                bits(origin)
            );
            assert_eq!(verify_torque_certificate(&contacts, origin, v), Ok(true));
        }
    }
});
