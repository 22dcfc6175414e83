//! The certificate verifiers (`verify_force_certificate`,
//! `verify_torque_certificate`, `verify_wrench_certificate`) on arbitrary
//! contacts and certificates, and the C strings (`graspspan_status_str` for
//! any u32, `graspspan_version`): no panic, bad input refused with the
//! contract's error, never NULL, NUL-terminated, printable.
#![no_main]

use std::ffi::CStr;

use graspspan::capi::{graspspan_status_str, graspspan_version};
use graspspan::{
    verify_force_certificate, verify_torque_certificate, verify_wrench_certificate, Contact, Error,
    Grasp, WrenchCertificate,
};
use graspspan_fuzz::*;
use libfuzzer_sys::fuzz_target;

fn assert_c_string(p: *const std::ffi::c_char) {
    assert!(!p.is_null());
    // SAFETY: the contract promises a static NUL-terminated string.
    let s = unsafe { CStr::from_ptr(p) };
    let s = s.to_str().expect("not UTF-8");
    assert!(!s.is_empty() && s.len() < 200 && s.chars().all(|c| c.is_ascii_graphic() || c == ' '));
}

fuzz_target!(|data: &[u8]| {
    let mut r = Reader::new(data);
    let (Some(code), Some(head), Some(v), Some(w), Some(o)) =
        (r.u32(), r.u8(), r.vec3(), r.vec3(), r.vec3())
    else {
        return;
    };
    assert_c_string(graspspan_status_str(code));
    assert_c_string(graspspan_version());

    let count = usize::from(head % 6);
    let mut contacts: Vec<Contact> = Vec::new();
    for _ in 0..count {
        let Some(c) = r.contact() else {
            return;
        };
        contacts.push(c);
    }
    let expected = contacts_error(&contacts);
    let force = verify_force_certificate(&contacts, v);
    assert_contract("verify_force_certificate", &force, expected, false);
    let torque = verify_torque_certificate(&contacts, o, v);
    let origin_finite = o.x.is_finite() && o.y.is_finite() && o.z.is_finite();
    // A non-finite origin may be refused, or answered false (no certificate
    // about it can be checked); a true answer would be wrong.
    if expected.is_some() {
        assert_contract("verify_torque_certificate", &torque, expected, false);
    } else if !origin_finite {
        assert!(
            matches!(torque, Ok(false) | Err(Error::NonFiniteOrigin)),
            "{torque:?}"
        );
    }
    if count == 4 {
        let g = Grasp::new([contacts[0], contacts[1], contacts[2], contacts[3]]);
        let c = WrenchCertificate::new(v, w, o);
        let wrench = verify_wrench_certificate(&g, &c);
        assert_contract("verify_wrench_certificate", &wrench, expected, false);
        if !(origin_finite && v.x.is_finite() && v.y.is_finite() && v.z.is_finite()) {
            assert_ne!(wrench, Ok(true), "non-finite certificate accepted");
        }
    }
});
