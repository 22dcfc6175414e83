//! Rounding control for the certified interval of the Ferrari–Canny
//! measure (Ferrari & Canny, "Planning optimal grasps", ICRA 1992: ε is the
//! radius of the largest ball about the origin inside the convex hull of
//! the contact wrench disks `D_i = {(f, (p_i − c) × f / L) : f = n̂_i + t,
//! t ⊥ n̂_i, |t| <= mu_i}`).
//!
//! Every quantity of the measure is computed in f64 from the f32 inputs.
//! Each computed value carries a rounding error below a few dozen units of
//! 2^-53 (1.1e-16) of the magnitudes it is formed from; the bounds add
//! [`MARGIN`] = 1e-12 of those magnitudes (or of a computed bound on
//! them, such as `|ν||v|` for `Σ|ν_k v_k|`) instead, a thousandfold
//! headroom that no rounding analysis of these short formulas can
//! approach, and still a billionth of the smallest tolerance the measure
//! is asked for.

/// Relative error margin added (or subtracted) wherever a computed f64 is
/// turned into a bound: 1e-12 of the magnitude of the terms it is formed
/// from (see the module docs).
pub(crate) const MARGIN: f64 = 1e-12;

/// A point or direction of wrench space in f64 (force, then torque / L).
pub(crate) type Point = [f64; 6];

/// Dot product in R^6, as two partial sums over the even and the odd
/// coordinates: the two lanes of 2-wide vector multiplies and adds, which
/// the compiler forms from this (one running sum keeps its five adds in
/// sequence, one lane each). Any order of the six products and five sums
/// has the same bound on its rounding, a few units of 2^-53 of
/// `Σ|a_k b_k|`, which [`MARGIN`] covers with its thousandfold headroom.
#[inline]
pub(crate) fn dot(a: &Point, b: &Point) -> f64 {
    let [a0, a1, a2, a3, a4, a5] = *a;
    let [b0, b1, b2, b3, b4, b5] = *b;
    (a0 * b0 + a2 * b2 + a4 * b4) + (a1 * b1 + a3 * b3 + a5 * b5)
}

/// Square root of `x >= 0` (0 for `x <= 0`, NaN for NaN), within an ulp
/// or two: `libm`'s correctly rounded one, or Newton steps from the f32
/// backend's estimate on an exactly rescaled argument.
#[inline]
pub(crate) fn sqrt(x: f64) -> f64 {
    if !(x > 0.0) {
        return if x.is_nan() { x } else { 0.0 };
    }
    backend_sqrt(x)
}

#[cfg(feature = "libm")]
#[inline]
fn backend_sqrt(x: f64) -> f64 {
    libm::sqrt(x)
}

#[cfg(not(feature = "libm"))]
fn backend_sqrt(x: f64) -> f64 {
    if !x.is_finite() {
        return x;
    }
    // x = m·4^k with m in [1, 4): sqrt(x) = sqrt(m)·2^k, every scaling exact.
    let exponent = ((x.to_bits() >> 52) & 0x7ff) as i64 - 1023;
    let k = if exponent < -1020 {
        // Subnormal or tiny: lift by 2^200 first (exact), undo by 2^-100.
        return backend_sqrt(x * pow2(200)) * pow2(-100);
    } else {
        exponent.div_euclid(2)
    };
    let m = x * pow2(-2 * k);
    let mut y = f64::from(crate::math::scalar::sqrt(m as f32));
    // The f32 estimate is within a few ulp of f32 (or a few percent for
    // micromath refined by the kernel's own Newton steps); three f64
    // Newton steps bring it to an ulp of f64.
    let mut step = 0;
    while step < 3 {
        y = 0.5 * (y + m / y);
        step += 1;
    }
    y * pow2(k)
}

/// `2^k` for `k` in the normal exponent range, exactly.
#[cfg(not(feature = "libm"))]
fn pow2(k: i64) -> f64 {
    let biased = (k + 1023).clamp(1, 2046) as u64;
    f64::from_bits(biased << 52)
}

/// Euclidean norm in R^6.
#[inline]
pub(crate) fn norm(a: &Point) -> f64 {
    sqrt(dot(a, a))
}

/// The largest f32 not above `x` (NaN stays NaN; values beyond the f32
/// range go to the infinities or to `±f32::MAX` on the safe side).
pub(crate) fn f32_down(x: f64) -> f32 {
    let y = x as f32;
    if f64::from(y) > x {
        next_down(y)
    } else {
        y
    }
}

/// The smallest f32 not below `x`.
pub(crate) fn f32_up(x: f64) -> f32 {
    -f32_down(-x)
}

/// The f32 just below `y` (for finite or infinite non-NaN `y`).
fn next_down(y: f32) -> f32 {
    if y.is_nan() || y == f32::NEG_INFINITY {
        return y;
    }
    if y == 0.0 {
        return -f32::from_bits(1);
    }
    let bits = y.to_bits();
    if y > 0.0 {
        f32::from_bits(bits - 1)
    } else {
        f32::from_bits(bits + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn directed_conversions_bracket_the_value() {
        for &x in &[0.1f64, -0.1, 1.0 / 3.0, 1e-40, -1e-40, 0.0, 1e39, 2.5] {
            let (lo, hi) = (f32_down(x), f32_up(x));
            assert!(f64::from(lo) <= x && x <= f64::from(hi), "{x}: {lo} {hi}");
            assert!(hi >= lo);
        }
        assert_eq!(f32_down(0.5), 0.5);
        assert_eq!(f32_up(0.5), 0.5);
    }

    #[test]
    fn square_root_is_within_an_ulp() {
        for &x in &[2.0f64, 1e-300, 3e300, 0.7, 1e-310, 123456.789] {
            let y = sqrt(x);
            assert!(((y * y - x) / x).abs() < 1e-15, "{x}: {y}");
        }
        assert_eq!(sqrt(0.0), 0.0);
        assert_eq!(sqrt(-1.0), 0.0);
    }
}
