//! The complete force-closure test against the reference set (`tests/data`,
//! labelled independently by LP on bracketing pyramids): every `closure`
//! label 0/1 matched by `force_closure` (never "undecided" outside the
//! band), every "no" certified (checked in f64 by
//! `graspspan_testkit::wrench_certificate_ok`), every "yes" witnessed (checked in
//! exact integer arithmetic by `graspspan_testkit::exact`), every bad grasp
//! refused; the linearized baseline never contradicts a label in the
//! direction it promises ("yes" implies force closure).

use graspspan::{
    force_closure, force_closure_gjk, verify_closure_witness, verify_wrench_certificate, Closure,
};
use graspspan_testkit as kit;

#[test]
fn exact_test_matches_every_closure_label_and_certifies_every_no() {
    let reference = kit::load_reference();
    assert_eq!(reference.len(), 2800);
    let mut wrong = Vec::new();
    let (mut yes, mut no, mut band, mut band_undecided) = (0, 0, 0, 0);
    for r in &reference {
        let answer = force_closure(&r.grasp).unwrap();
        if r.closure == 2 && answer.is_undecided() {
            band_undecided += 1;
        }
        match r.closure {
            1 => yes += 1,
            0 => no += 1,
            _ => band += 1,
        }
        let agrees = match r.closure {
            1 => answer.is_force_closure(),
            0 => answer.certificate().is_some(),
            _ => true,
        };
        if !agrees {
            wrong.push((r.line, r.family.clone(), r.closure));
        }
        if let Closure::NotForceClosure { certificate: c } = answer {
            assert!(
                kit::wrench_certificate_ok(&r.grasp.contacts, c.origin, c.force, c.torque),
                "line {}: certificate fails the exact check: {c:?}",
                r.line
            );
            assert_eq!(verify_wrench_certificate(&r.grasp, &c), Ok(true));
        }
        if let Closure::ForceClosure { witness } = answer {
            assert!(
                kit::exact::witness_proves_closure(&r.grasp, &witness),
                "line {}: witness fails the exact check: {witness:?}",
                r.line
            );
            assert_eq!(verify_closure_witness(&r.grasp, &witness), Ok(true));
        }
    }
    println!(
        "reference: {yes} yes, {no} no, {band} band labels ({band_undecided} of them undecided); {} disagreements",
        wrong.len()
    );
    assert!(
        wrong.is_empty(),
        "disagreements (line, family, label): {wrong:?}"
    );
}

#[test]
fn baseline_yes_is_never_a_no_label() {
    let reference = kit::load_reference();
    let mut baseline_yes = 0;
    for r in &reference {
        let answer = force_closure_gjk(&r.grasp, 32).unwrap();
        if answer.is_force_closure() {
            baseline_yes += 1;
            assert_ne!(
                r.closure, 0,
                "line {}: baseline says yes on a 'no' label",
                r.line
            );
        }
    }
    println!("baseline (32 facets) says yes on {baseline_yes} reference grasps");
    assert!(baseline_yes > 0);
}

#[test]
fn every_bad_grasp_is_refused() {
    let bad = kit::load_bad();
    assert_eq!(bad.len(), 92);
    for g in &bad {
        assert!(force_closure(g).is_err(), "{g:?}");
        assert!(force_closure_gjk(g, 32).is_err(), "{g:?}");
        let c = graspspan::WrenchCertificate::new(
            graspspan::Vec3::new(1.0, 0.0, 0.0),
            graspspan::Vec3::ZERO,
            graspspan::Vec3::ZERO,
        );
        assert!(verify_wrench_certificate(g, &c).is_err(), "{g:?}");
    }
}
