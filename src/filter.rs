//! Section III: the heuristic filter. A force-closure grasp's wrenches
//! positively span R^6, so their projections must span every subspace: the
//! four friction cones must span the force space (Section IV), and for each
//! contact `K` the torque sets of the other three contacts about `p_K` (where
//! `K`'s own torque set is `{0}`) must span the torque space (Section V).
//! A grasp failing any of the five tests is certainly not force closure, and
//! every failure comes with its certificate.

use crate::certificate::{levers_about, placeholder_lever, LeverCone, Span};
use crate::cone::FrictionCone;
use crate::contact::Grasp;
use crate::error::Error;
use crate::force::cones_span;
use crate::math::Vec3;
use crate::torque::lever_cones_span;

/// The verdicts of all five tests of the filter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FilterReport {
    /// Section IV: do the four friction cones span R^3?
    pub forces: Span,
    /// Section V: `torques[k]` — do the torque sets about contact `k`'s
    /// position span R^3? Its certificate is a direction `v` about origin
    /// `p_k`.
    pub torques: [Span; 4],
}

impl FilterReport {
    /// True when all five tests span: the grasp may be force closure.
    #[inline]
    pub fn passes(&self) -> bool {
        self.forces.spans() && self.torques.iter().all(Span::spans)
    }
}

/// The first test that rejected a grasp, with its certificate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rejection {
    /// The friction cones do not span R^3 (Section IV); `v` separates them.
    Forces(Vec3),
    /// The torque sets about contact `about` do not span R^3 (Section V);
    /// `certificate` separates them (torques about `p_about`).
    Torques {
        /// Index of the contact the torques are taken about.
        about: usize,
        /// The separating direction.
        certificate: Vec3,
    },
}

/// The filter with early exit: `None` when all five tests span (the grasp
/// may be force closure), else the first rejection and its certificate.
pub fn first_rejection(grasp: &Grasp) -> Result<Option<Rejection>, Error> {
    let prepared = Prepared::new(grasp)?;
    if let Some(v) = cones_span(&prepared.cones).certificate() {
        return Ok(Some(Rejection::Forces(v)));
    }
    for about in 0..4 {
        if let Some(certificate) = prepared.torques_about(about)?.certificate() {
            return Ok(Some(Rejection::Torques { about, certificate }));
        }
    }
    Ok(None)
}

/// The filter: `false` proves the grasp is not force closure; `true` means
/// it may be. Stops at the first failing test.
///
/// ```
/// use graspspan::{filter, Contact, Grasp, Vec3};
/// // Four fingers at the vertices of a regular tetrahedron, pressing toward
/// // its centre with mu = 0.5: a force-closure grasp passes.
/// let p = [Vec3::new(1.0, 1.0, 1.0), Vec3::new(1.0, -1.0, -1.0),
///          Vec3::new(-1.0, 1.0, -1.0), Vec3::new(-1.0, -1.0, 1.0)];
/// let grasp = Grasp::new(p.map(|p| Contact::new(p, -p, 0.5)));
/// assert_eq!(filter(&grasp), Ok(true));
/// ```
pub fn filter(grasp: &Grasp) -> Result<bool, Error> {
    Ok(first_rejection(grasp)?.is_none())
}

/// All five tests, with their certificates.
pub fn filter_report(grasp: &Grasp) -> Result<FilterReport, Error> {
    let prepared = Prepared::new(grasp)?;
    let forces = cones_span(&prepared.cones);
    let mut torques = [Span::Spans; 4];
    for (k, t) in torques.iter_mut().enumerate() {
        *t = prepared.torques_about(k)?;
    }
    Ok(FilterReport { forces, torques })
}

/// A validated grasp with its cones built once.
struct Prepared {
    positions: [Vec3; 4],
    cones: [FrictionCone; 4],
}

impl Prepared {
    fn new(grasp: &Grasp) -> Result<Prepared, Error> {
        grasp.validate()?;
        let mut cones = [FrictionCone::PLACEHOLDER; 4];
        for (i, (cone, c)) in cones.iter_mut().zip(grasp.contacts.iter()).enumerate() {
            *cone = FrictionCone::of_valid_contact(c, i)?;
        }
        Ok(Prepared {
            positions: grasp.contacts.map(|c| c.position),
            cones,
        })
    }

    /// Section V about contact `k`: the other three sets (contact `k`'s own
    /// is `{0}` and drops out).
    fn torques_about(&self, k: usize) -> Result<Span, Error> {
        let origin = self.positions.get(k).copied().unwrap_or(Vec3::ZERO);
        let mut levers: [LeverCone; 4] = [placeholder_lever(); 4];
        let n = levers_about(&self.cones, &self.positions, origin, &mut levers)?;
        Ok(lever_cones_span(levers.get(..n).unwrap_or(&[])))
    }
}

/// The filter over many grasps: `passes[i]` answers for `grasps[i]`. Every
/// grasp is processed; an invalid grasp gets `false` and the first error is
/// returned after the whole batch. Slices of different lengths are refused
/// with [`Error::InvalidCount`] before anything is written.
pub fn filter_batch(grasps: &[Grasp], passes: &mut [bool]) -> Result<(), Error> {
    if grasps.len() != passes.len() {
        return Err(Error::InvalidCount {
            count: passes.len(),
        });
    }
    let mut first_error = None;
    for (grasp, pass) in grasps.iter().zip(passes.iter_mut()) {
        *pass = match filter(grasp) {
            Ok(p) => p,
            Err(e) => {
                first_error = first_error.or(Some(e));
                false
            }
        };
    }
    match first_error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}
