//! The 3-vector of the paper's Section II (forces, torques, plane normals),
//! with the handful of operations the kernel uses. All operations are plain
//! IEEE f32 arithmetic: each result component carries at most a few ulp of
//! rounding, which the certificate margin covers.

use core::ops::{Add, Mul, Neg, Sub};

use super::scalar;

/// A vector of R^3 in single precision.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Vec3 {
    /// First component.
    pub x: f32,
    /// Second component.
    pub y: f32,
    /// Third component.
    pub z: f32,
}

impl Vec3 {
    /// The zero vector.
    pub const ZERO: Vec3 = Vec3::new(0.0, 0.0, 0.0);

    /// A vector from its components.
    #[inline]
    pub const fn new(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3 { x, y, z }
    }

    /// Dot product.
    #[inline]
    pub fn dot(self, o: Vec3) -> f32 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Cross product `self × o`.
    #[inline]
    pub fn cross(self, o: Vec3) -> Vec3 {
        Vec3::new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }

    /// Squared Euclidean norm.
    #[inline]
    pub fn norm_squared(self) -> f32 {
        self.dot(self)
    }

    /// Euclidean norm (may overflow for components above ~1e19; use
    /// [`Vec3::normalized`] for directions).
    #[inline]
    pub fn norm(self) -> f32 {
        scalar::sqrt(self.norm_squared())
    }

    /// Largest absolute component (NaN-propagating comparisons are avoided:
    /// a NaN component yields NaN only if every comparison fails).
    #[inline]
    pub fn max_abs(self) -> f32 {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// Sum of absolute components: a cheap bound with `|v| <= l1 <= √3·|v|`.
    #[inline]
    pub fn l1_norm(self) -> f32 {
        self.x.abs() + self.y.abs() + self.z.abs()
    }

    /// True when every component is finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// The same vector multiplied by the exact power of two that brings its
    /// largest component into `[1, 2)`; zero stays zero.
    #[inline]
    pub fn rescaled(self) -> Vec3 {
        let m = self.max_abs();
        // Subnormal: lift by 2^64 first (exact), then scale.
        let v = if m > 0.0 && m < f32::MIN_POSITIVE {
            self * scalar::TWO_POW_64
        } else {
            self
        };
        v * scalar::pow2_scale_for(v.max_abs())
    }

    /// The components in f64 (exact: every f32 is an f64).
    #[inline]
    pub fn to_f64(self) -> [f64; 3] {
        [f64::from(self.x), f64::from(self.y), f64::from(self.z)]
    }

    /// The unit vector in this direction, or `None` for the zero vector and
    /// non-finite input. Exact power-of-two rescaling first, so tiny
    /// (subnormal) and huge vectors normalise without under- or overflow.
    /// (Out of line on microcontrollers, where each inlined copy of the
    /// rescaling costs code.)
    #[cfg_attr(any(target_arch = "x86_64", target_arch = "aarch64"), inline)]
    #[cfg_attr(
        not(any(target_arch = "x86_64", target_arch = "aarch64")),
        inline(never)
    )]
    pub fn normalized(self) -> Option<Vec3> {
        if !self.is_finite() {
            return None;
        }
        // Fast path: the squared norm is a normal float, far from overflow.
        let n2 = self.norm_squared();
        if n2 > 1e-30 && n2 < 1e30 {
            return Some(self * (1.0 / scalar::sqrt(n2)));
        }
        let r = self.rescaled();
        let n2 = r.norm_squared();
        if !(n2 > 0.0) {
            return None;
        }
        Some(r * (1.0 / scalar::sqrt(n2)))
    }
}

impl Add for Vec3 {
    type Output = Vec3;
    #[inline]
    fn add(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl Sub for Vec3 {
    type Output = Vec3;
    #[inline]
    fn sub(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl Neg for Vec3 {
    type Output = Vec3;
    #[inline]
    fn neg(self) -> Vec3 {
        Vec3::new(-self.x, -self.y, -self.z)
    }
}

impl Mul<f32> for Vec3 {
    type Output = Vec3;
    #[inline]
    fn mul(self, s: f32) -> Vec3 {
        Vec3::new(self.x * s, self.y * s, self.z * s)
    }
}

/// A random vector with coordinates uniform in `[-1, 1)` (for tests).
#[cfg(test)]
pub(crate) fn random_in_cube(rng: &mut impl rand::Rng) -> Vec3 {
    Vec3::new(
        rng.gen_range(-1.0..1.0),
        rng.gen_range(-1.0..1.0),
        rng.gen_range(-1.0..1.0),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cross_is_right_handed() {
        let x = Vec3::new(1.0, 0.0, 0.0);
        let y = Vec3::new(0.0, 1.0, 0.0);
        assert_eq!(x.cross(y), Vec3::new(0.0, 0.0, 1.0));
    }

    #[test]
    fn normalizes_tiny_and_huge() {
        for &s in &[1e-40f32, 1e-20, 1.0, 1e20, 3e38] {
            let n = Vec3::new(0.75 * s, 0.0, s).normalized();
            assert!(
                n.is_some_and(|n| (n.norm() - 1.0).abs() < 1e-6),
                "{s}: {n:?}"
            );
        }
        assert!(Vec3::ZERO.normalized().is_none());
        assert!(Vec3::new(f32::NAN, 0.0, 1.0).normalized().is_none());
    }
}
