//! The C ABI (Sections III–V of the paper behind `extern "C"`): the filter
//! of Section III, the force test of Section IV and the torque test of
//! Section V, with `#[repr(C)]` mirrors of the kernel's types.
//!
//! One thin layer, the only `unsafe` code of the crate. Every function
//! checks every pointer (NULL or misaligned → an error status, nothing read
//! or written), copies the C structs into the kernel's own types, calls the
//! safe kernel, and writes its outputs only when it returns
//! [`graspspan_status::GRASPSPAN_STATUS_OK`] (the one exception,
//! [`graspspan_filter_batch`], is documented there). Nothing allocates and
//! nothing can unwind across the boundary: the kernel has no panicking path
//! and the release profile aborts on panic.
//!
//! `include/graspspan.h` is generated from this file by cbindgen (see
//! `cbindgen.toml`); the C names are a published contract.
#![allow(non_camel_case_types)]

// A `no_std` staticlib or cdylib needs a panic handler. On hosted targets
// std provides it (it is never reached: the kernel has no panicking path).
#[cfg(not(target_os = "none"))]
extern crate std;

use core::ffi::c_char;
use core::ffi::CStr;

use crate::{Closure, Contact, Error, FilterReport, Grasp, Span, Vec3};

/// Result of every entry point. `GRASPSPAN_STATUS_OK` (0) means the outputs
/// were written; any other value means the input was refused and (except for
/// `graspspan_filter_batch`) nothing was written.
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

/// The answer of a complete force-closure test. When `force_closure` is
/// false the certificate is a wrench-space direction `(force, torque)` about
/// `origin` with `force·f + torque·((p_i − origin) × f) >= 0` for every
/// contact `i` and every force `f` of its friction cone, checked with
/// `g_i = force + torque × (p_i − origin)` as
/// `g_i·n̂ >= |g_i| sin θ_i − 1e-5·(|force| + |torque|·|p_i − origin|)`.
/// When `force_closure` is true all three vectors are zero.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct graspspan_closure {
    /// Is the grasp force closure (do its wrenches positively span R^6)?
    pub force_closure: bool,
    /// Force part of the separating direction (zero when force closure).
    pub certificate_force: graspspan_vec3,
    /// Torque part of the separating direction, paired with torques about
    /// `certificate_origin` (zero when force closure).
    pub certificate_torque: graspspan_vec3,
    /// The point torques are taken about (zero when force closure).
    pub certificate_origin: graspspan_vec3,
}

impl From<&Closure> for graspspan_closure {
    fn from(c: &Closure) -> graspspan_closure {
        match c.certificate() {
            None => graspspan_closure {
                force_closure: true,
                ..Default::default()
            },
            Some(w) => graspspan_closure {
                force_closure: false,
                certificate_force: w.force.into(),
                certificate_torque: w.torque.into(),
                certificate_origin: w.origin.into(),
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
        Error::InvalidCount { .. } | Error::InvalidFacets { .. } => INVALID_ARGUMENT,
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
    let mut first_error = Ok(());
    for (g, p) in grasps.iter().zip(passes.iter_mut()) {
        *p = match crate::filter(&Grasp::from(g)) {
            Ok(verdict) => verdict,
            Err(e) => {
                first_error = first_error.and(Err(status_of(e)));
                false
            }
        };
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
/// filter first, then GJK in wrench space). `result->force_closure` false
/// comes with a verified certificate (see `graspspan_closure`); true is the
/// exact truth outside a band of 1e-3 rad of cone half-angle (and the
/// conservative answer inside it). `*result` is written only on
/// `GRASPSPAN_STATUS_OK`.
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
unsafe fn closure_into(
    grasp: *const graspspan_grasp,
    result: *mut graspspan_closure,
    test: impl FnOnce(&Grasp) -> Result<Closure, Error>,
) -> Result<(), graspspan_status> {
    // SAFETY: forwarded contract.
    let grasp = Grasp::from(unsafe { input(grasp) }?);
    let result = output(result)?;
    let answer = test(&grasp).map_err(status_of)?;
    // SAFETY: checked by `output`, valid by the contract.
    unsafe { write(result, graspspan_closure::from(&answer)) };
    Ok(())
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

/// Firmware that links only C code needs a panic handler from somewhere;
/// with the `panic-handler` feature on `target_os = "none"` the library
/// brings one (never reached: the kernel has no panicking path). Without the
/// feature, Rust firmware brings its own.
#[cfg(all(target_os = "none", feature = "panic-handler"))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {
        core::hint::spin_loop();
    }
}
