//! The checks run on every reference case. A case passes when
//! - the kernel accepts the grasp (it is valid);
//! - each of the five filter answers equals its label wherever the label is
//!   0 or 1 (the independent ground truth), and equals the host's answer;
//! - every "does not span" certificate passes both the kernel's published
//!   checker and the independent f64 check in [`crate::oracle`];
//! - the early-exit `filter` agrees with `filter_report`;
//! - a grasp labelled force closure passes the filter (the filter is a
//!   necessary condition);
//! - the complete test `force_closure` equals the closure label wherever it
//!   is 0 or 1 and the host's answer, and its "not force closure"
//!   certificate passes `verify_wrench_certificate` and the f64 check;
//! - the paper's linearized baseline `force_closure_gjk` never calls a
//!   non-closure grasp force closure.
//!
//! Every grasp of `bad.txt` must be refused by every entry point.

use core::hint::black_box;

use graspspan::{filter, filter_report, force_closure, verify_wrench_certificate, Closure};
use graspspan::{forces_span, torques_span, FilterReport, Grasp, Span, Vec3};
use graspspan::{verify_force_certificate, verify_torque_certificate};

use crate::oracle;
use crate::stack::stack_used;
use crate::table::{grasp_from_bits, Case, CLOSURE, EITHER};

/// Pyramid facets of the linearized baseline (`force_closure_gjk`).
const BASELINE_FACETS: u32 = 8;

/// Why a case failed.
#[derive(Clone, Copy, Debug)]
pub enum Failure {
    /// The kernel refused a valid grasp.
    Refused,
    /// Answer of test `t` (0 forces, 1..=4 torques) differs from its label.
    Label(usize),
    /// Answer of test `t` differs from the host's.
    Host(usize),
    /// Certificate of test `t` fails the kernel's checker.
    KernelCertificate(usize),
    /// Certificate of test `t` fails the independent f64 check.
    OracleCertificate(usize),
    /// `filter` and `filter_report` disagree.
    EarlyExit,
    /// A force-closure grasp (label) was rejected by the filter.
    ClosureRejected,
    /// The complete test differs from the closure label.
    ClosureLabel,
    /// The complete test differs from the host's.
    ClosureHost,
    /// The complete test's certificate fails `verify_wrench_certificate`.
    KernelWrenchCertificate,
    /// The complete test's certificate fails the independent f64 check.
    OracleWrenchCertificate,
    /// The complete test calls force closure a grasp the filter rejected.
    ClosureAfterRejection,
    /// The linearized baseline called a non-closure grasp (label) closure.
    BaselineUnsound,
    /// A `bad.txt` grasp was accepted by the named entry point.
    Accepted(&'static str),
}

/// Worst stack use seen, in bytes.
#[derive(Clone, Copy, Debug, Default)]
pub struct StackUse {
    /// `filter` (early exit).
    pub early_exit: usize,
    /// `filter_report` (all five tests).
    pub filter: usize,
    /// `force_closure` (the complete test; it runs the filter first).
    pub complete: usize,
}

/// Runs every check on one reference case, recording stack use.
pub fn check_case(case: &Case, stack: &mut StackUse) -> Result<(), Failure> {
    let grasp = case.grasp();
    let mut report = None;
    let used = stack_used(&mut || report = Some(filter_report(black_box(&grasp))));
    stack.filter = stack.filter.max(used);
    let report = report.and_then(Result::ok).ok_or(Failure::Refused)?;
    check_answers(case, &report)?;
    check_certificates(&grasp, &report)?;
    let mut passes = None;
    let used = stack_used(&mut || passes = Some(filter(black_box(&grasp))));
    stack.early_exit = stack.early_exit.max(used);
    if passes != Some(Ok(report.passes())) {
        return Err(Failure::EarlyExit);
    }
    if case.labels[CLOSURE] == 1 && !report.passes() {
        return Err(Failure::ClosureRejected);
    }
    let mut closure = None;
    let used = stack_used(&mut || closure = Some(force_closure(black_box(&grasp))));
    stack.complete = stack.complete.max(used);
    let closure = closure.and_then(Result::ok).ok_or(Failure::Refused)?;
    check_closure(case, &grasp, &report, &closure)
}

fn check_closure(
    case: &Case,
    grasp: &Grasp,
    report: &FilterReport,
    closure: &Closure,
) -> Result<(), Failure> {
    let label = case.labels[CLOSURE];
    let yes = closure.is_force_closure();
    if label != EITHER && yes != (label == 1) {
        return Err(Failure::ClosureLabel);
    }
    if yes != case.host_spans(CLOSURE) {
        return Err(Failure::ClosureHost);
    }
    if yes && !report.passes() {
        return Err(Failure::ClosureAfterRejection);
    }
    // The paper's linearization (inscribed pyramids) says yes only with proof.
    let baseline = graspspan::force_closure_gjk(grasp, BASELINE_FACETS);
    if label == 0 && baseline.map_or(true, |b| b.is_force_closure()) {
        return Err(Failure::BaselineUnsound);
    }
    if let Some(c) = closure.certificate() {
        if verify_wrench_certificate(grasp, &c) != Ok(true) {
            return Err(Failure::KernelWrenchCertificate);
        }
        let contacts = &grasp.contacts;
        if !oracle::wrench_certificate_holds(contacts, c.force, c.torque, c.origin) {
            return Err(Failure::OracleWrenchCertificate);
        }
    }
    Ok(())
}

/// The five answers in label order.
fn answers(report: &FilterReport) -> [Span; 5] {
    let t = report.torques;
    [report.forces, t[0], t[1], t[2], t[3]]
}

fn check_answers(case: &Case, report: &FilterReport) -> Result<(), Failure> {
    for (t, span) in answers(report).iter().enumerate() {
        let label = case.labels[t];
        if label != EITHER && span.spans() != (label == 1) {
            return Err(Failure::Label(t));
        }
        if span.spans() != case.host_spans(t) {
            return Err(Failure::Host(t));
        }
    }
    Ok(())
}

fn check_certificates(grasp: &Grasp, report: &FilterReport) -> Result<(), Failure> {
    let contacts = &grasp.contacts;
    if let Some(v) = report.forces.certificate() {
        if verify_force_certificate(contacts, v) != Ok(true) {
            return Err(Failure::KernelCertificate(0));
        }
        if !oracle::force_certificate_holds(contacts, v) {
            return Err(Failure::OracleCertificate(0));
        }
    }
    for (k, span) in report.torques.iter().enumerate() {
        let Some(v) = span.certificate() else {
            continue;
        };
        let origin = contacts[k].position;
        if verify_torque_certificate(contacts, origin, v) != Ok(true) {
            return Err(Failure::KernelCertificate(k + 1));
        }
        if !oracle::torque_certificate_holds(contacts, origin, v) {
            return Err(Failure::OracleCertificate(k + 1));
        }
    }
    Ok(())
}

/// Every entry point must refuse a `bad.txt` grasp.
pub fn check_bad(values: &[u32; 28]) -> Result<(), Failure> {
    let grasp = grasp_from_bits(values);
    let c = &grasp.contacts;
    if filter(&grasp).is_ok() {
        return Err(Failure::Accepted("filter"));
    }
    if filter_report(&grasp).is_ok() {
        return Err(Failure::Accepted("filter_report"));
    }
    if forces_span(c).is_ok() {
        return Err(Failure::Accepted("forces_span"));
    }
    if torques_span(c, Vec3::ZERO).is_ok() {
        return Err(Failure::Accepted("torques_span"));
    }
    if verify_force_certificate(c, Vec3::new(0.0, 0.0, 1.0)).is_ok() {
        return Err(Failure::Accepted("verify_force_certificate"));
    }
    if verify_torque_certificate(c, Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0)).is_ok() {
        return Err(Failure::Accepted("verify_torque_certificate"));
    }
    if force_closure(&grasp).is_ok() {
        return Err(Failure::Accepted("force_closure"));
    }
    let certificate =
        graspspan::WrenchCertificate::new(Vec3::new(0.0, 0.0, 1.0), Vec3::ZERO, Vec3::ZERO);
    if verify_wrench_certificate(&grasp, &certificate).is_ok() {
        return Err(Failure::Accepted("verify_wrench_certificate"));
    }
    Ok(())
}
