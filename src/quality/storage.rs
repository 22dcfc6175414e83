//! Fixed-capacity storage of the expanding polytope of the Ferrari–Canny
//! measure (Ferrari & Canny, "Planning optimal grasps", ICRA 1992) that
//! costs nothing to make.
//!
//! `heapless::Vec::new()` is a constant whose initialised bytes (its
//! length) are all zero, and rustc writes a constant like that with one
//! `memset` over its whole size, the uninitialised buffer included: for
//! the polytope's workspace, 0.8 MB per fresh [`super::quality`] call
//! (seen in the disassembly of `quality`). A constant that also holds a
//! non-zero byte is written as its initialised bytes alone, here the
//! length and one word.

use core::ops::{Deref, DerefMut};

use heapless::Vec;

/// A `heapless::Vec` made without writing its buffer (see the module docs).
pub(crate) struct Storage<T, const N: usize> {
    /// The constant's non-zero word; never read.
    _made: u32,
    vec: Vec<T, N>,
}

impl<T, const N: usize> Storage<T, N> {
    /// An empty vector.
    pub(crate) const fn new() -> Storage<T, N> {
        Storage {
            _made: 1,
            vec: Vec::new(),
        }
    }
}

impl<T, const N: usize> Deref for Storage<T, N> {
    type Target = Vec<T, N>;

    fn deref(&self) -> &Vec<T, N> {
        &self.vec
    }
}

impl<T, const N: usize> DerefMut for Storage<T, N> {
    fn deref_mut(&mut self) -> &mut Vec<T, N> {
        &mut self.vec
    }
}
