//! Grasp quality: the Ferrari–Canny measure ε (Ferrari & Canny, "Planning
//! optimal grasps", ICRA 1992) on the exact friction cones, as a
//! certified interval.
//!
//! For contact `i` (position `p_i`, unit inward normal `n̂_i`, friction
//! `mu_i`) the wrenches of unit normal force about a reference point `c`,
//! torques divided by a torque scale `L`, form the disk
//! `D_i = {(f, (p_i − c) × f / L) : f = n̂_i + t, t ⊥ n̂_i, |t| <= mu_i}`
//! (the paper's wrench set of a contact with the normal force bounded by
//! one). ε is the radius of the largest ball about the origin inside
//! `W = conv(D_1 ∪ … ∪ D_4)` (the paper's L1, or "sum", measure), and 0
//! when the origin is not interior (not force closure). Equivalently
//! `ε = min over unit u of h_W(u)` with the support function
//! `h_W(u) = max_i g_i·n̂_i + mu_i·|g_i − (g_i·n̂_i) n̂_i|`,
//! `g_i = a + b × (p_i − c)/L` for `u = (a, b)` (`disks`).
//!
//! [`quality`] returns `lower <= ε <= upper`:
//! - `upper` is `h_W(u)/|u|` at the reported witness `direction`, rounded
//!   upward (`disks`): ε is at most that for every `u`.
//! - `lower` is the smallest certified facet distance of a polytope whose
//!   vertices lie on the disks, less the distance by which its f64
//!   vertices may miss the exact disks (`polytope` proves that the ball
//!   of that radius lies inside W, without assuming that rounding kept the
//!   polytope convex).
//!
//! The polytope starts from a simplex that provably contains the origin
//! (`start`: the complete test's witness forces, or else the complete
//! test's engine, give it; a verified linear solve proves it) and grows by expanding-polytope steps towards the
//! nearest facet, until `upper − lower <= tolerance·upper`. The witness
//! of `upper` is sought among the nearest facets' normals and a few
//! subgradient steps of `h_W` from the best of them per step
//! (`Interval::polish`); whatever the search, each candidate's bound is
//! the certified `h_W(u)/|u|` above, so the search can only tighten it.
//!
//! A grasp that [`crate::closure::force_closure`] proves not force closure gets
//! `lower = upper = 0` and its certificate. Because the complete test
//! rejects within the kernel's magnitude band ([`crate::certificate::CERTIFICATE_SLACK`]),
//! a grasp whose true ε is below about that slack times the wrench
//! set's size may get 0: the interval is guaranteed up to that published
//! relative slack, and exactly (up to the f64 margins of `round`) for
//! every grasp the complete test calls force closure.
//!
//! Fixed capacity, no heap, no panic: every loop is bounded and every exit
//! is a [`QualityExit`]; at a cap the interval reached so far is returned,
//! never a guess.

mod disks;
mod polytope;
mod ridges;
mod round;
mod start;
mod storage;

use core::fmt;

use crate::closure::{force_closure, wrench::centroid, Closure, WrenchCertificate};
use crate::contact::Grasp;
use crate::error::Error;
use crate::math::Vec3;
use disks::Disks;
use polytope::{Polytope, Step};
use round::{f32_down, f32_up, Point};

/// Parameters of the measure: the reference point and torque scale of the
/// wrench disks, the relative tolerance of the interval and the cap on
/// refinement steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QualityConfig {
    /// Reference point `c` torques are taken about.
    pub center: Vec3,
    /// Torque scale `L` (torques are divided by it); finite, `> 0`.
    pub torque_scale: f32,
    /// Stop when `upper − lower <= tolerance·upper`; finite, `> 0`.
    pub tolerance: f32,
    /// Most refinement steps (each adds one disk point to the polytope).
    pub max_iterations: u32,
}

impl QualityConfig {
    /// Default relative tolerance.
    pub const DEFAULT_TOLERANCE: f32 = 1e-3;
    /// Default cap on refinement steps: what the polytope's vertex
    /// capacity allows.
    pub const DEFAULT_MAX_ITERATIONS: u32 = (polytope::MAX_VERTICES - 7) as u32;

    /// The defaults for `grasp`: the contact centroid as reference point,
    /// the largest contact distance from it as torque scale (1 when all
    /// contacts coincide), [`QualityConfig::DEFAULT_TOLERANCE`] and
    /// [`QualityConfig::DEFAULT_MAX_ITERATIONS`].
    pub fn for_grasp(grasp: &Grasp) -> QualityConfig {
        let center = centroid(grasp);
        let mut largest = 0.0f64;
        for c in &grasp.contacts {
            let d = c.position - center;
            let d2 = [d.x, d.y, d.z]
                .iter()
                .map(|&v| f64::from(v) * f64::from(v))
                .sum::<f64>();
            largest = largest.max(round::sqrt(d2));
        }
        let scale = largest as f32;
        QualityConfig {
            center,
            torque_scale: if scale > 0.0 && scale.is_finite() {
                scale
            } else {
                1.0
            },
            tolerance: QualityConfig::DEFAULT_TOLERANCE,
            max_iterations: QualityConfig::DEFAULT_MAX_ITERATIONS,
        }
    }

    /// Checks the parameters.
    pub fn validate(&self) -> Result<(), QualityError> {
        if !self.center.is_finite() {
            return Err(QualityError::NonFiniteCenter);
        }
        if !(self.torque_scale > 0.0 && self.torque_scale.is_finite()) {
            return Err(QualityError::InvalidTorqueScale);
        }
        if !(self.tolerance > 0.0 && self.tolerance.is_finite()) {
            return Err(QualityError::InvalidTolerance);
        }
        Ok(())
    }
}

/// Why [`quality`] refused its input.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum QualityError {
    /// The grasp is invalid (see [`Error`]).
    Grasp(Error),
    /// The reference point is NaN or infinite.
    NonFiniteCenter,
    /// The torque scale is not a finite positive number.
    InvalidTorqueScale,
    /// The tolerance is not a finite positive number.
    InvalidTolerance,
}

impl From<Error> for QualityError {
    fn from(e: Error) -> QualityError {
        QualityError::Grasp(e)
    }
}

impl fmt::Display for QualityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            QualityError::Grasp(e) => write!(f, "{e}"),
            QualityError::NonFiniteCenter => {
                write!(f, "quality reference point is NaN or infinite")
            }
            QualityError::InvalidTorqueScale => {
                write!(f, "torque scale must be finite and positive")
            }
            QualityError::InvalidTolerance => write!(f, "tolerance must be finite and positive"),
        }
    }
}

#[cfg(feature = "std")]
extern crate std;

#[cfg(feature = "std")]
impl std::error::Error for QualityError {}

/// Why the refinement stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum QualityExit {
    /// `upper − lower <= tolerance·upper` (also the exact `[0, 0]` of a
    /// grasp proved not force closure).
    Converged = 0,
    /// A fixed capacity of the polytope (vertices, facets, horizon) would
    /// be exceeded.
    Capacity = 1,
    /// `max_iterations` steps were taken.
    IterationCap = 2,
    /// No certified progress is possible: no starting simplex contains the
    /// origin provably (the origin is on, or within rounding of, the
    /// boundary of W), or a step met rounding it cannot certify.
    Degenerate = 3,
}

/// The certified interval of ε.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quality {
    /// Certified lower bound of ε (0 when nothing better is proved).
    pub lower: f32,
    /// Certified upper bound of ε: `h_W(direction)`, rounded upward.
    pub upper: f32,
    /// The complete test's answer ([`crate::closure::force_closure`]).
    pub force_closure: bool,
    /// Why the refinement stopped.
    pub exit: QualityExit,
    /// Refinement steps taken.
    pub iterations: u32,
    /// The witness of `upper`: a unit `(a, b)` (force part, then the part
    /// paired with torques divided by the torque scale) with
    /// `h_W(direction) <= upper`.
    pub direction: [f32; 6],
    /// The complete test's certificate when the grasp is not force closure.
    pub certificate: Option<WrenchCertificate>,
}

impl Quality {
    /// Does the interval meet the tolerance?
    pub fn converged(&self, tolerance: f32) -> bool {
        interval_converged(
            f64::from(self.lower),
            f64::from(self.upper),
            f64::from(tolerance),
        )
    }
}

/// `upper − lower <= tolerance·upper` (false on NaN).
fn interval_converged(lower: f64, upper: f64, tolerance: f64) -> bool {
    upper - lower <= tolerance * upper
}

/// The Ferrari–Canny L1 measure ε of `grasp` as a certified interval (see
/// the [module docs](self)).
///
/// ```
/// use graspspan::{quality, Contact, Grasp, QualityConfig, Vec3};
/// let p = [Vec3::new(1.0, 1.0, 1.0), Vec3::new(1.0, -1.0, -1.0),
///          Vec3::new(-1.0, 1.0, -1.0), Vec3::new(-1.0, -1.0, 1.0)];
/// let grasp = Grasp::new(p.map(|p| Contact::new(p, -p, 0.5)));
/// let q = quality(&grasp, &QualityConfig::for_grasp(&grasp))?;
/// assert!(q.force_closure && q.lower > 0.0 && q.lower <= q.upper);
/// assert!(q.upper - q.lower <= 1e-3 * q.upper);
/// # Ok::<(), graspspan::QualityError>(())
/// ```
pub fn quality(grasp: &Grasp, config: &QualityConfig) -> Result<Quality, QualityError> {
    quality_in(&mut QualityWorkspace::new(), grasp, config)
}

/// The polytope storage of [`quality`] (about 0.8 MB: up to 4,096
/// facets), for callers that keep one (in a `static`, a long-lived frame
/// or a box), such as threads with smaller stacks; [`quality`] makes a
/// fresh one on the stack (without writing its buffers, `storage`).
pub struct QualityWorkspace {
    polytope: Polytope,
}

impl QualityWorkspace {
    /// An empty workspace.
    pub fn new() -> QualityWorkspace {
        QualityWorkspace {
            polytope: Polytope::new(),
        }
    }
}

impl Default for QualityWorkspace {
    fn default() -> QualityWorkspace {
        QualityWorkspace::new()
    }
}

/// [`quality`] in a caller's workspace (same answers: nothing of an
/// earlier call is reused but the storage).
pub fn quality_in(
    workspace: &mut QualityWorkspace,
    grasp: &Grasp,
    config: &QualityConfig,
) -> Result<Quality, QualityError> {
    config.validate()?;
    let witness = match force_closure(grasp)? {
        Closure::NotForceClosure { certificate } => {
            return Ok(not_force_closure(certificate, config));
        }
        Closure::ForceClosure { witness } => Some(witness),
        Closure::Undecided => None,
    };
    let disks = Disks::new(grasp, config.center, config.torque_scale);
    let mut interval = Interval::new();
    let polytope = &mut workspace.polytope;
    let started = start::simplex(&disks, witness.as_ref())
        .is_some_and(|s| polytope.start(&s.points, &s.normals));
    if !started {
        interval.probe_axes(&disks);
        return Ok(interval.finish(QualityExit::Degenerate, 0));
    }
    Ok(refine(&disks, polytope, config, interval))
}

/// Subgradient steps of [`Interval::polish`] per refinement step (each a
/// few support evaluations: little next to a step's facets).
const POLISH_STEPS: usize = 4;

/// [`Interval::polish`] runs once the interval is within this many
/// tolerances (fewest instructions on the Table I grasps among 10, 50 and
/// 200 at tolerance 1e-3, for the same steps).
const POLISH_WITHIN: f64 = 50.0;

/// The best certified bounds so far and the upper bound's witness.
struct Interval {
    lower: f64,
    upper: f64,
    direction: [f32; 6],
}

impl Interval {
    fn new() -> Interval {
        Interval {
            lower: 0.0,
            upper: f64::INFINITY,
            direction: [0.0; 6],
        }
    }

    /// Takes `u` (rounded to f32, the reported witness) as a candidate
    /// upper-bound direction.
    fn offer_direction(&mut self, disks: &Disks, u: &Point) {
        let length = round::norm(u);
        let witness: [f32; 6] = u.map(|x| (x / length) as f32);
        let bound = disks.upper_bound(&witness.map(f64::from));
        if bound < self.upper {
            self.upper = bound;
            self.direction = witness;
        }
    }

    /// Tries to lower `upper` by subgradient steps on the sphere from the
    /// best witness so far: at a unit `u` with support point `s`, `s − h u`
    /// (`h = s·u`) is a subgradient of `h_W` along the sphere, and the step
    /// length is half of Polyak's, `(h − lower)/(2|s − h u|²)`, with the
    /// certified `lower <= ε` as the target (a step suited to the kinked
    /// minimum of `h_W` on the sphere, where several disks are active;
    /// halved because `lower` undershoots ε while the interval is wide,
    /// which measured fewer refinement steps than the full one). Each iterate
    /// is an f32 witness and its `h` the certified bound there, so every
    /// iterate is a candidate at no extra cost; a step that does not lower
    /// it is retried at a quarter of its length. A heuristic for the
    /// witness only: the bounds it keeps are certified like any other, so
    /// the search can only tighten the interval.
    fn polish(&mut self, disks: &Disks) {
        let mut u = self.direction.map(f64::from);
        let (mut h, mut s) = disks.bound_and_point(&u);
        let mut scale = 1.0f64;
        for _ in 0..POLISH_STEPS {
            let mut g = s;
            for (x, y) in g.iter_mut().zip(u.iter()) {
                *x -= h * y;
            }
            let gg = round::dot(&g, &g);
            let gap = 0.5 * (h - self.lower.max(0.0));
            if !(gg > 0.0 && gap > 0.0 && gap.is_finite()) {
                return;
            }
            let alpha = scale * gap / gg;
            let mut v = u;
            for (x, y) in v.iter_mut().zip(g.iter()) {
                *x -= alpha * y;
            }
            let length = round::norm(&v);
            if !(length > 0.0 && length.is_finite()) {
                return;
            }
            let witness: [f32; 6] = v.map(|x| (x / length) as f32);
            let w = witness.map(f64::from);
            let (bound, point) = disks.bound_and_point(&w);
            if bound < h {
                if bound < self.upper {
                    self.upper = bound;
                    self.direction = witness;
                }
                (u, h, s) = (w, bound, point);
                scale = 1.0;
            } else {
                scale *= 0.25;
            }
        }
    }

    /// Upper bounds from the twelve axis directions (when no polytope can
    /// be started).
    fn probe_axes(&mut self, disks: &Disks) {
        for k in 0..12usize {
            let mut u = [0.0f64; 6];
            if let Some(x) = u.get_mut(k % 6) {
                *x = if k < 6 { 1.0 } else { -1.0 };
            }
            self.offer_direction(disks, &u);
        }
    }

    fn converged(&self, tolerance: f64) -> bool {
        interval_converged(
            f64::from(f32_down(self.lower)),
            f64::from(f32_up(self.upper)),
            tolerance,
        )
    }

    fn finish(&self, exit: QualityExit, iterations: u32) -> Quality {
        Quality {
            lower: f32_down(self.lower.max(0.0)),
            upper: f32_up(self.upper),
            force_closure: true,
            exit,
            iterations,
            direction: self.direction,
            certificate: None,
        }
    }
}

/// Expanding-polytope steps towards the nearest facet until the interval
/// meets the tolerance (or a cap, or rounding, stops it).
fn refine(
    disks: &Disks,
    polytope: &mut Polytope,
    config: &QualityConfig,
    mut interval: Interval,
) -> Quality {
    let tolerance = f64::from(config.tolerance);
    let mut iterations = 0u32;
    loop {
        // Every facet's bound is finite by construction; a facet without
        // one would leave the polytope's lower bound unproved.
        let Some((seed, plane)) = polytope.nearest().filter(|(_, p)| p.lower.is_finite()) else {
            return interval.finish(QualityExit::Degenerate, iterations);
        };
        interval.lower = interval.lower.max(plane.lower - disks.vertex_error);
        interval.offer_direction(disks, &plane.normal);
        // The witness search pays only once the polytope's bound is near:
        // until then the lower bound, not the upper, keeps the interval
        // wide.
        if interval_converged(interval.lower, interval.upper, POLISH_WITHIN * tolerance) {
            interval.polish(disks);
        }
        if interval.converged(tolerance) {
            return interval.finish(QualityExit::Converged, iterations);
        }
        if iterations >= config.max_iterations {
            return interval.finish(QualityExit::IterationCap, iterations);
        }
        let p = disks.farthest(&plane.normal);
        match polytope.grow(seed, p, interval.upper) {
            Step::Grown => iterations += 1,
            Step::Capacity => return interval.finish(QualityExit::Capacity, iterations),
            Step::Degenerate => return interval.finish(QualityExit::Degenerate, iterations),
        }
    }
}

/// `[0, 0]` with the complete test's certificate; the witness is the
/// certificate's direction, negated and brought to the measure's reference
/// point and torque scale (`h_W` of it is 0 up to the certificate's slack).
fn not_force_closure(certificate: WrenchCertificate, config: &QualityConfig) -> Quality {
    let c = certificate.rescaled();
    let a = c.force + c.torque.cross(config.center - c.origin);
    let b = c.torque * config.torque_scale;
    let d = [a.x, a.y, a.z, b.x, b.y, b.z].map(f64::from);
    let length = round::norm(&d);
    let direction = if length > 0.0 && length.is_finite() {
        d.map(|x| (-x / length) as f32)
    } else {
        [0.0; 6]
    };
    Quality {
        lower: 0.0,
        upper: 0.0,
        force_closure: false,
        exit: QualityExit::Converged,
        iterations: 0,
        direction,
        certificate: Some(certificate),
    }
}
