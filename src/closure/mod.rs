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
//! - [`Closure::ForceClosure`] from [`force_closure`] always carries a
//!   [`ClosureWitness`] that [`verify_closure_witness`] accepted: seven
//!   forces inside their cones whose wrenches positively span R^6, checked
//!   with rigorous f64 rounding bounds (no slack). It is built from the
//!   7-point simplex of disk points GJK (or the interior search after it)
//!   ends on around the origin, each point pulled about 2e-6 rad toward its
//!   cone's axis so that it lies strictly inside the exact cone. Where
//!   every simplex the searches reach has the origin on a face (exactly
//!   opposed frictionless contacts, coplanar layouts), up to five weighted
//!   extra forces complete it (the `extension` module).
//! - [`Closure::Undecided`] is the answer when neither could be proven: GJK
//!   stalled on the boundary, hit its cap or met a degenerate simplex and no
//!   certificate passed, or the witness of an "inside" simplex failed its
//!   check, or the positions are outside the workable range of the disks.
//!   Outside a band of 1e-3 rad of cone half-angle around the boundary the
//!   answer is never undecided (VERIFICATION.md gives the measured rate
//!   inside it).
//! - [`force_closure_gjk`] (the linearization) answers
//!   [`LinearizedClosure::ForceClosure`] only when GJK (or the pivot search of
//!   [`interior`] after it) found the origin strictly inside a 7-point
//!   simplex of primitive wrenches, which implies force closure of the true
//!   cones. Every other exit answers [`LinearizedClosure::NotForceClosure`] with GJK's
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
mod engine;
mod extension;
pub mod gjk;
pub mod interior;
pub mod space;
pub mod wrench;

use crate::certificate::CERTIFICATE_SLACK;
use crate::contact::Grasp;
use crate::error::Error;
use crate::filter::{first_rejection, Rejection};
use crate::math::{scalar, Vec3};
pub use crate::witness::{verify_closure_witness, ClosureWitness};
pub(crate) use engine::{last_simplex, SEARCH_PIVOTS};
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
    /// this changes no verdict); a subnormal largest component is lifted by
    /// 2^64 first. A part more than 2^100 below the other can lose bits to
    /// underflow here; the verifiers refuse such certificates
    /// ([`WrenchCertificate::parts_representable`]).
    pub fn rescaled(&self) -> WrenchCertificate {
        let largest = self.force.max_abs().max(self.torque.max_abs());
        let lift = if largest > 0.0 && largest < f32::MIN_POSITIVE {
            scalar::TWO_POW_64
        } else {
            1.0
        };
        let s = scalar::pow2_scale_for(largest * lift) * lift;
        WrenchCertificate::new(self.force * s, self.torque * s, self.origin)
    }

    /// After [`WrenchCertificate::rescaled`]: is each non-zero part still at
    /// least 2^-100 (so that none of its components lost more than 2^-26 of
    /// the part to underflow, far below the slack)? A certificate whose
    /// parts are more than 2^100 apart in scale is not representable in the
    /// f32 check and is refused.
    pub fn parts_representable(&self, original: &WrenchCertificate) -> bool {
        const FLOOR: f32 = 7.888_609e-31; // 2^-100
        let kept = |before: Vec3, after: Vec3| before.max_abs() == 0.0 || after.max_abs() >= FLOOR;
        kept(original.force, self.force) && kept(original.torque, self.torque)
    }
}

/// The answer of the exact complete test, [`force_closure`]: every answer
/// but [`Closure::Undecided`] carries its proof.
// The witness is the answer's proof and is held inline: the kernel has no
// heap to box it in.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Closure {
    /// The grasp is force closure; `witness` proves it (check it with
    /// [`verify_closure_witness`]).
    ForceClosure {
        /// Contact forces whose wrenches positively span R^6.
        witness: ClosureWitness,
    },
    /// The grasp is not force closure; `certificate` proves it (check it
    /// with [`verify_wrench_certificate`]).
    NotForceClosure {
        /// The separating direction.
        certificate: WrenchCertificate,
    },
    /// Neither side could be proven: the grasp is within the numerical
    /// limits of the test (the origin on or within rounding of the boundary
    /// of the wrench hull, i.e. inside the 1e-3 rad band of cone
    /// half-angle, or positions outside the workable range of
    /// VERIFICATION.md). A planner treats it as "not proven to hold".
    Undecided,
}

/// The three verdicts of [`Closure`] without their proofs (the C layer's
/// `GRASPSPAN_VERDICT_*` codes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum Verdict {
    /// Proven not force closure.
    NotForceClosure = 0,
    /// Proven force closure.
    ForceClosure = 1,
    /// Neither proven.
    Undecided = 2,
}

impl Closure {
    /// True only for a proven [`Closure::ForceClosure`].
    #[inline]
    pub fn is_force_closure(&self) -> bool {
        matches!(self, Closure::ForceClosure { .. })
    }

    /// True for [`Closure::Undecided`].
    #[inline]
    pub fn is_undecided(&self) -> bool {
        matches!(self, Closure::Undecided)
    }

    /// The verdict without its proof.
    #[inline]
    pub fn verdict(&self) -> Verdict {
        match self {
            Closure::ForceClosure { .. } => Verdict::ForceClosure,
            Closure::NotForceClosure { .. } => Verdict::NotForceClosure,
            Closure::Undecided => Verdict::Undecided,
        }
    }

    /// The certificate of a "not force closure" answer.
    #[inline]
    pub fn certificate(&self) -> Option<WrenchCertificate> {
        match *self {
            Closure::NotForceClosure { certificate } => Some(certificate),
            _ => None,
        }
    }

    /// The witness of a "force closure" answer.
    #[inline]
    pub fn witness(&self) -> Option<ClosureWitness> {
        match *self {
            Closure::ForceClosure { witness } => Some(witness),
            _ => None,
        }
    }
}

/// The answer of the paper's linearized test, [`force_closure_gjk`]: the
/// pyramids inscribed in the cones either positively span R^6 (which
/// implies force closure) or not.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LinearizedClosure {
    /// The primitive wrenches of the inscribed pyramids positively span
    /// R^6: the grasp is force closure.
    ForceClosure,
    /// GJK separated the pyramids (or could not show them spanning);
    /// `certificate` is its last direction, which proves non-closure of
    /// the true cones only when [`verify_wrench_certificate`] accepts it.
    NotForceClosure {
        /// GJK's last direction.
        certificate: WrenchCertificate,
    },
}

impl LinearizedClosure {
    /// True for [`LinearizedClosure::ForceClosure`].
    #[inline]
    pub fn is_force_closure(&self) -> bool {
        matches!(self, LinearizedClosure::ForceClosure)
    }

    /// GJK's last direction after a "not force closure" answer.
    #[inline]
    pub fn certificate(&self) -> Option<WrenchCertificate> {
        match *self {
            LinearizedClosure::ForceClosure => None,
            LinearizedClosure::NotForceClosure { certificate } => Some(certificate),
        }
    }
}

/// A GJK run with its diagnostics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GjkRun<C> {
    /// The answer the run lands on.
    pub closure: C,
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
/// with the verified certificate; [`GjkExit::Inside`] answers
/// [`Closure::ForceClosure`] when the witness of its simplex verifies; every
/// other case goes to the deeper searches, which answer with a verified
/// witness or certificate or [`Closure::Undecided`].
pub fn exact_gjk(grasp: &Grasp, config: &GjkConfig) -> Result<GjkRun<Closure>, Error> {
    let disks = wrench::WrenchDisks::of_grasp(grasp)?;
    // Outside the workable range no f32 separation is trusted; an "inside"
    // is still proven by its witness, whose check is f64 and scale-free.
    let certify = |x: &gjk::Vec6| disks.certifies(grasp, x);
    // Wolfe's own "inside" simplex is tried as a witness first: a witness
    // that verifies is the proof, and the f64 frame's confirmation (a
    // second 7×7 inverse) is then skipped.
    #[cfg_attr(not(feature = "exact-search"), allow(unused_mut))]
    let mut tried: Option<([gjk::Vec6; 7], Closure)> = None;
    #[cfg(feature = "exact-search")]
    let (result, simplex) = {
        let prove = |points: &[gjk::Vec6; 7]| {
            let answer = proven_inside(grasp, &disks, points);
            let proven = matches!(answer, Closure::ForceClosure { .. });
            tried = Some((*points, answer));
            proven
        };
        engine::run_keeping_simplex(&disks, config, certify, true, prove)
    };
    #[cfg(not(feature = "exact-search"))]
    let (result, simplex) = engine::run_keeping_wolfe_simplex(&disks, config, certify);
    let closure = match (result.exit, simplex) {
        (GjkExit::Separated, _) => Closure::NotForceClosure {
            certificate: disks.certificate_of(&result.direction),
        },
        (GjkExit::Inside, Some(points)) => {
            let answer = match tried {
                Some((seen, answer)) if seen == points => answer,
                _ => proven_inside(grasp, &disks, &points),
            };
            match answer {
                Closure::Undecided => deeper_search(grasp, &disks),
                proven => proven,
            }
        }
        _ => deeper_search(grasp, &disks),
    };
    Ok(GjkRun {
        closure,
        exit: result.exit,
        iterations: result.iterations,
    })
}

/// "Force closure" with the witness of `points` (a simplex of disk points
/// around the origin), if [`verify_closure_witness`] accepts it with one of
/// the [`WITNESS_PULLS`]; otherwise undecided.
#[inline(never)]
fn proven_inside(grasp: &Grasp, disks: &wrench::WrenchDisks, points: &[gjk::Vec6; 7]) -> Closure {
    for pull in WITNESS_PULLS {
        if let Some(witness) = disks.witness_of(grasp, points, pull) {
            if verify_closure_witness(grasp, &witness) == Ok(true) {
                return Closure::ForceClosure { witness };
            }
        }
    }
    Closure::Undecided
}

/// "Force closure" with the witness of `points` completed by extra points
/// ([`extension::extend`]), if [`verify_closure_witness`] accepts it with one
/// of the [`WITNESS_PULLS`]; otherwise undecided.
#[inline(never)]
fn proven_extended(grasp: &Grasp, disks: &wrench::WrenchDisks, points: &[gjk::Vec6; 7]) -> Closure {
    let Some(extended) = extension::extend(disks, points) else {
        return Closure::Undecided;
    };
    for pull in WITNESS_PULLS {
        if let Some(witness) = disks.extended_witness_of(grasp, &extended, pull) {
            if verify_closure_witness(grasp, &witness) == Ok(true) {
                return Closure::ForceClosure { witness };
            }
        }
    }
    Closure::Undecided
}

/// The angles (radians) by which witness forces are turned inside their
/// cones, tried in order: the first is twenty times the f32 direction
/// error, the second four times it, for origins nearer the hull's boundary
/// than the first moves the simplex.
const WITNESS_PULLS: [f32; 2] = [2e-6, 4e-7];

/// Interior margins, relative to the wrench hull's size, of the searches
/// that follow an undecided run (the run's own margin is 1e-5).
const DEEPER_MARGINS: [f32; 4] = [1e-6, 1e-7, 1e-8, 1e-9];

/// Most swaps of each greedy deepening ([`interior::deepen`]) of a
/// search's last simplex (each swap tries the farthest points of all seven
/// facets, up to 49 frames: the twelve deepenings of one undecided grasp
/// are bounded by 4,704 frames). Eight suffice for every grasp of the
/// near-degenerate campaign that a deepening proves.
const DEEPEN_PIVOTS: usize = 8;

/// After a run that proved nothing: the interior search again, plain and
/// with both tilts ([`interior::Tilted`]), with the smaller [`DEEPER_MARGINS`]. The
/// search's margin only guards its f32 points against rounding; the
/// witness is checked on its own, so a thin hull (nearly collinear
/// contacts make one torque direction small) can still be proven. When no
/// search proves it, the first separating direction that a plain search
/// proposed and the kernel accepted answers "not force closure" (nearly
/// collinear contacts, whose hull the engine's own run could not start,
/// or hulls thinner than the kernel's slack). Every
/// search's last simplex is deepened greedily ([`interior::deepen`]) and
/// tried as a witness: where the ratio test ties or cycles (two opposed
/// contacts on one line, frictionless contacts, coplanar contacts) the
/// greedy swaps still reach a simplex around the origin. At most twelve
/// searches of [`engine::SEARCH_PIVOTS`] pivots each, each followed by at
/// most [`DEEPEN_PIVOTS`] greedy swaps.
// Never inlined (here and in the other f64 steps of the witness): a call's
// frame is then reused by its siblings instead of adding to its caller's,
// which keeps the stack of the complete test small on MCUs.
#[inline(never)]
fn deeper_search(grasp: &Grasp, disks: &wrench::WrenchDisks) -> Closure {
    use gjk::SupportMap;
    let size = scalar::sqrt(largest_extent2(disks));
    let start = [disks.start_point()];
    // A proven "inside" wins over a rejection within the slack: the
    // first certified separation is kept while the searches go on.
    let mut rejection = None;
    for fraction in DEEPER_MARGINS {
        let margin = fraction * size;
        // Plain, then with each tilt; each search only when the one
        // before proved nothing.
        for tilt in [None, Some(interior::TILTS[0]), Some(interior::TILTS[1])] {
            let (found, points) = match tilt {
                None => interior::search_with_simplex(disks, &start, margin, engine::SEARCH_PIVOTS),
                Some(t) => {
                    let tilted = interior::Tilted(disks, t);
                    interior::search_with_simplex(&tilted, &[], margin, engine::SEARCH_PIVOTS)
                }
            };
            match found {
                interior::Interior::Inside => {
                    // Inside by the margin, but possibly too shallow for
                    // the witness's pull: as found, then deepened.
                    if let proven @ Closure::ForceClosure { .. } =
                        proven_inside(grasp, disks, &points)
                    {
                        return proven;
                    }
                }
                // Only the plain search's facet normals are support-exact.
                interior::Interior::Separated(d)
                    if rejection.is_none() && tilt.is_none() && disks.certifies(grasp, &d) =>
                {
                    rejection = Some(disks.certificate_of(&d));
                }
                // The search's last simplex, deepened, can still prove
                // "inside" where the ratio test tied or cycled.
                _ => {}
            }
            let deeper = interior::deepen(disks, points, DEEPEN_PIVOTS);
            if let proven @ Closure::ForceClosure { .. } = proven_inside(grasp, disks, &deeper) {
                return proven;
            }
            // The origin on a face of every simplex (opposite wrenches):
            // extra points beyond the faces complete the witness.
            if let proven @ Closure::ForceClosure { .. } = proven_extended(grasp, disks, &deeper) {
                return proven;
            }
        }
    }
    rejection.map_or(Closure::Undecided, |certificate| Closure::NotForceClosure {
        certificate,
    })
}

/// The paper's linearized complete test: GJK on the `4 × facets` primitive
/// wrenches of pyramids inscribed in the friction cones (`facets` in
/// `3..=64`; the paper uses 32), no filter. "Force closure" from it implies
/// force closure; see the [module docs](self) for its "not" answers.
pub fn force_closure_gjk(grasp: &Grasp, facets: u32) -> Result<LinearizedClosure, Error> {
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
pub fn baseline_gjk(
    grasp: &Grasp,
    facets: u32,
    config: &GjkConfig,
) -> Result<GjkRun<LinearizedClosure>, Error> {
    use gjk::SupportMap;
    let pyramids = baseline::Pyramids::of_grasp(grasp, facets)?;
    if !pyramids.disks.workable_scale {
        // No f32 answer is trusted at such scales; "not" is the baseline's
        // uncommitted side (its "yes" must imply force closure).
        return Ok(GjkRun {
            closure: LinearizedClosure::NotForceClosure {
                certificate: WrenchCertificate::new(Vec3::ZERO, Vec3::ZERO, Vec3::ZERO),
            },
            exit: GjkExit::Degenerate,
            iterations: 0,
        });
    }
    let separates = |x: &gjk::Vec6| gjk::dot6(x, &pyramids.lowest_point(x)) > 0.0;
    let mut result = engine::run_with_interior_search(&pyramids, config, separates);
    let mut iterations = result.iterations;
    if !matches!(result.exit, GjkExit::Inside | GjkExit::Separated) {
        let (inside, probe_iterations) = ball_about_origin_inside(&pyramids, config);
        iterations = iterations.saturating_add(probe_iterations);
        if inside {
            result.exit = GjkExit::Inside;
        }
    }
    let closure = match result.exit {
        GjkExit::Inside => LinearizedClosure::ForceClosure,
        _ => LinearizedClosure::NotForceClosure {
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
        let run = engine::run_with_interior_search(&shifted, config, |_| false);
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
