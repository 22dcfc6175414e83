//! Section V: torque sets and whether they positively span the torque space.
//!
//! The torque set of a friction cone `F` (unit axis `n̂`, `sin θ = s`) about
//! an origin `o`, with lever `r = p − o`, is `T = {r × f : f ∈ F}`. It lies
//! in the plane `r^⊥` and is (Section V, Fig. 6):
//! - `{0}` when the contact is at the origin (`r = 0`), or for a frictionless
//!   contact whose normal passes through the origin;
//! - the whole plane `r^⊥` when the line through the origin and the contact
//!   meets the interior of `F` or of `−F`;
//! - a half-plane when that line grazes the cone (the edge between the cases);
//! - otherwise a fan bounded by the two tangent torques. With `m = r × n̂`
//!   and `h = √(|m|² − s²|r|²)` they are `t± = h·m ± s·(r × m)` (both of
//!   norm `|m|²`): no trigonometry, one square root. `s = 0` (frictionless)
//!   gives the ray `t+ = t− ∝ m`. The sign of `|m|² − s²|r|²` is the test of
//!   whether the line meets the cone's interior.
//!
//! Section V-A asks whether three (here: up to four) such sets positively
//! span R^3. Fans and half-planes are finitely generated (by `t±`, and by
//! `±(r × m), m`), so, as for forces, the kernel solves the dual: the
//! directions `v` that separate `T` form a wedge whose edge is the line of
//! `r` (`{v : v·g >= 0}` over the generators `g`), the line of `r` for a
//! whole plane, and R^3 for `{0}`. The sets fail to span iff the wedges share
//! a direction:
//! - a whole-plane set confines it to `±r̂` — the paper's "two vectors on
//!   different sides of that plane" test;
//! - otherwise the shared directions form a polyhedral cone whose extreme
//!   rays are normals of planes through two generators with every generator
//!   on one side: `t_i^± × t_j^±` (the bounding planes of `Ψ(T_1 ∪ T_2)` in
//!   the half-space, plane-and-fan and pyramid cases of Fig. 7) and
//!   `t_i^+ × t_i^− ∝ r_i` (a wedge edge);
//! - a lineality space (all generators parallel, collinear contacts) is
//!   covered by the wedge edges.
//!
//! Every candidate passes a cheap screen, then is verified against the true
//! sets with the kernel margin; none verifying means the sets span. At most
//! 66 generator pairs (15 for three fans): constant time.

use heapless::Vec as BoundedVec;

use crate::certificate::{kernel_torque_admits, lever_cones, placeholder_lever, LeverCone, Span};
use crate::cone::FrictionCone;
use crate::contact::Contact;
use crate::error::Error;
use crate::math::lanes::{map2, mask, Lanes, Mask, V3s};
use crate::math::{scalar, Vec3};
use crate::separation::{dual_of, plane_normals_through_pairs, Dual, Polygon, MAX_GENERATORS};

/// The shape of one torque set (Section V).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TorqueSet {
    /// `{0}`: the contact is at the origin, or frictionless with its normal
    /// through the origin.
    Zero,
    /// The whole plane `r^⊥`.
    Plane,
    /// The half-plane of `r^⊥` on the side of `m = r × n̂`, bounded by the
    /// line of `boundary`.
    HalfPlane {
        /// Direction of the bounding line (`r × m`).
        boundary: Vec3,
        /// A direction inside the half-plane (`m`).
        inner: Vec3,
    },
    /// The fan (a ray when both are parallel) spanned by two tangent torques.
    Fan {
        /// First boundary torque `t+`.
        plus: Vec3,
        /// Second boundary torque `t−`.
        minus: Vec3,
    },
}

impl TorqueSet {
    /// The torque set of a lever cone (lever scaled, see
    /// [`crate::certificate::LeverCone`]).
    pub fn of(lc: &LeverCone) -> TorqueSet {
        let r = lc.lever;
        if r == Vec3::ZERO {
            return TorqueSet::Zero;
        }
        let s = lc.cone.sin_half_angle;
        let m = r.cross(lc.cone.axis);
        let m2 = m.norm_squared();
        if s == 0.0 && m2 == 0.0 {
            return TorqueSet::Zero;
        }
        let h2 = m2 - s * s * r.norm_squared();
        let rm = r.cross(m);
        if h2 < 0.0 {
            TorqueSet::Plane
        } else if h2 == 0.0 {
            TorqueSet::HalfPlane {
                boundary: rm,
                inner: m,
            }
        } else {
            let hm = m * scalar::sqrt(h2);
            let side = rm * s;
            TorqueSet::Fan {
                plus: hm + side,
                minus: hm - side,
            }
        }
    }

    /// Generators of the set as a finite cone (fans: their two boundary
    /// torques; half-planes: both directions of the boundary line and the
    /// inner direction), written to `out`; `Zero` and `Plane` have none here.
    #[inline]
    fn push_generators(&self, out: &mut BoundedVec<Vec3, MAX_GENERATORS>) {
        let (list, n): ([Vec3; 3], usize) = match *self {
            TorqueSet::Fan { plus, minus } => ([plus, minus, Vec3::ZERO], 2),
            TorqueSet::HalfPlane { boundary, inner } => ([boundary, -boundary, inner], 3),
            TorqueSet::Zero | TorqueSet::Plane => return,
        };
        for g in list.iter().take(n) {
            // Capacity covers four sets of three generators.
            let _ = out.push(*g);
        }
    }
}

/// Do the torque sets of 1 to 4 contacts about `origin` positively span R^3?
///
/// ```
/// use graspspan::{torques_span, Contact, Vec3};
/// // Contacts on a line through the origin: every torque is orthogonal to
/// // the line, so the line's direction separates them.
/// let c = |x: f32, n: Vec3| Contact::new(Vec3::new(x, 0.0, 0.0), n, 0.5);
/// let contacts = [c(1.0, Vec3::new(0.0, 1.0, 0.0)), c(2.0, Vec3::new(0.0, 0.0, 1.0)),
///                 c(-1.0, Vec3::new(0.0, -1.0, 1.0))];
/// let r = torques_span(&contacts, Vec3::ZERO)?;
/// assert!(!r.spans());
/// # Ok::<(), graspspan::Error>(())
/// ```
pub fn torques_span(contacts: &[Contact], origin: Vec3) -> Result<Span, Error> {
    let mut levers = [placeholder_lever(); 4];
    let n = lever_cones(contacts, origin, &mut levers)?;
    Ok(lever_cones_span(levers.get(..n).unwrap_or(&[])))
}

/// Section V-A on lever cones (1 to 4 of them, levers already scaled).
pub fn lever_cones_span(levers: &[LeverCone]) -> Span {
    if spans_quickly(levers) {
        return Span::Spans;
    }
    search(levers)
}

/// The exhaustive search for a separating direction (module docs):
/// "spans" when none verifies.
pub(crate) fn search(levers: &[LeverCone]) -> Span {
    match find_separating_direction(levers) {
        Some(certificate) => Span::DoesNotSpan { certificate },
        None => Span::Spans,
    }
}

/// Cheap sufficient conditions for three torque sets to span R^3:
/// - with a whole-plane set `r_p^⊥` among them: the other sets reach both
///   sides of that plane (a torque with `r_p·τ > 0` and one with `r_p·τ <
///   0`; a plane and one vector on each side positively span R^3);
/// - three fans: Lemma 3.1 on their boundary torques. Two edges of one fan
///   and one edge of each other fan whose four Cramer coefficients share a
///   strict sign positively span R^3, and so do the sets that contain them.
///   Generic spanning sets always contain such a four (Carathéodory), so
///   this settles the common case; the twelve choices are tried in turn.
///
/// Only sets well clear of every boundary between the shapes take part
/// (fans with `|m| >= |r|/10` and `h >= |m|/2`, planes with `h² <=
/// −sin²θ·|r|²/25` and `sin θ >= 1e-3`), whose unit edges are within `1e-5`
/// of the exact ones, and, for the sets between (`|m| >= |r|/10`, `h² <=
/// 0.24·|m|²`: wide fans, half-planes, planes near the boundary), an inner
/// fan of half-angle `atan 1.7` about `m` that the exact set contains;
/// thresholds of `1e-4` on products of vectors of norm at most 1 keep that
/// rounding from deciding. Anything else (half-planes,
/// `{0}`, near-boundary sets, four sets) answers false: the search decides.
pub(crate) fn spans_quickly(levers: &[LeverCone]) -> bool {
    // A contact at the origin has the set {0}, which adds nothing.
    let mut present = levers.iter().filter(|lc| lc.lever != Vec3::ZERO);
    match (
        present.next(),
        present.next(),
        present.next(),
        present.next(),
    ) {
        (Some(a), Some(b), Some(c), None) => shapes_span(&[a, b, c].map(Shape::of)),
        _ => false,
    }
}

/// [`spans_quickly`] for three sets given by their levers (any scale, as
/// long as finite) and cones: the one-test form of the filter's four-lane
/// quick proof, which the tests hold it to, and the quick proof of the
/// filter's one-test-at-a-time layout.
#[inline]
pub(crate) fn three_span_quickly(sets: [(Vec3, &FrictionCone); 3]) -> bool {
    shapes_span(&sets.map(|(r, cone)| Shape::of_lever(r, cone)))
}

/// The quick proofs on three classified sets.
#[inline]
fn shapes_span(sets: &[Shape; 3]) -> bool {
    if let Some(plane) = sets.iter().position(|s| matches!(s, Shape::Plane(_))) {
        return plane_is_crossed(sets, plane);
    }
    let [Shape::Fan(a), Shape::Fan(b), Shape::Fan(c)] = *sets else {
        return false;
    };
    let one = |(p, q): (Vec3, Vec3)| [V3s::<1>::of(p), V3s::<1>::of(q)];
    let ([a1, a2], [b1, b2], [c1, c2]) = (one(a), one(b), one(c));
    three_fans_span([&a1, &a2], [&b1, &b2], [&c1, &c2], &[u32::MAX])[0] != 0
}

/// Lemma 3.1 on three fans, lane by lane: the lanes where some four of the
/// six unit edges (`a = [a1, a2]`, and so on) positively span R^3 beyond
/// [`QUICK_MARGIN`]. The four are the two edges `p, q` of one fan, an edge
/// `x` of the second and an edge `y` of the third; they span when the
/// Cramer coefficients of `λ_p p + λ_q q + λ_x x + λ_y y = 0`,
/// `(det(q, x, y), −det(p, x, y), (p × q)·y, −(p × q)·x)`, share a strict
/// sign. The twelve choices share their determinants: the eight
/// `det(a_i, b_j, c_k) = a_i·(b_j × c_k)` (a `det(q, x, y)` of any choice
/// is one of them up to an exact sign, the order of its rows being a
/// permutation) and the twelve products of each fan's `e1 × e2` with the
/// other fans' edges: at most 7 cross products and 20 dot products, the
/// second and third fan taken as the pair only while a lane of `wanted` is
/// still open. Each is within `2^-21` of its exact value for unit edges,
/// far inside the margin, so a lane that passes spans exactly. One code
/// for the one-test quick proof (`L = 1`) and the filter's four-lane one
/// (`L = 4`), so they decide bit for bit alike.
#[inline(always)]
pub(crate) fn three_fans_span<const L: usize>(
    [a1, a2]: [&V3s<L>; 2],
    [b1, b2]: [&V3s<L>; 2],
    [c1, c2]: [&V3s<L>; 2],
    wanted: &Mask<L>,
) -> Mask<L> {
    // `tijk`: det(a_i, b_j, c_k) = a_i·(b_j × c_k).
    let (m11, m12, m21, m22) = (b1.cross(c1), b1.cross(c2), b2.cross(c1), b2.cross(c2));
    let (t111, t211) = (a1.dot(&m11), a2.dot(&m11));
    let (t112, t212) = (a1.dot(&m12), a2.dot(&m12));
    let (t121, t221) = (a1.dot(&m21), a2.dot(&m21));
    let (t122, t222) = (a1.dot(&m22), a2.dot(&m22));
    // A choice's coefficients are `(u1, −v1, u2, −v2)`: they share a sign
    // beyond the margin when `min(u) > M` and `max(v) < −M`, or the
    // reverse (negation is exact). Each fan in turn is the pair, with the
    // products of its `e1 × e2` with the other fans' edges; the next fan
    // is tried only where some wanted lane is still open.
    let mut found = [0; L];
    // Fan a as the pair (x = b_j, y = c_k): (det(a2, b_j, c_k),
    // −det(a1, b_j, c_k), A·c_k, −A·b_j).
    let [ab1, ab2, ac1, ac2] = edge_products(a1, a2, [b1, b2, c1, c2]);
    choose(
        &mut found,
        [
            [&t211, &ac1, &t111, &ab1],
            [&t212, &ac2, &t112, &ab1],
            [&t221, &ac1, &t121, &ab2],
            [&t222, &ac2, &t122, &ab2],
        ],
    );
    if settled(&found, wanted) {
        return found;
    }
    // Fan b as the pair (x = a_i, y = c_k): (det(a_i, b1, c_k), B·c_k,
    // −det(a_i, b2, c_k), −B·a_i).
    let [ba1, ba2, bc1, bc2] = edge_products(b1, b2, [a1, a2, c1, c2]);
    choose(
        &mut found,
        [
            [&t111, &bc1, &t121, &ba1],
            [&t112, &bc2, &t122, &ba1],
            [&t211, &bc1, &t221, &ba2],
            [&t212, &bc2, &t222, &ba2],
        ],
    );
    if settled(&found, wanted) {
        return found;
    }
    // Fan c as the pair (x = a_i, y = b_j): (det(a_i, b_j, c2), C·b_j,
    // −det(a_i, b_j, c1), −C·a_i).
    let [ca1, ca2, cb1, cb2] = edge_products(c1, c2, [a1, a2, b1, b2]);
    choose(
        &mut found,
        [
            [&t112, &cb1, &t111, &ca1],
            [&t122, &cb2, &t121, &ca1],
            [&t212, &cb1, &t211, &ca2],
            [&t222, &cb2, &t221, &ca2],
        ],
    );
    found
}

/// `(p × q)·e` for four edges `e`: a fan's edge normal against the other
/// fans' edges.
#[inline(always)]
fn edge_products<const L: usize>(p: &V3s<L>, q: &V3s<L>, e: [&V3s<L>; 4]) -> [Lanes<L>; 4] {
    let pq = p.cross(q);
    let [e1, e2, e3, e4] = e;
    [pq.dot(e1), pq.dot(e2), pq.dot(e3), pq.dot(e4)]
}

/// Every wanted lane is found.
#[inline(always)]
fn settled<const L: usize>(found: &Mask<L>, wanted: &Mask<L>) -> bool {
    // One AND over the lanes, then one branch.
    found
        .iter()
        .zip(wanted)
        .fold(u32::MAX, |all, (&f, &w)| all & (f | !w))
        == u32::MAX
}

/// Sets the lanes where one of four choices `[u1, u2, v1, v2]` spans,
/// through the lanes' smaller and larger of each pair (exact): the lanes
/// of fans are finite, and the others' results are not read. (Out of line
/// on microcontrollers: one copy for the three fans instead of three.)
#[cfg_attr(any(target_arch = "x86_64", target_arch = "aarch64"), inline(always))]
#[cfg_attr(
    not(any(target_arch = "x86_64", target_arch = "aarch64")),
    inline(never)
)]
fn choose<const L: usize>(found: &mut Mask<L>, choices: [[&Lanes<L>; 4]; 4]) {
    for [u1, u2, v1, v2] in choices {
        let (low_u, high_u) = (lesser(u1, u2), greater(u1, u2));
        let (low_v, high_v) = (lesser(v1, v2), greater(v1, v2));
        for ((f, (&lu, &hu)), (&lv, &hv)) in found
            .iter_mut()
            .zip(low_u.iter().zip(&high_u))
            .zip(low_v.iter().zip(&high_v))
        {
            let plus = (lu > QUICK_MARGIN) & (hv < -QUICK_MARGIN);
            let minus = (hu < -QUICK_MARGIN) & (lv > QUICK_MARGIN);
            *f |= mask(plus | minus);
        }
    }
}

/// The smaller of each pair of lanes.
#[inline(always)]
fn lesser<const L: usize>(a: &Lanes<L>, b: &Lanes<L>) -> Lanes<L> {
    map2(a, b, |a, b| if a < b { a } else { b })
}

/// The larger of each pair of lanes.
#[inline(always)]
fn greater<const L: usize>(a: &Lanes<L>, b: &Lanes<L>) -> Lanes<L> {
    map2(a, b, |a, b| if a > b { a } else { b })
}

/// Threshold of the quick proofs on products of unit vectors.
const QUICK_MARGIN: f32 = 1e-4;

/// A torque set as the quick proofs see it.
#[derive(Clone, Copy)]
enum Shape {
    /// A well-conditioned fan: its two unit edges.
    Fan((Vec3, Vec3)),
    /// Clearly the whole plane orthogonal to this unit lever.
    Plane(Vec3),
    /// Anything else.
    Unclear,
}

impl Shape {
    #[inline]
    fn of(lc: &LeverCone) -> Shape {
        Shape::of_lever(lc.lever, &lc.cone)
    }

    /// The shape of the torque set of `cone` with lever `r` (any scale).
    #[inline]
    fn of_lever(r: Vec3, cone: &FrictionCone) -> Shape {
        let s = cone.sin_half_angle;
        let m = r.cross(cone.axis);
        let m2 = m.norm_squared();
        let r2 = r.norm_squared();
        let h2 = m2 - s * s * r2;
        if !(r2 > 1e-30) || !(r2 < 1e30) {
            return Shape::Unclear;
        }
        // Plane: the line of r is clearly inside the cone (rounding of m²
        // and sin²θ·|r|², a few ulp of sin²θ·|r|² here, cannot flip the
        // sign of h²), for a cone clearly not frictionless.
        if s * s >= 1e-6 && h2 <= -0.04 * s * s * r2 {
            return Shape::Plane(r * (1.0 / scalar::sqrt(r2)));
        }
        // Fan: the axis line clearly off the origin (|m| >= |r|/10, so m's
        // direction is within 2e-6 of the exact one) and clearly off the
        // half-plane case (h >= |m|/2), so the unit edges are within 1e-5 of
        // the exact ones. Anything nearer a boundary is left to the search.
        if !(m2 >= 0.01 * r2) {
            return Shape::Unclear;
        }
        if h2 >= 0.25 * m2 {
            // Unit edges t±/|m|² (both edges have norm |m|², module docs).
            let inv = 1.0 / m2;
            let hm = m * (scalar::sqrt(h2) * inv);
            let side = r.cross(m) * (s * inv);
            return Shape::Fan((hm + side, hm - side));
        }
        // A wide fan, a half-plane or a plane the test above could not
        // call: h² <= 0.24·|m|² (within 5e-7·|m|² of the exact value, as
        // sin²θ·|r|² <= 1.05·|m|² here) makes the exact set contain the
        // fan about m of half-angle atan(√(0.76/0.24)) >= atan 1.78. Its
        // inner fan of half-angle atan 1.7 (0.47° narrower), edges
        // 0.5·m̂ ± 0.85·(r̂ × m̂) of norm below 1, lies inside it, and the
        // computed edges are within 1e-5 of the exact ones.
        if h2 <= 0.24 * m2 {
            let inv_m = 1.0 / scalar::sqrt(m2);
            let hm = m * (0.5 * inv_m);
            let side = r.cross(m) * (0.85 * inv_m * (1.0 / scalar::sqrt(r2)));
            return Shape::Fan((hm + side, hm - side));
        }
        Shape::Unclear
    }
}

/// Do the sets other than `sets[plane]` reach both sides of that plane?
fn plane_is_crossed(sets: &[Shape; 3], plane: usize) -> bool {
    let Some(Shape::Plane(normal)) = sets.get(plane).copied() else {
        return false;
    };
    let (mut above, mut below) = (false, false);
    for (i, set) in sets.iter().enumerate() {
        if i == plane {
            continue;
        }
        match *set {
            Shape::Fan((t1, t2)) => {
                for d in [normal.dot(t1), normal.dot(t2)] {
                    above |= d > QUICK_MARGIN;
                    below |= d < -QUICK_MARGIN;
                }
            }
            // Another plane reaches both sides unless it is the same plane.
            Shape::Plane(other) => {
                let both = other.cross(normal).norm_squared() > QUICK_MARGIN;
                above |= both;
                below |= both;
            }
            Shape::Unclear => return false,
        }
    }
    above && below
}

/// Does the axis line of the lever cone pass within `1e-4·|r|` of the
/// origin (`|r × n̂| <= 1e-4·|r|`)? Its torques are then tiny against the
/// lever, and f32 rounding dominates their direction.
#[inline]
fn nearly_through_origin(lc: &LeverCone) -> bool {
    const NEAR2: f32 = 1e-8;
    lc.lever.cross(lc.cone.axis).norm_squared() <= NEAR2 * lc.lever.norm_squared()
}

fn find_separating_direction(levers: &[LeverCone]) -> Option<Vec3> {
    let mut generators: BoundedVec<Vec3, MAX_GENERATORS> = BoundedVec::new();
    let mut plane_lever = None;
    let mut near_plane_lever = None;
    for lc in levers {
        let set = TorqueSet::of(lc);
        if set == TorqueSet::Plane {
            plane_lever = plane_lever.or(Some(lc.lever));
        } else if nearly_through_origin(lc) {
            near_plane_lever = near_plane_lever.or(Some(lc.lever));
        }
        set.push_generators(&mut generators);
    }
    // Candidates are normalised, then verified on the true sets: the value
    // checked is the value returned.
    let verify = |v: Vec3| {
        let unit = v.normalized()?;
        kernel_torque_admits(levers, unit).then_some(unit)
    };
    // A whole-plane set confines every separating direction to its lever.
    if let Some(r) = plane_lever {
        return verify(r).or_else(|| verify(-r));
    }
    let mut buffers = [Polygon::EMPTY; 2];
    let found = match dual_of(&generators, &mut buffers) {
        // A set whose torques are rounding noise (its axis line passes
        // within rounding of the origin) puts noise directions among the
        // generators and can empty the dual; the true sets may still be
        // weakly separated by that set's lever, as for a whole plane.
        Dual::Empty => return near_plane_lever.and_then(|r| verify(r).or_else(|| verify(-r))),
        Dual::Polygon(polygon) => core::iter::once(polygon.centre())
            .chain(polygon.vertices().iter().copied())
            .find_map(verify),
        Dual::Degenerate => None,
    };
    // Degenerate sets, or a polygon whose vertices all missed verification:
    // the exhaustive search over generator pairs, then the wedge edges, which
    // separate when every generator is parallel or every set is {0} (and,
    // with no edge at all, any direction does).
    found
        .or_else(|| plane_normals_through_pairs(&generators, verify))
        .or_else(|| {
            levers
                .iter()
                .map(|lc| lc.lever)
                .filter(|r| r.max_abs() > 0.0)
                .chain(core::iter::once(Vec3::new(0.0, 0.0, 1.0)))
                .find_map(|r| verify(r).or_else(|| verify(-r)))
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    type F3 = [f64; 3];

    fn f64v(v: Vec3) -> F3 {
        [f64::from(v.x), f64::from(v.y), f64::from(v.z)]
    }

    fn cross(a: F3, b: F3) -> F3 {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }

    fn dot(a: F3, b: F3) -> f64 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }

    /// Lemma 3.1 in f64, written from its statement: for each fan as the
    /// pair `p, q` and each edge `x`, `y` of the other two, the Cramer
    /// coefficients `(q·(x × y), −p·(x × y), (p × q)·y, −(p × q)·x)` share a
    /// sign beyond the margin. `None` when some coefficient lies within
    /// `1e-5` of `±M` (the f32 code's rounding, below `2^-21`, could then
    /// decide either way).
    fn lemma_in_f64(fans: [[F3; 2]; 3]) -> Option<bool> {
        let m = f64::from(QUICK_MARGIN);
        let mut spans = false;
        for pair in 0..3 {
            let [p, q] = fans[pair];
            let (o1, o2) = ((pair + 1) % 3, (pair + 2) % 3);
            let (first, second) = (fans[o1.min(o2)], fans[o1.max(o2)]);
            for x in first {
                for y in second {
                    let xy = cross(x, y);
                    let pq = cross(p, q);
                    let l = [dot(q, xy), -dot(p, xy), dot(pq, y), -dot(pq, x)];
                    if l.iter().any(|v| (v.abs() - m).abs() < 1e-5) {
                        return None;
                    }
                    spans |= l.iter().all(|&v| v > m) || l.iter().all(|&v| v < -m);
                }
            }
        }
        Some(spans)
    }

    /// Six unit vectors that pass the lemma positively span R^3: no plane
    /// through two of them has all six on one closed side.
    fn positively_span(e: &[F3; 6]) -> bool {
        (0..6).all(|i| {
            (i + 1..6).all(|j| {
                let n = cross(e[i], e[j]);
                dot(n, n) < 1e-18
                    || (e.iter().any(|&v| dot(n, v) < -1e-9) && e.iter().any(|&v| dot(n, v) > 1e-9))
            })
        })
    }

    /// The shared-determinant form decides as the lemma's statement in
    /// f64 wherever rounding cannot matter, in one lane and in four, and
    /// every "spans" is a positive spanning set.
    #[test]
    fn three_fans_span_decides_as_lemma_3_1() {
        let mut rng = ChaCha8Rng::seed_from_u64(41);
        let unit = |rng: &mut ChaCha8Rng| loop {
            let v = crate::math::vec3::random_in_cube(rng);
            if let Some(u) = v.normalized() {
                break u;
            }
        };
        let (mut spans, mut not, mut near) = (0, 0, 0);
        for _ in 0..50_000 {
            let mut lanes = [[[V3s::<4>::ZERO; 2]; 3]; 1];
            let mut each = [[[Vec3::ZERO; 2]; 3]; 4];
            for (l, fans) in each.iter_mut().enumerate() {
                for (f, fan) in fans.iter_mut().enumerate() {
                    let first = unit(&mut rng);
                    // Some fans narrow (nearly coplanar choices).
                    let second = if rng.gen_bool(0.2) {
                        (first + unit(&mut rng) * 0.01)
                            .normalized()
                            .unwrap_or(first)
                    } else {
                        unit(&mut rng)
                    };
                    *fan = [first, second];
                    lanes[0][f][0].set_lane(l, first);
                    lanes[0][f][1].set_lane(l, second);
                }
            }
            let [[a1, a2], [b1, b2], [c1, c2]] = &lanes[0];
            let four = three_fans_span([a1, a2], [b1, b2], [c1, c2], &[u32::MAX; 4]);
            for (l, fans) in each.iter().enumerate() {
                let one: [[V3s<1>; 2]; 3] = fans.map(|[p, q]| [V3s::of(p), V3s::of(q)]);
                let [[a1, a2], [b1, b2], [c1, c2]] = &one;
                let single = three_fans_span([a1, a2], [b1, b2], [c1, c2], &[u32::MAX])[0] != 0;
                assert_eq!(single, four[l] != 0, "{fans:?}");
                let exact = fans.map(|f| f.map(f64v));
                match lemma_in_f64(exact) {
                    Some(expected) => assert_eq!(single, expected, "{fans:?}"),
                    None => near += 1,
                }
                if single {
                    let e = [0, 1, 2, 3, 4, 5].map(|i| exact[i / 2][i % 2]);
                    assert!(positively_span(&e), "{fans:?}");
                    spans += 1;
                } else {
                    not += 1;
                }
            }
        }
        assert!(
            spans > 40_000 && not > 40_000 && near < 4_000,
            "{spans} {not} {near}"
        );
    }
}
