//! `graspspan::filter_report` and `graspspan_filter_report` (C): the
//! contract's error for bad input, an answer for every valid one (finite
//! positions whose differences overflow f32 included), every one of the five rejections
//! certified (exact f64 check, 1e-5 slack), and the C report equal to the
//! Rust one bit for bit (zero certificate where a test spans).
#![no_main]

use graspspan::capi::{graspspan_filter_report, graspspan_report};
use graspspan::{filter_report, verify_force_certificate, verify_torque_certificate, Vec3};
use graspspan_fuzz::*;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some(g) = Reader::new(data).grasp() else {
        return;
    };
    let report = filter_report(&g);
    assert_contract("filter_report", &report, contacts_error(&g.contacts));

    let cg = c_grasp(&g);
    let sentinel = graspspan_report {
        passes: true,
        force_certificate: c_vec3(Vec3::new(9.0, 9.0, 9.0)),
        ..Default::default()
    };
    let mut out = sentinel;
    // SAFETY: valid pointers.
    let status = unsafe { graspspan_filter_report(&cg, &mut out) };
    assert_eq!(code(status), status_for(report.map(|_| ())), "C status");
    let Ok(r) = report else {
        assert_eq!(out, sentinel, "C wrote its output on error");
        return;
    };

    let zero = |c: Option<Vec3>| bits(c.unwrap_or(Vec3::ZERO));
    assert_eq!(out.forces_span, r.forces.spans());
    assert_eq!(out.passes, r.passes());
    assert_eq!(
        bits(rust_vec3(out.force_certificate)),
        zero(r.forces.certificate())
    );
    if let Some(v) = r.forces.certificate() {
        assert!(
            force_certificate_ok(&g.contacts, v),
            "force certificate {:#x?} fails; grasp {:#x?}",
            bits(v),
            grasp_bits(&g)
        );
        assert_eq!(verify_force_certificate(&g.contacts, v), Ok(true));
    }
    for k in 0..4 {
        let (t, o) = (r.torques[k], g.contacts[k].position);
        assert_eq!(out.torques_span[k], t.spans());
        assert_eq!(
            bits(rust_vec3(out.torque_certificates[k])),
            zero(t.certificate())
        );
        if let Some(v) = t.certificate() {
            assert!(
                torque_certificate_ok(&g.contacts, o, v),
                "torque {k} certificate {:#x?} fails; grasp {:#x?}",
                bits(v),
                grasp_bits(&g)
            );
            assert_eq!(verify_torque_certificate(&g.contacts, o, v), Ok(true));
        }
    }
});
