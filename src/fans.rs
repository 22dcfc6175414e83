//! Section V-A, Lemma 3.1, for the four torque tests at once: the quick
//! "spans" proof of three well-conditioned fans, one lane per test.
//!
//! The torque test about `p_k` sees the fans of the contacts `OTHERS[k]`
//! with levers `p_j − p_k`. Lane `k` of the three slots below holds them,
//! and every quantity is formed with the same IEEE f32 operations, in the
//! same order, as the one-test-at-a-time code of the crate's `torque`
//! module (`Shape::of_lever` and `fan_pair_spans`), so a lane decides bit
//! for bit as that code does. The classification of each set into a clear
//! fan, a wide fan (its inner fan), a whole plane or anything else is a
//! mask per lane; a branch only skips work that no lane needs (the wide
//! fans' edges, the whole-plane checks, the second and third fan as Lemma
//! 3.1's pair once every wanted lane is decided), so the lanes' verdicts
//! do not depend on their neighbours. A lane in which some set is neither
//! a fan nor a whole plane (a half-plane, `{0}`, a set near a boundary
//! between the shapes, a lever out of range) is left to the one-test code,
//! which treats those cases.

use crate::cone::FourCones;
use crate::math::lanes::{and, any, map2, mask, or, permuted, sqrt, Lanes, Mask, V3s};
use crate::screen::{pick, Levers};
use crate::torque::three_fans_span;

/// Threshold of the quick proofs on products of unit vectors (the one-test
/// code's).
const QUICK_MARGIN: f32 = 1e-4;

/// The quick proofs of the four torque tests of a grasp: entry `k` is true
/// when the test about `p_k` is proven to span, exactly when the one-test
/// code (`three_span_quickly`) proves it. `levers` are the grasp's
/// [`crate::screen::Block::of_origins`] levers about lane `k`'s contact (`levers(0)`),
/// the same f32 differences `p_j − p_k` and squared norms the one-test code
/// forms.
pub(crate) fn quick_about_each(levers: &Levers<4>, cones: &FourCones) -> [bool; 4] {
    let (r, r2) = levers.lanes();
    let sets = [0, 1, 2].map(|slot| Sets::of_slot(pick(r, slot), pick(r2, slot), cones, slot));
    let [a, b, c] = &sets;
    // Three fans: Lemma 3.1 with each fan's two edges.
    let all_fans = and(&and(&a.fan, &b.fan), &c.fan);
    let lemma = three_fans_span(
        [&a.plus, &a.minus],
        [&b.plus, &b.minus],
        [&c.plus, &c.minus],
        &all_fans,
    );
    let fans_span = and(&all_fans, &lemma);
    // A whole plane among them (the first one decides, as in the one-test
    // code): the other sets must reach both of its sides.
    let mut planes_span = [0; 4];
    // Most grasps have no whole-plane set at all: then the planes' checks
    // are skipped.
    let planes = sets.each_ref().map(|s| any(&s.plane));
    if planes.contains(&true) {
        // The planes' unit normals: the levers' directions, formed only
        // for the slots that are a plane in some lane (no other slot's
        // normal is read).
        let normals = [0, 1, 2].map(|s| {
            if *pick(&planes, s) {
                let inv_r = sqrt(pick(r2, s)).map(|r| 1.0 / r);
                pick(r, s).scale(&inv_r)
            } else {
                V3s::ZERO
            }
        });
        let mut earlier_plane = [0; 4];
        for p in 0..3 {
            // A slot that is a plane in no lane changes nothing.
            if !*pick(&planes, p) {
                continue;
            }
            let plane = &pick(&sets, p).plane;
            let first = and(plane, &earlier_plane.map(|e| !e));
            // A slot that is the first plane of no lane decides nothing.
            if any(&first) {
                let crossed = plane_is_crossed(&sets, &normals, &planes, p);
                planes_span = or(&planes_span, &and(&first, &crossed));
            }
            earlier_plane = or(&earlier_plane, plane);
        }
    }
    or(&fans_span, &planes_span).map(|m| m != 0)
}

/// One slot of the four tests: lane `k` holds the set of contact
/// `OTHERS[k][slot]` about `p_k` as the one-test code classifies it: a
/// fan's two unit edges where `fan` is set, a whole plane (orthogonal to
/// the lever) where `plane` is set, anything else where neither is.
struct Sets {
    plus: V3s<4>,
    minus: V3s<4>,
    fan: Mask<4>,
    plane: Mask<4>,
}

/// The contact of slot `slot` in lane `k`: `OTHERS[k][slot]`.
const SLOT_CONTACTS: [[usize; 4]; 3] = [[1, 0, 0, 0], [2, 2, 1, 1], [3, 3, 3, 2]];

impl Sets {
    /// The fans of slot `slot` (`Shape::of_lever` of the one-test code,
    /// lane by lane), for its levers `r` and their squared norms `r2`.
    #[inline(always)]
    fn of_slot(r: &V3s<4>, r2: &Lanes<4>, cones: &FourCones, slot: usize) -> Sets {
        let r = *r;
        let contacts = pick(&SLOT_CONTACTS, slot);
        let axis = cones.axis.permuted(contacts);
        let s = permuted(&cones.sin_half_angle, contacts);
        let m = r.cross(&axis);
        let m2 = m.norm_squared();
        let r2 = *r2;
        let ss = map2(&s, &s, |a, b| a * b);
        let h2 = map2(&m2, &map2(&ss, &r2, |a, b| a * b), |a, b| a - b);
        // The one-test code's chain of cases, as masks.
        let valid = and(&test(&r2, |r2| r2 > 1e-30), &test(&r2, |r2| r2 < 1e30));
        let plane_bound = map2(&s.map(|s| -0.04 * s), &s, |a, s| a * s);
        let plane = and(
            &and(&valid, &test(&ss, |ss| ss >= 1e-6)),
            &test2(&h2, &map2(&plane_bound, &r2, |a, r2| a * r2), |h2, b| {
                h2 <= b
            }),
        );
        let fanable = and(
            &and(&valid, &plane.map(|p| !p)),
            &test2(&m2, &r2.map(|r2| 0.01 * r2), |m2, b| m2 >= b),
        );
        let clear = and(
            &fanable,
            &test2(&h2, &m2.map(|m2| 0.25 * m2), |h2, b| h2 >= b),
        );
        let wide = and(
            &and(&fanable, &clear.map(|c| !c)),
            &test2(&h2, &m2.map(|m2| 0.24 * m2), |h2, b| h2 <= b),
        );
        let rm = r.cross(&m);
        // Clear fans: unit edges t±/|m|².
        let inv = m2.map(|m2| 1.0 / m2);
        let clear_hm = m.scale(&map2(&sqrt(&h2), &inv, |h, inv| h * inv));
        let clear_side = rm.scale(&map2(&s, &inv, |s, inv| s * inv));
        // Wide fans, half-planes and planes near the boundary: the inner fan
        // of half-angle atan 1.7 about m. The band 0.24 <= h²/|m|² < 0.25
        // is rare, so the wide edges are formed only when a lane is in it
        // (the other lanes take the clear edges either way).
        let (hm, side) = if any(&wide) {
            let inv_m = sqrt(&m2).map(|m| 1.0 / m);
            let inv_r = sqrt(&r2).map(|r| 1.0 / r);
            let wide_hm = m.scale(&inv_m.map(|i| 0.5 * i));
            let wide_side = rm.scale(&map2(&inv_m.map(|i| 0.85 * i), &inv_r, |a, b| a * b));
            (
                clear_hm.select(&wide, &wide_hm),
                clear_side.select(&wide, &wide_side),
            )
        } else {
            (clear_hm, clear_side)
        };
        Sets {
            plus: hm.add(&side),
            minus: hm.sub(&side),
            fan: or(&clear, &wide),
            plane,
        }
    }
}

/// Lanes where slot `p`'s set is a plane that the other two sets reach on
/// both sides (`plane_is_crossed` of the one-test code): a fan by an edge
/// beyond the margin, another plane unless it is the same plane; any other
/// set fails the lane. `normals`: the slots' unit levers, the planes'
/// normals, formed where `planes` says the slot is a plane in some lane.
#[inline(always)]
fn plane_is_crossed(
    sets: &[Sets; 3],
    normals: &[V3s<4>; 3],
    planes: &[bool; 3],
    p: usize,
) -> Mask<4> {
    let normal = pick(normals, p);
    let (mut above, mut below, mut known) = ([0; 4], [0; 4], [u32::MAX; 4]);
    for (i, ((set, other), &plane)) in sets.iter().zip(normals).zip(planes).enumerate() {
        if i == p {
            continue;
        }
        let (d1, d2) = (normal.dot(&set.plus), normal.dot(&set.minus));
        let fan_above = or(
            &test(&d1, |d| d > QUICK_MARGIN),
            &test(&d2, |d| d > QUICK_MARGIN),
        );
        let fan_below = or(
            &test(&d1, |d| d < -QUICK_MARGIN),
            &test(&d2, |d| d < -QUICK_MARGIN),
        );
        // Another plane counts on both sides unless it is the same plane;
        // a slot that is a plane in no lane has no normal, and needs none.
        let plane_both = if plane {
            let both = test(&other.cross(normal).norm_squared(), |q| q > QUICK_MARGIN);
            and(&set.plane, &both)
        } else {
            [0; 4]
        };
        above = or(&above, &or(&and(&set.fan, &fan_above), &plane_both));
        below = or(&below, &or(&and(&set.fan, &fan_below), &plane_both));
        known = and(&known, &or(&set.fan, &set.plane));
    }
    and(&known, &and(&above, &below))
}

/// Lanes where `f(a)` holds.
#[inline(always)]
fn test(a: &Lanes<4>, f: impl Fn(f32) -> bool) -> Mask<4> {
    a.map(|a| mask(f(a)))
}

/// Lanes where `f(a, b)` holds.
#[inline(always)]
fn test2(a: &Lanes<4>, b: &Lanes<4>, f: impl Fn(f32, f32) -> bool) -> Mask<4> {
    let mut out = [0; 4];
    for ((o, &a), &b) in out.iter_mut().zip(a).zip(b) {
        *o = mask(f(a, b));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cone::FrictionCone;
    use crate::math::Vec3;
    use crate::screen::{Block, OTHERS};

    /// Lane `k` decides exactly as the one-test quick proof on the sets
    /// about `p_k`, over grasps with fans, planes (wide cones, levers along
    /// axes), half-planes, `{0}` and levers at the range limits. Both share
    /// Lemma 3.1's code (`three_fans_span`, held to the lemma in f64 by its
    /// own test), so what this holds alike is the lanes' classification of
    /// the sets, their fan edges and the whole-plane checks.
    #[test]
    fn lanes_decide_as_the_one_test_proof() {
        use crate::torque::three_span_quickly;
        use rand::{Rng, SeedableRng};
        use rand_chacha::ChaCha8Rng;
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let v = |rng: &mut ChaCha8Rng| {
            Vec3::new(
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
            )
        };
        let (mut spans, mut not) = (0, 0);
        for _ in 0..200_000 {
            let scale = 10f32.powi(rng.gen_range(-16..=16));
            let positions: [Vec3; 4] = core::array::from_fn(|_| v(&mut rng) * scale);
            let cones: [FrictionCone; 4] = core::array::from_fn(|i| {
                let mu = [0.0, 0.18, 0.5, 1.0, 3.0][rng.gen_range(0..5)];
                // Some normals along a lever (whole planes, half-planes).
                let n = match rng.gen_range(0..4) {
                    0 => positions[(i + 1) % 4] - positions[i],
                    _ => v(&mut rng),
                };
                let c = crate::Contact::new(positions[i], n, mu);
                FrictionCone::of_contact(&c, i).unwrap_or(FrictionCone::PLACEHOLDER)
            });
            // Only the positions enter the block's levers; the cones above
            // carry the normals and friction.
            let grasp = crate::Grasp::new(core::array::from_fn(|i| {
                crate::Contact::new(positions[i], Vec3::new(0.0, 0.0, 1.0), 0.5)
            }));
            let four = FourCones::of(&cones);
            let lanes = quick_about_each(&Block::of_origins(&grasp).levers(0), &four);
            for (k, &quick) in lanes.iter().enumerate() {
                let others = OTHERS[k].map(|j| (positions[j] - positions[k], &cones[j]));
                assert_eq!(
                    quick,
                    three_span_quickly(others),
                    "{positions:?} {cones:?} {k}"
                );
                if quick {
                    spans += 1;
                } else {
                    not += 1;
                }
            }
        }
        assert!(spans > 50_000 && not > 50_000, "{spans} {not}");
    }

    #[test]
    fn slots_hold_the_other_contacts_in_order() {
        for (slot, contacts) in SLOT_CONTACTS.iter().enumerate() {
            for (k, &j) in contacts.iter().enumerate() {
                assert_eq!(j, OTHERS[k][slot]);
            }
        }
    }
}
