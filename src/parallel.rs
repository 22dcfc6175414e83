//! Dataset-scale batches on several threads (feature `std`): the filter of
//! Section III over a slice of grasps, split into one contiguous chunk per
//! thread with `std::thread::scope`. Answers and error semantics are those of
//! [`crate::filter_batch`]: every grasp is processed, an invalid grasp gets
//! `false`, and the first error in slice order is returned.

extern crate std;

use crate::contact::Grasp;
use crate::error::Error;
use crate::filter::filter_batch;

/// [`crate::filter_batch`] on `threads` threads (`0` or `1` runs on the
/// calling thread). Slices of different lengths are refused with
/// [`Error::LengthMismatch`] before anything is written.
///
/// ```
/// use graspspan::{filter_batch_parallel, Contact, Grasp, Vec3};
/// let p = [Vec3::new(1.0, 1.0, 1.0), Vec3::new(1.0, -1.0, -1.0),
///          Vec3::new(-1.0, 1.0, -1.0), Vec3::new(-1.0, -1.0, 1.0)];
/// let grasps = vec![Grasp::new(p.map(|p| Contact::new(p, -p, 0.5))); 1000];
/// let mut passes = vec![false; grasps.len()];
/// filter_batch_parallel(&grasps, &mut passes, 2)?;
/// assert!(passes.iter().all(|&p| p));
/// # Ok::<(), graspspan::Error>(())
/// ```
pub fn filter_batch_parallel(
    grasps: &[Grasp],
    passes: &mut [bool],
    threads: usize,
) -> Result<(), Error> {
    if grasps.len() != passes.len() {
        return Err(Error::LengthMismatch {
            inputs: grasps.len(),
            outputs: passes.len(),
        });
    }
    if threads <= 1 || grasps.len() < 2 * threads {
        return filter_batch(grasps, passes);
    }
    let chunk = grasps.len().div_ceil(threads);
    let first_errors: std::vec::Vec<Result<(), Error>> = std::thread::scope(|scope| {
        let workers: std::vec::Vec<_> = grasps
            .chunks(chunk)
            .zip(passes.chunks_mut(chunk))
            .map(|(g, p)| scope.spawn(move || filter_batch(g, p)))
            .collect();
        workers
            .into_iter()
            // A worker cannot panic (the kernel has no panicking path); a
            // join failure is still reported, never unwrapped.
            .map(|w| w.join().unwrap_or(Err(Error::InvalidCount { count: 0 })))
            .collect()
    });
    first_errors
        .into_iter()
        .find(Result::is_err)
        .unwrap_or(Ok(()))
}
