//! The certificate verifiers (`verify_force_certificate`,
//! `verify_torque_certificate`, `verify_wrench_certificate`) on arbitrary
//! contacts and certificates, and the C strings (`graspspan_status_str` for
//! any u32, `graspspan_version`): no panic; bad contacts refused with the
//! contract's error, a non-finite torque origin with `NonFiniteOrigin`;
//! every other input answered; a zero or non-finite certificate (or
//! wrench origin) answered false; and on valid input the verdict the exact
//! f64 check demands wherever it is more than the verifiers' f32 rounding
//! bound (20 half-ulps of the check's scale, as in tests/verifiers.rs) from
//! the published slack. The C strings are never NULL, NUL-terminated and
//! printable.
#![no_main]

use std::ffi::CStr;

use graspspan::capi::{graspspan_status_str, graspspan_version};
use graspspan::{
    verify_force_certificate, verify_torque_certificate, verify_wrench_certificate, Error, Grasp,
    Vec3, WrenchCertificate,
};
use graspspan_fuzz::*;
use graspspan_testkit::check::{force_violation, torque_violation, wrench_violation, SLACK};
use graspspan_testkit::oracle::v64;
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
    let Some(contacts) = r.contacts(count) else {
        return;
    };
    let expected = contacts_error(&contacts);
    let force = verify_force_certificate(&contacts, v);
    assert_contract("verify_force_certificate", &force, expected);
    let torque = verify_torque_certificate(&contacts, o, v);
    let origin_finite = finite(o);
    let torque_expected = expected.or((!origin_finite).then_some(Error::NonFiniteOrigin));
    assert_contract("verify_torque_certificate", &torque, torque_expected);
    if expected.is_none() {
        let vf = v64(v);
        assert_exact(
            "force",
            force,
            finite(v).then(|| force_violation(&contacts, vf)).flatten(),
        );
        if origin_finite {
            let violation = finite(v)
                .then(|| torque_violation(&contacts, v64(o), vf))
                .flatten();
            assert_exact("torque", torque, violation);
        }
    }
    if count == 4 {
        let g = Grasp::new([contacts[0], contacts[1], contacts[2], contacts[3]]);
        let c = WrenchCertificate::new(v, w, o);
        let wrench = verify_wrench_certificate(&g, &c);
        assert_contract("verify_wrench_certificate", &wrench, expected);
        if expected.is_none() {
            let violation = (finite(v) && finite(w) && origin_finite)
                .then(|| wrench_violation(&g.contacts, v64(o), v64(v), v64(w)))
                .flatten();
            if parts_far_apart(v, w) {
                assert_eq!(wrench, Ok(false), "parts more than 2^100 apart are refused");
            } else if subnormal(v, w) {
                // A known limit (VERIFICATION.md): a certificate with only
                // subnormal components may be refused; refusing is safe.
                assert!(wrench.is_ok(), "{wrench:?}");
            } else {
                assert_exact("wrench", wrench, violation);
            }
        }
    }
});

/// The published limit of `verify_wrench_certificate`: a certificate whose
/// smaller non-zero part has its largest component more than 2^100 below
/// the larger part's (2^e <= larger < 2^(e+1), smaller < 2^(e-100)) is
/// refused, since f32 cannot hold both parts on one scale.
fn parts_far_apart(v: Vec3, w: Vec3) -> bool {
    let (a, b) = (f64::from(v.max_abs()), f64::from(w.max_abs()));
    let (large, small) = (a.max(b), a.min(b));
    if !(large > 0.0 && large.is_finite()) || small == 0.0 {
        return false;
    }
    let e = large.log2().floor() as i32;
    small < 2f64.powi(e - 100)
}

/// Every component of both parts below the smallest normal f32.
fn subnormal(v: Vec3, w: Vec3) -> bool {
    v.max_abs().max(w.max_abs()) < f32::MIN_POSITIVE
}

fn finite(v: Vec3) -> bool {
    v.x.is_finite() && v.y.is_finite() && v.z.is_finite()
}

/// Bound on the verifiers' f32 rounding relative to the check's scale.
const ROUNDING: f64 = 20.0 / (1u64 << 24) as f64;

/// The verdict of a verifier on valid contacts against the exact relative
/// violation (`None`: a zero or non-finite certificate, refused).
fn assert_exact(what: &str, verdict: Result<bool, Error>, violation: Option<f64>) {
    match violation {
        None => assert_eq!(verdict, Ok(false), "{what}: zero or non-finite certificate"),
        Some(x) if x > SLACK + ROUNDING => {
            assert_eq!(verdict, Ok(false), "{what}: exact violation {x:e} accepted")
        }
        Some(x) if x < SLACK - ROUNDING => {
            assert_eq!(verdict, Ok(true), "{what}: exact violation {x:e} refused")
        }
        Some(_) => assert!(verdict.is_ok(), "{what}: {verdict:?}"),
    }
}
