//! The friction cone of a contact (Section II): `F = {f : f·n̂ >= |f| cos θ}`
//! with `θ = atan(mu)`. Built once per contact from `mu` by a square root —
//! no trigonometry: `cos θ = 1/√(1+mu²)`, `sin θ = mu/√(1+mu²)`.
//!
//! Its dual cone, `{v : v·n̂ >= |v| sin θ}` (half-angle 90° − θ about n̂),
//! is where separating directions live; see [`crate::certificate`].

use crate::contact::{validate_contacts, Contact};
use crate::error::Error;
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
