//! `graspspan::force_closure_gjk` and `graspspan_force_closure_gjk` (C):
//! facets outside 3..=64 refused (any u32), bad grasps refused, the same
//! answer from C, and soundness of the linearization: "force closure" from
//! the inscribed pyramids ⇒ the exact test does not reject.
#![no_main]

use graspspan::capi::{graspspan_closure, graspspan_force_closure_gjk};
use graspspan::{force_closure, force_closure_gjk, Error};
use graspspan_fuzz::*;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut r = Reader::new(data);
    let (Some(mode), Some(raw)) = (r.u8(), r.u32()) else {
        return;
    };
    let Some(g) = r.grasp() else {
        return;
    };
    // Even modes: a valid facet count; odd: the raw u32 (mostly invalid).
    let facets = if mode % 2 == 0 { 3 + raw % 62 } else { raw };
    let answer = force_closure_gjk(&g, facets);
    let facets_ok = (3..=64).contains(&facets);
    let grasp_error = contacts_error(&g.contacts);
    match (facets_ok, grasp_error) {
        (false, None) => assert_eq!(answer, Err(Error::InvalidFacets { facets })),
        // Both wrong: either error names a real problem.
        (false, Some(e)) => assert!(
            answer == Err(Error::InvalidFacets { facets }) || answer == Err(e),
            "{answer:?}"
        ),
        // Finite inputs are answered, whatever their differences.
        (true, e) => assert_contract("force_closure_gjk", &answer, e),
    }

    let cg = c_grasp(&g);
    let sentinel = graspspan_closure {
        force_closure: true,
        ..Default::default()
    };
    let mut out = sentinel;
    // SAFETY: valid pointers.
    let status = unsafe { graspspan_force_closure_gjk(&cg, facets, &mut out) };
    assert_eq!(code(status), status_for(answer.map(|_| ())), "C status");
    let Ok(a) = answer else {
        assert_eq!(out, sentinel, "C wrote its output on error");
        return;
    };
    assert_eq!(out.force_closure, a.is_force_closure(), "C answer");
    if a.is_force_closure() {
        let exact = match force_closure(&g) {
            Ok(e) => e,
            Err(e) => panic!("exact test refuses ({e:?}) what the baseline accepted"),
        };
        // The baseline's "yes" proves force closure: the exact test may
        // leave it undecided (numerical limits), and may reject only inside
        // the magnitude band of its contract, with a certificate that holds
        // the published slack (input
        // fuzz/regressions/force_closure_gjk/huge-friction-torque-band: mu
        // 1e30, a torque rejection about contact 0 against a 32-facet yes).
        let within_contract = exact
            .certificate()
            .is_none_or(|c| wrench_certificate_ok(&g.contacts, c.origin, c.force, c.torque));
        assert!(
            within_contract,
            "baseline ({facets} facets) says force closure, exact rejects with {:?}; grasp {:#x?}",
            exact.certificate(),
            grasp_bits(&g)
        );
    }
});
