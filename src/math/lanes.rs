//! Fixed-width lanes: `L` independent 3-vectors in structure-of-arrays form,
//! for the cheap-certificate screen that the filter runs on one grasp
//! (`L = 4`, one lane per torque test, or `L = 1`) and the batch runs on
//! blocks of grasps (`L = 8`).
//!
//! Every operation is a plain loop over the `L` lanes with the same IEEE f32
//! operations, in the same order, as [`super::Vec3`]'s scalar code, so a lane
//! computes bit for bit what `L = 1` computes: the batch and the single call
//! give identical answers by construction. The loops have no branches and no
//! calls, which is what lets the compiler turn them into vector instructions
//! on stable Rust; nothing here takes a square root or divides except
//! [`div`].

/// `L` lanes of `f32`.
pub type Lanes<const L: usize> = [f32; L];

/// `L` lanes of a condition: all bits set for true, none for false (the
/// shape of a vector comparison's result, so masks stay in vector registers).
pub type Mask<const L: usize> = [u32; L];

/// The mask lane of a condition.
#[inline(always)]
pub const fn mask(b: bool) -> u32 {
    (b as u32).wrapping_neg()
}

/// `out[l] = f(a[l], b[l])` for every lane of any lane type (f32 lanes
/// here, the quality measure's f64 lanes too).
#[inline(always)]
pub(crate) fn lanewise<T: Copy + Default, const L: usize>(
    a: &[T; L],
    b: &[T; L],
    f: impl Fn(T, T) -> T,
) -> [T; L] {
    let mut out = [T::default(); L];
    for ((o, &a), &b) in out.iter_mut().zip(a).zip(b) {
        *o = f(a, b);
    }
    out
}

/// `out[l] = f(a[l], b[l])` for every lane.
#[inline(always)]
pub fn map2<const L: usize>(a: &Lanes<L>, b: &Lanes<L>, f: impl Fn(f32, f32) -> f32) -> Lanes<L> {
    lanewise(a, b, f)
}

/// `a[l] / b[l]` for every lane.
#[inline(always)]
pub fn div<const L: usize>(a: &Lanes<L>, b: &Lanes<L>) -> Lanes<L> {
    map2(a, b, |a, b| a / b)
}

/// `a[l] && b[l]` for every lane.
#[inline(always)]
pub fn and<const L: usize>(a: &Mask<L>, b: &Mask<L>) -> Mask<L> {
    map_mask(a, b, |a, b| a & b)
}

/// `out[l] = f(a[l], b[l])` for every lane of two masks (bitwise).
#[inline(always)]
pub fn map_mask<const L: usize>(a: &Mask<L>, b: &Mask<L>, f: impl Fn(u32, u32) -> u32) -> Mask<L> {
    lanewise(a, b, f)
}

/// Whether any lane is set: the lanes OR-ed together, with no branch per
/// lane (an early exit per lane is a branch the predictor cannot learn
/// where the lanes are independent grasps or tests).
#[inline(always)]
pub fn any<const L: usize>(m: &Mask<L>) -> bool {
    m.iter().fold(0, |a, &b| a | b) != 0
}

/// `a[l] || b[l]` for every lane.
#[inline(always)]
pub fn or<const L: usize>(a: &Mask<L>, b: &Mask<L>) -> Mask<L> {
    map_mask(a, b, |a, b| a | b)
}

/// Lanes where `lo <= x[l] <= hi` (false for NaN).
#[inline(always)]
pub fn within<const L: usize>(x: &Lanes<L>, lo: f32, hi: f32) -> Mask<L> {
    let mut out = [0; L];
    for (o, &x) in out.iter_mut().zip(x) {
        *o = mask((x >= lo) & (x <= hi));
    }
    out
}

/// The lanes of `a` in the order `index` (exact: a permutation, one
/// shuffle for constant indices).
#[inline(always)]
pub fn permuted(a: &Lanes<4>, &[i, j, k, l]: &[usize; 4]) -> Lanes<4> {
    let at = |i: usize| a.get(i).copied().unwrap_or(0.0);
    [at(i), at(j), at(k), at(l)]
}

/// The lanes of `a` reordered by `IMM`, two bits per output lane (lane
/// `l` takes lane `(IMM >> 2l) & 3`, SSE's `shufps` encoding): exact, one
/// instruction on x86_64.
#[inline(always)]
pub fn shuffled<const IMM: i32>(a: &Lanes<4>) -> Lanes<4> {
    #[cfg(all(target_arch = "x86_64", not(miri)))]
    #[allow(unsafe_code)]
    {
        use core::arch::x86_64::{_mm_loadu_ps, _mm_shuffle_ps, _mm_storeu_ps};
        let mut out = [0.0f32; 4];
        // SAFETY: SSE is part of every x86_64 target; the load reads the
        // four floats of `a` and the store writes the four of `out` (16
        // bytes each, no alignment needed with `loadu` and `storeu`).
        unsafe {
            let v = _mm_loadu_ps(a.as_ptr());
            _mm_storeu_ps(out.as_mut_ptr(), _mm_shuffle_ps::<IMM>(v, v));
        }
        out
    }
    #[cfg(not(all(target_arch = "x86_64", not(miri))))]
    {
        let lane = |l: i32| (IMM >> (2 * l)) & 3;
        let at = |i: i32| a.get(i as usize).copied().unwrap_or(0.0);
        [at(lane(0)), at(lane(1)), at(lane(2)), at(lane(3))]
    }
}

/// The transpose of a 4×4 block of lanes (exact: only moves).
#[inline(always)]
pub fn transpose(rows: &[Lanes<4>; 4]) -> [Lanes<4>; 4] {
    let [[a0, a1, a2, a3], [b0, b1, b2, b3], [c0, c1, c2, c3], [d0, d1, d2, d3]] = *rows;
    [
        [a0, b0, c0, d0],
        [a1, b1, c1, d1],
        [a2, b2, c2, d2],
        [a3, b3, c3, d3],
    ]
}

/// An estimate of `1/√x` for normal positive `x`, within 2e-3 relative
/// (an exponent-halving first guess, then one Newton step; no square root,
/// no division). Only ever used to weight a candidate direction, never in a
/// check, so its error changes which candidate is tried, not what is
/// accepted. Garbage (but no trap) for other inputs.
#[inline(always)]
pub fn rsqrt_estimate<const L: usize>(x: &Lanes<L>) -> Lanes<L> {
    let mut out = [0.0; L];
    for (o, &x) in out.iter_mut().zip(x) {
        // Halving the biased exponent (and the mantissa with it) gives a
        // first guess within 3.5 %; the Newton step leaves 1.5·e².
        let y = f32::from_bits(0x5f37_5a86_u32.wrapping_sub(x.to_bits() >> 1));
        *o = y * (1.5 - 0.5 * x * y * y);
    }
    out
}

/// The square root of every lane, as [`super::scalar::sqrt`] computes it
/// for positive lanes (correctly rounded with the `libm` backend, which on
/// x86_64 is one IEEE vector instruction for four lanes; lane by lane with
/// the scalar function otherwise). Lanes `<= 0` are unspecified (NaN or 0):
/// callers use only the lanes of positive inputs.
#[inline(always)]
pub fn sqrt<const L: usize>(x: &Lanes<L>) -> Lanes<L> {
    #[cfg(all(feature = "libm", target_arch = "x86_64", not(miri)))]
    if L.is_multiple_of(4) {
        let mut out = [0.0; L];
        for (o, x) in out.chunks_exact_mut(4).zip(x.chunks_exact(4)) {
            if let (Ok(o), Ok(x)) = (<&mut [f32; 4]>::try_from(o), <&[f32; 4]>::try_from(x)) {
                *o = sqrt4(*x);
            }
        }
        return out;
    }
    x.map(super::scalar::sqrt)
}

/// Four IEEE square roots in one `sqrtps`.
#[cfg(all(feature = "libm", target_arch = "x86_64", not(miri)))]
#[inline(always)]
#[allow(unsafe_code)]
fn sqrt4([a, b, c, d]: [f32; 4]) -> [f32; 4] {
    use core::arch::x86_64::{_mm_set_ps, _mm_sqrt_ps, _mm_storeu_ps};
    let mut out = [0.0f32; 4];
    // SAFETY: SSE is part of every x86_64 target; the store writes the four
    // floats of `out`, which is 16 bytes and needs no alignment (`storeu`).
    unsafe { _mm_storeu_ps(out.as_mut_ptr(), _mm_sqrt_ps(_mm_set_ps(d, c, b, a))) };
    out
}

/// `L` 3-vectors, one per lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct V3s<const L: usize> {
    /// First components.
    pub x: Lanes<L>,
    /// Second components.
    pub y: Lanes<L>,
    /// Third components.
    pub z: Lanes<L>,
}

impl<const L: usize> V3s<L> {
    /// All lanes zero.
    pub const ZERO: V3s<L> = V3s {
        x: [0.0; L],
        y: [0.0; L],
        z: [0.0; L],
    };

    /// Lane-wise sum.
    #[inline(always)]
    pub fn add(&self, o: &V3s<L>) -> V3s<L> {
        V3s {
            x: map2(&self.x, &o.x, |a, b| a + b),
            y: map2(&self.y, &o.y, |a, b| a + b),
            z: map2(&self.z, &o.z, |a, b| a + b),
        }
    }

    /// Lane-wise difference.
    #[inline(always)]
    pub fn sub(&self, o: &V3s<L>) -> V3s<L> {
        V3s {
            x: map2(&self.x, &o.x, |a, b| a - b),
            y: map2(&self.y, &o.y, |a, b| a - b),
            z: map2(&self.z, &o.z, |a, b| a - b),
        }
    }

    /// Lane-wise negation (exact).
    #[inline(always)]
    pub fn neg(&self) -> V3s<L> {
        V3s {
            x: self.x.map(|a| -a),
            y: self.y.map(|a| -a),
            z: self.z.map(|a| -a),
        }
    }

    /// Each lane scaled by its own factor.
    #[inline(always)]
    pub fn scale(&self, s: &Lanes<L>) -> V3s<L> {
        V3s {
            x: map2(&self.x, s, |a, s| a * s),
            y: map2(&self.y, s, |a, s| a * s),
            z: map2(&self.z, s, |a, s| a * s),
        }
    }

    /// Lane-wise dot product, in [`super::Vec3::dot`]'s order.
    #[inline(always)]
    pub fn dot(&self, o: &V3s<L>) -> Lanes<L> {
        let xy = map2(
            &map2(&self.x, &o.x, |a, b| a * b),
            &map2(&self.y, &o.y, |a, b| a * b),
            |a, b| a + b,
        );
        map2(&xy, &map2(&self.z, &o.z, |a, b| a * b), |a, b| a + b)
    }

    /// Lane-wise squared norm.
    #[inline(always)]
    pub fn norm_squared(&self) -> Lanes<L> {
        self.dot(self)
    }

    /// Lane-wise cross product `self × o`, in [`super::Vec3::cross`]'s order.
    #[inline(always)]
    pub fn cross(&self, o: &V3s<L>) -> V3s<L> {
        let c = |a: &Lanes<L>, b: &Lanes<L>, c: &Lanes<L>, d: &Lanes<L>| {
            map2(
                &map2(a, b, |a, b| a * b),
                &map2(c, d, |c, d| c * d),
                |p, q| p - q,
            )
        };
        V3s {
            x: c(&self.y, &o.z, &self.z, &o.y),
            y: c(&self.z, &o.x, &self.x, &o.z),
            z: c(&self.x, &o.y, &self.y, &o.x),
        }
    }

    /// Per lane, `other` where `take`, else `self`.
    #[inline(always)]
    pub fn select(&self, take: &Mask<L>, other: &V3s<L>) -> V3s<L> {
        let pick = |a: &Lanes<L>, b: &Lanes<L>| {
            let mut out = [0.0; L];
            for (((o, &a), &b), &t) in out.iter_mut().zip(a).zip(b).zip(take) {
                *o = if t != 0 { b } else { a };
            }
            out
        };
        V3s {
            x: pick(&self.x, &other.x),
            y: pick(&self.y, &other.y),
            z: pick(&self.z, &other.z),
        }
    }

    /// Lane `l` as a [`super::Vec3`] (zero past the last lane).
    #[inline(always)]
    pub fn lane(&self, l: usize) -> super::Vec3 {
        let get = |a: &Lanes<L>| a.get(l).copied().unwrap_or(0.0);
        super::Vec3::new(get(&self.x), get(&self.y), get(&self.z))
    }

    /// `v` in every lane.
    #[inline(always)]
    pub fn of(v: super::Vec3) -> V3s<L> {
        V3s {
            x: [v.x; L],
            y: [v.y; L],
            z: [v.z; L],
        }
    }

    /// Writes `v` into lane `l` (no-op past the last lane).
    #[inline(always)]
    pub fn set_lane(&mut self, l: usize, v: super::Vec3) {
        if let (Some(x), Some(y), Some(z)) =
            (self.x.get_mut(l), self.y.get_mut(l), self.z.get_mut(l))
        {
            (*x, *y, *z) = (v.x, v.y, v.z);
        }
    }
}

impl V3s<4> {
    /// The lanes in the order `index` ([`permuted`]).
    #[inline(always)]
    pub fn permuted(&self, index: &[usize; 4]) -> V3s<4> {
        V3s {
            x: permuted(&self.x, index),
            y: permuted(&self.y, index),
            z: permuted(&self.z, index),
        }
    }
}

impl V3s<4> {
    /// The lanes reordered by `IMM` ([`shuffled`]).
    #[inline(always)]
    pub fn shuffled<const IMM: i32>(&self) -> V3s<4> {
        V3s {
            x: shuffled::<IMM>(&self.x),
            y: shuffled::<IMM>(&self.y),
            z: shuffled::<IMM>(&self.z),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::Vec3;
    use super::*;

    #[test]
    fn lanes_match_the_scalar_vector_bit_for_bit() {
        let a = Vec3::new(0.3, -1.7, 2.9e-3);
        let b = Vec3::new(-4.1e2, 0.77, 1.0 / 3.0);
        let mut va = V3s::<4>::ZERO;
        let mut vb = V3s::<4>::ZERO;
        for l in 0..4 {
            va.set_lane(l, a * (l as f32 + 1.0));
            vb.set_lane(l, b);
        }
        for l in 0..4 {
            let s = l as f32 + 1.0;
            assert_eq!(va.cross(&vb).lane(l), (a * s).cross(b));
            assert_eq!(va.dot(&vb)[l].to_bits(), (a * s).dot(b).to_bits());
            assert_eq!(va.sub(&vb).lane(l), a * s - b);
        }
    }

    #[test]
    fn rsqrt_estimate_is_close() {
        for &x in &[1e-30f32, 1e-6, 0.25, 1.0, 2.0, 3.0, 1e6, 1e30] {
            let y = rsqrt_estimate(&[x])[0];
            let exact = 1.0 / (x as f64).sqrt();
            assert!(((y as f64 - exact) / exact).abs() < 2e-3, "{x}: {y}");
        }
    }
}
