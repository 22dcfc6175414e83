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
use crate::math::lanes::lanewise;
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
    /// The same disks, one a lane, for the support map.
    lanes: DiskLanes,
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
            lanes: DiskLanes::of(&disks),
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
        let s = self.lanes.supports(u);
        let mut best = (f64::NEG_INFINITY, 0usize);
        for (l, &value) in s.values.iter().enumerate() {
            if value > best.0 || best.0.is_nan() {
                best = (value, l);
            }
        }
        (best.0, s.point(best.1))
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
        let s = self.lanes.supports(u);
        let mut h = f64::NEG_INFINITY;
        let mut best = (f64::NEG_INFINITY, 0usize);
        for (l, (&value, &size)) in s.values.iter().zip(s.sizes.iter()).enumerate() {
            let up = value + MARGIN * size;
            if up > h || up.is_nan() {
                h = up;
            }
            if value > best.0 || best.0.is_nan() {
                best = (value, l);
            }
        }
        let best = (best.0, s.point(best.1));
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

/// Four f64 lanes, one disk each.
type Lanes4 = [f64; 4];

/// `f` of the lanes of `a`, `b` and `c`, lane by lane.
#[inline(always)]
fn zip3(a: &Lanes4, b: &Lanes4, c: &Lanes4, f: impl Fn(f64, f64, f64) -> f64) -> Lanes4 {
    let mut out = [0.0; 4];
    for (((o, &a), &b), &c) in out.iter_mut().zip(a).zip(b).zip(c) {
        *o = f(a, b, c);
    }
    out
}

/// Lane-wise `a·b + c` (the operations of [`axpy`] for one coordinate).
#[inline(always)]
fn fma_lanes(a: &Lanes4, b: &Lanes4, c: &Lanes4) -> Lanes4 {
    zip3(a, b, c, |a, b, c| a * b + c)
}

/// Lane-wise `a·b − c·d` (a component of [`cross`]).
#[inline(always)]
fn cross_term(a: &Lanes4, b: &Lanes4, c: &Lanes4, d: &Lanes4) -> Lanes4 {
    lanewise(
        &lanewise(a, b, |a, b| a * b),
        &lanewise(c, d, |c, d| c * d),
        |p, q| p - q,
    )
}

/// Lane-wise [`dot3`].
#[inline(always)]
fn dot_lanes([a0, a1, a2]: &[Lanes4; 3], [b0, b1, b2]: &[Lanes4; 3]) -> Lanes4 {
    let xy = lanewise(
        &lanewise(a0, b0, |a, b| a * b),
        &lanewise(a1, b1, |a, b| a * b),
        |p, q| p + q,
    );
    zip3(&xy, a2, b2, |s, a, b| s + a * b)
}

/// The four disks one a lane: normals, levers, `mu` and `Σ|lever_k|`.
#[derive(Clone, Copy, Debug)]
struct DiskLanes {
    normal: [Lanes4; 3],
    lever: [Lanes4; 3],
    mu: Lanes4,
    lever_l1: Lanes4,
}

/// [`DiskLanes::supports`]: values, forces, torques and rounding
/// magnitudes, one disk a lane.
struct Supports {
    values: Lanes4,
    force: [Lanes4; 3],
    torque: [Lanes4; 3],
    sizes: Lanes4,
}

impl Supports {
    /// The support point of lane `l`.
    fn point(&self, l: usize) -> Point {
        let at = |a: &Lanes4| a.get(l).copied().unwrap_or(0.0);
        let [f, t] = [&self.force, &self.torque];
        [
            at(&f[0]),
            at(&f[1]),
            at(&f[2]),
            at(&t[0]),
            at(&t[1]),
            at(&t[2]),
        ]
    }
}

impl DiskLanes {
    fn of(disks: &[Disk; 4]) -> DiskLanes {
        let lane = |f: &dyn Fn(&Disk) -> f64| disks.each_ref().map(f);
        DiskLanes {
            normal: [
                lane(&|d| d.normal[0]),
                lane(&|d| d.normal[1]),
                lane(&|d| d.normal[2]),
            ],
            lever: [
                lane(&|d| d.lever[0]),
                lane(&|d| d.lever[1]),
                lane(&|d| d.lever[2]),
            ],
            mu: lane(&|d| d.mu),
            lever_l1: lane(&|d| d.lever_l1),
        }
    }

    /// Each disk's `h_D(u)` as computed, its support point (force `n̂ + t`
    /// and torque `r × f`) and the magnitude `(|a|_1 + |b|_1·|r|_1)·(1 + mu)`
    /// the value's rounding is relative to, one disk a lane, in loops the
    /// compiler turns into vector instructions: `g = a + b × r`, its
    /// tangential part projected twice (the first projection of a `g`
    /// nearly along `n̂` is rounding noise with a normal component as large
    /// as itself), and `f = n̂ + mu·t/|t|`; a tangential part below
    /// `1e-9|g|` moves the value by less than that, and the centre `n̂` is
    /// then a valid (and near-optimal) point.
    #[inline]
    fn supports(&self, u: &Point) -> Supports {
        let [u0, u1, u2, u3, u4, u5] = *u;
        let (n, r) = (&self.normal, &self.lever);
        let [b0, b1, b2] = [[u3; 4], [u4; 4], [u5; 4]];
        // g = 1·a + b × r.
        let g = [
            cross_term(&b1, &r[2], &b2, &r[1]).map(|c| u0 + c),
            cross_term(&b2, &r[0], &b0, &r[2]).map(|c| u1 + c),
            cross_term(&b0, &r[1], &b1, &r[0]).map(|c| u2 + c),
        ];
        let along = dot_lanes(&g, n);
        let minus_along = along.map(|a| -a);
        let once: [Lanes4; 3] = core::array::from_fn(|k| {
            let (nk, gk) = (n.get(k).unwrap_or(&[0.0; 4]), g.get(k).unwrap_or(&[0.0; 4]));
            fma_lanes(&minus_along, nk, gk)
        });
        let minus_once = dot_lanes(&once, n).map(|a| -a);
        let t: [Lanes4; 3] = core::array::from_fn(|k| {
            let (nk, ok) = (
                n.get(k).unwrap_or(&[0.0; 4]),
                once.get(k).unwrap_or(&[0.0; 4]),
            );
            fma_lanes(&minus_once, nk, ok)
        });
        let t_norm = dot_lanes(&t, &t).map(round::sqrt);
        let g_norm = dot_lanes(&g, &g).map(round::sqrt);
        let a1 = u0.abs() + u1.abs() + u2.abs();
        let b1 = u3.abs() + u4.abs() + u5.abs();
        let sizes = lanewise(&self.lever_l1, &self.mu, |l1, mu| {
            (a1 + b1 * l1) * (1.0 + mu)
        });
        let scale = lanewise(&self.mu, &t_norm, |mu, t| mu / t);
        // 1 where the support point leaves the centre.
        let off_centre = lanewise(&t_norm, &g_norm, |t, g| f64::from(u8::from(t > 1e-9 * g)));
        let force: [Lanes4; 3] = core::array::from_fn(|k| {
            let (nk, tk) = (n.get(k).unwrap_or(&[0.0; 4]), t.get(k).unwrap_or(&[0.0; 4]));
            let moved = fma_lanes(&scale, tk, nk);
            zip3(
                &off_centre,
                &moved,
                nk,
                |off, m, n| if off != 0.0 { m } else { n },
            )
        });
        let torque = [
            cross_term(&r[1], &force[2], &r[2], &force[1]),
            cross_term(&r[2], &force[0], &r[0], &force[2]),
            cross_term(&r[0], &force[1], &r[1], &force[0]),
        ];
        let values = zip3(&along, &self.mu, &t_norm, |a, mu, t| a + mu * t);
        Supports {
            values,
            force,
            torque,
            sizes,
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
