//! The expanding polytope whose smallest facet distance is the certified
//! lower bound of the Ferrari–Canny measure (Ferrari & Canny, "Planning
//! optimal grasps", ICRA 1992: ε is the radius of the largest ball about
//! the origin inside the hull W of the wrench disks
//! `D_i = {(f, (p_i − c) × f / L) : f = n̂_i + t, t ⊥ n̂_i, |t| <= mu_i}`).
//!
//! The polytope is a closed complex of 6-vertex facets in R^6 (each ridge
//! — five vertices — shared by exactly two facets: each facet keeps the
//! neighbour across the ridge opposite each of its vertices and that
//! neighbour's slot back), with vertices on the disks. It starts as the boundary of a
//! simplex that provably contains the origin ([`super::start`]) and grows
//! by the expanding-polytope step: the facets that a new disk point `p`
//! sees, connected to the nearest one, are replaced by the cone from `p`
//! over their horizon.
//!
//! Most of a step's new facets lie over ridges of facets already farther
//! from the origin than the upper bound of ε (a new disk point sees every
//! facet through the chord it splits, most of them far away). Their
//! bound cannot limit the measure, so they inherit it instead of having
//! it formed at their vertices, and their plane, which only the
//! visibility search reads, is the combination of the two old normals at
//! the ridge ([`Complex::far_plane`]); the bound of such a facet is formed
//! at its vertices only when a later point is beyond its plane but not on
//! the positive side of the inherited bound ([`Complex::sees_certified`]).
//!
//! Why the smallest facet bound is a lower bound of ε, without trusting
//! any rounding of the construction (convexity is never assumed): every
//! facet `F` keeps a vector `ν_F` and a certified `d_F > 0` with
//! `y·ν_F/|ν_F| >= d_F` for every `y ∈ F` (checked at its vertices, with
//! rounding, [`FacetPlane`]; or, for a facet far from the origin, inherited
//! from the removed facet it was coned from, checked only at the new
//! vertex, [`inherited`]). The complex is a mod-2 cycle whose winding
//! number about the origin is 1: true for the starting simplex, and kept by
//! each step, which adds the boundary of the cones `conv(p, F)` over the
//! removed facets, none of which contains the origin (each lies in the
//! half-space `y·ν_F > 0`, checked for `p`). So every ray from the origin
//! meets some facet, at a distance `>= d_F`: the ball of radius
//! `min_F d_F` lies in the hull of the vertices (only the mod-2 chain of
//! the facets enters this: the adjacency, which serves the visibility
//! search, need only pair each ridge with one of the same five vertices,
//! so that the horizon it finds is the boundary of the removed facets),
//! and, the vertices being
//! within [`super::disks::Disks::vertex_error`] of the exact disks, the
//! ball of radius `min_F d_F − vertex_error` lies in W.
//!
//! Fixed capacity, no heap: at most [`MAX_VERTICES`] vertices and
//! [`MAX_FACETS`] facets, at most [`MAX_HORIZON`] new facets per step;
//! running out is reported, never hidden.

use heapless::Vec;

use super::ridges::{ridge_keys, RidgeTable};
use super::round::{dot, sqrt, Point, MARGIN};
use super::storage::Storage;
use crate::math::linear::swap_rows;

/// Most vertices of the polytope (seven for the simplex, one per step).
pub(crate) const MAX_VERTICES: usize = 256;
// The ridge table packs vertex indices into one byte each.
const _: () = assert!(MAX_VERTICES <= 256);
/// Most facets of the polytope (live and recycled slots together).
pub(crate) const MAX_FACETS: usize = 4096;
/// Most facets one step may create (the horizon's ridges).
pub(crate) const MAX_HORIZON: usize = 1024;
// Every ridge instance of a step's cone fits in the ridge table.
const _: () = assert!(super::ridges::CAPACITY >= 5 * MAX_HORIZON);

/// A facet: vertex indices (increasing), the neighbour across the ridge
/// opposite each vertex and the neighbour's slot for the same ridge, and
/// its certified plane.
#[derive(Clone, Copy, Debug)]
struct Facet {
    vertices: [u16; 6],
    neighbours: [u16; 6],
    backs: [u8; 6],
    plane: FacetPlane,
    /// Step at which a visibility search last classified this facet
    /// (`2·step` not visible, `2·step + 1` visible).
    mark: u32,
}

/// A facet's plane: an approximately unit normal `ν` pointing away from
/// the origin, the largest computed `ν·v` over its vertices (for the
/// visibility test) and the certified bound `lower` with
/// `y·β/|β| >= lower` for every point `y` of the facet, for the vector
/// `β = bound` (`ν` itself, or one inherited, [`inherited`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct FacetPlane {
    pub(crate) normal: Point,
    offset: f64,
    pub(crate) lower: f64,
    /// The normal `lower` is certified for: `normal` itself, or for a far
    /// facet the inherited one ([`inherited`]).
    bound: Point,
}

/// How a step ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Step {
    /// The polytope grew by the new point.
    Grown,
    /// A fixed capacity would be exceeded; the polytope is unchanged.
    Capacity,
    /// The point sees no facet, a new ridge finds no partner (the adjacency
    /// is not that of a closed complex), or a new facet could not be
    /// certified (rounding); the polytope is unchanged.
    Degenerate,
}

/// A vertex and `|v|`, as computed (within an ulp or two): the magnitude
/// the rounding of `ν·v` is bounded by (`Σ|ν_k v_k| <= |ν||v|`).
#[derive(Clone, Copy, Debug)]
struct Vertex {
    p: Point,
    norm: f64,
}

/// The complex itself: vertices and facets.
struct Complex {
    points: Storage<Vertex, MAX_VERTICES>,
    facets: Storage<Facet, MAX_FACETS>,
    /// Certified bound of each facet slot (`+∞` for a recycled slot): the
    /// nearest facet is found by one scan of this array. Never NaN: a
    /// bound formed at the vertices is checked finite ([`certify_with`]),
    /// and a new facet's bound, formed or inherited, positive.
    lowers: Storage<f64, MAX_FACETS>,
    free: Storage<u16, MAX_FACETS>,
    steps: u32,
}

/// A horizon ridge: the visible facet, the slot of the vertex opposite the
/// ridge, the invisible neighbour and the neighbour's slot back.
#[derive(Clone, Copy, Debug)]
struct Ridge {
    facet: u16,
    slot: u8,
    outside: u16,
    back: u8,
}

/// Visibility strictness of the successive attempts of a step (fractions
/// of `|p|` by which `p` must be beyond a facet to see it, above the
/// rounding margin).
const STRICTNESS: [f64; 4] = [0.0, 1e-7, 1e-5, 1e-3];

/// Placeholder for absent neighbours.
const NONE: u16 = u16::MAX;

/// Slot of a new facet's newest vertex, the point the step adds: vertex
/// indices grow with every point, so the increasing order of a facet's
/// vertices puts it last.
const APEX: usize = 5;

/// The polytope: the complex and the scratch buffers of a step (kept here,
/// not on the stack of each step, so that a step initialises nothing).
pub(crate) struct Polytope {
    complex: Complex,
    scratch: Scratch,
}

/// Scratch buffers of one step.
struct Scratch {
    visible: Storage<u16, MAX_FACETS>,
    horizon: Storage<Ridge, MAX_HORIZON>,
    slots: Storage<u16, MAX_HORIZON>,
    ridges: RidgeTable,
}

impl Polytope {
    /// An empty polytope (start it with [`Polytope::start`]).
    pub(crate) fn new() -> Polytope {
        Polytope {
            complex: Complex::new(),
            scratch: Scratch {
                visible: Storage::new(),
                horizon: Storage::new(),
                slots: Storage::new(),
                ridges: RidgeTable::new(),
            },
        }
    }

    /// Makes the polytope the boundary of the simplex of `simplex` (which
    /// must contain the origin in its interior, see [`super::start`]), with
    /// `normals[j]` a candidate normal of the facet opposite point `j` (a
    /// candidate whose facet's vertices are not on one plane to 1e-9 is
    /// replaced by one from elimination); false if a facet cannot be
    /// certified.
    pub(crate) fn start(&mut self, simplex: &[Point; 7], normals: &[Point; 7]) -> bool {
        self.complex.start(simplex, normals)
    }

    /// The live facet with the smallest certified bound: its index and
    /// plane.
    pub(crate) fn nearest(&self) -> Option<(u16, FacetPlane)> {
        self.complex.nearest()
    }

    /// Adds `p` (a disk point beyond the facet `seed`): the facets `p`
    /// sees, connected to `seed`, are replaced by the cone from `p` over
    /// their horizon. On any exit but [`Step::Grown`] nothing changes
    /// (but for far facets whose bound got formed at their vertices, which
    /// stays valid). New facets over ridges of facets whose bound is at
    /// least `keep` (the caller's upper bound of ε, which no such bound can
    /// limit) inherit it ([`Complex::far_plane`]); `f64::INFINITY` forms
    /// every bound at its facet's vertices.
    ///
    /// Rounding can make the visible region pinched or leave a barely
    /// visible facet whose cone facet cannot be certified; the step is
    /// then retried with facets counted visible only when `p` is beyond
    /// them by a growing fraction of its magnitude ([`STRICTNESS`]), which
    /// drops the barely visible facets that cause it. (A region pinched at
    /// a 4-face still gets a closed cone: the ridge table pairs the four
    /// instances of such a ridge two by two, [`Complex::link_cone`].)
    pub(crate) fn grow(&mut self, seed: u16, p: Point, keep: f64) -> Step {
        let mut step = Step::Degenerate;
        for strictness in STRICTNESS {
            step = self
                .complex
                .grow_with(&mut self.scratch, seed, p, strictness, keep);
            if step != Step::Degenerate {
                break;
            }
        }
        step
    }
}

impl Complex {
    /// An empty complex.
    fn new() -> Complex {
        Complex {
            points: Storage::new(),
            facets: Storage::new(),
            lowers: Storage::new(),
            free: Storage::new(),
            steps: 0,
        }
    }

    /// See [`Polytope::start`].
    fn start(&mut self, simplex: &[Point; 7], normals: &[Point; 7]) -> bool {
        self.points.clear();
        self.facets.clear();
        self.lowers.clear();
        self.free.clear();
        for p in simplex {
            if !self.push_point(p) {
                return false;
            }
        }
        for (j, candidate) in (0..7u16).zip(normals.iter()) {
            // Facet j: every vertex but j, in order; the ridge opposite
            // vertex k is shared with facet k.
            let mut vertices = [0u16; 6];
            for (slot, k) in vertices.iter_mut().zip((0..7u16).filter(|&k| k != j)) {
                *slot = k;
            }
            let Some(plane) = self.plane_with(&vertices, candidate) else {
                return false;
            };
            // In facet k the slot of vertex j (the ridge shared with facet
            // j) is j, or j − 1 past the missing vertex k.
            let backs = vertices.map(|k| (j - u16::from(j > k)) as u8);
            let facet = Facet {
                vertices,
                neighbours: vertices,
                backs,
                plane,
                mark: 0,
            };
            if self.facets.push(facet).is_err() || self.lowers.push(plane.lower).is_err() {
                return false;
            }
        }
        true
    }

    /// Advances the step stamp (marks of earlier steps, also of earlier
    /// uses of the workspace, then count as stale); before the marks could
    /// wrap, every mark is cleared.
    fn next_step(&mut self) {
        if self.steps >= 1 << 30 {
            self.steps = 0;
            for facet in self.facets.iter_mut() {
                facet.mark = 0;
            }
        }
        self.steps += 1;
    }

    /// See [`Polytope::nearest`].
    fn nearest(&self) -> Option<(u16, FacetPlane)> {
        // The smallest bound by four running minima over the
        // slots, then its first slot: two passes without a data-dependent
        // branch in the first, which the compiler vectorises.
        let mut least = [f64::INFINITY; 4];
        let quads = self.lowers.chunks_exact(4);
        let rest = quads.remainder();
        for quad in quads {
            if let Ok(quad) = <&[f64; 4]>::try_from(quad) {
                for (m, &l) in least.iter_mut().zip(quad.iter()) {
                    *m = if l < *m { l } else { *m };
                }
            }
        }
        for (m, &l) in least.iter_mut().zip(rest.iter()) {
            *m = if l < *m { l } else { *m };
        }
        let [a, b, c, d] = least;
        let smallest = a.min(b).min(c.min(d));
        if smallest == f64::INFINITY {
            return None;
        }
        let i = self.lowers.iter().position(|&l| l == smallest)?;
        let facet = self.facets.get(i)?;
        Some((i as u16, facet.plane))
    }

    /// Appends a vertex and its norm; false when full.
    fn push_point(&mut self, p: &Point) -> bool {
        self.points
            .push(Vertex {
                p: *p,
                norm: sqrt(dot(p, p)),
            })
            .is_ok()
    }

    /// Removes the last vertex.
    fn pop_point(&mut self) {
        self.points.pop();
    }

    /// The six vertices of a facet and their norms.
    fn corners(&self, vertices: &[u16; 6]) -> Option<Corners<'_>> {
        let mut p = [&ORIGIN; 6];
        let mut norms = [0.0f64; 6];
        for ((slot, norm), &v) in p.iter_mut().zip(norms.iter_mut()).zip(vertices.iter()) {
            let vertex = self.points.get(usize::from(v))?;
            (*slot, *norm) = (&vertex.p, vertex.norm);
        }
        Some(Corners { p, norms })
    }

    /// The certified plane of the facet with these vertices: for the
    /// candidate normal `candidate` (scaled to unit length) if the vertices
    /// lie on one plane to 1e-9 with it, else for the normal by elimination.
    fn plane_with(&self, vertices: &[u16; 6], candidate: &Point) -> Option<FacetPlane> {
        let c = self.corners(vertices)?;
        let length = sqrt(dot(candidate, candidate));
        if length > 0.0 && length.is_finite() {
            let inverse = 1.0 / length;
            if let Some((plane, true)) = certify(candidate.map(|x| x * inverse), &c) {
                return Some(plane);
            }
        }
        certify(null_vector(&c.p)?, &c).map(|(plane, _)| plane)
    }

    /// Does `p` see facet `n` ([`sees`])? A far facet whose inherited
    /// bound does not put `p` on its positive side, while `p` is beyond
    /// its plane, gets the certified bound of its own plane first
    /// (`certify_with` at its vertices), which then decides.
    fn sees_certified(&mut self, n: u16, p: &Point, slack: f64) -> bool {
        let Some(f) = self.facets.get(usize::from(n)) else {
            return false;
        };
        if !beyond(f, p, slack) {
            return false;
        }
        if clears_origin(f, p, slack) {
            return true;
        }
        let (normal, vertices) = (f.plane.normal, f.vertices);
        let Some((plane, _)) = self
            .corners(&vertices)
            .and_then(|c| certify_with(normal, 1.0, &c))
        else {
            return false;
        };
        if let (Some(f), Some(l)) = (
            self.facets.get_mut(usize::from(n)),
            self.lowers.get_mut(usize::from(n)),
        ) {
            f.plane = plane;
            *l = plane.lower;
            // The certified plane may point the other way: both tests again.
            return sees(f, p, slack);
        }
        false
    }

    /// The approximately unit normal of the new facet over horizon ridge
    /// `ridge` (vertices `vertices`, new point `p`): the combination of the
    /// two old normals at the ridge that is orthogonal to `p − v` for a
    /// ridge vertex `v` (both are orthogonal to the ridge); `None` when it
    /// vanishes.
    #[inline(always)]
    fn cone_normal(&self, ridge: &Ridge, vertices: &[u16; 6], p: &Point) -> Option<Point> {
        let inside = self.facets.get(usize::from(ridge.facet))?;
        let outside = self.facets.get(usize::from(ridge.outside))?;
        // A ridge vertex (the new point is at `APEX`).
        let v = &self.points.get(usize::from(vertices[0]))?.p;
        let mut along = *p;
        for (x, y) in along.iter_mut().zip(v.iter()) {
            *x -= y;
        }
        let a = dot(&inside.plane.normal, &along);
        let b = dot(&outside.plane.normal, &along);
        let mut combined = outside.plane.normal;
        for (x, y) in combined.iter_mut().zip(inside.plane.normal.iter()) {
            *x = a * *x - b * y;
        }
        // A positive finite square has a positive finite root.
        let squared = dot(&combined, &combined);
        (squared > 0.0 && squared < f64::INFINITY).then(|| {
            let inverse = 1.0 / sqrt(squared);
            combined.map(|x| x * inverse)
        })
    }

    /// The certified plane of the new facet over horizon ridge `ridge`
    /// (vertices `vertices`, new point `p`), for [`Complex::cone_normal`],
    /// recomputed by elimination when rounding leaves its vertices off one
    /// plane.
    fn cone_plane(&self, ridge: &Ridge, vertices: &[u16; 6], p: &Point) -> Option<FacetPlane> {
        let corners = self.corners(vertices)?;
        if let Some(normal) = self.cone_normal(ridge, vertices, p) {
            if let Some((plane, true)) = certify_with(normal, 1.0, &corners) {
                return Some(plane);
            }
        }
        certify(null_vector(&corners.p)?, &corners).map(|(plane, _)| plane)
    }

    /// The plane of the new facet over horizon ridge `ridge` of a far
    /// visible facet (bound at least the step's `keep`), without touching
    /// its old vertices: the bound and its normal are the visible facet's
    /// when they hold at `p` ([`inherited`]); the plane, which serves only
    /// the visibility search, is [`Complex::cone_normal`], oriented and
    /// offset by the computed `ν·p` (`None` if either fails).
    #[inline(always)]
    fn far_plane(&self, ridge: &Ridge, vertices: &[u16; 6], p: &Point) -> Option<FacetPlane> {
        let base = self.facets.get(usize::from(ridge.facet))?;
        let p_norm = self.points.last()?.norm;
        let (lower, bound) = inherited(&base.plane, p, p_norm)?;
        let normal = self.cone_normal(ridge, vertices, p)?;
        let value = dot(&normal, p);
        let sign = if value < 0.0 { -1.0 } else { 1.0 };
        (value != 0.0).then(|| FacetPlane {
            normal: normal.map(|x| sign * x),
            offset: sign * value,
            lower,
            bound,
        })
    }

    /// One attempt of [`Polytope::grow`] at a given visibility strictness.
    fn grow_with(
        &mut self,
        scratch: &mut Scratch,
        seed: u16,
        p: Point,
        strictness: f64,
        keep: f64,
    ) -> Step {
        let Scratch {
            visible,
            horizon,
            slots,
            ridges,
        } = scratch;
        visible.clear();
        horizon.clear();
        if self.points.is_full() {
            return Step::Capacity;
        }
        self.next_step();
        let (visible_mark, hidden_mark) = (2 * self.steps + 1, 2 * self.steps);
        // The slack of the visibility test: `(MARGIN + strictness)·|p|`,
        // at least that fraction of `Σ|ν_k p_k| <= |ν||p|` for the unit
        // normals (to a few ulps) of the facets.
        let reach = (MARGIN + strictness) * sqrt(dot(&p, &p));
        match self.facets.get(usize::from(seed)) {
            Some(f) if sees(f, &p, reach) => {}
            _ => return Step::Degenerate,
        }
        if let Some(f) = self.facets.get_mut(usize::from(seed)) {
            f.mark = visible_mark;
        }
        if visible.push(seed).is_err() {
            return Step::Capacity;
        }
        let mut next = 0usize;
        while let Some(&current) = visible.get(next) {
            next += 1;
            let Some((neighbours, backs)) = self
                .facets
                .get(usize::from(current))
                .map(|f| (f.neighbours, f.backs))
            else {
                return Step::Degenerate;
            };
            for (slot, (&n, &back)) in neighbours.iter().zip(backs.iter()).enumerate() {
                let Some(neighbour) = self.facets.get(usize::from(n)) else {
                    return Step::Degenerate;
                };
                if neighbour.mark == visible_mark {
                    continue;
                }
                let seen = neighbour.mark != hidden_mark && self.sees_certified(n, &p, reach);
                if let Some(f) = self.facets.get_mut(usize::from(n)) {
                    f.mark = if seen { visible_mark } else { hidden_mark };
                }
                if seen {
                    if visible.push(n).is_err() {
                        return Step::Capacity;
                    }
                    continue;
                }
                let ridge = Ridge {
                    facet: current,
                    slot: slot as u8,
                    outside: n,
                    back,
                };
                if horizon.push(ridge).is_err() {
                    return Step::Capacity;
                }
            }
        }
        self.cone_over(visible, horizon, slots, ridges, p, keep)
    }

    /// Replaces the `visible` facets by the cone from `p` over the
    /// `horizon`, after checking that every new ridge is shared by exactly
    /// two new facets and every new facet is certified.
    fn cone_over(
        &mut self,
        visible: &[u16],
        horizon: &[Ridge],
        slots: &mut Vec<u16, MAX_HORIZON>,
        ridges: &mut RidgeTable,
        p: Point,
        keep: f64,
    ) -> Step {
        let new_index = self.points.len() as u16;
        // New facets go straight into recycled slots, then fresh ones (the
        // visible facets, which the walks read, are recycled after the
        // commit); checked up front so that the commit cannot fail.
        let fresh_needed = horizon.len().saturating_sub(self.free.len());
        if self.facets.len() + fresh_needed > MAX_FACETS || !self.push_point(&p) {
            return Step::Capacity;
        }
        slots.clear();
        let live = self.facets.len();
        let mut fresh = live as u16;
        let mut recycled = self.free.iter().rev();
        for _ in 0..horizon.len() {
            let slot = recycled.next().copied().unwrap_or_else(|| {
                fresh += 1;
                fresh - 1
            });
            if slots.push(slot).is_err() {
                self.pop_point();
                return Step::Capacity;
            }
        }
        if let Err(step) = self.build_cone(horizon, slots, ridges, new_index, &p, keep) {
            // Recycled slots written to stay recycled (their bound is +∞);
            // fresh ones go.
            self.facets.truncate(live);
            self.lowers.truncate(live);
            self.pop_point();
            return step;
        }
        self.commit(visible, horizon, slots);
        Step::Grown
    }

    /// The new facets, certified and linked, written into `slots` (recycled
    /// or fresh, with bound `+∞` until the commit), or why not.
    fn build_cone(
        &mut self,
        horizon: &[Ridge],
        slots: &[u16],
        ridges: &mut RidgeTable,
        new_index: u16,
        p: &Point,
        keep: f64,
    ) -> Result<(), Step> {
        for (ridge, &slot) in horizon.iter().zip(slots.iter()) {
            let base = self
                .facets
                .get(usize::from(ridge.facet))
                .ok_or(Step::Degenerate)?;
            // The ridge's vertices keep their order; the new point, the
            // largest index, goes last (slot `APEX`).
            // Slot `k < 5` takes the base's vertex `k`, or `k + 1` from the
            // dropped slot `gone` on: an index, not a branch, since where a
            // ridge drops its vertex is data that no predictor learns.
            let gone = usize::from(ridge.slot);
            let mut vertices = [new_index; 6];
            for (k, slot) in vertices.iter_mut().take(APEX).enumerate() {
                let from = k + usize::from(k >= gone);
                *slot = base.vertices.get(from).copied().unwrap_or(new_index);
            }
            let mut neighbours = [NONE; 6];
            let mut backs = [0u8; 6];
            neighbours[APEX] = ridge.outside;
            backs[APEX] = ridge.back;
            let far = base.plane.lower >= keep;
            let plane =
                if let Some(plane) = far.then(|| self.far_plane(ridge, &vertices, p)).flatten() {
                    plane
                } else {
                    self.cone_plane(ridge, &vertices, p)
                        .ok_or(Step::Degenerate)?
                };
            if !(plane.lower > 0.0) {
                return Err(Step::Degenerate);
            }
            let facet = Facet {
                vertices,
                neighbours,
                backs,
                plane,
                mark: 0,
            };
            match self.facets.get_mut(usize::from(slot)) {
                Some(f) => *f = facet,
                None => {
                    self.facets.push(facet).map_err(|_| Step::Capacity)?;
                    self.lowers
                        .push(f64::INFINITY)
                        .map_err(|_| Step::Capacity)?;
                }
            }
        }
        if !self.link_cone(slots, ridges) {
            return Err(Step::Degenerate);
        }
        Ok(())
    }

    /// Links the new facets (in `slots`) among themselves: the ridge of
    /// new facet `R ∪ {p}` opposite `w ∈ R` is `(R ∖ {w}) ∪ {p}`, shared
    /// with the new facet whose horizon ridge also holds `R ∖ {w}`, which
    /// the ridge table finds ([`RidgeTable`]); an instance left without a
    /// partner is a horizon that does not close (false).
    fn link_cone(&mut self, slots: &[u16], ridges: &mut RidgeTable) -> bool {
        let mut pairing = ridges.begin(APEX * slots.len());
        for &sa in slots {
            let Some(vertices) = self.facets.get(usize::from(sa)).map(|f| f.vertices) else {
                return false;
            };
            for (j, key) in ridge_keys(&vertices).into_iter().enumerate() {
                let Ok(found) = pairing.pair(key, sa, j as u8) else {
                    return false;
                };
                let Some((sb, jb)) = found else {
                    continue;
                };
                for (facet, slot, other, back) in
                    [(sa, j, sb, jb), (sb, usize::from(jb), sa, j as u8)]
                {
                    if let Some(f) = self.facets.get_mut(usize::from(facet)) {
                        if let (Some(n), Some(k)) =
                            (f.neighbours.get_mut(slot), f.backs.get_mut(slot))
                        {
                            (*n, *k) = (other, back);
                        }
                    }
                }
            }
        }
        pairing.all_paired()
    }

    /// Gives the new facets (in `slots`) their bounds, points the outside
    /// neighbours at them and recycles the visible slots (capacities were
    /// checked by [`Complex::cone_over`]).
    fn commit(&mut self, visible: &[u16], horizon: &[Ridge], slots: &[u16]) {
        let kept = self.free.len().saturating_sub(slots.len());
        self.free.truncate(kept);
        for &v in visible {
            if let Some(l) = self.lowers.get_mut(usize::from(v)) {
                *l = f64::INFINITY;
            }
        }
        for (ridge, &slot) in horizon.iter().zip(slots.iter()) {
            if let Some(o) = self.facets.get_mut(usize::from(ridge.outside)) {
                if let (Some(n), Some(b)) = (
                    o.neighbours.get_mut(usize::from(ridge.back)),
                    o.backs.get_mut(usize::from(ridge.back)),
                ) {
                    *n = slot;
                    *b = APEX as u8;
                }
            }
        }
        for &slot in slots {
            let index = usize::from(slot);
            if let (Some(f), Some(l)) = (self.facets.get(index), self.lowers.get_mut(index)) {
                *l = f.plane.lower;
            }
        }
        // Every visible slot fits: the slots were facets, the free list
        // holds facet slots only once.
        let _ = self.free.extend_from_slice(visible);
    }
}

/// Does `p` see facet `f` (strictly beyond its computed plane by more than
/// `slack`, at least the rounding margin of `ν·p`, and with `p·ν > 0`,
/// `p·β > 0` for the bound's vector `β` and `f`'s bound certified
/// positive, so that `conv(p, F)` misses the origin)?
#[inline]
fn sees(f: &Facet, p: &Point, slack: f64) -> bool {
    beyond(f, p, slack) && clears_origin(f, p, slack)
}

/// Is `f`'s bound certified positive and `p` on the positive side of the
/// bound's vector `β` (by more than `slack`), so that `conv(p, F)` lies in
/// `y·β > 0`?
#[inline]
fn clears_origin(f: &Facet, p: &Point, slack: f64) -> bool {
    f.plane.lower > 0.0 && dot(&f.plane.bound, p) - slack > 0.0
}

/// Is `p` beyond `f`'s plane (strictly, by more than `slack`, and on the
/// positive side of its normal)?
#[inline]
fn beyond(f: &Facet, p: &Point, slack: f64) -> bool {
    let value = dot(&f.plane.normal, p) - slack;
    value > 0.0 && value > f.plane.offset
}

/// The bound of a visible facet `F` (`lower` for its normal `bound`),
/// kept for the new facet `conv(p, R)` over one of its ridges `R` when it
/// also holds at `p` (`p_norm` its computed norm): it holds at the vertices
/// of `R`, which are `F`'s, so then for the whole new facet. At `p` it is
/// checked with the rounding of the computed `bound·p` (at most
/// [`MARGIN`]`·|p|` for the unit `bound`) taken off and the ulps of
/// `|bound|` covered by the factor `1 + MARGIN`; `None` if it fails.
#[inline]
fn inherited(plane: &FacetPlane, p: &Point, p_norm: f64) -> Option<(f64, Point)> {
    let value = dot(&plane.bound, p) - MARGIN * p_norm;
    (plane.lower > 0.0 && value >= plane.lower * (1.0 + MARGIN))
        .then_some((plane.lower, plane.bound))
}

/// A facet's six vertices (borrowed) and their computed norms.
struct Corners<'a> {
    p: [&'a Point; 6],
    norms: [f64; 6],
}

/// Placeholder vertex of [`Corners`] before it is filled.
const ORIGIN: Point = [0.0; 6];

/// The certified plane for the approximately unit `normal` of a facet
/// with vertices `c` (flipped to point away from the origin), and whether
/// its vertices lie within 1e-9 of its offset on one plane.
///
/// The rounding of each computed `ν·v` is bounded by [`MARGIN`] times
/// `|ν||v|` (with the computed norms: by Cauchy–Schwarz at least
/// `Σ|ν_k v_k|`, the magnitude the module docs of `round` speak of, up to
/// the ulps of the two square roots, which the thousandfold headroom of
/// [`MARGIN`] covers).
fn certify(normal: Point, c: &Corners<'_>) -> Option<(FacetPlane, bool)> {
    certify_with(normal, sqrt(dot(&normal, &normal)), c)
}

/// [`certify`] for a `normal` of length `length`, as computed or known:
/// `normal` divided by its computed length has length 1 to a few ulps,
/// which the thousandfold headroom of [`MARGIN`] covers like the ulps of a
/// computed length, so such a normal is certified with `length = 1`.
#[inline]
fn certify_with(normal: Point, length: f64, c: &Corners<'_>) -> Option<(FacetPlane, bool)> {
    let mut values = [0.0f64; 6];
    let mut sizes = [0.0f64; 6];
    for (((value, size), v), &norm) in values
        .iter_mut()
        .zip(sizes.iter_mut())
        .zip(c.p.iter())
        .zip(c.norms.iter())
    {
        *value = dot(&normal, v);
        *size = length * norm;
    }
    // Orientation: the sign that puts the vertices on the positive side.
    let sign = if values.iter().sum::<f64>() < 0.0 {
        -1.0
    } else {
        1.0
    };
    let mut lowest = f64::INFINITY;
    let mut offset = f64::NEG_INFINITY;
    let mut least = f64::INFINITY;
    for (&value, &size) in values.iter().zip(sizes.iter()) {
        let value = sign * value;
        offset = offset.max(value);
        least = least.min(value);
        lowest = lowest.min(value - MARGIN * size);
    }
    let lower = if lowest > 0.0 {
        lowest / (length * (1.0 + MARGIN))
    } else {
        lowest / (length * (1.0 - MARGIN))
    };
    let flat = offset - least <= 1e-9 * offset;
    (lower.is_finite() && offset.is_finite()).then_some((
        FacetPlane {
            normal: normal.map(|x| sign * x),
            offset,
            lower,
            bound: normal.map(|x| sign * x),
        },
        flat,
    ))
}

/// A non-zero vector orthogonal to the five differences `p_k − p_0`, by
/// Gaussian elimination with complete pivoting, scaled to unit length
/// (approximately: the certified bounds never rely on it); `None` when the
/// points are affinely dependent to working precision.
fn null_vector(p: &[&Point; 6]) -> Option<Point> {
    let origin = *p[0];
    let mut m = [[0.0f64; 6]; 5];
    let mut scale = 0.0f64;
    for (row, q) in m.iter_mut().zip(p.iter().skip(1)) {
        for ((x, a), b) in row.iter_mut().zip(q.iter()).zip(origin.iter()) {
            *x = a - b;
            scale = scale.max(x.abs());
        }
    }
    let mut columns = [0usize, 1, 2, 3, 4, 5];
    for step in 0..5 {
        let (mut best, mut best_r, mut best_c) = (-1.0f64, step, step);
        for r in step..5 {
            for c in step..6 {
                let v = entry(&m, r, columns_at(&columns, c)).abs();
                if v > best {
                    (best, best_r, best_c) = (v, r, c);
                }
            }
        }
        if !(best > 1e-13 * scale) {
            return None;
        }
        swap_rows(&mut m, step, best_r);
        swap_rows(&mut columns, step, best_c);
        let pc = columns_at(&columns, step);
        let pivot = entry(&m, step, pc);
        let pivot_row = *m.get(step)?;
        for row in m.iter_mut().skip(step + 1) {
            let factor = row.get(pc).copied().unwrap_or(0.0) / pivot;
            for (x, y) in row.iter_mut().zip(pivot_row.iter()) {
                *x -= factor * y;
            }
        }
    }
    let mut x = [0.0f64; 6];
    if let Some(v) = x.get_mut(columns_at(&columns, 5)) {
        *v = 1.0;
    }
    for step in (0..5).rev() {
        let row = m.get(step)?;
        let mut s = 0.0f64;
        for c in (step + 1)..6 {
            let col = columns_at(&columns, c);
            s += row.get(col).copied().unwrap_or(0.0) * x.get(col).copied().unwrap_or(0.0);
        }
        let col = columns_at(&columns, step);
        let pivot = row.get(col).copied().unwrap_or(0.0);
        if let Some(v) = x.get_mut(col) {
            *v = -s / pivot;
        }
    }
    let length = sqrt(dot(&x, &x));
    (length > 0.0 && length.is_finite()).then(|| x.map(|v| v / length))
}

#[inline]
fn entry(m: &[[f64; 6]; 5], r: usize, c: usize) -> f64 {
    m.get(r).and_then(|row| row.get(c)).copied().unwrap_or(0.0)
}

#[inline]
fn columns_at(columns: &[usize; 6], k: usize) -> usize {
    columns.get(k).copied().unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A closed complex: every neighbour relation is mutual and the two
    /// facets share exactly the five vertices of the ridge.
    pub(crate) fn is_closed(poly: &Polytope) -> bool {
        poly.complex
            .facets
            .iter()
            .enumerate()
            .filter(|&(i, _)| poly.complex.lowers[i] < f64::INFINITY)
            .all(|(i, f)| {
                f.neighbours.iter().enumerate().all(|(slot, &n)| {
                    let Some(g) = poly.complex.facets.get(usize::from(n)) else {
                        return false;
                    };
                    let ridge: std::vec::Vec<u16> = f
                        .vertices
                        .iter()
                        .enumerate()
                        .filter(|&(k, _)| k != slot)
                        .map(|(_, &v)| v)
                        .collect();
                    poly.complex.lowers[usize::from(n)] < f64::INFINITY
                        && g.neighbours[usize::from(f.backs[slot])] == i as u16
                        && g.backs[usize::from(f.backs[slot])] == slot as u8
                        && g.neighbours
                            .iter()
                            .filter(|&&b| usize::from(b) == i)
                            .count()
                            == 1
                        && ridge.iter().all(|v| g.vertices.contains(v))
                        && !g.vertices.contains(&f.vertices[slot])
                })
            })
    }

    /// The cross-polytope `±e_k`, grown from a simplex of 7 of its
    /// vertices plus the remaining ones, facets over ridges of facets with
    /// bounds at least `keep` inheriting them; every step must grow it and
    /// leave a closed complex.
    fn grown_cross_polytope(keep: f64) -> Polytope {
        let e = |k: usize, s: f64| {
            let mut v = [0.0f64; 6];
            v[k] = s;
            v
        };
        // e_0..e_5 and −0.15·(1,…,1): a simplex containing the origin
        // (weights 0.15λ and λ = 1/6.9), whose last vertex is inside the
        // cross-polytope (l1 norm 0.9) and must disappear.
        let mut simplex = [[0.0f64; 6]; 7];
        for (k, s) in simplex.iter_mut().enumerate().take(6) {
            *s = e(k, 1.0);
        }
        simplex[6] = [-0.15; 6];
        let mut poly = Polytope::new();
        assert!(poly.start(&simplex, &[[0.0; 6]; 7]));
        assert!(is_closed(&poly));
        for k in 0..6 {
            let p = e(k, -1.0);
            let seed = (0..poly.complex.facets.len())
                .filter(|&i| {
                    poly.complex.lowers[i] < f64::INFINITY
                        && sees(&poly.complex.facets[i], &p, MARGIN * 2.0)
                })
                .map(|i| i as u16)
                .next();
            if let Some(seed) = seed {
                assert_eq!(poly.grow(seed, p, keep), Step::Grown);
                assert!(is_closed(&poly));
            }
        }
        poly
    }

    /// The live facets of a polytope.
    fn live(poly: &Polytope) -> impl Iterator<Item = &Facet> {
        poly.complex
            .facets
            .iter()
            .zip(poly.complex.lowers.iter())
            .filter(|(_, l)| **l < f64::INFINITY)
            .map(|(f, _)| f)
    }

    /// Grown with every bound formed at its facet's vertices, it must end
    /// with the 64 facets of the cross-polytope at distance 1/√6.
    #[test]
    fn cross_polytope_is_rebuilt() {
        let poly = grown_cross_polytope(f64::INFINITY);
        assert_eq!(live(&poly).count(), 64);
        let exact = 1.0 / 6f64.sqrt();
        let nearest = poly.nearest().map(|(_, p)| p.lower);
        assert!(
            nearest.is_some_and(|l| l > exact - 1e-11 && l <= exact),
            "{nearest:?}"
        );
    }

    /// Grown with bounds inherited above 0.2 (below the inradius 1/√6, so
    /// that facets of the final hull inherit): the same 64 facets, and
    /// every bound, inherited or not, holds at its facet's vertices (checked
    /// here directly) and so never exceeds the inradius.
    #[test]
    fn inherited_bounds_hold_at_the_vertices() {
        let poly = grown_cross_polytope(0.2);
        assert_eq!(live(&poly).count(), 64);
        let exact = 1.0 / 6f64.sqrt();
        let mut inherited = 0;
        for f in live(&poly) {
            let beta = f.plane.bound;
            let length = dot(&beta, &beta).sqrt();
            inherited += usize::from(beta != f.plane.normal);
            assert!(f.plane.lower > 0.0 && f.plane.lower <= exact + 1e-12);
            for &v in &f.vertices {
                let y = poly.complex.points[usize::from(v)].p;
                assert!(dot(&beta, &y) / length >= f.plane.lower - 1e-12);
            }
        }
        assert!(inherited > 0, "no facet inherited its bound");
    }

    #[test]
    fn null_vector_is_orthogonal() {
        let p: [Point; 6] = core::array::from_fn(|k| {
            core::array::from_fn(|j| ((k * 7 + j * 3) % 5) as f64 + if j == k { 2.0 } else { 0.0 })
        });
        let n = null_vector(&p.each_ref());
        assert!(n.is_some(), "independent points");
        for (n, q) in n.iter().flat_map(|n| p.iter().skip(1).map(move |q| (n, q))) {
            let d: Point = core::array::from_fn(|j| q[j] - p[0][j]);
            assert!(dot(n, &d).abs() < 1e-12);
        }
    }
}
