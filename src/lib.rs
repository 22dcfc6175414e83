//! # graspspan
//!
//! Decides, in constant time and without linearizing the friction cones,
//! whether a four-fingered 3D grasp can possibly be force closure — and
//! proves it when it cannot. It implements the method of "Positive Span of
//! Force and Torque Components of Four-Fingered Three-Dimensional
//! Force-Closure Grasps": a force-closure grasp must have friction cones that
//! positively span the force space R^3 ([`forces_span`], Section IV), and for
//! each contact `K` torque sets of the other contacts about `p_K` that
//! positively span R^3 ([`torques_span`], Section V). [`filter()`] runs the five
//! tests (Section III).
//!
//! Every "no" carries a certificate: a separating direction anyone can check
//! ([`verify_force_certificate`], [`verify_torque_certificate`]). The kernel
//! verifies each certificate before it answers, with a margin that covers its
//! own rounding; whatever it cannot certify it answers "spans", so the filter
//! never rejects a force-closure grasp.
//!
//! The kernel is `no_std`, allocation-free, panic-free, uses `f32` and no
//! trigonometry.
//!
//! The complete test [`force_closure`] answers with a proof either way: a
//! [`WrenchCertificate`] for "not force closure", a [`ClosureWitness`]
//! (seven contact forces whose wrenches positively span R^6,
//! [`verify_closure_witness`]) for "force closure", or
//! [`Closure::Undecided`] where neither can be proven.
//!
//! # Features
//!
//! - `libm` (default): square roots from the `libm` crate, correctly
//!   rounded.
//! - `micromath`: square roots from `micromath`, refined by Newton steps
//!   (smaller code on small MCUs; soundness unchanged).
//! - `exact-search` (default): the f64 interior search after undecided GJK
//!   runs of the exact test (about 7 KiB of code on Cortex-M4F).
//! - `std`: `std::error::Error` for [`Error`] and [`QualityError`], and
//!   `filter_batch_parallel` on threads.
//! - `capi`: the C ABI (module `capi`, header `include/graspspan.h`).
//! - `panic-handler`: the library's own `#[panic_handler]` for C programs
//!   that link no other Rust code (never reached).
//!
//! # Minimum supported Rust version
//!
//! Rust 1.88 (`rust-version` in `Cargo.toml`).
//!
//! # Thread safety
//!
//! Every function is re-entrant: the library has no global or thread-local
//! state, every type is `Send` and `Sync`, and any function may run on any
//! number of threads at once.
//!
//! ```
//! use graspspan::{filter_report, Contact, Grasp, Vec3};
//! let p = [Vec3::new(1.0, 1.0, 1.0), Vec3::new(1.0, -1.0, -1.0),
//!          Vec3::new(-1.0, 1.0, -1.0), Vec3::new(-1.0, -1.0, 1.0)];
//! // Fingers pressing along the same direction: forces cannot span.
//! let grasp = Grasp::new(p.map(|p| Contact::new(p, Vec3::new(0.0, 0.0, 1.0), 0.5)));
//! let report = filter_report(&grasp)?;
//! assert!(!report.passes());
//! let proved = report.forces.certificate()
//!     .map(|v| graspspan::verify_force_certificate(&grasp.contacts, v));
//! assert_eq!(proved, Some(Ok(true)));
//! # Ok::<(), graspspan::Error>(())
//! ```
#![cfg_attr(not(test), no_std)]
#![deny(missing_docs)]
#![deny(unsafe_code)]
#![cfg_attr(
    not(test),
    deny(
        clippy::unwrap_used,
        clippy::expect_used,
        clippy::panic,
        clippy::indexing_slicing
    )
)]
// Negated comparisons are deliberate throughout: `!(x >= y)` is true for NaN,
// which must land on the conservative branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

// The curated API is the `pub use` list below (and the C layer, `capi`).
// The modules stay reachable for the library's own tests, fuzzing and
// firmware checks, hidden from the documentation and outside the semver
// promise: their items can change in any release.
#[cfg(feature = "capi")]
#[allow(unsafe_code)]
pub mod capi;
#[doc(hidden)]
pub mod certificate;
#[doc(hidden)]
pub mod closure;
#[doc(hidden)]
pub mod cone;
#[doc(hidden)]
pub mod contact;
#[doc(hidden)]
pub mod error;
// Section V-A: the quick proofs of the four torque tests in four lanes.
mod fans;
#[doc(hidden)]
pub mod filter;
#[doc(hidden)]
pub mod force;
#[doc(hidden)]
pub mod math;
#[cfg(feature = "std")]
#[doc(hidden)]
pub mod parallel;
#[doc(hidden)]
pub mod quality;
mod screen;
#[doc(hidden)]
pub mod separation;
#[doc(hidden)]
pub mod torque;
#[doc(hidden)]
pub mod witness;

pub use certificate::{
    verify_force_certificate, verify_torque_certificate, Span, CERTIFICATE_SLACK,
};
pub use closure::{
    force_closure, force_closure_gjk, verify_wrench_certificate, Closure, LinearizedClosure,
    Verdict, WrenchCertificate,
};
pub use cone::FrictionCone;
pub use contact::{Contact, Grasp};
pub use error::Error;
pub use filter::{filter, filter_batch, filter_report, first_rejection, FilterReport, Rejection};
pub use force::forces_span;
pub use math::Vec3;
#[cfg(feature = "std")]
pub use parallel::filter_batch_parallel;
pub use quality::{
    quality, quality_in, Quality, QualityConfig, QualityError, QualityExit, QualityWorkspace,
};
pub use torque::{torques_span, TorqueSet};
pub use witness::{verify_closure_witness, ClosureWitness, WITNESS_EXTRAS, WITNESS_FORCES};
