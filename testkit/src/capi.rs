//! Support of the C-layer tests (`tests/capi*.rs`): vector and grasp
//! builders in the C types, and grasps laid out as struct-of-arrays for the
//! strided entry points (the rest of the kit speaks the Rust API).

use graspspan::capi::*;

/// Asserts that every call of a table answered `expected`; a failure names
/// the table (`what`) and the call by its index.
pub fn assert_statuses(what: &str, statuses: &[graspspan_status], expected: graspspan_status) {
    for (i, s) in statuses.iter().enumerate() {
        assert_eq!(*s, expected, "{what}: call {i} of the table");
    }
}

/// A C vector.
pub const fn v(x: f32, y: f32, z: f32) -> graspspan_vec3 {
    graspspan_vec3 { x, y, z }
}

/// Vertices of a regular tetrahedron centred at the origin.
pub const TETRA: [graspspan_vec3; 4] = [
    v(1.0, 1.0, 1.0),
    v(1.0, -1.0, -1.0),
    v(-1.0, 1.0, -1.0),
    v(-1.0, -1.0, 1.0),
];

/// Fingers on the regular tetrahedron pressing towards its centre with
/// friction `mu` (force closure for mu = 0.5: every test spans).
pub fn tetrahedron(mu: f32) -> graspspan_grasp {
    graspspan_grasp {
        contacts: TETRA.map(|p| graspspan_contact {
            position: p,
            normal: v(-p.x, -p.y, -p.z),
            mu,
        }),
    }
}

/// Grasps as struct-of-arrays: positions and normals column-major `3 × 4N`
/// (component stride 4·4N bytes, like an Eigen `Matrix3Xf` transposed), mu
/// as `N × 4`. Boxed slices of exactly the needed length, so that Miri
/// catches any read past them.
pub struct Soa {
    positions: Box<[f32]>,
    normals: Box<[f32]>,
    mu: Box<[f32]>,
}

impl Soa {
    /// The layout of `g`.
    pub fn of(g: &[graspspan_grasp]) -> Soa {
        let n = g.len();
        let mut s = Soa {
            positions: vec![0.0; 12 * n].into_boxed_slice(),
            normals: vec![0.0; 12 * n].into_boxed_slice(),
            mu: vec![0.0; 4 * n].into_boxed_slice(),
        };
        for (i, grasp) in g.iter().enumerate() {
            for (k, c) in grasp.contacts.iter().enumerate() {
                let col = 4 * i + k;
                let p = [c.position.x, c.position.y, c.position.z];
                let q = [c.normal.x, c.normal.y, c.normal.z];
                for j in 0..3 {
                    s.positions[j * 4 * n + col] = p[j];
                    s.normals[j * 4 * n + col] = q[j];
                }
                s.mu[col] = c.mu;
            }
        }
        s
    }

    /// The strided description of the arrays (valid while `self` lives).
    pub fn layout(&self) -> graspspan_strided_grasps {
        let n = self.mu.len() / 4;
        let vec3 = |base: &[f32]| graspspan_strided_vec3 {
            base: base.as_ptr(),
            grasp_stride: 16,
            contact_stride: 4,
            component_stride: 16 * n,
        };
        graspspan_strided_grasps {
            positions: vec3(&self.positions),
            normals: vec3(&self.normals),
            mu: graspspan_strided_float {
                base: self.mu.as_ptr(),
                grasp_stride: 16,
                contact_stride: 4,
            },
        }
    }
}
