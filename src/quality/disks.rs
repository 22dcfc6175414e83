//! The contact wrench disks of the Ferrari–Canny measure (Ferrari & Canny,
//! "Planning optimal grasps", ICRA 1992): for contact `i` with unit inward
//! normal `n̂_i` and friction `mu_i`, the wrenches of unit normal force
//! about the reference point `c` with torque scale `L`,
//! `D_i = {(f, r_i × f) : f = n̂_i + t, t ⊥ n̂_i, |t| <= mu_i}`,
//! `r_i = (p_i − c)/L`.
//!
//! For `u = (a, b)`, `u·(f, r × f) = f·g` with `g = a + b × r`, so the
//! support function is analytic:
//! `h_{D_i}(u) = g·n̂_i + mu_i·|g − (g·n̂_i) n̂_i|`, attained at
//! `f = n̂_i + mu_i·ĝ_⊥`. [`Disks::upper_bound`] rounds it upward;
//! [`Disks::farthest`] returns the f64 support point, which lies within
//! [`Disks::vertex_error`] of the exact disk.

use super::round::{self, Point, MARGIN};
use crate::closure::space::{SupportMap, Vec6};
use crate::contact::Grasp;
use crate::math::Vec3;

/// One disk in f64.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Disk {
    /// Unit inward normal.
    normal: [f64; 3],
    /// Friction coefficient (the disk's radius).
    mu: f64,
    /// `(p − c)/L`.
    lever: [f64; 3],
    /// `Σ|lever_k|`, for rounding bounds.
    lever_l1: f64,
}

/// The four disks of a grasp.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Disks {
    disks: [Disk; 4],
    /// Every point [`Disks::farthest`] or [`Disks::project`] returns is
    /// within this distance of a point of the exact disks.
    pub(crate) vertex_error: f64,
}

#[inline]
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline]
fn dot3(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
fn axpy(s: f64, x: [f64; 3], y: [f64; 3]) -> [f64; 3] {
    [s * x[0] + y[0], s * x[1] + y[1], s * x[2] + y[2]]
}

#[inline]
fn norm3(a: [f64; 3]) -> f64 {
    round::sqrt(dot3(a, a))
}

impl Disk {
    /// `g = a + b × r` for `u = (a, b)`.
    #[inline]
    fn force_direction(&self, u: &Point) -> [f64; 3] {
        let b = [u[3], u[4], u[5]];
        axpy(1.0, [u[0], u[1], u[2]], cross(b, self.lever))
    }

    /// The tangential part of `g`, projected twice (the first projection of
    /// a `g` nearly along `n̂` is rounding noise with a normal component as
    /// large as itself).
    #[inline]
    fn tangential(&self, g: [f64; 3]) -> [f64; 3] {
        let once = axpy(-dot3(g, self.normal), self.normal, g);
        axpy(-dot3(once, self.normal), self.normal, once)
    }

    /// The wrench of force `f`.
    #[inline]
    fn wrench(&self, f: [f64; 3]) -> Point {
        let t = cross(self.lever, f);
        [f[0], f[1], f[2], t[0], t[1], t[2]]
    }

    /// `h_D(u)` as computed, the support point, and the magnitude
    /// `(|a|_1 + |b|_1·|r|_1)·(1 + mu)` its rounding is relative to.
    #[inline]
    fn support(&self, u: &Point) -> (f64, Point, f64) {
        let g = self.force_direction(u);
        let along = dot3(g, self.normal);
        let t = self.tangential(g);
        let t_norm = norm3(t);
        let g_norm = norm3(g);
        let a1 = u[0].abs() + u[1].abs() + u[2].abs();
        let b1 = u[3].abs() + u[4].abs() + u[5].abs();
        let size = (a1 + b1 * self.lever_l1) * (1.0 + self.mu);
        // A tangential part below 1e-9|g| moves the value by less than
        // that: the centre is then a valid (and near-optimal) point.
        let f = if t_norm > 1e-9 * g_norm {
            axpy(self.mu / t_norm, t, self.normal)
        } else {
            self.normal
        };
        (along + self.mu * t_norm, self.wrench(f), size)
    }
}

impl Disks {
    /// The disks of a validated grasp about `center` with torque scale
    /// `torque_scale` (> 0, finite).
    pub(crate) fn new(grasp: &Grasp, center: Vec3, torque_scale: f32) -> Disks {
        let c = center.to_f64();
        let inv_l = 1.0 / f64::from(torque_scale);
        let mut worst = 0.0f64;
        let disks = grasp.contacts.map(|contact| {
            let raw = contact.normal.to_f64();
            let normal = {
                let n = norm3(raw);
                [raw[0] / n, raw[1] / n, raw[2] / n]
            };
            let p = contact.position.to_f64();
            let lever = [
                (p[0] - c[0]) * inv_l,
                (p[1] - c[1]) * inv_l,
                (p[2] - c[2]) * inv_l,
            ];
            let mu = f64::from(contact.mu);
            let lever_l1 = lever[0].abs() + lever[1].abs() + lever[2].abs();
            worst = worst.max((1.0 + mu) * (1.0 + lever_l1));
            Disk {
                normal,
                mu,
                lever,
                lever_l1,
            }
        });
        Disks {
            disks,
            vertex_error: MARGIN * worst,
        }
    }

    /// The support point of the union of the disks in direction `u` (a
    /// point of some disk maximising `u·w`), in f64.
    pub(crate) fn farthest(&self, u: &Point) -> Point {
        self.support(u).1
    }

    /// The support point of [`Disks::farthest`] with the computed `h_W(u)`.
    pub(crate) fn support(&self, u: &Point) -> (f64, Point) {
        let mut best = (f64::NEG_INFINITY, [0.0; 6]);
        for d in &self.disks {
            let (value, point, _) = d.support(u);
            if value > best.0 || best.0.is_nan() {
                best = (value, point);
            }
        }
        best
    }

    /// A certified upper bound of `h_W(u)/|u|` (so of ε) for `u ≠ 0`:
    /// each disk's computed support value raised by [`MARGIN`] times its
    /// magnitude, divided by `|u|` lowered by [`MARGIN`]. NaN or infinity
    /// for a zero or non-finite `u` (never a false bound).
    pub(crate) fn upper_bound(&self, u: &Point) -> f64 {
        self.bound_and_point(u).0
    }

    /// [`Disks::upper_bound`] and, from the same pass, the support point
    /// of [`Disks::farthest`].
    pub(crate) fn bound_and_point(&self, u: &Point) -> (f64, Point) {
        let mut h = f64::NEG_INFINITY;
        let mut best = (f64::NEG_INFINITY, [0.0; 6]);
        for d in &self.disks {
            let (value, point, size) = d.support(u);
            let up = value + MARGIN * size;
            if up > h || up.is_nan() {
                h = up;
            }
            if value > best.0 || best.0.is_nan() {
                best = (value, point);
            }
        }
        let length = round::norm(u) * (1.0 - MARGIN);
        let bound = if !(length > 0.0) || !h.is_finite() {
            f64::INFINITY
        } else if h >= 0.0 {
            h / length
        } else {
            h / (round::norm(u) * (1.0 + MARGIN))
        };
        (bound, best.1)
    }

    /// The point of the disks nearest an f32 wrench produced by
    /// [`StartDisks`]: the disk whose torque matches best, the force's
    /// normal part reset to 1 and its tangential part clamped to `mu`.
    pub(crate) fn project(&self, w: &Vec6) -> Point {
        let f = [f64::from(w[0]), f64::from(w[1]), f64::from(w[2])];
        let tau = [f64::from(w[3]), f64::from(w[4]), f64::from(w[5])];
        let mut best = (f64::INFINITY, [0.0; 6]);
        for d in &self.disks {
            let t = d.tangential(f);
            let t_norm = norm3(t);
            let scale = if t_norm > d.mu { d.mu / t_norm } else { 1.0 };
            let force = axpy(scale, t, d.normal);
            let point = d.wrench(force);
            let miss = cross(d.lever, f);
            let torque_miss = [miss[0] - tau[0], miss[1] - tau[1], miss[2] - tau[2]];
            let along = dot3(f, d.normal) - 1.0;
            let distance = dot3(torque_miss, torque_miss) + along * along;
            if distance < best.0 {
                best = (distance, point);
            }
        }
        best.1
    }

    /// The point of disk `contact` for the force `force` of that contact's
    /// friction cone scaled to unit normal part: `n̂ + t` with `t` the
    /// tangential part of `force/(force·n̂)`, shortened to `mu` should
    /// rounding put it outside; `None` for a contact index out of range or
    /// a force without a positive normal part.
    pub(crate) fn unit_normal_point(&self, contact: usize, force: &Vec3) -> Option<Point> {
        let d = self.disks.get(contact)?;
        let f = force.to_f64();
        let along = dot3(f, d.normal);
        if !(along > 0.0 && along.is_finite()) {
            return None;
        }
        let t = d.tangential([f[0] / along, f[1] / along, f[2] / along]);
        let t_norm = norm3(t);
        let scale = if t_norm > d.mu { d.mu / t_norm } else { 1.0 };
        Some(d.wrench(axpy(scale, t, d.normal)))
    }

    /// The f32 support map of the same disks, for the complete test's
    /// engine to find a starting simplex with.
    pub(crate) fn start_disks(&self) -> StartDisks {
        StartDisks {
            disks: self.disks.map(|d| StartDisk {
                normal: Vec3::new(d.normal[0] as f32, d.normal[1] as f32, d.normal[2] as f32),
                mu: d.mu as f32,
                lever: Vec3::new(d.lever[0] as f32, d.lever[1] as f32, d.lever[2] as f32),
            }),
        }
    }
}

/// One disk in f32.
#[derive(Clone, Copy, Debug)]
struct StartDisk {
    normal: Vec3,
    mu: f32,
    lever: Vec3,
}

/// The disks in f32 as a [`SupportMap`] (lowest points, the complete
/// test's convention).
#[derive(Clone, Copy, Debug)]
pub(crate) struct StartDisks {
    disks: [StartDisk; 4],
}

impl StartDisk {
    fn wrench(&self, f: Vec3) -> Vec6 {
        let t = self.lever.cross(f);
        [f.x, f.y, f.z, t.x, t.y, t.z]
    }
}

impl SupportMap for StartDisks {
    fn lowest_point(&self, x: &Vec6) -> Vec6 {
        let mut best = ([0.0f32; 6], f32::INFINITY);
        for d in &self.disks {
            let g = Vec3::new(x[0], x[1], x[2]) + Vec3::new(x[3], x[4], x[5]).cross(d.lever);
            let once = g - d.normal * g.dot(d.normal);
            let t = once - d.normal * once.dot(d.normal);
            let f = match t.normalized() {
                Some(t) if t.norm_squared() > 0.0 => d.normal - t * d.mu,
                _ => d.normal,
            };
            let w = d.wrench(f);
            let v = crate::closure::gjk::dot6(x, &w);
            if crate::closure::gjk::lower_or_nan(v, best.1) {
                best = (w, v);
            }
        }
        best.0
    }

    fn start_point(&self) -> Vec6 {
        self.disks[0].wrench(self.disks[0].normal)
    }
}
