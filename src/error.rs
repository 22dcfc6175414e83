//! Errors: what is wrong with an input, and where. Every entry point checks
//! its input first and answers with one of these instead of a verdict, so bad
//! input never turns into a silent answer (or a panic).

use core::fmt;

/// Why an input was refused. `contact` is the index of the offending contact
/// within the slice or grasp that was passed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Error {
    /// A position, normal or friction coefficient is NaN or infinite.
    NonFinite {
        /// Index of the contact.
        contact: usize,
    },
    /// The contact normal is the zero vector.
    ZeroNormal {
        /// Index of the contact.
        contact: usize,
    },
    /// The friction coefficient is negative.
    NegativeFriction {
        /// Index of the contact.
        contact: usize,
    },
    /// The number of contacts is outside `1..=4`.
    InvalidCount {
        /// The count that was passed.
        count: usize,
    },
    /// The pyramid facet count of the linearized baseline is outside `3..=64`.
    InvalidFacets {
        /// The facet count that was passed.
        facets: u32,
    },
    /// The torque origin is NaN or infinite.
    NonFiniteOrigin,
    /// Two slices that must have one length do not (a batch's grasps and
    /// its answers).
    LengthMismatch {
        /// Length of the input slice.
        inputs: usize,
        /// Length of the output slice.
        outputs: usize,
    },
    /// An entry of a closure witness names a contact outside `0..4`.
    InvalidWitnessContact {
        /// Index of the entry (`0..7` the basis, `7..12` the extras).
        entry: usize,
    },
    /// A closure witness claims more extra forces than it can hold.
    InvalidWitnessExtras {
        /// The claimed count (at most `WITNESS_EXTRAS` is valid).
        count: usize,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NonFinite { contact } => {
                write!(f, "contact {contact}: NaN or infinite value")
            }
            Error::ZeroNormal { contact } => write!(f, "contact {contact}: zero normal"),
            Error::NegativeFriction { contact } => {
                write!(f, "contact {contact}: negative friction coefficient")
            }
            Error::InvalidCount { count } => {
                write!(f, "{count} contacts given, expected 1 to 4")
            }
            Error::InvalidFacets { facets } => {
                write!(f, "{facets} pyramid facets given, expected 3 to 64")
            }
            Error::NonFiniteOrigin => write!(f, "torque origin is NaN or infinite"),
            Error::LengthMismatch { inputs, outputs } => {
                write!(f, "{inputs} inputs but room for {outputs} answers")
            }
            Error::InvalidWitnessContact { entry } => {
                write!(
                    f,
                    "closure witness entry {entry}: contact index outside 0..4"
                )
            }
            Error::InvalidWitnessExtras { count } => {
                write!(f, "closure witness claims {count} extra forces, at most 5")
            }
        }
    }
}

#[cfg(feature = "std")]
extern crate std;

#[cfg(feature = "std")]
impl std::error::Error for Error {}
