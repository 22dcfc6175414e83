//! The complete test on random grasps: agreement with the f64 LP oracle
//! (bracketing pyramids, `graspspan_testkit::Oracle`) outside the 1e-3 rad band, every
//! "no" certificate checked exactly, and the consistency chain
//! exact yes ⇒ filter passes, baseline yes ⇒ exact yes, filter rejects ⇒
//! baseline no. Counts: `GRASPSPAN_CLOSURE_ORACLE` (default 10^4) and
//! `GRASPSPAN_CLOSURE_CONSISTENCY` (default 10^5).

use graspspan::{filter, force_closure, force_closure_gjk, Closure, Grasp};
use graspspan_testkit as kit;
use rand::Rng;

fn count(var: &str, default: usize) -> usize {
    std::env::var(var)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// A mix of the generators: spheres, boxes, mixed friction, wild.
fn random_grasp<R: Rng>(rng: &mut R) -> Grasp {
    match rng.gen_range(0..4) {
        0 => kit::gen::sphere_grasp(rng),
        1 => kit::gen::box_grasp(rng),
        2 => kit::gen::mixed_mu_grasp(rng),
        _ => kit::gen::wild_grasp(rng),
    }
}

/// Every answer but "undecided" carries a proof that passes its
/// independent exact check.
fn certified(g: &Grasp, answer: &Closure) -> bool {
    match answer {
        Closure::ForceClosure { witness } => kit::exact::witness_proves_closure(g, witness),
        Closure::NotForceClosure { certificate: c } => {
            kit::wrench_certificate_ok(&g.contacts, c.origin, c.force, c.torque)
        }
        Closure::Undecided => true,
    }
}

#[test]
fn exact_test_agrees_with_the_lp_oracle_outside_the_band() {
    let n = count("GRASPSPAN_CLOSURE_ORACLE", 10_000);
    let oracle = kit::Oracle::default();
    let mut rng = kit::rng(0x3c105e);
    let (mut yes, mut no, mut band, mut checked_after_filter) = (0, 0, 0, 0);
    let mut wrong = Vec::new();
    let mut drawn = 0;
    while yes + no + band < n {
        drawn += 1;
        let g = random_grasp(&mut rng);
        let answer = force_closure(&g).unwrap();
        assert!(
            certified(&g, &answer),
            "uncertified no: {}",
            kit::describe(&g)
        );
        // The oracle's LP in R^6 is the slow part: ask it for every grasp
        // the filter passes, and for a sample of the rejected ones (which
        // the kernel's own tests already cover).
        let passes = filter(&g).unwrap();
        if !passes && drawn % 8 != 0 {
            continue;
        }
        if passes {
            checked_after_filter += 1;
        }
        let truth = oracle.closure_truth(&g);
        match truth {
            kit::Truth::Yes => yes += 1,
            kit::Truth::No => no += 1,
            kit::Truth::Band => band += 1,
        }
        // Outside the band the answer is the truth, proven: never undecided.
        let decided_wrongly = !truth.accepts(answer.is_force_closure());
        if decided_wrongly || (truth != kit::Truth::Band && answer.is_undecided()) {
            wrong.push(kit::describe(&g));
        }
    }
    println!(
        "oracle: {} grasps ({yes} yes, {no} no, {band} band; {checked_after_filter} passed the filter), {} disagreements",
        yes + no + band,
        wrong.len()
    );
    assert!(
        wrong.is_empty(),
        "{} disagreements, e.g. {:?}",
        wrong.len(),
        &wrong[..wrong.len().min(5)]
    );
    assert!(yes > 0 && no > 0);
}

#[test]
fn consistency_of_filter_exact_test_and_baseline() {
    let n = count("GRASPSPAN_CLOSURE_CONSISTENCY", 100_000);
    let mut rng = kit::rng(0xc0de);
    let (mut exact_yes, mut baseline_yes, mut rejected) = (0, 0, 0);
    for _ in 0..n {
        let g = random_grasp(&mut rng);
        let passes = filter(&g).unwrap();
        let exact = force_closure(&g).unwrap();
        let baseline = force_closure_gjk(&g, 32).unwrap();
        let d = || kit::describe(&g);
        if exact.is_force_closure() {
            exact_yes += 1;
            assert!(passes, "exact yes but filter rejects: {}", d());
        }
        if baseline.is_force_closure() {
            baseline_yes += 1;
            assert!(
                exact.is_force_closure(),
                "baseline yes but exact no: {}",
                d()
            );
        }
        if !passes {
            rejected += 1;
            assert!(
                !baseline.is_force_closure(),
                "filter rejects but baseline yes: {}",
                d()
            );
        }
        assert!(certified(&g, &exact), "uncertified exact no: {}", d());
    }
    println!("consistency: {n} grasps, exact yes {exact_yes}, baseline yes {baseline_yes}, filter rejects {rejected}");
    assert!(exact_yes > 0 && rejected > 0 && baseline_yes > 0);
}
