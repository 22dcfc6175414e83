//! The Ferrari–Canny measure (Ferrari & Canny, "Planning optimal grasps",
//! ICRA 1992) as a certified interval over the exact wrench disks
//! `D_i = {(f, (p_i − c) × f / L) : f = n̂_i + t, t ⊥ n̂_i, |t| <= mu_i}`:
//! `quality_in` (a reused workspace) and `quality` (a fresh one per call)
//! on force-closure grasps of the Table I experiment (the four shipped
//! meshes, 10° cones), at tolerance 1e-2 and 1e-3. Each iteration runs over
//! the whole set; time / `SET` is the mean per grasp (the README's medians
//! per grasp come from `scripts/quality-oracle.sh --time`).
//!
//! `cargo bench --bench quality`
use graspspan_testkit::mesh;

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use graspspan::{force_closure, quality, quality_in, Grasp, QualityConfig, QualityWorkspace};

/// Force-closure grasps per model.
const PER_MODEL: usize = 16;
const SET: usize = 4 * PER_MODEL;

fn closure_set() -> Vec<Grasp> {
    let mu = mesh::mu_of_half_angle_deg(10.0);
    let mut out = Vec::with_capacity(SET);
    for (m, name) in mesh::MODELS.iter().enumerate() {
        let model = mesh::Mesh::load_model(name).unwrap_or_else(|e| panic!("{e}"));
        let mut rng = mesh::seeded_rng(100 + m as u64);
        let mut found = 0;
        while found < PER_MODEL {
            let g = mesh::random_grasp(&model, mu, &mut rng);
            if matches!(force_closure(&g), Ok(c) if c.is_force_closure()) {
                out.push(g);
                found += 1;
            }
        }
    }
    out
}

fn bench_quality(c: &mut Criterion) {
    let grasps = closure_set();
    let mut group = c.benchmark_group("quality");
    group.throughput(Throughput::Elements(SET as u64));
    group.measurement_time(Duration::from_secs(5));
    let mut ws = Box::new(QualityWorkspace::new());
    for tolerance in [1e-2f32, 1e-3] {
        let configs: Vec<QualityConfig> = grasps
            .iter()
            .map(|g| QualityConfig {
                tolerance,
                ..QualityConfig::for_grasp(g)
            })
            .collect();
        group.bench_with_input(
            BenchmarkId::new("workspace", tolerance),
            &configs,
            |b, configs| {
                b.iter(|| {
                    for (g, c) in grasps.iter().zip(configs) {
                        black_box(quality_in(&mut ws, black_box(g), c).ok());
                    }
                })
            },
        );
        group.bench_with_input(
            BenchmarkId::new("fresh", tolerance),
            &configs,
            |b, configs| {
                b.iter(|| {
                    for (g, c) in grasps.iter().zip(configs) {
                        black_box(quality(black_box(g), c).ok());
                    }
                })
            },
        );
    }
    group.finish();
}

criterion_group!(benches, bench_quality);
criterion_main!(benches);
