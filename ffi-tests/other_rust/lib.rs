//! A second Rust static library with std, to link beside
//! libgraspspan_nostd.a in one C program (ffi-tests/two_rust_libs.c):
//! formatting, a heap allocation and a thread, so that Rust's std runtime
//! is really in it. Built by run.sh with
//! `rustc --edition 2021 -O -C panic=abort --crate-type staticlib`.

use std::ffi::c_char;

/// Writes "sum=<a+b>" into `out` (NUL-terminated, at most `len` bytes)
/// from a spawned thread; returns the length, or -1 if it does not fit.
///
/// # Safety
/// `out` must be valid for `len` bytes of writes.
#[no_mangle]
pub unsafe extern "C" fn other_rust_sum(a: i32, b: i32, out: *mut c_char, len: usize) -> i32 {
    let text = std::thread::spawn(move || format!("sum={}", a as i64 + b as i64))
        .join()
        .unwrap_or_default();
    if out.is_null() || text.len() + 1 > len {
        return -1;
    }
    // SAFETY: `len` writable bytes, checked above.
    unsafe {
        std::ptr::copy_nonoverlapping(text.as_ptr(), out.cast(), text.len());
        *out.add(text.len()) = 0;
    }
    text.len() as i32
}
