//! Wrench space (Section II of the paper: a grasp is force closure when its
//! contact wrenches positively span R^6). The wrench of force `f` at contact
//! `i` about the centroid `c` is `(f, r_i × f)` with `r_i = (p_i − c)·σ`,
//! `σ` an exact power of two that brings the largest lever component into
//! `[1, 2)` (force and torque on one scale; no answer depends on `c` or `σ`).
//!
//! The cone of contact `i` is cut at height `cos θ_i` along `n̂_i`, which
//! leaves a disk of radius `sin θ_i` (bounded for every `mu`). The grasp is
//! force closure exactly when the origin is interior to the convex hull of
//! the four wrench disks. For a direction `d = (d_f, d_τ)`,
//! `d·(f, r × f) = f·(d_f + d_τ × r) = f·g` (scalar triple product), so the
//! disk's lowest value in direction `d` is `cos θ·g·n̂ − sin θ·|g − (g·n̂)n̂|`,
//! attained at `f = cos θ·n̂ − sin θ·ĝ_⊥`: the support map is analytic, no
//! linearization.
//!
//! Certificates: `d` with `f·g_i >= 0` on every cone is the published
//! [`super::WrenchCertificate`] `(force = d_f, torque = d_τ·σ, origin = c)`,
//! since `torque·((p_i − c) × f) = d_τ·(r_i × f)`.

use super::space::{SupportMap, Vec6};
use super::WrenchCertificate;
use crate::certificate::{dual_distance_admits, KERNEL_SLACK};
use crate::cone::FrictionCone;
use crate::contact::Grasp;
use crate::error::Error;
use crate::math::lanes::{map2, sqrt, Lanes, V3s};
use crate::math::{scalar, Vec3};
use crate::witness::{ClosureWitness, WITNESS_FORCES};

/// One contact seen from the centroid: its cone and scaled lever.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WrenchDisk {
    /// The friction cone.
    pub cone: FrictionCone,
    /// `(p − c)·σ`.
    pub lever: Vec3,
}

impl WrenchDisk {
    /// The wrench of force `f` at this contact.
    #[inline]
    pub fn wrench(&self, f: Vec3) -> Vec6 {
        let t = self.lever.cross(f);
        [f.x, f.y, f.z, t.x, t.y, t.z]
    }

    /// `g = d_f + d_τ × r`: the force-space direction that `d` sees at this
    /// contact.
    #[inline]
    pub fn force_direction(&self, d: &Vec6) -> Vec3 {
        let df = Vec3::new(d[0], d[1], d[2]);
        let dt = Vec3::new(d[3], d[4], d[5]);
        df + dt.cross(self.lever)
    }

    /// The disk point minimising `d·w`.
    #[inline]
    pub fn lowest_point(&self, d: &Vec6) -> Vec6 {
        let g = self.force_direction(d);
        let n = self.cone.axis;
        let centre = n * self.cone.cos_half_angle;
        // Projected twice: when g is nearly parallel to n̂ the first
        // projection is rounding noise with a component along n̂ as large as
        // itself, and its direction would leave the disk's plane.
        let once = g - n * g.dot(n);
        let tangential = once - n * once.dot(n);
        // A tangential part below 1e-6|g| changes the disk's values by less
        // than that (every point is then lowest to within it): the centre
        // is a safe choice.
        if tangential.norm_squared() <= 1e-12 * g.norm_squared() {
            return self.wrench(centre);
        }
        let f = match tangential.normalized() {
            Some(u) => centre - u * self.cone.sin_half_angle,
            None => centre,
        };
        self.wrench(f)
    }

    /// The disk's centre wrench (`f = cos θ·n̂`).
    #[inline]
    pub fn centre(&self) -> Vec6 {
        self.wrench(self.cone.axis * self.cone.cos_half_angle)
    }
}

/// The four wrench disks of a grasp, about its centroid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WrenchDisks {
    /// The disks, in contact order.
    pub disks: [WrenchDisk; 4],
    /// The centroid `c` the levers are taken about (f32).
    pub origin: Vec3,
    /// The exact power of two `σ` the levers were scaled by.
    pub lever_scale: f32,
    /// False when the largest lever is outside `[2^-40, 2^40]` (subnormal or
    /// astronomically spread positions): there the f32 products of the
    /// certificate check can under- or overflow, so no GJK separation is
    /// trusted and the caller answers conservatively.
    pub workable_scale: bool,
    /// The disks again, one a lane, for the support map.
    lanes: DiskLanes,
}

/// The four disks' axes, levers, centres `cos θ·n̂` and radii `sin θ`, one
/// disk a lane (the same values as `disks`, transposed once per grasp).
#[derive(Clone, Copy, Debug, PartialEq)]
struct DiskLanes {
    axis: V3s<4>,
    lever: V3s<4>,
    centre: V3s<4>,
    sin: Lanes<4>,
}

impl DiskLanes {
    fn of(disks: &[WrenchDisk; 4]) -> DiskLanes {
        let [a, b, c, e] = disks;
        let v3 = |f: fn(&WrenchDisk) -> Vec3| {
            let [a, b, c, e] = [f(a), f(b), f(c), f(e)];
            V3s {
                x: [a.x, b.x, c.x, e.x],
                y: [a.y, b.y, c.y, e.y],
                z: [a.z, b.z, c.z, e.z],
            }
        };
        let axis = v3(|k| k.cone.axis);
        let cos: Lanes<4> = disks.map(|k| k.cone.cos_half_angle);
        DiskLanes {
            axis,
            lever: v3(|k| k.lever),
            // `n̂·cos θ`, as `WrenchDisk::lowest_point` forms it.
            centre: axis.scale(&cos),
            sin: disks.map(|k| k.cone.sin_half_angle),
        }
    }
}

/// Range of the largest lever in which GJK's certificates are trusted.
const WORKABLE_LEVERS: (f32, f32) = (9.094_947e-13, 1.099_511_6e12); // 2^-40, 2^40

impl WrenchDisks {
    /// Validates the grasp and builds its disks.
    pub fn of_grasp(grasp: &Grasp) -> Result<WrenchDisks, Error> {
        grasp.validate()?;
        let origin = centroid(grasp);
        // Finite positions whose differences overflow are taken at half
        // scale (exact), all of them, so the levers keep one scale.
        let full = grasp.contacts.map(|c| c.position - origin);
        let (levers, half) = if full.iter().all(|l| l.is_finite()) {
            (full, 1.0)
        } else {
            (grasp.contacts.map(|c| c.position * 0.5 - origin * 0.5), 0.5)
        };
        let mut largest = 0.0f32;
        for (i, l) in levers.iter().enumerate() {
            if !l.is_finite() {
                return Err(Error::NonFinite { contact: i });
            }
            largest = largest.max(l.max_abs());
        }
        let lever_scale = scalar::pow2_scale_for(largest);
        let mut disks = [WrenchDisk {
            cone: crate::cone::FrictionCone::PLACEHOLDER,
            lever: Vec3::ZERO,
        }; 4];
        for (i, ((d, l), c)) in disks
            .iter_mut()
            .zip(levers.iter())
            .zip(grasp.contacts.iter())
            .enumerate()
        {
            *d = WrenchDisk {
                cone: FrictionCone::of_contact(c, i)?,
                lever: *l * lever_scale,
            };
        }
        Ok(WrenchDisks {
            disks,
            lanes: DiskLanes::of(&disks),
            origin,
            // `r = (p − c)·half·2^k`: the scale of the true lever.
            lever_scale: lever_scale * half,
            workable_scale: largest >= WORKABLE_LEVERS.0 && largest <= WORKABLE_LEVERS.1,
        })
    }

    /// Does direction `d` stand for a certificate the kernel accepts? Never
    /// outside the workable scale, where no f32 separation is trusted.
    pub fn certifies(&self, grasp: &Grasp, d: &Vec6) -> bool {
        self.workable_scale && kernel_admits(grasp, &self.certificate_of(d))
    }

    /// The certificate that direction `d` stands for (rescaled by an exact
    /// power of two so its largest component is in `[1, 2)`).
    pub fn certificate_of(&self, d: &Vec6) -> WrenchCertificate {
        let force = Vec3::new(d[0], d[1], d[2]);
        let torque = Vec3::new(d[3], d[4], d[5]) * self.lever_scale;
        WrenchCertificate::new(force, torque, self.origin).rescaled()
    }
}

impl WrenchDisks {
    /// The closure witness that a simplex of disk points stands for: each
    /// point's force, at the contact whose disk produced it, pulled
    /// strictly inside the exact cone by the angle `pull` (`inner_force`).
    /// `None` when a point belongs to no disk. The caller verifies the
    /// witness.
    pub fn witness_of(
        &self,
        grasp: &Grasp,
        points: &[Vec6; WITNESS_FORCES],
        pull: f32,
    ) -> Option<ClosureWitness> {
        let mut witness = ClosureWitness::new([0; WITNESS_FORCES], [Vec3::ZERO; WITNESS_FORCES]);
        for ((contact, force), w) in witness
            .contacts
            .iter_mut()
            .zip(witness.forces.iter_mut())
            .zip(points.iter())
        {
            let f = Vec3::new(w[0], w[1], w[2]);
            let i = self.source_of(w)?;
            let (disk, raw) = (self.disks.get(i)?, grasp.contacts.get(i)?);
            *contact = i;
            *force = inner_force(&disk.cone, raw.normal, f, pull);
        }
        Some(witness)
    }

    /// The closure witness of an extended simplex: its basis as in
    /// [`WrenchDisks::witness_of`], and each extra point's force, pulled
    /// inside its cone the same way, with the point's weight.
    pub(crate) fn extended_witness_of(
        &self,
        grasp: &Grasp,
        extended: &super::extension::Extended,
        pull: f32,
    ) -> Option<ClosureWitness> {
        let mut witness = self.witness_of(grasp, &extended.basis, pull)?;
        let terms = witness
            .extra_contacts
            .iter_mut()
            .zip(witness.extra_forces.iter_mut())
            .zip(witness.extra_weights.iter_mut())
            .zip(extended.extras.iter().zip(extended.weights.iter()));
        for (((contact, force), weight), (w, &c)) in terms.take(extended.count) {
            let i = self.source_of(w)?;
            let (disk, raw) = (self.disks.get(i)?, grasp.contacts.get(i)?);
            *contact = i;
            *force = inner_force(&disk.cone, raw.normal, Vec3::new(w[0], w[1], w[2]), pull);
            // The weight is for the disk point; the pulled force may differ
            // in length (a frictionless contact's is a power of two times
            // the raw normal).
            let ratio = Vec3::new(w[0], w[1], w[2]).norm() / force.norm();
            *weight = c * ratio;
        }
        witness.extras = extended.count;
        Some(witness)
    }
}

impl WrenchDisks {
    /// The disk a simplex point comes from. The simplex holds the disks' own
    /// f32 wrenches, so the disk that made a point reproduces it bit for
    /// bit; contacts at one position reproduce each other's points too, and
    /// then the disk whose rim the force lies on is the source.
    fn source_of(&self, w: &Vec6) -> Option<usize> {
        let f = Vec3::new(w[0], w[1], w[2]);
        let mut best: Option<(usize, f32)> = None;
        for (i, d) in self.disks.iter().enumerate() {
            if d.wrench(f) != *w {
                continue;
            }
            let axial = f.dot(d.cone.axis);
            let lateral = (f - d.cone.axis * axial).norm();
            let off_rim =
                (axial - d.cone.cos_half_angle).abs() + (lateral - d.cone.sin_half_angle).abs();
            if best.is_none_or(|(_, e)| off_rim < e) {
                best = Some((i, off_rim));
            }
        }
        best.map(|(i, _)| i)
    }
}

/// A force of the cone strictly inside it by about the angle `pull`
/// (radians; at least a few times the direction error of the f32 axis and
/// of the rounded force components, about 1e-7 rad each, so that the
/// pulled force lies strictly inside the exact cone of the raw normal): the
/// disk point `f` with its axial part raised by `pull·|f|` (turns a wide
/// cone's rim inward) and its lateral part shortened by the fraction
/// `pull / sin φ` (turns a narrow cone's rim inward), `φ` the point's angle
/// from the axis. Where that fraction reaches one half (the cone is
/// narrower than about `2·pull`, e.g. frictionless), the force is the raw
/// normal times an exact power of two: on the axis exactly, in the cone
/// for every `mu >= 0`.
fn inner_force(cone: &FrictionCone, raw_normal: Vec3, f: Vec3, pull: f32) -> Vec3 {
    let n = cone.axis;
    let size = f.norm();
    let axial = f.dot(n);
    let lateral = f - n * axial;
    let sin_angle = lateral.norm() / size;
    let on_axis = raw_normal * scalar::pow2_scale_for(raw_normal.max_abs());
    if !(sin_angle > 2.0 * pull) || !(size > 0.0) {
        return on_axis;
    }
    let shorten = pull / sin_angle;
    n * (axial + pull * size) + lateral * (1.0 - shorten)
}

impl WrenchDisks {
    /// The lowest of the four disks' [`WrenchDisk::lowest_point`]s in
    /// direction `d` (the first of equals; a NaN value is taken, for the
    /// engine to see), the disks one a lane with the same operations lane
    /// by lane (so the same point), or `None` when a tangential part needs
    /// the rescaled path of [`Vec3::normalized`] (a squared norm outside
    /// `(1e-30, 1e30)`: the caller then takes the disks one by one).
    #[inline]
    fn lowest_in_lanes(&self, d: &Vec6) -> Option<Vec6> {
        let [x0, x1, x2, x3, x4, x5] = *d;
        let DiskLanes {
            axis: n,
            lever,
            centre,
            sin,
        } = &self.lanes;
        let df = V3s::<4>::of(Vec3::new(x0, x1, x2));
        let dt = V3s::<4>::of(Vec3::new(x3, x4, x5));
        let g = df.add(&dt.cross(lever));
        let once = g.sub(&n.scale(&g.dot(n)));
        let tangential = once.sub(&n.scale(&once.dot(n)));
        let tn2 = tangential.norm_squared();
        let gn2 = g.norm_squared();
        // Finite components: `x·0` is 0 for finite `x`, NaN otherwise, so
        // one sum tests all three.
        let zero = |a: &Lanes<4>| a.map(|x| x * 0.0);
        let zeros = map2(
            &map2(&zero(&tangential.x), &zero(&tangential.y), |a, b| a + b),
            &zero(&tangential.z),
            |a, b| a + b,
        );
        let mut keep_centre = [0u32; 4];
        let mut rescale = false;
        for (((k, &t), &g), &z) in keep_centre.iter_mut().zip(&tn2).zip(&gn2).zip(&zeros) {
            let finite = z == 0.0;
            let small = t <= 1e-12 * g;
            rescale |= !small & finite & !((t > 1e-30) & (t < 1e30));
            *k = u32::from(small | !finite);
        }
        if rescale {
            return None;
        }
        let inverse = sqrt(&tn2).map(|s| 1.0 / s);
        let beside = centre.sub(&tangential.scale(&inverse).scale(sin));
        let f = beside.select(&keep_centre, centre);
        let t = lever.cross(&f);
        // `d·(f, t)` in `dot6`'s order (equal to it but maybe for the sign
        // of a zero, which no comparison below sees).
        let term = |a: f32, v: &Lanes<4>| v.map(|v| a * v);
        let sum = |a: Lanes<4>, b: Lanes<4>| map2(&a, &b, |a, b| a + b);
        let values = sum(
            sum(
                sum(
                    sum(sum(term(x0, &f.x), term(x1, &f.y)), term(x2, &f.z)),
                    term(x3, &t.x),
                ),
                term(x4, &t.y),
            ),
            term(x5, &t.z),
        );
        let mut best = None;
        let mut best_value = f32::INFINITY;
        for (l, &v) in values.iter().enumerate() {
            if super::gjk::lower_or_nan(v, best_value) {
                best = Some(l);
                best_value = v;
            }
        }
        Some(best.map_or([0.0; 6], |l| {
            let (f, t) = (f.lane(l), t.lane(l));
            [f.x, f.y, f.z, t.x, t.y, t.z]
        }))
    }
}

impl SupportMap for WrenchDisks {
    #[inline]
    fn lowest_point(&self, x: &Vec6) -> Vec6 {
        if let Some(p) = self.lowest_in_lanes(x) {
            return p;
        }
        let mut best = [0.0f32; 6];
        let mut best_value = f32::INFINITY;
        for disk in &self.disks {
            let p = disk.lowest_point(x);
            let v = super::gjk::dot6(x, &p);
            // `!(v >= best)` also takes a NaN, which the engine then sees.
            if super::gjk::lower_or_nan(v, best_value) {
                best = p;
                best_value = v;
            }
        }
        best
    }

    fn start_point(&self) -> Vec6 {
        self.disks[0].centre()
    }
}

/// The centroid of the four positions (summed at half scale so that huge
/// finite positions cannot overflow).
pub fn centroid(grasp: &Grasp) -> Vec3 {
    let mut s = Vec3::ZERO;
    for c in &grasp.contacts {
        s = s + c.position * 0.25;
    }
    s
}

/// Norm without overflow or underflow (exact power-of-two rescaling).
#[inline]
fn safe_norm(v: Vec3) -> f32 {
    let s = scalar::pow2_scale_for(v.max_abs());
    (v * s).norm() / s
}

/// Does `c` separate every friction cone of `grasp` with relative `slack`?
/// For each contact, with `r = p − o` and `g = force + torque × r`:
/// `g·n̂ >= |g| sin θ − slack·(|force| + |torque|·|r|)`, in f32 (NaN
/// answers false). Every intermediate is kept in range by exact powers of
/// two (certificate, lever, then each `g`), so finite inputs never overflow.
pub fn certificate_admits(grasp: &Grasp, c: &WrenchCertificate, slack: f32) -> Result<bool, Error> {
    each_contact_admits(grasp, c, |cone, g, bound| {
        contact_admits(cone, g, slack * bound)
    })
}

/// Runs `admits(cone, g, bound)` for every contact (with `g` and `bound`
/// as in [`certificate_admits`], on the lever's scale) after the shared
/// validation and rescaling.
fn each_contact_admits(
    grasp: &Grasp,
    c: &WrenchCertificate,
    admits: impl Fn(&FrictionCone, Vec3, f32) -> bool,
) -> Result<bool, Error> {
    grasp.validate()?;
    if !c.force.is_finite() || !c.torque.is_finite() || !c.origin.is_finite() {
        return Ok(false);
    }
    // A common power of two on force and torque changes nothing (the check
    // is homogeneous) and keeps the products in range.
    let original = *c;
    let c = c.rescaled();
    if !c.parts_representable(&original) {
        return Ok(false);
    }
    let force_norm = safe_norm(c.force);
    let torque_norm = safe_norm(c.torque);
    if !(force_norm > 0.0 || torque_norm > 0.0) {
        return Ok(false);
    }
    for (i, contact) in grasp.contacts.iter().enumerate() {
        let cone = FrictionCone::of_contact(contact, i)?;
        let Some((r, k)) = bounded_lever(contact.position, c.origin) else {
            return Ok(false);
        };
        // The whole per-contact condition is homogeneous in (force, r):
        // with r scaled by k, force is scaled by the same k.
        let g = c.force * k + c.torque.cross(r);
        let bound = force_norm * k + torque_norm * safe_norm(r);
        if !admits(&cone, g, bound) {
            return Ok(false);
        }
    }
    Ok(true)
}

/// 2^100: levers are brought at or below this, so that their f32 products
/// with certificate components in `[1, 2)` (and the sums of three of them)
/// stay finite.
const LEVER_CEILING: f32 = 1.267_650_6e30;

/// The lever `p − o` multiplied by an exact power of two `k` (returned as
/// `(r·k, k)`): lifted by 2^64 when below 2^-40, halved when the difference
/// of the two finite values overflows (exact: such values are far from the
/// subnormal range),
/// and brought to at most 2^101 when it exceeds 2^100 (then
/// `k >= 2^-28`, so `force·k` stays normal for `force` in `[1, 2)`).
/// `None` only if the inputs are not finite.
fn bounded_lever(p: Vec3, o: Vec3) -> Option<(Vec3, f32)> {
    let (r, k) = match p - o {
        r if r.is_finite() => (r, 1.0),
        _ => (p * 0.5 - o * 0.5, 0.5),
    };
    if !r.is_finite() {
        return None;
    }
    let m = r.max_abs();
    if m > 0.0 && m < LEVER_FLOOR {
        // A tiny (or subnormal) lever is lifted by 2^64, exactly: its cross
        // products with the torque then stay normal floats instead of
        // losing their bits to underflow (the torque verifier rescales its
        // levers the same way, and the two must agree). `k <= 2^64` keeps
        // `force·k` finite for force in `[1, 2)`.
        return Some((r * scalar::TWO_POW_64, k * scalar::TWO_POW_64));
    }
    if m <= LEVER_CEILING {
        return Some((r, k));
    }
    let s = scalar::pow2_scale_for(m) * LEVER_CEILING;
    Some((r * s, k * s))
}

/// 2^-40: levers below this are lifted before the check.
const LEVER_FLOOR: f32 = 9.094_947e-13;

/// `g·n̂ + allowance >= |g| sin θ`, compared after an exact rescaling (so
/// squares neither overflow nor underflow).
#[inline]
fn contact_admits(cone: &FrictionCone, g: Vec3, allowance: f32) -> bool {
    if !g.is_finite() || !allowance.is_finite() {
        return false;
    }
    let s = scalar::pow2_scale_for(g.max_abs().max(allowance));
    let g = g * s;
    let lhs = g.dot(cone.axis) + allowance * s;
    if lhs.is_nan() || lhs < 0.0 {
        return false;
    }
    let sin = cone.sin_half_angle;
    lhs * lhs >= sin * sin * g.norm_squared()
}

/// The kernel's own check: [`certificate_admits`] with [`KERNEL_SLACK`],
/// and every `g` within `KERNEL_SLACK·bound` of its dual cone
/// (`certificate::dual_distance_admits`: linear in the angle for every friction); its
/// f32 rounding stays below [`crate::certificate::KERNEL_ROUNDING`], so an
/// accepted certificate passes the exact check with their sum, far inside
/// the published slack.
pub fn kernel_admits(grasp: &Grasp, c: &WrenchCertificate) -> bool {
    let admits = each_contact_admits(grasp, c, |cone, g, bound| {
        let allowance = KERNEL_SLACK * bound;
        contact_admits(cone, g, allowance) && dual_distance_admits(cone, g, allowance)
    });
    matches!(admits, Ok(true))
}
