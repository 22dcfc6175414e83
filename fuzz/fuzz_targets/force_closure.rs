//! `graspspan::force_closure` and `graspspan_force_closure` (C): the
//! contract's error for bad input, the same answer and certificate from C,
//! every "not force closure" certified (exact wrench check) and accepted by
//! `verify_wrench_certificate`; every "force closure" witnessed (exact
//! integer check of `graspspan_testkit::exact`) and accepted by
//! `verify_closure_witness` (and a mutation of it accepted only where the
//! exact check holds); the C verdict and witness equal to Rust's;
//! consistency with the filter (force closure ⇒ the filter passes; a
//! filter rejection ⇒ not force closure).
#![no_main]

use graspspan::capi::{graspspan_closure, graspspan_force_closure};
use graspspan::{filter, force_closure, verify_closure_witness, verify_wrench_certificate};
use graspspan_fuzz::*;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut r = Reader::new(data);
    let Some(g) = r.grasp() else {
        return;
    };
    let answer = force_closure(&g);
    // Finite inputs are answered, whatever their differences.
    assert_contract("force_closure", &answer, contacts_error(&g.contacts));

    let cg = c_grasp(&g);
    let sentinel = graspspan_closure {
        force_closure: true,
        certificate_force: c_vec3(graspspan::Vec3::new(9.0, 9.0, 9.0)),
        ..Default::default()
    };
    let mut out = sentinel;
    // SAFETY: valid pointers.
    let status = unsafe { graspspan_force_closure(&cg, &mut out) };
    assert_eq!(code(status), status_for(answer.map(|_| ())), "C status");
    let Ok(a) = answer else {
        assert_eq!(out, sentinel, "C wrote its output on error");
        return;
    };
    assert_eq!(out.force_closure, a.is_force_closure(), "C answer");
    assert_eq!(out.verdict, a.verdict() as u32, "C verdict");
    if let Some(w) = a.witness() {
        assert_eq!(out.witness_contacts, w.contacts.map(|i| i as u32));
        assert_eq!(
            out.witness_forces.map(|f| bits(rust_vec3(f))),
            w.forces.map(bits)
        );
        assert_eq!(out.witness_extra_count as usize, w.extras, "C extra count");
        assert_eq!(
            out.witness_extra_contacts,
            w.extra_contacts.map(|i| i as u32)
        );
        assert_eq!(
            out.witness_extra_forces.map(|f| bits(rust_vec3(f))),
            w.extra_forces.map(bits)
        );
        assert_eq!(
            out.witness_extra_weights.map(f32::to_bits),
            w.extra_weights.map(f32::to_bits)
        );
        assert!(
            graspspan_testkit::exact::witness_proves_closure(&g, &w),
            "witness {w:?} fails the exact check; grasp {:#x?}",
            grasp_bits(&g)
        );
        assert_eq!(verify_closure_witness(&g, &w), Ok(true), "library verifier");
        // A mutation the remaining bytes choose: the verifier may refuse
        // it, but accepts it only where the exact check does.
        if let (Some(pick), Some(v)) = (r.u8(), r.vec3()) {
            let mut m = w;
            let k = usize::from(pick >> 2) % 7;
            match pick % 4 {
                0 => m.forces[k] = v,
                1 => m.extra_forces[k % 5] = v,
                2 => m.extra_weights[k % 5] = v.x,
                _ => m.extras = k % 6,
            }
            if verify_closure_witness(&g, &m) == Ok(true) {
                assert!(
                    graspspan_testkit::exact::witness_proves_closure(&g, &m),
                    "mutated witness {m:?} accepted against the exact check; grasp {:#x?}",
                    grasp_bits(&g)
                );
            }
        }
    }
    if let Some(c) = a.certificate() {
        assert_eq!(bits(rust_vec3(out.certificate_force)), bits(c.force));
        assert_eq!(bits(rust_vec3(out.certificate_torque)), bits(c.torque));
        assert_eq!(bits(rust_vec3(out.certificate_origin)), bits(c.origin));
        assert!(
            wrench_certificate_ok(&g.contacts, c.origin, c.force, c.torque),
            "wrench certificate {c:?} fails; grasp {:#x?}",
            grasp_bits(&g)
        );
        assert_eq!(
            verify_wrench_certificate(&g, &c),
            Ok(true),
            "library verifier refuses: {:#x?}",
            grasp_bits(&g)
        );
    }
    if let Ok(passes) = filter(&g) {
        if a.is_force_closure() {
            assert!(
                passes,
                "force closure but the filter rejects: {:#x?}",
                grasp_bits(&g)
            );
        }
        if !passes {
            assert!(!a.is_force_closure(), "filter rejects but force closure");
        }
    }
});
