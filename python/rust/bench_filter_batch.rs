//! Per-grasp cost of the Rust `filter_batch` on one thread, on grasps in a
//! raw little-endian float32 file of shape `(N, 4, 7)` (`px py pz nx ny nz
//! mu` per contact), as `python/bench.py` writes it; the Python bindings are
//! timed on the same grasps by that script.
//!
//! Prints `grasps N passes P cpu_ns_median C wall_ns_median W repeats R`.
//!
//! `cargo run --release --no-default-features --example bench_filter_batch -- FILE [REPEATS]`

use graspspan::{filter_batch, Contact, Grasp, Vec3};

fn main() {
    let mut args = std::env::args().skip(1);
    let Some(path) = args.next() else {
        eprintln!("usage: bench_filter_batch GRASPS.f32 [REPEATS]");
        std::process::exit(2);
    };
    let repeats: usize = args.next().and_then(|r| r.parse().ok()).unwrap_or(5).max(1);
    let bytes = match std::fs::read(&path) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("cannot read {path}: {e}");
            std::process::exit(2);
        }
    };
    let floats: Vec<f32> = bytes
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    if !floats.len().is_multiple_of(28) || !bytes.len().is_multiple_of(4) {
        eprintln!("{path}: size is not a multiple of 28 float32");
        std::process::exit(2);
    }
    let grasps: Vec<Grasp> = floats.chunks_exact(28).map(grasp_of).collect();
    let mut passes = vec![false; grasps.len()];
    let (mut cpu, mut wall) = (Vec::new(), Vec::new());
    for _ in 0..repeats {
        let (c0, w0) = (thread_cpu_ns(), std::time::Instant::now());
        if let Err(e) = run(&grasps, &mut passes) {
            eprintln!("filter_batch refused a grasp: {e}");
            std::process::exit(1);
        }
        wall.push(w0.elapsed().as_nanos() as f64);
        cpu.push((thread_cpu_ns() - c0) as f64);
    }
    let n = grasps.len().max(1) as f64;
    println!(
        "grasps {} passes {} cpu_ns_median {:.2} wall_ns_median {:.2} repeats {}",
        grasps.len(),
        passes.iter().filter(|&&p| p).count(),
        median(&mut cpu) / n,
        median(&mut wall) / n,
        repeats
    );
}

/// The timed call, kept out of line so that instruction counters
/// (`valgrind --tool=callgrind --toggle-collect=*bench_filter_batch*run*`)
/// can isolate it.
#[inline(never)]
fn run(grasps: &[Grasp], passes: &mut [bool]) -> Result<(), graspspan::Error> {
    filter_batch(grasps, passes)
}

fn grasp_of(v: &[f32]) -> Grasp {
    let contact = |c: usize| {
        let at = |k: usize| v[7 * c + k];
        Contact::new(
            Vec3::new(at(0), at(1), at(2)),
            Vec3::new(at(3), at(4), at(5)),
            at(6),
        )
    };
    Grasp::new([contact(0), contact(1), contact(2), contact(3)])
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// CPU time of the calling thread (the machine is shared: wall time alone
/// would count other processes).
fn thread_cpu_ns() -> i128 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid, writable timespec.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    t.tv_sec as i128 * 1_000_000_000 + t.tv_nsec as i128
}
