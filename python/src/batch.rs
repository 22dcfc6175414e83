//! Batches on several threads: the batch is split into one contiguous chunk
//! per thread (`std::thread::scope`), each grasp's answer depends on that
//! grasp alone, so results are identical for every thread count. Errors name
//! the first bad grasp in batch order, whatever the split.

use graspspan::{filter, filter_batch, Error, Grasp};

use crate::input::Grasps;

/// Grasps converted and filtered per call of [`filter_batch`] on a thread:
/// 512 grasps (56 KiB) stay in the L2 cache between conversion and filter.
const BLOCK: usize = 512;

/// A kernel error (by default the grasp's [`Error`], which names the
/// contact) with the flat index of the grasp it refused.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Located<E = Error> {
    /// Flat (C-order) index of the grasp in the batch.
    pub grasp: usize,
    /// The kernel's error.
    pub error: E,
}

/// Fewest grasps per thread when the thread count is left to the library:
/// starting a thread costs about as much as filtering 50 grasps.
const MIN_GRASPS_PER_THREAD: usize = 256;

/// The number of threads for a batch of `grasps`: `requested` (never more
/// than the number of grasps, at least 1), or for `0` every core the process
/// may use, with at least [`MIN_GRASPS_PER_THREAD`] grasps each.
pub fn thread_count(requested: usize, grasps: usize) -> usize {
    thread_count_for(requested, grasps, MIN_GRASPS_PER_THREAD)
}

/// [`thread_count`] for work of another cost per grasp: at least
/// `min_per_thread` grasps (1 or more) per thread when the count is left
/// to the library.
pub fn thread_count_for(requested: usize, grasps: usize, min_per_thread: usize) -> usize {
    let wanted = if requested == 0 {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        cores.min(grasps.div_ceil(min_per_thread.max(1)))
    } else {
        requested
    };
    wanted.min(grasps).max(1)
}

/// Why a batch was not answered.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Failure<E = Error> {
    /// The kernel refused a grasp (the first in batch order).
    Grasp(Located<E>),
    /// The operating system could not start a worker thread.
    NoThread,
}

/// Most threads used, whatever is requested: more than four per core cannot
/// speed anything up, and the answers do not depend on the count.
fn thread_cap() -> usize {
    4 * std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Runs `work(first, chunk)` on contiguous chunks of `out` (`first` is the
/// flat index of the chunk's first grasp) on `threads` threads, the first
/// chunk on the calling thread; returns the error of the earliest chunk that
/// failed (each chunk stops at its own first error).
fn run_chunks<R, E, W>(out: &mut [R], threads: usize, work: W) -> Result<(), Failure<E>>
where
    R: Send,
    E: Send,
    W: Fn(usize, &mut [R]) -> Result<(), Located<E>> + Sync,
{
    let threads = threads.min(thread_cap());
    let chunk = out.len().div_ceil(threads.max(1)).max(1);
    if threads <= 1 || out.len() <= chunk {
        return work(0, out).map_err(Failure::Grasp);
    }
    let work = &work;
    std::thread::scope(|scope| {
        let mut chunks = out.chunks_mut(chunk).enumerate();
        let first = chunks.next();
        let workers: Vec<_> = chunks
            .map(|(c, part)| {
                std::thread::Builder::new().spawn_scoped(scope, move || work(c * chunk, part))
            })
            .collect();
        let mut result = first.map_or(Ok(()), |(_, part)| work(0, part).map_err(Failure::Grasp));
        for worker in workers {
            let answer = match worker {
                Ok(handle) => match handle.join() {
                    Ok(answer) => answer.map_err(Failure::Grasp),
                    // No path of the kernel or of the conversion panics;
                    // should one ever, the panic goes on to Python as an
                    // exception.
                    Err(payload) => std::panic::resume_unwind(payload),
                },
                // That chunk was not processed: the batch has no answer.
                Err(_) => Err(Failure::NoThread),
            };
            result = result.and(answer);
        }
        result
    })
}

/// The filter (Section III) of every grasp into `passes`, by
/// [`filter_batch`] on blocks of [`BLOCK`] grasps converted on the thread
/// that filters them.
pub fn filter_all(grasps: &Grasps<'_>, passes: &mut [bool], threads: usize) -> Result<(), Failure> {
    run_chunks(passes, threads, |first, chunk| {
        let mut block: Vec<Grasp> = Vec::with_capacity(BLOCK);
        for (b, out) in chunk.chunks_mut(BLOCK).enumerate() {
            let start = first + b * BLOCK;
            grasps.fill(start, out.len(), &mut block);
            if let Err(error) = filter_batch(&block, out) {
                return Err(locate(&block, start, error));
            }
        }
        Ok(())
    })
}

/// The first grasp of `block` the filter refuses, with its own error
/// (`filter_batch` reports the first error of the block without its index).
#[cold]
fn locate(block: &[Grasp], start: usize, batch_error: Error) -> Located {
    for (j, g) in block.iter().enumerate() {
        if let Err(error) = filter(g) {
            return Located {
                grasp: start + j,
                error,
            };
        }
    }
    // Unreachable: filter_batch refused a grasp of this block and filter is
    // deterministic; the block's first grasp is named rather than none.
    Located {
        grasp: start,
        error: batch_error,
    }
}

/// `answer` of every grasp into `out` (one slot per grasp).
pub fn map_all<R, F>(
    grasps: &Grasps<'_>,
    out: &mut [R],
    threads: usize,
    answer: F,
) -> Result<(), Failure>
where
    R: Send,
    F: Fn(&Grasp) -> Result<R, Error> + Sync,
{
    map_all_with(grasps, out, threads, || (), |_, _, g| answer(g))
}

/// `answer(state, i, grasp_i)` of every grasp `i` into `out`, with one
/// `state` per thread made by `init` (a workspace reused by the thread's
/// grasps); the answer must depend on the grasp and `i` alone, not on what
/// the state held before.
pub fn map_all_with<R, E, S, I, F>(
    grasps: &Grasps<'_>,
    out: &mut [R],
    threads: usize,
    init: I,
    answer: F,
) -> Result<(), Failure<E>>
where
    R: Send,
    E: Send,
    I: Fn() -> S + Sync,
    F: Fn(&mut S, usize, &Grasp) -> Result<R, E> + Sync,
{
    run_chunks(out, threads, |first, chunk| {
        let mut state = init();
        for (j, slot) in chunk.iter_mut().enumerate() {
            let i = first + j;
            *slot = answer(&mut state, i, &grasps.grasp(i))
                .map_err(|error| Located { grasp: i, error })?;
        }
        Ok(())
    })
}
