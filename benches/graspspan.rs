//! Microbenchmarks: the filter (Section III), its report, the exact
//! complete test and the paper's linearized baseline (Section VI) on
//! fixed seeded grasp sets of two kinds, from the shipped Spot mesh with
//! 10° cones:
//! - `random`: the paper's random grasps (four area-weighted surface samples),
//!   mostly rejected by the filter;
//! - `passing`: random grasps that pass the filter (the ones the baseline
//!   still has to decide in the filter + baseline pipeline).
//!
//! Each iteration runs over the whole set (`SET` grasps); criterion's
//! throughput line gives grasps per second, time / `SET` is ns per grasp.
//! The `parallel` group runs the filter over a larger set on 1 and 2
//! threads (`std::thread::scope`).
//!
//! `cargo bench --bench graspspan [-- FILTER]`
use graspspan_testkit::mesh;

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use graspspan::{filter, filter_batch, filter_report, force_closure, force_closure_gjk, Grasp};

/// Grasps per set.
const SET: usize = 1024;
/// Grasps of the multi-thread throughput set.
const PARALLEL_SET: usize = 1 << 16;
const MODEL: &str = "spot";
const HALF_ANGLE_DEG: f64 = 10.0;

fn random_set(count: usize, seed: u64) -> Vec<Grasp> {
    let m = mesh::Mesh::load_model(MODEL).unwrap_or_else(|e| panic!("{e}"));
    mesh::random_grasps(&m, mesh::mu_of_half_angle_deg(HALF_ANGLE_DEG), count, seed)
}

fn passing_set(count: usize, seed: u64) -> Vec<Grasp> {
    let m = mesh::Mesh::load_model(MODEL).unwrap_or_else(|e| panic!("{e}"));
    let mu = mesh::mu_of_half_angle_deg(HALF_ANGLE_DEG);
    let mut rng = mesh::seeded_rng(seed);
    let mut out = Vec::with_capacity(count);
    while out.len() < count {
        let g = mesh::random_grasp(&m, mu, &mut rng);
        if filter(&g) == Ok(true) {
            out.push(g);
        }
    }
    out
}

fn sets() -> [(&'static str, Vec<Grasp>); 2] {
    [
        ("random", random_set(SET, 1)),
        ("passing", passing_set(SET, 2)),
    ]
}

fn count(grasps: &[Grasp], f: impl Fn(&Grasp) -> bool) -> usize {
    grasps.iter().filter(|g| f(black_box(g))).count()
}

fn bench_filter(c: &mut Criterion) {
    let mut group = c.benchmark_group("filter");
    group.throughput(Throughput::Elements(SET as u64));
    for (kind, grasps) in sets() {
        group.bench_function(BenchmarkId::new("single", kind), |b| {
            b.iter(|| count(&grasps, |g| filter(g) == Ok(true)))
        });
        let mut passes = vec![false; grasps.len()];
        group.bench_function(BenchmarkId::new("batch", kind), |b| {
            b.iter(|| filter_batch(black_box(&grasps), &mut passes).is_ok())
        });
        group.bench_function(BenchmarkId::new("report", kind), |b| {
            b.iter(|| count(&grasps, |g| matches!(filter_report(g), Ok(r) if r.passes())))
        });
    }
    group.finish();
}

fn bench_complete(c: &mut Criterion) {
    let mut group = c.benchmark_group("complete");
    group.throughput(Throughput::Elements(SET as u64));
    for (kind, grasps) in sets() {
        group.bench_function(BenchmarkId::new("force_closure", kind), |b| {
            b.iter(|| {
                count(
                    &grasps,
                    |g| matches!(force_closure(g), Ok(c) if c.is_force_closure()),
                )
            })
        });
        for facets in [8, 16, 32] {
            let id = BenchmarkId::new(format!("force_closure_gjk_{facets}"), kind);
            group.bench_function(id, |b| {
                b.iter(|| {
                    count(
                        &grasps,
                        |g| matches!(force_closure_gjk(g, facets), Ok(c) if c.is_force_closure()),
                    )
                })
            });
        }
    }
    group.finish();
}

/// The filter over a slice on `threads` threads (what a dataset-scale run
/// does); the answers are counted so nothing is optimised away.
fn parallel_filter(grasps: &[Grasp], threads: usize) -> usize {
    let per = grasps.len().div_ceil(threads);
    std::thread::scope(|s| {
        let handles: Vec<_> = grasps
            .chunks(per)
            .map(|part| s.spawn(move || count(part, |g| filter(g) == Ok(true))))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap_or(0)).sum()
    })
}

fn bench_parallel(c: &mut Criterion) {
    let grasps = random_set(PARALLEL_SET, 3);
    let mut group = c.benchmark_group("parallel");
    group.throughput(Throughput::Elements(PARALLEL_SET as u64));
    for threads in [1, 2] {
        group.bench_with_input(
            BenchmarkId::new("filter_random", threads),
            &threads,
            |b, &t| b.iter(|| parallel_filter(&grasps, t)),
        );
    }
    group.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(30)
}

criterion_group! {
    name = benches;
    config = config();
    targets = bench_filter, bench_complete, bench_parallel
}
criterion_main!(benches);
