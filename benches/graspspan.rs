//! Microbenchmarks (issue 6): the filter on fixed seeded grasp sets.
#[path = "../examples/support/mesh.rs"]
mod mesh;

use criterion::{black_box, criterion_group, criterion_main, Criterion};

fn bench_filter(c: &mut Criterion) {
    let m = mesh::Mesh::load_model("spot").unwrap();
    let grasps = mesh::random_grasps(&m, mesh::mu_of_half_angle_deg(10.0), 1024, 1);
    c.bench_function("filter/spot-10deg", |b| {
        b.iter(|| {
            grasps
                .iter()
                .filter(|g| graspspan::filter(black_box(g)).unwrap_or(false))
                .count()
        })
    });
}

criterion_group!(benches, bench_filter);
criterion_main!(benches);
