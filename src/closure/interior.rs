//! Interior proofs for the complete tests (Section VI: GJK on primitive
//! wrenches; agreement with a qhull peer).
//!
//! Wolfe's method ([`super::gjk`]) can end undecided although the origin is
//! deep inside the hull: on a 7-point simplex that contains the origin but
//! has it close to one of its facets (the hull reaching far beyond that
//! facet), or stalled, capped or degenerate in f32 on the thin simplices
//! that clustered pyramid edges make. Answering "not force closure" there
//! loses grasps the hull really contains. [`search`] decides those cases
//! the way the simplex method of linear programming pivots, on a 7-point
//! simplex of hull points started from the engine's last one:
//! - while the origin is outside a facet, the vertex opposite it is swapped
//!   for the hull point farthest beyond that facet; if no hull point lies
//!   beyond the origin there, the facet's normal separates
//!   ([`Interior::Separated`], for the caller to certify);
//! - once the origin is inside, take the facet nearest to it, ask the
//!   support map for the hull point farthest beyond it, and swap that point
//!   in for the vertex the ratio test names (which keeps the origin
//!   inside).
//!
//! It stops when every facet is clear by the margin ([`Interior::Inside`]),
//! when the hull reaches no farther than the margin beyond the nearest facet
//! (the origin is within twice the margin of the hull's boundary:
//! [`Interior::NearBoundary`]), or after a fixed number of pivots
//! ([`Interior::Undecided`]). An undecided first pass is followed by a
//! second aimed at a point a tenth of the margin away in a fixed generic
//! direction, which breaks the ties (and the cycles) of origins lying
//! exactly on lower-dimensional faces. The exact test uses the search too
//! (feature `exact-search`), for its separating proposals. Wolfe's own
//! f32 "inside" is confirmed by the same f64 frame ([`confirms_inside`]).
//!
//! The barycentric frame is solved in f64 (products of the f32 points are
//! exact there): a 7-point simplex of clustered pyramid edges is often too
//! thin for f32 weights, while f64 keeps about 1e-16 times its condition
//! number, far below the 1e-5 relative margin. A frame whose residual is not
//! small against the margin proves nothing (`Undecided`).

use super::space::{SupportMap, Vec6, MAX_SIMPLEX};
use crate::math::linear;

/// Rows of the barycentric system: six coordinates and the affine row.
const DIM: usize = MAX_SIMPLEX;

/// A pivot smaller than this fraction of the largest matrix entry means
/// the simplex is (numerically) flat.
const FLAT_PIVOT: f64 = 1e-12;

/// How the interior search ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Interior {
    /// The origin is inside a 7-point simplex of hull points, farther than
    /// the margin from each of its facets.
    Inside,
    /// A facet of the simplex through which the hull reaches no farther
    /// than the margin lies within the margin of the origin.
    NearBoundary,
    /// A hull-supporting plane through a facet of the simplex has the
    /// origin on its outer side: the direction (the facet's inward normal)
    /// is a candidate separating direction, `d·w >= d·0` on the hull up to
    /// rounding (the caller certifies it).
    Separated(Vec6),
    /// Flat or inaccurate frame, or the pivot cap was reached.
    Undecided,
}

/// `A⁻¹` for `A` with columns `(p_j, 1)`: row `j` gives the barycentric
/// coordinate `λ_j(y) = Σ_k A⁻¹[j][k]·y_k + A⁻¹[j][6]`.
pub(super) struct Frame {
    pub(super) inverse: [[f64; DIM]; DIM],
}

impl Frame {
    /// `A⁻¹` for the columns `(p_j, 1)`; `None` when flat.
    pub(super) fn of(points: &[Vec6; MAX_SIMPLEX]) -> Option<Frame> {
        let a: [[f64; DIM]; DIM] = core::array::from_fn(|r| {
            core::array::from_fn(|c| {
                points
                    .get(c)
                    .and_then(|p| p.get(r))
                    .map_or(1.0, |&x| f64::from(x))
            })
        });
        linear::inverse(&a, FLAT_PIVOT).map(|inverse| Frame { inverse })
    }

    /// Barycentric coordinates of `y`.
    pub(super) fn weights_of(&self, y: &Vec6) -> [f64; DIM] {
        self.inverse.map(|row| {
            let affine = row.get(DIM - 1).copied().unwrap_or(0.0);
            row.iter()
                .zip(y.iter())
                .fold(affine, |acc, (a, &v)| acc + a * f64::from(v))
        })
    }

    /// Squared length of the gradient of `λ_j`: the reciprocal of vertex
    /// `j`'s squared height over its facet.
    fn gradient_norm2(&self, j: usize) -> f64 {
        self.inverse.get(j).map_or(f64::INFINITY, |row| {
            row.iter().take(DIM - 1).map(|a| a * a).sum::<f64>()
        })
    }

    /// `w / |∇λ_j|` (a signed distance to facet `j` for a weight `w` of
    /// `λ_j`), squared with its sign kept: no square root is needed to
    /// compare distances.
    fn signed_distance2(&self, j: usize, w: f64) -> f64 {
        w * w.abs() / self.gradient_norm2(j)
    }

    /// The gradient of `λ_j` (the inward normal of facet `j`, scaled), as
    /// an f32 search direction.
    fn gradient(&self, j: usize) -> Vec6 {
        let row = self.inverse.get(j).copied().unwrap_or([0.0; DIM]);
        let largest = row.iter().take(DIM - 1).fold(0.0f64, |m, a| m.max(a.abs()));
        let scale = if largest > 0.0 { 1.0 / largest } else { 0.0 };
        core::array::from_fn(|k| (row.get(k).copied().unwrap_or(0.0) * scale) as f32)
    }
}

/// Squared distance from `target` to the point the weights describe, and
/// how far the weights sum from one: the frame's own error.
fn residual(points: &[Vec6; MAX_SIMPLEX], weights: &[f64; DIM], target: &Vec6) -> (f64, f64) {
    let mut r: [f64; 6] = core::array::from_fn(|i| -target.get(i).map_or(0.0, |&t| f64::from(t)));
    let mut total = 0.0f64;
    for (p, &w) in points.iter().zip(weights.iter()) {
        total += w;
        for (ri, &pi) in r.iter_mut().zip(p.iter()) {
            *ri += w * f64::from(pi);
        }
    }
    (r.iter().map(|v| v * v).sum::<f64>(), (total - 1.0).abs())
}

/// The facets with the origin's signed squared distance to each (negative
/// when the origin is outside it), nearest first (insertion sort of seven;
/// NaN sorts first, so that it reaches the callers' checks).
fn facets_by_depth(frame: &Frame, weights: &[f64; DIM]) -> [(usize, f64); DIM] {
    let mut facets = [(0usize, 0.0f64); DIM];
    for (j, (slot, &w)) in facets.iter_mut().zip(weights.iter()).enumerate() {
        *slot = (j, frame.signed_distance2(j, w));
    }
    for i in 1..DIM {
        let mut k = i;
        while k > 0 {
            let (a, b) = match (facets.get(k - 1), facets.get(k)) {
                (Some(&a), Some(&b)) => (a, b),
                _ => break,
            };
            if !(b.1 < a.1 || b.1.is_nan()) {
                break;
            }
            if let Some(slot) = facets.get_mut(k - 1) {
                *slot = b;
            }
            if let Some(slot) = facets.get_mut(k) {
                *slot = a;
            }
            k -= 1;
        }
    }
    facets
}

/// The vertex the new point replaces: the ratio test `min λ_i / μ_i` over
/// `μ_i > 0`, which keeps every weight of the origin non-negative.
fn leaving_vertex(weights: &[f64; DIM], entering: &[f64; DIM]) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, (&l, &m)) in weights.iter().zip(entering.iter()).enumerate() {
        if m > 0.0 {
            let ratio = l.max(0.0) / m;
            if best.is_none_or(|(_, r)| ratio < r) {
                best = Some((i, ratio));
            }
        }
    }
    best.map(|(i, _)| i)
}

/// Affinely independent points chosen one by one, with an unnormalised
/// Gram–Schmidt basis of their differences from the first (f64, no square
/// root).
struct Chooser {
    chosen: [Vec6; MAX_SIMPLEX],
    basis: [([f64; 6], f64); MAX_SIMPLEX - 1],
    count: usize,
    scale2: f64,
}

impl Chooser {
    fn new() -> Chooser {
        Chooser {
            chosen: [[0.0; 6]; MAX_SIMPLEX],
            basis: [([0.0; 6], 0.0); MAX_SIMPLEX - 1],
            count: 0,
            scale2: 0.0,
        }
    }

    /// `v` minus its projection on the basis.
    fn residual_of(&self, mut v: [f64; 6]) -> [f64; 6] {
        for (b, b2) in self.basis.iter().take(self.count.saturating_sub(1)) {
            let along = v.iter().zip(b.iter()).map(|(x, y)| x * y).sum::<f64>() / b2;
            for (x, y) in v.iter_mut().zip(b.iter()) {
                *x -= along * y;
            }
        }
        v
    }

    /// Keeps `c` if it leaves the affine hull of the points kept so far by
    /// more than 1e-6 of the largest point norm.
    fn offer(&mut self, c: Vec6) -> bool {
        let c64 = c.map(f64::from);
        self.scale2 = self.scale2.max(c64.iter().map(|v| v * v).sum());
        let base = match self.chosen.first() {
            Some(b) if self.count > 0 => b.map(f64::from),
            _ => {
                self.chosen = [c; MAX_SIMPLEX];
                self.count = 1;
                return true;
            }
        };
        let d = self.residual_of(core::array::from_fn(|i| {
            c64.get(i).copied().unwrap_or(0.0) - base.get(i).copied().unwrap_or(0.0)
        }));
        let d2: f64 = d.iter().map(|v| v * v).sum();
        if !(d2 > 1e-12 * self.scale2) {
            return false;
        }
        match (
            self.basis.get_mut(self.count - 1),
            self.chosen.get_mut(self.count),
        ) {
            (Some(slot), Some(point)) => {
                *slot = (d, d2);
                *point = c;
                self.count += 1;
                true
            }
            _ => false,
        }
    }

    /// A direction orthogonal to the affine hull of the kept points: the
    /// coordinate axis with the largest residual, minus its projection.
    fn orthogonal_direction(&self) -> Vec6 {
        let mut best = ([0.0f64; 6], -1.0f64);
        for m in 0..6 {
            let axis: [f64; 6] = core::array::from_fn(|i| if i == m { 1.0 } else { 0.0 });
            let r = self.residual_of(axis);
            let r2: f64 = r.iter().map(|v| v * v).sum();
            if r2 > best.1 {
                best = (r, r2);
            }
        }
        best.0.map(|v| v as f32)
    }
}

/// Seven affinely independent hull points to pivot from: the `seeds` (the
/// engine's last simplex) that are independent, completed by the support
/// points on both sides of a direction orthogonal to their affine hull.
/// `None` when neither side leaves it: the hull is flat in that direction,
/// so it has no interior.
fn start_simplex<S: SupportMap>(set: &S, seeds: &[Vec6]) -> Option<[Vec6; MAX_SIMPLEX]> {
    let mut chooser = Chooser::new();
    for &c in seeds {
        chooser.offer(c);
    }
    if chooser.count == 0 {
        chooser.offer(set.start_point());
    }
    for _ in 0..MAX_SIMPLEX {
        if chooser.count == MAX_SIMPLEX {
            return Some(chooser.chosen);
        }
        let d = chooser.orthogonal_direction();
        let below = set.lowest_point(&d);
        let above = set.lowest_point(&d.map(|v| -v));
        let added_below = chooser.offer(below);
        let added_above = chooser.offer(above);
        if !(added_below || added_above) {
            return None;
        }
    }
    (chooser.count == MAX_SIMPLEX).then_some(chooser.chosen)
}

/// Does the 7-point simplex `points` contain the origin clear of every
/// facet by `margin`, by the f64 frame (the criterion of [`search`])? The
/// f32 test of Wolfe's method can be fooled on simplices whose points mix
/// very different scales; every "inside" is confirmed here before it is
/// believed.
pub fn confirms_inside(points: &[Vec6; MAX_SIMPLEX], margin: f32) -> bool {
    let margin = f64::from(margin);
    let tolerance = 1e-3 * margin;
    let inside2 = (margin + tolerance) * (margin + tolerance);
    read_frame(points, &[0.0; 6], tolerance).is_some_and(|reading| {
        reading
            .facets
            .first()
            .is_some_and(|&(_, depth2)| depth2 > inside2)
    })
}

/// A simplex's f64 frame read at a target: the weights of the target and
/// its facets nearest first.
struct Reading {
    frame: Frame,
    weights: [f64; DIM],
    facets: [(usize, f64); DIM],
}

/// The frame of `points` at `target`, or `None` when the simplex is flat or
/// the weights miss the target by more than `tolerance` (the frame's own
/// error, which a depth must exceed to count).
fn read_frame(points: &[Vec6; MAX_SIMPLEX], target: &Vec6, tolerance: f64) -> Option<Reading> {
    let frame = Frame::of(points)?;
    let weights = frame.weights_of(target);
    let (offset2, sum_error) = residual(points, &weights, target);
    if !(offset2 <= tolerance * tolerance && sum_error <= 1e-9) {
        return None;
    }
    let facets = facets_by_depth(&frame, &weights);
    Some(Reading {
        frame,
        weights,
        facets,
    })
}

/// Searches for a 7-point simplex of hull points with the origin clear of
/// every facet by `margin`, pivoting from `seeds` (see `start_simplex`):
/// while the origin is outside the simplex, the vertex opposite the facet
/// it is farthest outside of is swapped for the hull point farthest beyond
/// that facet (or, if no hull point is beyond the origin there, the facet's
/// normal separates: [`Interior::Separated`]); once inside, the simplex is
/// pivoted deeper as the module docs describe. At most `pivots` swaps.
pub fn search<S: SupportMap>(set: &S, seeds: &[Vec6], margin: f32, pivots: usize) -> Interior {
    search_with_simplex(set, seeds, margin, pivots).0
}

/// [`search`], also returning the simplex it ended on (the quality
/// measure starts its polytope from an [`Interior::Inside`] one).
#[inline(never)]
pub(crate) fn search_with_simplex<S: SupportMap>(
    set: &S,
    seeds: &[Vec6],
    margin: f32,
    pivots: usize,
) -> (Interior, [Vec6; MAX_SIMPLEX]) {
    let start = match start_simplex(set, seeds) {
        Some(p) => p,
        None => return (Interior::Undecided, [[0.0; 6]; MAX_SIMPLEX]),
    };
    // First at the origin itself; if that ends undecided (structured
    // grasps, e.g. symmetric contacts, put the origin exactly on
    // lower-dimensional faces of many simplices, where the ratio test ties
    // and pivots cycle), again at a target a tenth of the margin away in a
    // fixed generic direction, which has no ties.
    let mut points = start;
    match pivot_towards(set, &mut points, margin, pivots, 0.0) {
        Interior::Undecided => {
            points = start;
            let decided = pivot_towards(set, &mut points, margin, pivots, 0.1);
            (decided, points)
        }
        decided => (decided, points),
    }
}

/// The origin's depth in a simplex: the smallest signed squared distance
/// to a facet (negative outside), or `None` for a flat or inaccurate frame.
fn origin_depth2(points: &[Vec6; MAX_SIMPLEX]) -> Option<f64> {
    // Only to rank simplices: the witness built from the deepest one is
    // checked on its own, so the frame's residual needs no bound here.
    let reading = read_frame(points, &[0.0; 6], f64::INFINITY)?;
    reading.facets.first().map(|&(_, depth2)| depth2)
}

/// Deepens a simplex of hull points greedily (the origin inside it or not):
/// of the hull points farthest beyond each facet, the one whose swap for
/// some vertex leaves the origin deepest (signed: outside counts negative)
/// takes that vertex's place, while that gains depth. Unlike the ratio test of
/// [`search`] (which keeps the origin inside but, with the origin on a
/// facet, can swap the same two points forever), this keeps both points of
/// a pair that straddles a hyperplane through the origin, which is what a
/// hull thin in one direction needs; the farther facets' points let it
/// leave a simplex whose nearest facet's point is already a vertex (two
/// opposed contacts, frictionless contacts: every direction near the
/// facet's normal has that vertex as its farthest point). At most `pivots`
/// swaps, each of at most 49 trial frames (seven facets, seven vertices);
/// returns the deepest simplex found (the input if none is deeper).
#[inline(never)]
pub(crate) fn deepen<S: SupportMap>(
    set: &S,
    mut points: [Vec6; MAX_SIMPLEX],
    pivots: usize,
) -> [Vec6; MAX_SIMPLEX] {
    let Some(mut depth2) = origin_depth2(&points) else {
        return points;
    };
    for _ in 0..pivots {
        let Some(frame) = Frame::of(&points) else {
            break;
        };
        // The deepest swap of any facet's farthest point.
        let mut best: Option<([Vec6; MAX_SIMPLEX], f64)> = None;
        for j in 0..MAX_SIMPLEX {
            let candidate = set.lowest_point(&frame.gradient(j));
            let floor = best.map_or(depth2, |(_, b)| b);
            if let Some(found) = deeper_swap(&points, &candidate, floor) {
                best = Some(found);
            }
        }
        match best {
            Some((trial, d2)) => {
                points = trial;
                depth2 = d2;
            }
            None => break,
        }
    }
    points
}

/// The swap of `candidate` for one vertex of `points` that leaves the
/// origin deepest, if it is deeper than `depth2` (seven trial frames).
fn deeper_swap(
    points: &[Vec6; MAX_SIMPLEX],
    candidate: &Vec6,
    depth2: f64,
) -> Option<([Vec6; MAX_SIMPLEX], f64)> {
    let mut best: Option<([Vec6; MAX_SIMPLEX], f64)> = None;
    for k in 0..MAX_SIMPLEX {
        let mut trial = *points;
        if let Some(slot) = trial.get_mut(k) {
            *slot = *candidate;
        }
        if let Some(d2) = origin_depth2(&trial) {
            if d2 > best.map_or(depth2, |(_, b)| b) {
                best = Some((trial, d2));
            }
        }
    }
    best
}

/// A set whose support map answers each direction `x` with the set's
/// lowest point in the tilted direction `x + ε·T x` (`T` a fixed generic
/// matrix, `ε` one of [`TILTS`]). Its points are still points of the set, so a
/// simplex of them around the origin proves "inside" just as well; but
/// the tilt breaks the symmetries (a grasp whose positions and normals lie
/// in one plane is symmetric under the reflection through it) that keep
/// every support point of a symmetric direction in a lower-dimensional
/// subspace, where the pivots of [`search`] find no full simplex. Its
/// "separated" proposals are not support-exact and are not used.
pub(crate) struct Tilted<'a, S>(pub(crate) &'a S, pub(crate) f32);

/// Sizes of the tilt of [`Tilted`] the searches try, smallest first.
pub(crate) const TILTS: [f32; 2] = [1e-3, 3e-2];

/// The generic coefficients of the tilt: row `i` of `T` has
/// `TILT_COEFFICIENTS[i]` in column `i + 1` and `TILT_COEFFICIENTS[i + 3]`
/// in column `i + 4` (indices mod 6), which mixes force and torque parts.
const TILT_COEFFICIENTS: [f32; 6] = [0.31, -0.57, 0.83, -0.19, 0.67, -0.44];

impl<S: SupportMap> SupportMap for Tilted<'_, S> {
    fn lowest_point(&self, x: &Vec6) -> Vec6 {
        let at = |i: usize| x.get(i % 6).copied().unwrap_or(0.0);
        let coefficient = |i: usize| TILT_COEFFICIENTS.get(i % 6).copied().unwrap_or(0.0);
        let tilted: Vec6 = core::array::from_fn(|i| {
            at(i) + self.1 * (coefficient(i) * at(i + 1) + coefficient(i + 3) * at(i + 4))
        });
        self.0.lowest_point(&tilted)
    }

    fn start_point(&self) -> Vec6 {
        self.lowest_point(&TARGET_DIRECTION)
    }
}

/// The pivots of [`search`] aimed at the target `offset·margin·c` (`c` the
/// fixed [`TARGET_DIRECTION`], `|c| ≈ 1`): the target inside by
/// `(1 + offset)·margin` puts the origin inside by the margin.
fn pivot_towards<S: SupportMap>(
    set: &S,
    points: &mut [Vec6; MAX_SIMPLEX],
    margin: f32,
    pivots: usize,
    offset: f32,
) -> Interior {
    let target: Vec6 = TARGET_DIRECTION.map(|c| c * offset * margin);
    let reach = 1.0 + f64::from(offset);
    // The pass at the origin follows the nearest facet only; the offset
    // pass also refuses to bring back a point that just left.
    let avoid_cycles = offset > 0.0;
    let margin = f64::from(margin);
    // The frame may be off by a thousandth of the margin; an "inside"
    // answer needs the margin, the target's offset and that.
    let (tolerance, margin2) = (1e-3 * margin, margin * margin);
    let inside2 = (reach * margin + tolerance) * (reach * margin + tolerance);
    let mut left = Recent::default();
    for _ in 0..=pivots {
        let Some(Reading {
            frame,
            weights,
            facets,
        }) = read_frame(points, &target, tolerance)
        else {
            return Interior::Undecided;
        };
        let origin_weights = frame.weights_of(&[0.0; 6]);
        if facets.first().is_none_or(|&(_, depth2)| depth2 > inside2) {
            return Interior::Inside;
        }
        // The nearest facet first; when avoiding cycles, a facet whose
        // farthest point would bring back a point that just left gives way
        // to the next.
        let mut pivot = None;
        for &(j, depth2) in facets.iter().take_while(|f| f.1 <= inside2) {
            let direction = frame.gradient(j);
            let candidate = set.lowest_point(&direction);
            if avoid_cycles && left.contains(&candidate) {
                continue;
            }
            match step(
                &frame,
                [&weights, &origin_weights],
                j,
                depth2,
                &candidate,
                margin2,
            ) {
                Step::Separated => return Interior::Separated(direction),
                Step::NearBoundary => return Interior::NearBoundary,
                Step::Swap(k) => {
                    pivot = Some((k, candidate));
                    break;
                }
                Step::Stuck => return Interior::Undecided,
            }
        }
        match pivot.and_then(|(k, c)| points.get_mut(k).map(|slot| (slot, c))) {
            Some((slot, c)) => {
                left.push(*slot);
                *slot = c;
            }
            None => return Interior::Undecided,
        }
    }
    Interior::Undecided
}

/// What one facet's farthest point allows.
enum Step {
    /// No hull point lies beyond the origin past this facet.
    Separated,
    /// The hull ends within the margin beyond this (near) facet.
    NearBoundary,
    /// Swap the point in for vertex `k`.
    Swap(usize),
    /// No vertex can leave (rounding).
    Stuck,
}

/// The pivot through facet `j` (signed squared depth `depth2` of the
/// target, whose weights are `weights`; the origin's are `origin_weights`)
/// with the hull point `candidate` farthest beyond it.
fn step(
    frame: &Frame,
    [weights, origin_weights]: [&[f64; DIM]; 2],
    j: usize,
    depth2: f64,
    candidate: &Vec6,
    margin2: f64,
) -> Step {
    let entering = frame.weights_of(candidate);
    let (own, new) = (
        weights.get(j).copied().unwrap_or(0.0),
        entering.get(j).copied().unwrap_or(0.0),
    );
    if depth2 < 0.0 && own < 0.0 {
        // Outside facet j: the hull must reach beyond the target there.
        if new < own {
            return Step::Swap(j);
        }
        // No hull point beyond the target: the facet's normal separates
        // the origin too if it is on the target's side, else the origin is
        // within a tenth of the margin of the boundary.
        let origin_own = origin_weights.get(j).copied().unwrap_or(0.0);
        return if new >= origin_own {
            Step::Separated
        } else {
            Step::NearBoundary
        };
    }
    if !(-frame.signed_distance2(j, new) > margin2) {
        return Step::NearBoundary;
    }
    leaving_vertex(weights, &entering).map_or(Step::Stuck, Step::Swap)
}

/// A fixed direction with no structure (|c| ≈ 1), for the pivots' target.
const TARGET_DIRECTION: Vec6 = [0.31, -0.47, 0.23, 0.59, -0.37, 0.41];

/// The last few points that left the simplex (bounded ring).
#[derive(Default)]
struct Recent {
    points: [Vec6; 8],
    len: usize,
    next: usize,
}

impl Recent {
    fn push(&mut self, p: Vec6) {
        if let Some(slot) = self.points.get_mut(self.next) {
            *slot = p;
        }
        self.next = (self.next + 1) % 8;
        self.len = (self.len + 1).min(8);
    }

    fn contains(&self, p: &Vec6) -> bool {
        self.points.iter().take(self.len).any(|q| q == p)
    }
}

#[cfg(test)]
#[allow(clippy::indexing_slicing)]
mod tests {
    use super::*;
    use crate::closure::gjk::dot6;
    use crate::closure::gjk::tests::{unit, Points};

    /// A simplex with the origin 4e-8 from one facet (`v_i = e_i − c·1`,
    /// `c = (1 − 1e-7)/6`, whose facet is the plane `Σx = 1e-7`, and
    /// `−1`), inside the cross-polytope of radius 1: the pivots must find a
    /// simplex clear of the margin.
    #[test]
    fn a_shallow_simplex_inside_a_fat_hull_is_deepened() {
        let mut hull: Vec<Vec6> = (0..12)
            .map(|k| unit(k % 6, if k < 6 { 1.0 } else { -1.0 }))
            .collect();
        let c = (1.0 - 1e-7) / 6.0;
        let mut simplex = [[0.0f32; 6]; MAX_SIMPLEX];
        for (i, s) in simplex.iter_mut().enumerate().take(6) {
            *s = unit(i, 1.0).map(|v| v - c);
        }
        simplex[6] = [-1.0; 6];
        hull.extend_from_slice(&simplex);
        let set = Points(&hull);
        let frame = Frame::of(&simplex);
        assert!(frame.is_some(), "the shallow simplex is not flat");
        if let Some(frame) = frame {
            let (_, depth2) = facets_by_depth(&frame, &frame.weights_of(&[0.0; 6]))[0];
            assert!(depth2 > 0.0 && depth2 < 1e-12, "shallow start: {depth2}");
        }
        assert_eq!(search(&set, &simplex, 1e-4, 32), Interior::Inside);
    }

    /// A hull inside the half-space `x_0 >= 0.5`: the search must propose a
    /// separating direction with `d·w > 0` on every point.
    #[test]
    fn a_hull_away_from_the_origin_yields_a_separating_direction() {
        let hull: Vec<Vec6> = (0..12)
            .map(|k| {
                let mut v = unit(k % 6, if k < 6 { 0.4 } else { -0.4 });
                v[0] += 1.0;
                v
            })
            .collect();
        let seeds = [hull[1], hull[2]];
        let found = search(&Points(&hull), &seeds, 1e-4, 32);
        assert!(
            matches!(found, Interior::Separated(_)),
            "expected a separating direction, got {found:?}"
        );
        if let Interior::Separated(d) = found {
            assert!(hull.iter().all(|p| dot6(&d, p) > 0.0));
        }
    }

    /// The same shallow simplex as the whole hull: the facet near the
    /// origin is a hull facet, no pivot can help.
    #[test]
    fn an_origin_next_to_a_hull_facet_is_near_the_boundary() {
        let c = (1.0 - 1e-7) / 6.0;
        let mut simplex = [[0.0f32; 6]; MAX_SIMPLEX];
        for (i, s) in simplex.iter_mut().enumerate().take(6) {
            *s = unit(i, 1.0).map(|v| v - c);
        }
        simplex[6] = [-1.0; 6];
        let hull = simplex.to_vec();
        let set = Points(&hull);
        assert_eq!(search(&set, &simplex, 1e-4, 32), Interior::NearBoundary);
    }
}
