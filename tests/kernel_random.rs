//! The force and torque positive-span tests against the independent LP
//! oracle on random grasps: spheres, boxes, mixed friction (with mu = 0),
//! wild normals and the shipped meshes. Outside the tolerance band every one
//! of the five answers must equal the oracle's, and every rejection's
//! certificate must pass the exact check. Every family must exercise both
//! answers of every kind of question it is drawn for (minimum counts per
//! family and kind below), and the necessity check of the filter must meet
//! force-closure grasps.
//!
//! Default: 10^5 grasps in total. `GRASPSPAN_RANDOM_GRASPS=<n>` runs `n`
//! (e.g. 10^6 for a longer campaign).

use graspspan_testkit::mesh;

use graspspan::{filter, filter_report, forces_span, torques_span, Contact, Grasp, Span, Vec3};
use graspspan_testkit::*;
use rand::Rng;

/// Kinds of question: the filter's force test, its torque tests about the
/// contacts, and (on every fourth grasp) the torque and force tests of a
/// subset of the contacts about a random origin.
const KINDS: [&str; 4] = ["force", "torque", "subset torque", "subset force"];

/// Answers of one kind of question outside the band, by truth.
#[derive(Default, Debug, Clone, Copy)]
struct Answers {
    yes: usize,
    no: usize,
    band: usize,
}

/// Tallies of one family.
#[derive(Default, Debug)]
struct Tally {
    /// Per kind of question (see [`KINDS`]).
    kinds: [Answers; 4],
    /// Force-closure grasps (by the oracle) the filter's necessity was
    /// checked on.
    closure_yes: usize,
    grasps: usize,
    agree: usize,
    band: usize,
    /// Answers whose truth is No (the kernel had to reject and certify).
    no: usize,
    disagree: usize,
    bad_certificates: usize,
    closure_checked: usize,
}

struct Campaign {
    oracle: Oracle,
    failures: Vec<String>,
}

impl Campaign {
    fn fail(&mut self, msg: String) {
        if self.failures.len() < 30 {
            self.failures.push(msg);
        }
    }

    /// Compares one kernel answer with the oracle's truth and checks its
    /// certificate.
    #[allow(clippy::too_many_arguments)]
    fn judge(
        &mut self,
        t: &mut Tally,
        kind: usize,
        what: &str,
        g: &Grasp,
        truth: Truth,
        span: Span,
        cert_ok: impl Fn(Vec3) -> bool,
    ) {
        let answers = &mut t.kinds[kind];
        match truth {
            Truth::Band => answers.band += 1,
            Truth::Yes => answers.yes += 1,
            Truth::No => answers.no += 1,
        }
        match truth {
            Truth::Band => t.band += 1,
            Truth::No if !span.spans() => {
                t.agree += 1;
                t.no += 1;
            }
            _ if truth.accepts(span.spans()) => t.agree += 1,
            _ => {
                t.disagree += 1;
                self.fail(format!(
                    "{what}: oracle {truth:?}, kernel {span:?}\n{}",
                    describe(g)
                ));
            }
        }
        if let Some(v) = span.certificate() {
            if !cert_ok(v) {
                t.bad_certificates += 1;
                self.fail(format!(
                    "{what}: certificate {v:?} bits {:?} fails the exact check\n{}",
                    [v.x, v.y, v.z].map(f32::to_bits),
                    describe(g)
                ));
            }
        }
    }

    /// The five filter questions; if `subset`, force and torque questions on
    /// a random subset about a random origin; if `closure`, soundness against
    /// the force-closure oracle.
    fn run<R: Rng>(&mut self, t: &mut Tally, g: &Grasp, rng: &mut R, subset: bool, closure: bool) {
        t.grasps += 1;
        let c = &g.contacts;
        let report = filter_report(g).unwrap();
        let truths = self.oracle.filter_truths(g);
        self.judge(t, 0, "force", g, truths[0], report.forces, |v| {
            force_certificate_ok(c, v)
        });
        for k in 0..4 {
            let o = c[k].position;
            self.judge(
                t,
                1,
                &format!("t{k}"),
                g,
                truths[k + 1],
                report.torques[k],
                |v| torque_certificate_ok(c, o, v),
            );
        }
        assert_eq!(filter(g).unwrap(), report.passes());
        // The filter tries cheap certificates first: same verdict as the
        // stand-alone test, possibly another (also checked) certificate.
        let direct = forces_span(c).unwrap();
        assert_eq!(direct.spans(), report.forces.spans());
        if let Some(v) = direct.certificate() {
            assert!(force_certificate_ok(c, v), "{v:?}\n{}", describe(g));
        }

        if subset {
            self.run_subset(t, g, rng);
        }
        // The filter is necessary: a force-closure grasp must pass.
        if closure {
            t.closure_checked += 1;
            let closure = self.oracle.closure_truth(g);
            t.closure_yes += usize::from(closure == Truth::Yes);
            if !report.passes() && closure == Truth::Yes {
                t.disagree += 1;
                self.fail(format!(
                    "filter rejects a force-closure grasp: {report:?}\n{}",
                    describe(g)
                ));
            }
        }
    }

    /// Forces of 1..4 contacts, and their torques about an arbitrary origin.
    fn run_subset<R: Rng>(&mut self, t: &mut Tally, g: &Grasp, rng: &mut R) {
        let c = &g.contacts;
        let n = rng.gen_range(1..=4);
        let subset: Vec<Contact> = c[..n].to_vec();
        let origin = Vec3::new(
            rng.gen_range(-1.5..1.5),
            rng.gen_range(-1.5..1.5),
            rng.gen_range(-1.5..1.5),
        );
        let truth = self.oracle.torque_truth(&subset, origin);
        let span = torques_span(&subset, origin).unwrap();
        let what = format!("{n} contacts about {origin:?}");
        self.judge(t, 2, &what, g, truth, span, |v| {
            torque_certificate_ok(&subset, origin, v)
        });
        let truth = self.oracle.force_truth(&subset);
        let span = forces_span(&subset).unwrap();
        self.judge(
            t,
            3,
            &format!("force of {n} contacts"),
            g,
            truth,
            span,
            |v| force_certificate_ok(&subset, v),
        );
    }
}

/// Minimum answers per 10^4 grasps of each family: `[yes, no]` per kind of
/// question (see [`KINDS`]), and force-closure grasps met by the necessity
/// check. Half of what the default campaign (10^5 grasps, the seeds below)
/// produces, rounded down: e.g. the sphere family's 20,771 yes and 9,147 no
/// force answers of 30,000 grasps give 3,461 and 1,524.
#[rustfmt::skip]
const MIN_PER_10K: [(&str, [[usize; 2]; 4], usize); 5] = [
    ("sphere", [[3461, 1524], [12937, 7000], [560, 687], [403, 843]], 111),
    ("box", [[3415, 1581], [9293, 10654], [434, 813], [429, 820]], 51),
    ("mixed-mu", [[3591, 1396], [9499, 10451], [421, 827], [451, 796]], 57),
    ("wild", [[3530, 1462], [8352, 11598], [372, 876], [441, 807]], 30),
    ("mesh", [[2792, 2194], [6661, 13282], [195, 1052], [179, 1069]], 6),
];

fn total_grasps() -> usize {
    std::env::var("GRASPSPAN_RANDOM_GRASPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000)
}

#[test]
fn kernel_agrees_with_lp_oracle_on_random_grasps() {
    let total = total_grasps();
    let mut campaign = Campaign {
        oracle: Oracle::default(),
        failures: Vec::new(),
    };
    let meshes: Vec<mesh::Mesh> = mesh::MODELS
        .iter()
        .map(|m| mesh::Mesh::load_model(m).unwrap_or_else(|e| panic!("{m}: {e}")))
        .collect();
    // Share of the total per family (sums to 100).
    let shares: [(&str, usize); 5] = [
        ("sphere", 30),
        ("box", 20),
        ("mixed-mu", 20),
        ("wild", 10),
        ("mesh", 20),
    ];
    let mut tallies = Vec::new();
    for (seed, (family, share)) in shares.iter().enumerate() {
        let count = total * share / 100;
        let mut rng = rng(0x5eed_0000 + seed as u64);
        let mut t = Tally::default();
        for i in 0..count {
            let g = match *family {
                "sphere" => gen::sphere_grasp(&mut rng),
                "box" => gen::box_grasp(&mut rng),
                "mixed-mu" => gen::mixed_mu_grasp(&mut rng),
                "wild" => gen::wild_grasp(&mut rng),
                _ => {
                    let m = &meshes[i % meshes.len()];
                    let sample = |r: &mut rand_chacha::ChaCha8Rng| {
                        let (p, n) = m.sample(r);
                        (p.map(f64::from), n.map(f64::from))
                    };
                    // Table I of the paper: 10° cones; also mixed friction.
                    if i % 2 == 0 {
                        let mu = mesh::mu_of_half_angle_deg(10.0);
                        gen::mesh_grasp(&mut rng, sample, |_| mu)
                    } else {
                        gen::mesh_grasp(&mut rng, sample, gen::mixed_mu)
                    }
                }
            };
            campaign.run(&mut t, &g, &mut rng, i % 4 == 0, i % 20 == 0);
        }
        tallies.push((family, t));
    }
    let mut sum = Tally::default();
    for (_, t) in &tallies {
        graspspan_testkit::add_counts!(sum, t;
            grasps, agree, band, no, disagree, bad_certificates, closure_checked);
    }
    eprintln!(
        "{:<9} {:>8} {:>9} {:>8} {:>7} {:>9} {:>9} {:>8}",
        "family", "grasps", "agree", "agree-no", "band", "disagree", "bad-cert", "closure"
    );
    let rows = tallies.iter().map(|(family, t)| (**family, t));
    for (family, t) in rows.chain([("total", &sum)]) {
        eprintln!(
            "{:<9} {:>8} {:>9} {:>8} {:>7} {:>9} {:>9} {:>8}",
            family,
            t.grasps,
            t.agree,
            t.no,
            t.band,
            t.disagree,
            t.bad_certificates,
            t.closure_checked
        );
    }
    for f in &campaign.failures {
        eprintln!("{f}");
    }
    for (family, t) in &tallies {
        let kinds: Vec<String> = KINDS
            .iter()
            .zip(&t.kinds)
            .map(|(k, a)| format!("{k} {}/{}/{}", a.yes, a.no, a.band))
            .collect();
        eprintln!(
            "{family}: yes/no/band {}; force-closure grasps checked {}",
            kinds.join(", "),
            t.closure_yes
        );
    }
    assert!(sum.grasps >= total * 99 / 100);
    // Every family must exercise both answers of every kind of question, or
    // the comparison proves little: at least the counts of MIN_PER_10K per
    // 10^4 grasps of the family.
    for ((family, t), (name, minima, closure)) in tallies.iter().zip(MIN_PER_10K) {
        assert_eq!(**family, name);
        let at_least = |per_10k: usize| per_10k * t.grasps / 10_000;
        for ((kind, a), [yes, no]) in KINDS.iter().zip(&t.kinds).zip(minima) {
            assert!(
                a.yes >= at_least(yes) && a.no >= at_least(no),
                "{family}: {kind} questions answered yes {} (< {}) or no {} (< {})",
                a.yes,
                at_least(yes),
                a.no,
                at_least(no)
            );
        }
        assert!(
            t.closure_yes >= at_least(closure),
            "{family}: only {} force-closure grasps met the necessity check",
            t.closure_yes
        );
    }
    assert_eq!(
        sum.disagree + sum.bad_certificates,
        0,
        "kernel disagrees with the oracle (see above)"
    );
}
