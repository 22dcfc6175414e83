//! GJK in wrench space R^6 (the paper's complete test, Section VI,
//! runs GJK on primitive wrenches): the minimum-norm point of the convex hull
//! of a set given only by its support map, by Wolfe's method (a GJK whose
//! sub-algorithm is an affine least-norm solve on the current simplex with
//! line-search "minor cycles" that drop points leaving the simplex).
//!
//! The simplex is a fixed array of at most 7 affinely independent points
//! (7 is the most R^6 admits; 7 with the origin strictly inside proves the
//! origin interior to the hull). No heap, no recursion, no panic path: every
//! index goes through an iterator or `get`, every loop has a cap, and every
//! way out is a named [`GjkExit`].
//!
//! The engine only *proposes*: a separating direction is accepted solely when
//! the caller's certificate check returns true (see [`super::wrench`]), so
//! rounding inside the engine can cost completeness near the boundary but
//! never soundness.

pub use super::space::{dot6, lower_or_nan, SupportMap, Vec6, MAX_SIMPLEX};

/// Why the engine stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GjkExit {
    /// The origin is strictly inside a 7-point simplex of hull points, hence
    /// interior to the hull: the wrenches positively span R^6.
    Inside,
    /// The current iterate `x` has `x·w > 0`-type separation and the
    /// caller's certificate check accepted it.
    Separated,
    /// No progress: the support point does not lower `|x|` by more than the
    /// relative tolerance (or `x` is numerically zero on a face of fewer than
    /// 7 points), and `x` could not be certified. The origin is on, or
    /// within rounding of, the hull's boundary.
    Stalled,
    /// The iteration cap was reached without a decision.
    Capped,
    /// The sub-algorithm met an affinely dependent simplex or a non-finite
    /// value (rounding made a support point fall into the current affine
    /// hull).
    Degenerate,
}

/// Limits and tolerances of one run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GjkConfig {
    /// Cap on major iterations (support-map queries).
    pub max_iterations: u32,
    /// Relative progress tolerance: stop when `|x|² − x·s <= tol·|x|²`.
    pub relative_tolerance: f32,
    /// An iterate with `|x| <= zero_tolerance·(largest support point norm)`
    /// counts as the origin itself.
    pub zero_tolerance: f32,
    /// A Cholesky pivot below `pivot_tolerance` times its diagonal entry
    /// means the simplex is affinely dependent.
    pub pivot_tolerance: f32,
    /// [`GjkExit::Inside`] needs the origin farther than
    /// `inside_tolerance·(largest support point norm)` from every facet of
    /// the 7-point simplex (nearer counts as touching: [`GjkExit::Stalled`]).
    pub inside_tolerance: f32,
    /// [`GjkExit::Inside`] also needs every Cholesky pivot of the 7-point
    /// simplex at least `inside_pivot_tolerance` times its diagonal entry
    /// (a thin simplex's f32 weights cannot be trusted).
    pub inside_pivot_tolerance: f32,
}

impl GjkConfig {
    /// The tolerances the library uses.
    pub const DEFAULT: GjkConfig = GjkConfig {
        max_iterations: 64,
        relative_tolerance: 1e-6,
        zero_tolerance: 1e-6,
        pivot_tolerance: 1e-10,
        inside_tolerance: 1e-5,
        inside_pivot_tolerance: 1e-4,
    };
}

impl Default for GjkConfig {
    fn default() -> GjkConfig {
        GjkConfig::DEFAULT
    }
}

/// The engine's result: the exit, the last iterate (a candidate separating
/// direction, `x·w > 0` on the hull when separated) and the iteration count.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GjkResult {
    /// Why the engine stopped.
    pub exit: GjkExit,
    /// The last iterate.
    pub direction: Vec6,
    /// Support-map queries made.
    pub iterations: u32,
}

#[inline]
fn sub6(a: &Vec6, b: &Vec6) -> Vec6 {
    let mut out = [0.0; 6];
    for ((o, x), y) in out.iter_mut().zip(a.iter()).zip(b.iter()) {
        *o = x - y;
    }
    out
}

#[inline]
fn is_finite6(a: &Vec6) -> bool {
    a.iter().all(|v| v.is_finite())
}

/// The current simplex with barycentric weights.
pub(crate) struct Simplex {
    pub(crate) points: [Vec6; MAX_SIMPLEX],
    weights: [f32; MAX_SIMPLEX],
    pub(crate) len: usize,
    /// The first `factored` rows of the Cholesky factor of the difference
    /// Gram matrix (differences from `points[0]`), the forward substitution
    /// `L⁻¹r` of their right-hand sides `r_j = −e_j·p_0`, and their pivot
    /// ratios, kept from the last solve: a row depends only on its own
    /// point and the rows before it, so pushing a point leaves them as they
    /// are, and dropping one keeps those before it (none when `points[0]`
    /// goes).
    factor: [[f32; N]; N],
    forward: [f32; N],
    ratios: [f32; N],
    factored: usize,
}

/// Outcome of one affine least-norm solve.
enum AffineSolve {
    /// Affine weights (summing to one) of the least-norm point of the
    /// simplex's affine hull, and the smallest pivot ratio (the Cholesky
    /// factor of the difference Gram matrix stays in [`Simplex::factor`]).
    Weights([f32; MAX_SIMPLEX], f32),
    /// The points are (numerically) affinely dependent.
    Dependent,
}

impl Simplex {
    fn new(first: Vec6) -> Simplex {
        let mut s = Simplex {
            points: [[0.0; 6]; MAX_SIMPLEX],
            weights: [0.0; MAX_SIMPLEX],
            len: 1,
            factor: [[0.0; N]; N],
            forward: [0.0; N],
            ratios: [1.0; N],
            factored: 0,
        };
        s.points[0] = first;
        s.weights[0] = 1.0;
        s
    }

    fn push(&mut self, p: Vec6) -> bool {
        match (
            self.points.get_mut(self.len),
            self.weights.get_mut(self.len),
        ) {
            (Some(slot), Some(w)) => {
                *slot = p;
                *w = 0.0;
                self.len += 1;
                true
            }
            _ => false,
        }
    }

    /// The point `Σ weights·points` over the first `len` points.
    ///
    /// All seven slots are summed, those from `len` on with weight zero: a
    /// fixed-length loop, without a branch whose outcome changes with the
    /// simplex's size. The sum is the same bits: the slots past `len` hold
    /// finite points (zeros, or points once pushed, whose product with the
    /// iterate was finite), so they add `±0`, and a sum that starts at `+0`
    /// is never `−0`, so adding `±0` leaves it as it is.
    fn combination(&self, weights: &[f32; MAX_SIMPLEX]) -> Vec6 {
        let mut x = [0.0f32; 6];
        for (k, (p, &w)) in self.points.iter().zip(weights.iter()).enumerate() {
            let w = if k < self.len { w } else { 0.0 };
            for (xi, pi) in x.iter_mut().zip(p.iter()) {
                *xi += w * pi;
            }
        }
        x
    }

    /// Removes the points whose weight is not positive, keeping order.
    fn drop_nonpositive(&mut self) {
        let mut kept = 0;
        for i in 0..self.len {
            let (p, w) = match (self.points.get(i), self.weights.get(i)) {
                (Some(p), Some(w)) => (*p, *w),
                _ => break,
            };
            if !(w > 0.0) {
                // Factor rows stay valid up to the difference before point
                // `i` (row `i − 1` is point `i`'s own).
                self.factored = self.factored.min(i.saturating_sub(1));
            }
            if w > 0.0 {
                if let (Some(ps), Some(ws)) =
                    (self.points.get_mut(kept), self.weights.get_mut(kept))
                {
                    *ps = p;
                    *ws = w;
                }
                kept += 1;
            }
        }
        self.len = kept;
    }

    /// One step of iterative refinement of the weights of the origin in a
    /// full 7-point simplex (`factor` from [`Simplex::affine_least_norm`]):
    /// with residual `ρ = Σ α_j p_j`, solve `(EᵀE) δ = −Eᵀρ`. Returns the
    /// refined weights and their residual (the origin is within `|ρ|` of
    /// the point they describe).
    fn refined(
        &self,
        factor: &[[f32; N]; N],
        alpha: [f32; MAX_SIMPLEX],
    ) -> ([f32; MAX_SIMPLEX], Vec6) {
        let residual = self.combination(&alpha);
        let base = self.points[0];
        let mut rhs = [0.0f32; N];
        for (r, p) in rhs.iter_mut().zip(self.points.iter().skip(1)) {
            *r = -dot6(&sub6(p, &base), &residual);
        }
        let delta = cholesky_solve(factor, N, rhs);
        let mut refined = alpha;
        let mut shift = 0.0f32;
        for (w, d) in refined.iter_mut().skip(1).zip(delta.iter()) {
            *w += d;
            shift += d;
        }
        refined[0] -= shift;
        let refined_residual = self.combination(&refined);
        if dot6(&refined_residual, &refined_residual) <= dot6(&residual, &residual) {
            (refined, refined_residual)
        } else {
            (alpha, residual)
        }
    }

    /// Least-norm point of the affine hull: with base `b = p_0` and
    /// differences `e_j = p_j − b`, solve `(EᵀE) α = −Eᵀ b` by Cholesky.
    ///
    /// The factor's rows are formed only from `factored` on (see
    /// [`Simplex::factored`]), each with the operations and order of
    /// [`cholesky_in_place`], so the factor is the same bits as one
    /// formed whole.
    fn affine_least_norm(&mut self, pivot_tolerance: f32) -> AffineSolve {
        let n = self.len.saturating_sub(1).min(N);
        let base = self.points[0];
        let mut diffs = [[0.0f32; 6]; MAX_SIMPLEX - 1];
        // All six (the ones past `n` are never read): a fixed-length loop.
        for (d, p) in diffs.iter_mut().zip(self.points.iter().skip(1)) {
            *d = sub6(p, &base);
        }
        for i in self.factored..n {
            let Some(di) = diffs.get(i) else {
                return AffineSolve::Dependent;
            };
            let r = -dot6(di, &base);
            if let Some(f) = self.forward.get_mut(i) {
                *f = r;
            }
            // Gram row `i` (lower triangle), then its factor row.
            if let Some(row) = self.factor.get_mut(i) {
                for (mij, dj) in row.iter_mut().zip(diffs.iter()).take(i + 1) {
                    *mij = dot6(di, dj);
                }
            }
            match cholesky_row(&mut self.factor, i, pivot_tolerance) {
                Some(ratio) => {
                    if let Some(row) = self.factor.get(i) {
                        forward_row(row, i, &mut self.forward);
                    }
                    if let Some(slot) = self.ratios.get_mut(i) {
                        *slot = ratio;
                    }
                    self.factored = i + 1;
                }
                None => {
                    self.factored = i;
                    return AffineSolve::Dependent;
                }
            }
        }
        self.factored = self.factored.min(n);
        // Fixed-length loops over all six rows, those from `n` on masked:
        // a ratio of one changes no minimum, and subtracting `+0` changes
        // no value.
        let smallest_pivot = self
            .ratios
            .iter()
            .enumerate()
            .fold(1.0f32, |m, (k, &r)| m.min(if k < n { r } else { 1.0 }));
        let alpha = backward_substitution(&self.factor, n, self.forward);
        let mut weights = [0.0f32; MAX_SIMPLEX];
        let mut rest = 1.0f32;
        for (k, (w, &a)) in weights.iter_mut().skip(1).zip(alpha.iter()).enumerate() {
            let a = if k < n { a } else { 0.0 };
            *w = a;
            rest -= a;
        }
        weights[0] = rest;
        // The slots past `len` hold zeros.
        if weights.iter().all(|w| w.is_finite()) {
            AffineSolve::Weights(weights, smallest_pivot)
        } else {
            AffineSolve::Dependent
        }
    }
}

const N: usize = MAX_SIMPLEX - 1;

#[cfg(test)]
#[inline]
fn at(m: &[[f32; N]; N], i: usize, j: usize) -> f32 {
    m.get(i).and_then(|r| r.get(j)).copied().unwrap_or(0.0)
}

#[cfg(test)]
#[inline]
fn set(m: &mut [[f32; N]; N], i: usize, j: usize, v: f32) {
    if let Some(slot) = m.get_mut(i).and_then(|r| r.get_mut(j)) {
        *slot = v;
    }
}

#[cfg(test)]
/// In-place Cholesky `M = L Lᵀ` of the leading `n × n` block (lower
/// triangle used). False when a pivot falls below `tol` times its diagonal
/// entry (an affinely dependent simplex); otherwise the smallest ratio
/// pivot/diagonal (the squared sine of the smallest angle between a
/// difference vector and the span of the ones before it).
fn cholesky_in_place(m: &mut [[f32; N]; N], n: usize, tol: f32) -> Option<f32> {
    let n = n.min(N);
    let mut smallest = 1.0f32;
    for j in 0..n {
        let diag = at(m, j, j);
        let mut pivot = diag;
        for k in 0..j {
            let l = at(m, j, k);
            pivot -= l * l;
        }
        if !(exceeds(pivot, tol * diag) && exceeds(diag, 0.0)) {
            return None;
        }
        smallest = smallest.min(pivot / diag);
        let root = crate::math::scalar::sqrt(pivot);
        set(m, j, j, root);
        for i in (j + 1)..n {
            let mut v = at(m, i, j);
            for k in 0..j {
                v -= at(m, i, k) * at(m, j, k);
            }
            set(m, i, j, v / root);
        }
    }
    Some(smallest)
}

/// Row `i` of [`cholesky_in_place`]'s factor, from row `i` of the Gram
/// matrix (lower triangle, in place) and the factor's rows above it: the
/// same operations in the same order as the whole factorisation forms
/// them. `None` when the pivot falls below `tol` times its diagonal entry;
/// otherwise the ratio pivot/diagonal.
fn cholesky_row(m: &mut [[f32; N]; N], i: usize, tol: f32) -> Option<f32> {
    let (above, below) = m.split_at_mut_checked(i)?;
    let row = below.first_mut()?;
    for (j, lj) in above.iter().enumerate() {
        let (done, rest) = row.split_at_mut_checked(j)?;
        let slot = rest.first_mut()?;
        let mut v = *slot;
        for (rk, ljk) in done.iter().zip(lj.iter()) {
            v -= rk * ljk;
        }
        *slot = v / lj.get(j)?;
    }
    let (done, rest) = row.split_at_mut_checked(i)?;
    let slot = rest.first_mut()?;
    let diag = *slot;
    let mut pivot = diag;
    for l in done.iter() {
        pivot -= l * l;
    }
    if !(exceeds(pivot, tol * diag) && exceeds(diag, 0.0)) {
        return None;
    }
    *slot = crate::math::scalar::sqrt(pivot);
    Some(pivot / diag)
}

/// Solves `L Lᵀ α = rhs` with the factor from [`cholesky_in_place`].
fn cholesky_solve(l: &[[f32; N]; N], n: usize, rhs: [f32; N]) -> [f32; N] {
    backward_substitution(l, n, forward_substitution(l, n, rhs))
}

/// Solves `Lᵀ α = y` for the leading `n × n` block of lower-triangular `L`.
fn backward_substitution(l: &[[f32; N]; N], n: usize, y: [f32; N]) -> [f32; N] {
    let n = n.min(N);
    let mut y = y;
    for i in (0..n).rev() {
        let Some((head, tail)) = y.split_at_mut_checked(i + 1) else {
            break;
        };
        let (Some(slot), Some(diag)) = (head.last_mut(), l.get(i).and_then(|r| r.get(i))) else {
            break;
        };
        let mut v = *slot;
        // Column `i` of the rows below it, against the entries solved.
        for (row, yk) in l.iter().take(n).skip(i + 1).zip(tail.iter()) {
            v -= row.get(i).copied().unwrap_or(0.0) * yk;
        }
        *slot = v / diag;
    }
    y
}

/// Is the origin farther than `distance` from every facet of the 7-point
/// simplex? Its barycentric coordinate `λ_j` is an affine function with
/// gradient norm `1/h_j` (`h_j` the height of vertex `j`), so the distance to
/// facet `j` is `λ_j·h_j`. With `M = EᵀE = L Lᵀ` (differences from vertex 0),
/// `|∇λ_j|² = (M⁻¹)_jj = |L⁻¹e_j|²` for `j >= 1` and `|∇λ_0|² = |L⁻¹1|²`.
fn clear_of_every_facet(factor: &[[f32; N]; N], alpha: &[f32; MAX_SIMPLEX], distance: f32) -> bool {
    let d2 = distance * distance;
    for (j, &a) in alpha.iter().enumerate() {
        let mut rhs = [0.0f32; N];
        match j.checked_sub(1) {
            None => rhs = [1.0; N],
            Some(i) => {
                if let Some(slot) = rhs.get_mut(i) {
                    *slot = 1.0;
                }
            }
        }
        let y = forward_substitution(factor, N, rhs);
        let gradient2: f32 = y.iter().map(|v| v * v).sum();
        if !exceeds(a * a, d2 * gradient2) {
            return false;
        }
    }
    true
}

/// Solves `L y = rhs` for the leading `n × n` block of lower-triangular `L`.
fn forward_substitution(l: &[[f32; N]; N], n: usize, rhs: [f32; N]) -> [f32; N] {
    let mut y = rhs;
    for (i, row) in l.iter().enumerate().take(n) {
        if forward_row(row, i, &mut y).is_none() {
            break;
        }
    }
    y
}

/// Entry `i` of the forward substitution `L y = rhs`, in place in `y`
/// (which holds `rhs` from `i` on and the solved entries before it), from
/// row `i` of `L`. `None` only for `i >= N`.
#[inline]
fn forward_row(row: &[f32; N], i: usize, y: &mut [f32; N]) -> Option<()> {
    let (done, rest) = y.split_at_mut_checked(i)?;
    let slot = rest.first_mut()?;
    let diag = row.get(i)?;
    let mut v = *slot;
    for (lk, yk) in row.iter().zip(done.iter()) {
        v -= lk * yk;
    }
    *slot = v / diag;
    Some(())
}

/// Tolerances of the minor cycles.
struct MinorLimits {
    /// Dependent-simplex pivot ratio.
    pivot: f32,
    /// Smallest pivot ratio of a simplex that may prove "inside".
    inside_pivot: f32,
    /// Smallest origin-to-facet distance that proves "inside".
    inside_distance: f32,
}

/// Most minor cycles per major iteration: each drops at least one point.
const MAX_MINOR: usize = MAX_SIMPLEX + 1;

/// Outcome of the minor cycles after a point was added.
enum Minor {
    /// New iterate found on a simplex of fewer than 7 points.
    Moved,
    /// 7 points with the origin strictly inside, clear of every facet.
    Inside,
    /// 7 points with the origin inside but within the inside tolerance of a
    /// facet: on, or within rounding of, the hull's boundary.
    OnFacet,
    /// Affinely dependent simplex or no progress possible.
    Degenerate,
}

/// Wolfe's minor cycles: move the iterate toward the affine least-norm
/// point, dropping the points whose weight reaches zero on the way.
fn minor_cycles(s: &mut Simplex, x: &mut Vec6, limits: &MinorLimits) -> Minor {
    let (pivot_tolerance, inside_distance) = (limits.pivot, limits.inside_distance);
    for _ in 0..MAX_MINOR {
        let (alpha, smallest_pivot) = match s.affine_least_norm(pivot_tolerance) {
            AffineSolve::Weights(a, pivot) => (a, pivot),
            AffineSolve::Dependent => return Minor::Degenerate,
        };
        // Every weight in use positive, tested without an early exit.
        let positive = alpha
            .iter()
            .enumerate()
            .fold(true, |all, (k, &a)| all & ((k >= s.len) | (a > 0.0)));
        if positive {
            s.weights = alpha;
            if s.len == MAX_SIMPLEX {
                let (alpha, residual) = s.refined(&s.factor, alpha);
                let margin =
                    inside_distance + crate::math::scalar::sqrt(dot6(&residual, &residual));
                // A thin simplex (small pivot) makes f32 weights and heights
                // unreliable: only a well-shaped one may prove "inside".
                let well_shaped = smallest_pivot >= limits.inside_pivot;
                return if well_shaped && clear_of_every_facet(&s.factor, &alpha, margin) {
                    Minor::Inside
                } else {
                    Minor::OnFacet
                };
            }
            *x = s.combination(&alpha);
            return Minor::Moved;
        }
        // Largest step from the current weights toward alpha that keeps
        // every weight non-negative.
        let mut step = 1.0f32;
        let mut blocking = usize::MAX;
        // Over all seven slots with selects (the slots past `len` never
        // block): the same step and blocking point as a loop that branches.
        for (i, (&l, &a)) in s.weights.iter().zip(alpha.iter()).enumerate() {
            let gap = l - a;
            let ratio = l / gap;
            let t = if gap > 0.0 { ratio } else { 0.0 };
            let blocks = (i < s.len) & (a <= 0.0) & (t < step);
            step = if blocks { t } else { step };
            blocking = if blocks { i } else { blocking };
        }
        let newest = s.len - 1;
        if blocking == newest && step <= 0.0 {
            // The point just added would leave at once: rounding put it in
            // the current affine hull.
            return Minor::Degenerate;
        }
        let mut next = [0.0f32; MAX_SIMPLEX];
        for (i, (n, (&l, &a))) in next
            .iter_mut()
            .zip(s.weights.iter().zip(alpha.iter()))
            .enumerate()
        {
            let moved = l + step * (a - l);
            *n = if i == blocking || i >= s.len {
                0.0
            } else {
                moved
            };
        }
        s.weights = next;
        s.drop_nonpositive();
        if s.len == 0 {
            return Minor::Degenerate;
        }
        *x = s.combination(&s.weights);
    }
    Minor::Degenerate
}

/// Runs GJK (Wolfe's method) on `set`. `certify(x, lower)` is called with an
/// iterate `x` and `lower = min over the set of x·w` whenever `lower > 0`
/// or the engine is about to give up; returning true ends the run with
/// [`GjkExit::Separated`].
pub fn run<S: SupportMap>(
    set: &S,
    config: &GjkConfig,
    mut certify: impl FnMut(&Vec6) -> bool,
) -> GjkResult {
    wolfe(set, config, &mut certify).0
}

/// Wolfe's method proper: the result, the simplex it ended on and the
/// inside margin it used (for [`run_with_interior_search`]).
pub(crate) fn wolfe<S: SupportMap>(
    set: &S,
    config: &GjkConfig,
    certify: &mut impl FnMut(&Vec6) -> bool,
) -> (GjkResult, Simplex, f32) {
    let first = set.start_point();
    let mut state = State {
        simplex: Simplex::new(first),
        x: first,
        iterations: 0,
        scale2: dot6(&first, &first),
    };
    let exit = iterate(set, config, certify, &mut state);
    let margin = config.inside_tolerance * crate::math::scalar::sqrt(state.scale2);
    let result = GjkResult {
        exit,
        direction: state.x,
        iterations: state.iterations,
    };
    (result, state.simplex, margin)
}

/// What Wolfe's method carries from one major iteration to the next.
struct State {
    simplex: Simplex,
    /// The current iterate (least-norm point of the simplex).
    x: Vec6,
    iterations: u32,
    /// Largest squared norm of a point seen (the set's scale).
    scale2: f32,
}

/// The major iterations; every way out is a named exit.
fn iterate<S: SupportMap>(
    set: &S,
    config: &GjkConfig,
    certify: &mut impl FnMut(&Vec6) -> bool,
    state: &mut State,
) -> GjkExit {
    while state.iterations < config.max_iterations {
        let x = state.x;
        if !is_finite6(&x) {
            return GjkExit::Degenerate;
        }
        let x2 = dot6(&x, &x);
        let zero = config.zero_tolerance;
        if x2 <= zero * zero * state.scale2 {
            return GjkExit::Stalled;
        }
        let s = set.lowest_point(&x);
        state.iterations += 1;
        state.scale2 = state.scale2.max(dot6(&s, &s));
        let lower = dot6(&x, &s);
        if !lower.is_finite() {
            return GjkExit::Degenerate;
        }
        if lower > 0.0 && certify(&x) {
            return GjkExit::Separated;
        }
        if x2 - lower <= config.relative_tolerance * x2 {
            return give_up(GjkExit::Stalled, &x, certify);
        }
        if !state.simplex.push(s) {
            return give_up(GjkExit::Degenerate, &x, certify);
        }
        let limits = MinorLimits {
            pivot: config.pivot_tolerance,
            inside_pivot: config.inside_pivot_tolerance,
            inside_distance: config.inside_tolerance * crate::math::scalar::sqrt(state.scale2),
        };
        match minor_cycles(&mut state.simplex, &mut state.x, &limits) {
            Minor::Moved => {}
            Minor::Inside => return GjkExit::Inside,
            // The certified direction must be the one reported: the
            // iterate as the minor cycles left it.
            Minor::OnFacet => return give_up(GjkExit::Stalled, &state.x, certify),
            Minor::Degenerate => return give_up(GjkExit::Degenerate, &state.x, certify),
        }
    }
    give_up(GjkExit::Capped, &state.x, certify)
}

/// Before an uncertain exit, one last attempt to certify the iterate (the
/// certificate check has a slack, so a touching-but-separable iterate may
/// still pass).
fn give_up(exit: GjkExit, x: &Vec6, certify: &mut impl FnMut(&Vec6) -> bool) -> GjkExit {
    if certify(x) {
        GjkExit::Separated
    } else {
        exit
    }
}

/// `a > b` (false when either is NaN).
#[inline]
fn exceeds(a: f32, b: f32) -> bool {
    a > b
}

#[cfg(test)]
#[allow(clippy::indexing_slicing)]
pub(crate) mod tests {
    use super::*;

    /// A finite point set.
    pub(crate) struct Points<'a>(pub(crate) &'a [Vec6]);

    impl SupportMap for Points<'_> {
        fn lowest_point(&self, x: &Vec6) -> Vec6 {
            let mut best = self.0[0];
            for p in self.0 {
                if dot6(x, p) < dot6(x, &best) {
                    best = *p;
                }
            }
            best
        }
        fn start_point(&self) -> Vec6 {
            self.0[0]
        }
    }

    /// `s·e_i`.
    pub(crate) fn unit(i: usize, s: f32) -> Vec6 {
        let mut v = [0.0; 6];
        v[i] = s;
        v
    }

    /// A cross-polytope, sheared so no two points are antipodal (the origin
    /// is then reached only by a full 7-point simplex).
    fn sheared_cross_polytope(shift: f32) -> Vec<Vec6> {
        (0..12)
            .map(|k| {
                let mut v = unit(k % 6, if k < 6 { 1.0 } else { -1.0 });
                for (j, c) in v.iter_mut().enumerate() {
                    *c += 0.05 * ((k * 7 + j * 3) % 5) as f32 + if j == 0 { shift } else { 0.0 };
                }
                v
            })
            .collect()
    }

    /// The factor formed a row at a time, as the simplex grows and loses
    /// points, is bit for bit the factor of the whole Gram matrix.
    #[test]
    #[allow(clippy::needless_range_loop)]
    fn rows_formed_one_by_one_are_the_whole_factorisation() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 40) as f32 / (1u64 << 24) as f32 - 0.5
        };
        for _ in 0..200 {
            let mut s = Simplex::new([next(), next(), next(), next(), next(), next()]);
            for step in 0..12 {
                if s.len == MAX_SIMPLEX || (step % 5 == 4 && s.len > 2) {
                    // Drop one point (the first now and then), as the minor
                    // cycles do.
                    let gone = if step % 2 == 0 { 0 } else { s.len / 2 };
                    for (i, w) in s.weights.iter_mut().enumerate().take(s.len) {
                        *w = if i == gone { 0.0 } else { 1.0 };
                    }
                    s.drop_nonpositive();
                } else {
                    assert!(s.push([next(), next(), next(), next(), next(), next()]));
                }
                let n = s.len - 1;
                let solved = s.affine_least_norm(1e-12);
                let mut whole = [[0.0f32; N]; N];
                let base = s.points[0];
                for i in 0..n {
                    for j in 0..=i {
                        whole[i][j] = dot6(
                            &sub6(&s.points[i + 1], &base),
                            &sub6(&s.points[j + 1], &base),
                        );
                    }
                }
                let ratio = cholesky_in_place(&mut whole, n, 1e-12);
                match solved {
                    AffineSolve::Weights(weights, smallest) => {
                        let factor = s.factor;
                        for i in 0..n {
                            for j in 0..=i {
                                assert_eq!(factor[i][j].to_bits(), whole[i][j].to_bits());
                            }
                        }
                        assert_eq!(ratio.map(f32::to_bits), Some(smallest.to_bits()));
                        // The kept forward substitution and the weights are
                        // those of the whole solve, bit for bit.
                        let mut rhs = [0.0f32; N];
                        for (j, r) in rhs.iter_mut().enumerate().take(n) {
                            *r = -dot6(&sub6(&s.points[j + 1], &base), &base);
                        }
                        let forward = forward_substitution(&whole, n, rhs);
                        for j in 0..n {
                            assert_eq!(s.forward[j].to_bits(), forward[j].to_bits());
                        }
                        let alpha = cholesky_solve(&whole, n, rhs);
                        let rest = alpha.iter().take(n).fold(1.0f32, |r, a| r - a);
                        assert_eq!(weights[0].to_bits(), rest.to_bits());
                        for j in 0..n {
                            assert_eq!(weights[j + 1].to_bits(), alpha[j].to_bits());
                        }
                        // The fixed-length weighted sum is the sum over the
                        // points in use, past stale slots.
                        let mut sum = [0.0f32; 6];
                        for (p, w) in s.points.iter().zip(weights.iter()).take(s.len) {
                            for (x, v) in sum.iter_mut().zip(p.iter()) {
                                *x += w * v;
                            }
                        }
                        let fixed = s.combination(&weights);
                        assert_eq!(fixed.map(f32::to_bits), sum.map(f32::to_bits));
                    }
                    AffineSolve::Dependent => assert!(ratio.is_none()),
                }
            }
        }
    }

    #[test]
    fn sheared_cross_polytope_contains_origin() {
        let pts = sheared_cross_polytope(0.0);
        let r = run(&Points(&pts), &GjkConfig::DEFAULT, |_| false);
        assert_eq!(r.exit, GjkExit::Inside);
    }

    #[test]
    fn antipodal_points_stall_on_a_segment_through_the_origin() {
        // e1 and −e1: the origin is reached on a 2-point face, which the
        // engine cannot tell from a boundary touch.
        let pts: Vec<Vec6> = (0..12)
            .map(|k| unit(k % 6, if k < 6 { 1.0 } else { -1.0 }))
            .collect();
        let r = run(&Points(&pts), &GjkConfig::DEFAULT, |_| false);
        assert_eq!(r.exit, GjkExit::Stalled);
    }

    #[test]
    fn shifted_cross_polytope_is_separated_at_the_closest_point() {
        let pts = sheared_cross_polytope(2.0);
        // Accept only a converged direction: x·p >= 0.99|x|² on every point.
        let r = run(&Points(&pts), &GjkConfig::DEFAULT, |x| {
            pts.iter().all(|p| dot6(x, p) >= 0.99 * dot6(x, x))
        });
        assert_eq!(r.exit, GjkExit::Separated);
        assert!(r.iterations > 1);
        assert!(pts.iter().all(|p| dot6(&r.direction, p) > 0.0));
    }

    #[test]
    fn cap_of_one_iteration_is_reached() {
        let pts = sheared_cross_polytope(0.0);
        let config = GjkConfig {
            max_iterations: 1,
            ..GjkConfig::DEFAULT
        };
        let r = run(&Points(&pts), &config, |_| false);
        assert_eq!((r.exit, r.iterations), (GjkExit::Capped, 1));
    }
}
