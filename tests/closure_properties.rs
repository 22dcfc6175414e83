//! The complete test's properties: every GJK exit reached (and each landing
//! on its documented answer), invariance under rotation, translation,
//! scaling and permutation of contacts (checked against the reference
//! labels, which are robust to the f32 rounding of a transform), and
//! errors for bad input.

use graspspan::closure::{baseline_gjk, exact_gjk, GjkConfig, GjkExit};
use graspspan::{
    force_closure, force_closure_gjk, verify_wrench_certificate, Closure, Contact, Error, Grasp,
    LinearizedClosure, Vec3, WrenchCertificate,
};
use graspspan_testkit as kit;
use rand::Rng;

use graspspan_testkit::shapes::tetrahedron;

fn parse(line: &str) -> Grasp {
    kit::parse_grasp(line)
}

fn exactly_certified(g: &Grasp, answer: &Closure) -> bool {
    answer
        .certificate()
        .is_some_and(|c| kit::wrench_certificate_ok(&g.contacts, c.origin, c.force, c.torque))
}

/// A "force closure" answer whose witness passes the independent exact
/// check of `graspspan_testkit::exact`.
fn exactly_witnessed(g: &Grasp, answer: &Closure) -> bool {
    answer
        .witness()
        .is_some_and(|w| kit::exact::witness_proves_closure(g, &w))
}

#[test]
fn inside_exit_answers_force_closure() {
    let g = tetrahedron(0.5);
    let run = exact_gjk(&g, &GjkConfig::DEFAULT).unwrap();
    assert_eq!(run.exit, GjkExit::Inside);
    assert!(exactly_witnessed(&g, &run.closure));
    let run = baseline_gjk(&g, 32, &GjkConfig::DEFAULT).unwrap();
    assert_eq!(
        (run.exit, run.closure),
        (GjkExit::Inside, LinearizedClosure::ForceClosure)
    );
}

#[test]
fn separated_exit_answers_with_an_exactly_verified_certificate() {
    // Every finger pushes along +z: GJK alone (no filter) separates.
    let p = tetrahedron(0.5).contacts.map(|c| c.position);
    let g = Grasp::new(p.map(|p| Contact::new(p, Vec3::new(0.1, 0.0, 1.0), 0.5)));
    let run = exact_gjk(&g, &GjkConfig::DEFAULT).unwrap();
    assert_eq!(run.exit, GjkExit::Separated);
    assert!(exactly_certified(&g, &run.closure));
    let run = baseline_gjk(&g, 32, &GjkConfig::DEFAULT).unwrap();
    assert_eq!(run.exit, GjkExit::Separated);
    let c = run.closure.certificate().unwrap();
    assert!(kit::wrench_certificate_ok(
        &g.contacts,
        c.origin,
        c.force,
        c.torque
    ));
}

#[test]
fn stalled_exit_on_antipodal_frictionless_pairs() {
    // Two antipodal frictionless pairs: the wrenches of a pair are exact
    // negatives, so GJK reaches the origin on a 2-point face and cannot
    // tell interior from boundary (the truth: not force closure, which the
    // filter proves).
    let c = |x: f32, y: f32| Contact::new(Vec3::new(x, y, 0.0), Vec3::new(-x, -y, 0.0), 0.0);
    let g = Grasp::new([c(1.0, 0.0), c(-1.0, 0.0), c(0.0, 1.0), c(0.0, -1.0)]);
    let run = exact_gjk(&g, &GjkConfig::DEFAULT).unwrap();
    assert_eq!(
        (run.exit, run.closure),
        (GjkExit::Stalled, Closure::Undecided)
    );
    let run = baseline_gjk(&g, 8, &GjkConfig::DEFAULT).unwrap();
    assert_eq!(run.exit, GjkExit::Stalled);
    assert!(!run.closure.is_force_closure());
    let answer = force_closure(&g).unwrap();
    assert!(exactly_certified(&g, &answer));
}

#[test]
fn a_capped_run_is_settled_by_the_interior_search() {
    let config = GjkConfig {
        max_iterations: 2,
        ..GjkConfig::DEFAULT
    };
    // Neither test stops at the cap: the f64 interior search
    // (closure::interior) settles the grasp, which is force closure.
    let run = exact_gjk(&tetrahedron(0.5), &config).unwrap();
    assert_eq!((run.exit, run.iterations), (GjkExit::Inside, 2));
    assert!(exactly_witnessed(&tetrahedron(0.5), &run.closure));
    let run = baseline_gjk(&tetrahedron(0.5), 32, &config).unwrap();
    assert_eq!(run.exit, GjkExit::Inside);
    assert!(run.closure.is_force_closure());
}

#[test]
fn degenerate_exit_on_a_weakly_separated_grasp() {
    // A box grasp whose contacts 0 and 2 lie on a line through both cones:
    // the pure moment about that line weakly separates (distance 0), the
    // simplex flattens into that hyperplane and its Cholesky pivot vanishes.
    let g = parse(
        "-0.20587316 0.061338305 -0.023862002 1.5641432 -0.016169956 -0.19112523 0.6167858 \
         1.637061 -0.35736683 -1.1563882 -0.0016970173 0.9932712 -0.030500405 0.3860731 \
         1.7234806 0.060135983 -0.7560728 -1.8789965 0.106493145 0.16136429 0.30011493 \
         0.19550183 -0.35736683 -0.6335801 0.0235471 1.5303216 0.19324687 0.116047606",
    );
    let run = exact_gjk(&g, &GjkConfig::DEFAULT).unwrap();
    assert_eq!(
        (run.exit, run.closure),
        (GjkExit::Degenerate, Closure::Undecided)
    );
    // The filter proves the truth (torques about contact 0 do not span).
    assert!(exactly_certified(&g, &force_closure(&g).unwrap()));
    // A strict pivot tolerance makes Wolfe's method degenerate on a plain
    // grasp; the interior search is not bound by that f32 tolerance and
    // settles it (force closure) for both tests.
    let strict = GjkConfig {
        pivot_tolerance: 0.999,
        ..GjkConfig::DEFAULT
    };
    let run = exact_gjk(&tetrahedron(0.5), &strict).unwrap();
    assert_eq!(run.exit, GjkExit::Inside);
    assert!(exactly_witnessed(&tetrahedron(0.5), &run.closure));
    let run = baseline_gjk(&tetrahedron(0.5), 32, &strict).unwrap();
    assert_eq!(run.exit, GjkExit::Inside);
    assert!(run.closure.is_force_closure());
}

use graspspan_testkit::motion::{apply, random_rotation as rotation};

fn agrees(label: u8, closure: bool) -> bool {
    match label {
        0 => !closure,
        1 => closure,
        _ => true,
    }
}

#[test]
fn invariant_under_rigid_motion_scaling_and_permutation() {
    let mut rng = kit::rng(0x1a7);
    let mut checked = 0;
    for r in kit::load_reference() {
        let original = force_closure(&r.grasp).unwrap();
        // Rotation + translation + scaling (rounded to f32: the answer must
        // still match every robust label).
        let m = rotation(&mut rng);
        let shift = [0, 1, 2].map(|_| rng.gen_range(-10.0..10.0));
        let scale = rng.gen_range(0.01..100.0);
        let moved = Grasp::new(r.grasp.contacts.map(|c| {
            Contact::new(
                apply(&m, c.position, shift, scale),
                apply(&m, c.normal, [0.0; 3], 1.0),
                c.mu,
            )
        }));
        let answer = force_closure(&moved).unwrap();
        assert!(
            agrees(r.closure, answer.is_force_closure()),
            "line {}: moved",
            r.line
        );
        if let Some(c) = answer.certificate() {
            assert!(kit::wrench_certificate_ok(
                &moved.contacts,
                c.origin,
                c.force,
                c.torque
            ));
        }
        // Power-of-two scaling of positions and normals is exact: the same
        // verdict, band or not.
        let scaled = Grasp::new(
            r.grasp
                .contacts
                .map(|c| Contact::new(c.position * 0.125, c.normal * 1024.0, c.mu)),
        );
        assert_eq!(
            force_closure(&scaled).unwrap().is_force_closure(),
            original.is_force_closure(),
            "line {}: scaled",
            r.line
        );
        // Permutations are exact too (the centroid sum may round
        // differently, so compare with the labels).
        let mut c = r.grasp.contacts;
        c.rotate_left(1 + r.line % 3);
        c.swap(0, 2);
        let permuted = force_closure(&Grasp::new(c)).unwrap();
        assert!(
            agrees(r.closure, permuted.is_force_closure()),
            "line {}: permuted",
            r.line
        );
        checked += 1;
    }
    assert_eq!(checked, 2800);
}

#[test]
fn bad_input_is_an_error() {
    let good = tetrahedron(0.5);
    let with = |f: &dyn Fn(&mut Contact)| {
        let mut g = good;
        f(&mut g.contacts[2]);
        g
    };
    let cases = [
        (
            with(&|c| c.position.x = f32::NAN),
            Error::NonFinite { contact: 2 },
        ),
        (
            with(&|c| c.normal.y = f32::INFINITY),
            Error::NonFinite { contact: 2 },
        ),
        (with(&|c| c.mu = f32::NAN), Error::NonFinite { contact: 2 }),
        (
            with(&|c| c.normal = Vec3::ZERO),
            Error::ZeroNormal { contact: 2 },
        ),
        (
            with(&|c| c.mu = -0.1),
            Error::NegativeFriction { contact: 2 },
        ),
    ];
    for (g, e) in cases {
        assert_eq!(force_closure(&g), Err(e));
        assert_eq!(force_closure_gjk(&g, 32), Err(e));
        let c = WrenchCertificate::new(Vec3::new(1.0, 0.0, 0.0), Vec3::ZERO, Vec3::ZERO);
        assert_eq!(verify_wrench_certificate(&g, &c), Err(e));
    }
    for facets in [0, 1, 2, 65, 1000, u32::MAX] {
        assert_eq!(
            force_closure_gjk(&good, facets),
            Err(Error::InvalidFacets { facets })
        );
    }
    for facets in 3..=64 {
        assert!(force_closure_gjk(&good, facets).is_ok());
    }
    // (Fewer facets stall on this symmetric grasp: the baseline then says no.)
    for facets in [32, 64] {
        assert!(force_closure_gjk(&good, facets).unwrap().is_force_closure());
    }
    // A certificate that is zero or non-finite is refused, not an error.
    let zero = WrenchCertificate::new(Vec3::ZERO, Vec3::ZERO, Vec3::ZERO);
    assert_eq!(verify_wrench_certificate(&good, &zero), Ok(false));
    let nan = WrenchCertificate::new(Vec3::new(f32::NAN, 0.0, 0.0), Vec3::ZERO, Vec3::ZERO);
    assert_eq!(verify_wrench_certificate(&good, &nan), Ok(false));
}

#[test]
fn huge_and_tiny_grasps_do_not_overflow() {
    for s in [1e-30f32, 1e-3, 1e3, 1e30] {
        let g = Grasp::new(
            tetrahedron(0.5)
                .contacts
                .map(|c| Contact::new(c.position * s, c.normal, c.mu)),
        );
        assert!(force_closure(&g).unwrap().is_force_closure(), "scale {s}");
        let g = Grasp::new(
            tetrahedron(0.0)
                .contacts
                .map(|c| Contact::new(c.position * s, c.normal, c.mu)),
        );
        let answer = force_closure(&g).unwrap();
        assert!(exactly_certified(&g, &answer), "scale {s}");
    }
}
