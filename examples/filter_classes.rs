//! The filter's cost by the test that rejects a grasp, for instruction
//! counts under callgrind (stable where times are noisy) and quick timings.
//!
//! Table I grasps of one mesh (10° cones, the sampler of `table1`) are
//! sorted by `first_rejection` into classes; `filter` (or `filter_batch`,
//! or `force_closure`) then runs over one class, or over the unsorted mix,
//! inside one `#[inline(never)]` function that callgrind can count alone:
//!
//! ```text
//! cargo build --release --example filter_classes
//! valgrind --tool=callgrind --toggle-collect='filter_classes::run*' \
//!     target/release/examples/filter_classes pass 5000 spot
//! target/release/examples/filter_classes mix 5000 teapot 40   # timing, 40 passes
//! ```
//!
//! Classes: `force` (rejected first by the force test), `p0` (by the
//! torques about p0), `p13` (about p1..p3), `pass` (passes all five),
//! `mix` (all grasps in sampling order); `batch` runs `filter_batch` on the
//! mix, `closure` the exact `force_closure` on the passing grasps. The
//! printed time is the thread's CPU time per grasp: use it to compare
//! builds side by side, and `table1` for the figures. `verdicts N MODEL` prints, for N
//! grasps of the mesh, `first_rejection` and `filter` one grasp a line, to
//! compare two versions' answers with `diff`; `closures N MODEL` prints
//! `force_closure`'s answer, witness or certificate, for N passing grasps;
//! `grasps N MODEL` prints the mix's N grasps, one a line in the reference
//! set's format (28 numbers: `p n mu` of each contact), for the C batch
//! benchmark (`ffi-tests/bench.sh`) to time the same grasps.

#[path = "shared/clock.rs"]
mod clock;
use clock::thread_cpu_time;
use graspspan::{filter, filter_batch, first_rejection, force_closure, Grasp, Rejection};
use graspspan_testkit::mesh;
use std::hint::black_box;

/// The class of a grasp: 0 forces, 1..4 torques about p0..p3, 5 passes.
fn class(g: &Grasp) -> usize {
    match first_rejection(g) {
        Ok(Some(Rejection::Forces(_))) => 0,
        Ok(Some(Rejection::Torques { about, .. })) => 1 + about,
        Ok(None) => 5,
        Err(_) => 6,
    }
}

#[inline(never)]
fn run_filter(gs: &[Grasp]) -> usize {
    gs.iter()
        .filter(|g| matches!(filter(black_box(g)), Ok(true)))
        .count()
}

#[inline(never)]
fn run_batch(gs: &[Grasp], out: &mut [bool]) -> usize {
    let _ = filter_batch(black_box(gs), out);
    out.iter().filter(|&&b| b).count()
}

#[inline(never)]
fn run_closure(gs: &[Grasp]) -> usize {
    gs.iter()
        .filter(|g| matches!(force_closure(black_box(g)), Ok(c) if c.is_force_closure()))
        .count()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let what = args.get(1).map(String::as_str).unwrap_or("mix");
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(5000);
    let model = args.get(3).map(String::as_str).unwrap_or("spot");
    let passes: usize = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(1);
    let m = mesh::Mesh::load_model(model).unwrap_or_else(|e| panic!("{e}"));
    let mu = mesh::mu_of_half_angle_deg(10.0);
    if what == "verdicts" {
        let mut rng = mesh::seeded_rng(7);
        for _ in 0..n {
            let g = mesh::random_grasp(&m, mu, &mut rng);
            println!("{:?} {:?}", first_rejection(&g), filter(&g));
        }
        return;
    }
    let mut rng = mesh::seeded_rng(2026);
    let mut classes: Vec<Vec<Grasp>> = vec![Vec::new(); 7];
    let mut mix = Vec::new();
    // Sample until the mix and the (rarest) passing class are full.
    for _ in 0..10_000_000 {
        if mix.len() >= n && classes[5].len() >= n {
            break;
        }
        let g = mesh::random_grasp(&m, mu, &mut rng);
        let c = class(&g);
        if classes[c].len() < n {
            classes[c].push(g);
        }
        if mix.len() < n {
            mix.push(g);
        }
    }
    if what == "grasps" {
        for g in &mix {
            let numbers: Vec<String> = g
                .contacts
                .iter()
                .flat_map(graspspan_testkit::fields)
                .map(|x| format!("{x:e}"))
                .collect();
            println!("{}", numbers.join(" "));
        }
        return;
    }
    if what == "closures" {
        for g in &classes[5] {
            println!("{:?}", force_closure(g));
        }
        return;
    }
    let grasps: Vec<Grasp> = match what {
        "mix" | "batch" => mix,
        "force" => classes[0].clone(),
        "p0" => classes[1].clone(),
        "p13" => [&classes[2][..], &classes[3][..], &classes[4][..]].concat(),
        "pass" | "closure" => classes[5].clone(),
        other => panic!("unknown class {other}: force, p0, p13, pass, mix, batch or closure"),
    };
    let mut out = vec![false; grasps.len()];
    let start = thread_cpu_time();
    let mut passing = 0;
    for _ in 0..passes {
        passing += match what {
            "batch" => run_batch(&grasps, &mut out),
            "closure" => run_closure(&grasps),
            _ => run_filter(&grasps),
        };
    }
    let ns = thread_cpu_time().saturating_sub(start).as_secs_f64()
        / (passes * grasps.len()).max(1) as f64
        * 1e9;
    println!(
        "{what} on {model}: {} grasps x {passes}, {passing} answers true, {ns:.1} ns per grasp",
        grasps.len()
    );
}
