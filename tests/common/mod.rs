//! Shared test support (used by several test crates; not every crate uses
//! every item):
//! - [`data`]: loaders for the reference set in `tests/data/`;
//! - [`lp`]: positive spanning of finite vector sets in R^D by a dense
//!   phase-1 simplex — an oracle independent of the paper's construction;
//! - [`oracle`]: bracketing polyhedral cones and [`oracle::Truth`] for the
//!   force, torque and force-closure questions;
//! - [`check`]: the exact f64 checks of the published certificates;
//! - [`margin`]: the magnitude band (a certificate with a small relative
//!   slack exists on the true cones, found by cutting planes, checked exactly);
//! - [`exact`]: the exact integer check of closure witnesses;
//! - [`gen`]: seeded random grasp generators;
//! - [`motion`]: rotations and rigid motions for invariance tests.
#![allow(dead_code, unused_imports)]

pub mod check;
pub mod data;
pub mod exact;
pub mod gen;
pub mod lp;
pub mod margin;
pub mod motion;
pub mod oracle;

pub use check::{force_certificate_ok, torque_certificate_ok, wrench_certificate_ok};
pub use data::{
    answers, describe, fields, grasp_of, load_bad, load_grasps, load_reference, parse_grasp,
    Labeled,
};
pub use oracle::{Oracle, Side, Truth};

/// A seeded ChaCha RNG.
pub fn rng(seed: u64) -> rand_chacha::ChaCha8Rng {
    use rand::SeedableRng;
    rand_chacha::ChaCha8Rng::seed_from_u64(seed)
}
