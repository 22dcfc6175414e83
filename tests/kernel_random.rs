//! Issue 2 against the independent LP oracle on random grasps: spheres,
//! boxes, mixed friction (with mu = 0), wild normals and the shipped meshes.
//! Outside the tolerance band every one of the five answers must equal the
//! oracle's, and every rejection's certificate must pass the exact check.
//!
//! Default: 10^5 grasps in total. `GRASPSPAN_RANDOM_GRASPS=<n>` runs `n`
//! (e.g. 10^6 for a longer campaign).
mod common;

#[path = "../examples/support/mesh.rs"]
mod mesh;

use common::*;
use graspspan::{filter, filter_report, forces_span, torques_span, Contact, Grasp, Span, Vec3};
use rand::Rng;

/// Tallies of one family.
#[derive(Default, Debug)]
struct Tally {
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
    fn judge(
        &mut self,
        t: &mut Tally,
        what: &str,
        g: &Grasp,
        truth: Truth,
        span: Span,
        cert_ok: impl Fn(Vec3) -> bool,
    ) {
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
        self.judge(t, "force", g, truths[0], report.forces, |v| {
            force_certificate_ok(c, v)
        });
        for k in 0..4 {
            let o = c[k].position;
            self.judge(
                t,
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
            if !report.passes() && self.oracle.closure_truth(g) == Truth::Yes {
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
        self.judge(t, &what, g, truth, span, |v| {
            torque_certificate_ok(&subset, origin, v)
        });
        let truth = self.oracle.force_truth(&subset);
        let span = forces_span(&subset).unwrap();
        self.judge(t, &format!("force of {n} contacts"), g, truth, span, |v| {
            force_certificate_ok(&subset, v)
        });
    }
}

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
                    // The seed's experiment: 10° cones; also mixed friction.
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
    eprintln!(
        "{:<9} {:>8} {:>9} {:>8} {:>7} {:>9} {:>9} {:>8}",
        "family", "grasps", "agree", "agree-no", "band", "disagree", "bad-cert", "closure"
    );
    for (family, t) in &tallies {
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
        sum.grasps += t.grasps;
        sum.agree += t.agree;
        sum.band += t.band;
        sum.no += t.no;
        sum.disagree += t.disagree;
        sum.bad_certificates += t.bad_certificates;
        sum.closure_checked += t.closure_checked;
    }
    eprintln!(
        "{:<9} {:>8} {:>9} {:>8} {:>7} {:>9} {:>9} {:>8}",
        "total",
        sum.grasps,
        sum.agree,
        sum.no,
        sum.band,
        sum.disagree,
        sum.bad_certificates,
        sum.closure_checked
    );
    for f in &campaign.failures {
        eprintln!("{f}");
    }
    assert!(sum.grasps >= total * 99 / 100);
    // Both answers must be exercised, or the comparison proves little.
    assert!(sum.no > sum.grasps / 10 && sum.agree - sum.no > sum.grasps / 10);
    assert_eq!(
        sum.disagree + sum.bad_certificates,
        0,
        "kernel disagrees with the oracle (see above)"
    );
}
