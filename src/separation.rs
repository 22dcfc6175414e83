//! Lemma 3.2 for finite vector sets: the directions `v` with `v·g >= 0` for
//! every generator `g` form a polyhedral cone, empty (`{0}`) exactly when the
//! generators positively span R^3. Fans and half-plane torque sets (Section V)
//! are finitely generated, so the torque test reduces to this.
//!
//! The cone is built as a spherical polygon, one half-space at a time: three
//! generators with a well-conditioned determinant give a triangle (the
//! extreme rays of a simplicial cone are the cross products of its facet
//! normals), and each further generator clips it like a Sutherland–Hodgman
//! step on the sphere. An empty polygon proves the set spans, usually after
//! one or two clips; otherwise the polygon's vertices (the extreme rays) and
//! their sum (an interior direction, robust to rounding) are the candidate
//! certificates. Clipping keeps vertices within a relative tolerance of the
//! plane, so weakly separated sets keep their (thin) polygon. Sets without a
//! well-conditioned triangle (all generators in one plane, fewer than three)
//! are reported as degenerate, for the caller's exhaustive search.
//!
//! Every loop runs over at most [`MAX_GENERATORS`] generators and
//! [`MAX_VERTICES`] vertices.

use crate::math::Vec3;

/// Most generators a set may have: four torque sets of three.
pub const MAX_GENERATORS: usize = 12;

/// Most vertices a polygon can reach: a triangle, plus at most one per clip
/// by each of the other generators.
pub const MAX_VERTICES: usize = MAX_GENERATORS;

/// Relative tolerance of "on the plane" while clipping; looser than the
/// certificate margin, so that no direction verification would accept is
/// clipped away.
const CLIP_TOLERANCE: f32 = 1e-4;

/// Smallest `|det|` relative to `|a||b||c|` for the starting triangle.
const TRIANGLE_CONDITION: f32 = 1e-3;

/// A spherical polygon: vertices in cyclic order, each a direction (not
/// normalised; rescaled by powers of two to stay in range).
#[derive(Clone, Copy, Debug)]
pub struct Polygon {
    vertices: [Vec3; MAX_VERTICES],
    len: usize,
}

/// What the separating directions of a finite set look like.
#[derive(Clone, Copy, Debug)]
pub enum Dual<'a> {
    /// No separating direction: the generators positively span R^3.
    Empty,
    /// The separating directions, up to the clipping tolerance.
    Polygon(&'a Polygon),
    /// No well-conditioned starting triangle: search exhaustively.
    Degenerate,
}

impl Polygon {
    /// The polygon with no vertex (a workspace to clip into).
    pub const EMPTY: Polygon = Polygon {
        vertices: [Vec3::ZERO; MAX_VERTICES],
        len: 0,
    };

    /// The vertices.
    pub fn vertices(&self) -> &[Vec3] {
        self.vertices.get(..self.len).unwrap_or(&[])
    }

    fn push(&mut self, v: Vec3) {
        if let Some(slot) = self.vertices.get_mut(self.len) {
            *slot = v;
            self.len += 1;
        }
    }

    /// The sum of the vertices (each scaled to unit L1 length): a positive
    /// combination of the extreme rays, so a direction inside the polygon.
    pub fn centre(&self) -> Vec3 {
        self.vertices()
            .iter()
            .fold(Vec3::ZERO, |acc, v| acc + *v * (1.0 / v.l1_norm()))
    }

    /// Writes into `out` the part of the polygon where `v·h >= 0` (up to the
    /// tolerance): one Sutherland–Hodgman pass over the edges `prev → v`.
    fn clip_into(&self, h: Vec3, out: &mut Polygon) {
        out.len = 0;
        let h_bound = h.l1_norm();
        let classify = |v: &Vec3| {
            let d = v.dot(h);
            (d, d >= -CLIP_TOLERANCE * v.l1_norm() * h_bound)
        };
        let Some(last) = self.vertices().last() else {
            return;
        };
        let (mut prev, (mut prev_d, mut prev_keep)) = (*last, classify(last));
        for v in self.vertices() {
            let (d, keep) = classify(v);
            if keep != prev_keep {
                // The point of the arc prev–v on the plane: |d_v| prev + |d_prev| v.
                out.push(keep_in_range(prev * d.abs() + *v * prev_d.abs()));
            }
            if keep {
                out.push(*v);
            }
            (prev, prev_d, prev_keep) = (*v, d, keep);
        }
    }
}

/// The separating directions of `generators` (see module docs), built in
/// the two caller-provided buffers (clipped back and forth, so nothing is
/// copied); a polygon answer borrows one of them.
pub fn dual_of<'a>(generators: &[Vec3], buffers: &'a mut [Polygon; 2]) -> Dual<'a> {
    let [a, b] = buffers;
    let Some(used) = starting_triangle(generators, a) else {
        return Dual::Degenerate;
    };
    let (mut from, mut to) = (a, b);
    for (k, g) in generators.iter().enumerate() {
        if used.contains(&k) {
            continue;
        }
        from.clip_into(*g, to);
        if to.len == 0 {
            return Dual::Empty;
        }
        core::mem::swap(&mut from, &mut to);
    }
    Dual::Polygon(from)
}

/// Rescales a vertex by a power of two only when it drifts far from unit
/// size (clipping multiplies magnitudes). (Out of line on
/// microcontrollers: the rescaling is rare, and each inlined copy of it
/// costs code.)
#[cfg_attr(
    not(any(target_arch = "x86_64", target_arch = "aarch64")),
    inline(never)
)]
#[cfg_attr(any(target_arch = "x86_64", target_arch = "aarch64"), inline)]
fn keep_in_range(v: Vec3) -> Vec3 {
    let size = v.l1_norm();
    if size > 1e-12 && size < 1e12 {
        v
    } else {
        v.rescaled()
    }
}

/// The first triple of generators whose determinant is well conditioned,
/// as the triangle of its simplicial cone `{v : v·a, v·b, v·c >= 0}`.
fn starting_triangle(generators: &[Vec3], polygon: &mut Polygon) -> Option<[usize; 3]> {
    for (i, a) in generators.iter().enumerate() {
        for (j, b) in generators.iter().enumerate().skip(i + 1) {
            let ab = a.cross(*b);
            for (k, c) in generators.iter().enumerate().skip(j + 1) {
                let det = c.dot(ab);
                let scale = a.l1_norm() * b.l1_norm() * c.l1_norm();
                if det.abs() > TRIANGLE_CONDITION * scale {
                    let sign = if det > 0.0 { 1.0 } else { -1.0 };
                    polygon.len = 0;
                    polygon.push(keep_in_range(b.cross(*c) * sign));
                    polygon.push(keep_in_range(c.cross(*a) * sign));
                    polygon.push(keep_in_range(ab * sign));
                    return Some([i, j, k]);
                }
            }
        }
    }
    None
}

/// Exhaustive search for degenerate sets: the normals of the planes through
/// two generators that have every generator on one side, in both
/// orientations when all lie on the plane.
pub fn plane_normals_through_pairs(
    generators: &[Vec3],
    mut accept: impl FnMut(Vec3) -> Option<Vec3>,
) -> Option<Vec3> {
    for (i, a) in generators.iter().enumerate() {
        for b in generators.iter().skip(i + 1) {
            let w = a.cross(*b);
            let found = match side_of_all(w, generators) {
                Side::Positive => accept(w),
                Side::Negative => accept(-w),
                Side::Both => accept(w).or_else(|| accept(-w)),
                Side::Mixed => None,
            };
            if found.is_some() {
                return found;
            }
        }
    }
    None
}

/// On which side of the plane with normal `w` the generators lie.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Side {
    /// All on the positive side (or on the plane).
    Positive,
    /// All on the negative side (or on the plane).
    Negative,
    /// All on the plane, up to the tolerance.
    Both,
    /// Some clearly on each side: `w` separates nothing.
    Mixed,
}

/// Classifies the generators against `w` with the clipping tolerance
/// (relative to a cheap upper bound of `|w|·|g|`).
fn side_of_all(w: Vec3, generators: &[Vec3]) -> Side {
    let w_bound = w.l1_norm();
    if !(w_bound > 0.0) {
        return Side::Mixed; // parallel generators give no plane
    }
    let (mut positive, mut negative) = (false, false);
    for g in generators {
        let d = w.dot(*g);
        let tol = CLIP_TOLERANCE * w_bound * g.l1_norm();
        positive |= d > tol;
        negative |= d < -tol;
        if positive && negative {
            return Side::Mixed;
        }
    }
    match (positive, negative) {
        (true, _) => Side::Positive,
        (_, true) => Side::Negative,
        _ => Side::Both,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::new(x, y, z)
    }

    #[test]
    fn tetrahedron_directions_span() {
        let g = [
            v(1., 1., 1.),
            v(1., -1., -1.),
            v(-1., 1., -1.),
            v(-1., -1., 1.),
        ];
        assert!(matches!(dual_of(&g, &mut [Polygon::EMPTY; 2]), Dual::Empty));
    }

    #[test]
    fn octant_is_its_own_dual() {
        let g = [v(1., 0., 0.), v(0., 1., 0.), v(0., 0., 1.), v(1., 1., 1.)];
        let mut buffers = [Polygon::EMPTY; 2];
        // The positive octant is separated, by a direction inside it.
        let separated_inside = match dual_of(&g, &mut buffers) {
            Dual::Polygon(p) => g.iter().all(|g| g.dot(p.centre()) > 0.0),
            Dual::Empty | Dual::Degenerate => false,
        };
        assert!(separated_inside);
    }

    #[test]
    fn coplanar_generators_are_degenerate() {
        let g = [v(1., 0., 0.), v(0., 1., 0.), v(-1., -1., 0.)];
        assert!(matches!(
            dual_of(&g, &mut [Polygon::EMPTY; 2]),
            Dual::Degenerate
        ));
        let w = plane_normals_through_pairs(&g, Some).map(|w| w.z.abs() > 0.0);
        assert_eq!(w, Some(true));
    }
}
