//! Shared support of the fuzz targets: decoding raw bytes into
//! f32 bit patterns (NaN payloads, infinities, subnormals, ±0, any exponent),
//! an independent statement of the input contract (which input must be
//! refused, with which error and which C status), and the exact certificate
//! checks of the test kit (`graspspan_testkit::check`, the one copy).
//!
//! Every helper asserts: a violated assertion is a libFuzzer crash and the
//! input is saved under `fuzz/artifacts/<target>/`.

use graspspan::capi::{graspspan_contact, graspspan_grasp, graspspan_vec3};
use graspspan::{Contact, Error, Grasp, Vec3};

pub use graspspan_testkit::check::{
    force_certificate_ok, torque_certificate_ok, wrench_certificate_ok,
};

/// Reads little-endian values from the fuzzer's bytes; `None` once they run
/// out (the target then returns: short inputs are not interesting).
pub struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    /// A reader over `bytes`.
    pub fn new(bytes: &'a [u8]) -> Reader<'a> {
        Reader { bytes }
    }

    fn take<const N: usize>(&mut self) -> Option<[u8; N]> {
        let (head, rest) = self.bytes.split_first_chunk::<N>()?;
        self.bytes = rest;
        Some(*head)
    }

    /// One byte.
    pub fn u8(&mut self) -> Option<u8> {
        self.take::<1>().map(|[b]| b)
    }

    /// A `u32`.
    pub fn u32(&mut self) -> Option<u32> {
        self.take::<4>().map(u32::from_le_bytes)
    }

    /// An f32 bit pattern, any of the 2^32.
    pub fn f32(&mut self) -> Option<f32> {
        self.u32().map(f32::from_bits)
    }

    /// Three f32.
    pub fn vec3(&mut self) -> Option<Vec3> {
        Some(Vec3::new(self.f32()?, self.f32()?, self.f32()?))
    }

    /// Seven f32: position, normal, mu.
    pub fn contact(&mut self) -> Option<Contact> {
        Some(Contact::new(self.vec3()?, self.vec3()?, self.f32()?))
    }

    /// `count` contacts, or `None` if the input ends first.
    pub fn contacts(&mut self, count: usize) -> Option<Vec<Contact>> {
        (0..count).map(|_| self.contact()).collect()
    }

    /// `count` grasps, or `None` if the input ends first.
    pub fn grasps(&mut self, count: usize) -> Option<Vec<Grasp>> {
        (0..count).map(|_| self.grasp()).collect()
    }

    /// Four contacts (112 bytes).
    pub fn grasp(&mut self) -> Option<Grasp> {
        Some(Grasp::new([
            self.contact()?,
            self.contact()?,
            self.contact()?,
            self.contact()?,
        ]))
    }
}

fn finite(v: Vec3) -> bool {
    v.x.is_finite() && v.y.is_finite() && v.z.is_finite()
}

/// The error the contract demands for one contact, if any: non-finite
/// first, then a zero normal (every component ±0), then negative friction
/// (`-0.0` is not negative).
pub fn contact_error(c: &Contact, index: usize) -> Option<Error> {
    if !finite(c.position) || !finite(c.normal) || !c.mu.is_finite() {
        return Some(Error::NonFinite { contact: index });
    }
    if c.normal.x == 0.0 && c.normal.y == 0.0 && c.normal.z == 0.0 {
        return Some(Error::ZeroNormal { contact: index });
    }
    if c.mu < 0.0 {
        return Some(Error::NegativeFriction { contact: index });
    }
    None
}

/// The first contact error of a slice of 1 to 4 contacts, or the count
/// error.
pub fn contacts_error(contacts: &[Contact]) -> Option<Error> {
    if contacts.is_empty() || contacts.len() > 4 {
        return Some(Error::InvalidCount {
            count: contacts.len(),
        });
    }
    contacts
        .iter()
        .enumerate()
        .find_map(|(i, c)| contact_error(c, i))
}

/// Asserts that `result` is the contract's answer to the input: `expected`
/// if the input is bad, otherwise `Ok` (finite inputs are answered, even
/// where differences of positions overflow f32).
pub fn assert_contract<T: std::fmt::Debug>(
    what: &str,
    result: &Result<T, Error>,
    expected: Option<Error>,
) {
    match (expected, result) {
        (Some(e), r) => assert_eq!(
            r.as_ref().err(),
            Some(&e),
            "{what}: bad input not refused as {e:?}: {r:?}"
        ),
        (None, Ok(_)) => {}
        (None, Err(e)) => panic!("{what}: valid input refused with {e:?}"),
    }
}

/// The C status the contract names for a kernel error (header values).
pub fn status_for(result: Result<(), Error>) -> u32 {
    match result {
        Ok(()) => 0,
        Err(Error::NonFinite { .. } | Error::NonFiniteOrigin) => 2,
        Err(Error::ZeroNormal { .. }) => 3,
        Err(Error::NegativeFriction { .. }) => 4,
        Err(
            Error::InvalidCount { .. }
            | Error::LengthMismatch { .. }
            | Error::InvalidFacets { .. }
            | Error::InvalidWitnessContact { .. }
            | Error::InvalidWitnessExtras { .. },
        ) => 5,
    }
}

/// The status code of a C call.
pub fn code(s: graspspan::capi::graspspan_status) -> u32 {
    s as u32
}

/// C mirror of a vector.
pub fn c_vec3(v: Vec3) -> graspspan_vec3 {
    graspspan_vec3 {
        x: v.x,
        y: v.y,
        z: v.z,
    }
}

/// C mirror of a contact.
pub fn c_contact(c: &Contact) -> graspspan_contact {
    graspspan_contact {
        position: c_vec3(c.position),
        normal: c_vec3(c.normal),
        mu: c.mu,
    }
}

/// C mirror of a grasp.
pub fn c_grasp(g: &Grasp) -> graspspan_grasp {
    graspspan_grasp {
        contacts: g.contacts.map(|c| c_contact(&c)),
    }
}

/// Rust vector of a C vector.
pub fn rust_vec3(v: graspspan_vec3) -> Vec3 {
    Vec3::new(v.x, v.y, v.z)
}

/// Bit patterns of a vector (NaN-proof equality).
pub fn bits(v: Vec3) -> [u32; 3] {
    [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()]
}

/// Bit patterns of a grasp, for failure messages.
pub fn grasp_bits(g: &Grasp) -> Vec<u32> {
    g.contacts
        .iter()
        .flat_map(|c| {
            let mut b = bits(c.position).to_vec();
            b.extend(bits(c.normal));
            b.push(c.mu.to_bits());
            b
        })
        .collect()
}
