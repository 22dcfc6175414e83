//! The C ABI (Sections III–V of the paper behind `extern "C"`): the filter
//! of Section III, the force test of Section IV, the torque test of
//! Section V, the complete test, the certificate checks, and batches of all
//! of these, with `#[repr(C)]` mirrors of the kernel's types.
//!
//! One thin layer, the only `unsafe` code of the crate besides the square
//! root of AVX builds (one SSE intrinsic, `math::scalar`). Every function
//! checks every pointer (NULL or misaligned → an error status, nothing read
//! or written), copies the C structs into the kernel's own types, calls the
//! safe kernel, and writes its outputs only when it returns
//! [`graspspan_status::GRASPSPAN_STATUS_OK`]. The batch functions are the
//! documented exception: they answer every grasp and report the first
//! invalid one (its status, and its index in `*first_error_index`). Strided
//! batches read the caller's own arrays in place after checking every
//! address they can form ([`graspspan_strided_grasps`]).
//!
//! Nothing allocates except the `*_parallel` batches (feature `std`: the
//! threads they start), and nothing can unwind across the boundary: the
//! kernel has no panicking path and the release profile aborts on panic.
//! Nothing has global or thread-local state, so every function is
//! re-entrant: any number of threads may call any of them at once on memory
//! no other thread writes.
//!
//! `include/graspspan.h` is generated from this file by cbindgen (see
//! `cbindgen.toml`); the C names are a published contract.
#![allow(non_camel_case_types)]

// A `no_std` staticlib or cdylib needs a panic handler. On hosted targets
// std provides it (it is never reached: the kernel has no panicking path),
// unless the `panic-handler` feature brings the library's own (the small C
// library without Rust's std); the parallel batches need std's threads.
#[cfg(any(
    feature = "std",
    all(not(target_os = "none"), not(feature = "panic-handler"))
))]
extern crate std;

use core::ffi::c_char;
use core::ffi::CStr;

use crate::{
    Closure, ClosureWitness, Contact, Error, FilterReport, Grasp, LinearizedClosure, Quality,
    QualityConfig, QualityError, Span, Vec3, Verdict, WrenchCertificate, WITNESS_FORCES,
};

/// Result of every entry point. `GRASPSPAN_STATUS_OK` (0) means the outputs
/// were written; any other value means the input was refused and (except for
/// the batch functions, which answer every grasp) nothing was written.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum graspspan_status {
    /// Success: the outputs hold the answer.
    GRASPSPAN_STATUS_OK = 0,
    /// A required pointer argument is NULL.
    GRASPSPAN_STATUS_NULL_POINTER = 1,
    /// A position, normal, friction coefficient or torque origin is NaN or
    /// infinite.
    GRASPSPAN_STATUS_NON_FINITE = 2,
    /// A contact normal is the zero vector.
    GRASPSPAN_STATUS_ZERO_NORMAL = 3,
    /// A friction coefficient is negative.
    GRASPSPAN_STATUS_NEGATIVE_FRICTION = 4,
    /// A count or facet number is out of range, or a pointer is misaligned
    /// for its type.
    GRASPSPAN_STATUS_INVALID_ARGUMENT = 5,
}

use graspspan_status::{
    GRASPSPAN_STATUS_INVALID_ARGUMENT as INVALID_ARGUMENT,
    GRASPSPAN_STATUS_NEGATIVE_FRICTION as NEGATIVE_FRICTION,
    GRASPSPAN_STATUS_NON_FINITE as NON_FINITE, GRASPSPAN_STATUS_NULL_POINTER as NULL_POINTER,
    GRASPSPAN_STATUS_OK as OK, GRASPSPAN_STATUS_ZERO_NORMAL as ZERO_NORMAL,
};

/// A status code as it arrives from C: any `uint32_t`, not only the values
/// of `graspspan_status` (so it cannot be the Rust enum itself). It is
/// written `graspspan_status` in the header (see `cbindgen.toml`).
pub type graspspan_status_code = u32;

/// A vector of R^3 in single precision: a position (any length unit, the
/// same for all contacts of one call), a normal, or a certificate direction.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct graspspan_vec3 {
    /// First component.
    pub x: f32,
    /// Second component.
    pub y: f32,
    /// Third component.
    pub z: f32,
}

/// A frictional point contact, all in one frame (the object frame, say).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct graspspan_contact {
    /// Contact position.
    pub position: graspspan_vec3,
    /// Inward normal: points into the object, along the pushing force. Any
    /// non-zero length; the library normalizes it.
    pub normal: graspspan_vec3,
    /// Coulomb friction coefficient, `>= 0` (0: frictionless); the friction
    /// cone's half-angle is `atan(mu)`.
    pub mu: f32,
}

/// A four-fingered grasp.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct graspspan_grasp {
    /// The four contacts.
    pub contacts: [graspspan_contact; 4],
}

/// All five tests of the filter with their certificates. A certificate is
/// the zero vector when its test spans; otherwise a unit direction `v`:
/// for the force test `v·f >= 0` for every force `f` of every friction cone;
/// for the torque test about contact `k`, `v·((p_i − p_k) × f) >= 0` for
/// every contact `i` and every `f` of its cone (both up to a relative slack
/// of 1e-5, see the README).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct graspspan_report {
    /// Section IV: do the four friction cones positively span R^3?
    pub forces_span: bool,
    /// Section V: `torques_span[k]` — do the torque sets about contact `k`'s
    /// position positively span R^3?
    pub torques_span: [bool; 4],
    /// All five tests span: the grasp may be force closure (false proves it
    /// is not).
    pub passes: bool,
    /// Separating direction of the force test (zero when it spans).
    pub force_certificate: graspspan_vec3,
    /// `torque_certificates[k]`: separating direction of the torque test
    /// about contact `k`'s position (zero when it spans).
    pub torque_certificates: [graspspan_vec3; 4],
}

/// The values of `graspspan_closure.verdict` (a `uint32_t`): the three
/// verdicts of the exact complete test.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum graspspan_verdict {
    /// Proven not force closure (the certificate fields hold the proof).
    GRASPSPAN_VERDICT_NOT_FORCE_CLOSURE = 0,
    /// Proven force closure (the witness fields hold the proof).
    GRASPSPAN_VERDICT_FORCE_CLOSURE = 1,
    /// Neither could be proven (only within the numerical limits of the
    /// test; see `graspspan_force_closure`).
    GRASPSPAN_VERDICT_UNDECIDED = 2,
}

/// The answer of a complete force-closure test, with its proof.
///
/// - `verdict == GRASPSPAN_VERDICT_NOT_FORCE_CLOSURE`: the certificate is a
///   wrench-space direction `(force, torque)` about `origin` with
///   `force·f + torque·((p_i − origin) × f) >= 0` for every contact `i` and
///   every force `f` of its friction cone, checked with
///   `g_i = force + torque × (p_i − origin)` as
///   `g_i·n̂ >= |g_i| sin θ_i − 1e-5·(|force| + |torque|·|p_i − origin|)`
///   (`graspspan_verify_wrench_certificate`).
/// - `verdict == GRASPSPAN_VERDICT_FORCE_CLOSURE` (and `force_closure`
///   true): from `graspspan_force_closure`, `witness_forces[j]` is a force
///   inside the friction cone of contact `witness_contacts[j]`, and so are
///   the first `witness_extra_count` (usually 0, at most 5) of the
///   `witness_extra_forces` at `witness_extra_contacts`; the seven basis
///   wrenches `w_j = (f_j, p × f_j)` have rank 6 and
///   `Σ λ_j w_j + Σ_k witness_extra_weights[k]·v_k = 0` with every
///   `λ_j > 0` (`v_k` the extras' wrenches), so all of them positively
///   span R^6 (`graspspan_verify_closure_proof`, or
///   `graspspan_verify_closure_witness` for a witness without extras). The
///   extras appear only where every simplex of wrenches has the origin on
///   a face (frictionless contacts opposed on one line). The linearized
///   baseline leaves the witness zero.
/// - `verdict == GRASPSPAN_VERDICT_UNDECIDED`: neither proven; all proof
///   fields are zero.
///
/// Fields that do not belong to the verdict are zero.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct graspspan_closure {
    /// Is the grasp proven force closure (do its wrenches positively span
    /// R^6)? True exactly when `verdict` is `GRASPSPAN_VERDICT_FORCE_CLOSURE`.
    pub force_closure: bool,
    /// One of the `graspspan_verdict` codes (`GRASPSPAN_VERDICT_*`).
    pub verdict: u32,
    /// Force part of the separating direction.
    pub certificate_force: graspspan_vec3,
    /// Torque part of the separating direction, paired with torques about
    /// `certificate_origin`.
    pub certificate_torque: graspspan_vec3,
    /// The point torques are taken about.
    pub certificate_origin: graspspan_vec3,
    /// The contact (0 to 3) of each witness force.
    pub witness_contacts: [u32; 7],
    /// The seven witness forces.
    pub witness_forces: [graspspan_vec3; 7],
    /// How many extra witness forces are used (0 to 5).
    pub witness_extra_count: u32,
    /// The contact (0 to 3) of each used extra witness force.
    pub witness_extra_contacts: [u32; 5],
    /// The extra witness forces.
    pub witness_extra_forces: [graspspan_vec3; 5],
    /// The extra forces' positive coefficients in the null combination.
    pub witness_extra_weights: [f32; 5],
}

/// The C code of a kernel verdict.
pub fn verdict_code(v: Verdict) -> graspspan_verdict {
    match v {
        Verdict::NotForceClosure => graspspan_verdict::GRASPSPAN_VERDICT_NOT_FORCE_CLOSURE,
        Verdict::ForceClosure => graspspan_verdict::GRASPSPAN_VERDICT_FORCE_CLOSURE,
        Verdict::Undecided => graspspan_verdict::GRASPSPAN_VERDICT_UNDECIDED,
    }
}

impl From<&Closure> for graspspan_closure {
    fn from(c: &Closure) -> graspspan_closure {
        let mut out = graspspan_closure {
            force_closure: c.is_force_closure(),
            verdict: verdict_code(c.verdict()) as u32,
            ..Default::default()
        };
        if let Some(w) = c.certificate() {
            out.certificate_force = w.force.into();
            out.certificate_torque = w.torque.into();
            out.certificate_origin = w.origin.into();
        }
        if let Some(w) = c.witness() {
            // Contact indices are below 4 by construction.
            out.witness_contacts = w.contacts.map(|i| i as u32);
            out.witness_forces = w.forces.map(graspspan_vec3::from);
            // At most `WITNESS_EXTRAS` (5) by construction.
            out.witness_extra_count = w.extras as u32;
            out.witness_extra_contacts = w.extra_contacts.map(|i| i as u32);
            out.witness_extra_forces = w.extra_forces.map(graspspan_vec3::from);
            out.witness_extra_weights = w.extra_weights;
        }
        out
    }
}

impl From<&LinearizedClosure> for graspspan_closure {
    fn from(c: &LinearizedClosure) -> graspspan_closure {
        match c.certificate() {
            None => graspspan_closure {
                force_closure: true,
                verdict: graspspan_verdict::GRASPSPAN_VERDICT_FORCE_CLOSURE as u32,
                ..Default::default()
            },
            Some(w) => graspspan_closure {
                force_closure: false,
                verdict: graspspan_verdict::GRASPSPAN_VERDICT_NOT_FORCE_CLOSURE as u32,
                certificate_force: w.force.into(),
                certificate_torque: w.torque.into(),
                certificate_origin: w.origin.into(),
                ..Default::default()
            },
        }
    }
}

impl From<graspspan_vec3> for Vec3 {
    fn from(v: graspspan_vec3) -> Vec3 {
        Vec3::new(v.x, v.y, v.z)
    }
}

impl From<Vec3> for graspspan_vec3 {
    fn from(v: Vec3) -> graspspan_vec3 {
        graspspan_vec3 {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

impl From<graspspan_contact> for Contact {
    fn from(c: graspspan_contact) -> Contact {
        Contact::new(c.position.into(), c.normal.into(), c.mu)
    }
}

impl From<&graspspan_grasp> for Grasp {
    fn from(g: &graspspan_grasp) -> Grasp {
        Grasp::new(g.contacts.map(Contact::from))
    }
}

impl From<&FilterReport> for graspspan_report {
    fn from(r: &FilterReport) -> graspspan_report {
        graspspan_report {
            forces_span: r.forces.spans(),
            torques_span: r.torques.map(|t| t.spans()),
            passes: r.passes(),
            force_certificate: certificate_of(&r.forces),
            torque_certificates: r.torques.map(|t| certificate_of(&t)),
        }
    }
}

/// The certificate of a test, or the zero vector when it spans.
fn certificate_of(span: &Span) -> graspspan_vec3 {
    span.certificate().unwrap_or(Vec3::ZERO).into()
}

/// The status a kernel error is reported as.
fn status_of(error: Error) -> graspspan_status {
    match error {
        Error::NonFinite { .. } | Error::NonFiniteOrigin => NON_FINITE,
        Error::ZeroNormal { .. } => ZERO_NORMAL,
        Error::NegativeFriction { .. } => NEGATIVE_FRICTION,
        Error::InvalidCount { .. }
        | Error::LengthMismatch { .. }
        | Error::InvalidFacets { .. }
        | Error::InvalidWitnessContact { .. }
        | Error::InvalidWitnessExtras { .. } => INVALID_ARGUMENT,
    }
}

/// The largest count a contact array may hold (the kernel takes 1 to 4).
const MAX_CONTACTS: usize = 4;

/// Borrows `*ptr`, refusing NULL and misaligned pointers.
///
/// # Safety
/// A non-NULL, aligned `ptr` must point to a readable `T`.
unsafe fn input<'a, T>(ptr: *const T) -> Result<&'a T, graspspan_status> {
    if ptr.is_null() {
        return Err(NULL_POINTER);
    }
    if !ptr.is_aligned() {
        return Err(INVALID_ARGUMENT);
    }
    // SAFETY: non-NULL and aligned; the caller guarantees it is readable.
    Ok(unsafe { &*ptr })
}

/// Checks a pointer without reading it: NULL and misaligned pointers are
/// refused.
fn pointer<T>(ptr: *const T) -> Result<(), graspspan_status> {
    output(ptr.cast_mut()).map(|_| ())
}

/// Checks an output pointer: NULL and misaligned pointers are refused.
fn output<T>(ptr: *mut T) -> Result<*mut T, graspspan_status> {
    if ptr.is_null() {
        return Err(NULL_POINTER);
    }
    if !ptr.is_aligned() {
        return Err(INVALID_ARGUMENT);
    }
    Ok(ptr)
}

/// Borrows `count` elements at `ptr`. NULL is allowed only when
/// `count == 0`; counts whose byte size overflows are refused.
///
/// # Safety
/// A non-NULL, aligned `ptr` must point to `count` readable `T`s.
unsafe fn input_array<'a, T>(ptr: *const T, count: usize) -> Result<&'a [T], graspspan_status> {
    if count == 0 {
        return Ok(&[]);
    }
    if count
        .checked_mul(core::mem::size_of::<T>())
        .is_none_or(|n| n > isize::MAX as usize)
    {
        return Err(INVALID_ARGUMENT);
    }
    input(ptr)?;
    // SAFETY: non-NULL, aligned, size within isize::MAX; the caller
    // guarantees `count` readable elements.
    Ok(unsafe { core::slice::from_raw_parts(ptr, count) })
}

/// Like [`input_array`] for outputs.
///
/// # Safety
/// A non-NULL, aligned `ptr` must point to `count` writable `T`s that
/// nothing else accesses during the call.
unsafe fn output_array<'a, T>(ptr: *mut T, count: usize) -> Result<&'a mut [T], graspspan_status> {
    if count == 0 {
        return Ok(&mut []);
    }
    if count
        .checked_mul(core::mem::size_of::<T>())
        .is_none_or(|n| n > isize::MAX as usize)
    {
        return Err(INVALID_ARGUMENT);
    }
    output(ptr)?;
    // SAFETY: as in `input_array`, and the caller guarantees exclusivity.
    Ok(unsafe { core::slice::from_raw_parts_mut(ptr, count) })
}

/// Writes `value` to a checked output pointer.
///
/// # Safety
/// `ptr` must have passed [`output`] and point to a writable `T`.
unsafe fn write<T>(ptr: *mut T, value: T) {
    // SAFETY: guaranteed by the caller.
    unsafe { ptr.write(value) }
}

/// Turns the body of an entry point into its status.
fn status(result: Result<(), graspspan_status>) -> graspspan_status {
    match result {
        Ok(()) => OK,
        Err(s) => s,
    }
}

/// Copies 1 to 4 C contacts into kernel contacts; returns them and their
/// count. Counts above 4 are refused before anything is read.
///
/// # Safety
/// As [`input_array`].
unsafe fn contacts_from(
    contacts: *const graspspan_contact,
    count: usize,
) -> Result<([Contact; MAX_CONTACTS], usize), graspspan_status> {
    if count > MAX_CONTACTS {
        return Err(INVALID_ARGUMENT);
    }
    // SAFETY: forwarded contract.
    let slice = unsafe { input_array(contacts, count) }?;
    let mut out = [Contact::default(); MAX_CONTACTS];
    for (o, c) in out.iter_mut().zip(slice) {
        *o = Contact::from(*c);
    }
    Ok((out, count))
}

/// Section III, early exit: `*passes = false` proves the grasp is not force
/// closure; `true` means it may be (run `graspspan_force_closure` next).
///
/// Returns `GRASPSPAN_STATUS_NULL_POINTER` if `grasp` or `passes` is NULL,
/// another non-zero status for bad input; `*passes` is written only on
/// `GRASPSPAN_STATUS_OK`.
///
/// # Safety
/// Non-NULL pointers must be valid for a read of one grasp / a write of one
/// `bool`.
#[no_mangle]
pub unsafe extern "C" fn graspspan_filter(
    grasp: *const graspspan_grasp,
    passes: *mut bool,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    status(unsafe { filter_into(grasp, passes) })
}

/// Body of [`graspspan_filter`].
///
/// # Safety
/// As [`graspspan_filter`].
unsafe fn filter_into(
    grasp: *const graspspan_grasp,
    passes: *mut bool,
) -> Result<(), graspspan_status> {
    // SAFETY: forwarded contract.
    let grasp = Grasp::from(unsafe { input(grasp) }?);
    let passes = output(passes)?;
    let verdict = crate::filter(&grasp).map_err(status_of)?;
    // SAFETY: checked by `output`, valid by the contract.
    unsafe { write(passes, verdict) };
    Ok(())
}

/// Section III, all five tests with their certificates (see
/// `graspspan_report`). `*report` is written only on `GRASPSPAN_STATUS_OK`.
///
/// # Safety
/// Non-NULL pointers must be valid for a read of one grasp / a write of one
/// report.
#[no_mangle]
pub unsafe extern "C" fn graspspan_filter_report(
    grasp: *const graspspan_grasp,
    report: *mut graspspan_report,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    status(unsafe { filter_report_into(grasp, report) })
}

/// Body of [`graspspan_filter_report`].
///
/// # Safety
/// As [`graspspan_filter_report`].
unsafe fn filter_report_into(
    grasp: *const graspspan_grasp,
    report: *mut graspspan_report,
) -> Result<(), graspspan_status> {
    // SAFETY: forwarded contract.
    let grasp = Grasp::from(unsafe { input(grasp) }?);
    let report = output(report)?;
    let result = crate::filter_report(&grasp).map_err(status_of)?;
    // SAFETY: checked by `output`, valid by the contract.
    unsafe { write(report, graspspan_report::from(&result)) };
    Ok(())
}

/// Section III on `count` grasps: `passes[i]` is the early-exit filter's
/// answer for `grasps[i]`. Every grasp is processed; an invalid grasp gets
/// `false` and the call returns the status of the first invalid grasp
/// (`GRASPSPAN_STATUS_OK` if all are valid). `count = 0` is valid and
/// writes nothing; NULL arrays are allowed only when `count = 0`. If a
/// pointer is NULL or misaligned nothing is written.
///
/// # Safety
/// Non-NULL pointers must be valid for `count` grasps (read) and `count`
/// `bool`s (write), and must not overlap.
#[no_mangle]
pub unsafe extern "C" fn graspspan_filter_batch(
    grasps: *const graspspan_grasp,
    count: usize,
    passes: *mut bool,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    status(unsafe { filter_batch_into(grasps, count, passes) })
}

/// Body of [`graspspan_filter_batch`].
///
/// # Safety
/// As [`graspspan_filter_batch`].
unsafe fn filter_batch_into(
    grasps: *const graspspan_grasp,
    count: usize,
    passes: *mut bool,
) -> Result<(), graspspan_status> {
    // SAFETY: forwarded contract.
    let grasps = unsafe { input_array(grasps, count) }?;
    // SAFETY: forwarded contract.
    let passes = unsafe { output_array(passes, count) }?;
    // Converted a block at a time into the kernel's type, so the batch
    // filter's lanes run as they do in Rust (a small buffer: firmware
    // stacks are small too).
    let mut first_error = Ok(());
    let mut block = [Grasp::default(); crate::filter::BATCH_LANES];
    for (gs, ps) in grasps
        .chunks(crate::filter::BATCH_LANES)
        .zip(passes.chunks_mut(crate::filter::BATCH_LANES))
    {
        for (slot, g) in block.iter_mut().zip(gs) {
            *slot = Grasp::from(g);
        }
        let n = gs.len();
        if let Err(e) = crate::filter_batch(block.get(..n).unwrap_or(&[]), ps) {
            first_error = first_error.and(Err(status_of(e)));
        }
    }
    first_error
}

/// Section IV: do the friction cones of `count` (1 to 4) contacts
/// positively span R^3? `*spans` is written only on `GRASPSPAN_STATUS_OK`;
/// `count` outside 1..4 gives `GRASPSPAN_STATUS_INVALID_ARGUMENT` (`contacts`
/// may be NULL only then with `count = 0`).
///
/// # Safety
/// Non-NULL pointers must be valid for `count` contacts (read) / one `bool`
/// (write).
#[no_mangle]
pub unsafe extern "C" fn graspspan_forces_span(
    contacts: *const graspspan_contact,
    count: usize,
    spans: *mut bool,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    status(unsafe { forces_span_into(contacts, count, spans) })
}

/// Body of [`graspspan_forces_span`].
///
/// # Safety
/// As [`graspspan_forces_span`].
unsafe fn forces_span_into(
    contacts: *const graspspan_contact,
    count: usize,
    spans: *mut bool,
) -> Result<(), graspspan_status> {
    let spans = output(spans)?;
    // SAFETY: forwarded contract.
    let (contacts, n) = unsafe { contacts_from(contacts, count) }?;
    let span = crate::forces_span(contacts.get(..n).unwrap_or(&[])).map_err(status_of)?;
    // SAFETY: checked by `output`, valid by the contract.
    unsafe { write(spans, span.spans()) };
    Ok(())
}

/// Section V: do the torque sets of `count` (1 to 4) contacts about `origin`
/// positively span R^3? Same conventions as `graspspan_forces_span`; a
/// non-finite `origin` gives `GRASPSPAN_STATUS_NON_FINITE`.
///
/// # Safety
/// Non-NULL pointers must be valid for `count` contacts (read) / one `bool`
/// (write).
#[no_mangle]
pub unsafe extern "C" fn graspspan_torques_span(
    contacts: *const graspspan_contact,
    count: usize,
    origin: graspspan_vec3,
    spans: *mut bool,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    status(unsafe { torques_span_into(contacts, count, origin, spans) })
}

/// Body of [`graspspan_torques_span`].
///
/// # Safety
/// As [`graspspan_torques_span`].
unsafe fn torques_span_into(
    contacts: *const graspspan_contact,
    count: usize,
    origin: graspspan_vec3,
    spans: *mut bool,
) -> Result<(), graspspan_status> {
    let spans = output(spans)?;
    // SAFETY: forwarded contract.
    let (contacts, n) = unsafe { contacts_from(contacts, count) }?;
    let span =
        crate::torques_span(contacts.get(..n).unwrap_or(&[]), origin.into()).map_err(status_of)?;
    // SAFETY: checked by `output`, valid by the contract.
    unsafe { write(spans, span.spans()) };
    Ok(())
}

/// The complete, exact force-closure test on the circular cones (the
/// filter first, then GJK in wrench space), with a three-way verdict:
/// proven not force closure (with the verified certificate), proven force
/// closure (with the verified witness), or undecided — only inside a band
/// of 1e-3 rad of cone half-angle around the boundary or outside the
/// workable range of positions (see `graspspan_closure`). `*result` is
/// written only on `GRASPSPAN_STATUS_OK`.
///
/// # Safety
/// Non-NULL pointers must be valid for a read of one grasp / a write of one
/// `graspspan_closure`.
#[no_mangle]
pub unsafe extern "C" fn graspspan_force_closure(
    grasp: *const graspspan_grasp,
    result: *mut graspspan_closure,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    status(unsafe { closure_into(grasp, result, crate::force_closure) })
}

/// The paper's baseline: GJK on the `4 × facets` primitive wrenches of
/// pyramids inscribed in the friction cones (`facets` in 3..64; the paper
/// uses 32), no filter. `force_closure` true implies force closure of the
/// true cones; false comes with GJK's last direction, which separates the
/// pyramids but need not prove non-closure of the true cones. `facets`
/// outside 3..64 gives `GRASPSPAN_STATUS_INVALID_ARGUMENT`. `*result` is
/// written only on `GRASPSPAN_STATUS_OK`.
///
/// # Safety
/// Non-NULL pointers must be valid for a read of one grasp / a write of one
/// `graspspan_closure`.
#[no_mangle]
pub unsafe extern "C" fn graspspan_force_closure_gjk(
    grasp: *const graspspan_grasp,
    facets: u32,
    result: *mut graspspan_closure,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    status(unsafe { closure_into(grasp, result, |g| crate::force_closure_gjk(g, facets)) })
}

/// Body of both closure entry points: `test` is the kernel's test.
///
/// # Safety
/// As [`graspspan_force_closure`].
unsafe fn closure_into<T>(
    grasp: *const graspspan_grasp,
    result: *mut graspspan_closure,
    test: impl FnOnce(&Grasp) -> Result<T, Error>,
) -> Result<(), graspspan_status>
where
    for<'a> graspspan_closure: From<&'a T>,
{
    // SAFETY: forwarded contract.
    let grasp = Grasp::from(unsafe { input(grasp) }?);
    let result = output(result)?;
    let answer = test(&grasp).map_err(status_of)?;
    // SAFETY: checked by `output`, valid by the contract.
    unsafe { write(result, graspspan_closure::from(&answer)) };
    Ok(())
}

/// Parameters of the grasp quality (the Ferrari–Canny ε on the exact wrench
/// disks): torques are taken about `center` and divided by `torque_scale`
/// (finite, `> 0`); the interval is refined until `upper − lower <=
/// tolerance·upper` (finite, `> 0`; default 1e-3) or `max_iterations`
/// steps. `graspspan_quality_config_default` gives the defaults.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct graspspan_quality_config {
    /// Reference point torques are taken about (default: the contacts'
    /// centroid).
    pub center: graspspan_vec3,
    /// Torque scale (default: the largest contact distance from `center`).
    pub torque_scale: f32,
    /// Relative gap at which the refinement stops.
    pub tolerance: f32,
    /// Most refinement steps.
    pub max_iterations: u32,
}

/// The grasp quality ε as a certified interval: `lower <= ε <= upper`, both
/// guaranteed (up to the kernel's published relative slack). `exit`: 0
/// converged, 1 capacity, 2 iteration cap, 3 degenerate (the interval
/// reached so far, never a guess). A grasp that is not force closure has
/// `lower = upper = 0` and `force_closure = false` (its certificate is the
/// one `graspspan_force_closure` returns). `direction` is the upper bound's
/// unit witness `(a, b)`: force part, then the part paired with torques
/// divided by the torque scale.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct graspspan_quality {
    /// Certified lower bound of ε.
    pub lower: f32,
    /// Certified upper bound of ε.
    pub upper: f32,
    /// The complete test's answer.
    pub force_closure: bool,
    /// Why the refinement stopped (see above).
    pub exit: u32,
    /// Refinement steps taken.
    pub iterations: u32,
    /// Unit witness of `upper`.
    pub direction: [f32; 6],
}

impl From<&graspspan_quality_config> for QualityConfig {
    fn from(c: &graspspan_quality_config) -> QualityConfig {
        QualityConfig {
            center: c.center.into(),
            torque_scale: c.torque_scale,
            tolerance: c.tolerance,
            max_iterations: c.max_iterations,
        }
    }
}

impl From<&Quality> for graspspan_quality {
    fn from(q: &Quality) -> graspspan_quality {
        graspspan_quality {
            lower: q.lower,
            upper: q.upper,
            force_closure: q.force_closure,
            exit: q.exit as u32,
            iterations: q.iterations,
            direction: q.direction,
        }
    }
}

/// The status a quality error is reported as.
fn quality_status(error: QualityError) -> graspspan_status {
    match error {
        QualityError::Grasp(e) => status_of(e),
        QualityError::NonFiniteCenter => NON_FINITE,
        QualityError::InvalidTorqueScale | QualityError::InvalidTolerance => INVALID_ARGUMENT,
    }
}

/// The default quality parameters for `grasp`: its contacts' centroid, the
/// largest contact distance from it as torque scale (1 when all contacts
/// coincide), tolerance 1e-3 and the largest iteration count the fixed
/// capacity allows. The grasp is checked as everywhere else; `*config` is
/// written only on `GRASPSPAN_STATUS_OK`.
///
/// # Safety
/// Non-NULL pointers must be valid for one grasp (read) / one config
/// (write).
#[no_mangle]
pub unsafe extern "C" fn graspspan_quality_config_default(
    grasp: *const graspspan_grasp,
    config: *mut graspspan_quality_config,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    status((|| {
        let grasp = Grasp::from(unsafe { input(grasp) }?);
        let config = output(config)?;
        grasp.validate().map_err(status_of)?;
        let c = QualityConfig::for_grasp(&grasp);
        let value = graspspan_quality_config {
            center: c.center.into(),
            torque_scale: c.torque_scale,
            tolerance: c.tolerance,
            max_iterations: c.max_iterations,
        };
        // SAFETY: checked by `output`, valid by the contract.
        unsafe { write(config, value) };
        Ok(())
    })())
}

/// The grasp quality ε of `grasp` with `config` (see `graspspan_quality`).
/// A non-finite `center` is `GRASPSPAN_STATUS_NON_FINITE`; a non-positive
/// or non-finite `torque_scale` or `tolerance` is
/// `GRASPSPAN_STATUS_INVALID_ARGUMENT`. `*quality` is written only on
/// `GRASPSPAN_STATUS_OK`. The call needs about 0.6 MB of stack (the
/// refinement's fixed-capacity polytope).
///
/// # Safety
/// Non-NULL pointers must be valid for one grasp and one config (read) /
/// one quality (write).
#[no_mangle]
pub unsafe extern "C" fn graspspan_grasp_quality(
    grasp: *const graspspan_grasp,
    config: *const graspspan_quality_config,
    quality: *mut graspspan_quality,
) -> graspspan_status {
    status((|| {
        // SAFETY: forwarded contract.
        let grasp = Grasp::from(unsafe { input(grasp) }?);
        // SAFETY: forwarded contract.
        let config = QualityConfig::from(unsafe { input(config) }?);
        let quality = output(quality)?;
        let answer = crate::quality(&grasp, &config).map_err(quality_status)?;
        // SAFETY: checked by `output`, valid by the contract.
        unsafe { write(quality, graspspan_quality::from(&answer)) };
        Ok(())
    })())
}

/// Checks a certificate of the force test (Section IV) the way a user
/// would: `*holds` is true when `certificate` separates the friction cones
/// of the `count` (1 to 4) contacts, `certificate·f >= 0` for every force
/// `f` of every cone up to the relative slack of 1e-5 (see
/// `graspspan_report`). A zero or non-finite `certificate` is no certificate:
/// `*holds = false`. Contacts are checked as everywhere else (bad contact →
/// its status; `count` outside 1..4 → `GRASPSPAN_STATUS_INVALID_ARGUMENT`).
/// `*holds` is written only on `GRASPSPAN_STATUS_OK`.
///
/// # Safety
/// Non-NULL pointers must be valid for `count` contacts (read) / one `bool`
/// (write).
#[no_mangle]
pub unsafe extern "C" fn graspspan_verify_force_certificate(
    contacts: *const graspspan_contact,
    count: usize,
    certificate: graspspan_vec3,
    holds: *mut bool,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    status(unsafe {
        contacts_test_into(contacts, count, holds, |c| {
            crate::verify_force_certificate(c, certificate.into())
        })
    })
}

/// Checks a certificate of the torque test about `origin` (Section V):
/// `*holds` is true when `certificate` separates the torque sets of the
/// `count` (1 to 4) contacts about `origin`,
/// `certificate·((p_i − origin) × f) >= 0` up to the relative slack of 1e-5.
/// A zero or non-finite `certificate` gives `*holds = false`; a non-finite
/// `origin` gives `GRASPSPAN_STATUS_NON_FINITE`. Otherwise as
/// `graspspan_verify_force_certificate`.
///
/// # Safety
/// Non-NULL pointers must be valid for `count` contacts (read) / one `bool`
/// (write).
#[no_mangle]
pub unsafe extern "C" fn graspspan_verify_torque_certificate(
    contacts: *const graspspan_contact,
    count: usize,
    origin: graspspan_vec3,
    certificate: graspspan_vec3,
    holds: *mut bool,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    status(unsafe {
        contacts_test_into(contacts, count, holds, |c| {
            crate::verify_torque_certificate(c, origin.into(), certificate.into())
        })
    })
}

/// Checks a closure witness of the complete test (the `witness_*` fields
/// of `graspspan_closure`: `contacts[j]` in 0..3 and `forces[j]`, seven
/// each): `*holds` is true when every force lies inside its contact's
/// friction cone and the seven wrenches `(f_j, p × f_j)` positively span
/// R^6, checked with rigorous rounding bounds and no slack, which proves
/// the grasp is force closure. A contact index above 3 gives
/// `GRASPSPAN_STATUS_INVALID_ARGUMENT`; a zero, non-finite or boundary
/// force, or a flat set of wrenches, gives `*holds = false`. `*holds` is
/// written only on `GRASPSPAN_STATUS_OK`.
///
/// # Safety
/// Non-NULL pointers must be valid for a read of one grasp, of seven
/// `uint32_t` and of seven `graspspan_vec3`, and a write of one `bool`.
#[no_mangle]
pub unsafe extern "C" fn graspspan_verify_closure_witness(
    grasp: *const graspspan_grasp,
    contacts: *const u32,
    forces: *const graspspan_vec3,
    holds: *mut bool,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    status(unsafe {
        let indices = input_array(contacts, WITNESS_FORCES);
        let vectors = input_array(forces, WITNESS_FORCES);
        match (indices, vectors) {
            (Ok(indices), Ok(vectors)) => grasp_test_into(grasp, holds, |g| {
                let witness = ClosureWitness::new(
                    core::array::from_fn(|j| indices.get(j).map_or(usize::MAX, |&i| i as usize)),
                    core::array::from_fn(|j| vectors.get(j).map_or(Vec3::ZERO, |&v| v.into())),
                );
                crate::verify_closure_witness(g, &witness)
            }),
            (Err(e), _) | (_, Err(e)) => Err(e),
        }
    })
}

/// Checks the proof of a complete test's answer: `*holds` is true when
/// `closure->verdict` is `GRASPSPAN_VERDICT_FORCE_CLOSURE` and its witness
/// fields (the seven basis forces and the `witness_extra_count` extras)
/// prove force closure exactly as `graspspan_verify_closure_witness` does,
/// or when it is `GRASPSPAN_VERDICT_NOT_FORCE_CLOSURE` and its certificate
/// fields pass `graspspan_verify_wrench_certificate`; false for
/// `GRASPSPAN_VERDICT_UNDECIDED`. A NULL pointer is
/// `GRASPSPAN_STATUS_NULL_POINTER`; another verdict code
/// `GRASPSPAN_STATUS_INVALID_ARGUMENT`; then an invalid grasp its status,
/// and a witness contact outside 0 to 3 or an extra count above 5
/// `GRASPSPAN_STATUS_INVALID_ARGUMENT`. `*holds` is written only on
/// `GRASPSPAN_STATUS_OK`.
///
/// # Safety
/// Non-NULL pointers must be valid for a read of one grasp and one
/// `graspspan_closure`, and a write of one `bool`.
#[no_mangle]
pub unsafe extern "C" fn graspspan_verify_closure_proof(
    grasp: *const graspspan_grasp,
    closure: *const graspspan_closure,
    holds: *mut bool,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    status(unsafe {
        match input(closure) {
            Ok(c) if c.verdict > graspspan_verdict::GRASPSPAN_VERDICT_UNDECIDED as u32 => {
                Err(INVALID_ARGUMENT)
            }
            Ok(c) => {
                let c = *c;
                grasp_test_into(grasp, holds, |g| proof_holds(g, &c))
            }
            Err(e) => Err(e),
        }
    })
}

/// The check of [`graspspan_verify_closure_proof`] on a kernel grasp.
fn proof_holds(g: &Grasp, c: &graspspan_closure) -> Result<bool, Error> {
    const NOT: u32 = graspspan_verdict::GRASPSPAN_VERDICT_NOT_FORCE_CLOSURE as u32;
    const YES: u32 = graspspan_verdict::GRASPSPAN_VERDICT_FORCE_CLOSURE as u32;
    let index = |i: u32| usize::try_from(i).unwrap_or(usize::MAX);
    match c.verdict {
        YES => {
            let witness = ClosureWitness {
                contacts: c.witness_contacts.map(index),
                forces: c.witness_forces.map(Vec3::from),
                extras: index(c.witness_extra_count),
                extra_contacts: c.witness_extra_contacts.map(index),
                extra_forces: c.witness_extra_forces.map(Vec3::from),
                extra_weights: c.witness_extra_weights,
            };
            crate::verify_closure_witness(g, &witness)
        }
        NOT => crate::verify_wrench_certificate(
            g,
            &WrenchCertificate::new(
                c.certificate_force.into(),
                c.certificate_torque.into(),
                c.certificate_origin.into(),
            ),
        ),
        // Undecided, and (refused before the call) any other code.
        _ => g.validate().map(|()| false),
    }
}

/// Checks a wrench certificate of the complete test, `(force, torque)` about
/// `origin` (the three `certificate_*` fields of `graspspan_closure`):
/// `*holds` is true when, for every contact `i` with
/// `g_i = force + torque × (p_i − origin)`,
/// `g_i·n̂ >= |g_i| sin θ_i − 1e-5·(|force| + |torque|·|p_i − origin|)`,
/// which proves the grasp is not force closure. A zero or non-finite
/// certificate (any of the three vectors) gives `*holds = false`. `*holds`
/// is written only on `GRASPSPAN_STATUS_OK`.
///
/// # Safety
/// Non-NULL pointers must be valid for a read of one grasp / a write of one
/// `bool`.
#[no_mangle]
pub unsafe extern "C" fn graspspan_verify_wrench_certificate(
    grasp: *const graspspan_grasp,
    force: graspspan_vec3,
    torque: graspspan_vec3,
    origin: graspspan_vec3,
    holds: *mut bool,
) -> graspspan_status {
    let certificate = WrenchCertificate::new(force.into(), torque.into(), origin.into());
    // SAFETY: forwarded contract.
    status(unsafe {
        grasp_test_into(grasp, holds, |g| {
            crate::verify_wrench_certificate(g, &certificate)
        })
    })
}

/// Body of the entry points that take 1 to 4 contacts and answer one
/// `bool`: `test` is the kernel's function.
///
/// # Safety
/// As [`input_array`] for `contacts`; `answer` valid for one `bool`.
unsafe fn contacts_test_into(
    contacts: *const graspspan_contact,
    count: usize,
    answer: *mut bool,
    test: impl FnOnce(&[Contact]) -> Result<bool, Error>,
) -> Result<(), graspspan_status> {
    let answer = output(answer)?;
    // SAFETY: forwarded contract.
    let (contacts, n) = unsafe { contacts_from(contacts, count) }?;
    let verdict = test(contacts.get(..n).unwrap_or(&[])).map_err(status_of)?;
    // SAFETY: checked by `output`, valid by the contract.
    unsafe { write(answer, verdict) };
    Ok(())
}

/// Body of the entry points that take one grasp and answer one `bool`.
///
/// # Safety
/// `grasp` valid for a read of one grasp, `answer` for a write of one `bool`.
unsafe fn grasp_test_into(
    grasp: *const graspspan_grasp,
    answer: *mut bool,
    test: impl FnOnce(&Grasp) -> Result<bool, Error>,
) -> Result<(), graspspan_status> {
    // SAFETY: forwarded contract.
    let grasp = Grasp::from(unsafe { input(grasp) }?);
    let answer = output(answer)?;
    let verdict = test(&grasp).map_err(status_of)?;
    // SAFETY: checked by `output`, valid by the contract.
    unsafe { write(answer, verdict) };
    Ok(())
}

/// One coordinate array of a strided batch: component `c` (0 = x, 1 = y,
/// 2 = z) of contact `k` of grasp `i` is the `float` at byte address
/// `base + i·grasp_stride + k·contact_stride + c·component_stride`. Strides
/// are in bytes, multiples of `sizeof(float)`; 0 repeats one value (the same
/// normal for every grasp, say). An array of `graspspan_contact` is
/// `{&contacts[0].position.x, sizeof(graspspan_grasp),
/// sizeof(graspspan_contact), sizeof(float)}`; an `N × 4 × 3` C array of
/// floats is `{base, 48, 12, 4}`.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct graspspan_strided_vec3 {
    /// Address of component x of contact 0 of grasp 0; aligned for `float`.
    pub base: *const f32,
    /// Bytes from grasp `i` to grasp `i + 1`.
    pub grasp_stride: usize,
    /// Bytes from contact `k` to contact `k + 1` of one grasp.
    pub contact_stride: usize,
    /// Bytes from component x to y and from y to z.
    pub component_stride: usize,
}

/// One scalar per contact in a strided batch (the friction coefficients):
/// the value of contact `k` of grasp `i` is the `float` at byte address
/// `base + i·grasp_stride + k·contact_stride` (strides as in
/// `graspspan_strided_vec3`; both 0 gives every contact the same mu).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct graspspan_strided_float {
    /// Address of the value of contact 0 of grasp 0; aligned for `float`.
    pub base: *const f32,
    /// Bytes from grasp `i` to grasp `i + 1`.
    pub grasp_stride: usize,
    /// Bytes from contact `k` to contact `k + 1` of one grasp.
    pub contact_stride: usize,
}

/// A batch of grasps in the caller's own arrays (struct-of-arrays, Eigen
/// matrices, `N × 4 × 3` buffers, vertex buffers with a byte stride), read
/// in place without a copy. Each array is checked before anything is read:
/// a NULL `base` (with `count > 0`) gives `GRASPSPAN_STATUS_NULL_POINTER`; a
/// misaligned `base`, a stride that is not a multiple of `sizeof(float)`, or
/// a last address beyond the address space gives
/// `GRASPSPAN_STATUS_INVALID_ARGUMENT`.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct graspspan_strided_grasps {
    /// Contact positions.
    pub positions: graspspan_strided_vec3,
    /// Inward contact normals (any non-zero length).
    pub normals: graspspan_strided_vec3,
    /// Coulomb friction coefficients, `>= 0`.
    pub mu: graspspan_strided_float,
}

/// Where a batch's grasps come from: an array of `graspspan_grasp` or the
/// caller's strided arrays. Shared by the threads of a parallel batch.
trait GraspSource: Sync {
    /// Grasp `i`, for `i` below the batch's (checked) count.
    fn grasp(&self, i: usize) -> Grasp;
    /// The batch's (checked) count.
    fn len(&self) -> usize;
}

impl GraspSource for [graspspan_grasp] {
    fn grasp(&self, i: usize) -> Grasp {
        // Never out of range (the batch loops stop at its length); a
        // default grasp would be refused as having zero normals.
        self.get(i).map(Grasp::from).unwrap_or_default()
    }
    fn len(&self) -> usize {
        <[graspspan_grasp]>::len(self)
    }
}

impl<S: GraspSource + ?Sized> GraspSource for &S {
    fn grasp(&self, i: usize) -> Grasp {
        (**self).grasp(i)
    }
    fn len(&self) -> usize {
        (**self).len()
    }
}

/// One strided array, checked for the batch's count: every address it
/// can form is aligned and lies within `base .. base + span` with the
/// whole range inside the address space.
#[derive(Clone, Copy)]
struct StridedArray {
    base: *const f32,
    strides: [usize; 3],
    count: usize,
}

impl StridedArray {
    /// Checks `base` and the strides for `count` grasps of four contacts
    /// and `components` components (1 or 3).
    fn new(
        base: *const f32,
        strides: [usize; 3],
        count: usize,
        components: usize,
    ) -> Result<StridedArray, graspspan_status> {
        if count == 0 {
            return Ok(StridedArray {
                base,
                strides,
                count,
            });
        }
        pointer(base)?;
        let float = core::mem::size_of::<f32>();
        if strides.iter().any(|s| s % float != 0) {
            return Err(INVALID_ARGUMENT);
        }
        // The largest offset: grasp count−1, contact 3, the last component.
        let [g, k, c] = strides;
        let last = (count - 1)
            .checked_mul(g)
            .and_then(|o| o.checked_add(k.checked_mul(MAX_CONTACTS - 1)?))
            .and_then(|o| o.checked_add(c.checked_mul(components - 1)?))
            .and_then(|o| o.checked_add(float))
            .filter(|&o| o <= isize::MAX as usize)
            .filter(|&o| (base as usize).checked_add(o).is_some());
        match last {
            Some(_) => Ok(StridedArray {
                base,
                strides,
                count,
            }),
            None => Err(INVALID_ARGUMENT),
        }
    }

    /// The float at grasp `i`, contact `k`, component `c`; 0 outside the
    /// checked range (never reached: callers stay inside it).
    ///
    /// # Safety
    /// The caller's contract: every address of the checked range that the
    /// batch forms is a readable `float`.
    unsafe fn read(&self, i: usize, k: usize, c: usize) -> f32 {
        if i >= self.count || k >= MAX_CONTACTS || c >= 3 {
            return 0.0;
        }
        let [gs, ks, cs] = self.strides;
        // No overflow: bounded by the offset checked in `new`.
        let offset = i * gs + k * ks + c * cs;
        // SAFETY: aligned (base and strides are), within the checked
        // range, readable by the caller's contract.
        unsafe { self.base.byte_add(offset).read() }
    }
}

/// A checked `graspspan_strided_grasps` for `count` grasps.
struct StridedGrasps {
    positions: StridedArray,
    normals: StridedArray,
    mu: StridedArray,
}

// SAFETY: the arrays are only read, and the caller's contract is that
// nothing writes them during the call.
unsafe impl Sync for StridedGrasps {}

impl StridedGrasps {
    /// Checks `layout` for `count` grasps.
    fn new(layout: &graspspan_strided_grasps, count: usize) -> Result<Self, graspspan_status> {
        let vec3 = |v: &graspspan_strided_vec3| {
            let strides = [v.grasp_stride, v.contact_stride, v.component_stride];
            StridedArray::new(v.base, strides, count, 3)
        };
        let m = &layout.mu;
        Ok(StridedGrasps {
            positions: vec3(&layout.positions)?,
            normals: vec3(&layout.normals)?,
            mu: StridedArray::new(m.base, [m.grasp_stride, m.contact_stride, 0], count, 1)?,
        })
    }
}

impl GraspSource for StridedGrasps {
    fn len(&self) -> usize {
        self.positions.count
    }
    fn grasp(&self, i: usize) -> Grasp {
        let contact = |k: usize| {
            // SAFETY: `i` and `k` within the checked count (the batch loops
            // stop at it); readable by the caller's contract.
            let vec = |a: &StridedArray| unsafe {
                Vec3::new(a.read(i, k, 0), a.read(i, k, 1), a.read(i, k, 2))
            };
            // SAFETY: as above.
            let mu = unsafe { self.mu.read(i, k, 0) };
            Contact::new(vec(&self.positions), vec(&self.normals), mu)
        };
        Grasp::new(core::array::from_fn(contact))
    }
}

/// The first invalid grasp of a batch: its index and status.
type FirstError = Option<(usize, graspspan_status)>;

/// Runs `test` on grasps `start ..` of `source`, one per output slot;
/// an invalid grasp gets `refused`. Returns the first invalid grasp.
fn run_batch<S: GraspSource + ?Sized, T: Copy>(
    source: &S,
    start: usize,
    out: &mut [T],
    test: &impl Fn(&Grasp) -> Result<T, Error>,
    refused: T,
) -> FirstError {
    let mut first = None;
    for (j, slot) in out.iter_mut().enumerate() {
        *slot = match test(&source.grasp(start + j)) {
            Ok(answer) => answer,
            Err(e) => {
                first = first.or(Some((start + j, status_of(e))));
                refused
            }
        };
    }
    first
}

/// The batch's status, written with its index: the first invalid grasp's
/// status and index, or OK and `count`.
///
/// # Safety
/// `first_error_index` passed [`output`] and is valid for a write.
unsafe fn batch_status(
    first: FirstError,
    count: usize,
    first_error_index: *mut usize,
) -> Result<(), graspspan_status> {
    let (index, result) = match first {
        None => (count, Ok(())),
        Some((i, s)) => (i, Err(s)),
    };
    // SAFETY: guaranteed by the caller.
    unsafe { write(first_error_index, index) };
    result
}

/// The complete test's answer as a batch slot.
fn closure_answer(g: &Grasp) -> Result<graspspan_closure, Error> {
    crate::force_closure(g).map(|c| graspspan_closure::from(&c))
}

/// What an invalid grasp gets in a closure batch: undecided, every proof
/// field zero (which no check accepts).
const REFUSED_CLOSURE: graspspan_closure = graspspan_closure {
    force_closure: false,
    verdict: graspspan_verdict::GRASPSPAN_VERDICT_UNDECIDED as u32,
    certificate_force: ZERO_VEC3,
    certificate_torque: ZERO_VEC3,
    certificate_origin: ZERO_VEC3,
    witness_contacts: [0; 7],
    witness_forces: [ZERO_VEC3; 7],
    witness_extra_count: 0,
    witness_extra_contacts: [0; 5],
    witness_extra_forces: [ZERO_VEC3; 5],
    witness_extra_weights: [0.0; 5],
};

/// The zero vector.
const ZERO_VEC3: graspspan_vec3 = graspspan_vec3 {
    x: 0.0,
    y: 0.0,
    z: 0.0,
};

/// How a batch runs: on the calling thread, or on up to `threads` threads.
#[derive(Clone, Copy)]
enum Threads {
    /// The calling thread only.
    Calling,
    /// Up to this many threads, the calling one included.
    #[cfg(feature = "std")]
    Up(usize),
}

use Threads::Calling;
#[cfg(feature = "std")]
use Threads::Up;

/// What a batch runs on each grasp, and what an invalid grasp gets.
#[derive(Clone, Copy)]
struct Test<T> {
    run: fn(&Grasp) -> Result<T, Error>,
    refused: T,
}

/// The filter's batches: `passes[i]`, `false` for an invalid grasp.
const FILTER: Test<bool> = Test {
    run: crate::filter,
    refused: false,
};

/// The complete test's batches: `results[i]`, [`REFUSED_CLOSURE`] for an
/// invalid grasp.
const CLOSURE: Test<graspspan_closure> = Test {
    run: closure_answer,
    refused: REFUSED_CLOSURE,
};

/// Body of every batch entry point: checks the pointers, runs `test` on
/// every grasp of `source`, writes the outputs and the first error index,
/// and returns the status (nothing is written on a pointer error).
///
/// # Safety
/// `out` valid for `source.len()` writes of `T` not overlapping the inputs;
/// `first_error_index` valid for one write.
unsafe fn batch<S: GraspSource, T: Copy + Send>(
    source: Result<S, graspspan_status>,
    out: *mut T,
    first_error_index: *mut usize,
    threads: Threads,
    test: Test<T>,
) -> graspspan_status {
    let body = || {
        let source = source?;
        let count = source.len();
        // SAFETY: forwarded contract.
        let out = unsafe { output_array(out, count) }?;
        let first_error_index = output(first_error_index)?;
        let first = match threads {
            Threads::Calling => run_batch(&source, 0, out, &test.run, test.refused),
            #[cfg(feature = "std")]
            Threads::Up(n) => parallel::run(&source, out, &test.run, test.refused, n),
        };
        // SAFETY: checked by `output`, valid by the contract.
        unsafe { batch_status(first, count, first_error_index) }
    };
    status(body())
}

/// Section III on `count` grasps, like `graspspan_filter_batch`, and the
/// index of the first invalid grasp: on `GRASPSPAN_STATUS_OK`
/// `*first_error_index = count`; on an invalid grasp's status it is that
/// grasp's index (it gets `passes[i] = false`; every grasp is processed).
/// A NULL or misaligned pointer (arrays may be NULL only when `count = 0`)
/// or a count whose byte size overflows is refused and nothing is written.
///
/// # Safety
/// Non-NULL pointers must be valid for `count` grasps (read), `count`
/// `bool`s and one `size_t` (write), and must not overlap.
#[no_mangle]
pub unsafe extern "C" fn graspspan_filter_batch_indexed(
    grasps: *const graspspan_grasp,
    count: usize,
    passes: *mut bool,
    first_error_index: *mut usize,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    let grasps = unsafe { input_array(grasps, count) };
    // SAFETY: forwarded contract.
    unsafe { batch(grasps, passes, first_error_index, Calling, FILTER) }
}

/// The complete test (`graspspan_force_closure`) on `count` grasps:
/// `results[i]` answers for `grasps[i]`. Every grasp is processed; an invalid
/// grasp gets `force_closure = false` with an all-zero certificate, and the
/// call returns the first invalid grasp's status with its index in
/// `*first_error_index` (`count` on `GRASPSPAN_STATUS_OK`). Pointer errors
/// as in `graspspan_filter_batch_indexed`: nothing written.
///
/// # Safety
/// Non-NULL pointers must be valid for `count` grasps (read), `count`
/// `graspspan_closure`s and one `size_t` (write), and must not overlap.
#[no_mangle]
pub unsafe extern "C" fn graspspan_force_closure_batch(
    grasps: *const graspspan_grasp,
    count: usize,
    results: *mut graspspan_closure,
    first_error_index: *mut usize,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    let grasps = unsafe { input_array(grasps, count) };
    // SAFETY: forwarded contract.
    unsafe { batch(grasps, results, first_error_index, Calling, CLOSURE) }
}

/// `graspspan_filter_batch_indexed` on grasps read in place from the
/// caller's arrays (see `graspspan_strided_grasps`); `layout` itself must
/// not be NULL.
///
/// # Safety
/// `layout` valid for a read; every address it describes for `count` grasps
/// a readable `float`; `passes` valid for `count` `bool`s and
/// `first_error_index` for one `size_t` (write), not overlapping the inputs.
/// Nothing may write the inputs during the call.
#[no_mangle]
pub unsafe extern "C" fn graspspan_filter_batch_strided(
    layout: *const graspspan_strided_grasps,
    count: usize,
    passes: *mut bool,
    first_error_index: *mut usize,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    let grasps = unsafe { strided(layout, count) };
    // SAFETY: forwarded contract.
    unsafe { batch(grasps, passes, first_error_index, Calling, FILTER) }
}

/// `graspspan_force_closure_batch` on grasps read in place from the
/// caller's arrays (see `graspspan_strided_grasps`).
///
/// # Safety
/// As `graspspan_filter_batch_strided`, with `results` valid for `count`
/// `graspspan_closure`s.
#[no_mangle]
pub unsafe extern "C" fn graspspan_force_closure_batch_strided(
    layout: *const graspspan_strided_grasps,
    count: usize,
    results: *mut graspspan_closure,
    first_error_index: *mut usize,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    let grasps = unsafe { strided(layout, count) };
    // SAFETY: forwarded contract.
    unsafe { batch(grasps, results, first_error_index, Calling, CLOSURE) }
}

/// Reads and checks a strided layout for `count` grasps.
///
/// # Safety
/// A non-NULL, aligned `layout` must be readable.
unsafe fn strided(
    layout: *const graspspan_strided_grasps,
    count: usize,
) -> Result<StridedGrasps, graspspan_status> {
    // SAFETY: forwarded contract.
    StridedGrasps::new(unsafe { input(layout) }?, count)
}

/// `graspspan_filter_batch_indexed` on up to `threads` threads (the calling
/// thread included, at most 256; 0 and 1 run on the calling thread alone,
/// as do batches of fewer than `2·threads` grasps), one contiguous chunk
/// each. The answers, the status and `*first_error_index` are those of the
/// single-threaded call. Unlike the other functions it allocates (the
/// threads and their handles) and waits for the threads it starts; a thread
/// the system cannot start leaves its chunk to the calling thread. In the
/// library built with threads (feature `std`); declared when
/// `GRASPSPAN_PARALLEL` is defined.
///
/// # Safety
/// As `graspspan_filter_batch_indexed`.
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn graspspan_filter_batch_parallel(
    grasps: *const graspspan_grasp,
    count: usize,
    passes: *mut bool,
    threads: usize,
    first_error_index: *mut usize,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    let grasps = unsafe { input_array(grasps, count) };
    // SAFETY: forwarded contract.
    unsafe { batch(grasps, passes, first_error_index, Up(threads), FILTER) }
}

/// `graspspan_force_closure_batch` on up to `threads` threads, as
/// `graspspan_filter_batch_parallel`.
///
/// # Safety
/// As `graspspan_force_closure_batch`.
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn graspspan_force_closure_batch_parallel(
    grasps: *const graspspan_grasp,
    count: usize,
    results: *mut graspspan_closure,
    threads: usize,
    first_error_index: *mut usize,
) -> graspspan_status {
    // SAFETY: forwarded contract.
    let grasps = unsafe { input_array(grasps, count) };
    // SAFETY: forwarded contract.
    unsafe { batch(grasps, results, first_error_index, Up(threads), CLOSURE) }
}

/// The threads of the parallel batches (feature `std`).
#[cfg(feature = "std")]
mod parallel {
    extern crate std;

    use super::{run_batch, FirstError, Grasp, GraspSource, INVALID_ARGUMENT};
    use crate::Error;
    use std::sync::Mutex;
    use std::vec::Vec;

    /// More threads than this are never started (a larger request is
    /// served by this many).
    const MAX_THREADS: usize = 256;

    /// Splits `out` into one contiguous chunk per thread; the calling thread
    /// takes the last. Returns the first invalid grasp in batch order.
    pub(super) fn run<S: GraspSource + ?Sized, T: Copy + Send>(
        source: &S,
        out: &mut [T],
        test: &(impl Fn(&Grasp) -> Result<T, Error> + Sync),
        refused: T,
        threads: usize,
    ) -> FirstError {
        let threads = threads.min(MAX_THREADS);
        if threads <= 1 || out.len() < 2 * threads {
            return run_batch(source, 0, out, test, refused);
        }
        let chunk = out.len().div_ceil(threads);
        // Each chunk behind its own (uncontended) lock, so that a chunk
        // whose thread cannot be started is still there for this thread.
        let parts: Vec<Mutex<&mut [T]>> = out.chunks_mut(chunk).map(Mutex::new).collect();
        // Never empty here (at least 2·threads grasps); empty has no error.
        let (mine, others) = parts.split_last()?;
        std::thread::scope(|scope| {
            let mut first: FirstError = None;
            let mut workers = Vec::with_capacity(others.len());
            for (n, part) in others.iter().enumerate() {
                let start = n * chunk;
                let job = move || work(source, start, part, test, refused);
                match std::thread::Builder::new().spawn_scoped(scope, job) {
                    Ok(handle) => workers.push((start, handle)),
                    Err(_) => first = earliest(first, work(source, start, part, test, refused)),
                }
            }
            let start = others.len() * chunk;
            first = earliest(first, work(source, start, mine, test, refused));
            for (start, w) in workers {
                // Workers run only the panic-free kernel; a join failure is
                // still reported (at its chunk's start), never unwrapped.
                let result = w.join().unwrap_or(Some((start, INVALID_ARGUMENT)));
                first = earliest(first, result);
            }
            first
        })
    }

    /// One chunk, grasps `start ..`.
    fn work<S: GraspSource + ?Sized, T: Copy>(
        source: &S,
        start: usize,
        part: &Mutex<&mut [T]>,
        test: &impl Fn(&Grasp) -> Result<T, Error>,
        refused: T,
    ) -> FirstError {
        match part.lock() {
            Ok(mut slice) => run_batch(source, start, &mut slice, test, refused),
            // Poisoned only by a panic, which the kernel has no path to.
            Err(_) => Some((start, INVALID_ARGUMENT)),
        }
    }

    /// The earlier of two first errors.
    fn earliest(a: FirstError, b: FirstError) -> FirstError {
        match (a, b) {
            (Some(x), Some(y)) => Some(if y.0 < x.0 { y } else { x }),
            (x, None) => x,
            (None, y) => y,
        }
    }
}

/// A static, NUL-terminated English description of `status`; never NULL,
/// also for codes that are not a `graspspan_status` value.
#[no_mangle]
pub extern "C" fn graspspan_status_str(status: graspspan_status_code) -> *const c_char {
    let known = ALL_STATUSES.iter().find(|s| **s as u32 == status);
    let text: &'static CStr = match known {
        Some(OK) => c"ok",
        Some(NULL_POINTER) => c"a required pointer argument is NULL",
        Some(NON_FINITE) => {
            c"a position, normal, friction coefficient or origin is NaN or infinite"
        }
        Some(ZERO_NORMAL) => c"a contact normal is the zero vector",
        Some(NEGATIVE_FRICTION) => c"a friction coefficient is negative",
        Some(INVALID_ARGUMENT) => {
            c"invalid argument: count or facet number out of range, or misaligned pointer"
        }
        None => c"unknown graspspan status code",
    };
    text.as_ptr()
}

/// Every status, to recognise a code that arrives from C.
const ALL_STATUSES: [graspspan_status; 6] = [
    OK,
    NULL_POINTER,
    NON_FINITE,
    ZERO_NORMAL,
    NEGATIVE_FRICTION,
    INVALID_ARGUMENT,
];

/// The library version, `Cargo.toml`'s `CARGO_PKG_VERSION`.
const VERSION: &CStr =
    match CStr::from_bytes_with_nul(concat!(env!("CARGO_PKG_VERSION"), "\0").as_bytes()) {
        Ok(v) => v,
        Err(_) => c"unknown",
    };

/// The library version as a static, NUL-terminated string
/// `"MAJOR.MINOR.PATCH"`, equal to `GRASPSPAN_VERSION_STRING` of the header
/// it was built with; never NULL.
#[no_mangle]
pub extern "C" fn graspspan_version() -> *const c_char {
    VERSION.as_ptr()
}

/// Firmware and C programs that link no other Rust code need a panic
/// handler from somewhere; with the `panic-handler` feature (and without
/// `std`) the library brings one. It is never reached: the kernel has no
/// panicking path. On `target_os = "none"` it parks the core; on hosted
/// targets it calls the C library's `abort()` (panic=abort semantics).
/// Without the feature, std or the Rust firmware brings its own.
#[cfg(all(feature = "panic-handler", not(feature = "std")))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    #[cfg(not(target_os = "none"))]
    {
        extern "C" {
            fn abort() -> !;
        }
        // SAFETY: `abort` takes no arguments and never returns.
        unsafe { abort() }
    }
    #[cfg(target_os = "none")]
    loop {
        core::hint::spin_loop();
    }
}
