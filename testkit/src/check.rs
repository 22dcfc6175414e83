//! Certificate checks exactly as the published contract defines them (force,
//! torque and wrench certificates), in f64 from the f32 inputs: every product
//! of two f32 values is exact in f64, and the remaining roundings (~1e-16
//! relative) are far below the 1e-5 slack. Conditions are multiplied through by `|n|` so that the normal
//! is never divided.

use crate::oracle::{cross3, dot3, norm3, sub3, v64};
use graspspan::{Contact, Vec3};

/// The published relative slack.
pub const SLACK: f64 = 1e-5;

/// `sin(atan(mu))` in f64.
pub fn sin_half_angle(mu: f32) -> f64 {
    let mu = mu as f64;
    mu / (1.0 + mu * mu).sqrt()
}

/// The dual-cone condition every certificate check shares: `total` (the
/// certificate's norm) is positive and finite, and for every contact, with
/// `(g_i, scale_i) = g_and_scale(contact)`,
/// `g_i·n_i >= |n_i| (|g_i| sin θ_i − 1e-5 scale_i)`.
fn dual_cone_ok(
    contacts: &[Contact],
    total: f64,
    g_and_scale: impl Fn(&Contact) -> ([f64; 3], f64),
) -> bool {
    usable(total)
        && contacts.iter().all(|c| {
            let (g, scale) = g_and_scale(c);
            let n = v64(c.normal);
            dot3(g, n) >= norm3(n) * (norm3(g) * sin_half_angle(c.mu) - SLACK * scale)
        })
}

/// Force certificate: `v ≠ 0` and `v·n̂ >= |v| sin θ − 1e-5|v|` for every
/// contact.
pub fn force_certificate_ok(contacts: &[Contact], v: Vec3) -> bool {
    let v = v64(v);
    let vn = norm3(v);
    dual_cone_ok(contacts, vn, |_| (v, vn))
}

/// Torque certificate about `o`: `v ≠ 0` and, with `u = v × (p_i − o)`,
/// `u·n̂ >= |u| sin θ − 1e-5|v||p_i − o|` for every contact.
pub fn torque_certificate_ok(contacts: &[Contact], origin: Vec3, v: Vec3) -> bool {
    let v = v64(v);
    let vn = norm3(v);
    let o = v64(origin);
    dual_cone_ok(contacts, vn, |c| {
        let r = sub3(v64(c.position), o);
        (cross3(v, r), vn * norm3(r))
    })
}

/// Wrench certificate about `o`: `(force, torque) ≠ 0` and, with
/// `g_i = force + torque × (p_i − o)`,
/// `g_i·n̂ >= |g_i| sin θ_i − 1e-5(|force| + |torque||p_i − o|)`.
pub fn wrench_certificate_ok(
    contacts: &[Contact],
    origin: Vec3,
    force: Vec3,
    torque: Vec3,
) -> bool {
    let f = v64(force);
    let t = v64(torque);
    let (fnorm, tnorm) = (norm3(f), norm3(t));
    let o = v64(origin);
    dual_cone_ok(contacts, fnorm + tnorm, |c| {
        let r = sub3(v64(c.position), o);
        let tr = cross3(t, r);
        (
            [f[0] + tr[0], f[1] + tr[1], f[2] + tr[2]],
            fnorm + tnorm * norm3(r),
        )
    })
}

/// The largest relative violation of the dual-cone condition over the
/// contacts, for force-space directions `g_i` each measured against its own
/// `scale_i` (`|v|` for forces, `|v||r_i|` for torques, `|f| + |t||r_i|` for
/// wrenches): `max_i (|g_i| sin θ_i − g_i·n̂_i) / scale_i`. A certificate
/// passes the check with relative slack `s` exactly when this is `<= s` (up
/// to f64 rounding, ~1e-15); it is `<= 0` for a strict certificate. Contacts
/// with `scale_i = 0` impose nothing. `None` for a zero or non-finite
/// direction.
fn worst_violation(contacts: &[Contact], g_and_scale: impl Fn(&Contact) -> ([f64; 3], f64)) -> f64 {
    contacts
        .iter()
        .map(|c| {
            let (g, scale) = g_and_scale(c);
            let n = v64(c.normal);
            let n_hat = n.map(|x| x / norm3(n));
            if scale > 0.0 {
                (norm3(g) * sin_half_angle(c.mu) - dot3(g, n_hat)) / scale
            } else {
                f64::NEG_INFINITY
            }
        })
        .fold(f64::NEG_INFINITY, f64::max)
}

fn usable(norm: f64) -> bool {
    norm > 0.0 && norm.is_finite()
}

/// Relative violation of a force certificate (see [`worst_violation`]).
pub fn force_violation(contacts: &[Contact], v: [f64; 3]) -> Option<f64> {
    let vn = norm3(v);
    usable(vn).then(|| worst_violation(contacts, |_| (v, vn)))
}

/// Relative violation of a torque certificate about `origin`.
pub fn torque_violation(contacts: &[Contact], origin: [f64; 3], v: [f64; 3]) -> Option<f64> {
    let vn = norm3(v);
    usable(vn).then(|| {
        worst_violation(contacts, |c| {
            let r = sub3(v64(c.position), origin);
            (cross3(v, r), vn * norm3(r))
        })
    })
}

/// Relative violation of a wrench certificate `(force, torque)` about
/// `origin`: `g_i = force + torque × (p_i − origin)`.
pub fn wrench_violation(
    contacts: &[Contact],
    origin: [f64; 3],
    force: [f64; 3],
    torque: [f64; 3],
) -> Option<f64> {
    let (fnorm, tnorm) = (norm3(force), norm3(torque));
    usable(fnorm + tnorm).then(|| {
        worst_violation(contacts, |c| {
            let r = sub3(v64(c.position), origin);
            let tr = cross3(torque, r);
            let g = [force[0] + tr[0], force[1] + tr[1], force[2] + tr[2]];
            (g, fnorm + tnorm * norm3(r))
        })
    })
}
