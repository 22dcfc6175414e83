//! The friction cone of a contact (Section II): `F = {f : f·n̂ >= |f| cos θ}`
//! with `θ = atan(mu)`. Built once per contact from `mu` by a square root —
//! no trigonometry: `cos θ = 1/√(1+mu²)`, `sin θ = mu/√(1+mu²)`.
//!
//! Its dual cone, `{v : v·n̂ >= |v| sin θ}` (half-angle 90° − θ about n̂),
//! is where separating directions live; see [`crate::certificate`].

use crate::contact::{validate_contacts, Contact};
use crate::error::Error;
use crate::math::lanes::{div, map2, sqrt, Lanes, V3s};
use crate::math::{scalar, Vec3};

/// A circular friction cone: unit axis and the sine and cosine of its
/// half-angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrictionCone {
    /// Unit axis (the contact's inward normal, normalised).
    pub axis: Vec3,
    /// `sin θ = mu/√(1+mu²)`.
    pub sin_half_angle: f32,
    /// `cos θ = 1/√(1+mu²)`.
    pub cos_half_angle: f32,
}

impl FrictionCone {
    /// Filler for fixed-size arrays before they are written (a frictionless
    /// cone about +z).
    pub const PLACEHOLDER: FrictionCone = FrictionCone {
        axis: Vec3::new(0.0, 0.0, 1.0),
        sin_half_angle: 0.0,
        cos_half_angle: 1.0,
    };

    /// The cone of a contact; `index` names the contact in the error.
    pub fn of_contact(contact: &Contact, index: usize) -> Result<FrictionCone, Error> {
        contact.validate(index)?;
        FrictionCone::of_valid_contact(contact, index)
    }

    /// The cone of a contact that passed [`Contact::validate`].
    #[inline]
    pub(crate) fn of_valid_contact(contact: &Contact, index: usize) -> Result<FrictionCone, Error> {
        let axis = contact
            .normal
            .normalized()
            .ok_or(Error::ZeroNormal { contact: index })?;
        let (sin_half_angle, cos_half_angle) = sin_cos_of_atan(contact.mu);
        Ok(FrictionCone {
            axis,
            sin_half_angle,
            cos_half_angle,
        })
    }
}

/// The cones of a grasp's four contacts, one per lane (lane `i`: contact
/// `i`), each field formed with [`FrictionCone::of_valid_contact`]'s IEEE
/// operations in its order, so every lane is bit for bit that cone.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FourCones {
    /// Unit axes.
    pub axis: V3s<4>,
    /// `sin θ` of each cone.
    pub sin_half_angle: Lanes<4>,
    /// `cos θ` of each cone.
    pub cos_half_angle: Lanes<4>,
}

impl FourCones {
    /// The cones of validated contacts with normals `n` (and their squared
    /// norms `n2`, as [`Vec3::norm_squared`] forms them) and frictions
    /// `mu`; `None` when a squared norm is outside `(1e-30, 1e30)`, where
    /// the one-cone code rescales first.
    #[inline(always)]
    pub fn of_normals(n: &V3s<4>, n2: &Lanes<4>, mu: &Lanes<4>) -> Option<FourCones> {
        if !n2.iter().all(|&q| q > 1e-30 && q < 1e30) {
            return None;
        }
        let inv = div(&[1.0; 4], &sqrt(n2));
        // `sin_cos_of_atan`, both of its branches formed and one kept.
        let mu = mu.map(f32::abs);
        let small_c = div(&[1.0; 4], &sqrt(&map2(&mu, &mu, |m, _| 1.0 + m * m)));
        let inv_mu = div(&[1.0; 4], &mu);
        let large_s = div(
            &[1.0; 4],
            &sqrt(&map2(&inv_mu, &inv_mu, |i, _| 1.0 + i * i)),
        );
        let (mut sin, mut cos) = ([0.0; 4], [0.0; 4]);
        for (l, (s, c)) in sin.iter_mut().zip(cos.iter_mut()).enumerate() {
            let at = |a: &Lanes<4>| a.get(l).copied().unwrap_or(0.0);
            (*s, *c) = if at(&mu) <= 1.0 {
                (at(&mu) * at(&small_c), at(&small_c))
            } else {
                (at(&large_s), at(&inv_mu) * at(&large_s))
            };
        }
        Some(FourCones {
            axis: n.scale(&inv),
            sin_half_angle: sin,
            cos_half_angle: cos,
        })
    }

    /// Four cones, gathered into lanes.
    pub fn of(cones: &[FrictionCone; 4]) -> FourCones {
        let mut four = FourCones {
            axis: V3s::ZERO,
            sin_half_angle: cones.map(|c| c.sin_half_angle),
            cos_half_angle: cones.map(|c| c.cos_half_angle),
        };
        for (l, c) in cones.iter().enumerate() {
            four.axis.set_lane(l, c.axis);
        }
        four
    }

    /// The cones, one per contact.
    #[inline(always)]
    pub fn cones(&self) -> [FrictionCone; 4] {
        let at = |a: &Lanes<4>, l: usize| a.get(l).copied().unwrap_or(0.0);
        [0, 1, 2, 3].map(|l| FrictionCone {
            axis: self.axis.lane(l),
            sin_half_angle: at(&self.sin_half_angle, l),
            cos_half_angle: at(&self.cos_half_angle, l),
        })
    }
}

/// The cones of 1 to 4 contacts (validated), in a fixed-size array with
/// the count.
pub(crate) fn cones_of(contacts: &[Contact]) -> Result<([FrictionCone; 4], usize), Error> {
    validate_contacts(contacts)?;
    let mut cones = [FrictionCone::PLACEHOLDER; 4];
    for (i, (slot, c)) in cones.iter_mut().zip(contacts).enumerate() {
        *slot = FrictionCone::of_valid_contact(c, i)?;
    }
    Ok((cones, contacts.len()))
}

/// `(sin, cos)` of `atan(mu)` for finite `mu >= 0`, without overflow for
/// huge `mu` (written in `1/mu` there).
#[inline]
pub fn sin_cos_of_atan(mu: f32) -> (f32, f32) {
    let mu = mu.abs();
    if mu <= 1.0 {
        let c = 1.0 / scalar::sqrt(1.0 + mu * mu);
        (mu * c, c)
    } else {
        let inv = 1.0 / mu;
        let s = 1.0 / scalar::sqrt(1.0 + inv * inv);
        (s, inv * s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every lane of [`FourCones::of_normals`] is, bit for bit, the cone
    /// that [`FrictionCone::of_valid_contact`] builds, over normals of
    /// every scale and frictions on both sides of 1; outside the range it
    /// leaves to the one-cone code, it declines.
    #[test]
    fn four_cones_are_the_cones_bit_for_bit() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let (mut built, mut declined) = (0, 0);
        for _ in 0..50_000 {
            let contacts: [Contact; 4] = core::array::from_fn(|_| {
                let scale = 10f32.powi(rng.gen_range(-17..=17));
                let n = crate::math::vec3::random_in_cube(&mut rng) * scale;
                let mu = [0.0, 1e-20, 0.18, 1.0, 1.0000001, 3.0, 1e30][rng.gen_range(0..7)];
                Contact::new(Vec3::ZERO, n, mu)
            });
            let mut n = V3s::<4>::ZERO;
            for (l, c) in contacts.iter().enumerate() {
                n.set_lane(l, c.normal);
            }
            let n2 = contacts.map(|c| c.normal.norm_squared());
            let Some(four) = FourCones::of_normals(&n, &n2, &contacts.map(|c| c.mu)) else {
                assert!(n2.iter().any(|&q| !(q > 1e-30 && q < 1e30)));
                declined += 1;
                continue;
            };
            for (i, (c, lane)) in contacts.iter().zip(four.cones()).enumerate() {
                let bits = |c: &FrictionCone| {
                    [
                        c.axis.x,
                        c.axis.y,
                        c.axis.z,
                        c.sin_half_angle,
                        c.cos_half_angle,
                    ]
                    .map(f32::to_bits)
                };
                let one = FrictionCone::of_valid_contact(c, i);
                assert_eq!(one.map(|one| bits(&one)), Ok(bits(&lane)), "{c:?}");
            }
            built += 1;
        }
        assert!(built > 10_000 && declined > 1_000, "{built} {declined}");
    }

    #[test]
    fn half_angle_of_unit_friction_is_45_degrees() {
        let (s, c) = sin_cos_of_atan(1.0);
        assert!((s - core::f32::consts::FRAC_1_SQRT_2).abs() < 1e-7);
        assert!((c - core::f32::consts::FRAC_1_SQRT_2).abs() < 1e-7);
        let (s, c) = sin_cos_of_atan(0.0);
        assert_eq!((s, c), (0.0, 1.0));
        let (s, c) = sin_cos_of_atan(1e30);
        assert!(s == 1.0 && c > 0.0 && c < 1e-29);
    }
}
