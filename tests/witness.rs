//! `verify_closure_witness` against the exact integer check of
//! `graspspan_testkit::exact`, on mutations of real witnesses.
//!
//! The witnesses are those `force_closure` returns on the reference set's
//! force-closure grasps (label 1) and on random force-closure grasps of the
//! sphere, box and mixed-friction families. Every one must pass both the
//! library's verifier and the exact check. Each is then mutated, and every
//! mutation's verdict is judged against the exact check:
//! - soundness everywhere: `Ok(true)` only where the exact check holds;
//! - refused, each confirmed broken exactly first: a force rotated just
//!   past its cone's boundary (`exact::force_in_cone` false), a force
//!   negated, a force moved to a contact whose cone does not hold it, a
//!   force replaced by another force of the same cone that loses the
//!   positive null combination, a duplicated force (rank below 6 without
//!   extras; judged by the exact check with them), zero,
//!   NaN and infinite forces;
//! - `Err(InvalidWitnessContact { entry })` for a contact index from 4 up
//!   to `usize::MAX`;
//! - accepted, each confirmed valid exactly first: one force scaled by a
//!   power of two (exact in f32), the seven entries permuted.
//!
//! Witnesses with extra forces (grasps whose wrench simplices all have the
//! origin on a face) get the mutations of their extras too: a weight
//! negated, zeroed or made non-finite, an extra force rotated out of its
//! cone or negated (all refused), an extra dropped or its weight doubled
//! (judged by the exact check), `Err(InvalidWitnessExtras)` for a count
//! above five and `Err(InvalidWitnessContact { entry: 7 + k })` for an
//! extra's contact outside `0..4`.
//!
//! Each test asserts how many mutations of each kind it judged.

use graspspan::{
    force_closure, verify_closure_witness, Closure, ClosureWitness, Error, Grasp, Vec3,
    WITNESS_EXTRAS, WITNESS_FORCES,
};
use graspspan_testkit::exact::{force_in_cone, witness_proves_closure};
use graspspan_testkit::gen::{box_grasp, mixed_mu_grasp, random_unit, sphere_grasp};
use graspspan_testkit::rng;
use rand::seq::SliceRandom;
use rand::Rng;
use std::collections::BTreeMap;

/// Angles past the boundary of a cone (radians) a force is rotated to; at
/// the smallest, f32 rounding sometimes lands the force back inside, and
/// only the rotations confirmed outside exactly are judged.
const PAST: [f64; 5] = [3e-7, 2e-6, 1e-4, 1e-2, 0.3];

/// Indices outside `0..4`.
const BAD_INDICES: [usize; 7] = [4, 5, 7, 255, 1 << 16, u32::MAX as usize, usize::MAX];

/// Powers of two one force is scaled by.
const SCALES: [i32; 6] = [-24, -3, -1, 1, 3, 24];

/// Counts of the mutations judged, per kind.
#[derive(Default, Debug)]
struct Tally {
    witnesses: usize,
    rotated_out: usize,
    rotated_unconfirmed: usize,
    negated: usize,
    moved: usize,
    moved_still_inside: usize,
    sign_lost: usize,
    same_cone_still_valid: usize,
    duplicated: usize,
    zero: usize,
    non_finite: usize,
    bad_index: usize,
    extras_refused: usize,
    extras_judged: usize,
    extras_invalid: usize,
    scaled: usize,
    permuted: usize,
    wrong: usize,
    /// Wrong verdicts per mutation kind.
    wrong_by_kind: BTreeMap<String, usize>,
    failures: Vec<String>,
}

impl Tally {
    fn fail(&mut self, msg: String) {
        self.wrong += 1;
        let kind = msg.split(':').next().unwrap_or_default().to_string();
        *self.wrong_by_kind.entry(kind).or_default() += 1;
        if self.failures.len() < 5 {
            self.failures.push(msg);
        }
    }

    fn assert_exercised(&self, what: &str, min_witnesses: usize) {
        eprintln!("{what}: {self:#?}");
        assert!(
            self.wrong == 0,
            "{what}: {} wrong verdicts ({:?}), the first:\n{}",
            self.wrong,
            self.wrong_by_kind,
            self.failures.join("\n")
        );
        let w = self.witnesses;
        assert!(w >= min_witnesses, "{what}: only {w} witnesses");
        for (kind, n, min) in [
            ("rotated out of the cone", self.rotated_out, 4 * 7 * w),
            ("negated", self.negated, 7 * w),
            ("moved to a cone without it", self.moved, 14 * w),
            ("positive combination lost", self.sign_lost, 10 * w),
            ("duplicated", self.duplicated, 42 * w),
            ("zero", self.zero, 7 * w),
            ("non-finite", self.non_finite, 4 * 7 * w),
            (
                "index outside 0..4",
                self.bad_index,
                7 * BAD_INDICES.len() * w,
            ),
            ("scaled by 2^k", self.scaled, 7 * SCALES.len() * w),
            ("permuted", self.permuted, 10 * w),
        ] {
            assert!(n >= min, "{what}: only {n} mutations {kind} (< {min})");
        }
    }
}

fn wide(v: Vec3) -> [f64; 3] {
    [v.x, v.y, v.z].map(f64::from)
}

fn narrow(a: [f64; 3]) -> Vec3 {
    Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = dot(a, a).sqrt();
    a.map(|x| x / n)
}

/// An orthonormal frame (axis first).
type Frame = ([f64; 3], [f64; 3], [f64; 3]);

/// An orthonormal frame `(n̂, u, v)` with `u` along the part of `f`
/// orthogonal to `n` (a random tangent when `f` is on the axis).
fn frame<R: Rng>(rng: &mut R, n: Vec3, f: Vec3) -> Frame {
    let n = unit(wide(n));
    let tangent = |a: [f64; 3]| {
        let d = dot(a, n);
        [a[0] - d * n[0], a[1] - d * n[1], a[2] - d * n[2]]
    };
    let f = wide(f);
    let mut t = tangent(f);
    if dot(t, t).sqrt() <= 1e-6 * dot(f, f).sqrt() {
        t = loop {
            let t = tangent(random_unit(rng));
            if dot(t, t) > 1e-2 {
                break t;
            }
        };
    }
    let u = unit(t);
    let v = [
        n[1] * u[2] - n[2] * u[1],
        n[2] * u[0] - n[0] * u[2],
        n[0] * u[1] - n[1] * u[0],
    ];
    (n, u, v)
}

/// The force of length `len` at angle `beta` from `n̂`, azimuth `phi` from
/// `u` in the frame.
fn at_angle(frame: Frame, len: f64, beta: f64, phi: f64) -> Vec3 {
    let (n, u, v) = frame;
    let (sb, cb) = beta.sin_cos();
    let (sp, cp) = phi.sin_cos();
    narrow([0, 1, 2].map(|i| len * (cb * n[i] + sb * (cp * u[i] + sp * v[i]))))
}

/// Judges one mutation: the library must say `Ok(true)` exactly when
/// `demand` is `Some(true)`, `Ok(false)` when `Some(false)`, and in every
/// case never `Ok(true)` against the exact check. Returns whether it was
/// judged without fault.
fn judge(t: &mut Tally, g: &Grasp, w: &ClosureWitness, demand: Option<bool>, kind: &str) -> bool {
    let exact = witness_proves_closure(g, w);
    let got = verify_closure_witness(g, w);
    let ok = match (got, demand) {
        (Ok(v), Some(d)) => v == d && (!v || exact),
        (Ok(v), None) => !v || exact,
        (Err(_), _) => false,
    };
    if !ok {
        t.fail(format!(
            "{kind}: library {got:?}, exact {exact}, demanded {demand:?}: {g:?} {w:?}"
        ));
    }
    ok
}

/// Entry `j`'s contact, a frame about its normal through its force, the
/// force's length and the cone's half-angle.
fn cone_of<R: Rng>(
    rng: &mut R,
    g: &Grasp,
    w: &ClosureWitness,
    j: usize,
) -> (graspspan::Contact, Frame, f64, f64) {
    let c = g.contacts[w.contacts[j]];
    let f = w.forces[j];
    let fr = frame(rng, c.normal, f);
    (c, fr, dot(wide(f), wide(f)).sqrt(), f64::from(c.mu).atan())
}

/// A force rotated just past its cone's boundary, confirmed outside.
fn rotate_out<R: Rng>(t: &mut Tally, rng: &mut R, g: &Grasp, w: &ClosureWitness) {
    for j in 0..WITNESS_FORCES {
        let (c, fr, len, boundary) = cone_of(rng, g, w, j);
        for past in PAST {
            let mut m = *w;
            m.forces[j] = at_angle(fr, len, boundary + past, rng.gen_range(-0.1..0.1));
            if force_in_cone(m.forces[j], c.normal, c.mu) {
                t.rotated_unconfirmed += 1;
                continue;
            }
            if judge(t, g, &m, Some(false), "rotated out of its cone") {
                t.rotated_out += 1;
            }
        }
    }
}

/// A force negated, confirmed outside its cone.
fn negate(t: &mut Tally, g: &Grasp, w: &ClosureWitness) {
    for j in 0..WITNESS_FORCES {
        let c = g.contacts[w.contacts[j]];
        let mut m = *w;
        m.forces[j] = -w.forces[j];
        if force_in_cone(m.forces[j], c.normal, c.mu) {
            t.fail(format!("negated, inside its cone: force {j} of {w:?}"));
            continue;
        }
        if judge(t, g, &m, Some(false), "negated") {
            t.negated += 1;
        }
    }
}

/// A force moved to each other contact; judged refused where that cone
/// does not hold it exactly, for soundness only where it does.
fn move_force(t: &mut Tally, g: &Grasp, w: &ClosureWitness) {
    for j in 0..WITNESS_FORCES {
        for k in 0..4 {
            if k == w.contacts[j] {
                continue;
            }
            let mut m = *w;
            m.contacts[j] = k;
            let c = g.contacts[k];
            if force_in_cone(w.forces[j], c.normal, c.mu) {
                t.moved_still_inside += 1;
                judge(t, g, &m, None, "moved inside another cone");
            } else if judge(t, g, &m, Some(false), "moved to a cone without it") {
                t.moved += 1;
            }
        }
    }
}

/// A force replaced by other forces of the same cone (confirmed inside it
/// exactly): refused where the exact check finds the positive null
/// combination lost, for soundness only where it holds.
fn same_cone_replacements<R: Rng>(t: &mut Tally, rng: &mut R, g: &Grasp, w: &ClosureWitness) {
    for j in 0..WITNESS_FORCES {
        let (c, fr, len, boundary) = cone_of(rng, g, w, j);
        for (beta, phi) in [
            (0.0, 0.0),
            (0.5, 0.0),
            (0.9, std::f64::consts::PI),
            (0.5, std::f64::consts::PI),
            (0.9, std::f64::consts::FRAC_PI_2),
            (0.9, -std::f64::consts::FRAC_PI_2),
        ] {
            let mut m = *w;
            m.forces[j] = at_angle(fr, len, beta * boundary, phi);
            if !force_in_cone(m.forces[j], c.normal, c.mu) || m.forces[j] == w.forces[j] {
                continue;
            }
            if witness_proves_closure(g, &m) {
                t.same_cone_still_valid += 1;
                judge(t, g, &m, None, "same cone, still a witness");
            } else if judge(t, g, &m, Some(false), "same cone, combination lost") {
                t.sign_lost += 1;
            }
        }
    }
}

/// Entry `j` made a copy (or a doubled copy) of entry `k`: rank below 6.
fn duplicate(t: &mut Tally, g: &Grasp, w: &ClosureWitness) {
    for j in 0..WITNESS_FORCES {
        for k in 0..WITNESS_FORCES {
            if j == k {
                continue;
            }
            for factor in [1.0f32, 2.0] {
                let mut m = *w;
                m.contacts[j] = w.contacts[k];
                m.forces[j] = w.forces[k] * factor;
                // Without extras a duplicate leaves six distinct wrenches,
                // too few to span positively; with extras the set may
                // still span, and then the exact check decides.
                if witness_proves_closure(g, &m) {
                    if w.extras == 0 {
                        t.fail(format!(
                            "duplicate passes the exact check: {j} <- {k} of {w:?}"
                        ));
                    } else {
                        judge(t, g, &m, None, "duplicated, extras still span");
                    }
                } else if judge(t, g, &m, Some(false), "duplicated") {
                    t.duplicated += 1;
                }
            }
        }
    }
}

/// Zero, NaN and infinite forces.
fn degenerate(t: &mut Tally, g: &Grasp, w: &ClosureWitness) {
    for j in 0..WITNESS_FORCES {
        let f = w.forces[j];
        let mut zero = *w;
        zero.forces[j] = Vec3::ZERO;
        if judge(t, g, &zero, Some(false), "zero force") {
            t.zero += 1;
        }
        for bad in [
            Vec3::new(f32::NAN, f32::NAN, f32::NAN),
            Vec3::new(f.x, f32::NAN, f.z),
            Vec3::new(f32::INFINITY, f.y, f.z),
            Vec3::new(f.x, f.y, f32::NEG_INFINITY),
            f * f32::INFINITY,
        ] {
            let mut m = *w;
            m.forces[j] = bad;
            if judge(t, g, &m, Some(false), "non-finite force") {
                t.non_finite += 1;
            }
        }
    }
}

/// Contact indices outside `0..4`.
fn bad_indices(t: &mut Tally, g: &Grasp, w: &ClosureWitness) {
    for j in 0..WITNESS_FORCES {
        for i in BAD_INDICES {
            let mut m = *w;
            m.contacts[j] = i;
            let got = verify_closure_witness(g, &m);
            if got != Err(Error::InvalidWitnessContact { entry: j })
                || witness_proves_closure(g, &m)
            {
                t.fail(format!("index outside 0..4: {i} at entry {j}, {got:?}"));
            } else {
                t.bad_index += 1;
            }
        }
    }
}

/// One force scaled by an exact power of two, confirmed valid exactly.
fn scale(t: &mut Tally, g: &Grasp, w: &ClosureWitness) {
    for j in 0..WITNESS_FORCES {
        for k in SCALES {
            let s = 2f32.powi(k);
            let mut m = *w;
            m.forces[j] = w.forces[j] * s;
            let exact_scaling = m.forces[j] * (1.0 / s) == w.forces[j]
                && [m.forces[j].x, m.forces[j].y, m.forces[j].z]
                    .iter()
                    .all(|v| *v == 0.0 || v.is_normal());
            if !exact_scaling {
                continue;
            }
            if !witness_proves_closure(g, &m) {
                t.fail(format!("scaled, fails the exact check: 2^{k} on {w:?}"));
            } else if judge(t, g, &m, Some(true), "scaled by a power of two") {
                t.scaled += 1;
            }
        }
    }
}

/// The seven entries permuted: every cyclic shift, the reversal and random
/// shuffles, each confirmed valid exactly.
fn permute<R: Rng>(t: &mut Tally, rng: &mut R, g: &Grasp, w: &ClosureWitness) {
    let mut orders: Vec<[usize; 7]> = (1..7)
        .map(|s| core::array::from_fn(|j| (j + s) % 7))
        .collect();
    orders.push(core::array::from_fn(|j| 6 - j));
    for _ in 0..4 {
        let mut o: [usize; 7] = core::array::from_fn(|j| j);
        o.shuffle(rng);
        orders.push(o);
    }
    for o in orders {
        let m = ClosureWitness {
            contacts: o.map(|j| w.contacts[j]),
            forces: o.map(|j| w.forces[j]),
            ..*w
        };
        if !witness_proves_closure(g, &m) {
            t.fail(format!("permuted, fails the exact check: {o:?} of {w:?}"));
        } else if judge(t, g, &m, Some(true), "permuted") {
            t.permuted += 1;
        }
    }
}

/// Checks the witness of a force-closure answer and judges its mutations.
fn exercise<R: Rng>(t: &mut Tally, rng: &mut R, g: &Grasp, w: &ClosureWitness, name: &str) {
    t.witnesses += 1;
    let (library, exact) = (verify_closure_witness(g, w), witness_proves_closure(g, w));
    if library != Ok(true) || !exact {
        t.fail(format!(
            "witness of force_closure: {name}, library {library:?}, exact {exact}: {w:?}"
        ));
        return;
    }
    rotate_out(t, rng, g, w);
    negate(t, g, w);
    move_force(t, g, w);
    same_cone_replacements(t, rng, g, w);
    duplicate(t, g, w);
    degenerate(t, g, w);
    bad_indices(t, g, w);
    scale(t, g, w);
    permute(t, rng, g, w);
    extra_mutations(t, rng, g, w);
}

/// The mutations of a witness's extras (module docs).
fn extra_mutations<R: Rng>(t: &mut Tally, rng: &mut R, g: &Grasp, w: &ClosureWitness) {
    for k in 0..w.extras {
        for bad in [-w.extra_weights[k], 0.0, f32::NAN, f32::INFINITY] {
            let mut m = *w;
            m.extra_weights[k] = bad;
            if witness_proves_closure(g, &m) {
                t.fail(format!(
                    "bad weight passes the exact check: {bad} at {k} of {w:?}"
                ));
            } else if judge(t, g, &m, Some(false), "extra weight not positive") {
                t.extras_refused += 1;
            }
        }
        let c = g.contacts[w.extra_contacts[k]];
        let f = w.extra_forces[k];
        let fr = frame(rng, c.normal, f);
        let (len, boundary) = (dot(wide(f), wide(f)).sqrt(), f64::from(c.mu).atan());
        let mut outside = vec![-f];
        outside.extend(PAST.map(|past| at_angle(fr, len, boundary + past, 0.0)));
        for out in outside {
            if force_in_cone(out, c.normal, c.mu) {
                continue;
            }
            let mut m = *w;
            m.extra_forces[k] = out;
            if judge(t, g, &m, Some(false), "extra force out of its cone") {
                t.extras_refused += 1;
            }
        }
        for i in BAD_INDICES {
            let mut m = *w;
            m.extra_contacts[k] = i;
            let got = verify_closure_witness(g, &m);
            if got
                != Err(Error::InvalidWitnessContact {
                    entry: WITNESS_FORCES + k,
                })
            {
                t.fail(format!(
                    "extra index outside 0..4: {i} at extra {k}, {got:?}"
                ));
            } else {
                t.extras_invalid += 1;
            }
        }
        let mut doubled = *w;
        doubled.extra_weights[k] *= 2.0;
        let exact = witness_proves_closure(g, &doubled);
        if judge(
            t,
            g,
            &doubled,
            (!exact).then_some(false),
            "extra weight doubled",
        ) {
            t.extras_judged += 1;
        }
    }
    for count in 0..w.extras {
        let mut m = *w;
        m.extras = count;
        let exact = witness_proves_closure(g, &m);
        if judge(t, g, &m, (!exact).then_some(false), "extras dropped") {
            t.extras_judged += 1;
        }
    }
    if w.extras > 0 {
        for count in [WITNESS_EXTRAS + 1, 64, usize::MAX] {
            let mut m = *w;
            m.extras = count;
            let got = verify_closure_witness(g, &m);
            if got != Err(Error::InvalidWitnessExtras { count }) || witness_proves_closure(g, &m) {
                t.fail(format!("extra count {count}: {got:?}"));
            } else {
                t.extras_invalid += 1;
            }
        }
    }
}

#[test]
fn reference_witnesses_pass_and_their_mutations_get_the_exact_verdict() {
    let mut t = Tally::default();
    let mut r = rng(0x5717_0001);
    let mut not_witnessed = Vec::new();
    for l in graspspan_testkit::load_reference()
        .iter()
        .filter(|l| l.closure == 1)
    {
        match force_closure(&l.grasp) {
            Ok(Closure::ForceClosure { witness }) => exercise(
                &mut t,
                &mut r,
                &l.grasp,
                &witness,
                &format!("line {}", l.line),
            ),
            other => not_witnessed.push((l.line, other)),
        }
    }
    assert!(
        not_witnessed.is_empty(),
        "label-1 grasps without a witness: {not_witnessed:?}"
    );
    t.assert_exercised("reference", 700);
}

#[test]
fn random_witnesses_pass_and_their_mutations_get_the_exact_verdict() {
    let mut t = Tally::default();
    let mut r = rng(0x5717_0002);
    let mut drawn = 0;
    while t.witnesses < 400 && drawn < 20_000 {
        let g = match drawn % 3 {
            0 => sphere_grasp(&mut r),
            1 => box_grasp(&mut r),
            _ => mixed_mu_grasp(&mut r),
        };
        drawn += 1;
        if let Ok(Closure::ForceClosure { witness }) = force_closure(&g) {
            exercise(&mut t, &mut r, &g, &witness, &format!("draw {drawn}"));
        }
    }
    t.assert_exercised("random", 400);
}

/// Grasps where every 7-point simplex of wrenches the searches reach has
/// the origin on a face, one a line: a name, then the f32 bit patterns of
/// position, normal and mu of each contact; their witnesses need extra
/// forces.
const FACE_LAYOUTS: &str = "\
coplanar, one contact frictionless: c1323702 bfb67133 be51583c 3f7e903b 3da676e2 3d8aae03 00000000 c11231ea 409b8578 3fbe764f 3f44c677 bf20b06c bdfc490f 3e222496 4021731a 40cdd85d 401c2047 bf0bea68 bf4e19ac be6c0b1e 3f096dab 40d04dc9 be31815f 3f72ea78 bf7f0a51 bd7582b6 bd7f7fc0 3deccaaf\n\
two frictionless contacts opposed on one line: 40ae091b 40ceb661 40077e87 bef6fe6a bf525a4f 3e9b62e9 3f0a472d c0d47fad c10ce4c5 40a6edd2 3ef6fe6a 3f525a4f be9b62e9 3ee2a217 c0b6a5e9 bff9b49c c0d1ce6f 3ec58799 3de4d9b8 3f6a713a 00000000 3fdf0cd8 3e541093 41320f3d bec58799 bde4d9b8 bf6a713a 00000000\n\
two frictionless contacts opposed on one line: 3fce5ae7 40f3c975 c0dad235 bd000821 bf370eac 3f32c777 00000000 3f99948f bfe82766 4017e6a2 3d000821 3f370eac bf32c777 00000000 40648562 c0544e8f c025b9b3 bea80bb9 3f716bbb 3d5dc852 3f5f10a9 c00f55d1 4060e58f c0f63731 3f0d8218 bdbdf290 3f54023a 3f5584b1\n\
two frictionless contacts opposed on one line, 1e-7 rad off: 4009f43b 401c93d7 3fdc0ba5 bf4fdddc 3e260cb5 bf0f8aa5 3f1e8d12 bf1e99b5 4043de13 bf207ff5 3f4fddd9 be260cbb 3f0f8aa5 3f51e86a 3e1d9d67 4072f9c3 3fde5577 3ec7d32c bf103f82 bf3a671b 00000000 3fcaf4d1 3fdd60eb bf6f1d16 bec7d32d 3f103f84 3f3a671d 00000000\n\
coplanar, one contact frictionless: 409acd52 bf78c982 c1026079 bebce4cd 3d391f39 3f6da8c5 3f2d4abf 40e74701 400f2305 3f32f3f8 bf3f7b66 beed654e bef32873 3e600d56 3e27f1eb bed3e028 40633308 3ebea066 bd316277 bf6d5611 00000000 40db9045 400c5b59 3f9f6a20 bf309e79 bee9de4d bf0fc39c 3f0e3431\n\
two frictionless contacts opposed on one line: 3f92462a 40076abb bf619252 bf56cf88 be8e88fc beef46ca 00000000 bf668325 3fb810f0 c00138e1 3f56cf88 3e8e88fc 3eef46ca 00000000 3f59d343 402fe7f8 bfc363f9 bf196fab bf4c4ae7 3d807775 4181aa4f bf61f8cc 401c9569 bfa4f114 3f5314d3 bf0ccf43 be07d7a3 3f789059\n\
";

/// The grasps of [`FACE_LAYOUTS`] with their names.
fn face_layouts() -> Vec<(&'static str, Grasp)> {
    FACE_LAYOUTS
        .lines()
        .map(|line| {
            let (name, words) = line.split_once(": ").unwrap();
            (name, graspspan_testkit::grasp_of_hex(words))
        })
        .collect()
}

#[test]
fn face_layouts_get_extended_witnesses_and_their_mutations_the_exact_verdict() {
    let mut t = Tally::default();
    let mut r = rng(0x5717_0003);
    let mut extended = 0;
    let layouts = face_layouts();
    for (name, g) in &layouts {
        match force_closure(g) {
            Ok(Closure::ForceClosure { witness }) => {
                extended += usize::from(witness.extras > 0);
                exercise(&mut t, &mut r, g, &witness, name);
            }
            other => t.fail(format!("{name}: not witnessed, {other:?}")),
        }
    }
    assert_eq!((extended, layouts.len()), (6, 6), "witnesses with extras");
    assert!(t.extras_refused >= 6 * 4, "{t:?}");
    assert!(t.extras_invalid >= 6 * (7 + 3), "{t:?}");
    assert!(t.extras_judged >= 6 * 2, "{t:?}");
    t.assert_exercised("face layouts", 6);
}
