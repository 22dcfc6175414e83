//! An f64 check of certificates written from the published contract, not
//! from the kernel's code: for unit normal `n̂` and `sin θ = mu/√(1+mu²)`,
//! - force certificate `v`: `v·n̂ >= |v| sin θ − 1e-5·|v|` for every contact;
//! - torque certificate `v` about `o`, lever `r = p − o`, `u = v × r`:
//!   `u·n̂ >= |u| sin θ − 1e-5·|v|·|r|` for every contact.
//!
//! Differences and products of f32 values are exact in f64; what rounding
//! remains (sums, square roots, ~1e-16 relative) is far below the slack.

use graspspan::{Contact, Vec3};

/// The published relative slack.
const SLACK: f64 = 1e-5;

type V = [f64; 3];

fn wide(v: Vec3) -> V {
    [f64::from(v.x), f64::from(v.y), f64::from(v.z)]
}

fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: V) -> f64 {
    libm::sqrt(dot(a, a))
}

/// Unit normal and `sin θ` of a contact.
fn cone(c: &Contact) -> (V, f64) {
    let n = wide(c.normal);
    let len = norm(n);
    let mu = f64::from(c.mu);
    (
        [n[0] / len, n[1] / len, n[2] / len],
        mu / libm::sqrt(1.0 + mu * mu),
    )
}

/// Does `v` separate the friction cones of `contacts`?
pub fn force_certificate_holds(contacts: &[Contact], v: Vec3) -> bool {
    let v = wide(v);
    let v_norm = norm(v);
    v_norm > 0.0
        && contacts.iter().all(|c| {
            let (n, s) = cone(c);
            dot(v, n) >= v_norm * s - SLACK * v_norm
        })
}

/// Does `v` separate the torque sets of `contacts` about `origin`?
pub fn torque_certificate_holds(contacts: &[Contact], origin: Vec3, v: Vec3) -> bool {
    let v = wide(v);
    let v_norm = norm(v);
    let o = wide(origin);
    v_norm > 0.0
        && contacts.iter().all(|c| {
            let p = wide(c.position);
            let r = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
            let u = cross(v, r);
            let (n, s) = cone(c);
            dot(u, n) >= norm(u) * s - SLACK * v_norm * norm(r)
        })
}

/// Does the wrench certificate `(force, torque)` about `origin` separate
/// every contact's wrench cone? For every force `f` of cone `i`,
/// `force·f + torque·(r_i × f) = f·g_i` with `g_i = force + torque × r_i`
/// and `r_i = p_i − origin`, so `g_i` must lie in the dual cone:
/// `g_i·n̂ >= |g_i| sin θ − 1e-5·(|force| + |torque|·|r_i|)`.
pub fn wrench_certificate_holds(
    contacts: &[Contact],
    force: Vec3,
    torque: Vec3,
    origin: Vec3,
) -> bool {
    let (f, t, o) = (wide(force), wide(torque), wide(origin));
    let scale = norm(f) + norm(t);
    scale > 0.0
        && contacts.iter().all(|c| {
            let p = wide(c.position);
            let r = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
            let tr = cross(t, r);
            let g = [f[0] + tr[0], f[1] + tr[1], f[2] + tr[2]];
            let (n, s) = cone(c);
            dot(g, n) >= norm(g) * s - SLACK * (norm(f) + norm(t) * norm(r))
        })
}
