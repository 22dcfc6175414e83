//! The reference table compiled in by `build.rs`: every 7th grasp of
//! `tests/data/grasps.txt` with its six labels (force, t0..t3, closure;
//! `0` no, `1` yes, `2` inside the tolerance band) and the host's answers,
//! plus every grasp of `tests/data/bad.txt`.

use graspspan::{Contact, Grasp, Vec3};

/// One reference grasp.
pub struct Case {
    /// Line number (0-based) in `grasps.txt`.
    pub line: u16,
    /// The 28 f32 values as bits: per contact `px py pz nx ny nz mu`.
    pub values: [u32; 28],
    /// Labels: force, torques about contacts 0..=3, closure.
    pub labels: [u8; 6],
    /// The host's verdicts: bit 0 forces span, bit `1 + k` torques about
    /// contact `k` span, bit 5 force closure.
    pub host: u8,
}

/// Label index of the closure answer.
pub const CLOSURE: usize = 5;

/// Label value for "inside the tolerance band: either answer is fine".
pub const EITHER: u8 = 2;

impl Case {
    /// The grasp, bit for bit as in the reference file.
    pub fn grasp(&self) -> Grasp {
        grasp_from_bits(&self.values)
    }

    /// Does the host say test `t` (0 forces, 1..=4 torques, 5 closure) holds?
    pub fn host_spans(&self, t: usize) -> bool {
        self.host & (1 << t) != 0
    }
}

/// A grasp from 28 f32 bit patterns.
pub fn grasp_from_bits(values: &[u32; 28]) -> Grasp {
    let v = |i: usize, k: usize| f32::from_bits(values[7 * i + k]);
    Grasp::new(core::array::from_fn(|i| {
        Contact::new(
            Vec3::new(v(i, 0), v(i, 1), v(i, 2)),
            Vec3::new(v(i, 3), v(i, 4), v(i, 5)),
            v(i, 6),
        )
    }))
}

include!(concat!(env!("OUT_DIR"), "/table.rs"));
