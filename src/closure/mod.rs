//! The complete force-closure test (the paper's Sections I and VI:
//! a grasp is force closure when its contact wrenches positively span R^6,
//! which the paper decides by GJK on linearized cones).
//!
//! [`force_closure`] is exact on the circular cones: it runs the filter
//! (Section III) first — a certified rejection is final — and otherwise asks
//! GJK in wrench space ([`gjk`]) whether the origin is interior to the convex
//! hull of the four wrench disks, using their analytic support map
//! ([`wrench`]); where GJK's f32 Wolfe iteration ends undecided, an f64
//! simplex-pivot search ([`interior`]) goes on from its last simplex.
//! [`force_closure_gjk`] is the paper's baseline: the same GJK on the
//! primitive wrenches of pyramids inscribed in the cones ([`baseline`]).
//!
//! # What the answers mean
//!
//! - [`Closure::NotForceClosure`] from [`force_closure`] always carries a
//!   [`WrenchCertificate`] the kernel verified (in f32, with half of
//!   [`crate::CERTIFICATE_SLACK`], the other half covering its rounding): a
//!   direction `(force, torque)` about `origin` with, for every contact `i`
//!   and every force `f` of its cone, `force·f + torque·((p_i − o) × f) >= 0`
//!   — checked as `g_i·n̂ >= |g_i| sin θ_i − 1e-5·(|force| + |torque|·|p_i − o|)`
//!   with `g_i = force + torque × (p_i − o)`. Anyone can re-check it with
//!   [`verify_wrench_certificate`]. A force rejection of the filter becomes
//!   `(v, 0, centroid)`; a torque rejection about contact `k` becomes
//!   `(0, v, p_k)`.
//! - [`Closure::ForceClosure`] from [`force_closure`] is the answer whenever
//!   no certificate could be verified (GJK found the origin inside, or
//!   stalled on the boundary, hit its cap, or met a degenerate simplex): the
//!   conservative side, like the filter's. Outside a band of 1e-3 rad of
//!   cone half-angle around the boundary the answer is the exact truth.
//! - [`force_closure_gjk`] (the linearization) answers
//!   [`Closure::ForceClosure`] only when GJK (or the pivot search of
//!   [`interior`] after it) found the origin strictly inside a 7-point
//!   simplex of primitive wrenches, which implies force closure of the true
//!   cones. Every other exit answers [`Closure::NotForceClosure`] with GJK's
//!   last direction as certificate: after [`GjkExit::Separated`] it
//!   separates the pyramids, and it proves non-closure of the true cones
//!   exactly when [`verify_wrench_certificate`] accepts it (which the
//!   baseline does not promise: a grasp can be force closure yet fail the
//!   linearized test).
//!
//! ```
//! use graspspan::{force_closure, verify_wrench_certificate, Contact, Grasp, Vec3};
//! // Fingers at the vertices of a regular tetrahedron pressing toward its
//! // centre with mu = 0.5: force closure.
//! let p = [Vec3::new(1.0, 1.0, 1.0), Vec3::new(1.0, -1.0, -1.0),
//!          Vec3::new(-1.0, 1.0, -1.0), Vec3::new(-1.0, -1.0, 1.0)];
//! let grasp = Grasp::new(p.map(|p| Contact::new(p, -p, 0.5)));
//! assert!(force_closure(&grasp)?.is_force_closure());
//! // Frictionless fingers cannot resist every wrench; the answer proves it.
//! let slippery = Grasp::new(p.map(|p| Contact::new(p, -p, 0.0)));
//! let answer = force_closure(&slippery)?;
//! let proved = answer.certificate().map(|c| verify_wrench_certificate(&slippery, &c));
//! assert_eq!(proved, Some(Ok(true)));
//! # Ok::<(), graspspan::Error>(())
//! ```

pub mod baseline;
pub mod gjk;
pub mod interior;
pub mod wrench;

use crate::certificate::CERTIFICATE_SLACK;
use crate::contact::Grasp;
use crate::error::Error;
use crate::filter::{first_rejection, Rejection};
use crate::math::{scalar, Vec3};
pub use gjk::{GjkConfig, GjkExit};

/// A wrench-space separating direction: `force·f + torque·((p_i − origin) ×
/// f) >= 0` for every force `f` of every contact's cone (see the module
/// docs for the exact check).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WrenchCertificate {
    /// Force part of the direction.
    pub force: Vec3,
    /// Torque part of the direction (paired with torques about `origin`).
    pub torque: Vec3,
    /// The point torques are taken about.
    pub origin: Vec3,
}

impl WrenchCertificate {
    /// A certificate from its parts.
    pub const fn new(force: Vec3, torque: Vec3, origin: Vec3) -> WrenchCertificate {
        WrenchCertificate {
            force,
            torque,
            origin,
        }
    }

    /// Force and torque multiplied by the one exact power of two that brings
    /// their largest component into `[1, 2)` (the check is homogeneous, so
    /// this changes no verdict).
    pub fn rescaled(&self) -> WrenchCertificate {
        let largest = self.force.max_abs().max(self.torque.max_abs());
        let s = scalar::pow2_scale_for(largest);
        WrenchCertificate::new(self.force * s, self.torque * s, self.origin)
    }
}

/// The answer of a complete force-closure test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Closure {
    /// The grasp is force closure (for [`force_closure`]: or no certificate
    /// of the contrary could be verified — the conservative answer).
    ForceClosure,
    /// The grasp is not force closure; `certificate` proves it (see the
    /// module docs for the baseline's weaker promise).
    NotForceClosure {
        /// The separating direction.
        certificate: WrenchCertificate,
    },
}

impl Closure {
    /// True for [`Closure::ForceClosure`].
    #[inline]
    pub fn is_force_closure(&self) -> bool {
        matches!(self, Closure::ForceClosure)
    }

    /// The certificate of a "not force closure" answer.
    #[inline]
    pub fn certificate(&self) -> Option<WrenchCertificate> {
        match *self {
            Closure::ForceClosure => None,
            Closure::NotForceClosure { certificate } => Some(certificate),
        }
    }
}

/// A GJK run with its diagnostics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GjkRun {
    /// The answer the run lands on.
    pub closure: Closure,
    /// Why GJK stopped.
    pub exit: GjkExit,
    /// Support-map queries made.
    pub iterations: u32,
}

/// The exact complete test: is the grasp force closure?
///
/// Runs the filter first (a rejection is final and its certificate becomes a
/// [`WrenchCertificate`]); otherwise GJK on the exact wrench disks. A "not
/// force closure" answer always carries a certificate verified by the
/// kernel; see the [module docs](self) for the guarantees.
///
/// ```
/// use graspspan::{force_closure, Contact, Grasp, Vec3};
/// let p = [Vec3::new(1.0, 1.0, 1.0), Vec3::new(1.0, -1.0, -1.0),
///          Vec3::new(-1.0, 1.0, -1.0), Vec3::new(-1.0, -1.0, 1.0)];
/// let grasp = Grasp::new(p.map(|p| Contact::new(p, -p, 0.5)));
/// assert!(force_closure(&grasp)?.is_force_closure());
/// // All four fingers pushing the same way: the filter's force test rejects.
/// let pushed = Grasp::new(p.map(|p| Contact::new(p, Vec3::new(0.0, 0.0, 1.0), 0.5)));
/// assert!(!force_closure(&pushed)?.is_force_closure());
/// # Ok::<(), graspspan::Error>(())
/// ```
pub fn force_closure(grasp: &Grasp) -> Result<Closure, Error> {
    if let Some(certificate) = filter_rejection(grasp)? {
        return Ok(Closure::NotForceClosure { certificate });
    }
    Ok(exact_gjk(grasp, &GjkConfig::DEFAULT)?.closure)
}

/// The filter's first rejection (early exit) as a wrench certificate, if any.
fn filter_rejection(grasp: &Grasp) -> Result<Option<WrenchCertificate>, Error> {
    Ok(first_rejection(grasp)?.map(|rejection| match rejection {
        Rejection::Forces(v) => WrenchCertificate::new(v, Vec3::ZERO, wrench::centroid(grasp)),
        Rejection::Torques { about, certificate } => {
            let origin = grasp.contacts.get(about).map_or(Vec3::ZERO, |c| c.position);
            WrenchCertificate::new(Vec3::ZERO, certificate, origin)
        }
    }))
}

/// GJK on the exact wrench disks, without the filter, with explicit limits
/// (for diagnostics and tests; [`force_closure`] uses
/// [`GjkConfig::DEFAULT`]). With the `exact-search` feature (default), when
/// Wolfe's method ends undecided (stalled, capped, degenerate, or inside a
/// simplex too near one of its facets), the f64 pivot search of
/// [`interior`] goes on from its last simplex and may
/// still find the origin inside or propose a separating direction, which is
/// kept only if the kernel verifies it (in near-degenerate grasps Wolfe's
/// 1e-6 relative tolerance stops short of directions that separate by about
/// that much). [`GjkExit::Separated`] answers [`Closure::NotForceClosure`]
/// with the verified certificate; every other exit answers
/// [`Closure::ForceClosure`].
pub fn exact_gjk(grasp: &Grasp, config: &GjkConfig) -> Result<GjkRun, Error> {
    let disks = wrench::WrenchDisks::of_grasp(grasp)?;
    if !disks.workable_scale {
        return Ok(GjkRun {
            closure: Closure::ForceClosure,
            exit: GjkExit::Degenerate,
            iterations: 0,
        });
    }
    let certify = |x: &gjk::Vec6| wrench::kernel_admits(grasp, &disks.certificate_of(x));
    #[cfg(feature = "exact-search")]
    let result = gjk::run_with_interior_search(&disks, config, certify);
    #[cfg(not(feature = "exact-search"))]
    let result = gjk::run(&disks, config, certify);
    let closure = match result.exit {
        GjkExit::Separated => Closure::NotForceClosure {
            certificate: disks.certificate_of(&result.direction),
        },
        _ => Closure::ForceClosure,
    };
    Ok(GjkRun {
        closure,
        exit: result.exit,
        iterations: result.iterations,
    })
}

/// The paper's linearized complete test: GJK on the `4 × facets` primitive
/// wrenches of pyramids inscribed in the friction cones (`facets` in
/// `3..=64`; the paper uses 32), no filter. "Force closure" from it implies
/// force closure; see the [module docs](self) for its "not" answers.
pub fn force_closure_gjk(grasp: &Grasp, facets: u32) -> Result<Closure, Error> {
    Ok(baseline_gjk(grasp, facets, &GjkConfig::DEFAULT)?.closure)
}

/// [`force_closure_gjk`] with explicit limits and diagnostics. Here
/// [`GjkExit::Separated`] means GJK separated the pyramids.
///
/// When Wolfe's method neither separates the pyramids nor ends clear inside
/// a 7-point simplex (the origin near a facet of its simplex, the cap, a
/// degenerate f32 simplex), the f64 pivot search of [`interior`] tries to
/// settle it. The search can only find simplices of primitive wrenches, and
/// an interior origin need not be interior to any of them (Steinitz: in R^6
/// up to 12 points may be needed, e.g. a cross-polytope, which antipodal
/// contacts produce). So if it does not find one, a probe decides: the
/// twelve points `±ε·e_j` of a small cross-polytope about the origin are
/// each tested for membership in the hull by the same engine. All twelve
/// inside, or within `δ < ε/√6` of the hull, means a ball about the origin
/// lies inside: force closure of the pyramids, reported as
/// [`GjkExit::Inside`]. Otherwise the origin is on or near the boundary, and
/// the answer stays "not".
pub fn baseline_gjk(grasp: &Grasp, facets: u32, config: &GjkConfig) -> Result<GjkRun, Error> {
    use gjk::SupportMap;
    let pyramids = baseline::Pyramids::of_grasp(grasp, facets)?;
    if !pyramids.disks.workable_scale {
        // No f32 answer is trusted at such scales; "not" is the baseline's
        // uncommitted side (its "yes" must imply force closure).
        return Ok(GjkRun {
            closure: Closure::NotForceClosure {
                certificate: WrenchCertificate::new(Vec3::ZERO, Vec3::ZERO, Vec3::ZERO),
            },
            exit: GjkExit::Degenerate,
            iterations: 0,
        });
    }
    let separates = |x: &gjk::Vec6| gjk::dot6(x, &pyramids.lowest_point(x)) > 0.0;
    let mut result = gjk::run_with_interior_search(&pyramids, config, separates);
    let mut iterations = result.iterations;
    if !matches!(result.exit, GjkExit::Inside | GjkExit::Separated) {
        let (inside, probe_iterations) = ball_about_origin_inside(&pyramids, config);
        iterations = iterations.saturating_add(probe_iterations);
        if inside {
            result.exit = GjkExit::Inside;
        }
    }
    let closure = match result.exit {
        GjkExit::Inside => Closure::ForceClosure,
        _ => Closure::NotForceClosure {
            certificate: pyramids.disks.certificate_of(&result.direction),
        },
    };
    Ok(GjkRun {
        closure,
        exit: result.exit,
        iterations,
    })
}

/// Probe radius `ε` and membership tolerance `δ`, relative to the size of
/// the wrench set; `δ` is below `ε/√6` (the cross-polytope's inradius) and
/// above the engine's own zero tolerance (1e-6 of the largest support point,
/// which can be a few times the starting point's size).
const PROBE_RADIUS: f32 = 1e-4;
const PROBE_TOLERANCE: f32 = 3e-5;

/// Are the twelve points `±ε·e_j` all within `δ` of the hull (see
/// [`baseline_gjk`])? Returns the answer and the support queries spent.
fn ball_about_origin_inside<S: gjk::SupportMap>(set: &S, config: &GjkConfig) -> (bool, u32) {
    let size = scalar::sqrt(largest_extent2(set));
    let mut iterations = 0u32;
    for axis in 0..12usize {
        let mut shift = [0.0f32; 6];
        if let Some(c) = shift.get_mut(axis % 6) {
            *c = if axis < 6 {
                PROBE_RADIUS
            } else {
                -PROBE_RADIUS
            } * size;
        }
        let shifted = Shifted { set, shift };
        let run = gjk::run_with_interior_search(&shifted, config, |_| false);
        iterations = iterations.saturating_add(run.iterations);
        let reach = PROBE_TOLERANCE * size;
        let distance2 = gjk::dot6(&run.direction, &run.direction);
        if run.exit != GjkExit::Inside && !(distance2 <= reach * reach) {
            return (false, iterations);
        }
    }
    (true, iterations)
}

/// The largest squared norm among the support points of the twelve
/// directions `±e_j`: the set's size, on which the probe's radius and
/// tolerance are scaled (a starting point can be far smaller, e.g. the
/// centre wrench `cos θ·n̂` of a wide cone).
fn largest_extent2<S: gjk::SupportMap>(set: &S) -> f32 {
    let start = set.start_point();
    (0..12usize).fold(gjk::dot6(&start, &start), |largest, k| {
        let mut direction = [0.0f32; 6];
        if let Some(c) = direction.get_mut(k % 6) {
            *c = if k < 6 { 1.0 } else { -1.0 };
        }
        let p = set.lowest_point(&direction);
        largest.max(gjk::dot6(&p, &p))
    })
}

/// A set translated by `−shift` (so the origin of the translated set is
/// `shift` in the original).
struct Shifted<'a, S> {
    set: &'a S,
    shift: gjk::Vec6,
}

impl<S: gjk::SupportMap> gjk::SupportMap for Shifted<'_, S> {
    fn lowest_point(&self, x: &gjk::Vec6) -> gjk::Vec6 {
        let p = self.set.lowest_point(x);
        core::array::from_fn(|i| {
            p.get(i).copied().unwrap_or(0.0) - self.shift.get(i).copied().unwrap_or(0.0)
        })
    }

    fn start_point(&self) -> gjk::Vec6 {
        let p = self.set.start_point();
        core::array::from_fn(|i| {
            p.get(i).copied().unwrap_or(0.0) - self.shift.get(i).copied().unwrap_or(0.0)
        })
    }
}

/// Checks a wrench certificate the way a user would: for every contact,
/// with `g = force + torque × (p − origin)`,
/// `g·n̂ >= |g| sin θ − CERTIFICATE_SLACK·(|force| + |torque|·|p − origin|)`
/// (in f32; a zero or non-finite certificate is refused).
pub fn verify_wrench_certificate(grasp: &Grasp, c: &WrenchCertificate) -> Result<bool, Error> {
    wrench::certificate_admits(grasp, c, CERTIFICATE_SLACK)
}
