//! Dense 7×7 linear algebra in f64: the barycentric frames of 7-point
//! simplices in wrench space R^6 (six coordinates and the affine row), used
//! by the interior search of the complete test and by the closure-witness
//! check.
//!
//! Products of two f32 values are exact in f64, so systems built from f32
//! data keep about 1e-16 times their condition number; every caller either
//! bounds that error rigorously ([`enclosed_positive_solution`]) or checks
//! its residual against a margin far above it.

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
/// matrix is numerically singular) or not finite. At most `N` eliminations
/// of `N` rows each.
// Never inlined (here and in the other f64 steps of the witness): a call's
// frame is then reused by its siblings instead of adding to its caller's,
// which keeps the stack of the complete test small on MCUs.
#[inline(never)]
pub fn inverse(a: &Matrix, flat: f64) -> Option<Matrix> {
    let largest = a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    // `[A | I]`, eliminated in whole rows of fixed width (`pivot_on`), in
    // loops the compiler turns into vector instructions.
    let mut m = [[0.0f64; 2 * N]; N];
    for (r, (row, source)) in m.iter_mut().zip(a.iter()).enumerate() {
        let (left, right) = row.split_at_mut(N);
        left.copy_from_slice(source);
        if let Some(one) = right.get_mut(r) {
            *one = 1.0;
        }
    }
    for c in 0..N {
        // The largest `|m[r][c]|` for `r >= c`, the last of equals (as
        // `Iterator::max_by`), by `total_cmp` (NaN counts largest).
        let (mut p, mut best) = (c, f64::NEG_INFINITY);
        for (r, row) in m.iter().enumerate().skip(c) {
            let v = row.get(c).copied().unwrap_or(0.0).abs();
            if v.total_cmp(&best).is_ge() {
                (p, best) = (r, v);
            }
        }
        let pivot = augmented(&m, p, c);
        if !(pivot.abs() > flat * largest && pivot.is_finite()) {
            return None;
        }
        swap_rows(&mut m, c, p);
        pivot_on(&mut m, c, c);
    }
    let mut inv = [[0.0f64; N]; N];
    for (inv_row, row) in inv.iter_mut().zip(m.iter()) {
        inv_row.copy_from_slice(row.get(N..).unwrap_or(&[0.0; N]));
    }
    Some(inv)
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

/// Exchanges rows `a` and `b` (no panicking path: out-of-range indices
/// leave the matrix as it is).
fn swap_rows(m: &mut [[f64; 2 * N]; N], a: usize, b: usize) {
    if let (Some(&ra), Some(&rb)) = (m.get(a), m.get(b)) {
        if let Some(slot) = m.get_mut(a) {
            *slot = rb;
        }
        if let Some(slot) = m.get_mut(b) {
            *slot = ra;
        }
    }
}

#[inline]
fn augmented(m: &[[f64; 2 * N]; N], r: usize, c: usize) -> f64 {
    m.get(r).and_then(|row| row.get(c)).copied().unwrap_or(0.0)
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
#[inline(never)]
pub fn enclosed_positive_solution(a: &Matrix, err: &Matrix, rhs: &Rhs) -> bool {
    let Some(r) = inverse(a, 1e-14) else {
        return false;
    };
    let lambda: [f64; N] = r.map(|row| {
        row.iter()
            .zip(rhs.value.iter())
            .fold(0.0f64, |s, (x, y)| s + x * y)
    });
    let beta = contraction_bound(a, err, &r);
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
        reach = reach.max(s);
    }
    let bound = reach * INFLATE * INFLATE / (1.0 - beta) + UNDERFLOW;
    bound.is_finite() && lambda.iter().all(|&l| l > bound)
}

/// Upper bound of `‖I − R A‖∞` over `|A − a| <= err`. Each entry's sums
/// run over `l` in order, as written out for one entry (so the bound is the
/// same bits), but for a whole row of `R A` at once: rows of `a` and `err`
/// are read whole, in loops the compiler turns into vector instructions.
fn contraction_bound(a: &Matrix, err: &Matrix, r: &Matrix) -> f64 {
    let mut beta = 0.0f64;
    for (i, r_row) in r.iter().enumerate() {
        let mut c = [0.0f64; N];
        if let Some(one) = c.get_mut(i) {
            *one = 1.0;
        }
        let mut magnitude = c;
        let mut spread = [0.0f64; N];
        for ((&rl, a_row), err_row) in r_row.iter().zip(a.iter()).zip(err.iter()) {
            for ((((c, m), s), &alk), &elk) in c
                .iter_mut()
                .zip(magnitude.iter_mut())
                .zip(spread.iter_mut())
                .zip(a_row.iter())
                .zip(err_row.iter())
            {
                let product = rl * alk;
                *c -= product;
                *m += product.abs();
                *s += rl.abs() * elk;
            }
        }
        let mut row_sum = 0.0f64;
        for ((c, m), s) in c.iter().zip(magnitude.iter()).zip(spread.iter()) {
            row_sum += (c.abs() + DOT_ROUNDING * m + s) * INFLATE + UNDERFLOW;
        }
        beta = beta.max(row_sum * INFLATE);
    }
    if beta.is_nan() {
        f64::INFINITY
    } else {
        beta
    }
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
