//! The published certificate verifiers (`verify_force_certificate`,
//! `verify_torque_certificate`, `verify_wrench_certificate`) hold exactly
//! the published inequality with exactly the published slack
//! `CERTIFICATE_SLACK` = 1e-5: neither looser nor tighter.
//!
//! Valid certificates come from the kernel's rejections of random grasps
//! (`filter_report`, `force_closure`) and from hand-derived grasps whose
//! boundary has a closed form. Each is then moved along a path (a rotation
//! out of the dual cones, in a random direction or away from the binding
//! contact) to points where the exact f64 check (`graspspan_testkit::check`:
//! every product of two f32 values is exact in f64) measures a chosen
//! relative violation `V` of the dual-cone inequality, and each point,
//! rounded to f32 and measured again, must get the verdict its measure
//! demands:
//! - `V > CERTIFICATE_SLACK + ROUNDING`: refused (`Ok(false)`);
//! - `V < CERTIFICATE_SLACK − ROUNDING`: accepted (`Ok(true)`);
//! - in between: the verifier's own f32 rounding decides; not judged.
//!
//! `ROUNDING` = 20 half-ulps of the check's scale (`20·2^-24 ≈ 1.19e-6`),
//! the library's stated bound on the rounding of one f32 certificate check
//! relative to `|v|`, `|v|·|r|` or `|force| + |torque|·|r|`
//! (`KERNEL_ROUNDING` in src/certificate.rs): the normalised axis, the sine
//! of the half-angle, the dot and cross products and the norm each round by
//! a few half-ulps of that scale, and nothing else in the check is inexact.
//! The levels probed sit 1.5e-6 and more from the slack on either side, so
//! a verifier with any slack outside [0.85e-5, 1.15e-5] fails here.
//!
//! Zero, NaN, infinite and negated certificates are refused, and scaling a
//! certificate by an exact power of two changes no verdict. Each test
//! asserts how many mutations of each kind it judged.

use graspspan::{
    filter_report, force_closure, verify_force_certificate, verify_torque_certificate,
    verify_wrench_certificate, Contact, Error, Grasp, Vec3, WrenchCertificate, CERTIFICATE_SLACK,
};
use graspspan_testkit as kit;
use graspspan_testkit::check::{force_violation, torque_violation, wrench_violation, SLACK};
use graspspan_testkit::gen::{box_grasp, mixed_mu_grasp, random_unit, sphere_grasp, wild_grasp};
use graspspan_testkit::oracle::v64;
use graspspan_testkit::rng;
use rand::Rng;

/// Bound on the verifiers' f32 rounding, relative to the check's scale
/// (module docs).
const ROUNDING: f64 = 20.0 / (1u64 << 24) as f64;

/// Relative violations the mutations aim at, as multiples of the slack:
/// strictly inside, inside the slack, within the rounding bound of it (not
/// judged, but measured), just past it, far past it.
const LEVELS: [f64; 18] = [
    -2.0, -0.5, 0.2, 0.5, 0.75, 0.85, 0.9, 0.97, 0.995, 1.005, 1.03, 1.1, 1.15, 1.25, 1.5, 2.0,
    10.0, 1e3,
];

/// What a mutated certificate is, by the exact measure of its violation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    /// `V <= 0`: the strict inequality holds.
    Strict,
    /// `0 < V < SLACK − ROUNDING`: violated, but within the slack.
    WithinSlack,
    /// `SLACK + ROUNDING < V < 2·SLACK`: just past the slack.
    JustPast,
    /// `V >= 2·SLACK`.
    FarPast,
    /// Within `ROUNDING` of the slack: not judged.
    Band,
}

impl Kind {
    fn of(v: f64) -> Kind {
        if v <= 0.0 {
            Kind::Strict
        } else if v < SLACK - ROUNDING {
            Kind::WithinSlack
        } else if v <= SLACK + ROUNDING {
            Kind::Band
        } else if v < 2.0 * SLACK {
            Kind::JustPast
        } else {
            Kind::FarPast
        }
    }

    /// The verdict the published check demands, if the rounding cannot
    /// decide it.
    fn demands(self) -> Option<bool> {
        match self {
            Kind::Strict | Kind::WithinSlack => Some(true),
            Kind::JustPast | Kind::FarPast => Some(false),
            Kind::Band => None,
        }
    }
}

/// Counts of the mutations judged, per kind.
#[derive(Default, Debug)]
struct Tally {
    certificates: usize,
    strict: usize,
    within_slack: usize,
    just_past: usize,
    far_past: usize,
    band: usize,
    negated_refused: usize,
    zero: usize,
    non_finite: usize,
    scaled: usize,
    /// The largest `|V − SLACK|` of a band point whose verdict differs from
    /// the exact one: the verifier's rounding as observed.
    band_disagreement: f64,
    /// Wrong verdicts (the first few described in `failures`).
    wrong: usize,
    failures: Vec<String>,
}

impl Tally {
    fn count(&mut self, kind: Kind) {
        match kind {
            Kind::Strict => self.strict += 1,
            Kind::WithinSlack => self.within_slack += 1,
            Kind::JustPast => self.just_past += 1,
            Kind::FarPast => self.far_past += 1,
            Kind::Band => self.band += 1,
        }
    }

    fn fail(&mut self, msg: String) {
        self.wrong += 1;
        if self.failures.len() < 5 {
            self.failures.push(msg);
        }
    }

    /// Asserts no failure and at least `min` mutations of each judged kind
    /// (`min_negated` negations refused).
    fn assert_exercised(&self, what: &str, min: usize, min_negated: usize) {
        eprintln!(
            "{what}: {} certificates; mutations strict {}, within the slack {}, \
             band {}, just past {}, far past {}; negations refused {}; zero {}, \
             non-finite {}, scaled {}; largest band distance to the slack with \
             a verdict other than the exact one {:.2e}",
            self.certificates,
            self.strict,
            self.within_slack,
            self.band,
            self.just_past,
            self.far_past,
            self.negated_refused,
            self.zero,
            self.non_finite,
            self.scaled,
            self.band_disagreement
        );
        assert!(
            self.wrong == 0,
            "{what}: {} wrong verdicts, the first:\n{}",
            self.wrong,
            self.failures.join("\n")
        );
        for (kind, n) in [
            ("strict", self.strict),
            ("within the slack", self.within_slack),
            ("just past the slack", self.just_past),
            ("far past the slack", self.far_past),
            ("scaled by 2^k", self.scaled),
        ] {
            assert!(n >= min, "{what}: only {n} mutations {kind} (< {min})");
        }
        assert!(
            self.negated_refused >= min_negated,
            "{what}: only {} negations refused (< {min_negated})",
            self.negated_refused
        );
        assert!(
            self.zero >= 2 * self.certificates && self.non_finite >= 9 * self.certificates,
            "{what}: zero {}, non-finite {}",
            self.zero,
            self.non_finite
        );
    }
}

/// One verifier under test, on certificates of `D` f32 components.
struct Subject<'a, const D: usize> {
    /// The exact relative violation (`None` for a zero direction).
    violation: &'a dyn Fn([f64; D]) -> Option<f64>,
    /// The library's verdict.
    verify: &'a dyn Fn([f32; D]) -> Result<bool, Error>,
    /// For failure messages.
    describe: &'a dyn Fn() -> String,
}

fn to_f32<const D: usize>(x: [f64; D]) -> [f32; D] {
    x.map(|a| a as f32)
}

fn to_f64<const D: usize>(x: [f32; D]) -> [f64; D] {
    x.map(f64::from)
}

fn norm<const D: usize>(x: &[f64; D]) -> f64 {
    x.iter().map(|a| a * a).sum::<f64>().sqrt()
}

/// A random unit direction orthogonal to `x` (a rotation of `x` away from
/// itself), in `D` dimensions.
fn orthogonal_direction<const D: usize, R: Rng>(rng: &mut R, x: &[f64; D]) -> [f64; D] {
    let xn = norm(x);
    loop {
        let mut d: [f64; D] = core::array::from_fn(|_| rng.gen_range(-1.0..1.0));
        let along = d.iter().zip(x).map(|(a, b)| a * b).sum::<f64>() / (xn * xn);
        for (a, b) in d.iter_mut().zip(x) {
            *a -= along * b;
        }
        let dn = norm(&d);
        if dn > 1e-3 {
            return d.map(|a| a / dn);
        }
    }
}

impl<const D: usize> Subject<'_, D> {
    /// Tallies a failure unless the verifier answers `Ok(want)` for `c`;
    /// `what` states the case from the verifier's answer.
    fn demand(
        &self,
        t: &mut Tally,
        c: [f32; D],
        want: bool,
        what: impl FnOnce(&Result<bool, Error>) -> String,
    ) {
        let got = (self.verify)(c);
        if got != Ok(want) {
            t.fail(format!("{}\n{}", what(&got), (self.describe)()));
        }
    }

    /// Judges one f32 certificate by its exact measure; returns its kind.
    fn judge(&self, t: &mut Tally, what: &str, c: [f32; D]) -> Option<Kind> {
        let v = (self.violation)(to_f64(c))?;
        let kind = Kind::of(v);
        t.count(kind);
        let got = (self.verify)(c);
        if kind == Kind::Band && got != Ok(v <= SLACK) {
            t.band_disagreement = t.band_disagreement.max((v - SLACK).abs());
        }
        if let Some(want) = kind.demands() {
            if got != Ok(want) {
                t.fail(format!(
                    "{what}: exact violation {v:.4e} ({kind:?}) wants Ok({want}), verifier {got:?}; \
                     certificate {c:?} bits {:x?}\n{}",
                    c.map(f32::to_bits),
                    (self.describe)()
                ));
            }
        }
        Some(kind)
    }

    /// The point of the path `c + s·|c|·d` (s >= 0) where the exact
    /// violation crosses `level`, rounded to f32, if the path reaches it.
    fn crossing(&self, c: &[f64; D], d: &[f64; D], level: f64) -> Option<[f32; D]> {
        let scale = norm(c);
        let at = |s: f64| -> [f64; D] { core::array::from_fn(|i| c[i] + s * scale * d[i]) };
        let phi = |s: f64| (self.violation)(at(s));
        if phi(0.0)? >= level {
            return None;
        }
        // Grow the step until the path is past the level (a rotation by up
        // to ~90°: s = 64 points almost along d).
        let mut hi = 1e-9;
        while phi(hi).is_some_and(|v| v < level) {
            hi *= 2.0;
            if hi > 64.0 {
                return None;
            }
        }
        let mut lo = 0.0;
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            match phi(mid) {
                Some(v) if v < level => lo = mid,
                _ => hi = mid,
            }
        }
        Some(to_f32(at(0.5 * (lo + hi))))
    }

    /// Every mutation of one valid certificate `c`; `away` are extra path
    /// directions (e.g. rotating away from the binding contact).
    fn mutate<R: Rng>(&self, t: &mut Tally, rng: &mut R, c: [f32; D], away: &[[f64; D]]) {
        t.certificates += 1;
        let base = to_f64(c);
        match (self.violation)(base) {
            Some(v) if v <= SLACK - ROUNDING => {}
            other => {
                t.fail(format!(
                    "source certificate {c:?} is not valid by the exact check: {other:?}\n{}",
                    (self.describe)()
                ));
                return;
            }
        }
        self.judge(t, "source", c);
        let mut directions: Vec<[f64; D]> = away.to_vec();
        directions.push(orthogonal_direction(rng, &base));
        directions.push(orthogonal_direction(rng, &base));
        for d in &directions {
            for level in LEVELS {
                if let Some(m) = self.crossing(&base, d, level * SLACK) {
                    if let Some(kind) = self.judge(t, &format!("rotated to {level}·slack"), m) {
                        self.scaled(t, m, kind);
                    }
                }
            }
        }
        // Negated: by the exact measure (a weakly separating certificate,
        // e.g. of frictionless contacts in a plane, may stay valid).
        let negated = c.map(|x| -x);
        if let Some(kind) = self.judge(t, "negated", negated) {
            if kind.demands() == Some(false) {
                t.negated_refused += 1;
            }
        }
        self.degenerate(t, c);
    }

    /// Multiplying by an exact power of two changes no verdict.
    fn scaled(&self, t: &mut Tally, c: [f32; D], kind: Kind) {
        let Some(want) = kind.demands() else {
            return;
        };
        for k in [-60, -7, 9, 60] {
            let s = 2f32.powi(k);
            let m = c.map(|x| x * s);
            if m.iter()
                .zip(&c)
                .any(|(a, b)| f64::from(*a) != f64::from(*b) * f64::from(s))
            {
                continue; // not exact (a component under- or overflowed)
            }
            t.scaled += 1;
            self.demand(t, m, want, |got| {
                format!("scaled by 2^{k}: wants Ok({want}), verifier {got:?}; certificate {c:?}")
            });
        }
    }

    /// Zero, NaN and infinite certificates are refused.
    fn degenerate(&self, t: &mut Tally, c: [f32; D]) {
        let mut cases = vec![("zero", [0.0f32; D]), ("negative zero", [-0.0f32; D])];
        for i in 0..D {
            for (name, x) in [
                ("NaN", f32::NAN),
                ("+inf", f32::INFINITY),
                ("-inf", f32::NEG_INFINITY),
            ] {
                let mut m = c;
                m[i] = x;
                cases.push((name, m));
            }
        }
        for (name, m) in cases {
            if name.ends_with("zero") {
                t.zero += 1;
            } else {
                t.non_finite += 1;
            }
            self.demand(t, m, false, |got| {
                format!("{name} certificate {m:?} not refused: {got:?}")
            });
        }
    }
}

/// The direction rotating `v` away from contact `i`'s axis (orthogonal to
/// `v`), for the contact where `v` is closest to violating.
fn away_from_binding_axis(contacts: &[Contact], v: Vec3) -> Vec<[f64; 3]> {
    let v = v64(v);
    let vn = norm(&v);
    let binding = contacts
        .iter()
        .map(|c| {
            let n = v64(c.normal);
            let n_hat = n.map(|x| x / norm(&n));
            let cos = n_hat.iter().zip(&v).map(|(a, b)| a * b).sum::<f64>() / vn;
            (cos - kit::check::sin_half_angle(c.mu), n_hat)
        })
        .min_by(|a, b| a.0.total_cmp(&b.0));
    let Some((_, n_hat)) = binding else {
        return Vec::new();
    };
    let along = n_hat.iter().zip(&v).map(|(a, b)| a * b).sum::<f64>() / (vn * vn);
    let d: [f64; 3] = core::array::from_fn(|i| -(n_hat[i] - along * v[i]));
    let dn = norm(&d);
    if dn > 1e-9 {
        vec![d.map(|x| x / dn)]
    } else {
        Vec::new()
    }
}

fn vec3(a: [f32; 3]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

fn parts(a: [f32; 6]) -> (Vec3, Vec3) {
    (vec3([a[0], a[1], a[2]]), vec3([a[3], a[4], a[5]]))
}

/// Mutations of the force certificate of `contacts` (if the kernel gave one).
fn mutate_force<R: Rng>(t: &mut Tally, rng: &mut R, contacts: &[Contact], v: Vec3) {
    let violation = |x: [f64; 3]| force_violation(contacts, x);
    let verify = |x: [f32; 3]| verify_force_certificate(contacts, vec3(x));
    let describe = || kit::describe(&pad(contacts));
    let s = Subject {
        violation: &violation,
        verify: &verify,
        describe: &describe,
    };
    s.mutate(
        t,
        rng,
        [v.x, v.y, v.z],
        &away_from_binding_axis(contacts, v),
    );
}

/// Mutations of a torque certificate about `origin`.
fn mutate_torque<R: Rng>(t: &mut Tally, rng: &mut R, contacts: &[Contact], origin: Vec3, v: Vec3) {
    let o = v64(origin);
    let violation = |x: [f64; 3]| torque_violation(contacts, o, x);
    let verify = |x: [f32; 3]| verify_torque_certificate(contacts, origin, vec3(x));
    let describe = || format!("origin {origin:?}\n{}", kit::describe(&pad(contacts)));
    let s = Subject {
        violation: &violation,
        verify: &verify,
        describe: &describe,
    };
    s.mutate(t, rng, [v.x, v.y, v.z], &[]);
}

/// Mutations of a wrench certificate (the origin is kept).
fn mutate_wrench<R: Rng>(t: &mut Tally, rng: &mut R, g: &Grasp, c: WrenchCertificate) {
    let o = v64(c.origin);
    let violation =
        |x: [f64; 6]| wrench_violation(&g.contacts, o, [x[0], x[1], x[2]], [x[3], x[4], x[5]]);
    let verify = |x: [f32; 6]| {
        let (force, torque) = parts(x);
        verify_wrench_certificate(g, &WrenchCertificate::new(force, torque, c.origin))
    };
    let describe = || format!("origin {:?}\n{}", c.origin, kit::describe(g));
    let s = Subject {
        violation: &violation,
        verify: &verify,
        describe: &describe,
    };
    let (f, tq) = (c.force, c.torque);
    // Rotations of the force part alone and of the torque part alone, as
    // well as the random ones in R^6.
    let force_only: Vec<[f64; 6]> = [random_unit(rng), random_unit(rng)]
        .iter()
        .map(|d| [d[0], d[1], d[2], 0.0, 0.0, 0.0])
        .chain([random_unit(rng)].map(|d| [0.0, 0.0, 0.0, d[0], d[1], d[2]]))
        .collect();
    s.mutate(t, rng, [f.x, f.y, f.z, tq.x, tq.y, tq.z], &force_only);
}

/// Up to four contacts as a grasp, for `describe` (missing ones repeat the
/// last).
fn pad(contacts: &[Contact]) -> Grasp {
    let last = contacts[contacts.len() - 1];
    Grasp::new(core::array::from_fn(|i| {
        contacts.get(i).copied().unwrap_or(last)
    }))
}

/// A grasp from one of the random families.
fn random_grasp<R: Rng>(rng: &mut R, i: usize) -> Grasp {
    match i % 4 {
        0 => sphere_grasp(rng),
        1 => box_grasp(rng),
        2 => mixed_mu_grasp(rng),
        _ => wild_grasp(rng),
    }
}

/// Grasps drawn per family and verifier (the rejections among them are the
/// sources).
const GRASPS: usize = 1500;

/// Draws [`GRASPS`] grasps of the random families from `seed`, lets
/// `mutate` tally the mutations of each grasp's certificates, and asserts
/// that at least `min` of each judged kind and `min_negated` negations were
/// seen.
fn verifier_campaign(
    what: &str,
    seed: u64,
    min: usize,
    min_negated: usize,
    mut mutate: impl FnMut(&mut Tally, &mut rand_chacha::ChaCha8Rng, &Grasp, usize),
) {
    let mut rng = rng(seed);
    let mut t = Tally::default();
    for i in 0..GRASPS {
        let g = random_grasp(&mut rng, i);
        mutate(&mut t, &mut rng, &g, i);
    }
    t.assert_exercised(what, min, min_negated);
}

#[test]
fn force_verifier_holds_exactly_the_published_slack() {
    // Observed (this seed): >= 10,603 of each judged kind, 1,610 negations.
    verifier_campaign("force", 0x7e71_f000, 5000, 1000, |t, rng, g, i| {
        let report = filter_report(g).expect("valid grasp");
        if let Some(v) = report.forces.certificate() {
            mutate_force(t, rng, &g.contacts, v);
        }
        // Subsets of the contacts reject more often.
        let n = 1 + i % 3;
        if let Some(v) = graspspan::forces_span(&g.contacts[..n])
            .expect("valid contacts")
            .certificate()
        {
            mutate_force(t, rng, &g.contacts[..n], v);
        }
    });
}

#[test]
fn torque_verifier_holds_exactly_the_published_slack() {
    // Observed (this seed): >= 7,643 of each judged kind, 2,961 negations.
    verifier_campaign("torque", 0x7e71_f001, 4000, 1500, |t, rng, g, _| {
        let report = filter_report(g).expect("valid grasp");
        for (k, span) in report.torques.iter().enumerate() {
            if let Some(v) = span.certificate() {
                mutate_torque(t, rng, &g.contacts, g.contacts[k].position, v);
            }
        }
    });
}

#[test]
fn wrench_verifier_holds_exactly_the_published_slack() {
    // Observed (this seed): >= 6,112 of each judged kind, 1,118 negations.
    verifier_campaign("wrench", 0x7e71_f002, 3000, 600, |t, rng, g, _| {
        if let Some(c) = force_closure(g).expect("valid grasp").certificate() {
            mutate_wrench(t, rng, g, c);
        }
    });
}

/// `(sin α·cos β, sin α·sin β, cos α)` in f32 and the exact cosine of its
/// angle to +z, for `cos α = cos`.
fn tilted(cos: f64, beta: f64) -> (Vec3, f64) {
    let sin = (1.0 - cos * cos).sqrt();
    let v = Vec3::new(
        (sin * beta.cos()) as f32,
        (sin * beta.sin()) as f32,
        cos as f32,
    );
    let w = v64(v);
    (v, w[2] / norm(&w))
}

/// Hand-derived boundary: four contacts with normals along +z (of
/// different lengths) and friction `mu` (half-angle θ, `sin θ =
/// mu/√(1+mu²)`). A direction at angle α from +z satisfies the published
/// force inequality exactly when `cos α >= sin θ − 1e-5`; for the torque
/// check about the origin, contacts on the +x axis and `v = (0, −cos α,
/// sin α)` give `u = v × r = |r|·(0, sin α, cos α)`, the same condition;
/// and so do the wrench certificates `(v, 0)` and `(0, v_torque)`. Each is
/// probed at `cos α = sin θ − 1e-5 ± 2e-6` (beyond the rounding bound of
/// the module docs), and at ±2e-5 (the slack off by a factor two).
#[test]
fn verifiers_hold_the_closed_form_boundary() {
    assert!((f64::from(CERTIFICATE_SLACK) - SLACK).abs() < 1e-12);
    let mut judged = [0usize; 2];
    for mu in [0.0f32, 0.05, 0.3, 1.0, 4.0, 50.0] {
        let sin_theta = kit::check::sin_half_angle(mu);
        let contacts: [Contact; 4] = [0.5f32, 1.0, 2.0, 7.0]
            .map(|x| Contact::new(Vec3::new(x, 0.0, 0.0), Vec3::new(0.0, 0.0, x), mu));
        let g = Grasp::new(contacts);
        for margin in [2e-6, -2e-6, 2e-5, -2e-5] {
            let target = sin_theta - SLACK + margin;
            if !(-1.0..=1.0).contains(&target) {
                continue;
            }
            for beta in [0.0f64, 0.7, 2.5] {
                let (v, cos) = tilted(target, beta);
                let off = cos - (sin_theta - SLACK);
                assert!(off.abs() > ROUNDING, "{mu} {margin} {beta}: {off}");
                let want = off > 0.0;
                judged[want as usize] += 1;
                let name = format!("mu {mu}, cos α − (sin θ − slack) = {off:.3e}, β {beta}");
                assert_eq!(
                    verify_force_certificate(&contacts, v),
                    Ok(want),
                    "force: {name}"
                );
                let cf = WrenchCertificate::new(v, Vec3::ZERO, Vec3::new(3.0, -1.0, 2.0));
                assert_eq!(
                    verify_wrench_certificate(&g, &cf),
                    Ok(want),
                    "wrench force: {name}"
                );
                if beta == 0.0 {
                    // v = (0, −cos α, sin α): u = v × (x, 0, 0) = x·(0, sin α, cos α).
                    let vt = Vec3::new(0.0, -v.z, v.x);
                    let origin = Vec3::ZERO;
                    assert_eq!(
                        verify_torque_certificate(&contacts, origin, vt),
                        Ok(want),
                        "torque: {name}"
                    );
                    let ct = WrenchCertificate::new(Vec3::ZERO, vt, origin);
                    assert_eq!(
                        verify_wrench_certificate(&g, &ct),
                        Ok(want),
                        "wrench torque: {name}"
                    );
                }
            }
        }
    }
    eprintln!("closed form: {} refused, {} accepted", judged[0], judged[1]);
    // 6 frictions × 2 margins each way × 3 azimuths: 36 each way.
    assert!(judged[0] >= 36 && judged[1] >= 36, "{judged:?}");
}

/// Mutations of hand-derived certificates: the four normals along +z
/// (force `(0, 0, 1)`, wrench `((0, 0, 1), 0)`), the frictionless regular
/// tetrahedron (the kernel's wrench certificate of the module example of
/// the complete test), and four frictionless contacts in the plane z = 0
/// pressing along ±z (torque `(0, 0, 1)` about any point of the plane:
/// `u = e_z × r` lies in the plane, where every normal is orthogonal to it).
#[test]
fn hand_derived_certificates_survive_only_the_published_slack() {
    let mut rng = rng(0x7e71_f003);
    let (mut tf, mut tt, mut tw) = (Tally::default(), Tally::default(), Tally::default());
    let z = Vec3::new(0.0, 0.0, 1.0);
    for mu in [0.0f32, 0.2, 0.5, 1.0, 3.0] {
        let p = [
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
            Vec3::new(-1.0, 0.5, 0.0),
            Vec3::new(0.3, -2.0, 0.0),
        ];
        let pressed = Grasp::new(p.map(|p| Contact::new(p, z, mu)));
        for _ in 0..4 {
            mutate_force(&mut tf, &mut rng, &pressed.contacts, z);
            let c = WrenchCertificate::new(z, Vec3::ZERO, Vec3::new(0.5, 0.5, 0.5));
            mutate_wrench(&mut tw, &mut rng, &pressed, c);
        }
        // In the plane, the torque certificate is exact only without
        // friction; with friction e_z × r leaves the dual cones.
        if mu == 0.0 {
            let signs = [1.0, -1.0, 1.0, -1.0];
            let flat = Grasp::new(core::array::from_fn(|i| {
                Contact::new(p[i], z * signs[i], 0.0)
            }));
            for origin in [Vec3::ZERO, Vec3::new(0.25, -0.5, 0.0)] {
                for _ in 0..8 {
                    mutate_torque(&mut tt, &mut rng, &flat.contacts, origin, z);
                }
            }
        }
    }
    let q = [
        Vec3::new(1.0, 1.0, 1.0),
        Vec3::new(1.0, -1.0, -1.0),
        Vec3::new(-1.0, 1.0, -1.0),
        Vec3::new(-1.0, -1.0, 1.0),
    ];
    let slippery = Grasp::new(q.map(|p| Contact::new(p, -p, 0.0)));
    let c = force_closure(&slippery)
        .expect("valid grasp")
        .certificate()
        .expect("frictionless grasps are not force closure");
    for _ in 0..20 {
        mutate_wrench(&mut tw, &mut rng, &slippery, c);
    }
    // Observed: >= 84, 32 and 238 of each judged kind; 20, 0 and 20
    // negations refused (the in-plane torque certificate is exact both ways).
    tf.assert_exercised("hand-derived force", 40, 15);
    tt.assert_exercised("hand-derived torque", 16, 0);
    tw.assert_exercised("hand-derived wrench", 120, 15);
}
