//! The proof of a "force closure" answer (Section II of the paper: a grasp
//! is force closure when its contact wrenches positively span R^6).
//!
//! A [`ClosureWitness`] is seven contact forces `f_j` at contacts `i_j`
//! (the basis), and up to [`WITNESS_EXTRAS`] further forces `g_k` at
//! contacts `e_k` (the extras; none in most witnesses). It proves force
//! closure when
//! 1. every force lies in the friction cone of its contact exactly:
//!    `f·n >= 0` and `(f·n)²(1 + mu²) >= |f|²|n|²` for the raw normal `n`;
//! 2. every extra weight `c_k` is positive, the basis wrenches
//!    `w_j = (f_j, p_{i_j} × f_j)` have rank 6, and
//!    `Σ λ_j w_j + Σ_k c_k v_k = 0` (`v_k` the extras' wrenches) for some
//!    `λ` with every `λ_j > 0`.
//!
//! Then the wrenches positively span R^6: they span it linearly (the
//! basis does) and have a null combination with every coefficient
//! positive (the extras' coefficients are one), and a finite set with both
//! properties spans its linear hull positively. So do the grasp's wrench
//! cones that contain them. The property does not depend on the point
//! torques are taken about or on the torque scale (both are invertible
//! linear maps of wrench space), nor on the length of a basis force.
//!
//! Seven forces suffice where the origin lies strictly inside a simplex of
//! wrenches; where every such simplex has the origin on a face (two
//! frictionless contacts pushing against each other along one line, whose
//! wrenches are exact opposites), the extras supply the missing directions:
//! by Steinitz's theorem at most twelve wrenches (`2·6`) are ever needed.
//!
//! [`verify_closure_witness`] checks both conditions in f64 with rigorous
//! rounding bounds (no slack: a witness on the boundary is refused, not
//! excused):
//! - (1) either exactly — `f` a positive multiple of `n`, decided by exact
//!   f64 products — or with every rounding of the f64 evaluation bounded
//!   against the inequality;
//! - (2) as "the 7×7 system `[w_j; 1] λ = (−Σ_k c_k v_k; α)` is
//!   non-singular with a strictly positive solution", by the enclosure of
//!   [`crate::math::linear::enclosed_positive_solution`], for every matrix
//!   and right-hand side within the proven rounding of the torques (taken
//!   about the contacts' f32 centroid, rows and basis columns scaled by
//!   exact powers of two). The solutions of condition (2) form a line; the
//!   verifier picks the normalisation `Σ λ_j = α` on it that leaves the
//!   smallest coefficient largest (estimated in f64: only the enclosure
//!   proves), so the lengths of the basis forces do not matter.
//!
//! A non-singular `[w_j; 1]` makes the `w_j` affinely independent, hence of
//! rank 6. Without extras, `λ > 0` with `Σ λ_j = 1` puts the origin
//! strictly inside their simplex.

use crate::contact::{Contact, Grasp};
use crate::error::Error;
use crate::math::linear::{enclosed_with_inverse, inverse, Matrix, Rhs, INVERSE_FLAT, N};
use crate::math::Vec3;

/// Forces in a closure witness: one more than the dimension of wrench
/// space.
pub const WITNESS_FORCES: usize = 7;

/// Most extra forces of a closure witness: with the seven of the basis,
/// twice the dimension of wrench space (Steinitz's bound).
pub const WITNESS_EXTRAS: usize = 5;

/// Contact forces whose wrenches positively span R^6 (see the module docs
/// for what [`verify_closure_witness`] checks): seven basis forces and
/// `extras` further forces (usually none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClosureWitness {
    /// The contact each basis force acts at (indices into the grasp, `0..4`).
    pub contacts: [usize; WITNESS_FORCES],
    /// The basis forces, each inside its contact's friction cone.
    pub forces: [Vec3; WITNESS_FORCES],
    /// How many of the extra forces are used (`0..=WITNESS_EXTRAS`).
    pub extras: usize,
    /// The contact of each extra force; entries from `extras` on are unused.
    pub extra_contacts: [usize; WITNESS_EXTRAS],
    /// The extra forces, each inside its contact's friction cone; entries
    /// from `extras` on are unused.
    pub extra_forces: [Vec3; WITNESS_EXTRAS],
    /// The extra forces' coefficients in the null combination (positive);
    /// entries from `extras` on are unused.
    pub extra_weights: [f32; WITNESS_EXTRAS],
}

impl ClosureWitness {
    /// A witness of seven forces and no extras.
    pub const fn new(contacts: [usize; WITNESS_FORCES], forces: [Vec3; WITNESS_FORCES]) -> Self {
        ClosureWitness {
            contacts,
            forces,
            extras: 0,
            extra_contacts: [0; WITNESS_EXTRAS],
            extra_forces: [Vec3::ZERO; WITNESS_EXTRAS],
            extra_weights: [0.0; WITNESS_EXTRAS],
        }
    }

    /// The used extras: contact, force and weight of each.
    pub fn extra_terms(&self) -> impl Iterator<Item = (usize, Vec3, f32)> + '_ {
        self.extra_contacts
            .iter()
            .zip(self.extra_forces.iter())
            .zip(self.extra_weights.iter())
            .map(|((&i, &f), &w)| (i, f, w))
            .take(self.extras)
    }
}

/// Half a unit of f64 roundoff, `2^-53`.
const U: f64 = 1.0 / 9_007_199_254_740_992.0;

/// Does `witness` prove that `grasp` is force closure? `Ok(true)` only when
/// both conditions of the module docs hold under rigorous rounding bounds;
/// `Ok(false)` when either fails or cannot be decided in f64 (a zero or
/// non-finite force, a force outside or exactly on the boundary of its
/// cone, a flat or nearly flat wrench simplex). Errors: the grasp's own
/// ([`Grasp::validate`]), [`Error::InvalidWitnessContact`] for a contact
/// index outside `0..4` (entries `0..7` the basis, `7..` the extras), or
/// [`Error::InvalidWitnessExtras`] for more than [`WITNESS_EXTRAS`] extras.
///
/// ```
/// use graspspan::{force_closure, verify_closure_witness, Contact, Grasp, Vec3};
/// let p = [Vec3::new(1.0, 1.0, 1.0), Vec3::new(1.0, -1.0, -1.0),
///          Vec3::new(-1.0, 1.0, -1.0), Vec3::new(-1.0, -1.0, 1.0)];
/// let grasp = Grasp::new(p.map(|p| Contact::new(p, -p, 0.5)));
/// let answer = force_closure(&grasp)?;
/// let proved = answer.witness().map(|w| verify_closure_witness(&grasp, &w));
/// assert_eq!(proved, Some(Ok(true)));
/// # Ok::<(), graspspan::Error>(())
/// ```
pub fn verify_closure_witness(grasp: &Grasp, witness: &ClosureWitness) -> Result<bool, Error> {
    grasp.validate()?;
    if witness.extras > WITNESS_EXTRAS {
        return Err(Error::InvalidWitnessExtras {
            count: witness.extras,
        });
    }
    let chosen = contacts_of(grasp, &witness.contacts, 0, WITNESS_FORCES)?;
    let extra = contacts_of(
        grasp,
        &witness.extra_contacts,
        WITNESS_FORCES,
        witness.extras,
    )?;
    let in_cones = chosen
        .iter()
        .zip(witness.forces.iter())
        .chain(
            extra
                .iter()
                .zip(witness.extra_forces.iter())
                .take(witness.extras),
        )
        .all(|(c, &f)| force_in_cone(f, c));
    let weighed = witness
        .extra_weights
        .iter()
        .take(witness.extras)
        .all(|&c| c > 0.0 && c.is_finite());
    let extras = Extras {
        contacts: &extra,
        forces: &witness.extra_forces,
        weights: &witness.extra_weights,
        count: witness.extras,
    };
    Ok(in_cones && weighed && wrenches_span(&grasp.contacts, &chosen, &witness.forces, &extras))
}

/// The contacts of the first `count` of `indices` (the rest left default),
/// or the error of the first index outside the grasp (`first` numbers the
/// entries).
fn contacts_of<const M: usize>(
    grasp: &Grasp,
    indices: &[usize; M],
    first: usize,
    count: usize,
) -> Result<[Contact; M], Error> {
    let mut chosen = [Contact::default(); M];
    for (entry, (slot, &i)) in chosen
        .iter_mut()
        .zip(indices.iter())
        .enumerate()
        .take(count)
    {
        *slot = *grasp.contacts.get(i).ok_or(Error::InvalidWitnessContact {
            entry: first + entry,
        })?;
    }
    Ok(chosen)
}

/// The used extra forces of a witness and their contacts.
struct Extras<'a> {
    contacts: &'a [Contact; WITNESS_EXTRAS],
    forces: &'a [Vec3; WITNESS_EXTRAS],
    weights: &'a [f32; WITNESS_EXTRAS],
    count: usize,
}

/// Condition (1) for one force, decided soundly (see the module docs).
fn force_in_cone(f: Vec3, contact: &Contact) -> bool {
    let (f, n) = (f.to_f64(), contact.normal.to_f64());
    if !f.iter().all(|v| v.is_finite()) || f.iter().all(|&v| v == 0.0) {
        return false;
    }
    let products = [f[0] * n[0], f[1] * n[1], f[2] * n[2]];
    let along: f64 = products.iter().sum();
    if on_axis(&f, &n) {
        // `f = t·n` with `t ≠ 0`; the products `t·n_i²` share t's sign, so
        // the rounded sum has it too.
        return along > 0.0;
    }
    let magnitude: f64 = products.iter().map(|p| p.abs()).sum();
    // Each product is exact (f32 × f32), the two additions round.
    let along_low = along - 4.0 * U * magnitude;
    if !(along_low > 0.0) {
        return false;
    }
    let mu = f64::from(contact.mu);
    let widening_low = (1.0 + mu * mu) * (1.0 - 2.0 * U);
    let lhs_low = along_low * along_low * widening_low * (1.0 - 4.0 * U);
    let f2: f64 = f.iter().map(|v| v * v).sum();
    let n2: f64 = n.iter().map(|v| v * v).sum();
    let rhs_high = f2 * n2 * (1.0 + 8.0 * U);
    lhs_low >= rhs_high
}

/// Is `f × n = 0` exactly (each product of two f32 values is exact in f64)?
fn on_axis(f: &[f64; 3], n: &[f64; 3]) -> bool {
    f[0] * n[1] == f[1] * n[0] && f[1] * n[2] == f[2] * n[1] && f[0] * n[2] == f[2] * n[0]
}

/// Condition (2): the columns `(w_j, 1)` and the right-hand side
/// `(−Σ_k v_k, 1)`, torques about the f32 centroid `c` of the grasp (an
/// exact linear change of wrench coordinates), with the proven rounding of
/// `(p − c) × f` and of the extras' sum as the error allowances.
#[inline(never)]
fn wrenches_span(
    all: &[Contact; 4],
    chosen: &[Contact; N],
    forces: &[Vec3; N],
    extras: &Extras<'_>,
) -> bool {
    let c = all
        .iter()
        .fold(Vec3::ZERO, |s, k| s + k.position * 0.25)
        .to_f64();
    let lever_of = |k: &Contact| {
        let p = k.position.to_f64();
        [p[0] - c[0], p[1] - c[1], p[2] - c[2]]
    };
    let levers: [[f64; 3]; N] = core::array::from_fn(|j| chosen.get(j).map_or([0.0; 3], lever_of));
    let lever_size = levers.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let torque_scale = if lever_size > 0.0 {
        pow2_inverse(lever_size)
    } else {
        1.0
    };
    let mut a: Matrix = [[0.0; N]; N];
    let mut err: Matrix = [[0.0; N]; N];
    for (j, (q, &f)) in levers.iter().zip(forces.iter()).enumerate() {
        let (column, rounding) = scaled_wrench(q, f, torque_scale);
        let size = column.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if !(size > 0.0 && size.is_finite()) {
            return false;
        }
        let s = pow2_inverse(size);
        for (r, (&v, &e)) in column.iter().zip(rounding.iter()).enumerate() {
            set(&mut a, r, j, v * s);
            set(&mut err, r, j, e * s);
        }
        set(&mut a, N - 1, j, 1.0);
    }
    let mut rhs = Rhs::LAST_UNIT;
    let mut magnitude = [0.0f64; 6];
    let terms = extras
        .contacts
        .iter()
        .zip(extras.forces.iter())
        .zip(extras.weights.iter());
    for ((k, &g), &c) in terms.take(extras.count) {
        let (column, rounding) = scaled_wrench(&lever_of(k), g, torque_scale);
        let c = f64::from(c);
        for (r, ((&v, &e), m)) in column
            .iter()
            .zip(rounding.iter())
            .zip(magnitude.iter_mut())
            .enumerate()
        {
            if let (Some(b), Some(be)) = (rhs.value.get_mut(r), rhs.err.get_mut(r)) {
                // `c·v` rounds once (`u` of it) on top of `v`'s own error.
                *b -= c * v;
                *be += c * e + U * (c * v).abs();
                *m += (c * v).abs();
            }
        }
    }
    // The sum of at most five terms rounds at each addition.
    for (be, m) in rhs.err.iter_mut().zip(magnitude.iter()) {
        *be += 8.0 * U * m;
    }
    if !rhs
        .value
        .iter()
        .chain(rhs.err.iter())
        .all(|v| v.is_finite())
    {
        return false;
    }
    let Some(r) = inverse(&a, INVERSE_FLAT) else {
        return false;
    };
    // Without extras every normalisation gives the same signs: `α = 1`.
    // With them, the inverse that finds `α` is the enclosure's own.
    if extras.count > 0 {
        let alpha = deepest_normalisation(&r, &rhs.value);
        if let Some(slot) = rhs.value.get_mut(N - 1) {
            *slot = alpha;
        }
    }
    enclosed_with_inverse(&a, &err, &rhs, &r)
}

/// The `α` of the module docs: with `λ̃` solving `A λ = (b; 1)` and `μ̃`
/// solving `A μ = e_7` (approximately), the solutions with `Σ λ = α` are
/// `α·(u λ̃ + (1 − u) μ̃)` for `u = 1/α`; the `u > 0` where the smallest
/// entry of that is largest (at a crossing of two entries, or `u = 1`),
/// as `α = 1/u`, from `r ≈ A⁻¹`. One without extras (`λ̃ = μ̃`), and
/// whenever the estimate fails.
fn deepest_normalisation(r: &Matrix, value: &[f64; N]) -> f64 {
    let lambda: [f64; N] = r.map(|row| row.iter().zip(value.iter()).map(|(x, y)| x * y).sum());
    let mu: [f64; N] = r.map(|row| row.get(N - 1).copied().unwrap_or(0.0));
    let smallest = |u: f64| {
        lambda
            .iter()
            .zip(mu.iter())
            .fold(f64::INFINITY, |m, (&l, &n)| m.min(n + u * (l - n)))
    };
    let mut best = (1.0f64, smallest(1.0));
    for (i, (&li, &ni)) in lambda.iter().zip(mu.iter()).enumerate() {
        for (&lj, &nj) in lambda.iter().zip(mu.iter()).skip(i + 1) {
            // n_i + u (l_i − n_i) = n_j + u (l_j − n_j)
            let u = (nj - ni) / ((li - ni) - (lj - nj));
            if u > 0.0 && u.is_finite() && smallest(u) > best.1 {
                best = (u, smallest(u));
            }
        }
    }
    let alpha = 1.0 / best.0;
    if alpha.is_finite() {
        alpha
    } else {
        1.0
    }
}

/// The wrench `(f, (q × f)·scale)` of force `f` at lever `q` in f64, and
/// the bound on each component's error (zero for the exact force part).
fn scaled_wrench(q: &[f64; 3], f: Vec3, scale: f64) -> ([f64; 6], [f64; 6]) {
    let f = f.to_f64();
    let (torque, rounding) = cross_with_rounding(q, &f);
    (
        [
            f[0],
            f[1],
            f[2],
            torque[0] * scale,
            torque[1] * scale,
            torque[2] * scale,
        ],
        [
            0.0,
            0.0,
            0.0,
            rounding[0] * scale,
            rounding[1] * scale,
            rounding[2] * scale,
        ],
    )
}

/// `q × f` in f64 and a bound on its error against the exact cross product
/// of the exact lever `p − c`: `q` is that lever rounded once (`u|q|`), each
/// product rounds once and the difference once, so `5u` of the absolute
/// products bounds it (with `q`'s own error counted relative to `q`).
fn cross_with_rounding(q: &[f64; 3], f: &[f64; 3]) -> ([f64; 3], [f64; 3]) {
    let t = [
        q[1] * f[2] - q[2] * f[1],
        q[2] * f[0] - q[0] * f[2],
        q[0] * f[1] - q[1] * f[0],
    ];
    let bound = |a: f64, b: f64| 6.0 * U * (a.abs() + b.abs()) + 1e-300;
    let e = [
        bound(q[1] * f[2], q[2] * f[1]),
        bound(q[2] * f[0], q[0] * f[2]),
        bound(q[0] * f[1], q[1] * f[0]),
    ];
    (t, e)
}

#[inline]
fn set(m: &mut Matrix, r: usize, c: usize, v: f64) {
    if let Some(slot) = m.get_mut(r).and_then(|row| row.get_mut(c)) {
        *slot = v;
    }
}

/// The power of two `2^-e` with `2^e <= x < 2^(e+1)`, for finite `x > 0`
/// (exact; `x` is at least 2^-600 here, products of f32 values, so the
/// result is a normal f64).
fn pow2_inverse(x: f64) -> f64 {
    let biased = ((x.to_bits() >> 52) & 0x7ff) as i64;
    if biased == 0 || biased == 0x7ff {
        return 0.0;
    }
    let inverse = 2 * 1023 - biased;
    f64::from_bits((inverse as u64) << 52)
}

#[cfg(test)]
#[allow(clippy::indexing_slicing)]
mod tests {
    use super::*;

    fn contact(n: Vec3, mu: f32) -> Contact {
        Contact::new(Vec3::ZERO, n, mu)
    }

    #[test]
    fn forces_along_the_normal_are_in_every_cone() {
        let n = Vec3::new(0.3, -1.7, 2.9);
        assert!(force_in_cone(n * 0.125, &contact(n, 0.0)));
        assert!(!force_in_cone(n * -0.125, &contact(n, 0.0)));
        assert!(!force_in_cone(Vec3::ZERO, &contact(n, 0.5)));
        assert!(!force_in_cone(
            Vec3::new(f32::NAN, 0.0, 1.0),
            &contact(n, 0.5)
        ));
    }

    #[test]
    fn boundary_forces_are_refused_and_inner_ones_accepted() {
        // Hand-derived: n = e_z, mu = 0.75 (3-4-5 triangle): (3, 0, 4) lies
        // on the cone exactly ((4)²(1 + 9/16) = 25 = |f|²), so it is
        // refused; (2.999, 0, 4) is inside, (3.001, 0, 4) outside.
        let c = contact(Vec3::new(0.0, 0.0, 1.0), 0.75);
        assert!(!force_in_cone(Vec3::new(3.0, 0.0, 4.0), &c));
        assert!(force_in_cone(Vec3::new(2.999, 0.0, 4.0), &c));
        assert!(!force_in_cone(Vec3::new(3.001, 0.0, 4.0), &c));
    }

    #[test]
    fn pow2_inverse_is_the_reciprocal_power_of_two() {
        assert_eq!(pow2_inverse(1.0), 1.0);
        assert_eq!(pow2_inverse(3.0), 0.5);
        assert_eq!(pow2_inverse(0.3), 4.0);
        assert!(pow2_inverse(1e-300) * 1e-300 >= 1.0);
    }
}
