//! The force and torque positive-span tests on the reference set: every
//! 0/1 label, every certificate, every bad grasp refused. Each check counts
//! the labels it met and requires both robust labels (0 and 1) of the force
//! and of the torque questions in volume (minimum counts below: half of the
//! reference set's, so a shrunken or one-sided reference set fails).

use graspspan_testkit::*;

// Minimum counts: half of what the 2,800 grasps of tests/data/ give,
// rounded down (observed in the comments).

/// Minimum oracle answers `[yes, no]` on the force and the torque questions
/// (observed: force 1,822 / 975, torque 5,659 / 5,499).
const ORACLE_MIN: [[usize; 2]; 2] = [[911, 487], [2829, 2749]];
/// Minimum oracle answers `[yes, no]` on force closure (observed 713 / 2,082).
const CLOSURE_ORACLE_MIN: [usize; 2] = [356, 1041];
/// Minimum labels `[0, 1]` met on the force and the torque questions
/// (observed: force 975 / 1,822, torque 5,501 / 5,658).
const LABEL_MIN: [[usize; 2]; 2] = [[487, 911], [2750, 2829]];
/// Minimum rejections by `filter_report` over all five questions (observed
/// 6,500).
const REJECTIONS_MIN: usize = 3250;

#[test]
fn oracle_agrees_with_reference_labels() {
    let oracle = Oracle::default();
    let mut bad = 0;
    let mut n = 0;
    // Oracle answers Yes / No / Band, per force and torque question.
    let mut truths = [[0usize; 3]; 2];
    for g in load_reference() {
        let t = oracle.filter_truths(&g.grasp);
        let labels = g.filter_labels();
        for q in 0..5 {
            let ok = !matches!((labels[q], t[q]), (1, Truth::No) | (0, Truth::Yes));
            truths[usize::from(q > 0)][truth_index(t[q])] += 1;
            n += 1;
            if !ok {
                bad += 1;
                eprintln!(
                    "line {} {} q{q}: label {} oracle {:?}",
                    g.line, g.family, labels[q], t[q]
                );
            }
        }
    }
    eprintln!(
        "{n} questions, {bad} contradictions; oracle yes/no/band: force {:?}, torque {:?}",
        truths[0], truths[1]
    );
    assert_eq!(bad, 0);
    // The oracle must decide most questions both ways (not Band).
    for (kind, t, min) in [
        ("force", truths[0], ORACLE_MIN[0]),
        ("torque", truths[1], ORACLE_MIN[1]),
    ] {
        assert!(
            t[0] >= min[0] && t[1] >= min[1],
            "{kind}: oracle yes/no/band {t:?}, minimum {min:?}"
        );
    }
}

fn truth_index(t: Truth) -> usize {
    match t {
        Truth::Yes => 0,
        Truth::No => 1,
        Truth::Band => 2,
    }
}

#[test]
fn oracle_agrees_with_reference_closure_labels() {
    let oracle = Oracle::default();
    let mut bad = 0;
    let mut truths = [0usize; 3];
    for g in load_reference() {
        let t = oracle.closure_truth(&g.grasp);
        truths[truth_index(t)] += 1;
        if matches!((g.closure, t), (1, Truth::No) | (0, Truth::Yes)) {
            bad += 1;
            eprintln!(
                "line {} {}: closure label {} oracle {:?}",
                g.line, g.family, g.closure, t
            );
        }
    }
    eprintln!("closure oracle yes/no/band {truths:?}");
    assert_eq!(bad, 0);
    assert!(
        truths[0] >= CLOSURE_ORACLE_MIN[0] && truths[1] >= CLOSURE_ORACLE_MIN[1],
        "closure oracle yes/no/band {truths:?}, minimum {CLOSURE_ORACLE_MIN:?}"
    );
}

use graspspan::{filter, filter_report, forces_span, torques_span, Contact, Error, Span, Vec3};

/// Does a kernel answer contradict a 0/1 label (2 accepts both)?
fn contradicts(label: u8, spans: bool) -> bool {
    matches!((label, spans), (1, false) | (0, true))
}

/// Checks a kernel answer against a label and, for a rejection, its
/// certificate; returns a description of every failure.
fn judge(
    what: &str,
    g: &Labeled,
    label: u8,
    span: Span,
    cert_ok: impl Fn(Vec3) -> bool,
) -> Option<String> {
    if contradicts(label, span.spans()) {
        return Some(format!(
            "line {} {} {what}: label {label}, kernel {span:?}\n{}",
            g.line,
            g.family,
            describe(&g.grasp)
        ));
    }
    match span.certificate() {
        Some(v) if !cert_ok(v) => Some(format!(
            "line {} {} {what}: certificate {v:?} (bits {:?}) fails the exact check\n{}",
            g.line,
            g.family,
            [v.x, v.y, v.z].map(f32::to_bits),
            describe(&g.grasp)
        )),
        _ => None,
    }
}

/// Labels met, `[label 0, label 1, label 2]`, per force and torque question.
type LabelCounts = [[usize; 3]; 2];

/// Asserts both robust labels of each kind of question in volume.
fn assert_labels(what: &str, counts: &LabelCounts, min: [[usize; 2]; 2]) {
    eprintln!(
        "{what}: labels 0/1/2 met: force {:?}, torque {:?}",
        counts[0], counts[1]
    );
    for ((kind, c), m) in ["force", "torque"].iter().zip(counts).zip(min) {
        assert!(
            c[0] >= m[0] && c[1] >= m[1],
            "{what}: {kind} labels 0/1/2 {c:?}, minimum of 0 and 1 {m:?}"
        );
    }
}

fn report(failures: &[String], checked: usize) {
    for f in failures.iter().take(20) {
        eprintln!("{f}");
    }
    eprintln!("{checked} answers checked, {} failures", failures.len());
    assert!(failures.is_empty(), "{} failures", failures.len());
}

#[test]
fn filter_report_matches_every_label_with_verified_certificates() {
    let mut failures = Vec::new();
    let mut checked = 0;
    let mut rejections = 0;
    let mut labels_met: LabelCounts = [[0; 3]; 2];
    for g in load_reference() {
        let c = &g.grasp.contacts;
        let r = filter_report(&g.grasp).unwrap();
        let labels = g.filter_labels();
        let answers = answers(r.forces, r.torques);
        for (q, (&label, &span)) in labels.iter().zip(&answers).enumerate() {
            checked += 1;
            rejections += usize::from(!span.spans());
            labels_met[usize::from(q > 0)][usize::from(label)] += 1;
            let f = if q == 0 {
                judge("force", &g, label, span, |v| force_certificate_ok(c, v))
            } else {
                let o = c[q - 1].position;
                judge(&format!("t{}", q - 1), &g, label, span, |v| {
                    torque_certificate_ok(c, o, v)
                })
            };
            failures.extend(f);
        }
        // filter is the conjunction of the five answers.
        let passes = answers.iter().all(Span::spans);
        assert_eq!(r.passes(), passes, "line {}", g.line);
        assert_eq!(filter(&g.grasp), Ok(passes), "line {}", g.line);
    }
    eprintln!("{rejections} rejections");
    report(&failures, checked);
    assert_labels("filter_report", &labels_met, LABEL_MIN);
    assert!(rejections >= REJECTIONS_MIN, "{rejections} rejections");
}

#[test]
fn direct_entry_points_match_every_label_with_verified_certificates() {
    let mut failures = Vec::new();
    let mut checked = 0;
    let mut labels_met: LabelCounts = [[0; 3]; 2];
    for g in load_reference() {
        let c = &g.grasp.contacts;
        let span = forces_span(c).unwrap();
        checked += 1;
        labels_met[0][usize::from(g.force)] += 1;
        failures.extend(judge("force", &g, g.force, span, |v| {
            force_certificate_ok(c, v)
        }));
        for k in 0..4 {
            let o = c[k].position;
            // The torque set of contact k about its own position is {0}: the
            // question is the same with all four contacts or the other three.
            let others: Vec<Contact> = (0..4).filter(|&i| i != k).map(|i| c[i]).collect();
            for (set, name) in [(&c[..], "all four"), (&others[..], "other three")] {
                let span = torques_span(set, o).unwrap();
                checked += 1;
                labels_met[1][usize::from(g.torques[k])] += 1;
                failures.extend(judge(
                    &format!("t{k} ({name})"),
                    &g,
                    g.torques[k],
                    span,
                    |v| torque_certificate_ok(set, o, v),
                ));
            }
        }
    }
    report(&failures, checked);
    // Each torque question is asked twice (all four, other three).
    let torque_min = LABEL_MIN[1].map(|m| 2 * m);
    assert_labels(
        "direct entry points",
        &labels_met,
        [LABEL_MIN[0], torque_min],
    );
}

#[test]
fn every_bad_grasp_is_refused_by_every_entry_point() {
    let bad = load_bad();
    assert_eq!(bad.len(), 92);
    for (i, g) in bad.iter().enumerate() {
        let line = i + 1;
        assert!(
            filter(g).is_err(),
            "bad line {line}: filter accepted\n{}",
            describe(g)
        );
        assert!(
            filter_report(g).is_err(),
            "bad line {line}: filter_report accepted"
        );
        assert!(
            forces_span(&g.contacts).is_err(),
            "bad line {line}: forces_span accepted"
        );
        for k in 0..4 {
            let o = g.contacts[k].position;
            let origin = if o.is_finite() { o } else { Vec3::ZERO };
            assert!(
                torques_span(&g.contacts, origin).is_err(),
                "bad line {line}: torques_span about {k} accepted"
            );
        }
        // The error names the contact that is wrong: find it independently.
        let culprit = g
            .contacts
            .iter()
            .position(|c| {
                fields(c).iter().any(|x| !x.is_finite())
                    || (c.normal.x == 0.0 && c.normal.y == 0.0 && c.normal.z == 0.0)
                    || c.mu < 0.0
            })
            .expect("bad.txt line has a bad contact");
        let named = match filter(g) {
            Err(Error::NonFinite { contact })
            | Err(Error::ZeroNormal { contact })
            | Err(Error::NegativeFriction { contact }) => contact,
            other => panic!("bad line {line}: unexpected {other:?}"),
        };
        assert_eq!(named, culprit, "bad line {line}");
    }
}

#[test]
fn contact_counts_outside_one_to_four_are_refused() {
    let g = &load_reference()[0].grasp;
    let five = [
        g.contacts[0],
        g.contacts[1],
        g.contacts[2],
        g.contacts[3],
        g.contacts[0],
    ];
    assert_eq!(forces_span(&[]), Err(Error::InvalidCount { count: 0 }));
    assert_eq!(forces_span(&five), Err(Error::InvalidCount { count: 5 }));
    assert_eq!(
        torques_span(&[], Vec3::ZERO),
        Err(Error::InvalidCount { count: 0 })
    );
    assert_eq!(
        torques_span(&five, Vec3::ZERO),
        Err(Error::InvalidCount { count: 5 })
    );
    for n in 1..=4 {
        assert!(forces_span(&g.contacts[..n]).is_ok(), "{n} contacts");
        assert!(
            torques_span(&g.contacts[..n], Vec3::ZERO).is_ok(),
            "{n} contacts"
        );
    }
}

#[test]
fn non_finite_torque_origin_is_refused() {
    let g = &load_reference()[0].grasp;
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        for axis in 0..3 {
            let mut o = [0.0f32; 3];
            o[axis] = bad;
            let origin = Vec3::new(o[0], o[1], o[2]);
            assert_eq!(
                torques_span(&g.contacts, origin),
                Err(Error::NonFiniteOrigin),
                "origin {origin:?}"
            );
        }
    }
}
