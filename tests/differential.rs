//! The near-degenerate differential campaign: exactly degenerate
//! grasps (cones tangent to a common plane, touching cone pairs, antiparallel
//! normals, coplanar contacts, a contact on the line of another cone's axis,
//! a contact on the fan/plane edge of another cone, collinear contacts) are
//! perturbed by a relative 1e-2 down to 1e-7 (and 0: the degenerate grasp
//! itself, rounded to f32), moved by a random rigid motion and scaling, and
//! every answer of the force test, the four filter torque tests and the
//! complete force-closure test is compared with the independent f64 LP
//! oracle of `graspspan_testkit` (bracketing pyramids, 1e-3 rad band). Outside
//! the band every answer must match; every rejection's certificate must
//! pass the exact check; the rate of "spans" / "force closure" answers
//! inside the band (the conservative side) is recorded.
//!
//! Default: a bounded slice (a few thousand grasps per test, seconds in
//! `--release`). `GRASPSPAN_CAMPAIGN=1` runs 10^6 grasps per test;
//! `GRASPSPAN_CAMPAIGN=<n>` (n > 1) runs n. `GRASPSPAN_THREADS=<t>` splits
//! the work over t threads (default 1: the CI machine is shared).

use graspspan::{filter_report, force_closure, forces_span, Closure, Contact, Grasp, Vec3};
use graspspan_testkit::margin::{self, Magnitude};
use graspspan_testkit::oracle::{dot3, norm3, sub3, unit3};
use graspspan_testkit::*;
use rand::Rng;

/// Perturbation levels (relative); 0 is the degenerate grasp itself.
const LEVELS: [f64; 7] = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 0.0];

/// A contact in f64, before perturbation and rounding.
#[derive(Clone, Copy, Debug)]
struct C64 {
    p: [f64; 3],
    n: [f64; 3],
    mu: f64,
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    a.map(|x| x * s)
}

/// A unit vector orthogonal to unit `n`, in a random direction.
fn orthogonal<R: Rng>(rng: &mut R, n: [f64; 3]) -> [f64; 3] {
    loop {
        let r = gen::random_unit(rng);
        let t = sub3(r, scale(n, dot3(r, n)));
        let tn = norm3(t);
        if tn > 1e-3 {
            return scale(t, 1.0 / tn);
        }
    }
}

fn friction<R: Rng>(rng: &mut R) -> f64 {
    match rng.gen_range(0..10) {
        0 => 0.0,
        1 => rng.gen_range(2.0..30.0),
        _ => rng.gen_range(0.05..1.0),
    }
}

/// Contact on the unit sphere at `-n` with inward normal `n`.
fn on_sphere(n: [f64; 3], mu: f64) -> C64 {
    C64 {
        p: scale(n, -1.0),
        n,
        mu,
    }
}

/// Cones tangent to the plane z = 0 from above (axis elevation = half-angle):
/// the forces lie in z >= 0 exactly, the boundary of the force test. With
/// opposite azimuths two cones touch along a common line.
fn tangent_force<R: Rng>(rng: &mut R) -> [C64; 4] {
    let paired = rng.gen_bool(0.5);
    let base = rng.gen_range(0.0..std::f64::consts::TAU);
    std::array::from_fn(|i| {
        let mu = rng.gen_range(0.05..1.2);
        let theta = f64::atan(mu);
        // Some cones strictly inside the half-space: still the boundary.
        let elevation = if rng.gen_bool(0.75) {
            theta
        } else {
            rng.gen_range(theta..std::f64::consts::FRAC_PI_2)
        };
        let azimuth = if paired {
            base + std::f64::consts::PI * (i % 2) as f64 + 0.3 * (i / 2) as f64
        } else {
            rng.gen_range(0.0..std::f64::consts::TAU)
        };
        let (s, c) = elevation.sin_cos();
        on_sphere([c * azimuth.cos(), c * azimuth.sin(), s], mu)
    })
}

/// Two contacts pressing against each other along one line (antiparallel
/// normals, positions on their common axis or offset from it), two more on
/// the sphere.
fn antiparallel<R: Rng>(rng: &mut R) -> [C64; 4] {
    let u = gen::random_unit(rng);
    let offset = if rng.gen_bool(0.5) {
        [0.0; 3]
    } else {
        scale(orthogonal(rng, u), rng.gen_range(0.0..0.5))
    };
    let mut c = [0, 1, 2, 3].map(|_| on_sphere(gen::random_unit(rng), friction(rng)));
    c[0] = C64 {
        p: add(scale(u, -1.0), offset),
        n: u,
        mu: friction(rng),
    };
    c[1] = C64 {
        p: u,
        n: scale(u, -1.0),
        mu: friction(rng),
    };
    if rng.gen_bool(0.3) {
        // A second antiparallel pair.
        let w = orthogonal(rng, u);
        c[2] = on_sphere(w, friction(rng));
        c[3] = on_sphere(scale(w, -1.0), friction(rng));
    }
    c
}

/// Four positions on a circle in z = 0; normals toward its centre, tilted
/// out of the plane (or exactly in it).
fn coplanar<R: Rng>(rng: &mut R) -> [C64; 4] {
    let flat = rng.gen_bool(0.3);
    std::array::from_fn(|_| {
        let a = rng.gen_range(0.0..std::f64::consts::TAU);
        let p = [a.cos(), a.sin(), 0.0];
        let tilt: f64 = if flat { 0.0 } else { rng.gen_range(-0.6..0.6) };
        let n = [-p[0] * tilt.cos(), -p[1] * tilt.cos(), tilt.sin()];
        C64 {
            p,
            n,
            mu: friction(rng),
        }
    })
}

/// Contacts on the sphere, then contact `j` moved onto the line
/// `p_i + t·g` with `g` the axis of cone `i` (torque set of `i` about `p_j`
/// a whole plane) or, with `edge`, a boundary generator of cone `i` (the
/// fan/plane edge).
fn on_line_of_cone<R: Rng>(rng: &mut R, edge: bool) -> [C64; 4] {
    let mut c = [0, 1, 2, 3].map(|_| {
        let d = gen::random_unit(rng);
        let n = gen::perturbed(rng, scale(d, -1.0), 0.5);
        C64 {
            p: d,
            n,
            mu: friction(rng),
        }
    });
    let i = rng.gen_range(0..4);
    let j = (i + rng.gen_range(1..4)) % 4;
    let ci = c[i];
    let g = if edge {
        let theta = ci.mu.atan();
        let e = orthogonal(rng, ci.n);
        add(scale(ci.n, theta.cos()), scale(e, theta.sin()))
    } else {
        ci.n
    };
    c[j].p = add(ci.p, scale(g, rng.gen_range(0.3..2.0)));
    c
}

/// All four positions on one line (torques about a contact never span),
/// normals across it.
fn collinear<R: Rng>(rng: &mut R) -> [C64; 4] {
    let u = gen::random_unit(rng);
    std::array::from_fn(|_| {
        let n = orthogonal(rng, u);
        let n = add(n, scale(u, rng.gen_range(-0.3..0.3)));
        C64 {
            p: scale(u, rng.gen_range(-1.0..1.0)),
            n,
            mu: friction(rng),
        }
    })
}

/// The degenerate families, by name.
const FAMILIES: [&str; 7] = [
    "tangent-force",
    "antiparallel",
    "coplanar",
    "on-axis-line",
    "fan-plane-edge",
    "collinear",
    "tangent-force/scaled",
];

fn family<R: Rng>(rng: &mut R, f: usize) -> [C64; 4] {
    match f {
        0 | 6 => tangent_force(rng),
        1 => antiparallel(rng),
        2 => coplanar(rng),
        3 => on_line_of_cone(rng, false),
        4 => on_line_of_cone(rng, true),
        _ => collinear(rng),
    }
}

use graspspan_testkit::motion::random_rotation as rotation;

fn apply(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [dot3(m[0], v), dot3(m[1], v), dot3(m[2], v)]
}

/// Perturbs every field by relative `eps` (positions on the grasp's unit
/// scale, normals componentwise, mu relatively), then applies a random
/// rotation, scaling and translation, and rounds to f32. Family 6 also uses
/// extreme scales (1e-3, 1e3) and normals of random length.
fn realise<R: Rng>(rng: &mut R, c: [C64; 4], eps: f64, f: usize) -> Grasp {
    let rot = rotation(rng);
    let s = if f == 6 {
        10f64.powf(rng.gen_range(-3.0..3.0))
    } else {
        10f64.powf(rng.gen_range(-1.0..1.0))
    };
    let t = [0, 1, 2].map(|_| rng.gen_range(-3.0..3.0));
    let jitter = |rng: &mut R| [0, 1, 2].map(|_| eps * rng.gen_range(-1.0..1.0));
    let contacts = c.map(|k| {
        let p = add(k.p, jitter(rng));
        let n = add(unit3(k.n), jitter(rng));
        let mu = k.mu * (1.0 + eps * rng.gen_range(-1.0..1.0));
        let p = add(scale(apply(&rot, p), s), t);
        let length = if f == 6 {
            10f64.powf(rng.gen_range(-3.0..3.0))
        } else {
            1.0
        };
        let n = scale(apply(&rot, n), length);
        Contact::new(gen::v32(p), gen::v32(n), mu as f32)
    });
    Grasp::new(contacts)
}

/// Tallies of one perturbation level.
#[derive(Clone, Copy, Default, Debug)]
struct Tally {
    questions: u64,
    yes: u64,
    no: u64,
    band: u64,
    /// "Spans" / "force closure" answered inside the band.
    band_spans: u64,
    disagreements: u64,
    /// Disagreements where the kernel rejected, its certificate passes the
    /// published exact check (1e-5 slack), and the oracle says Yes: the
    /// slack, not the angle band, admitted the rejection.
    slack_only: u64,
    /// Disagreements where the kernel said spans / force closure and the
    /// oracle says No (completeness, not soundness).
    missed: u64,
    bad_certificates: u64,
    /// Exact relative violations of the slack-only certificates, in
    /// half-decade buckets (see [`VIOLATION_EDGES`]).
    slack_violations: [u64; VIOLATION_EDGES.len() + 1],
    /// Largest exact relative violation of a slack-only certificate.
    worst_violation: f64,
    /// Slack-only rejections inside the magnitude band, found by the
    /// oracle's independent search (`graspspan_testkit::margin`).
    magnitude_band: u64,
    /// Slack-only rejections the search did not place in the magnitude
    /// band but whose own certificate proves it (exact violation <= σ).
    witness_only: u64,
    /// Slack-only rejections outside both bands (failures).
    outside_both: u64,
    /// Certificates (any truth) whose exact violation exceeds σ: the
    /// kernel's own check was wrong by more than its rounding bound
    /// (failures).
    over_kernel_slack: u64,
    /// "Force closure" answers whose witness passed the exact integer
    /// check (`graspspan_testkit::exact`).
    witnessed: u64,
    /// "Undecided" answers inside the angle band.
    band_undecided: u64,
    /// "Undecided" answers outside it (failures).
    undecided_outside: u64,
}

/// Bucket edges of the violation histogram: below 1e-9, then half decades
/// up to the published slack.
const VIOLATION_EDGES: [f64; 9] = [
    1e-9, 3.16e-9, 1e-8, 3.16e-8, 1e-7, 3.16e-7, 1e-6, 3.16e-6, 1e-5,
];

fn violation_bucket(v: f64) -> usize {
    VIOLATION_EDGES.iter().take_while(|&&e| v >= e).count()
}

impl Tally {
    fn add(&mut self, o: &Tally) {
        graspspan_testkit::add_counts!(self, o;
            questions, yes, no, band, band_spans, disagreements, slack_only, missed,
            bad_certificates, magnitude_band, witness_only, outside_both, over_kernel_slack,
            witnessed, band_undecided, undecided_outside);
        for (a, b) in self.slack_violations.iter_mut().zip(&o.slack_violations) {
            *a += b;
        }
        self.worst_violation = self.worst_violation.max(o.worst_violation);
    }

    /// Tallies one answer and says whether it is acceptable: outside the
    /// angle band it must match the oracle, except for a rejection that the
    /// independent magnitude search (`graspspan_testkit::margin`) places inside the
    /// magnitude band σ (an exact certificate with relative slack σ exists
    /// on the true cones); every certificate must pass the published exact
    /// check and stay within σ.
    fn judge(
        &mut self,
        truth: Truth,
        spans: bool,
        certificate_ok: bool,
        violation: Option<f64>,
        magnitude: impl FnOnce() -> Magnitude,
    ) -> bool {
        self.count(truth);
        self.band_spans += (truth == Truth::Band && spans) as u64;
        let agrees = truth.accepts(spans);
        self.disagreements += !agrees as u64;
        self.missed += (!agrees && spans) as u64;
        self.bad_certificates += !certificate_ok as u64;
        let within_sigma = spans || violation.is_some_and(|v| v <= magnitude_band());
        self.over_kernel_slack += !within_sigma as u64;
        let slack_only = !agrees && !spans && certificate_ok;
        let mut excused = false;
        if slack_only {
            self.slack_only += 1;
            let v = violation.unwrap_or(f64::INFINITY);
            self.slack_violations[violation_bucket(v)] += 1;
            self.worst_violation = self.worst_violation.max(v);
            if matches!(magnitude(), Magnitude::Within(_)) {
                self.magnitude_band += 1;
                excused = true;
            } else if within_sigma {
                // The kernel's own certificate is within σ, but the
                // independent search found none: not excused (the search
                // decides).
                self.witness_only += 1;
            } else {
                self.outside_both += 1;
            }
        }
        certificate_ok && within_sigma && (agrees || excused)
    }

    fn count(&mut self, truth: Truth) {
        self.questions += 1;
        match truth {
            Truth::Yes => self.yes += 1,
            Truth::No => self.no += 1,
            Truth::Band => self.band += 1,
        }
    }

    /// Tallies an "undecided" answer: acceptable only inside the angle band.
    fn undecided(&mut self, truth: Truth) -> bool {
        self.count(truth);
        let inside = truth == Truth::Band;
        self.band_undecided += inside as u64;
        self.undecided_outside += !inside as u64;
        inside
    }
}

/// σ of the magnitude band as VERIFICATION.md publishes it: the kernel
/// accepts its certificates with relative slack 5e-6 in f32, whose rounding
/// is below 1.2e-6 (20 half-ulps of a unit quantity), so no "no" needs
/// more than 6.2e-6. Written here, not read from the library, so that a
/// change of the library's constants fails this test.
fn magnitude_band() -> f64 {
    6.2e-6
}

/// Which question a campaign asks.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Test {
    Force,
    Torque,
    Closure,
}

/// Result of one campaign: tallies per level, failures (first 20).
#[derive(Default)]
struct Outcome {
    levels: [Tally; LEVELS.len()],
    grasps: u64,
    failures: Vec<String>,
}

impl Outcome {
    fn merge(&mut self, o: Outcome) {
        for (a, b) in self.levels.iter_mut().zip(&o.levels) {
            a.add(b);
        }
        self.grasps += o.grasps;
        for f in o.failures {
            if self.failures.len() < 20 {
                self.failures.push(f);
            }
        }
    }
}

/// Asks `test` on one grasp and judges every answer.
fn ask(
    test: Test,
    oracle: &Oracle,
    g: &Grasp,
    context: &str,
    tally: &mut Tally,
    failures: &mut Vec<String>,
) {
    let mut fail = |what: String| {
        if failures.len() < 20 {
            failures.push(format!("{context}: {what}\n{}", describe(g)));
        }
    };
    let c = &g.contacts;
    match test {
        Test::Force => {
            let report = filter_report(g).expect("valid grasp refused");
            // The filter tries cheap certificates first, so its certificate
            // may differ from the stand-alone test's; the verdict may not,
            // and both certificates must hold.
            let direct = forces_span(c).expect("valid contacts refused");
            let direct_ok = direct
                .certificate()
                .is_none_or(|v| force_certificate_ok(c, v));
            if direct.spans() != report.forces.spans() || !direct_ok {
                fail(format!(
                    "forces_span {direct:?} (certificate ok {direct_ok}) vs filter_report {:?}",
                    report.forces
                ));
            }
            let span = report.forces;
            let ok = span
                .certificate()
                .is_none_or(|v| force_certificate_ok(c, v));
            let violation = span
                .certificate()
                .and_then(|v| check::force_violation(c, oracle::v64(v)));
            let truth = oracle.force_truth(c);
            let magnitude = || margin::force_magnitude(c, magnitude_band());
            if !tally.judge(truth, span.spans(), ok, violation, magnitude) {
                fail(format!(
                    "force: oracle {truth:?}, kernel {span:?}, certificate ok {ok}"
                ));
            }
        }
        Test::Torque => {
            let report = filter_report(g).expect("valid grasp refused");
            for (k, span) in report.torques.iter().enumerate() {
                let o = c[k].position;
                let ok = span
                    .certificate()
                    .is_none_or(|v| torque_certificate_ok(c, o, v));
                let violation = span
                    .certificate()
                    .and_then(|v| check::torque_violation(c, oracle::v64(o), oracle::v64(v)));
                let truth = oracle.torque_truth(c, o);
                let magnitude = || margin::torque_magnitude(c, oracle::v64(o), magnitude_band());
                if !tally.judge(truth, span.spans(), ok, violation, magnitude) {
                    fail(format!(
                        "torque about contact {k}: oracle {truth:?}, kernel {span:?}, certificate ok {ok}"
                    ));
                }
            }
        }
        Test::Closure => {
            let answer = force_closure(g).expect("valid grasp refused");
            let truth = oracle.closure_truth(g);
            match answer {
                Closure::Undecided => {
                    if !tally.undecided(truth) {
                        fail(format!(
                            "closure: oracle {truth:?}, kernel undecided outside the band"
                        ));
                    }
                }
                Closure::ForceClosure { witness } => {
                    let exact = graspspan_testkit::exact::witness_proves_closure(g, &witness);
                    tally.witnessed += exact as u64;
                    let judged = tally.judge(truth, true, exact, None, || Magnitude::Outside);
                    if !judged {
                        fail(format!(
                            "closure: oracle {truth:?}, kernel force closure, witness exact {exact}"
                        ));
                    }
                }
                Closure::NotForceClosure { certificate: w } => {
                    let ok = wrench_certificate_ok(c, w.origin, w.force, w.torque);
                    let v = oracle::v64;
                    let violation =
                        check::wrench_violation(c, v(w.origin), v(w.force), v(w.torque));
                    let magnitude = || margin::closure_magnitude(g, magnitude_band());
                    if !tally.judge(truth, false, ok, violation, magnitude) {
                        fail(format!(
                            "closure: oracle {truth:?}, kernel {answer:?}, certificate ok {ok}"
                        ));
                    }
                }
            }
        }
    }
}

/// Runs `grasps` near-degenerate grasps from `seed` (levels and families
/// cycle so every slice covers all of them).
fn run_slice(test: Test, seed: u64, grasps: u64) -> Outcome {
    let oracle = Oracle::default();
    let mut rng = rng(seed);
    let mut out = Outcome::default();
    for i in 0..grasps {
        let level = (i as usize) % LEVELS.len();
        let f = (i as usize / LEVELS.len()) % FAMILIES.len();
        let base = family(&mut rng, f);
        let g = realise(&mut rng, base, LEVELS[level], f);
        let context = format!("{} at {:.0e}", FAMILIES[f], LEVELS[level]);
        ask(
            test,
            &oracle,
            &g,
            &context,
            &mut out.levels[level],
            &mut out.failures,
        );
        out.grasps += 1;
    }
    out
}

fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name).ok().and_then(|s| s.trim().parse().ok())
}

/// Grasps per test: the bounded slice, or the campaign size.
fn grasps_for(slice: u64) -> u64 {
    match env_u64("GRASPSPAN_CAMPAIGN") {
        Some(1) => 1_000_000,
        Some(n) if n > 1 => n,
        _ => slice,
    }
}

fn campaign(test: Test, seed: u64, slice: u64) {
    let total = grasps_for(slice);
    let threads = env_u64("GRASPSPAN_THREADS").unwrap_or(1).clamp(1, 64);
    let started = std::time::Instant::now();
    let mut outcome = Outcome::default();
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let share = total / threads + u64::from(t < total % threads);
                s.spawn(move || run_slice(test, seed.wrapping_add(t * 0x9E37_79B9), share))
            })
            .collect();
        for h in handles {
            outcome.merge(h.join().expect("campaign thread panicked"));
        }
    });
    let mut all = Tally::default();
    println!(
        "{test:?}: {} grasps, {:.1} s, {threads} thread(s)",
        outcome.grasps,
        started.elapsed().as_secs_f64()
    );
    println!("  level   questions      yes       no     band  band-spans  disagree  slack-only  missed  bad-cert");
    for (eps, t) in LEVELS.iter().zip(&outcome.levels) {
        all.add(t);
        println!(
            "  {eps:7.0e} {:9} {:8} {:8} {:8} {:11} {:9} {:11} {:7} {:9}",
            t.questions,
            t.yes,
            t.no,
            t.band,
            t.band_spans,
            t.disagreements,
            t.slack_only,
            t.missed,
            t.bad_certificates
        );
    }
    println!("  exact relative violation of slack-only certificates (bucket lower edges: 0 {VIOLATION_EDGES:?}), worst");
    for (eps, t) in LEVELS.iter().zip(&outcome.levels) {
        println!(
            "  {eps:7.0e} {:?} worst {:.3e}",
            t.slack_violations, t.worst_violation
        );
    }
    println!("  slack-only split (sigma = {:.3e}): level  magnitude-band  witness-only  outside-both; certificates over sigma", magnitude_band());
    for (eps, t) in LEVELS.iter().zip(&outcome.levels) {
        println!(
            "  {eps:7.0e} {:9} {:9} {:9}   {}",
            t.magnitude_band, t.witness_only, t.outside_both, t.over_kernel_slack
        );
    }
    println!(
        "  all     {:9} {:8} {:8} {:8} {:11} {:9} {:11} {:7} {:9}   uncertain rate {:.4}%",
        all.questions,
        all.yes,
        all.no,
        all.band,
        all.band_spans,
        all.disagreements,
        all.slack_only,
        all.missed,
        all.bad_certificates,
        100.0 * all.band_spans as f64 / all.questions.max(1) as f64
    );
    if test == Test::Closure {
        println!(
            "  force closure witnessed exactly: {}; undecided: {} inside the band ({:.4}% of all questions), {} outside it",
            all.witnessed,
            all.band_undecided,
            100.0 * all.band_undecided as f64 / all.questions.max(1) as f64,
            all.undecided_outside
        );
    }
    assert!(
        outcome.failures.is_empty(),
        "{test:?}: {} disagreements ({} slack-only: {} outside both bands; {} missed), {} bad certificates, {} certificates over sigma; first failures:\n{}",
        all.disagreements,
        all.slack_only,
        all.outside_both,
        all.missed,
        all.bad_certificates,
        all.over_kernel_slack,
        outcome.failures.join("\n")
    );
    // The campaign must actually reach both sides of every boundary, and
    // the band (a tenth of a percent of the questions or more in every
    // slice seen), and, for the complete test, prove force closure.
    let minimum = (all.questions / 1000).max(1);
    assert!(
        all.yes >= minimum && all.no >= minimum && all.band >= minimum,
        "{test:?}: campaign misses a side or the band: {all:?}"
    );
    if test == Test::Closure {
        assert!(
            all.witnessed >= minimum,
            "{test:?}: too few witnesses: {all:?}"
        );
    }
}

#[test]
fn force_test_near_degenerate() {
    campaign(Test::Force, 0x8F0_0001, 50_000);
}

#[test]
fn torque_tests_near_degenerate() {
    campaign(Test::Torque, 0x8F0_0002, 20_000);
}

#[test]
fn closure_test_near_degenerate() {
    campaign(Test::Closure, 0x8F0_0003, 10_000);
}

/// The generators themselves: at level 0 each family is exactly on its
/// boundary, so the oracle must see band answers there (otherwise the
/// campaign would not be near-degenerate at all).
#[test]
fn degenerate_families_sit_on_a_boundary() {
    let oracle = Oracle::default();
    let mut rng = rng(0x8F0_0004);
    let mut band = [0u32; FAMILIES.len()];
    for (f, b) in band.iter_mut().enumerate() {
        for _ in 0..30 {
            let base = family(&mut rng, f);
            let g = realise(&mut rng, base, 0.0, f);
            let truths = oracle.filter_truths(&g);
            *b += truths.contains(&Truth::Band) as u32;
        }
    }
    println!("grasps with a band question at level 0, per family: {band:?}");
    // Force-tangent, fan-plane-edge and collinear grasps are degenerate by
    // construction for some filter question.
    for f in [0, 4, 6] {
        assert!(band[f] > 0, "{}: no boundary case at level 0", FAMILIES[f]);
    }
}

/// The contract answers any finite positions, also where their
/// differences overflow f32 (input fuzz/regressions/filter/
/// lever-overflow-early-exit): the early-exit `filter` never forms the
/// overflowing lever and answers `Ok(false)`; `filter_report` and
/// `force_closure` form it and must answer too (a lever is taken from
/// halved positions, as the closure's centroid is).
#[test]
fn finite_positions_whose_differences_overflow_are_answered() {
    let words: [u32; 28] = [
        0x3f800000, 0x003f8000, 0xff3f0000, 0x00ff7fff, 0x003f8000, 0x00000300, 0x3f008000,
        0x3f000000, 0xbf808000, 0xbf800000, 0xbf800000, 0x3f800200, 0x3f800000, 0x3f000000,
        0xff7fffff, 0x80004100, 0x8000003f, 0x800000bf, 0x8000003f, 0x800000bf, 0x0000003f,
        0x75757575, 0x75757575, 0x75757575, 0x75757575, 0x75757575, 0x75757575, 0x75757575,
    ];
    let f = words.map(f32::from_bits);
    let g = graspspan_testkit::grasp_of(&f);
    assert!(f.iter().all(|x| x.is_finite()), "every field is finite");
    assert_eq!(graspspan::filter(&g), Ok(false));
    let report = filter_report(&g);
    let closure = force_closure(&g);
    assert!(
        report.is_ok() && closure.is_ok(),
        "finite grasp refused: filter_report {report:?}, force_closure {closure:?}"
    );
}

/// The regular tetrahedron grasp with contact 2 moved to x = -f32::MAX
/// (input fuzz/regressions/force_closure/verifier-overflow-huge-position):
/// the answer "not force closure" carries a certificate that passes the
/// exact check, and the library's own `verify_wrench_certificate` must
/// accept it although f32 products on the huge lever would overflow.
#[test]
fn huge_position_certificate_passes_the_library_verifier() {
    let p = [
        Vec3::new(1.0, 1.0, 1.0),
        Vec3::new(1.0, -1.0, -1.0),
        Vec3::new(-f32::MAX, 1.0, -1.0),
        Vec3::new(-1.0, -1.0, 1.0),
    ];
    let n = [
        Vec3::new(-1.0, -1.0, -1.0),
        Vec3::new(-1.0, 1.0, 1.0),
        Vec3::new(1.0, -1.0, 1.0),
        Vec3::new(1.0, 1.0, -1.0),
    ];
    let g = Grasp::new([0, 1, 2, 3].map(|i| Contact::new(p[i], n[i], 0.5)));
    let answer = force_closure(&g).expect("finite grasp");
    let c = answer.certificate().expect("not force closure");
    assert!(wrench_certificate_ok(
        &g.contacts,
        c.origin,
        c.force,
        c.torque
    ));
    assert_eq!(
        graspspan::verify_wrench_certificate(&g, &c),
        Ok(true),
        "{c:?}"
    );
}

/// Positions and normals around 1e-38 (subnormal and tiny normal values;
/// input fuzz/regressions/force_closure/invalid-wrench-certificate-subnormal):
/// any "not force closure" must carry a certificate that passes the exact
/// check, although an f32 check of GJK separations loses such levers to
/// underflow.
#[test]
fn subnormal_grasp_gets_a_valid_wrench_certificate() {
    let g = grasp_of_hex(
        "00bf0000 013f8000 00bf8000 003f8000 00bf8000 003f8000 00003100 0000bf80 0000bf20 00003f80 00003f80 00003f00 003f8080 3f808000 80000000 00000000 80000000 3f000000 3f800000 bf800000 3f800000 003f0000 00bf8000 00bf8000 24bf8000 80000000 8000003f 000000bf",
    );
    let answer = force_closure(&g).expect("valid grasp");
    if let Some(w) = answer.certificate() {
        assert!(
            wrench_certificate_ok(&g.contacts, w.origin, w.force, w.torque),
            "invalid certificate {w:?}; oracle {:?}",
            Oracle::default().closure_truth(&g)
        );
    }
}

/// Wildly mixed scales (positions 1e-34..2e36, mu ~2.7e21; input
/// fuzz/regressions/force_closure_gjk/baseline-closure-exact-rejects, after
/// its 5 control bytes): if the 32-facet baseline says force closure
/// (inscribed pyramids: that implies force closure), `force_closure` must
/// not reject.
#[test]
fn baseline_closure_is_never_rejected_by_the_exact_test() {
    let g = grasp_of_hex(
        "3f170a9b c589c205 3591903e a45fcc3f 934753bf 089110be 6313a0bf a44fc03e 89bbccbd 75b4c7be 3264b93f f09f383e d8140abe 6313a0bf 25ebce3e 26d226bf c9c3123f c81ff2be 0f41e23e 07bbe1bf 6313a03f 7bbd753e 2d2881bf 87fd11be bc1bf13d b797aa3f 82a5d43e 6313a03e",
    );
    let baseline = graspspan::force_closure_gjk(&g, 32).expect("valid grasp");
    let exact = force_closure(&g).expect("valid grasp");
    let certificate_ok = exact
        .certificate()
        .map(|w| wrench_certificate_ok(&g.contacts, w.origin, w.force, w.torque));
    assert!(
        !baseline.is_force_closure() || exact.is_force_closure(),
        "baseline: force closure; exact: {exact:?} (certificate passes the exact check: \
         {certificate_ok:?}); oracle {:?}",
        Oracle::default().closure_truth(&g)
    );
}
