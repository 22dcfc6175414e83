//! Certificates (Lemma 3.2): a "does not span" answer is proved by a
//! separating direction `v ≠ 0` with `v·x >= 0` for every vector `x` of every
//! set. For a friction cone `F` (unit axis `n̂`, half-angle `θ`) this is the
//! dual-cone condition `v·n̂ >= |v| sin θ`; for the torque set of `F` about an
//! origin `o`, with lever `r = p − o`, `v·(r × f) = f·(v × r)`, so the
//! condition is that `u = v × r` lies in the dual cone: `u·n̂ >= |u| sin θ`.
//!
//! Checks accept a relative slack, because many "no" answers are only weakly
//! separated (a whole-plane torque set, or two fans whose positive hull
//! contains a line) and their certificate must lie exactly in a plane or on a
//! line, which f32 cannot represent:
//! - force: `v·n̂ >= |v| sin θ − slack·|v|`;
//! - torque: `u·n̂ >= |u| sin θ − slack·|v|·|r|`.
//!
//! The published contract uses [`CERTIFICATE_SLACK`] = 1e-5 with products
//! formed exactly. The kernel itself verifies every certificate in f32 with
//! the much smaller [`KERNEL_SLACK`] before it answers; the f32 rounding of
//! one check is below [`KERNEL_ROUNDING`] (20 half-ulps of `|v|·|r|`), so
//! whatever the kernel accepts passes the exact check with slack
//! `KERNEL_SLACK + KERNEL_ROUNDING`, far inside the published one.
//!
//! What a rejection means: a certificate with relative slack `s` separates
//! the sets only up to moving each contact by about `s·|r|` (torque) or
//! turning each normal by about `s` (force). So the kernel answers "does not
//! span" exactly (outside the 1e-3 rad angle band of the exactness contract) *or* within the
//! magnitude band `KERNEL_SLACK + KERNEL_ROUNDING`: where an exact
//! certificate with that slack exists although the exact sets span.
//! VERIFICATION.md ("The magnitude band of rejections") measures this
//! contract.

use crate::cone::{cones_of, FrictionCone};
use crate::contact::Contact;
use crate::error::Error;
use crate::math::Vec3;

/// Relative slack of the published certificate check (see module docs).
pub const CERTIFICATE_SLACK: f32 = 1e-5;

/// Relative slack the kernel verifies its own certificates with (in f32,
/// before it rejects); with [`KERNEL_ROUNDING`] it is the width of the
/// magnitude band of its "does not span" answers (module docs).
///
/// Invariant: `KERNEL_SLACK + KERNEL_ROUNDING <= CERTIFICATE_SLACK` (5e-6 +
/// 1.2e-6 = 6.2e-6 against 1e-5), so every certificate the kernel accepts
/// passes the published check. The slack must also absorb the f32 rounding
/// of a rigid motion: a rotated, translated and f32-rounded exactly
/// collinear grasp is off its line by up to a few ulp of `|p|`, i.e. several
/// 1e-7 of `|r|` when the positions are far from the origin, and keeps its
/// "does not span" answer only if the slack covers that (tests/orderings.rs).
/// VERIFICATION.md ("The magnitude band of rejections") measures the answers
/// at this and smaller values.
pub const KERNEL_SLACK: f32 = 0.5 * CERTIFICATE_SLACK;

/// Bound on the rounding of the kernel's f32 certificate check, relative to
/// `|v|` (force) or `|v|·|r|` (torque): 20 half-ulps of a unit quantity
/// (`20·2^-24`). A certificate the kernel accepts passes the exact check
/// with slack `KERNEL_SLACK + KERNEL_ROUNDING`.
pub const KERNEL_ROUNDING: f32 = 1.2e-6;

/// A friction cone seen from a torque origin: the lever `r = p − o` (scaled
/// by an exact power of two so that its largest component is in `[1, 2)`,
/// which changes no answer since every per-contact condition is homogeneous
/// in its lever), its norm, and the cone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LeverCone {
    /// Scaled lever `r = (p − o)·2^k_i`.
    pub lever: Vec3,
    /// `|r|`.
    pub lever_norm: f32,
    /// The contact's friction cone.
    pub cone: FrictionCone,
}

/// Does `v` (with `|v| = v_norm`) lie in the dual of `cone`, with `slack`?
#[inline]
pub(crate) fn dual_cone_admits(cone: &FrictionCone, v: Vec3, v_norm: f32, slack: f32) -> bool {
    v.dot(cone.axis) >= (cone.sin_half_angle - slack) * v_norm
}

/// Does `v` separate every friction cone? (NaN anywhere answers false.)
#[inline]
pub(crate) fn force_admits(cones: &[FrictionCone], v: Vec3, slack: f32) -> bool {
    let v_norm = v.norm();
    if !(v_norm > 0.0) || !v_norm.is_finite() {
        return false;
    }
    cones.iter().all(|c| dual_cone_admits(c, v, v_norm, slack))
}

/// Does `v` separate the torque set of one lever cone?
#[inline]
pub(crate) fn torque_set_admits(lc: &LeverCone, v: Vec3, v_norm: f32, slack: f32) -> bool {
    let u = v.cross(lc.lever);
    // u·n̂ + slack|v||r| >= |u| sin θ, squared once both sides are known >= 0.
    let lhs = u.dot(lc.cone.axis) + slack * v_norm * lc.lever_norm;
    if !(lhs >= 0.0) {
        return false;
    }
    let s = lc.cone.sin_half_angle;
    lhs * lhs >= s * s * u.norm_squared()
}

/// Is `w` within `allowance` of the dual of `cone` (the cone of directions
/// at most `90° − θ` from `n̂`)? With `c = w·n̂` and `t = |w − c·n̂|`, the
/// distance is `t·sin θ − c·cos θ` when the nearest dual point is on the
/// boundary ray, `|w|` when it is the apex, and 0 inside.
///
/// The kernel asks this on top of the published check because the
/// published measure `|w| sin θ − w·n̂` is quadratic in the angle by which
/// `w` misses the dual when `θ` nears 90° (the dual is then a thin cone
/// about `n̂`): a direction 7e-4 rad off the dual of a mu = 1e30 contact
/// passes it with a "slack" of only 2.4e-7. The distance is
/// linear in that angle for every `θ`, so a certificate the kernel accepts
/// misses each dual by at most the kernel's slack, whatever the friction.
/// `w` and `allowance` are brought to one scale by an exact power of two.
pub(crate) fn dual_distance_admits(cone: &FrictionCone, w: Vec3, allowance: f32) -> bool {
    let scale = crate::math::scalar::pow2_scale_for(w.max_abs().max(allowance));
    let (w, allowance) = (w * scale, allowance * scale);
    let c = w.dot(cone.axis);
    let t = (w - cone.axis * c).norm();
    let (sin, cos) = (cone.sin_half_angle, cone.cos_half_angle);
    if c * sin + t * cos < 0.0 {
        // More than 90° past the dual's boundary: the apex is nearest.
        return w.norm() <= allowance;
    }
    t * sin - c * cos <= allowance
}

/// The kernel's own acceptance of a force certificate: the check with
/// [`KERNEL_SLACK`], and every dual cone within `KERNEL_SLACK·|v|` (see
/// [`dual_distance_admits`]).
#[inline]
pub(crate) fn kernel_force_admits(cones: &[FrictionCone], v: Vec3) -> bool {
    let allowance = KERNEL_SLACK * v.norm();
    force_admits(cones, v, KERNEL_SLACK)
        && cones.iter().all(|c| dual_distance_admits(c, v, allowance))
}

/// The kernel's own acceptance of a torque certificate: the check with
/// [`KERNEL_SLACK`], and every `u = v × r` within `KERNEL_SLACK·|v|·|r|` of
/// its dual cone (see [`dual_distance_admits`]).
#[inline]
pub(crate) fn kernel_torque_admits(levers: &[LeverCone], v: Vec3) -> bool {
    let v_norm = v.norm();
    torque_admits(levers, v, KERNEL_SLACK)
        && levers.iter().all(|lc| {
            let allowance = KERNEL_SLACK * v_norm * lc.lever_norm;
            dual_distance_admits(&lc.cone, v.cross(lc.lever), allowance)
        })
}

/// Does `v` separate the torque sets of every lever cone?
#[inline]
pub(crate) fn torque_admits(levers: &[LeverCone], v: Vec3, slack: f32) -> bool {
    let v_norm = v.norm();
    if !(v_norm > 0.0) || !v_norm.is_finite() {
        return false;
    }
    levers
        .iter()
        .all(|lc| torque_set_admits(lc, v, v_norm, slack))
}

/// Builds the lever cones of `contacts` about `origin`, all levers scaled by
/// one exact power of two. Returns how many were written.
pub(crate) fn lever_cones(
    contacts: &[Contact],
    origin: Vec3,
    out: &mut [LeverCone; 4],
) -> Result<usize, Error> {
    let (cones, n) = cones_of(contacts)?;
    let mut positions = [Vec3::ZERO; 4];
    for (slot, c) in positions.iter_mut().zip(contacts) {
        *slot = c.position;
    }
    levers_about(
        cones.get(..n).unwrap_or(&[]),
        positions.get(..n).unwrap_or(&[]),
        origin,
        out,
    )
}

/// The lever cones of validated cones at `positions` about `origin`.
pub(crate) fn levers_about(
    cones: &[FrictionCone],
    positions: &[Vec3],
    origin: Vec3,
    out: &mut [LeverCone; 4],
) -> Result<usize, Error> {
    if !origin.is_finite() {
        return Err(Error::NonFiniteOrigin);
    }
    let mut n = 0;
    for (i, ((slot, p), cone)) in out.iter_mut().zip(positions).zip(cones).enumerate() {
        // A difference of finite f32 values can overflow; halving both first
        // is exact and keeps the direction, which is all a lever carries.
        let r = match *p - origin {
            r if r.is_finite() => r,
            _ => *p * 0.5 - origin * 0.5,
        };
        if !r.is_finite() {
            return Err(Error::NonFinite { contact: i });
        }
        // Each lever is rescaled on its own by an exact power of two: every
        // per-contact condition is homogeneous in its lever, and unit-sized
        // levers keep the squares in the checks clear of underflow (a lever a
        // millionth of another's, or subnormal, would otherwise pass the
        // squared comparison vacuously).
        let lever = r.rescaled();
        *slot = LeverCone {
            lever,
            lever_norm: lever.norm(),
            cone: *cone,
        };
        n += 1;
    }
    Ok(n)
}

/// Checks a force certificate the way a user would: does `v` separate the
/// friction cones of `contacts` (with [`CERTIFICATE_SLACK`])?
///
/// ```
/// use graspspan::{verify_force_certificate, Contact, Vec3};
/// let c = Contact::new(Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0), 0.5);
/// assert_eq!(verify_force_certificate(&[c], Vec3::new(0.0, 0.0, 1.0)), Ok(true));
/// assert_eq!(verify_force_certificate(&[c], Vec3::new(1.0, 0.0, 0.0)), Ok(false));
/// ```
pub fn verify_force_certificate(contacts: &[Contact], v: Vec3) -> Result<bool, Error> {
    let (cones, n) = cones_of(contacts)?;
    let cones = cones.get(..n).unwrap_or(&[]);
    Ok(force_admits(cones, v.rescaled(), CERTIFICATE_SLACK))
}

/// Checks a torque certificate the way a user would: does `v` separate the
/// torque sets of `contacts` about `origin` (with [`CERTIFICATE_SLACK`])?
pub fn verify_torque_certificate(
    contacts: &[Contact],
    origin: Vec3,
    v: Vec3,
) -> Result<bool, Error> {
    let mut levers = [placeholder_lever(); 4];
    let n = lever_cones(contacts, origin, &mut levers)?;
    let levers = levers.get(..n).unwrap_or(&[]);
    Ok(torque_admits(levers, v.rescaled(), CERTIFICATE_SLACK))
}

/// Filler for fixed-size arrays before they are written.
pub(crate) const fn placeholder_lever() -> LeverCone {
    LeverCone {
        lever: Vec3::ZERO,
        lever_norm: 0.0,
        cone: FrictionCone::PLACEHOLDER,
    }
}

/// The answer of one positive-span test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Span {
    /// The sets positively span R^3 (or the kernel could not certify the
    /// contrary: the conservative answer).
    Spans,
    /// The sets do not positively span R^3; `certificate` is a unit
    /// separating direction (see the module docs for what it satisfies).
    DoesNotSpan {
        /// The separating direction.
        certificate: Vec3,
    },
}

impl Span {
    /// True for [`Span::Spans`].
    #[inline]
    pub fn spans(&self) -> bool {
        matches!(self, Span::Spans)
    }

    /// The certificate of a "does not span" answer.
    #[inline]
    pub fn certificate(&self) -> Option<Vec3> {
        match *self {
            Span::Spans => None,
            Span::DoesNotSpan { certificate } => Some(certificate),
        }
    }
}
