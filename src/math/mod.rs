//! Vector math: the scalar backend and the 3-vector type every other module
//! is written in (the paper's Section II notation: forces, torques and plane
//! normals are all vectors of R^3).
//!
//! Nothing here knows about grasps; data flows one way, from this module up.

pub(crate) mod lanes;
pub mod linear;
pub mod scalar;
pub mod vec3;

pub use vec3::Vec3;
