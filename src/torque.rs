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
//! span R^3. As for forces, the kernel solves the dual: the directions `v`
//! that separate `T` form `V = {v : v·t+ >= 0, v·t− >= 0}` for a fan (a
//! wedge whose edge is the line of `r`), the line of `r` for a whole plane,
//! and R^3 for `{0}`. The sets fail to span iff the wedges share a direction,
//! and the intersection of at most four wedges is a polyhedral cone whose
//! extreme rays are known in closed form: the wedge edges `±r̂_i` (the only
//! candidates when some set is a whole plane — the paper's "two vectors on
//! different sides of that plane" test), and the intersections of two wedge
//! faces `t_i^± × t_j^±` (the bounding planes of `Ψ(T_1 ∪ T_2)` of the
//! half-space, plane-and-fan and pyramid cases, Fig. 7). A lineality space
//! (all sets in one plane, collinear contacts) is covered by the same
//! candidates. Every candidate is verified against the true sets with the
//! kernel margin; none verifying means the sets span.

use heapless::Vec as BoundedVec;

use crate::certificate::{
    finalize, lever_cones, placeholder_lever, torque_admits, LeverCone, Span, KERNEL_SLACK,
};
use crate::contact::Contact;
use crate::error::Error;
use crate::math::{scalar, Vec3};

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
        if r.max_abs() == 0.0 {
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
            TorqueSet::HalfPlane { boundary: rm }
        } else {
            let hm = m * scalar::sqrt(h2);
            let side = rm * s;
            TorqueSet::Fan {
                plus: hm + side,
                minus: hm - side,
            }
        }
    }

    /// The two face normals of the dual wedge `V`, if it has faces.
    #[inline]
    fn faces(&self) -> Option<[Vec3; 2]> {
        match *self {
            TorqueSet::Fan { plus, minus } => Some([plus, minus]),
            TorqueSet::HalfPlane { boundary } => Some([boundary, -boundary]),
            TorqueSet::Zero | TorqueSet::Plane => None,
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
/// let r = torques_span(&contacts, Vec3::ZERO).unwrap();
/// assert!(!r.spans());
/// ```
pub fn torques_span(contacts: &[Contact], origin: Vec3) -> Result<Span, Error> {
    let mut levers = [placeholder_lever(); 4];
    let n = lever_cones(contacts, origin, &mut levers)?;
    Ok(lever_cones_span(levers.get(..n).unwrap_or(&[])))
}

/// Section V-A on lever cones (1 to 4 of them, levers already scaled).
pub fn lever_cones_span(levers: &[LeverCone]) -> Span {
    match find_separating_direction(levers) {
        Some(certificate) => Span::DoesNotSpan { certificate },
        None => Span::Spans,
    }
}

/// A non-trivial torque set with what its candidates need.
#[derive(Clone, Copy)]
struct Wedge {
    lever: Vec3,
    faces: Option<[Vec3; 2]>,
}

fn find_separating_direction(levers: &[LeverCone]) -> Option<Vec3> {
    let admits = |v: Vec3| torque_admits(levers, v, KERNEL_SLACK);
    let accept = |v: Vec3| {
        if admits(v) {
            finalize(v, admits)
        } else {
            None
        }
    };
    let mut wedges: BoundedVec<Wedge, 4> = BoundedVec::new();
    let mut plane_lever = None;
    for lc in levers {
        let set = TorqueSet::of(lc);
        match set {
            TorqueSet::Zero => continue,
            TorqueSet::Plane => plane_lever = plane_lever.or(Some(lc.lever)),
            _ => {}
        }
        // At most four levers, so the push cannot fail.
        let _ = wedges.push(Wedge {
            lever: lc.lever,
            faces: set.faces(),
        });
    }
    if wedges.is_empty() {
        // Every set is {0}: any direction separates.
        return accept(Vec3::new(0.0, 0.0, 1.0));
    }
    // A whole-plane set confines every separating direction to its lever.
    if let Some(r) = plane_lever {
        return accept(r).or_else(|| accept(-r));
    }
    // Wedge edges.
    for w in &wedges {
        if let Some(v) = accept(w.lever).or_else(|| accept(-w.lever)) {
            return Some(v);
        }
    }
    // Intersections of two wedge faces.
    for (i, wi) in wedges.iter().enumerate() {
        for wj in wedges.iter().skip(i + 1) {
            if let Some(v) = face_intersections(wi, wj, &accept) {
                return Some(v);
            }
        }
    }
    None
}

/// The four rays where a face of `a`'s wedge meets a face of `b`'s. The sign
/// puts the ray on `a`'s face (the side of `a`'s other face); when that side
/// cannot be told (rays, half-planes) both signs are tried.
#[inline]
fn face_intersections(
    a: &Wedge,
    b: &Wedge,
    accept: &impl Fn(Vec3) -> Option<Vec3>,
) -> Option<Vec3> {
    let (fa, fb) = match (a.faces, b.faces) {
        (Some(fa), Some(fb)) => (fa, fb),
        _ => return None,
    };
    for (k, face_a) in fa.iter().enumerate() {
        let other_a = if k == 0 { fa[1] } else { fa[0] };
        for face_b in &fb {
            let w = face_a.cross(*face_b);
            let side = w.dot(other_a);
            let ambiguous = side * side <= 1e-8 * w.norm_squared() * other_a.norm_squared();
            let oriented = if side >= 0.0 { w } else { -w };
            let found = if ambiguous {
                accept(w).or_else(|| accept(-w))
            } else {
                accept(oriented)
            };
            if found.is_some() {
                return found;
            }
        }
    }
    None
}
