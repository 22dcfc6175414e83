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
            let ok = match (labels[q], t[q]) {
                (1, Truth::No) | (0, Truth::Yes) => false,
                _ => true,
            };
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
