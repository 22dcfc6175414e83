//! Completing a simplex whose origin lies on a face (Section II of the
//! paper: a grasp is force closure when its contact wrenches positively
//! span R^6; a positive spanning set need not be a simplex).
//!
//! Where every 7-point simplex of wrenches the searches of [`super::interior`]
//! reach has the origin on a face — two frictionless contacts pushing
//! against each other along one line make exactly opposite wrenches, and
//! coplanar layouts do the same in another way — weighted extra points of
//! the wrench set raise every barycentric weight of the origin above zero:
//! the closure witness's extra forces. By Steinitz's theorem twelve points
//! (seven and [`EXTRAS`]) always suffice.

use super::interior::Frame;
use super::space::{SupportMap, Vec6, MAX_SIMPLEX};
use crate::math::linear;

/// Rows of the barycentric system: six coordinates and the affine row.
const DIM: usize = MAX_SIMPLEX;

/// Most extra points of an [`Extended`] simplex: with its seven vertices,
/// twice the dimension of wrench space (Steinitz's bound on the points that
/// put the origin strictly inside their hull).
pub(crate) const EXTRAS: usize = 5;

/// Most candidate extra points an extension prices (one per round).
const CANDIDATES: usize = 12;

/// Most simplex-method pivots of one solve of the extension's program.
const PROGRAM_PIVOTS: usize = 64;

/// A simplex of set points and further set points with positive weights
/// such that `Σ λ_j basis_j + Σ_k weights_k·extras_k = 0` with `Σ λ_j = 1`
/// and every `λ_j > 0` (in f64, to be proven by the witness check): the
/// origin is strictly inside the hull of all of them although it may lie on
/// a face of the simplex.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Extended {
    /// The simplex.
    pub(crate) basis: [Vec6; MAX_SIMPLEX],
    /// The extra points; entries from `count` on are unused.
    pub(crate) extras: [Vec6; EXTRAS],
    /// The extra points' weights.
    pub(crate) weights: [f32; EXTRAS],
    /// How many extras are used.
    pub(crate) count: usize,
}

/// Completes a simplex whose origin lies on (or just beyond) some of its
/// faces (module docs).
///
/// The weights solve the linear program "raise the smallest weight
/// `min_j (λ_j − Σ_k c_k m_kj)` as far as possible over `c >= 0`" (`m_k`
/// the change of the weights per unit weight of candidate `k`) by the
/// simplex method, and the candidates come by column generation: the
/// program's dual prices `y` ask the support map for the set point that
/// lowers `Σ_j y_j λ_j` most, the only kind of point that can improve the
/// program, until none improves it. `None` for a flat simplex, an origin
/// already clear of every face, or no completion with every weight
/// positive within [`EXTRAS`] points. At most [`CANDIDATES`] support points
/// and as many solves of at most [`PROGRAM_PIVOTS`] pivots.
#[inline(never)]
pub(crate) fn extend<S: SupportMap>(set: &S, points: &[Vec6; MAX_SIMPLEX]) -> Option<Extended> {
    let frame = Frame::of(points)?;
    let lambda = frame.weights_of(&[0.0; 6]);
    let mut program = Program::new(lambda);
    let mut solution = program.solve()?;
    for _ in 0..CANDIDATES {
        let q = set.lowest_point(&frame.priced_direction(&solution.prices));
        let change = weight_change(&frame, &lambda, &q);
        // A candidate improves the program only if it lowers the priced
        // weights.
        let priced: f64 = solution
            .prices
            .iter()
            .zip(change.iter())
            .map(|(y, m)| y * m)
            .sum();
        if !(priced < -1e-12 * solution.depth.abs().max(1e-300)) || !program.add(q, change) {
            break;
        }
        solution = program.solve()?;
    }
    program.extended(points, &solution)
}

/// The change of the origin's barycentric weights per unit weight of the
/// extra point `q`: the weights of `q` less those of the origin.
fn weight_change(frame: &Frame, lambda: &[f64; DIM], q: &Vec6) -> [f64; DIM] {
    let of_q = frame.weights_of(q);
    core::array::from_fn(|j| {
        of_q.get(j).copied().unwrap_or(0.0) - lambda.get(j).copied().unwrap_or(0.0)
    })
}

impl Frame {
    /// The direction `Σ_j y_j ∇λ_j` (its lowest set point lowers the
    /// priced weights most), scaled to a largest entry of one.
    fn priced_direction(&self, prices: &[f64; DIM]) -> Vec6 {
        let mut x = [0.0f64; 6];
        for (row, &y) in self.inverse.iter().zip(prices.iter()) {
            for (xi, &a) in x.iter_mut().zip(row.iter()) {
                *xi += y * a;
            }
        }
        let largest = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let scale = if largest > 0.0 { 1.0 / largest } else { 0.0 };
        x.map(|v| (v * scale) as f32)
    }
}

/// Columns of the extension's tableau: the raised minimum `τ`, the
/// candidates' weights, the seven slacks, the right-hand side.
const COLUMNS: usize = 1 + CANDIDATES + DIM + 1;

/// The extension's linear program over the candidates so far:
/// maximise `τ` subject to `τ + Σ_k m_kj c_k + s_j = λ_j − t0` (`t0` the
/// smallest weight, so that the origin `c = 0` is a feasible start),
/// `c, s, τ >= 0`.
struct Program {
    lambda: [f64; DIM],
    floor: f64,
    candidates: heapless::Vec<Candidate, CANDIDATES>,
}

/// A candidate extra point and the change of the origin's weights per unit
/// weight of it.
struct Candidate {
    point: Vec6,
    change: [f64; DIM],
}

/// An optimal solution of [`Program`]: the candidates' weights, the
/// smallest weight reached and the dual prices of the seven weights.
struct Solution {
    weights: [f64; CANDIDATES],
    depth: f64,
    prices: [f64; DIM],
}

impl Program {
    fn new(lambda: [f64; DIM]) -> Program {
        let floor = lambda.iter().fold(f64::INFINITY, |m, &l| m.min(l));
        Program {
            lambda,
            floor,
            candidates: heapless::Vec::new(),
        }
    }

    /// Adds a candidate; false when full or already present.
    fn add(&mut self, point: Vec6, change: [f64; DIM]) -> bool {
        !self.candidates.iter().any(|c| c.point == point)
            && self.candidates.push(Candidate { point, change }).is_ok()
    }

    /// The simplex method with Bland's rule (no cycling) from the slack
    /// basis; `None` at the pivot cap or on a non-finite entry.
    fn solve(&self) -> Option<Solution> {
        let mut t = [[0.0f64; COLUMNS]; DIM + 1];
        let mut basis = [0usize; DIM];
        for (j, (row, b)) in t.iter_mut().zip(basis.iter_mut()).enumerate() {
            let rhs = self.lambda.get(j).copied().unwrap_or(0.0) - self.floor;
            for (k, x) in row.iter_mut().enumerate() {
                *x = if k == 0 {
                    1.0
                } else if k <= CANDIDATES {
                    self.candidates
                        .get(k - 1)
                        .map_or(0.0, |c| c.change.get(j).copied().unwrap_or(0.0))
                } else if k == 1 + CANDIDATES + j {
                    1.0
                } else if k == COLUMNS - 1 {
                    rhs
                } else {
                    0.0
                };
            }
            *b = 1 + CANDIDATES + j;
        }
        if let Some(objective) = t.get_mut(DIM) {
            if let Some(x) = objective.first_mut() {
                *x = -1.0;
            }
        }
        for _ in 0..PROGRAM_PIVOTS {
            let objective = t.get(DIM)?;
            let Some(entering) = (0..COLUMNS - 1).find(|&k| {
                objective.get(k).is_some_and(|&c| c < -1e-15)
                    && (k == 0 || k > CANDIDATES || k <= self.candidates.len())
            }) else {
                return self.solution(&t, &basis);
            };
            let leaving = ratio_test(&t, &basis, entering)?;
            linear::pivot_on(&mut t, leaving, entering);
            if let Some(b) = basis.get_mut(leaving) {
                *b = entering;
            }
        }
        None
    }

    fn solution(&self, t: &[[f64; COLUMNS]; DIM + 1], basis: &[usize; DIM]) -> Option<Solution> {
        let mut weights = [0.0f64; CANDIDATES];
        let mut tau = 0.0f64;
        for (row, &b) in t.iter().zip(basis.iter()) {
            let value = row.get(COLUMNS - 1).copied().unwrap_or(0.0);
            if b == 0 {
                tau = value;
            } else if let Some(w) = weights.get_mut(b.wrapping_sub(1)) {
                *w = value;
            }
        }
        let objective = t.get(DIM)?;
        let prices: [f64; DIM] =
            core::array::from_fn(|j| objective.get(1 + CANDIDATES + j).copied().unwrap_or(0.0));
        let depth = self.floor + tau;
        (depth.is_finite() && prices.iter().all(|p| p.is_finite())).then_some(Solution {
            weights,
            depth,
            prices,
        })
    }

    /// The solution as an extended simplex, if it leaves every weight
    /// positive with at most [`EXTRAS`] extra points.
    fn extended(&self, points: &[Vec6; MAX_SIMPLEX], solution: &Solution) -> Option<Extended> {
        if !(solution.depth > 0.0) {
            return None;
        }
        let mut e = Extended {
            basis: *points,
            extras: [[0.0; 6]; EXTRAS],
            weights: [0.0; EXTRAS],
            count: 0,
        };
        // The heaviest [`EXTRAS`] candidates: a basic solution may use six
        // (every weight tight), the lightest of them negligibly in the
        // cases seen; the witness check decides either way.
        let mut taken = [false; CANDIDATES];
        for _ in 0..EXTRAS {
            let mut heaviest: Option<(usize, f64)> = None;
            for (k, (&c, &t)) in solution
                .weights
                .iter()
                .zip(taken.iter())
                .enumerate()
                .take(self.candidates.len())
            {
                if !t && c > heaviest.map_or(0.0, |(_, h)| h) {
                    heaviest = Some((k, c));
                }
            }
            let Some((k, c)) = heaviest else {
                break;
            };
            if let (Some(t), Some(q), Some(slot), Some(w)) = (
                taken.get_mut(k),
                self.candidates.get(k).map(|c| &c.point),
                e.extras.get_mut(e.count),
                e.weights.get_mut(e.count),
            ) {
                *t = true;
                *slot = *q;
                *w = c as f32;
                e.count += 1;
            }
        }
        (e.count > 0).then_some(e)
    }
}

/// The row leaving for `entering`: the smallest ratio over positive
/// entries, ties to the lowest basic variable (Bland's rule).
fn ratio_test(
    t: &[[f64; COLUMNS]; DIM + 1],
    basis: &[usize; DIM],
    entering: usize,
) -> Option<usize> {
    let mut best: Option<(usize, f64, usize)> = None;
    for (r, (row, &b)) in t.iter().zip(basis.iter()).enumerate() {
        let a = row.get(entering).copied().unwrap_or(0.0);
        if !(a > 1e-15) {
            continue;
        }
        let ratio = row.get(COLUMNS - 1).copied().unwrap_or(0.0) / a;
        let better = best.is_none_or(|(_, r0, b0)| ratio < r0 || (ratio == r0 && b < b0));
        if better {
            best = Some((r, ratio, b));
        }
    }
    best.map(|(r, _, _)| r)
}
