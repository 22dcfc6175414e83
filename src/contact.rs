//! Contacts and grasps (Section II): a frictional point contact is a position,
//! an inward normal (any non-zero length) and a Coulomb friction coefficient
//! `mu >= 0`; a grasp is four of them.

use crate::error::Error;
use crate::math::Vec3;

/// A frictional point contact.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Contact {
    /// Contact position.
    pub position: Vec3,
    /// Inward normal (pointing into the object); any non-zero length.
    pub normal: Vec3,
    /// Coulomb friction coefficient, `>= 0` (`0` is a frictionless contact);
    /// the friction cone's half-angle is `atan(mu)`.
    pub mu: f32,
}

impl Contact {
    /// A contact from its parts.
    pub const fn new(position: Vec3, normal: Vec3, mu: f32) -> Contact {
        Contact {
            position,
            normal,
            mu,
        }
    }

    /// Checks the contact; `index` names it in the error.
    pub fn validate(&self, index: usize) -> Result<(), Error> {
        if !self.looks_valid() {
            return Err(self.first_problem(index));
        }
        Ok(())
    }

    /// Branch-light check of all three rules at once: `x·0` is 0 exactly for
    /// finite `x` and NaN otherwise, so one sum tests every component.
    #[inline]
    fn looks_valid(&self) -> bool {
        let (p, n) = (self.position, self.normal);
        let zero_if_finite = (p.x * 0.0 + p.y * 0.0 + p.z * 0.0)
            + (n.x * 0.0 + n.y * 0.0 + n.z * 0.0 + self.mu * 0.0);
        (zero_if_finite == 0.0) & (n.l1_norm() > 0.0) & (self.mu >= 0.0)
    }

    /// The error naming what is wrong (called only when something is).
    #[cold]
    fn first_problem(&self, index: usize) -> Error {
        if !self.position.is_finite() || !self.normal.is_finite() || !self.mu.is_finite() {
            return Error::NonFinite { contact: index };
        }
        if self.normal.max_abs() == 0.0 {
            return Error::ZeroNormal { contact: index };
        }
        Error::NegativeFriction { contact: index }
    }
}

/// A four-fingered grasp.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Grasp {
    /// The four contacts.
    pub contacts: [Contact; 4],
}

impl Grasp {
    /// A grasp from its four contacts.
    pub const fn new(contacts: [Contact; 4]) -> Grasp {
        Grasp { contacts }
    }

    /// Checks every contact, reporting the first bad one. The common
    /// answer comes first: one branch-free pass over the four contacts;
    /// only a grasp that fails it walks them, out of line, for its error.
    #[inline]
    pub fn validate(&self) -> Result<(), Error> {
        if self
            .contacts
            .iter()
            .fold(true, |ok, c| ok & c.looks_valid())
        {
            Ok(())
        } else {
            self.first_error()
        }
    }

    /// The error of a grasp that failed the quick pass.
    #[cold]
    #[inline(never)]
    fn first_error(&self) -> Result<(), Error> {
        validate_contacts(&self.contacts)
    }
}

/// Checks a slice of 1 to 4 contacts.
pub fn validate_contacts(contacts: &[Contact]) -> Result<(), Error> {
    if contacts.is_empty() || contacts.len() > 4 {
        return Err(Error::InvalidCount {
            count: contacts.len(),
        });
    }
    for (i, c) in contacts.iter().enumerate() {
        c.validate(i)?;
    }
    Ok(())
}
