//! The answers do not depend on how a grasp is written down.
//!
//! - All 24 orderings of the four contacts of every reference grasp give
//!   identical verdicts (the force test, the torque test about each contact
//!   — which moves with its contact —, the filter and the complete test),
//!   and every certificate of every ordering passes the exact check. A
//!   permutation is exact in f32, so this holds inside the band too.
//! - Random rigid motions (rotation and translation in f64, rounded to f32)
//!   give the reference label for every 0/1 label, hence the unmoved
//!   answer; certificates verify. Rounding moves a grasp by ~1e-7, so answers
//!   labelled "band" may change; those changes are counted, not failed.
//!
//! Both tests count the answers they compared, per kind of question, and
//! require both answers of each in volume (minimum counts below: half of
//! what the reference set gives).

use graspspan::{filter, filter_report, force_closure, Contact, FilterReport, Grasp, Vec3};
use graspspan_testkit::oracle::{dot3, v64};
use graspspan_testkit::*;
use rand::Rng;

/// The 24 permutations of 0..4 (Heap's algorithm would do; four nested
/// loops are plainer).
fn permutations() -> Vec<[usize; 4]> {
    let mut out = Vec::new();
    for a in 0..4 {
        for b in 0..4 {
            for c in 0..4 {
                for d in 0..4 {
                    let p = [a, b, c, d];
                    if (0..4).all(|i| p.contains(&i)) {
                        out.push(p);
                    }
                }
            }
        }
    }
    out
}

/// Verdicts of one grasp: force, torque about each contact, closure.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Verdicts {
    force: bool,
    torques: [bool; 4],
    passes: bool,
    closure: bool,
}

/// All verdicts of `g`, with every certificate checked exactly; a failed
/// check is reported as an error message.
fn verdicts(g: &Grasp) -> Result<Verdicts, String> {
    let r: FilterReport = filter_report(g).map_err(|e| format!("refused: {e:?}"))?;
    let c = &g.contacts;
    if let Some(v) = r.forces.certificate() {
        if !force_certificate_ok(c, v) {
            return Err(format!("force certificate {v:?} fails"));
        }
    }
    for (k, t) in r.torques.iter().enumerate() {
        if let Some(v) = t.certificate() {
            if !torque_certificate_ok(c, c[k].position, v) {
                return Err(format!("torque {k} certificate {v:?} fails"));
            }
        }
    }
    let closure = force_closure(g).map_err(|e| format!("closure refused: {e:?}"))?;
    if let Some(w) = closure.certificate() {
        if !wrench_certificate_ok(c, w.origin, w.force, w.torque) {
            return Err(format!("wrench certificate {w:?} fails"));
        }
    }
    let passes = filter(g).map_err(|e| format!("filter refused: {e:?}"))?;
    if passes != r.passes() {
        return Err("filter and filter_report disagree".into());
    }
    Ok(Verdicts {
        force: r.forces.spans(),
        torques: r.torques.map(|t| t.spans()),
        passes,
        closure: closure.is_force_closure(),
    })
}

/// Verdicts compared, `[yes, no]` per kind: force, torque (about each
/// contact), filter, complete test.
type Counts = [[usize; 2]; 4];

const KINDS: [&str; 4] = ["force", "torque", "filter", "closure"];

fn count(counts: &mut Counts, v: &Verdicts) {
    let mut add = |k: usize, yes: bool| counts[k][usize::from(!yes)] += 1;
    add(0, v.force);
    for t in v.torques {
        add(1, t);
    }
    add(2, v.passes);
    add(3, v.closure);
}

/// Asserts at least `min` of each answer of each kind.
fn assert_counts(what: &str, counts: &Counts, min: Counts) {
    println!("{what}: yes/no per kind {KINDS:?}: {counts:?}");
    for ((kind, c), m) in KINDS.iter().zip(counts).zip(min) {
        assert!(
            c[0] >= m[0] && c[1] >= m[1],
            "{what}: {kind} yes/no {c:?}, minimum {m:?}"
        );
    }
}

/// Minimum verdicts of the unmoved reference grasps, `[yes, no]` per kind
/// (observed: force 1,824 / 976, torque 5,676 / 5,524, filter 796 / 2,004,
/// closure 715 / 2,085); every ordering repeats them.
const ORDERED_MIN: Counts = [[912, 488], [2838, 2762], [398, 1002], [357, 1042]];

/// Minimum labelled (0/1) answers of the moved grasps, `[label 1, label 0]`
/// per kind (the filter has no label of its own: its entry counts the
/// grasps whose five labels are all robust, as passing or not). Observed:
/// force 10,932 / 5,850, torque 33,948 / 33,006, filter 4,764 / 11,802,
/// closure 4,278 / 12,492.
const MOVED_MIN: Counts = [[5466, 2925], [16974, 16503], [2382, 5901], [2139, 6246]];

#[test]
fn all_24_orderings_give_identical_verdicts() {
    let reference = load_reference();
    let perms = permutations();
    assert_eq!(perms.len(), 24);
    let mut failures = Vec::new();
    let mut checked = 0usize;
    let mut counts: Counts = [[0; 2]; 4];
    for item in &reference {
        let g = &item.grasp;
        let base = match verdicts(g) {
            Ok(v) => v,
            Err(e) => {
                failures.push(format!("line {}: {e}\n{}", item.line, describe(g)));
                continue;
            }
        };
        count(&mut counts, &base);
        for p in &perms {
            let permuted = Grasp::new(p.map(|i| g.contacts[i]));
            checked += 1;
            let expected = Verdicts {
                torques: p.map(|i| base.torques[i]),
                ..base
            };
            match verdicts(&permuted) {
                Ok(v) if v == expected => {}
                Ok(v) => failures.push(format!(
                    "line {} ({}), ordering {p:?}: {v:?}, expected {expected:?}\n{}",
                    item.line,
                    item.family,
                    describe(g)
                )),
                Err(e) => failures.push(format!(
                    "line {}, ordering {p:?}: {e}\n{}",
                    item.line,
                    describe(&permuted)
                )),
            }
        }
    }
    println!(
        "{checked} ordered grasps checked, {} failures",
        failures.len()
    );
    assert_no_failures(&failures);
    assert_eq!(checked, 24 * reference.len());
    assert_counts("unmoved verdicts", &counts, ORDERED_MIN);
}

/// A random rotation (unit quaternion) as a matrix.
use graspspan_testkit::motion::random_rotation as rotation;

/// `g` rotated by `m` and translated by `t` (in f64, rounded to f32).
fn moved(g: &Grasp, m: &[[f64; 3]; 3], t: [f64; 3]) -> Grasp {
    let apply = |v: Vec3| {
        let v = v64(v);
        [0, 1, 2].map(|i| dot3(m[i], v))
    };
    Grasp::new(g.contacts.map(|c| {
        let p = apply(c.position);
        let p = [p[0] + t[0], p[1] + t[1], p[2] + t[2]];
        Contact::new(gen::v32(p), gen::v32(apply(c.normal)), c.mu)
    }))
}

/// Does a verdict agree with a reference label (2 accepts both)?
fn agrees(label: u8, answer: bool) -> bool {
    label == 2 || (label == 1) == answer
}

#[test]
fn random_rigid_motions_keep_every_robust_answer() {
    const MOTIONS: usize = 6;
    let reference = load_reference();
    let mut rng = rng(0x8_0DE5);
    let mut failures = Vec::new();
    let (mut checked, mut band_changes) = (0usize, 0usize);
    let mut counts: Counts = [[0; 2]; 4];
    for item in &reference {
        let g = &item.grasp;
        // Positions of the reference set reach ~1e3; translate on that scale.
        let reach = g
            .contacts
            .iter()
            .map(|c| c.position.max_abs())
            .fold(1.0f32, f32::max) as f64;
        let Ok(base) = verdicts(g) else {
            failures.push(format!("line {}: unmoved grasp fails", item.line));
            continue;
        };
        for _ in 0..MOTIONS {
            let m = rotation(&mut rng);
            let t = [0, 1, 2].map(|_| rng.gen_range(-reach..reach));
            let h = moved(g, &m, t);
            checked += 1;
            let v = match verdicts(&h) {
                Ok(v) => v,
                Err(e) => {
                    failures.push(format!("line {}: moved: {e}\n{}", item.line, describe(&h)));
                    continue;
                }
            };
            let labels = item.filter_labels();
            let (answers, before) = (
                answers(v.force, v.torques),
                answers(base.force, base.torques),
            );
            let pairs = labels
                .iter()
                .zip(answers.iter().zip(&before))
                .chain(std::iter::once((
                    &item.closure,
                    (&v.closure, &base.closure),
                )));
            // Robust labels compared: label 1 as yes, label 0 as no.
            for (k, &label) in labels.iter().chain([&item.closure]).enumerate() {
                let kind = [0, 1, 1, 1, 1, 3][k];
                if label < 2 {
                    counts[kind][usize::from(label == 0)] += 1;
                }
            }
            if labels.iter().all(|&l| l < 2) {
                counts[2][usize::from(labels.contains(&0))] += 1;
            }
            for (k, (&label, (&now, &was))) in pairs.enumerate() {
                if !agrees(label, now) {
                    failures.push(format!(
                        "line {} ({}), question {k}: label {label}, moved answer {now}\n{}",
                        item.line,
                        item.family,
                        describe(&h)
                    ));
                }
                band_changes += (label == 2 && now != was) as usize;
            }
        }
    }
    println!(
        "{checked} moved grasps checked, {band_changes} band-labelled answers changed, {} failures",
        failures.len()
    );
    assert_no_failures(&failures);
    assert_eq!(checked, MOTIONS * reference.len());
    assert_counts("moved labels", &counts, MOVED_MIN);
}

/// Fails with the count and the first ten failures, if any.
fn assert_no_failures(failures: &[String]) {
    assert!(
        failures.is_empty(),
        "{} failures; first:\n{}",
        failures.len(),
        failures
            .iter()
            .take(10)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}
