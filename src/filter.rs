//! Section III: the heuristic filter. A force-closure grasp's wrenches
//! positively span R^6, so their projections must span every subspace: the
//! four friction cones must span the force space (Section IV), and for each
//! contact `K` the torque sets of the other three contacts about `p_K` (where
//! `K`'s own torque set is `{0}`) must span the torque space (Section V).
//! A grasp failing any of the five tests is certainly not force closure, and
//! every failure comes with its certificate.

use crate::certificate::{levers_about, placeholder_lever, LeverCone, Span};
use crate::cone::{FourCones, FrictionCone};
use crate::contact::Grasp;
use crate::error::Error;
use crate::fans;
use crate::force;
use crate::math::lanes::{any, or, Mask, V3s};
use crate::math::Vec3;
use crate::screen::{pick, Block, Contacts, Levers, OTHERS};
use crate::torque;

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
/// may be force closure), else a rejection and its certificate.
///
/// The order: the first cheap certificates (the screen of the crate's
/// `screen` module: the force test's, then the torque tests'); the force
/// test's quick "spans" proof, its further cheap certificates and its
/// exhaustive search; then the torque tests about `p_0..p_3`: their quick
/// proofs, further cheap certificates and searches. Where the target has
/// 128-bit float vectors (x86_64, aarch64) each step of the torque tests is
/// formed for all four at once, and their further certificates come before
/// their quick proofs; elsewhere each test runs its steps in turn. The
/// rejection returned is the first one found in that order (within one
/// step, the lowest test), so a grasp that several tests reject may be
/// reported by any of them; the verdicts do not depend on the order.
pub fn first_rejection(grasp: &Grasp) -> Result<Option<Rejection>, Error> {
    if !FOUR_LANES {
        grasp.validate()?;
        let block = Block::<1>::of_grasps(&[grasp]);
        if let Some(rejection) = one_by_one::first_candidates(&block) {
            return Ok(Some(rejection));
        }
        return one_by_one::staged_rejection(grasp, &block);
    }
    let contacts = Contacts::of(grasp);
    if !contacts.valid() {
        grasp.validate()?;
    }
    if let Some(v) = accepted_force(contacts.force_certificate()) {
        return Ok(Some(Rejection::Forces(v)));
    }
    let block = Block::of_contacts(&contacts);
    let levers = block.levers(0);
    let torques = block.torque_certificate(&levers);
    if let Some(rejection) = (0..4).find_map(|about| {
        accepted(&torques, about).map(|certificate| Rejection::Torques { about, certificate })
    }) {
        return Ok(Some(rejection));
    }
    staged_rejection(grasp, &block, &levers)
}

/// Whether the five tests' cheap candidates and quick proofs are formed four
/// at a time ([`Block::of_origins`], the crate's `fans`): where the target
/// has 128-bit float vectors (x86 with SSE2, aarch64, arm with NEON), so
/// that four lanes cost about one, and one branch follows four tests instead
/// of four. Elsewhere (microcontrollers' scalar FPUs) four lanes would cost
/// four times one in time and code, so the tests run one at a time.
pub(crate) const FOUR_LANES: bool = cfg!(any(
    target_arch = "x86_64",
    all(target_arch = "x86", target_feature = "sse2"),
    target_arch = "aarch64",
    all(target_arch = "arm", target_feature = "neon")
));

/// The unit certificate in lane `l` of a screen answer, if accepted.
#[inline]
fn accepted<const L: usize>((v, ok): &(V3s<L>, Mask<L>), l: usize) -> Option<Vec3> {
    if ok.get(l).is_some_and(|&ok| ok != 0) {
        v.lane(l).normalized()
    } else {
        None
    }
}

/// The unit force certificate of [`Contacts::force_certificate`], if
/// accepted.
#[inline]
fn accepted_force((v, ok): (Vec3, bool)) -> Option<Vec3> {
    if ok {
        v.normalized()
    } else {
        None
    }
}

/// The five tests in order on a validated grasp whose first candidates
/// failed (`levers`: its block's `levers(0)`). Inlined always, so that the
/// AVX2 builds of [`filter`] and of the batch hold it.
#[inline(always)]
fn staged_rejection(
    grasp: &Grasp,
    block: &Block<4>,
    levers: &Levers<4>,
) -> Result<Option<Rejection>, Error> {
    let (prepared, four) = Prepared::with_lanes(grasp, block)?;
    if let Some(v) = prepared.forces_four(block, &four).certificate() {
        return Ok(Some(Rejection::Forces(v)));
    }
    // The torque tests' further candidates, all four at once, before their
    // quick proofs: most grasps that reach this point and do not span are
    // rejected by one, and a test that a candidate rejects cannot span.
    let further = block.torque_certificate_extra(levers);
    if let Some(rejection) = (0..4).find_map(|about| {
        accepted(&further, about).map(|certificate| Rejection::Torques { about, certificate })
    }) {
        return Ok(Some(rejection));
    }
    let quick = Prepared::quick_torques(levers, &four);
    for (about, &quick) in quick.iter().enumerate() {
        if quick {
            continue;
        }
        if let Some(certificate) = prepared.torques(about)?.certificate() {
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
    if !FOUR_LANES {
        grasp.validate()?;
        let block = Block::<1>::of_grasps(&[grasp]);
        return Ok(one_by_one::first_candidates(&block).is_none()
            && one_by_one::staged_rejection(grasp, &block)?.is_none());
    }
    #[cfg(all(target_arch = "x86_64", not(target_feature = "avx2"), not(miri)))]
    if wide::available() {
        return wide::filter(grasp);
    }
    filter_in_lanes(grasp)
}

/// [`filter`] where the target has 128-bit float vectors (inlined always,
/// so that the AVX2 build of the crate's `wide` module holds it).
#[inline(always)]
fn filter_in_lanes(grasp: &Grasp) -> Result<bool, Error> {
    // The first candidates: the force test's (lane 0), then the four torque
    // tests' together, so that one branch follows each (one branch for all
    // five measured slower: the force test alone rejects about half, and
    // needs no levers).
    let contacts = Contacts::of(grasp);
    if !contacts.valid() {
        grasp.validate()?;
    }
    if contacts.force_certificate().1 {
        return Ok(false);
    }
    let block = Block::of_contacts(&contacts);
    let levers = block.levers(0);
    if any(&block.torque_certificate(&levers).1) {
        return Ok(false);
    }
    Ok(staged_rejection(grasp, &block, &levers)?.is_none())
}

/// All five tests, with their certificates.
pub fn filter_report(grasp: &Grasp) -> Result<FilterReport, Error> {
    grasp.validate()?;
    if !FOUR_LANES {
        return one_by_one::report(grasp);
    }
    let contacts = Contacts::of(grasp);
    let block = Block::of_contacts(&contacts);
    let (prepared, four) = Prepared::with_lanes(grasp, &block)?;
    let forces = match accepted_force(contacts.force_certificate()) {
        Some(certificate) => Span::DoesNotSpan { certificate },
        None => prepared.forces_four(&block, &four),
    };
    let levers = block.levers(0);
    let (first, further) = (
        block.torque_certificate(&levers),
        block.torque_certificate_extra(&levers),
    );
    // The quick proofs only for a test no candidate rejects, formed once
    // (all four lanes) when the first such test asks.
    let mut quick = None;
    let mut torques = [Span::Spans; 4];
    for (k, t) in torques.iter_mut().enumerate() {
        *t = match accepted(&first, k).or_else(|| accepted(&further, k)) {
            Some(certificate) => Span::DoesNotSpan { certificate },
            None if *pick(
                quick.get_or_insert_with(|| Prepared::quick_torques(&levers, &four)),
                k,
            ) =>
            {
                Span::Spans
            }
            None => prepared.torques(k)?,
        };
    }
    Ok(FilterReport { forces, torques })
}

/// A validated grasp with its cones built once.
struct Prepared<'a> {
    grasp: &'a Grasp,
    cones: [FrictionCone; 4],
}

impl<'a> Prepared<'a> {
    /// The cones of a grasp that passed [`Grasp::validate`].
    fn new(grasp: &'a Grasp) -> Result<Prepared<'a>, Error> {
        let mut cones = [FrictionCone::PLACEHOLDER; 4];
        for (i, (cone, c)) in cones.iter_mut().zip(grasp.contacts.iter()).enumerate() {
            *cone = FrictionCone::of_valid_contact(c, i)?;
        }
        Ok(Prepared { grasp, cones })
    }

    /// The cones of a validated grasp and its [`Block::of_origins`] block,
    /// formed four at a time from the block's normals (the same values as
    /// [`Prepared::new`]), and in lanes for the quick proofs.
    fn with_lanes(grasp: &'a Grasp, block: &Block<4>) -> Result<(Prepared<'a>, FourCones), Error> {
        let (normals, squared) = block.first_normals();
        let mu = [0, 1, 2, 3].map(|i| pick(&grasp.contacts, i).mu);
        if let Some(four) = FourCones::of_normals(normals, squared, &mu) {
            return Ok((
                Prepared {
                    grasp,
                    cones: four.cones(),
                },
                four,
            ));
        }
        let prepared = Prepared::new(grasp)?;
        let four = FourCones::of(&prepared.cones);
        Ok((prepared, four))
    }

    /// The quick proofs of the four torque tests, in four lanes, with the
    /// levers of the grasp's [`Block::of_origins`] block (`levers(0)`).
    /// The wrapper is inlined always, into the AVX2 build of [`filter`] too
    /// (28 fewer instructions on a grasp that passes all five tests); the
    /// proofs themselves stay one out-of-line baseline function, which
    /// measured fewer instructions than inlining them whole into the AVX2
    /// build (3,009 against 3,059 a passing grasp on Spot) or calling
    /// `fans::quick_about_each` directly (2 % more: the compiler lays the
    /// proofs out differently).
    #[inline(always)]
    fn quick_torques(levers: &Levers<4>, cones: &FourCones) -> [bool; 4] {
        fans::quick_about_each(levers, cones)
    }

    /// Section IV after the first candidate: Lemmas 4.2 and 3.1, the
    /// further cheap candidates, then the exhaustive search.
    fn forces<const L: usize>(&self, block: &Block<L>) -> Span {
        if force::spans_quickly(&self.cones) {
            return Span::Spans;
        }
        self.forces_after_quick(block)
    }

    /// [`Prepared::forces`] with the cones also in lanes (`four`).
    fn forces_four(&self, block: &Block<4>, four: &FourCones) -> Span {
        if force::spans_quickly_four(&self.cones, four) {
            return Span::Spans;
        }
        self.forces_after_quick(block)
    }

    /// Section IV once the quick proofs have failed.
    #[inline(always)]
    fn forces_after_quick<const L: usize>(&self, block: &Block<L>) -> Span {
        match accepted(&block.force_certificate_extra(), 0) {
            Some(certificate) => Span::DoesNotSpan { certificate },
            None => force::search(&self.cones),
        }
    }

    /// Section V about contact `k` once its cheap candidates have failed and
    /// its four-lane quick proof has not proven it (contact `k`'s own set is
    /// `{0}` and drops out): the quick proofs on rescaled levers, where the
    /// levers are far from 1, then the exhaustive search.
    fn torques(&self, k: usize) -> Result<Span, Error> {
        let position = |j| pick(&self.grasp.contacts, j).position;
        let origin = position(k);
        let others = pick(&OTHERS, k).map(|j| position(j) - origin);
        // The quick proofs are homogeneous in each lever: on levers well
        // inside f32's range, rescaling them by powers of two (below)
        // changes no bit of their decision, so they are not repeated.
        let unscaled_in_range = others.iter().all(|r| {
            let rr = r.norm_squared();
            (1e-12..=1e12).contains(&rr)
        });
        let mut levers: [LeverCone; 4] = [placeholder_lever(); 4];
        let positions = self.grasp.contacts.map(|c| c.position);
        let n = levers_about(&self.cones, &positions, origin, &mut levers)?;
        let levers = levers.get(..n).unwrap_or(&[]);
        if !unscaled_in_range && torque::spans_quickly(levers) {
            return Ok(Span::Spans);
        }
        Ok(torque::search(levers))
    }
}

/// Grasps per block of the screen in [`filter_batch`]: four f32 lanes fill
/// one SSE or NEON register.
pub const BATCH_LANES: usize = 8;

/// The filter over many grasps: `passes[i]` answers for `grasps[i]`, exactly
/// as [`filter`] would. Every grasp is processed; an invalid grasp gets
/// `false` and the first error is returned after the whole batch. Slices of
/// different lengths are refused with [`Error::LengthMismatch`] before
/// anything is written.
///
/// Grasps go through the first cheap certificate of each of the five tests
/// [`BATCH_LANES`] at a time, in structure-of-arrays lanes that the compiler
/// vectorises (on x86_64 processors with AVX2, detected at run time, in
/// 256-bit registers), validated in the same lanes, stopping as soon as
/// every lane is rejected; only the survivors (typically about a tenth) take
/// the rest of the filter one by one. The lanes compute bit for bit what the
/// single call computes, so the answers are identical.
pub fn filter_batch(grasps: &[Grasp], passes: &mut [bool]) -> Result<(), Error> {
    if grasps.len() != passes.len() {
        return Err(Error::LengthMismatch {
            inputs: grasps.len(),
            outputs: passes.len(),
        });
    }
    #[cfg(all(target_arch = "x86_64", not(target_feature = "avx2"), not(miri)))]
    if wide::available() {
        return wide::blocks(grasps, passes);
    }
    blocks(grasps, passes)
}

/// [`filter_batch`] on slices of equal length, block by block.
#[inline(always)]
fn blocks(grasps: &[Grasp], passes: &mut [bool]) -> Result<(), Error> {
    let mut first_error = None;
    for (block, out) in grasps
        .chunks(BATCH_LANES)
        .zip(passes.chunks_mut(BATCH_LANES))
    {
        if let Err(e) = filter_block(block, out) {
            first_error = first_error.or(Some(e));
        }
    }
    first_error.map_or(Ok(()), Err)
}

/// The batch's screen in 256-bit registers on x86_64 processors that have
/// AVX2, chosen at run time in builds for the baseline instruction set:
/// eight lanes are then one register instead of two. The same IEEE
/// operations in the same order (no fused multiply-add is enabled), so the
/// answers are those of the baseline code, bit for bit; the rest of the
/// filter (the survivors' staged tests) is the baseline code.
#[cfg(all(target_arch = "x86_64", not(target_feature = "avx2"), not(miri)))]
#[allow(unsafe_code)]
mod wide {
    use core::sync::atomic::{AtomicU8, Ordering};

    use crate::contact::Grasp;
    use crate::error::Error;

    /// 0: not yet asked; 1: no AVX2; 2: AVX2.
    static AVX2: AtomicU8 = AtomicU8::new(0);

    /// Does this processor have AVX2, enabled by the operating system?
    /// (Asked once, then remembered.)
    pub(super) fn available() -> bool {
        match AVX2.load(Ordering::Relaxed) {
            0 => {
                let found = detect();
                AVX2.store(if found { 2 } else { 1 }, Ordering::Relaxed);
                found
            }
            state => state == 2,
        }
    }

    /// CPUID leaf 7 reports AVX2, leaf 1 reports AVX and OSXSAVE, and
    /// XCR0 has the XMM and YMM state enabled (bits 1 and 2).
    #[allow(unused_unsafe)]
    fn detect() -> bool {
        use core::arch::x86_64::{__cpuid, __cpuid_count, _xgetbv};
        const OSXSAVE_AND_AVX: u32 = (1 << 27) | (1 << 28);
        // SAFETY: CPUID exists on every x86_64 processor; XGETBV is run only
        // after CPUID reports OSXSAVE, i.e. that the OS has enabled it.
        unsafe {
            if __cpuid(0).eax < 7 || __cpuid(1).ecx & OSXSAVE_AND_AVX != OSXSAVE_AND_AVX {
                return false;
            }
            _xgetbv(0) & 0b110 == 0b110 && __cpuid_count(7, 0).ebx & (1 << 5) != 0
        }
    }

    /// [`super::filter`] compiled for AVX2 (three-operand instructions,
    /// fewer register copies); call only where [`available`].
    pub(super) fn filter(grasp: &Grasp) -> Result<bool, Error> {
        // SAFETY: `filter` calls this only after `available()` returned
        // true, so the processor executes AVX2 instructions.
        unsafe { filter_avx2(grasp) }
    }

    #[target_feature(enable = "avx2")]
    unsafe fn filter_avx2(grasp: &Grasp) -> Result<bool, Error> {
        super::filter_in_lanes(grasp)
    }

    /// [`super::blocks`] compiled for AVX2; call only where [`available`].
    pub(super) fn blocks(grasps: &[Grasp], passes: &mut [bool]) -> Result<(), Error> {
        // SAFETY: `filter_batch` calls this only after `available()`
        // returned true, so the processor executes AVX2 instructions.
        unsafe { blocks_avx2(grasps, passes) }
    }

    #[target_feature(enable = "avx2")]
    unsafe fn blocks_avx2(grasps: &[Grasp], passes: &mut [bool]) -> Result<(), Error> {
        super::blocks(grasps, passes)
    }
}

/// [`filter_batch`] on at most [`BATCH_LANES`] grasps: validation, the
/// screen's first candidates on all lanes at once, then the rest of the
/// filter on the survivors. (Inlined always on x86_64, so that the AVX2
/// build of [`blocks`] holds the screen.)
#[cfg_attr(target_arch = "x86_64", inline(always))]
fn filter_block(grasps: &[Grasp], passes: &mut [bool]) -> Result<(), Error> {
    let mut first_error = None;
    passes.iter_mut().for_each(|p| *p = false);
    let Some(filler) = grasps.first() else {
        return Ok(());
    };
    // Lanes past the end repeat the first grasp; they, and lanes holding an
    // invalid grasp, count as rejected: their results are never read (an
    // invalid grasp's lanes compute on its values, harmlessly).
    let mut lanes = [filler; BATCH_LANES];
    for (slot, g) in lanes.iter_mut().zip(grasps) {
        *slot = g;
    }
    let block = Block::<BATCH_LANES>::of_any_grasps(&lanes);
    // Validity in lanes, with `Grasp::validate`'s operations; the error of
    // a lane that fails comes from `validate` itself.
    let mut rejected: Mask<BATCH_LANES> = [u32::MAX; BATCH_LANES];
    for ((r, g), &valid) in rejected.iter_mut().zip(grasps).zip(&block.valid) {
        if valid != 0 {
            *r = 0;
        } else if let Err(e) = g.validate() {
            first_error = first_error.or(Some(e));
        } else {
            *r = 0;
        }
    }
    rejected = or(&rejected, &block.force_certificate().1);
    for about in 0..4 {
        if rejected.iter().all(|&r| r != 0) {
            break;
        }
        rejected = or(&rejected, &block.torque_certificate(&block.levers(about)).1);
    }
    for ((pass, g), &r) in passes.iter_mut().zip(grasps).zip(&rejected) {
        if r != 0 {
            continue;
        }
        let staged = if FOUR_LANES {
            let block = Block::of_origins(g);
            staged_rejection(g, &block, &block.levers(0))
        } else {
            one_by_one::staged_rejection(g, &Block::<1>::of_grasps(&[g]))
        };
        *pass = match staged {
            Ok(found) => found.is_none(),
            Err(e) => {
                first_error = first_error.or(Some(e));
                false
            }
        };
    }
    first_error.map_or(Ok(()), Err)
}

/// The five tests one at a time, on one-lane blocks: the layout for targets
/// without float vectors ([`FOUR_LANES`] false).
mod one_by_one {
    use super::{accepted, FilterReport, Prepared, Rejection};
    use crate::certificate::Span;
    use crate::contact::Grasp;
    use crate::error::Error;
    use crate::screen::{pick, Block, OTHERS};
    use crate::torque;

    /// The screen's first candidates, forces then torques about
    /// `p_0..p_3`: the first accepted one.
    #[inline]
    pub(super) fn first_candidates(block: &Block<1>) -> Option<Rejection> {
        accepted(&block.force_certificate(), 0)
            .map(Rejection::Forces)
            .or_else(|| {
                (0..4).find_map(|about| {
                    accepted(&block.torque_certificate(&block.levers(about)), 0)
                        .map(|certificate| Rejection::Torques { about, certificate })
                })
            })
    }

    /// The five tests in order on a validated grasp whose first candidates
    /// failed, each test as: its quick proof, its further candidates, its
    /// search.
    pub(super) fn staged_rejection(
        grasp: &Grasp,
        block: &Block<1>,
    ) -> Result<Option<Rejection>, Error> {
        let prepared = Prepared::new(grasp)?;
        if let Some(v) = prepared.forces(block).certificate() {
            return Ok(Some(Rejection::Forces(v)));
        }
        for about in 0..4 {
            if let Some(certificate) = torques(&prepared, block, about)?.certificate() {
                return Ok(Some(Rejection::Torques { about, certificate }));
            }
        }
        Ok(None)
    }

    /// All five tests, with their certificates.
    pub(super) fn report(grasp: &Grasp) -> Result<FilterReport, Error> {
        let block = Block::<1>::of_grasps(&[grasp]);
        let prepared = Prepared::new(grasp)?;
        let forces = match accepted(&block.force_certificate(), 0) {
            Some(certificate) => Span::DoesNotSpan { certificate },
            None => prepared.forces(&block),
        };
        let mut torques = [Span::Spans; 4];
        for (k, t) in torques.iter_mut().enumerate() {
            *t = match accepted(&block.torque_certificate(&block.levers(k)), 0) {
                Some(certificate) => Span::DoesNotSpan { certificate },
                None => self::torques(&prepared, &block, k)?,
            };
        }
        Ok(FilterReport { forces, torques })
    }

    /// The torque test about `p_k` after its first candidate.
    fn torques(prepared: &Prepared<'_>, block: &Block<1>, k: usize) -> Result<Span, Error> {
        let position = |j| pick(&prepared.grasp.contacts, j).position;
        let origin = position(k);
        let others = pick(&OTHERS, k).map(|j| (position(j) - origin, pick(&prepared.cones, j)));
        if torque::three_span_quickly(others) {
            return Ok(Span::Spans);
        }
        match accepted(&block.torque_certificate_extra(&block.levers(k)), 0) {
            Some(certificate) => Ok(Span::DoesNotSpan { certificate }),
            None => prepared.torques(k),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Contact;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// A vector with components uniform in [-1, 1).
    fn random_vector(rng: &mut ChaCha8Rng) -> Vec3 {
        Vec3::new(
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
        )
    }

    /// The one-test-at-a-time layout (the microcontrollers') gives every
    /// verdict the four-lane layout gives, test by test, with certificates
    /// the kernel's verifiers accept.
    #[test]
    fn both_layouts_give_the_same_verdicts() -> Result<(), Error> {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let (mut passing, mut total) = (0, 0);
        for i in 0..40_000 {
            let mut v = |scale: f32| random_vector(&mut rng) * scale;
            let mu = [0.0, 0.18, 0.5, 1.0, 3.0][i % 5];
            let spread = if i % 3 == 0 { 1e-3 } else { 1.0 };
            let g = Grasp::new(core::array::from_fn(|_| {
                let p = v(spread);
                Contact::new(p, v(1.0) - p, mu)
            }));
            let block = Block::<1>::of_grasps(&[&g]);
            let one = match one_by_one::first_candidates(&block) {
                Some(r) => Some(r),
                None => one_by_one::staged_rejection(&g, &block)?,
            };
            let four = first_rejection(&g)?;
            assert_eq!(one.is_none(), four.is_none(), "{g:?}");
            let (r1, r4) = (one_by_one::report(&g)?, filter_report(&g)?);
            assert_eq!(r1.forces.spans(), r4.forces.spans(), "{g:?}");
            for k in 0..4 {
                assert_eq!(r1.torques[k].spans(), r4.torques[k].spans(), "{g:?} {k}");
                if let Some(c) = r1.torques[k].certificate() {
                    let others: Vec<Contact> =
                        (0..4).filter(|&j| j != k).map(|j| g.contacts[j]).collect();
                    let origin = g.contacts[k].position;
                    assert_eq!(
                        crate::verify_torque_certificate(&others, origin, c),
                        Ok(true)
                    );
                }
            }
            if let Some(c) = r1.forces.certificate() {
                assert_eq!(crate::verify_force_certificate(&g.contacts, c), Ok(true));
            }
            passing += usize::from(one.is_none());
            total += 1;
        }
        assert!(
            passing > 1_000 && passing < total - 1_000,
            "{passing} of {total}"
        );
        Ok(())
    }

    /// The batch's AVX2 screen (where the processor has it) and its baseline
    /// code answer alike, and as `filter`, grasp for grasp.
    #[test]
    fn wide_and_baseline_batches_answer_as_the_filter() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut v = |scale: f32| random_vector(&mut rng) * scale;
        let grasps: Vec<Grasp> = (0..20_000)
            .map(|i| {
                let mu = [0.0, 0.18, 0.5, 1.0][i % 4];
                Grasp::new(core::array::from_fn(|_| {
                    let p = v(1.0);
                    Contact::new(p, v(1.0) - p, mu)
                }))
            })
            .collect();
        let single: Vec<bool> = grasps.iter().map(|g| filter(g) == Ok(true)).collect();
        let mut baseline = vec![false; grasps.len()];
        assert_eq!(blocks(&grasps, &mut baseline), Ok(()));
        assert_eq!(baseline, single);
        let passing = single.iter().filter(|&&p| p).count();
        assert!(passing > 500 && passing < 19_500, "{passing}");
        #[cfg(all(target_arch = "x86_64", not(target_feature = "avx2"), not(miri)))]
        if wide::available() {
            let mut wide = vec![false; grasps.len()];
            assert_eq!(wide::blocks(&grasps, &mut wide), Ok(()));
            assert_eq!(wide, single);
        }
    }
}
