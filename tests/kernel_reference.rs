//! Issue 2 on the reference set: every 0/1 label, every certificate, every
//! bad grasp refused.
mod common;

use common::*;

#[test]
fn oracle_agrees_with_reference_labels() {
    let oracle = Oracle::default();
    let mut bad = 0;
    let mut n = 0;
    for g in load_reference() {
        let t = oracle.filter_truths(&g.grasp);
        let labels = g.filter_labels();
        for q in 0..5 {
            let ok = !matches!((labels[q], t[q]), (1, Truth::No) | (0, Truth::Yes));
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
    eprintln!("{n} questions, {bad} contradictions");
    assert_eq!(bad, 0);
}

#[test]
fn oracle_agrees_with_reference_closure_labels() {
    let oracle = Oracle::default();
    let mut bad = 0;
    for g in load_reference() {
        let t = oracle.closure_truth(&g.grasp);
        if matches!((g.closure, t), (1, Truth::No) | (0, Truth::Yes)) {
            bad += 1;
            eprintln!(
                "line {} {}: closure label {} oracle {:?}",
                g.line, g.family, g.closure, t
            );
        }
    }
    assert_eq!(bad, 0);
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
    for g in load_reference() {
        let c = &g.grasp.contacts;
        let r = filter_report(&g.grasp).unwrap();
        let labels = g.filter_labels();
        let answers = [
            r.forces,
            r.torques[0],
            r.torques[1],
            r.torques[2],
            r.torques[3],
        ];
        for (q, (&label, &span)) in labels.iter().zip(&answers).enumerate() {
            checked += 1;
            rejections += usize::from(!span.spans());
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
}

#[test]
fn direct_entry_points_match_every_label_with_verified_certificates() {
    let mut failures = Vec::new();
    let mut checked = 0;
    for g in load_reference() {
        let c = &g.grasp.contacts;
        let span = forces_span(c).unwrap();
        checked += 1;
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
                let v = [
                    c.position.x,
                    c.position.y,
                    c.position.z,
                    c.normal.x,
                    c.normal.y,
                    c.normal.z,
                    c.mu,
                ];
                v.iter().any(|x| !x.is_finite())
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
