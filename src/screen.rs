//! The cheap-certificate screen in front of the five tests of Section III.
//!
//! Most grasps that fail the filter fail it by a wide margin, and a direction
//! that is cheap to form already separates their sets (Lemma 3.2). Before the
//! general analysis of Sections IV and V, the screen tries one such candidate
//! per test:
//! - forces: the sum of the unit normals `Σ n̂_i`;
//! - torques about `p_k`: the direction making equal angles with the three
//!   unit central torques `m̂_j`, `m_j = (p_j − p_k) × n̂_j` (the bisector of
//!   contact `j`'s fan lies along `m_j`, Section V), oriented toward them.
//!
//! A candidate is accepted only if it lies *strictly* inside every dual cone,
//! by a margin that covers the rounding of the check, in squared,
//! division-free and square-root-free form (normals of any length `|n|`,
//! `sin²θ = mu²/(1+mu²)`):
//! - force, for every contact: `d = v·n > 0` and `d² >= (sin²θ + M)·|v|²·|n|²`;
//! - torque, for every other contact: with `r = p_j − p_k`, `u = v × r`,
//!   `e = u·n > 0` and `e² >= sin²θ·|u|²·|n|² + M·|v|²·|r|²·|n|²`;
//!
//! with `M` = [`SCREEN_MARGIN`]. Each computed quantity is within a few
//! ulp (`2^-24` relative to `|v|·|n|`, resp. `|v|·|r|·|n|`) of its exact
//! value, and the range guards below keep every product clear of underflow
//! and overflow; so the check's total rounding is below `30·2^-24 ≈ 1.8e-6`
//! in the units of `M`, and an accepted `v` satisfies the *exact*
//! inequalities with margin `M − 1.8e-6 > 0`: it lies inside every exact dual
//! cone, at a positive distance. Normalising it for output (a relative change
//! below `2^-22`) keeps it inside. So every certificate the screen returns
//! passes the kernel's own acceptance (the published check with
//! [`crate::certificate::KERNEL_SLACK`] and the dual-distance check) with
//! room to spare — the screen is at least as strict as the kernel, and its
//! "does not span" is as sound. A candidate that fails costs only its check;
//! the general test then decides as before.
//!
//! Guards (outside them no candidate is accepted): every `|n|²` in
//! `[1e-6, 1e6]`, the torque test's three `|r|²` and the candidate's `|v|²`
//! in `[1e-12, 1e12]`, so every product of the checks lies in `[1e-30, 1e30]`, far from
//! f32 underflow and overflow.
//!
//! The screen is written on [`V3s`] lanes, with the same operations per lane,
//! so every layout gives identical answers: `L = 8` grasps at a time for the
//! batch; for one grasp, `L = 4` lanes holding its contacts in the four
//! orders of the torque tests ([`Block::of_origins`]), so that one pass
//! checks the first candidates of all four torque tests (the force test's
//! in lane 0) and a single branch follows, where testing them one after
//! another branched on each; `L = 1` for the batch's survivors.

use crate::contact::{Contact, Grasp};
use crate::math::lanes::{
    and, div, map2, map_mask, mask, or, rsqrt_estimate, shuffled, transpose, within, Lanes, Mask,
    V3s,
};
use crate::math::Vec3;

/// Margin of the screen's strict acceptance, in units of `|v|²·|n|²` (force)
/// or `|v|²·|r|²·|n|²` (torque); more than four times the check's rounding
/// (module docs).
pub const SCREEN_MARGIN: f32 = 8e-6;

/// The contacts other than `k`, for the torque test about `p_k`.
pub(crate) const OTHERS: [[usize; 3]; 4] = [[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]];

/// `L` validated grasps in structure-of-arrays form, with what every test of
/// the screen needs formed once: positions, normals with `|n|²` and a
/// weight `≈ 1/|n|`, and `sin²θ`. The levers of a torque test are formed
/// when it is reached ([`Block::levers`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Block<const L: usize> {
    positions: [V3s<L>; 4],
    normals: [V3s<L>; 4],
    weights: [Lanes<L>; 4],
    sin2: [Lanes<L>; 4],
    normals_in_range: Mask<L>,
    normals_squared: [Lanes<L>; 4],
    /// Lanes whose four contacts pass [`Grasp::validate`]'s rules (the
    /// same operations as its quick pass), in a block made by
    /// [`Block::of_any_grasps`]; no lane in any other block.
    pub valid: Mask<L>,
}

/// Lane `k` of a [`Block::of_origins`] block: contact `k` first, then
/// `OTHERS[k]` in order.
#[cfg(test)]
const ORIGIN_ORDER: [[usize; 4]; 4] = [[0, 1, 2, 3], [1, 0, 2, 3], [2, 0, 1, 3], [3, 0, 1, 2]];

impl Block<4> {
    /// One validated grasp in four lanes, lane `k` holding its contacts in
    /// the order `k, OTHERS[k]`: lane 0 is the grasp as given (the force
    /// test's lane), and `levers(0)` holds in lane `k` the levers of the
    /// torque test about `p_k`, the same f32 values in the same order as
    /// `levers(k)` of a one-lane block. So the four torque tests' candidates
    /// are formed and checked at once, each lane bit for bit as one by one.
    #[inline]
    pub fn of_origins(grasp: &Grasp) -> Block<4> {
        Block::of_contacts(&Contacts::of(grasp))
    }

    /// [`Block::of_origins`] of the grasp whose contacts are `c`: its
    /// per-contact quantities moved into the four orders by lane shuffles
    /// (exact), the same values as forming them in every order.
    #[inline(always)]
    pub fn of_contacts(c: &Contacts) -> Block<4> {
        // Slot `s` holds in lane `k` contact `ORIGIN_ORDER[k][s]`: slot 0 the
        // grasp as given, slot 1 `[1, 0, 0, 0]`, slot 2 `[2, 2, 1, 1]`,
        // slot 3 `[3, 3, 3, 2]`, as `shufps` selectors.
        const S1: i32 = 0b00_00_00_01;
        const S2: i32 = 0b01_01_10_10;
        const S3: i32 = 0b10_11_11_11;
        let slots = |a: &Lanes<4>| [*a, shuffled::<S1>(a), shuffled::<S2>(a), shuffled::<S3>(a)];
        let (p, n) = (&c.positions, &c.normals);
        Block {
            positions: [
                *p,
                p.shuffled::<S1>(),
                p.shuffled::<S2>(),
                p.shuffled::<S3>(),
            ],
            normals: [
                *n,
                n.shuffled::<S1>(),
                n.shuffled::<S2>(),
                n.shuffled::<S3>(),
            ],
            weights: slots(&c.weights),
            sin2: slots(&c.sin2),
            normals_in_range: [mask(c.normals_in_range); 4],
            normals_squared: slots(&c.normals_squared),
            valid: [0; 4],
        }
    }
}

/// A grasp's four contacts one per lane (lane `i`: contact `i`), with the
/// per-contact quantities of a [`Block`] formed once: the force test's
/// first candidate is checked on them, all four contacts in one pass, and
/// a grasp it does not reject gets its [`Block::of_contacts`] from them.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Contacts {
    positions: V3s<4>,
    normals: V3s<4>,
    weights: Lanes<4>,
    sin2: Lanes<4>,
    normals_squared: Lanes<4>,
    normals_in_range: bool,
    valid: bool,
}

impl Contacts {
    /// The contacts of a grasp, transposed: each contact read as the rows
    /// `(p, n.x)` and `(n, mu)`. Any grasp (an invalid one's lanes compute
    /// on its values, harmlessly): [`Contacts::valid`] tells whether it
    /// passes [`Grasp::validate`], and nothing else is to be read unless it
    /// does.
    #[inline(always)]
    pub fn of(grasp: &Grasp) -> Contacts {
        let head = |c: &Contact| [c.position.x, c.position.y, c.position.z, c.normal.x];
        let tail = |c: &Contact| [c.normal.x, c.normal.y, c.normal.z, c.mu];
        let [c0, c1, c2, c3] = &grasp.contacts;
        let [px, py, pz, _] = transpose(&[head(c0), head(c1), head(c2), head(c3)]);
        let [nx, ny, nz, mu] = transpose(&[tail(c0), tail(c1), tail(c2), tail(c3)]);
        let positions = V3s {
            x: px,
            y: py,
            z: pz,
        };
        let normals = V3s {
            x: nx,
            y: ny,
            z: nz,
        };
        let nn = normals.norm_squared();
        Contacts {
            positions,
            normals,
            weights: rsqrt_estimate(&nn),
            sin2: sin2_of(&mu),
            normals_squared: nn,
            normals_in_range: every(&within(&nn, 1e-6, 1e6)),
            valid: every(&looks_valid(&positions, &normals, &mu)),
        }
    }

    /// Whether the four contacts pass [`Grasp::validate`]'s rules (the
    /// same operations as its quick pass).
    #[inline(always)]
    pub fn valid(&self) -> bool {
        self.valid
    }

    /// The force test's first candidate `Σ n̂_i` and whether it is accepted:
    /// lane 0 of [`Block::force_certificate`] of the same grasp, bit for bit
    /// (the sum in the order `0 + n̂_0 + n̂_1 + n̂_2 + n̂_3`, the checks of
    /// [`Block::force_admits`] on each contact, here one per lane).
    #[inline(always)]
    pub fn force_certificate(&self) -> (Vec3, bool) {
        let units = self.normals.scale(&self.weights);
        let sum = |a: &Lanes<4>| (((0.0 + *pick(a, 0)) + *pick(a, 1)) + *pick(a, 2)) + *pick(a, 3);
        let v = Vec3::new(sum(&units.x), sum(&units.y), sum(&units.z));
        let vv = v.norm_squared();
        let d = V3s::<4>::of(v).dot(&self.normals);
        let bound = map2(
            &self.sin2.map(|s2| (s2 + SCREEN_MARGIN) * vv),
            &self.normals_squared,
            |a, nn| a * nn,
        );
        let all_inside = every(&strictly_inside(&d, &bound));
        let ok = self.normals_in_range & (1e-12..=1e12).contains(&vv) & all_inside;
        (v, ok)
    }
}

impl<const L: usize> Block<L> {
    /// The normals of contact slot 0 and their squared norms: in a
    /// [`Block::of_origins`] block, lane `i` holds contact `i`'s.
    #[inline(always)]
    pub fn first_normals(&self) -> (&V3s<L>, &Lanes<L>) {
        (pick(&self.normals, 0), pick(&self.normals_squared, 0))
    }
}

/// The levers `p_j − p_k` of the torque test about `p_k` (contacts
/// `OTHERS[k]`, in order), their squared norms, and the lanes where all
/// three are within the guard.
pub(crate) struct Levers<const L: usize> {
    about: usize,
    levers: [V3s<L>; 3],
    squared: [Lanes<L>; 3],
    in_range: Mask<L>,
}

impl<const L: usize> Levers<L> {
    /// The three levers (slot `s`: the contact `OTHERS[k][s]` in lane `k`
    /// of a [`Block::of_origins`] block's `levers(0)`) and their squared
    /// norms.
    #[inline(always)]
    pub fn lanes(&self) -> (&[V3s<L>; 3], &[Lanes<L>; 3]) {
        (&self.levers, &self.squared)
    }
}

impl<const L: usize> Block<L> {
    /// The block of `grasps` (each already validated), lane `l` holding
    /// grasp `l`.
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    #[cfg_attr(not(target_arch = "x86_64"), inline)]
    pub fn of_grasps(grasps: &[&Grasp; L]) -> Block<L> {
        Block::of_lanes::<false>(|l, i| pick(&pick(grasps, l).contacts, i))
    }

    /// The block of `grasps`, valid or not, with the lanes of the valid
    /// ones in [`Block::valid`] (the other lanes compute on their values,
    /// harmlessly: no result of theirs is to be read).
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    #[cfg_attr(not(target_arch = "x86_64"), inline)]
    pub fn of_any_grasps(grasps: &[&Grasp; L]) -> Block<L> {
        Block::of_lanes::<true>(|l, i| pick(&pick(grasps, l).contacts, i))
    }

    /// The block whose lane `l` holds, as its contact `i`, `contact(l, i)`
    /// (of a validated grasp).
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    #[cfg_attr(not(target_arch = "x86_64"), inline)]
    fn of_lanes<'a, const CHECK: bool>(contact: impl Fn(usize, usize) -> &'a Contact) -> Block<L> {
        let mut positions = [V3s::<L>::ZERO; 4];
        let mut normals = [V3s::<L>::ZERO; 4];
        let mut mu = [[0.0f32; L]; 4];
        for l in 0..L {
            for (i, ((p, n), m)) in positions
                .iter_mut()
                .zip(normals.iter_mut())
                .zip(mu.iter_mut())
                .enumerate()
            {
                let c = contact(l, i);
                p.set_lane(l, c.position);
                n.set_lane(l, c.normal);
                if let Some(m) = m.get_mut(l) {
                    *m = c.mu;
                }
            }
        }
        let valid_at = |i: usize| looks_valid(pick(&positions, i), pick(&normals, i), pick(&mu, i));
        let valid = if CHECK {
            and(
                &and(&valid_at(0), &valid_at(1)),
                &and(&valid_at(2), &valid_at(3)),
            )
        } else {
            [0; L]
        };
        let [n0, n1, n2, n3] = &normals;
        let normals_squared = [
            n0.norm_squared(),
            n1.norm_squared(),
            n2.norm_squared(),
            n3.norm_squared(),
        ];
        let [q0, q1, q2, q3] = &normals_squared;
        let normals_in_range = and(
            &and(&within(q0, 1e-6, 1e6), &within(q1, 1e-6, 1e6)),
            &and(&within(q2, 1e-6, 1e6), &within(q3, 1e-6, 1e6)),
        );
        let [m0, m1, m2, m3] = &mu;
        Block {
            positions,
            normals,
            weights: [
                rsqrt_estimate(q0),
                rsqrt_estimate(q1),
                rsqrt_estimate(q2),
                rsqrt_estimate(q3),
            ],
            sin2: [sin2_of(m0), sin2_of(m1), sin2_of(m2), sin2_of(m3)],
            normals_in_range,
            normals_squared,
            valid,
        }
    }

    /// The levers of the torque test about `p_k`: `p_j − p_k`, the same f32
    /// values the general test forms.
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    #[cfg_attr(not(target_arch = "x86_64"), inline)]
    pub fn levers(&self, k: usize) -> Levers<L> {
        // Written out rather than mapped: the batch's AVX2 build inlines
        // only what is marked to be inlined always.
        let origin = pick(&self.positions, k);
        let [a, b, c] = *pick(&OTHERS, k);
        let lever = |j| pick(&self.positions, j).sub(origin);
        let levers = [lever(a), lever(b), lever(c)];
        let [ra, rb, rc] = &levers;
        let squared = [ra.norm_squared(), rb.norm_squared(), rc.norm_squared()];
        let [qa, qb, qc] = &squared;
        let in_range = and(
            &and(&self.normals_in_range, &within(qa, 1e-12, 1e12)),
            &and(&within(qb, 1e-12, 1e12), &within(qc, 1e-12, 1e12)),
        );
        Levers {
            about: k,
            levers,
            squared,
            in_range,
        }
    }

    /// Lanes where `v` is accepted as a force certificate (module docs).
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    #[cfg_attr(not(target_arch = "x86_64"), inline)]
    fn force_admits(&self, v: &V3s<L>) -> Mask<L> {
        let vv = v.norm_squared();
        let mut ok = and(&self.normals_in_range, &within(&vv, 1e-12, 1e12));
        for i in 0..4 {
            let nn = pick(&self.normals_squared, i);
            let s2 = pick(&self.sin2, i);
            let d = v.dot(pick(&self.normals, i));
            let bound = map2(
                &map2(s2, &vv, |s2, vv| (s2 + SCREEN_MARGIN) * vv),
                nn,
                |a, nn| a * nn,
            );
            ok = and(&ok, &strictly_inside(&d, &bound));
        }
        ok
    }

    /// Lanes where `v` is accepted as a torque certificate about `p_k`
    /// (module docs).
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    #[cfg_attr(not(target_arch = "x86_64"), inline)]
    fn torque_admits(&self, levers: &Levers<L>, v: &V3s<L>) -> Mask<L> {
        let vv = v.norm_squared();
        let mut ok = and(&levers.in_range, &within(&vv, 1e-12, 1e12));
        let others = pick(&OTHERS, levers.about);
        for ((&j, r), rr) in others.iter().zip(&levers.levers).zip(&levers.squared) {
            let u = v.cross(r);
            let e = u.dot(pick(&self.normals, j));
            let fits = self.squared_torque_bound(&e, &u.norm_squared(), j, &vv, rr);
            ok = and(&ok, &and(&fits, &positive(&e, false)));
        }
        ok
    }

    /// The unit-weighted normal `n̂_i ≈ n_i/|n_i|` (a candidate ingredient).
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    #[cfg_attr(not(target_arch = "x86_64"), inline)]
    fn unit_normal(&self, i: usize) -> V3s<L> {
        pick(&self.normals, i).scale(pick(&self.weights, i))
    }

    /// The force test's first candidate `Σ n̂_i` and the lanes where it is
    /// accepted.
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    #[cfg_attr(not(target_arch = "x86_64"), inline)]
    pub fn force_certificate(&self) -> (V3s<L>, Mask<L>) {
        let v = V3s::<L>::ZERO
            .add(&self.unit_normal(0))
            .add(&self.unit_normal(1))
            .add(&self.unit_normal(2))
            .add(&self.unit_normal(3));
        let ok = self.force_admits(&v);
        (v, ok)
    }

    /// The force test's further candidates, the centres of the caps through
    /// two or three normal tips (the smallest cap holding four points on the
    /// sphere is centred on one of them, which is the deepest common point of
    /// the dual caps when the frictions are equal, Section IV-B/C): `n̂_i +
    /// n̂_j` and `±(n̂_a × n̂_b + n̂_b × n̂_c + n̂_c × n̂_a)`, which makes equal
    /// angles with `n̂_a, n̂_b, n̂_c`. The first accepted one per lane.
    #[inline]
    pub fn force_certificate_extra(&self) -> (V3s<L>, Mask<L>) {
        let units = [0, 1, 2, 3].map(|i| self.unit_normal(i));
        let mut found = (V3s::<L>::ZERO, [0; L]);
        for (i, j) in PAIRS {
            let v = pick(&units, i).add(pick(&units, j));
            found = first_of(found, (v, self.force_admits(&v)));
            if all(&found.1) {
                return found;
            }
        }
        for [a, b, c] in TRIPLES {
            let (a, b, c) = (pick(&units, a), pick(&units, b), pick(&units, c));
            let v = a.sub(c).cross(&b.sub(c));
            let toward = v.dot(a).map(|d| if d < 0.0 { -1.0 } else { 1.0 });
            let v = v.scale(&toward);
            found = first_of(found, (v, self.force_admits(&v)));
            if all(&found.1) {
                return found;
            }
        }
        found
    }

    /// The torque test's first candidate about `p_k` and the lanes where it
    /// is accepted: with the unit central torques `m̂_j` (`m_j = (p_j − p_k)
    /// × n̂_j`, the bisector of contact `j`'s fan), the direction making
    /// equal angles with all three, `±(m̂_a × m̂_b + m̂_b × m̂_c + m̂_c ×
    /// m̂_a)`, oriented toward them. Each fan's separating directions form a
    /// wedge about the half-space `v·m_j >= 0`, narrowed by the fan's width;
    /// this is the centre of the three half-spaces' intersection.
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    #[cfg_attr(not(target_arch = "x86_64"), inline)]
    pub fn torque_certificate(&self, levers: &Levers<L>) -> (V3s<L>, Mask<L>) {
        let mut units = [V3s::<L>::ZERO; 3];
        let others = pick(&OTHERS, levers.about);
        for ((unit, &j), r) in units.iter_mut().zip(others).zip(&levers.levers) {
            let m = r.cross(pick(&self.normals, j));
            *unit = m.scale(&rsqrt_estimate(&m.norm_squared()));
        }
        let [a, b, c] = units;
        // a × b + b × c + c × a, as one cross product.
        let v = a.sub(&c).cross(&b.sub(&c));
        let toward = v.dot(&a).map(|d| if d < 0.0 { -1.0 } else { 1.0 });
        let v = v.scale(&toward);
        let ok = self.torque_admits(levers, &v);
        (v, ok)
    }

    /// The torque test's further candidates about `p_k`: the levers `±r_a`
    /// (`r_a = p_a − p_k`), each orthogonal to its own torque set, with the
    /// sign that the other two sets need. For `v = ±r_a` the other contacts
    /// see `u = ±r_a × r_b`, the normal of the plane through `p_k`, `p_a`,
    /// `p_b`; the three such products are formed once and shared (the
    /// products with swapped factors are their exact negations, so each
    /// check is the one [`Block::torque_admits`] would make, bit for bit).
    /// Contact `a` needs no check: `r_a × r_a` is exactly zero. The first
    /// accepted one per lane.
    #[inline]
    pub fn torque_certificate_extra(&self, levers: &Levers<L>) -> (V3s<L>, Mask<L>) {
        let [a, b, c] = *pick(&OTHERS, levers.about);
        let ([ra, rb, rc], [rra, rrb, rrc]) = (&levers.levers, &levers.squared);
        let (ab, ac, bc) = (ra.cross(rb), ra.cross(rc), rb.cross(rc));
        // `e` of contact `j` seen through `u = w` (the sign is applied below).
        let seen = |w: &V3s<L>, j: usize| w.dot(pick(&self.normals, j));
        let (e_a_ab, e_a_ac) = (seen(&ab, a), seen(&ac, a));
        let (e_b_ab, e_b_bc) = (seen(&ab, b), seen(&bc, b));
        let (e_c_ac, e_c_bc) = (seen(&ac, c), seen(&bc, c));
        let (qab, qac, qbc) = (ab.norm_squared(), ac.norm_squared(), bc.norm_squared());
        let squared = |e: &Lanes<L>, q: &Lanes<L>, j: usize, vv: &Lanes<L>, rr: &Lanes<L>| {
            and(
                &levers.in_range,
                &self.squared_torque_bound(e, q, j, vv, rr),
            )
        };
        // v = σ r_a: contacts b (u = σ ab) and c (u = σ ac).
        let fit_a = and(
            &squared(&e_b_ab, &qab, b, rra, rrb),
            &squared(&e_c_ac, &qac, c, rra, rrc),
        );
        // v = σ r_b: contacts a (u = −σ ab) and c (u = σ bc).
        let fit_b = and(
            &squared(&e_a_ab, &qab, a, rrb, rra),
            &squared(&e_c_bc, &qbc, c, rrb, rrc),
        );
        // v = σ r_c: contacts a (u = −σ ac) and b (u = −σ bc).
        let fit_c = and(
            &squared(&e_a_ac, &qac, a, rrc, rra),
            &squared(&e_b_bc, &qbc, b, rrc, rrb),
        );
        let signed = |fit: &Mask<L>, e1, e2, flip1: bool, flip2: bool| {
            let plus = and(fit, &and(&positive(e1, flip1), &positive(e2, flip2)));
            let minus = and(fit, &and(&positive(e1, !flip1), &positive(e2, !flip2)));
            (plus, minus)
        };
        let a = signed(&fit_a, &e_b_ab, &e_c_ac, false, false);
        let b = signed(&fit_b, &e_a_ab, &e_c_bc, true, false);
        let c = signed(&fit_c, &e_a_ac, &e_b_bc, true, true);
        // Most calls accept nothing: then no certificate is assembled.
        let any = or(&or(&or(&a.0, &a.1), &or(&b.0, &b.1)), &or(&c.0, &c.1));
        let mut found = (V3s::<L>::ZERO, [0; L]);
        if any.iter().all(|&m| m == 0) {
            return found;
        }
        for (r, (plus, minus)) in [(ra, a), (rb, b), (rc, c)] {
            found = first_of(found, (*r, plus));
            found = first_of(found, (r.neg(), minus));
        }
        found
    }

    /// Lanes where `e² >= sin²θ_j·|u|²·|n_j|² + M·|v|²·|r_j|²·|n_j|²` (the
    /// squared half of the torque acceptance, sign not included); the
    /// guards of the levers and of `|v|²` are the caller's.
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    #[cfg_attr(not(target_arch = "x86_64"), inline)]
    fn squared_torque_bound(
        &self,
        e: &Lanes<L>,
        uu: &Lanes<L>,
        j: usize,
        vv: &Lanes<L>,
        rr: &Lanes<L>,
    ) -> Mask<L> {
        let nn = pick(&self.normals_squared, j);
        let cone = map2(
            &map2(pick(&self.sin2, j), uu, |s2, uu| s2 * uu),
            nn,
            |a, nn| a * nn,
        );
        let margin = map2(
            &map2(vv, rr, |vv, rr| SCREEN_MARGIN * vv * rr),
            nn,
            |a, nn| a * nn,
        );
        let bound = map2(&cone, &margin, |a, b| a + b);
        let mut ok = [0; L];
        for ((o, &e), &b) in ok.iter_mut().zip(e).zip(&bound) {
            *o = mask(e * e >= b);
        }
        ok
    }
}

/// `sin²θ = mu²/(1 + mu²)`, lane by lane.
#[inline(always)]
fn sin2_of<const L: usize>(m: &Lanes<L>) -> Lanes<L> {
    let m2 = map2(m, m, |a, b| a * b);
    let one_plus = map2(&m2, &m2, |x, _| 1.0 + x);
    div(&m2, &one_plus)
}

/// Lanes where a contact passes `Contact::looks_valid`'s rules, with its
/// operations: every component finite (`x·0` is 0 for finite `x`, NaN
/// otherwise, so one sum tests them all), a normal with `|x|+|y|+|z| > 0`,
/// `mu >= 0`.
#[cfg_attr(target_arch = "x86_64", inline(always))]
#[cfg_attr(not(target_arch = "x86_64"), inline)]
fn looks_valid<const L: usize>(p: &V3s<L>, n: &V3s<L>, mu: &Lanes<L>) -> Mask<L> {
    let add = |a: &Lanes<L>, b: &Lanes<L>| map2(a, b, |a, b| a + b);
    let zero = |a: &Lanes<L>| a.map(|x| x * 0.0);
    let finite_p = add(&add(&zero(&p.x), &zero(&p.y)), &zero(&p.z));
    let finite_n = add(&add(&add(&zero(&n.x), &zero(&n.y)), &zero(&n.z)), &zero(mu));
    let zero_if_finite = add(&finite_p, &finite_n);
    let abs = |a: &Lanes<L>| a.map(f32::abs);
    let l1 = add(&add(&abs(&n.x), &abs(&n.y)), &abs(&n.z));
    let mut out = [0; L];
    for (((o, &z), &l1), &m) in out.iter_mut().zip(&zero_if_finite).zip(&l1).zip(mu) {
        *o = mask((z == 0.0) & (l1 > 0.0) & (m >= 0.0));
    }
    out
}

/// Every one of four lanes is set, without a branch per lane.
#[inline(always)]
fn every(&[a, b, c, d]: &Mask<4>) -> bool {
    (a & b) & (c & d) != 0
}

/// Every lane is set.
#[inline(always)]
fn all<const L: usize>(m: &Mask<L>) -> bool {
    m.iter().all(|&b| b != 0)
}

/// Lanes where `e > 0` (or `−e > 0` when `flip`); false for NaN.
#[inline(always)]
fn positive<const L: usize>(e: &Lanes<L>, flip: bool) -> Mask<L> {
    let mut out = [0; L];
    for (o, &e) in out.iter_mut().zip(e) {
        *o = mask(if flip { e < 0.0 } else { e > 0.0 });
    }
    out
}

/// The index pairs of four contacts.
const PAIRS: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];

/// The index triples of four contacts.
const TRIPLES: [[usize; 3]; 4] = [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]];

/// Per lane, the earlier answer if it was accepted, else the new one.
#[inline(always)]
fn first_of<const L: usize>(
    (v, ok): (V3s<L>, Mask<L>),
    (w, ok_w): (V3s<L>, Mask<L>),
) -> (V3s<L>, Mask<L>) {
    let take_new: Mask<L> = map_mask(&ok, &ok_w, |old, new| !old & new);
    (v.select(&take_new, &w), or(&ok, &ok_w))
}

/// Lanes where `d > 0` and `d² >= bound` (false for NaN).
#[inline(always)]
fn strictly_inside<const L: usize>(d: &Lanes<L>, bound: &Lanes<L>) -> Mask<L> {
    let mut out = [0; L];
    for ((o, &d), &b) in out.iter_mut().zip(d).zip(bound) {
        *o = mask((d > 0.0) & (d * d >= b));
    }
    out
}

/// Element `i` of one of the block's small arrays. Indices are below `N`
/// already; the reduction makes that visible to the compiler, so no bounds
/// check (and no panic path) is left.
#[inline(always)]
#[allow(clippy::indexing_slicing)]
pub(crate) fn pick<T, const N: usize>(a: &[T; N], i: usize) -> &T {
    &a[i % N]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::certificate::{
        kernel_force_admits, kernel_torque_admits, lever_cones, placeholder_lever,
    };
    use crate::cone::cones_of;
    use crate::{Contact, Vec3};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// Random grasps over many scales: positions far from and near the
    /// origin, normals of any length, friction from none to nearly 90°, and
    /// clustered layouts (where the candidates are accepted or missed by
    /// little).
    fn random_grasp(rng: &mut ChaCha8Rng) -> Grasp {
        let scale = 10f32.powi(rng.gen_range(-5..=5));
        let offset = Vec3::new(1.0, -2.0, 3.0) * (scale * 10f32.powi(rng.gen_range(0..=3)));
        let spread = if rng.gen_bool(0.3) { 1e-3 } else { 1.0 };
        let base = Vec3::new(
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
        );
        let mu = [0.0, 1e-4, 0.05, 0.18, 0.5, 1.0, 3.0, 1e3][rng.gen_range(0..8)];
        Grasp::new(core::array::from_fn(|_| {
            let p = Vec3::new(
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
            );
            let n = base
                + Vec3::new(
                    rng.gen_range(-1.0..1.0),
                    rng.gen_range(-1.0..1.0),
                    rng.gen_range(-1.0..1.0),
                ) * spread;
            let length = 10f32.powi(rng.gen_range(-2..=2));
            let mu = if rng.gen_bool(0.2) {
                rng.gen_range(0.0..2.0)
            } else {
                mu
            };
            Contact::new(offset + p * scale, n * length, mu)
        }))
    }

    /// Exact (f64) membership of `v` in the dual of every friction cone of
    /// the raw contacts: `v·n >= sin θ·|v|·|n|` (force) — the published
    /// contract with no slack at all.
    fn inside_force_duals(g: &Grasp, v: Vec3) -> bool {
        g.contacts.iter().all(|c| {
            let (v, n) = (f64v(v), f64v(c.normal));
            let mu = c.mu as f64;
            dot(v, n) >= mu / (1.0 + mu * mu).sqrt() * norm(v) * norm(n)
        })
    }

    /// The same for the torque sets about `p_k`: `u = v × (p_j − p_k)` in
    /// the dual of cone `j`, with the lever formed in f32 as the kernel
    /// forms it.
    fn inside_torque_duals(g: &Grasp, k: usize, v: Vec3, exempt_tolerance: f64) -> bool {
        let o = g.contacts[k].position;
        g.contacts
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != k)
            .all(|(_, c)| {
                let r = f64v(c.position - o);
                let u = cross(f64v(v), r);
                let n = f64v(c.normal);
                let mu = c.mu as f64;
                dot(u, n) - mu / (1.0 + mu * mu).sqrt() * norm(u) * norm(n)
                    >= -exempt_tolerance * norm(f64v(v)) * norm(r) * norm(n)
            })
    }

    fn f64v(v: Vec3) -> [f64; 3] {
        [v.x as f64, v.y as f64, v.z as f64]
    }
    fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }
    fn norm(a: [f64; 3]) -> f64 {
        dot(a, a).sqrt()
    }
    fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }

    /// Lane `l` of the eight-lane answer equals the one-lane answer bit for
    /// bit; the accepted unit certificate, if any.
    fn accepted_alike(
        (v1, ok1): (V3s<1>, Mask<1>),
        (v8, ok8): (V3s<8>, Mask<8>),
        l: usize,
    ) -> Option<Vec3> {
        assert_eq!(ok1[0], ok8[l]);
        (ok1[0] != 0).then(|| {
            assert_eq!(v1.lane(0), v8.lane(l));
            v1.lane(0).normalized().unwrap_or(Vec3::ZERO)
        })
    }

    /// The shuffled per-contact block is, field by field and bit for bit,
    /// the block that forms every quantity in every lane from the contacts
    /// in lane `k`'s order (`k`, then `OTHERS[k]`), and the contacts' force
    /// candidate is its lane 0's.
    #[test]
    fn origin_block_is_the_block_of_the_four_orders() {
        let mut rng = ChaCha8Rng::seed_from_u64(31);
        let mut accepted = 0;
        for _ in 0..20_000 {
            let g = random_grasp(&mut rng);
            let each = Block::<4>::of_lanes::<false>(|k, i| &g.contacts[ORIGIN_ORDER[k][i]]);
            assert_eq!(format!("{:?}", Block::of_origins(&g)), format!("{each:?}"));
            let (v, ok) = Contacts::of(&g).force_certificate();
            let (w, ok_w) = each.force_certificate();
            assert_eq!(ok, ok_w[0] != 0);
            assert_eq!(format!("{v:?}"), format!("{:?}", w.lane(0)));
            accepted += usize::from(ok);
        }
        assert!(accepted > 1_000, "{accepted}");
        for (k, order) in ORIGIN_ORDER.iter().enumerate() {
            assert_eq!(order[0], k);
            assert_eq!(order[1..], OTHERS[k]);
        }
    }

    /// The contacts in lanes pass exactly when the grasp passes
    /// [`Grasp::validate`], over every kind of bad field.
    #[test]
    fn contacts_are_valid_exactly_when_the_grasp_is() {
        let mut rng = ChaCha8Rng::seed_from_u64(32);
        let bad = [
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            -0.0,
            0.0,
            -1e-30,
            1e-40,
            -3.0,
        ];
        let mut invalid = 0;
        for _ in 0..20_000 {
            let mut g = random_grasp(&mut rng);
            let c = &mut g.contacts[rng.gen_range(0..4)];
            let value = bad[rng.gen_range(0..bad.len())];
            match rng.gen_range(0..5) {
                0 => c.position.y = value,
                1 => c.normal.z = value,
                2 => c.normal = Vec3::new(value, value, value),
                3 => c.mu = value,
                _ => {}
            }
            assert_eq!(Contacts::of(&g).valid(), g.validate().is_ok(), "{g:?}");
            invalid += usize::from(g.validate().is_err());
        }
        assert!(invalid > 5_000, "{invalid}");
    }

    /// Lane `k` of a [`Block::of_origins`] block answers the torque test
    /// about `p_k` bit for bit as a one-lane block does, for the first and
    /// the further candidates, and lane 0 answers the force test's.
    #[test]
    fn origin_lanes_answer_as_one_test_at_a_time() {
        let mut rng = ChaCha8Rng::seed_from_u64(12);
        let same = |(v1, ok1): (V3s<1>, Mask<1>), (v4, ok4): (V3s<4>, Mask<4>), l: usize| {
            assert_eq!(ok1[0], ok4[l]);
            let (a, b) = (v1.lane(0), v4.lane(l));
            assert_eq!(
                [a.x, a.y, a.z].map(f32::to_bits),
                [b.x, b.y, b.z].map(f32::to_bits)
            );
            ok1[0] != 0
        };
        let mut accepted = 0usize;
        for _ in 0..20_000 {
            let g = random_grasp(&mut rng);
            if g.validate().is_err() {
                continue;
            }
            let (one, four) = (Block::<1>::of_grasps(&[&g]), Block::of_origins(&g));
            let four_levers = four.levers(0);
            let first = four.torque_certificate(&four_levers);
            let further = four.torque_certificate_extra(&four_levers);
            for k in 0..4 {
                let levers = one.levers(k);
                accepted += usize::from(same(one.torque_certificate(&levers), first, k));
                accepted += usize::from(same(one.torque_certificate_extra(&levers), further, k));
            }
            accepted += usize::from(same(one.force_certificate(), four.force_certificate(), 0));
            same(
                one.force_certificate_extra(),
                four.force_certificate_extra(),
                0,
            );
        }
        assert!(accepted > 10_000, "{accepted}");
    }

    /// Every certificate the screen accepts is accepted by the kernel's own
    /// check and lies inside the exact dual cones (the lever candidates: on
    /// their own set's boundary, within normalisation rounding); and each
    /// lane of an eight-lane block answers bit for bit as a one-lane block.
    #[test]
    fn accepted_certificates_pass_the_kernel_and_the_exact_check() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let (mut accepted, mut tried) = (0usize, 0usize);
        for _ in 0..4000 {
            let grasps: [Grasp; 8] = core::array::from_fn(|_| random_grasp(&mut rng));
            if grasps.iter().any(|g| g.validate().is_err()) {
                continue;
            }
            let refs: [&Grasp; 8] = core::array::from_fn(|l| &grasps[l]);
            let wide = Block::<8>::of_grasps(&refs);
            for (l, g) in grasps.iter().enumerate() {
                let one = Block::<1>::of_grasps(&[g]);
                let (cones, _) =
                    cones_of(&g.contacts).unwrap_or(([crate::FrictionCone::PLACEHOLDER; 4], 0));
                let forces = [
                    (one.force_certificate(), wide.force_certificate()),
                    (
                        one.force_certificate_extra(),
                        wide.force_certificate_extra(),
                    ),
                ];
                for (one, wide) in forces {
                    tried += 1;
                    if let Some(v) = accepted_alike(one, wide, l) {
                        accepted += 1;
                        assert!(kernel_force_admits(&cones, v), "{g:?} {v:?}");
                        assert!(inside_force_duals(g, v), "{g:?} {v:?}");
                    }
                }
                for k in 0..4 {
                    let others: Vec<Contact> =
                        (0..4).filter(|&j| j != k).map(|j| g.contacts[j]).collect();
                    let mut levers = [placeholder_lever(); 4];
                    let n = lever_cones(&others, g.contacts[k].position, &mut levers).unwrap_or(0);
                    let (one_levers, wide_levers) = (one.levers(k), wide.levers(k));
                    let torques = [
                        (
                            one.torque_certificate(&one_levers),
                            wide.torque_certificate(&wide_levers),
                            0.0,
                        ),
                        (
                            one.torque_certificate_extra(&one_levers),
                            wide.torque_certificate_extra(&wide_levers),
                            1e-6,
                        ),
                    ];
                    for (one, wide, tolerance) in torques {
                        tried += 1;
                        if let Some(v) = accepted_alike(one, wide, l) {
                            accepted += 1;
                            assert!(kernel_torque_admits(&levers[..n], v), "{g:?} {k} {v:?}");
                            assert!(inside_torque_duals(g, k, v, tolerance), "{g:?} {k} {v:?}");
                        }
                    }
                }
            }
        }
        // The test must exercise both outcomes substantially.
        assert!(
            accepted > 20_000 && tried - accepted > 20_000,
            "{accepted} of {tried}"
        );
    }
}
