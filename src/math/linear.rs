//! Dense 7×7 linear algebra in f64: the barycentric frames of 7-point
//! simplices in wrench space R^6 (six coordinates and the affine row), used
//! by the interior search of the complete test and by the closure-witness
//! check.
//!
//! Products of two f32 values are exact in f64, so systems built from f32
//! data keep about 1e-16 times their condition number; every caller either
//! bounds that error rigorously ([`enclosed_positive_solution`]) or checks
//! its residual against a margin far above it.

use crate::math::lanes::lanewise;

/// Order of the systems: a 7-point simplex of R^6 with its affine row.
pub const N: usize = 7;

/// A square f64 matrix, row-major.
pub type Matrix = [[f64; N]; N];

/// `m[r][c]`, zero outside the matrix (the kernel has no panicking index).
#[inline]
pub fn entry(m: &Matrix, r: usize, c: usize) -> f64 {
    m.get(r).and_then(|row| row.get(c)).copied().unwrap_or(0.0)
}

/// `A⁻¹` by Gauss–Jordan elimination with partial pivoting, or `None` when
/// a pivot is not larger than `flat` times the largest entry of `A` (the
/// matrix is numerically singular), and for a matrix with an entry that is
/// not finite. At most `N` eliminations of `N` rows of `N` entries each.
///
/// In place: after step `c`, column `c` of `A` is the unit vector `e_c`
/// and needs no storage, so its slot holds the column of `A⁻¹` that the
/// step starts (that of the pivot row's original index); the columns are
/// put in order at the end. Each entry gets the same operations, in the
/// same order, as in the textbook elimination of `[A | I]`; the entries
/// that one skips are those it multiplies by an exact zero.
// Never inlined (here and in the other f64 steps of the witness): a call's
// frame is then reused by its siblings instead of adding to its caller's,
// which keeps the stack of the complete test small on MCUs.
#[inline(never)]
pub fn inverse(a: &Matrix, flat: f64) -> Option<Matrix> {
    let largest = largest_magnitude(a)?;
    let mut m = *a;
    // `origin[r]`: the original index of the row now in position `r`.
    let mut origin: [usize; N] = core::array::from_fn(|r| r);
    for c in 0..N {
        // The largest `|m[r][c]|` for `r >= c`, the last of equals (as
        // `Iterator::max_by`), by `total_cmp` (NaN counts largest).
        let (mut p, mut best) = (c, f64::NEG_INFINITY);
        for (r, row) in m.iter().enumerate().skip(c) {
            let v = entry_of(row, c).abs();
            if v.total_cmp(&best).is_ge() {
                (p, best) = (r, v);
            }
        }
        let pivot = entry(&m, p, c);
        if !(pivot.abs() > flat * largest && pivot.is_finite()) {
            return None;
        }
        swap_rows(&mut m, c, p);
        swap_rows(&mut origin, c, p);
        eliminate_in_place(&mut m, c);
    }
    let mut inv = [[0.0f64; N]; N];
    for (inv_row, row) in inv.iter_mut().zip(m.iter()) {
        for (&j, &v) in origin.iter().zip(row.iter()) {
            if let Some(slot) = inv_row.get_mut(j) {
                *slot = v;
            }
        }
    }
    Some(inv)
}

/// Swaps rows `i` and `j` of a fixed-size matrix; out-of-range indices
/// (never passed: pivot searches stay inside the matrix) swap nothing, so no
/// bounds check and no panic path remains.
#[inline]
pub(crate) fn swap_rows<T, const N: usize>(m: &mut [T; N], i: usize, j: usize) {
    if i < N && j < N {
        m.swap(i, j);
    }
}

/// The largest `|a_ij|`, or `None` if an entry is not finite. Row by row,
/// in lanes: a comparison that keeps the larger (the entries are finite
/// when it counts, so it is `f64::max`), and a sum that is not finite
/// exactly when some entry is not (`0·v` is 0 for finite `v`, NaN else).
fn largest_magnitude(a: &Matrix) -> Option<f64> {
    let mut largest = [0.0f64; N];
    let mut poison = [0.0f64; N];
    for row in a {
        for ((l, p), &v) in largest.iter_mut().zip(poison.iter_mut()).zip(row) {
            let v_abs = v.abs();
            *l = if v_abs > *l { v_abs } else { *l };
            *p += v * 0.0;
        }
    }
    let poison = poison.iter().fold(0.0f64, |s, &p| s + p);
    let largest = largest
        .iter()
        .fold(0.0f64, |m, &l| if l > m { l } else { m });
    (poison == 0.0).then_some(largest)
}

/// `row[c]`, zero outside the row.
#[inline]
fn entry_of(row: &[f64; N], c: usize) -> f64 {
    row.get(c).copied().unwrap_or(0.0)
}

/// Step `c` of [`inverse`] on rows already swapped: row `c` divided by its
/// entry `p` in column `c`, whose slot then holds `1/p` (the pivot row's
/// own unit entry of `I`, divided); every other row loses that multiple of
/// it, its slot `c` becoming `0 − factor/p` (its zero of `I`, reduced).
// Not `pivot_on` followed by a fix of column `c`: the same bits, but 14 %
// more instructions in the inverse (it divides and reduces the column it
// then overwrites, and needs the column saved first).
fn eliminate_in_place(m: &mut Matrix, c: usize) {
    let Some(mut unit) = m.get(c).copied() else {
        return;
    };
    let p = entry_of(&unit, c);
    for v in unit.iter_mut() {
        *v /= p;
    }
    if let Some(slot) = unit.get_mut(c) {
        *slot = 1.0 / p;
    }
    for (r, other) in m.iter_mut().enumerate() {
        if r == c {
            *other = unit;
            continue;
        }
        let factor = entry_of(other, c);
        if let Some(slot) = other.get_mut(c) {
            *slot = 0.0;
        }
        for (x, u) in other.iter_mut().zip(unit.iter()) {
            *x -= factor * u;
        }
    }
}

/// One Gauss–Jordan step: row `row` divided by its entry in `column`, and
/// that multiple of it subtracted from every other row so that `column`
/// becomes the unit vector. The caller ensures the entry is a usable
/// pivot (non-zero, finite); out-of-range indices leave `m` as it is.
pub fn pivot_on<const W: usize, const R: usize>(m: &mut [[f64; W]; R], row: usize, column: usize) {
    let Some(mut unit) = m.get(row).copied() else {
        return;
    };
    let p = unit.get(column).copied().unwrap_or(1.0);
    for v in unit.iter_mut() {
        *v /= p;
    }
    for (r, other) in m.iter_mut().enumerate() {
        if r == row {
            *other = unit;
            continue;
        }
        let factor = other.get(column).copied().unwrap_or(0.0);
        for (x, u) in other.iter_mut().zip(unit.iter()) {
            *x -= factor * u;
        }
    }
}

/// Relative rounding bound of an f64 dot product of at most `2N` terms
/// (`γ_14 = 14u/(1 − 14u)` is 1.6e-15), doubled for safety.
const DOT_ROUNDING: f64 = 4e-15;

/// Inflation of every computed upper bound: the sums and products that form
/// a bound round too (by less than `γ_14`).
const INFLATE: f64 = 1.0 + 1e-13;

/// Absolute allowance per dot product for underflow (each f64 operation
/// loses at most 2^-1075 to it); callers keep their entries near unit size,
/// so this is negligible yet covers any gradual underflow.
const UNDERFLOW: f64 = 1e-290;

/// A right-hand side `b` with an entrywise error allowance: the system's
/// `b` is any vector within `err` of `value`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rhs {
    /// The computed right-hand side.
    pub value: [f64; N],
    /// `|b − value| <= err` entrywise.
    pub err: [f64; N],
}

impl Rhs {
    /// `e_7` exactly: the barycentric weights of the origin.
    pub const LAST_UNIT: Rhs = Rhs {
        value: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        err: [0.0; N],
    };
}

/// Is the solution `λ` of `A λ = b` strictly positive, and `A`
/// non-singular, for *every* matrix `A` within `err` of `a` entrywise
/// (`|A − a| <= err`) and every `b` within `rhs.err` of `rhs.value`? A
/// rigorous check in f64 without directed rounding (a Krawczyk-type
/// enclosure):
/// - `R ≈ a⁻¹` by elimination and `λ̃ ≈ R b̃` (any computed vector: the
///   bound below is on the distance of the exact solution from it);
/// - `β` bounds `‖I − R A‖∞` from the computed `I − R a`, its rounding
///   (`DOT_ROUNDING` of the absolute sums) and `|R|·err`;
/// - `r̂` bounds the residual `|b − A λ̃|` the same way, `rhs.err` added;
/// - if `β < 1`, `R A` and hence `A` are non-singular and
///   `‖λ − λ̃‖∞ <= ‖|R| r̂‖∞ / (1 − β)`; the answer is true when every
///   `λ̃_j` exceeds that bound.
///
/// False whenever any quantity is not finite or the bound fails: "not
/// proven", never a wrong "yes". Entries of `a` should be near unit size
/// (scale rows and columns by powers of two first).
pub fn enclosed_positive_solution(a: &Matrix, err: &Matrix, rhs: &Rhs) -> bool {
    inverse(a, INVERSE_FLAT).is_some_and(|r| enclosed_with_inverse(a, err, rhs, &r))
}

/// Flatness below which [`enclosed_positive_solution`] calls `a` singular
/// ([`inverse`]'s `flat`).
pub const INVERSE_FLAT: f64 = 1e-14;

/// [`enclosed_positive_solution`] with `r`, the caller's
/// [`inverse`]`(a, INVERSE_FLAT)` (for a caller that needs `a⁻¹` itself).
/// The check stays rigorous for any `r`: its bounds are computed from the
/// `r` given, and a poor one only makes `β` large.
#[inline(never)]
pub fn enclosed_with_inverse(a: &Matrix, err: &Matrix, rhs: &Rhs, r: &Matrix) -> bool {
    let lambda: [f64; N] = r.map(|row| {
        row.iter()
            .zip(rhs.value.iter())
            .fold(0.0f64, |s, (x, y)| s + x * y)
    });
    let beta = contraction_bound(a, err, r);
    if !(beta < 0.75) {
        return false;
    }
    let residual = residual_bound(a, err, rhs, &lambda);
    let mut reach = 0.0f64;
    for row in r.iter() {
        let s = row
            .iter()
            .zip(residual.iter())
            .fold(0.0f64, |s, (x, y)| s + x.abs() * y);
        // A NaN row makes the reach infinite (`f64::max` would drop it).
        reach = if s.is_nan() {
            f64::INFINITY
        } else {
            reach.max(s)
        };
    }
    let bound = reach * INFLATE * INFLATE / (1.0 - beta) + UNDERFLOW;
    bound.is_finite() && lambda.iter().all(|&l| l > bound)
}

/// Upper bound of `‖I − R A‖∞` over `|A − a| <= err`: the largest over
/// rows `i` of `Σ_k |c_ik| + Σ_l |R_il| (DOT_ROUNDING·α_l + ε_l)` (plus
/// `DOT_ROUNDING` for the identity's term), with `c = I − R a` computed,
/// `α_l = Σ_k |a_lk|` and `ε_l = Σ_k err_lk`.
///
/// Why that bounds it: `|(I − R A)_ik| <= |(I − R a)_ik| + Σ_l |R_il|
/// err_lk`, and the computed `c_ik` is within `γ_8 (δ_ik + Σ_l |R_il|
/// |a_lk|)` of the exact `(I − R a)_ik` (`DOT_ROUNDING` is more than four
/// times `γ_8`). Summed over `k`, both allowances are sums over `l` of
/// `|R_il|` times a row sum of `|a|` or `err`: the same reals as the
/// entrywise products summed, formed with a few dozen roundings (relative
/// `γ_22 < 3e-15`), which `INFLATE` (`1e-13`) covers. One product `R a`
/// (`N³` multiply–adds, a whole row of it at a time, in loops the compiler
/// turns into vector instructions) and `2N²` more.
fn contraction_bound(a: &Matrix, err: &Matrix, r: &Matrix) -> f64 {
    let row_sums =
        |m: &Matrix, f: fn(f64) -> f64| m.map(|row| row.iter().fold(0.0f64, |s, &v| s + f(v)));
    let size = row_sums(a, f64::abs);
    let spread = row_sums(err, |v| v);
    let weights = lanewise(&size, &spread, |s, e| DOT_ROUNDING * s + e);
    let mut beta = 0.0f64;
    for (i, r_row) in r.iter().enumerate() {
        let mut c = [0.0f64; N];
        if let Some(one) = c.get_mut(i) {
            *one = 1.0;
        }
        for (&rl, a_row) in r_row.iter().zip(a.iter()) {
            for (c, &alk) in c.iter_mut().zip(a_row.iter()) {
                *c -= rl * alk;
            }
        }
        let mut row_sum = DOT_ROUNDING;
        for ((c, &rl), w) in c.iter().zip(r_row.iter()).zip(weights.iter()) {
            row_sum += c.abs() + rl.abs() * w;
        }
        let bound = (row_sum * INFLATE + 2.0 * N as f64 * UNDERFLOW) * INFLATE;
        // A NaN row is no bound (`f64::max` would drop it).
        if bound.is_nan() {
            return f64::INFINITY;
        }
        beta = beta.max(bound);
    }
    beta
}

/// Upper bound of `|b − A λ̃|` (each row) over `|A − a| <= err` and
/// `|b − rhs.value| <= rhs.err`.
fn residual_bound(a: &Matrix, err: &Matrix, rhs: &Rhs, lambda: &[f64; N]) -> [f64; N] {
    core::array::from_fn(|i| {
        let target = rhs.value.get(i).copied().unwrap_or(0.0);
        let allowance = rhs.err.get(i).copied().unwrap_or(0.0);
        let (mut c, mut magnitude, mut spread) = (target, target.abs(), allowance);
        for (k, &l) in lambda.iter().enumerate() {
            let aik = entry(a, i, k);
            c -= aik * l;
            magnitude += (aik * l).abs();
            spread += entry(err, i, k) * l.abs();
        }
        let bound = (c.abs() + DOT_ROUNDING * magnitude + spread) * INFLATE + UNDERFLOW;
        if bound.is_nan() {
            f64::INFINITY
        } else {
            bound
        }
    })
}

#[cfg(test)]
#[allow(clippy::indexing_slicing)]
mod tests {
    use super::*;

    /// Seven points of R^6: the six unit vectors and `−(1,…,1)` (a simplex
    /// with the origin inside at weights `1/7`… scaled: `λ_j = 1/7`).
    fn simplex(shift: f64) -> Matrix {
        let mut a = [[0.0; N]; N];
        for (j, row) in a.iter_mut().enumerate().take(6) {
            row[j] = 1.0;
            row[6] = -1.0 + shift;
        }
        a[6] = [1.0; N];
        a
    }

    #[test]
    fn origin_inside_a_simplex_is_proven() {
        // Hand-derived: Σ_{j<6} λ_j e_j + λ_6·(−1,…,1) = 0 and Σ λ = 1 give
        // λ_j = λ_6 = 1/7.
        let a = simplex(0.0);
        let r = inverse(&a, 1e-14);
        assert!(r.is_some());
        for row in &r.unwrap_or_default() {
            assert!((row[6] - 1.0 / 7.0).abs() < 1e-15);
        }
        assert!(enclosed_positive_solution(
            &a,
            &[[0.0; N]; N],
            &Rhs::LAST_UNIT
        ));
    }

    /// A scaled permutation `A_{i,σ(i)} = 2^i` (every step of the
    /// elimination swaps rows): its inverse is `(A⁻¹)_{σ(i),i} = 2^-i`,
    /// exact in binary, so the computed inverse must equal it bit for bit.
    #[test]
    fn a_scaled_permutation_is_inverted_exactly() {
        let sigma = [3usize, 6, 0, 5, 1, 4, 2];
        let mut a = [[0.0; N]; N];
        let mut expected = [[0.0; N]; N];
        for (i, &j) in sigma.iter().enumerate() {
            a[i][j] = f64::from(1u32 << i);
            expected[j][i] = 1.0 / f64::from(1u32 << i);
        }
        assert_eq!(inverse(&a, 1e-14), Some(expected));
    }

    /// A dense matrix with pivoting on most steps: `A·R` is the identity to
    /// within rounding (a property, independent of the elimination).
    #[test]
    fn a_dense_inverse_multiplies_to_the_identity() {
        let a: Matrix = core::array::from_fn(|i| {
            core::array::from_fn(|k| {
                let (i, k) = (i as f64, k as f64);
                (1.7 * i * k + 0.3 * k * k - 2.1 * i + 0.9).sin()
                    + if i == 6.0 - k { 0.5 } else { 0.0 }
            })
        });
        let r = inverse(&a, 1e-14).unwrap_or([[f64::NAN; N]; N]);
        for (i, a_row) in a.iter().enumerate() {
            for k in 0..N {
                let product: f64 = a_row.iter().zip(&r).map(|(x, r_row)| x * r_row[k]).sum();
                let identity = if i == k { 1.0 } else { 0.0 };
                assert!(
                    (product - identity).abs() < 1e-12,
                    "(A·R)[{i}][{k}] = {product}"
                );
            }
        }
    }

    #[test]
    fn origin_on_or_outside_a_facet_is_not_proven() {
        // The last point at (0,…,0): origin on the boundary (λ_j = 0 for
        // j < 6); at (+1,…,+1): outside.
        assert!(!enclosed_positive_solution(
            &simplex(1.0),
            &[[0.0; N]; N],
            &Rhs::LAST_UNIT
        ));
        assert!(!enclosed_positive_solution(
            &simplex(2.0),
            &[[0.0; N]; N],
            &Rhs::LAST_UNIT
        ));
    }

    /// The enclosure's verdict on `a` with the same allowance everywhere.
    fn proven(a: &Matrix, allowance: f64) -> bool {
        enclosed_positive_solution(a, &[[allowance; N]; N], &Rhs::LAST_UNIT)
    }

    #[test]
    fn an_error_allowance_that_reaches_the_boundary_refuses() {
        // λ_j = 1/7 needs perturbations below about that to stay positive;
        // an allowance of 0.2 in every entry admits a singular matrix.
        let a = simplex(0.0);
        assert!(proven(&a, 1e-6));
        assert!(!proven(&a, 0.2));
    }

    #[test]
    fn singular_and_non_finite_matrices_are_refused() {
        let mut a = simplex(0.0);
        a[1] = a[0];
        let mut b = simplex(0.0);
        b[2][3] = f64::NAN;
        let mut c = simplex(0.0);
        c[2][3] = f64::INFINITY;
        for m in [a, b, c] {
            assert!(!proven(&m, 0.0));
        }
    }

    /// An allowance that is not a number, in one entry of `err` or of the
    /// right-hand side's, proves nothing (a NaN row of a bound is no bound).
    #[test]
    fn an_allowance_that_is_not_a_number_refuses() {
        let a = simplex(0.0);
        for (r, c) in [(0, 0), (3, 6), (6, 2)] {
            let mut err = [[0.0; N]; N];
            err[r][c] = f64::NAN;
            assert!(!enclosed_positive_solution(&a, &err, &Rhs::LAST_UNIT));
        }
        // The contraction bound on its own refuses too (the residual bound
        // would catch the NaN as well, so the verdict alone cannot show it).
        let r = inverse(&a, INVERSE_FLAT).unwrap_or([[0.0; N]; N]);
        let mut err = [[0.0; N]; N];
        err[3][6] = f64::NAN;
        assert!(!(contraction_bound(&a, &err, &r) < 0.75));
        assert!(contraction_bound(&a, &[[0.0; N]; N], &r) < 0.75);
        let mut rhs = Rhs::LAST_UNIT;
        rhs.err[4] = f64::NAN;
        assert!(!enclosed_positive_solution(&a, &[[0.0; N]; N], &rhs));
        assert!(enclosed_positive_solution(
            &a,
            &[[0.0; N]; N],
            &Rhs::LAST_UNIT
        ));
    }

    #[test]
    fn a_right_hand_side_and_its_allowance_are_enclosed() {
        // Hand-derived: rows i < 6 read λ_i − λ_6 = b_i and the last
        // Σ λ = 1, so λ_6 = (1 − Σ b_i)/7 and λ_i = b_i + λ_6. With
        // b_0 = −0.1: λ_6 = λ_1..5 = 1.1/7, λ_0 = 0.4/7 > 0; with
        // b_0 = −0.2: λ_0 = −0.2/7 < 0.
        let a = simplex(0.0);
        let rhs = |b0: f64, err: f64| Rhs {
            value: [b0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
            err: [err; N],
        };
        assert!(enclosed_positive_solution(
            &a,
            &[[0.0; N]; N],
            &rhs(-0.1, 0.0)
        ));
        assert!(enclosed_positive_solution(
            &a,
            &[[0.0; N]; N],
            &rhs(-0.1, 1e-4)
        ));
        assert!(!enclosed_positive_solution(
            &a,
            &[[0.0; N]; N],
            &rhs(-0.2, 0.0)
        ));
        // An allowance of 0.05 in every entry of b can move λ_0 below zero.
        assert!(!enclosed_positive_solution(
            &a,
            &[[0.0; N]; N],
            &rhs(-0.1, 0.05)
        ));
    }
}
