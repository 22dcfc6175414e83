//! Hand-derived grasps whose answers follow from symmetry.

use graspspan::{Contact, Grasp, Vec3};

/// Vertices of a regular tetrahedron centred at the origin (also four
/// directions that sum to zero and have rank 3).
pub const TETRAHEDRON: [Vec3; 4] = [
    Vec3::new(1.0, 1.0, 1.0),
    Vec3::new(1.0, -1.0, -1.0),
    Vec3::new(-1.0, 1.0, -1.0),
    Vec3::new(-1.0, -1.0, 1.0),
];

/// Fingers on the vertices of [`TETRAHEDRON`] pressing towards its centre
/// with friction `mu` (force closure for every `mu >= 0`: the normals alone
/// positively span R^3 and every torque test spans by symmetry).
pub fn tetrahedron(mu: f32) -> Grasp {
    Grasp::new(TETRAHEDRON.map(|p| Contact::new(p, -p, mu)))
}
