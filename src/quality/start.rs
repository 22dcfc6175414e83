//! The starting simplex of the Ferrari–Canny refinement (Ferrari & Canny,
//! "Planning optimal grasps", ICRA 1992, measure ε over the wrench disks
//! `D_i = {(f, (p_i − c) × f / L) : f = n̂_i + t, t ⊥ n̂_i, |t| <= mu_i}`):
//! seven disk points whose simplex provably contains the origin in its
//! interior.
//!
//! The first candidate is the complete test's own proof of force closure:
//! the seven basis forces of its [`ClosureWitness`], each scaled to unit
//! normal part (a positive scaling, which keeps the origin inside the
//! simplex of the wrenches; so does the change of reference point and
//! torque scale, a linear bijection of wrench space) and put on its f64
//! disk. When there is none, or its simplex is not proved (a witness that
//! needs its extra forces), the complete test's engine (Wolfe's method,
//! then its f64 pivot search) runs on the f32 disks
//! ([`super::disks::StartDisks`]), and again from seven fixed generic
//! directions when that fails; the points of the simplex it ends on are
//! projected onto the f64 disks. The origin's interiority is proved by
//! a verified linear solve: with `A` the 7×7 matrix of columns `(p_j, 1)`,
//! `X` a computed inverse and `E = I − XA` (bounded with its rounding,
//! `‖E‖∞ <= ρ < 1/2`), the barycentric coordinates `λ = A⁻¹e_7` of the
//! origin satisfy `‖λ − Xe_7‖∞ <= ρ/(1 − ρ)·‖Xe_7‖∞` (since
//! `A⁻¹ = (I − E)⁻¹X`), so `min_j (Xe_7)_j` above that bound proves every
//! `λ_j > 0`: `A` is invertible and the origin strictly inside.

use super::disks::Disks;
use super::round::{Point, MARGIN};
use crate::closure::gjk::GjkConfig;
use crate::closure::interior::search_with_simplex;
use crate::closure::space::{dot6, SupportMap, Vec6};
use crate::closure::{last_simplex, SEARCH_PIVOTS};
use crate::math::linear::{self, Matrix};
use crate::witness::ClosureWitness;

/// A starting simplex: seven disk points with the origin proved strictly
/// inside, and for each `j` an approximate normal of the facet opposite
/// point `j` (row `j` of the computed inverse, whose first six entries are
/// orthogonal to the differences of the other six points up to rounding).
/// The normals are only candidates: the polytope certifies each facet's
/// plane at its vertices, whatever normal it is given.
pub(crate) struct Simplex {
    pub(crate) points: [Point; 7],
    pub(crate) normals: [Point; 7],
}

/// Seven disk points (f64) with the origin proved strictly inside their
/// simplex, or `None` when neither the complete test's `witness` nor its
/// engine gives one or the proof fails (the origin on, or within rounding
/// of, the boundary of the hull).
pub(crate) fn simplex(disks: &Disks, witness: Option<&ClosureWitness>) -> Option<Simplex> {
    let verified = |points: [Point; 7]| {
        proved_inside(&points).map(|x| Simplex {
            points,
            normals: x.map(|row| core::array::from_fn(|k| row.get(k).copied().unwrap_or(0.0))),
        })
    };
    if let Some(w) = witness {
        let mut points = [[0.0f64; 6]; 7];
        let mut placed = true;
        for ((point, &contact), force) in points
            .iter_mut()
            .zip(w.contacts.iter())
            .zip(w.forces.iter())
        {
            match disks.unit_normal_point(contact, force) {
                Some(q) => *point = q,
                None => placed = false,
            }
        }
        if let Some(found) = placed.then(|| verified(points)).flatten() {
            return Some(found);
        }
    }
    let f32_disks = disks.start_disks();
    let proved = |points: [Vec6; 7]| verified(points.map(|w| disks.project(&w)));
    if let Some(found) = last_simplex(&f32_disks, &GjkConfig::DEFAULT).and_then(proved) {
        return Some(found);
    }
    // Symmetric grasps put the origin on lower-dimensional faces of the
    // simplices the engine meets (antipodal disk centres, say), where its
    // ratio tests tie. Support points in seven fixed directions of no
    // symmetry, pivoted by the same search, break the ties.
    let seeds = GENERIC.map(|d| f32_disks.lowest_point(&d));
    let size = seeds.iter().map(|p| dot6(p, p)).fold(0.0f32, f32::max);
    let margin = GjkConfig::DEFAULT.inside_tolerance * crate::math::scalar::sqrt(size);
    // Whatever the search concludes (its f32 verdicts can be too
    // cautious), the verified solve judges the simplex it ends on.
    let (_, points) = search_with_simplex(&f32_disks, &seeds, margin, SEARCH_PIVOTS);
    proved(points)
}

/// Seven directions of R^6 with no symmetry that positively span it (the
/// last is minus the sum of the others).
const GENERIC: [Vec6; 7] = [
    [0.83, -0.21, 0.37, 0.11, -0.53, 0.29],
    [-0.17, 0.91, 0.23, -0.41, 0.07, 0.61],
    [0.31, 0.13, -0.87, 0.47, 0.19, -0.23],
    [-0.59, -0.33, 0.09, 0.79, 0.43, -0.11],
    [0.07, -0.47, -0.29, -0.19, 0.83, 0.41],
    [-0.23, 0.39, 0.61, -0.13, -0.31, -0.89],
    [-0.22, -0.42, -0.14, -0.64, -0.68, -0.08],
];

/// Entry `(r, c)` of the 7×7 matrix with columns `(p_c, 1)`.
#[inline]
fn column_entry(points: &[Point; 7], r: usize, c: usize) -> f64 {
    points
        .get(c)
        .map_or(0.0, |p| p.get(r).copied().unwrap_or(1.0))
}

/// Is the origin strictly inside the simplex of `points`, by the verified
/// solve of the module docs?
#[cfg(test)]
fn contains_origin(points: &[Point; 7]) -> bool {
    proved_inside(points).is_some()
}

/// The computed inverse `X` of the module docs when it proves the origin
/// strictly inside the simplex of `points`, `None` otherwise.
fn proved_inside(points: &[Point; 7]) -> Option<[[f64; 7]; 7]> {
    let x = inverse(points)?;
    let mut rho = 0.0f64;
    for (i, row) in x.iter().enumerate() {
        let mut row_sum = 0.0f64;
        for j in 0..7 {
            let mut e = if i == j { 1.0 } else { 0.0 };
            let mut size = 1.0f64;
            for (k, &xik) in row.iter().enumerate() {
                let a = column_entry(points, k, j);
                e -= xik * a;
                size += (xik * a).abs();
            }
            row_sum += e.abs() + 1e2 * MARGIN * size;
        }
        rho = rho.max(row_sum);
    }
    if !(rho < 0.5) {
        return None;
    }
    let lambda: [f64; 7] = core::array::from_fn(|i| {
        x.get(i)
            .and_then(|row| row.get(6))
            .copied()
            .unwrap_or(f64::NAN)
    });
    let largest = lambda.iter().fold(0.0f64, |m, l| m.max(l.abs()));
    let bound = rho / (1.0 - rho) * largest * (1.0 + MARGIN);
    lambda.iter().all(|&l| l > bound).then_some(x)
}

/// The inverse of the matrix with columns `(p_c, 1)` by the kernel's
/// Gauss–Jordan elimination ([`linear::inverse`]); `None` if a pivot
/// vanishes or anything is not finite.
fn inverse(points: &[Point; 7]) -> Option<Matrix> {
    let a: Matrix = core::array::from_fn(|r| core::array::from_fn(|c| column_entry(points, r, c)));
    linear::inverse(&a, 0.0).filter(|x| x.iter().flatten().all(|v| v.is_finite()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn regular_simplex(shift: f64) -> [Point; 7] {
        // e_1..e_6 and −(1,…,1), every point moved by `shift` along e_1:
        // the origin's weights are λ_6 = λ_j = (1 + shift)/7 (j >= 1) and
        // λ_0 = (1 + shift)/7 − shift, positive exactly for shift < 1/6.
        let mut p = [[0.0f64; 6]; 7];
        for (i, v) in p.iter_mut().enumerate().take(6) {
            v[i] = 1.0;
        }
        p[6] = [-1.0; 6];
        for v in p.iter_mut() {
            v[0] += shift;
        }
        p
    }

    #[test]
    fn origin_inside_and_outside() {
        assert!(contains_origin(&regular_simplex(0.0)));
        assert!(contains_origin(&regular_simplex(0.16)));
        assert!(!contains_origin(&regular_simplex(1.0 / 6.0 + 1e-9)));
        assert!(!contains_origin(&regular_simplex(0.5)));
        let mut flat = regular_simplex(0.0);
        flat[6] = [0.0; 6];
        flat[6][0] = -1.0;
        flat[5] = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        assert!(!contains_origin(&flat));
    }
}
