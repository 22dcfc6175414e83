//! Invariances of the five positive-span tests of the filter: on questions
//! outside the tolerance band (the LP oracle says Yes or No), the kernel's
//! answers do not change under rotation, translation, uniform scaling of
//! positions, scaling of normals or permutation of the contacts; and growing
//! a friction coefficient never turns "spans" into "does not span".
//!
//! The cases are repeatable: a fixed ChaCha seed, and every failure proptest
//! finds is saved to (and replayed first from) the committed
//! `proptest-regressions/kernel_properties.txt`.

use graspspan::{filter_report, Contact, Grasp, Vec3};
use graspspan_testkit::gen::{box_grasp, mixed_mu_grasp, sphere_grasp, wild_grasp};
use graspspan_testkit::*;
use proptest::prelude::*;
use proptest::test_runner::{FileFailurePersistence, RngAlgorithm, RngSeed};

/// The proptest seed of every property below (any fixed value: it makes a
/// run repeatable, not a different test).
const SEED: u64 = 0x6b65_726e_656c;

/// A grasp from one of the random families, by seed.
fn grasp_of(family: usize, seed: u64) -> Grasp {
    let mut r = rng(seed);
    match family % 4 {
        0 => sphere_grasp(&mut r),
        1 => box_grasp(&mut r),
        2 => mixed_mu_grasp(&mut r),
        _ => wild_grasp(&mut r),
    }
}

/// The kernel's five answers (force, torques about contacts 0..3).
fn answers(g: &Grasp) -> [bool; 5] {
    let r = filter_report(g).unwrap();
    [
        r.forces.spans(),
        r.torques[0].spans(),
        r.torques[1].spans(),
        r.torques[2].spans(),
        r.torques[3].spans(),
    ]
}

/// Which of the five questions are outside the band.
fn decided(g: &Grasp) -> [bool; 5] {
    Oracle::default().filter_truths(g).map(|t| t != Truth::Band)
}

fn map_contacts(g: &Grasp, f: impl Fn(&Contact) -> Contact) -> Grasp {
    Grasp::new(g.contacts.map(|c| f(&c)))
}

fn to64(v: Vec3) -> [f64; 3] {
    [v.x as f64, v.y as f64, v.z as f64]
}

fn to32(a: [f64; 3]) -> Vec3 {
    Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32)
}

use graspspan_testkit::motion::rotation;

fn rotate(m: &[[f64; 3]; 3], v: Vec3) -> Vec3 {
    graspspan_testkit::motion::apply(m, v, [0.0; 3], 1.0)
}

/// Asserts equal answers on the questions outside the band.
/// `moved[k]` is the question of the transformed grasp that corresponds to
/// question `k` of the original.
fn same_where_decided(
    original: &Grasp,
    transformed: &Grasp,
    moved: [usize; 5],
) -> Result<(), TestCaseError> {
    let (a, b, d) = (answers(original), answers(transformed), decided(original));
    for k in 0..5 {
        if d[k] {
            prop_assert_eq!(
                a[k],
                b[moved[k]],
                "question {} changed\noriginal:\n{}transformed:\n{}",
                k,
                describe(original),
                describe(transformed)
            );
        }
    }
    Ok(())
}

const SAME: [usize; 5] = [0, 1, 2, 3, 4];

fn quaternion() -> impl Strategy<Value = [f64; 4]> {
    prop::array::uniform4(-1.0f64..1.0).prop_filter("non-degenerate", |q| {
        q.iter().map(|x| x * x).sum::<f64>() > 0.01
    })
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 1000,
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(SEED),
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/proptest-regressions/kernel_properties.txt"
        )))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn rotation_changes_no_answer(family in 0usize..4, seed in any::<u64>(), q in quaternion()) {
        let g = grasp_of(family, seed);
        let m = rotation(q);
        let t = map_contacts(&g, |c| Contact::new(rotate(&m, c.position), rotate(&m, c.normal), c.mu));
        same_where_decided(&g, &t, SAME)?;
    }

    #[test]
    fn translation_changes_no_answer(family in 0usize..4, seed in any::<u64>(), d in prop::array::uniform3(-10.0f64..10.0)) {
        let g = grasp_of(family, seed);
        let t = map_contacts(&g, |c| {
            let p = to64(c.position);
            Contact::new(to32([p[0] + d[0], p[1] + d[1], p[2] + d[2]]), c.normal, c.mu)
        });
        same_where_decided(&g, &t, SAME)?;
    }

    #[test]
    fn uniform_scaling_of_positions_changes_no_answer(family in 0usize..4, seed in any::<u64>(), log_s in -3.0f64..3.0) {
        let g = grasp_of(family, seed);
        let s = 10f64.powf(log_s);
        let t = map_contacts(&g, |c| Contact::new(to32(to64(c.position).map(|x| x * s)), c.normal, c.mu));
        same_where_decided(&g, &t, SAME)?;
    }

    #[test]
    fn scaling_of_normals_changes_no_answer(family in 0usize..4, seed in any::<u64>(), log_s in prop::array::uniform4(-3.0f64..3.0)) {
        let g = grasp_of(family, seed);
        let mut t = g;
        for (c, l) in t.contacts.iter_mut().zip(log_s) {
            let s = 10f64.powf(l);
            c.normal = to32(to64(c.normal).map(|x| x * s));
        }
        same_where_decided(&g, &t, SAME)?;
    }

    #[test]
    fn permutation_of_contacts_changes_no_answer(family in 0usize..4, seed in any::<u64>(), perm in Just([0usize, 1, 2, 3]).prop_shuffle()) {
        let g = grasp_of(family, seed);
        // Contact i of the permuted grasp is contact perm[i] of the original.
        let t = Grasp::new(perm.map(|i| g.contacts[i]));
        let mut moved = [0usize; 5];
        for (new, &old) in perm.iter().enumerate() {
            moved[old + 1] = new + 1;
        }
        same_where_decided(&g, &t, moved)?;
    }

    #[test]
    fn growing_friction_never_breaks_spanning(family in 0usize..4, seed in any::<u64>(), who in 0usize..4, grow in 0.0f32..2.0) {
        let g = grasp_of(family, seed);
        let mut t = g;
        let mu = &mut t.contacts[who].mu;
        *mu = *mu * (1.0 + grow) + grow * 0.1;
        let d = decided(&g);
        let (a, b) = (answers(&g), answers(&t));
        for k in 0..5 {
            if d[k] && a[k] {
                prop_assert!(b[k], "question {} stopped spanning when mu grew\noriginal:\n{}grown:\n{}", k, describe(&g), describe(&t));
            }
        }
    }
}
