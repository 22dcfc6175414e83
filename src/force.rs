//! Section IV: do friction cones positively span the force space R^3?
//!
//! By Lemma 3.2 and duality, cones `F_i` (axis `n̂_i`, half-angle `θ_i`) fail
//! to span exactly when their dual cones — caps of angular radius
//! `90° − θ_i` about `n̂_i` — share a direction `v`, and that `v` is the
//! certificate. The kernel therefore answers the paper's questions in their
//! dual form, which yields the certificate directly:
//!
//! - Lemma 4.2 (two cones): the caps meet iff `angle(n̂_1, n̂_2) <= π − θ_1 −
//!   θ_2`, i.e. iff `−F_2` misses the interior of `F_1`. Used as a fast
//!   "spans" proof for every pair before any search.
//! - IV-A/IV-B/IV-C (one, two, three cones as the base of the next one): the
//!   deepest common point of the caps, `max_{|v|=1} min_i (v·n̂_i − sin θ_i)`,
//!   is fixed by at most three active caps: a single axis `n̂_i` (IV-A), the
//!   equal-margin point on the arc between two axes (the midline of the
//!   paper's "racetrack", IV-B), or the equal-margin point of three axes
//!   (the pyramid of the three axes, IV-C). Every such candidate is built and
//!   verified; a robust "does not span" has a strictly positive margin, so
//!   its deepest point is among them.
//! - Frictionless contacts (rays) can leave only weak separation (margin 0)
//!   where the span of the others is flat — the case where the paper's
//!   incremental Lemma 4.1 order misses sets; the planes through two axes,
//!   `±n̂_i × n̂_j`, are added as candidates for it.
//!
//! At most 1 + 4 + 6 + 4 + 12 candidates, each verified with the kernel
//! margin: constant time, no trigonometry, no loop without a bound.

use crate::certificate::{kernel_force_admits, Span, KERNEL_SLACK};
use crate::cone::{cones_of, FourCones, FrictionCone};
use crate::contact::Contact;
use crate::error::Error;
use crate::math::lanes::{mask, shuffled, Lanes};
use crate::math::{scalar, Vec3};

/// Do the friction cones of 1 to 4 contacts positively span R^3?
///
/// ```
/// use graspspan::{forces_span, Contact, Vec3};
/// let c = |n: Vec3| Contact::new(Vec3::ZERO, n, 0.3);
/// // Four normals along the directions of a regular tetrahedron span:
/// let t = [Vec3::new(1.0, 1.0, 1.0), Vec3::new(1.0, -1.0, -1.0),
///          Vec3::new(-1.0, 1.0, -1.0), Vec3::new(-1.0, -1.0, 1.0)];
/// assert!(forces_span(&[c(t[0]), c(t[1]), c(t[2]), c(t[3])])?.spans());
/// // Three normals in one half-space do not; the certificate separates them:
/// let r = forces_span(&[c(t[0]), c(t[1]), c(t[2])])?;
/// assert!(!r.spans());
/// # Ok::<(), graspspan::Error>(())
/// ```
pub fn forces_span(contacts: &[Contact]) -> Result<Span, Error> {
    let (cones, n) = cones_of(contacts)?;
    Ok(cones_span(cones.get(..n).unwrap_or(&[])))
}

/// Section IV on validated cones (1 to 4 of them).
pub fn cones_span(cones: &[FrictionCone]) -> Span {
    if spans_quickly(cones) {
        return Span::Spans;
    }
    search(cones)
}

/// The cheap sufficient conditions for spanning: Lemma 4.2 on every pair,
/// Lemma 3.1 on the four axes, then on four boundary rays turned away from
/// the axes' mean.
#[inline]
pub(crate) fn spans_quickly(cones: &[FrictionCone]) -> bool {
    some_pair_spans(cones) || axes_span(cones) || outer_rays_span(cones)
}

/// [`spans_quickly`] on four cones, also given in lanes: Lemma 4.2 on the
/// six pairs in two four-lane passes (each pair formed with the one-pair
/// code's operations, so the same verdict), then the rest as there.
#[inline]
pub(crate) fn spans_quickly_four(cones: &[FrictionCone; 4], four: &FourCones) -> bool {
    some_pair_spans_four(four) || axes_span(cones) || outer_rays_span(cones)
}

/// Lemma 4.2 on the pairs `(0,1), (0,2), (0,3), (1,2)` and then `(1,3),
/// (2,3)` (twice), one per lane: `n̂_i·n̂_j < −(cos θ_i cos θ_j − sin θ_i
/// sin θ_j)`.
#[inline(always)]
fn some_pair_spans_four(four: &FourCones) -> bool {
    // `shufps` selectors: [0, 0, 0, 1] with [1, 2, 3, 2]; [1, 2, 1, 2]
    // with [3, 3, 3, 3].
    const A: i32 = 0b01_00_00_00;
    const B: i32 = 0b10_11_10_01;
    const C: i32 = 0b10_01_10_01;
    const D: i32 = 0b11_11_11_11;
    pairs_span::<A, B>(four) || pairs_span::<C, D>(four)
}

/// Lemma 4.2 on the pairs of cones `(I, J)` of each lane (`shufps`
/// selectors of the cones' lanes).
#[inline(always)]
fn pairs_span<const I: i32, const J: i32>(four: &FourCones) -> bool {
    let (sin, cos) = (&four.sin_half_angle, &four.cos_half_angle);
    let d = four.axis.shuffled::<I>().dot(&four.axis.shuffled::<J>());
    let (si, sj) = (shuffled::<I>(sin), shuffled::<J>(sin));
    let (ci, cj) = (shuffled::<I>(cos), shuffled::<J>(cos));
    let mut spans = 0;
    for l in 0..4 {
        let at = |a: &Lanes<4>| a.get(l).copied().unwrap_or(0.0);
        let cos_sum = at(&ci) * at(&cj) - at(&si) * at(&sj);
        spans |= mask(at(&d) < -cos_sum);
    }
    spans != 0
}

/// Lemma 3.1 on one boundary ray of each cone: the ray of cone `i` farthest
/// from the mean axis direction `c`, `cos θ_i·n̂_i − sin θ_i·ŵ_i` with `ŵ_i`
/// the unit component of `c` orthogonal to `n̂_i`. When the axes fall short
/// of spanning only because they lean toward one side, these rays (which
/// lie in the cones) often span; the margin of [`axes_span`] keeps rounding
/// (a few ulp on unit rays) from deciding.
#[inline]
fn outer_rays_span(cones: &[FrictionCone]) -> bool {
    let [a, b, c, d] = match cones {
        [a, b, c, d] => [a, b, c, d],
        _ => return false,
    };
    let mean = a.axis + b.axis + c.axis + d.axis;
    let ray = |cone: &FrictionCone| {
        let side = mean - cone.axis * mean.dot(cone.axis);
        let side = side.normalized()?;
        Some(cone.axis * cone.cos_half_angle - side * cone.sin_half_angle)
    };
    match (ray(a), ray(b), ray(c), ray(d)) {
        (Some(a), Some(b), Some(c), Some(d)) => four_span([a, b, c, d]),
        _ => false,
    }
}

/// The exhaustive search of the candidate deepest points (module docs):
/// "spans" when none verifies.
pub(crate) fn search(cones: &[FrictionCone]) -> Span {
    match find_separating_direction(cones) {
        Some(certificate) => Span::DoesNotSpan { certificate },
        None => Span::Spans,
    }
}

/// Lemma 4.2 for every pair: `n̂_i·n̂_j < −cos(θ_i + θ_j)` proves the pair —
/// hence the whole set — spans.
#[inline]
fn some_pair_spans(cones: &[FrictionCone]) -> bool {
    for (i, a) in cones.iter().enumerate() {
        for b in cones.iter().skip(i + 1) {
            let cos_sum = a.cos_half_angle * b.cos_half_angle - a.sin_half_angle * b.sin_half_angle;
            if a.axis.dot(b.axis) < -cos_sum {
                return true;
            }
        }
    }
    false
}

/// Lemma 3.1 on the four axes themselves: they positively span R^3 when the
/// four signed volumes of the Cramer identity `Σ d_i n̂_i = 0` share a strict
/// sign; the cones contain their axes, so they span too. The threshold keeps
/// rounding (below 1e-6 for unit axes) from deciding.
#[inline]
fn axes_span(cones: &[FrictionCone]) -> bool {
    match cones {
        [a, b, c, d] => four_span([a.axis, b.axis, c.axis, d.axis]),
        _ => false,
    }
}

/// Lemma 3.1 on four unit vectors: the four signed volumes of the Cramer
/// identity share a strict sign, beyond a threshold that rounding (below
/// 1e-6 for unit vectors) cannot reach.
#[inline]
fn four_span([a, b, c, d]: [Vec3; 4]) -> bool {
    const MARGIN: f32 = 1e-5;
    let bc = b.cross(c);
    let d1 = d.dot(bc); // det(b, c, d)
    let d4 = -a.dot(bc); // −det(a, b, c)
    let ad = a.cross(d);
    let d2 = c.dot(ad); // −det(a, c, d)
    let d3 = -b.dot(ad); // det(a, b, d)
    (d1 > MARGIN && d2 > MARGIN && d3 > MARGIN && d4 > MARGIN)
        || (d1 < -MARGIN && d2 < -MARGIN && d3 < -MARGIN && d4 < -MARGIN)
}

/// Relative tolerance of the cheap screen every candidate passes before its
/// verification: looser than the kernel margin, so it never hides a candidate
/// that verification would accept.
const SCREEN: f32 = 4.0 * KERNEL_SLACK;

/// Below this `sin θ` a cone counts as (nearly) frictionless, and the weak
/// candidates of the module docs are tried.
const NEARLY_FRICTIONLESS: f32 = 1e-3;

/// Searches the candidate deepest points (module docs); the first one that
/// verifies is returned. Every candidate is a unit vector by construction, so
/// the cheap screen needs no square root; the value verified is the value
/// returned.
fn find_separating_direction(cones: &[FrictionCone]) -> Option<Vec3> {
    let accept = |unit: Vec3| {
        let screened = cones
            .iter()
            .all(|c| unit.dot(c.axis) >= c.sin_half_angle - SCREEN);
        (screened && kernel_force_admits(cones, unit)).then_some(unit)
    };
    // The sum of the axes: the deepest point of symmetric sets, and the most
    // common certificate of random ones.
    let sum = cones.iter().fold(Vec3::ZERO, |acc, c| acc + c.axis);
    if let Some(v) = sum.normalized().and_then(accept) {
        return Some(v);
    }
    // IV-A: one active cap.
    if let Some(v) = cones.iter().find_map(|c| accept(c.axis)) {
        return Some(v);
    }
    // IV-B: two active caps.
    for (i, a) in cones.iter().enumerate() {
        for b in cones.iter().skip(i + 1) {
            if let Some(v) = two_cap_point(a, b).and_then(accept) {
                return Some(v);
            }
        }
    }
    // IV-C: three active caps.
    for triple in TRIPLES {
        if let Some(v) = pick_three(cones, triple)
            .and_then(|three| three_cap_point(&three))
            .and_then(accept)
        {
            return Some(v);
        }
    }
    // Weak separation by a plane through two axes: only reachable with
    // (nearly) frictionless contacts, where the deepest margin can be zero.
    if cones
        .iter()
        .all(|c| c.sin_half_angle >= NEARLY_FRICTIONLESS)
    {
        return None;
    }
    for (i, a) in cones.iter().enumerate() {
        for b in cones.iter().skip(i + 1) {
            let w = a.axis.cross(b.axis).normalized();
            if let Some(v) = w
                .and_then(accept)
                .or_else(|| w.map(|w| -w).and_then(accept))
            {
                return Some(v);
            }
        }
    }
    None
}

/// The index triples of four sets (any triple of three sets is `[0, 1, 2]`).
const TRIPLES: [[usize; 3]; 4] = [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]];

/// The cones named by `triple`, if all three exist.
#[inline]
fn pick_three(cones: &[FrictionCone], triple: [usize; 3]) -> Option<[FrictionCone; 3]> {
    Some([
        *cones.get(triple[0])?,
        *cones.get(triple[1])?,
        *cones.get(triple[2])?,
    ])
}

/// The unit point on the great circle through `n̂_a`, `n̂_b`, toward their
/// bisector, where both caps have the same margin
/// `t = v·n̂_a − sin θ_a = v·n̂_b − sin θ_b`; `None` when there is no such
/// point or its margin is negative (it then violates its own caps).
#[inline]
fn two_cap_point(a: &FrictionCone, b: &FrictionCone) -> Option<Vec3> {
    let cos_ab = a.axis.dot(b.axis);
    let diff_norm = scalar::sqrt(2.0 - 2.0 * cos_ab);
    let bisector_norm = scalar::sqrt(2.0 + 2.0 * cos_ab);
    if !(diff_norm > 1e-6) || !(bisector_norm > 1e-6) {
        return None; // coincident or opposite axes: covered by other candidates
    }
    let sin_phi = (a.sin_half_angle - b.sin_half_angle) / diff_norm;
    let cos_phi_sq = 1.0 - sin_phi * sin_phi;
    if !(cos_phi_sq >= 0.0) {
        return None;
    }
    let cos_phi = scalar::sqrt(cos_phi_sq);
    // v·n̂_a = (cos φ |n̂_a + n̂_b| + sin φ |n̂_a − n̂_b|) / 2
    let margin = 0.5 * (cos_phi * bisector_norm + sin_phi * diff_norm) - a.sin_half_angle;
    if !(margin >= -SCREEN) {
        return None;
    }
    let bisector = (a.axis + b.axis) * (cos_phi / bisector_norm);
    Some(bisector + (a.axis - b.axis) * (sin_phi / diff_norm))
}

/// The unit point with equal margin `t` on three caps, the larger of the two
/// roots: `v = N⁻¹(s + t·1)`, `|v| = 1`, with `N⁻¹` written through the
/// cross products of the axes; `None` for coplanar axes or a negative margin.
#[inline]
fn three_cap_point(c: &[FrictionCone; 3]) -> Option<Vec3> {
    let c23 = c[1].axis.cross(c[2].axis);
    let c31 = c[2].axis.cross(c[0].axis);
    let c12 = c[0].axis.cross(c[1].axis);
    let det = c[0].axis.dot(c23);
    if !(det.abs() > 1e-6) {
        return None; // coplanar axes: the weak candidates cover this
    }
    let a = c23 * c[0].sin_half_angle + c31 * c[1].sin_half_angle + c12 * c[2].sin_half_angle;
    let b = c23 + c31 + c12;
    // |a + t b|² = det²
    let bb = b.norm_squared();
    let ab = a.dot(b);
    let cc = a.norm_squared() - det * det;
    let disc = ab * ab - bb * cc;
    if !(bb > 0.0) || !(disc >= 0.0) {
        return None;
    }
    let t = (-ab + scalar::sqrt(disc)) / bb;
    if !(t >= -SCREEN) {
        return None; // the equal-margin point violates its own caps
    }
    // |a + t b| = |det|, so dividing by det gives the unit point (and its sign).
    Some((a + b * t) * (1.0 / det))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// Lemma 4.2 in lanes decides as the one-pair loop, pair by pair
    /// formed alike, over cones of every width (wide ones make pairs span).
    #[test]
    fn pairs_in_lanes_decide_as_one_by_one() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(8);
        let (mut spans, mut not) = (0, 0);
        for _ in 0..50_000 {
            let cones: [FrictionCone; 4] = core::array::from_fn(|i| {
                let n = crate::math::vec3::random_in_cube(&mut rng);
                let mu = [0.0, 0.1, 0.18, 0.5, 1.0, 2.0][rng.gen_range(0..6)];
                FrictionCone::of_contact(&Contact::new(Vec3::ZERO, n, mu), i)
                    .unwrap_or(FrictionCone::PLACEHOLDER)
            });
            let one = some_pair_spans(&cones);
            assert_eq!(
                some_pair_spans_four(&FourCones::of(&cones)),
                one,
                "{cones:?}"
            );
            if one {
                spans += 1;
            } else {
                not += 1;
            }
        }
        assert!(spans > 5_000 && not > 5_000, "{spans} {not}");
    }
}
