//! Scalar functions the kernel needs that `core` does not provide: the square
//! root (from `libm`, or from `micromath` refined by Newton steps) and exact
//! power-of-two rescaling.
//!
//! Error bounds:
//! - [`sqrt`] with the `libm` backend is correctly rounded (error <= 0.5 ulp);
//!   on AVX builds of x86_64 it is the same IEEE instruction, emitted by the
//!   compiler.
//!   With the `micromath` backend, micromath's approximation (a few percent)
//!   is refined by three Newton steps, which brings it to within 2 ulp; the
//!   kernel's certificate margin (half of the published certificate slack, about
//!   80 ulp of a unit quantity) covers that, so soundness is unchanged and
//!   only the width of the rounding band differs.
//! - [`pow2_scale_for`] is exact: it returns a power of two, so multiplying by
//!   it never rounds (barring underflow to subnormals, which it avoids).

/// Square root of a non-negative finite `x`; returns 0 for `x <= 0` and NaN
/// for NaN (callers treat NaN as "cannot certify").
#[inline]
pub fn sqrt(x: f32) -> f32 {
    if x <= 0.0 {
        return 0.0;
    }
    backend_sqrt(x)
}

#[cfg(all(
    feature = "libm",
    not(all(target_arch = "x86_64", target_feature = "avx"))
))]
#[inline]
fn backend_sqrt(x: f32) -> f32 {
    libm::sqrtf(x)
}

/// In builds for AVX machines (`-C target-cpu=x86-64-v3` and up) the square
/// root is the compiler's own `vsqrtss`, the same correctly rounded IEEE
/// operation as `libm`'s: `libm` issues the legacy-encoded `sqrtss` from
/// inline assembly, and legacy SSE instructions in AVX code stall on the
/// upper halves of the vector registers.
#[cfg(all(feature = "libm", target_arch = "x86_64", target_feature = "avx"))]
#[inline]
#[allow(unsafe_code)]
fn backend_sqrt(x: f32) -> f32 {
    use core::arch::x86_64::{_mm_cvtss_f32, _mm_set_ss, _mm_sqrt_ss};
    // SAFETY: the intrinsics need SSE, which this build has (AVX implies
    // it); they touch no memory.
    unsafe { _mm_cvtss_f32(_mm_sqrt_ss(_mm_set_ss(x))) }
}

#[cfg(all(feature = "micromath", not(feature = "libm")))]
#[inline]
fn backend_sqrt(x: f32) -> f32 {
    use micromath::F32Ext;
    // micromath's estimate is within a few percent; three Newton steps
    // (quadratic convergence: 3e-2 -> 5e-4 -> 1e-7 -> ulp) make it accurate.
    let mut y = F32Ext::sqrt(x);
    if !(y > 0.0) {
        return y;
    }
    let mut step = 0;
    while step < 3 {
        y = 0.5 * (y + x / y);
        step += 1;
    }
    y
}

#[cfg(not(any(feature = "libm", feature = "micromath")))]
compile_error!(
    "graspspan needs a math backend: enable the `libm` (default) or `micromath` feature"
);

/// A power of two `s` such that `m * s` lies in `[1, 2)`, for normal finite
/// `m > 0`. Returns 1 for zero, subnormals, NaN and infinity (subnormals are
/// first brought into range by [`TWO_POW_64`], see `Vec3::rescaled`).
///
/// Scaling a vector by `s` is exact and keeps squared norms far from overflow
/// and underflow, which is why directions are rescaled before they are
/// normalised.
#[inline]
pub fn pow2_scale_for(m: f32) -> f32 {
    if !(m >= f32::MIN_POSITIVE) || !m.is_finite() {
        return 1.0;
    }
    let exponent = ((m.to_bits() >> 23) & 0xff) as i32 - 127; // in [-126, 127]
    if exponent == 127 {
        // 2^-127 is subnormal: build it as 2^-126 / 2 (exact).
        return f32::from_bits(1 << 23) * 0.5;
    }
    f32::from_bits(((127 - exponent) as u32) << 23)
}

/// 2^64, exact; lifts any subnormal into the normal range.
pub const TWO_POW_64: f32 = 18_446_744_073_709_551_616.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sqrt_matches_known_values() {
        assert_eq!(sqrt(4.0), 2.0);
        assert_eq!(sqrt(0.0), 0.0);
        assert_eq!(sqrt(-1.0), 0.0);
        assert!((sqrt(2.0) - core::f32::consts::SQRT_2).abs() <= f32::EPSILON);
    }

    #[test]
    fn pow2_scale_brings_into_unit_range() {
        for &m in &[1.2e-38f32, 1e-20, 0.3, 1.0, 1.5, 7.0, 1e20, 1.7e38, 3e38] {
            let s = pow2_scale_for(m);
            let scaled = m * s;
            assert!((1.0..2.0).contains(&scaled), "m={m} s={s} scaled={scaled}");
        }
        assert_eq!(pow2_scale_for(0.0), 1.0);
        assert_eq!(pow2_scale_for(f32::NAN), 1.0);
        assert_eq!(pow2_scale_for(1e-45), 1.0);
    }
}
