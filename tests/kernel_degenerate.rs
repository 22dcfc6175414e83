//! The degenerate catalogue of the force and torque positive-span tests.
//! Every expected answer is derived by hand (the reason is in the comment
//! next to it); each case also checks the certificate of every rejection
//! exactly and that the LP oracle does not contradict the hand-derived
//! answer. Each test ends by asserting how many questions it checked with
//! each expected answer, and on how many of them the oracle decided (was
//! outside its tolerance band) and so confirmed the hand-derived answer
//! independently: a case that silently stops being checked, or a catalogue
//! the oracle no longer decides, fails.

use graspspan::{filter, filter_report, forces_span, torques_span, Contact, Grasp, Vec3};
use graspspan_testkit::shapes::TETRAHEDRON;
use graspspan_testkit::*;

const SPANS: bool = true;
const FAILS: bool = false;

/// Questions checked by the current test: `[expected spans, expected
/// fails, decided by the oracle]` (each test runs on its own thread).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Cases {
    spans: usize,
    fails: usize,
    decided: usize,
}

thread_local! {
    static CASES: std::cell::Cell<Cases> = std::cell::Cell::new(Cases::default());
}

/// Records one checked question.
fn record(expected: bool, truth: Truth) {
    CASES.with(|c| {
        let mut n = c.get();
        if expected {
            n.spans += 1;
        } else {
            n.fails += 1;
        }
        n.decided += usize::from(truth != Truth::Band);
        c.set(n);
    });
}

/// Asserts the questions the current test checked: exactly `spans` and
/// `fails` by expected answer (the catalogue is fixed), at least `decided`
/// of them decided by the oracle.
fn covered(test: &str, spans: usize, fails: usize, decided: usize) {
    let n = CASES.with(|c| c.take());
    eprintln!("{test}: {n:?}");
    assert!(
        n.spans == spans && n.fails == fails && n.decided >= decided,
        "{test}: checked {n:?}, expected {spans} spanning, {fails} failing, >= {decided} decided"
    );
}

fn v(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::new(x, y, z)
}

fn c(p: Vec3, n: Vec3, mu: f32) -> Contact {
    Contact::new(p, n, mu)
}

/// The force question on `contacts` must answer `expected`.
fn force_case(name: &str, contacts: &[Contact], expected: bool) {
    let span = forces_span(contacts).unwrap_or_else(|e| panic!("{name}: refused: {e:?}"));
    assert_eq!(span.spans(), expected, "{name}: forces_span = {span:?}");
    if let Some(cert) = span.certificate() {
        assert!(
            force_certificate_ok(contacts, cert),
            "{name}: certificate {cert:?} fails"
        );
    }
    let truth = Oracle::default().force_truth(contacts);
    assert!(truth.accepts(expected), "{name}: oracle says {truth:?}");
    record(expected, truth);
}

/// The torque question on `contacts` about `origin` must answer `expected`.
fn torque_case(name: &str, contacts: &[Contact], origin: Vec3, expected: bool) {
    let span = torques_span(contacts, origin).unwrap_or_else(|e| panic!("{name}: refused: {e:?}"));
    assert_eq!(span.spans(), expected, "{name}: torques_span = {span:?}");
    if let Some(cert) = span.certificate() {
        assert!(
            torque_certificate_ok(contacts, origin, cert),
            "{name}: certificate {cert:?} fails"
        );
    }
    let truth = Oracle::default().torque_truth(contacts, origin);
    assert!(truth.accepts(expected), "{name}: oracle says {truth:?}");
    record(expected, truth);
}

/// All five filter questions of `g` must answer `expected` (force, t0..t3),
/// with every certificate verified.
fn grasp_case(name: &str, g: &Grasp, expected: [bool; 5]) {
    let r = filter_report(g).unwrap_or_else(|e| panic!("{name}: refused: {e:?}"));
    let answers = answers(r.forces, r.torques);
    for (k, (a, e)) in answers.iter().zip(expected).enumerate() {
        assert_eq!(a.spans(), e, "{name}: question {k} = {a:?}");
        if let Some(cert) = a.certificate() {
            let ok = if k == 0 {
                force_certificate_ok(&g.contacts, cert)
            } else {
                torque_certificate_ok(&g.contacts, g.contacts[k - 1].position, cert)
            };
            assert!(ok, "{name}: question {k} certificate {cert:?} fails");
        }
    }
    assert_eq!(filter(g), Ok(expected.iter().all(|&e| e)), "{name}: filter");
    let truths = Oracle::default().filter_truths(g);
    for (k, (t, e)) in truths.iter().zip(expected).enumerate() {
        assert!(t.accepts(e), "{name}: question {k}: oracle says {t:?}");
        record(e, *t);
    }
}

/// Two rays and a cone that span only together. Rays e_x, e_y and a 10° cone about (−1,−1,0): the cone
/// holds c± = (−1,−1,±t) (t = √2·tan 10° > 0), and e_x + e_y + c+/2 + c−/2 = 0
/// with all coefficients positive while {e_x, e_y, c+, c−} has rank 3: they
/// positively span R^3. (Incremental constructions that only test the two
/// rays first see a flat span and can miss this.)
#[test]
fn two_rays_and_a_ten_degree_cone_span() {
    let mu = 10f64.to_radians().tan() as f32;
    let set = [
        c(Vec3::ZERO, v(1.0, 0.0, 0.0), 0.0),
        c(Vec3::ZERO, v(0.0, 1.0, 0.0), 0.0),
        c(Vec3::ZERO, v(-1.0, -1.0, 0.0), mu),
    ];
    force_case("rays + 10° cone", &set, SPANS);
    // Any order.
    force_case("cone first", &[set[2], set[0], set[1]], SPANS);
    force_case("cone between", &[set[0], set[2], set[1]], SPANS);
    // Without friction the third is a ray in the xy-plane: all three lie in
    // z = 0, so ±e_z separates them.
    let flat = [set[0], set[1], c(Vec3::ZERO, v(-1.0, -1.0, 0.0), 0.0)];
    force_case("three rays in a plane", &flat, FAILS);
    covered("two_rays_and_a_ten_degree_cone_span", 3, 1, 3);
}

/// Normals in one plane. Rays only: all forces lie in that plane, ±normal of
/// the plane separates. With friction 0.2 the three cones at 120° hold
/// n_i ± 0.2 e_z, and Σ(n_i + 0.2e_z) + Σ(n_i − 0.2e_z) = 0 (Σ n_i = 0) with
/// rank 3: they span.
#[test]
fn normals_in_one_plane() {
    let h = 0.866_025_4f32; // sin 120°
    let ns = [v(1.0, 0.0, 0.0), v(-0.5, h, 0.0), v(-0.5, -h, 0.0)];
    let rays = ns.map(|n| c(Vec3::ZERO, n, 0.0));
    force_case("three planar rays", &rays, FAILS);
    let four = [
        rays[0],
        rays[1],
        rays[2],
        c(Vec3::ZERO, v(1.0, 1.0, 0.0), 0.0),
    ];
    force_case("four planar rays", &four, FAILS);
    let cones = ns.map(|n| c(Vec3::ZERO, n, 0.2));
    force_case("three planar normals, mu 0.2", &cones, SPANS);
    covered("normals_in_one_plane", 1, 2, 1);
}

/// Antiparallel normals. With friction θ > 0 the axes' angle π exceeds
/// π − 2θ (Lemma 4.2): F_1 holds (a,0,1), F_2 holds −(a,0,1) for |a| <= mu,
/// so both cones together hold opposite pairs of a basis — they span.
/// Without friction two opposite rays have rank 1: e_x separates.
#[test]
fn antiparallel_normals() {
    let up = c(Vec3::ZERO, v(0.0, 0.0, 1.0), 0.5);
    let down = c(v(0.0, 0.0, 1.0), v(0.0, 0.0, -1.0), 0.5);
    force_case("antiparallel, mu 0.5", &[up, down], SPANS);
    // Two rays almost opposite (0.1 rad off): rank 2, they lie in the plane
    // y = 0 and ±e_y separates; growing both by the band (2e-3 rad in all)
    // does not close the 0.1 rad gap, so this is outside the band.
    let up0 = Contact { mu: 0.0, ..up };
    let off = c(v(0.0, 0.0, 1.0), v(0.1, 0.0, -1.0), 0.0);
    force_case("nearly antiparallel rays", &[up0, off], FAILS);
    // Exactly opposite rays have rank 1 and do not span, but rays grown by
    // 1e-3 rad are antiparallel cones that do (Lemma 4.2): inside the band,
    // either answer is allowed — a rejection must still be certified.
    let down0 = Contact { mu: 0.0, ..down };
    let span = forces_span(&[up0, down0]).unwrap();
    assert_eq!(Oracle::default().force_truth(&[up0, down0]), Truth::Band);
    if let Some(cert) = span.certificate() {
        assert!(force_certificate_ok(&[up0, down0], cert));
    }
    // One cone alone (half-angle < 90°) lies in a half-space: its axis
    // separates. Likewise two cones about the same axis.
    force_case("one cone", &[up], FAILS);
    force_case("two equal cones", &[up, up], FAILS);
    covered("antiparallel_normals", 1, 3, 4);
}

/// mu = 0 everywhere. The four tetrahedron directions sum to zero and have
/// rank 3: they span. Rays in the positive octant plus (1,1,1) all have a
/// positive dot product with (1,1,1): that separates.
#[test]
fn frictionless_rays() {
    let t = TETRAHEDRON;
    force_case("tetrahedral rays", &t.map(|n| c(Vec3::ZERO, n, 0.0)), SPANS);
    let octant = [
        v(1.0, 0.0, 0.0),
        v(0.0, 1.0, 0.0),
        v(0.0, 0.0, 1.0),
        v(1.0, 1.0, 1.0),
    ];
    force_case("octant rays", &octant.map(|n| c(Vec3::ZERO, n, 0.0)), FAILS);
    // Torques of three frictionless contacts are at most three rays, and
    // fewer than four vectors never positively span R^3: about any contact
    // of a frictionless four-contact grasp the torques fail.
    let p = [
        v(1.0, 0.2, -0.3),
        v(-0.7, 1.1, 0.4),
        v(0.3, -0.9, 1.2),
        v(-0.5, -0.4, -1.0),
    ];
    let g = Grasp::new([0, 1, 2, 3].map(|i| c(p[i], t[i], 0.0)));
    // The rays are the tetrahedron's directions: forces span.
    grasp_case(
        "frictionless tetrahedral grasp",
        &g,
        [SPANS, FAILS, FAILS, FAILS, FAILS],
    );
    covered("frictionless_rays", 2, 5, 7);
}

/// mu = 1e3: half-angle 90° − ~1e-3 rad, the dual cap has radius ~1e-3 rad.
/// Two such cones with the same axis share the dual direction n̂ (fail);
/// with axes 1° apart the caps (radius ~1e-3 rad each, 2e-3 even shrunk by
/// the band) cannot meet across 17.5e-3 rad: they span.
#[test]
fn huge_friction() {
    let a = c(Vec3::ZERO, v(0.0, 0.0, 1.0), 1e3);
    force_case("two mu=1e3 cones, same axis", &[a, a], FAILS);
    let tilt = 1f32.to_radians();
    let b = c(Vec3::ZERO, v(tilt.sin(), 0.0, tilt.cos()), 1e3);
    force_case("two mu=1e3 cones, 1° apart", &[a, b], SPANS);
    covered("huge_friction", 1, 1, 1);
}

/// A planar grasp: contacts at (±1,0,0) with normals ∓x and (0,±1,0) with
/// normals ∓y, mu = 0.5, all four positions coplanar (z = 0).
/// - Forces: two antiparallel pairs with friction span (Lemma 4.2).
/// - Torques about (1,0,0): the contact at (−1,0,0) lies on its own axis
///   line, so its torque set is the whole plane x = 0 ((−2,0,0) × (1,a,b) =
///   (0, 2b, −2a), |a|,|b| up to 0.5 in every direction). The contact at
///   (0,1,0), lever (−1,1,0), force (a,−1,b): torque (b, b, 1 − a) whose x
///   component takes both signs; plane + torques on both sides of it span.
///   By symmetry the same holds about every contact: all five span.
fn planar_grasp() -> Grasp {
    Grasp::new([
        c(v(1.0, 0.0, 0.0), v(-1.0, 0.0, 0.0), 0.5),
        c(v(-1.0, 0.0, 0.0), v(1.0, 0.0, 0.0), 0.5),
        c(v(0.0, 1.0, 0.0), v(0.0, -1.0, 0.0), 0.5),
        c(v(0.0, -1.0, 0.0), v(0.0, 1.0, 0.0), 0.5),
    ])
}

const ALL_SPAN: [bool; 5] = [SPANS; 5];

#[test]
fn coplanar_contacts() {
    grasp_case("planar grasp", &planar_grasp(), ALL_SPAN);
    // Coplanar positions and in-plane frictionless normals: every force is
    // in z = 0 (±e_z separates) and every torque r × n is along ±e_z (e_x
    // separates: u = e_x × r is along e_z, orthogonal to every normal).
    let g = Grasp::new(planar_grasp().contacts.map(|k| Contact { mu: 0.0, ..k }));
    grasp_case("planar frictionless", &g, [FAILS; 5]);
    covered("coplanar_contacts", 5, 5, 5);
}

/// Translation by 1000: differences of the f32 positions are exact (1001,
/// 999, 1000 are representable), so every lever, hence every answer, is that
/// of the planar grasp. Scaling all positions by 1e-3 or 1e3 scales every
/// lever and changes no answer (every condition is homogeneous in r).
#[test]
fn offsets_and_scales() {
    let base = planar_grasp();
    let moved = |f: &dyn Fn(Vec3) -> Vec3| {
        Grasp::new(base.contacts.map(|k| Contact {
            position: f(k.position),
            ..k
        }))
    };
    grasp_case(
        "offset 1e3",
        &moved(&|p| v(p.x + 1e3, p.y + 1e3, p.z + 1e3)),
        ALL_SPAN,
    );
    grasp_case(
        "offset -1e3",
        &moved(&|p| v(p.x - 1e3, p.y + 1e3, p.z - 1e3)),
        ALL_SPAN,
    );
    grasp_case("scale 1e-3", &moved(&|p| p * 1e-3), ALL_SPAN);
    grasp_case("scale 1e3", &moved(&|p| p * 1e3), ALL_SPAN);
    // Normals of length 1e-3 and 1e3: cones depend only on the direction.
    let normals = |s: f32| {
        Grasp::new(base.contacts.map(|k| Contact {
            normal: k.normal * s,
            ..k
        }))
    };
    grasp_case("normals 1e-3", &normals(1e-3), ALL_SPAN);
    grasp_case("normals 1e3", &normals(1e3), ALL_SPAN);
    let flat = Grasp::new(base.contacts.map(|k| Contact { mu: 0.0, ..k }));
    let flat_moved = Grasp::new(flat.contacts.map(|k| Contact {
        position: v(k.position.x + 1e3, k.position.y - 1e3, 1e3),
        ..k
    }));
    grasp_case("planar frictionless offset", &flat_moved, [FAILS; 5]);
    covered("offsets_and_scales", 30, 5, 30);
}

/// Coincident contacts. All four at one point: every lever about that point
/// is 0, so every torque set is {0} — nothing spans and any v is a
/// certificate; the forces do not depend on positions (tetrahedral normals
/// with friction span).
#[test]
fn coincident_contacts() {
    let t = TETRAHEDRON;
    let p = v(0.25, -3.0, 7.5);
    let g = Grasp::new(t.map(|n| c(p, n, 0.3)));
    grasp_case(
        "four coincident contacts",
        &g,
        [SPANS, FAILS, FAILS, FAILS, FAILS],
    );
    // Two coincident contacts at the origin plus two on a line through it:
    // every lever is parallel to e_x (or zero), so every torque is
    // orthogonal to e_x and e_x separates.
    let set = [
        c(Vec3::ZERO, v(0.0, 1.0, 0.0), 0.5),
        c(Vec3::ZERO, v(0.0, 0.0, 1.0), 0.5),
        c(v(2.0, 0.0, 0.0), v(0.0, 1.0, 1.0), 0.5),
        c(v(-3.0, 0.0, 0.0), v(0.0, -1.0, 0.0), 0.5),
    ];
    torque_case("coincident + collinear", &set, Vec3::ZERO, FAILS);
    // The planar grasp with contact 1 moved onto contact 0: about contact 0
    // only the contacts at (0,±1,0) remain (two fans in different planes);
    // two fans positively span R^3 only if each... rather than derive that,
    // check the contact at the origin drops out: the answer equals that of
    // the two other contacts alone.
    let mut g = planar_grasp();
    g.contacts[1].position = g.contacts[0].position;
    let o = g.contacts[0].position;
    let all = torques_span(&g.contacts, o).unwrap().spans();
    let rest = torques_span(&g.contacts[2..], o).unwrap().spans();
    assert_eq!(
        all, rest,
        "a contact at the origin must not change the answer"
    );
    covered("coincident_contacts", 1, 5, 6);
}

/// A contact at the torque origin has torque set {0}: alone it spans nothing
/// (any v separates), and with contacts on a line through the origin nothing
/// changes (see above).
#[test]
fn contact_at_torque_origin() {
    let k = c(v(1.0, 2.0, 3.0), v(0.0, 0.0, 1.0), 0.5);
    torque_case("single contact at origin", &[k], k.position, FAILS);
    torque_case(
        "two contacts at origin",
        &[
            k,
            Contact {
                normal: v(0.0, 0.0, -1.0),
                ..k
            },
        ],
        k.position,
        FAILS,
    );
    // The torque question about contact k of a grasp is the question of the
    // other three: already checked on every reference grasp; here with the
    // planar grasp (all span) and the origin exactly at contact 0.
    let g = planar_grasp();
    torque_case(
        "planar grasp about contact 0",
        &g.contacts,
        g.contacts[0].position,
        SPANS,
    );
    torque_case(
        "others about contact 0",
        &g.contacts[1..],
        g.contacts[0].position,
        SPANS,
    );
    covered("contact_at_torque_origin", 2, 2, 4);
}

/// Signed zeros: −0.0 equals 0.0, so −0.0 components and mu = −0.0 (not a
/// negative number) are accepted and answer as +0.
#[test]
fn signed_zeros() {
    let neg = |x: f32| if x == 0.0 { -0.0 } else { x };
    let base = planar_grasp();
    let g = Grasp::new(base.contacts.map(|k| {
        c(
            v(neg(k.position.x), neg(k.position.y), -0.0),
            v(neg(k.normal.x), neg(k.normal.y), -0.0),
            0.5,
        )
    }));
    grasp_case("planar grasp with -0", &g, ALL_SPAN);
    let flat = Grasp::new(g.contacts.map(|k| Contact { mu: -0.0, ..k }));
    grasp_case("planar grasp with -0 and mu = -0", &flat, [FAILS; 5]);
    force_case(
        "ray with mu = -0",
        &[c(Vec3::ZERO, v(0.0, 0.0, 1.0), -0.0)],
        FAILS,
    );
    assert!(torques_span(&g.contacts, v(-0.0, -0.0, -0.0)).is_ok());
    covered("signed_zeros", 5, 6, 6);
}

/// Subnormals (1): a subnormal normal is not zero and points the same way
/// as its normal-sized multiple, so the two-rays-and-a-cone case still
/// spans. (The exact power-of-two rescale must not overflow to infinity
/// below ~2^-127, or such a normal would be refused as zero.)
#[test]
fn subnormal_normals() {
    let tiny = 1e-40f32;
    assert!(tiny > 0.0 && !tiny.is_normal());
    let mu = 10f64.to_radians().tan() as f32;
    let set = [
        c(Vec3::ZERO, v(tiny, 0.0, 0.0), 0.0),
        c(Vec3::ZERO, v(0.0, tiny, 0.0), 0.0),
        c(Vec3::ZERO, v(-tiny, -tiny, 0.0), mu),
    ];
    force_case("two subnormal rays and a subnormal cone", &set, SPANS);
    let g = Grasp::new(planar_grasp().contacts.map(|k| Contact {
        normal: k.normal * tiny,
        ..k
    }));
    grasp_case("planar grasp with subnormal normals", &g, ALL_SPAN);
    covered("subnormal_normals", 6, 0, 6);
}

/// Subnormals (2): a subnormal friction is a cone of half-angle ~1e-40,
/// answering as a ray wherever rays are outside the band.
#[test]
fn subnormal_friction() {
    let tiny = 1e-40f32;
    let t = TETRAHEDRON;
    force_case(
        "tetrahedral, subnormal mu",
        &t.map(|n| c(Vec3::ZERO, n, tiny)),
        SPANS,
    );
    let axes = [v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0), v(0.0, 0.0, 1.0)];
    force_case(
        "orthogonal, subnormal mu",
        &axes.map(|n| c(Vec3::ZERO, n, tiny)),
        FAILS,
    );
    covered("subnormal_friction", 1, 1, 2);
}

/// Subnormals (3): positions scaled to subnormal sizes scale every lever
/// (the conditions are homogeneous in r), so the planar grasp still spans.
/// The scale factors are powers of two, so the scaled positions are exact.
/// (Fails with the `pow2_scale_for` overflow: the torque tests cannot
/// certify and answer the conservative "spans".)
#[test]
fn subnormal_positions() {
    let base = planar_grasp();
    for bits in [-130i32, -140, -149] {
        let s = 2f64.powi(bits) as f32;
        assert!(s > 0.0 && !s.is_normal());
        let g = Grasp::new(base.contacts.map(|k| Contact {
            position: k.position * s,
            ..k
        }));
        grasp_case(&format!("planar grasp scaled by 2^{bits}"), &g, ALL_SPAN);
        // Frictionless and coplanar: nothing spans (see coplanar_contacts),
        // and the kernel must certify it at this scale too.
        let flat = Grasp::new(g.contacts.map(|k| Contact { mu: 0.0, ..k }));
        grasp_case(
            &format!("planar frictionless scaled by 2^{bits}"),
            &flat,
            [FAILS; 5],
        );
    }
    covered("subnormal_positions", 15, 15, 15);
}

/// Collinear contacts: every lever about a contact is parallel to the line,
/// every torque orthogonal to it; the line's direction separates (u = 0).
#[test]
fn collinear_contacts() {
    let d = v(1.0, 2.0, -2.0);
    let ns = [
        v(0.0, 1.0, 1.0),
        v(1.0, 0.0, 0.0),
        v(-1.0, -1.0, 0.3),
        v(0.2, -1.0, 0.5),
    ];
    let g = Grasp::new(
        [0.0f32, 1.0, 3.0, -2.0]
            .map(|s| d * s)
            .map(|p| p)
            .iter()
            .zip(ns)
            .map(|(&p, n)| c(p, n, 0.6))
            .collect::<Vec<_>>()
            .try_into()
            .unwrap(),
    );
    let r = filter_report(&g).unwrap();
    for (k, t) in r.torques.iter().enumerate() {
        let cert = t
            .certificate()
            .unwrap_or_else(|| panic!("torque {k} of collinear contacts spans"));
        assert!(torque_certificate_ok(
            &g.contacts,
            g.contacts[k].position,
            cert
        ));
        torque_case(
            &format!("collinear, about contact {k}"),
            &g.contacts,
            g.contacts[k].position,
            FAILS,
        );
    }
    assert_eq!(filter(&g), Ok(false));
    covered("collinear_contacts", 0, 4, 4);
}
