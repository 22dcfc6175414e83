//! The test kit of graspspan: one home for the support code of its
//! integration tests, benches, examples and fuzz targets.
//!
//! - [`data`]: loaders for the reference set in `tests/data/`;
//! - [`lp`]: positive spanning of finite vector sets in R^D by a dense
//!   phase-1 simplex — an oracle independent of the paper's construction;
//! - [`oracle`]: bracketing polyhedral cones and [`oracle::Truth`] for the
//!   force, torque and force-closure questions;
//! - [`check`]: the exact f64 checks of the published certificates (the one
//!   Rust statement of them on the host);
//! - [`margin`]: the magnitude band (a certificate with a small relative
//!   slack exists on the true cones, found by cutting planes, checked exactly);
//! - [`exact`]: the exact integer check of closure witnesses;
//! - [`gen`]: seeded random grasp generators;
//! - [`motion`]: rotations and rigid motions for invariance tests;
//! - [`shapes`]: hand-derived grasps (the regular tetrahedron);
//! - [`mesh`]: the shipped models, area-weighted surface sampling and the
//!   random four-contact grasps of the Section VI experiment;
//! - [`capi`] (feature `capi`): builders in the C types and the
//!   struct-of-arrays layout of the strided C entry points.
//!
//! The kit links graspspan as the tests do: the library's own unit tests
//! cannot use it (it depends on graspspan), integration tests, examples and
//! benches can.

#[cfg(feature = "capi")]
pub mod capi;
pub mod check;
pub mod data;
pub mod exact;
pub mod gen;
pub mod lp;
pub mod margin;
pub mod mesh;
pub mod motion;
pub mod oracle;
pub mod shapes;

pub use check::{force_certificate_ok, torque_certificate_ok, wrench_certificate_ok};
pub use data::{
    answers, describe, fields, grasp_of, grasp_of_hex, load_bad, load_grasps, load_reference,
    parse_grasp, Labeled,
};
pub use oracle::{Oracle, Side, Truth};

/// A seeded ChaCha RNG.
pub fn rng(seed: u64) -> rand_chacha::ChaCha8Rng {
    use rand::SeedableRng;
    rand_chacha::ChaCha8Rng::seed_from_u64(seed)
}

/// Adds the named counters of one tally into another:
/// `add_counts!(sum, part; a, b)` is `sum.a += part.a; sum.b += part.b;`.
#[macro_export]
macro_rules! add_counts {
    ($sum:expr, $part:expr; $($field:ident),+ $(,)?) => {
        $($sum.$field += $part.$field;)+
    };
}
