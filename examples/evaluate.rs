//! Evaluates sample grasps (or the grasps of a file in the reference format:
//! 28 numbers a line, `px py pz nx ny nz mu` per contact) and prints each of
//! the filter's five verdicts with its certificate.
//!
//! ```text
//! cargo run --release --example evaluate                       # built-in samples
//! cargo run --release --example evaluate -- tests/data/grasps.txt 10
//! ```

use graspspan::{filter_report, Contact, Grasp, Span, Vec3};
use graspspan_testkit::grasp_of;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let grasps = match args.first() {
        Some(path) => {
            let limit = args
                .get(1)
                .and_then(|s| s.parse().ok())
                .unwrap_or(usize::MAX);
            read_grasps(path, limit)
        }
        None => samples(),
    };
    for (name, grasp) in &grasps {
        println!("{name}");
        match filter_report(grasp) {
            Ok(report) => {
                print_verdict("  forces span R^3       ", &report.forces);
                for (k, t) in report.torques.iter().enumerate() {
                    print_verdict(&format!("  torques about contact {k}"), t);
                }
                let verdict = if report.passes() {
                    "may be force closure"
                } else {
                    "NOT force closure (certified)"
                };
                println!("  => {verdict}");
            }
            Err(e) => println!("  refused: {e}"),
        }
    }
}

fn print_verdict(label: &str, span: &Span) {
    match span.certificate() {
        None => println!("{label}: spans"),
        Some(v) => println!(
            "{label}: does not span, certificate v = ({:+.6}, {:+.6}, {:+.6})",
            v.x, v.y, v.z
        ),
    }
}

fn samples() -> Vec<(String, Grasp)> {
    let tetra = [
        Vec3::new(1.0, 1.0, 1.0),
        Vec3::new(1.0, -1.0, -1.0),
        Vec3::new(-1.0, 1.0, -1.0),
        Vec3::new(-1.0, -1.0, 1.0),
    ];
    let inward = |mu: f32| Grasp::new(tetra.map(|p| Contact::new(p, -p, mu)));
    let up = Grasp::new(tetra.map(|p| Contact::new(p, Vec3::new(0.0, 0.0, 1.0), 0.5)));
    let line = Grasp::new([0.0f32, 1.0, 2.0, 3.0].map(|x| {
        Contact::new(
            Vec3::new(x, 0.0, 0.0),
            Vec3::new(0.0, x.cos(), x.sin()),
            0.8,
        )
    }));
    vec![
        (
            "tetrahedron, fingers toward the centre, mu = 0.5".into(),
            inward(0.5),
        ),
        (
            "tetrahedron, frictionless fingers toward the centre".into(),
            inward(0.0),
        ),
        ("all fingers pushing up".into(), up),
        ("four contacts on one line".into(), line),
        (
            "a NaN friction coefficient".into(),
            Grasp::new(tetra.map(|p| Contact::new(p, -p, f32::NAN))),
        ),
    ]
}

fn read_grasps(path: &str, limit: usize) -> Vec<(String, Grasp)> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .take(limit)
        .enumerate()
        .filter_map(|(i, line)| {
            let v: Vec<f32> = line
                .split_whitespace()
                .filter_map(|x| x.parse().ok())
                .collect();
            let v: [f32; 28] = v.try_into().ok()?;
            Some((format!("{path}:{}", i + 1), grasp_of(&v)))
        })
        .collect()
}
