//! One grasp, the Ferrari–Canny measure (Ferrari & Canny, "Planning optimal
//! grasps", ICRA 1992: ε over the wrench disks `D_i = {(f, (p_i − c) × f / L)
//! : f = n̂_i + t, t ⊥ n̂_i, |t| <= mu_i}`) under three conventions for the
//! reference point `c` and the torque scale `L`:
//! - graspspan's default: the contact centroid and the largest contact
//!   distance from it;
//! - GraspIt!'s (QualEpsilon): the object's centre of gravity and its
//!   "max radius", the largest vertex distance from it;
//! - Dex-Net's (ferrari_canny_L1): the object's centre of mass, torques
//!   multiplied by `torque_scaling`, by default `1/median(bounding-box max
//!   corner)`, i.e. `L = median(max corner)`.
//!
//! All three use unit normal force (`f = n̂ + mu·t`), as the disks do.
//!
//! `cargo run --release --example quality_conventions`
use graspspan_testkit::mesh;

use graspspan::{force_closure, quality, QualityConfig, Vec3};

/// Volume centroid of a closed triangle mesh (signed tetrahedra from the
/// origin), in f64.
fn centre_of_mass(m: &mesh::Mesh) -> [f64; 3] {
    let (mut volume, mut c) = (0.0f64, [0.0f64; 3]);
    for t in &m.triangles {
        let [a, b, d] = t.map(|k| m.vertices[k as usize].map(f64::from));
        let v = (a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0])
            + a[2] * (b[0] * d[1] - b[1] * d[0]))
            / 6.0;
        volume += v;
        for k in 0..3 {
            c[k] += v * (a[k] + b[k] + d[k]) / 4.0;
        }
    }
    c.map(|x| x / volume)
}

fn main() {
    let model = mesh::Mesh::load_model("stanford-bunny").unwrap_or_else(|e| panic!("{e}"));
    let mu = mesh::mu_of_half_angle_deg(10.0);
    let mut rng = mesh::seeded_rng(1);
    let grasp = loop {
        let g = mesh::random_grasp(&model, mu, &mut rng);
        if matches!(force_closure(&g), Ok(c) if c.is_force_closure()) {
            break g;
        }
    };
    let com = centre_of_mass(&model);
    let max_radius = model
        .vertices
        .iter()
        .map(|v| {
            (0..3)
                .map(|k| (f64::from(v[k]) - com[k]).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .fold(0.0f64, f64::max);
    let mut corner = [f64::NEG_INFINITY; 3];
    for v in &model.vertices {
        for k in 0..3 {
            corner[k] = corner[k].max(f64::from(v[k]));
        }
    }
    corner.sort_by(f64::total_cmp);
    let centre = Vec3::new(com[0] as f32, com[1] as f32, com[2] as f32);
    let default = QualityConfig::for_grasp(&grasp);
    let conventions = [
        (
            "graspspan default (contact centroid, largest contact distance)",
            default,
        ),
        (
            "GraspIt! (centre of gravity, max radius)",
            QualityConfig {
                center: centre,
                torque_scale: max_radius as f32,
                ..default
            },
        ),
        (
            "Dex-Net (centre of mass, L = median of the bounding box's max corner)",
            QualityConfig {
                center: centre,
                torque_scale: corner[1] as f32,
                ..default
            },
        ),
    ];
    println!("stanford-bunny, first force-closure grasp of seed 1, mu = {mu:.6} (10 degrees):");
    for c in &grasp.contacts {
        println!(
            "  p = ({:.6}, {:.6}, {:.6})  n = ({:.6}, {:.6}, {:.6})",
            c.position.x, c.position.y, c.position.z, c.normal.x, c.normal.y, c.normal.z
        );
    }
    for (name, config) in conventions {
        match quality(&grasp, &config) {
            Ok(q) => println!(
                "{name}:\n  c = ({:.6}, {:.6}, {:.6}), L = {:.6}: {:.6} <= eps <= {:.6} ({:?}, {} steps)",
                config.center.x,
                config.center.y,
                config.center.z,
                config.torque_scale,
                q.lower,
                q.upper,
                q.exit,
                q.iterations
            ),
            Err(e) => println!("{name}: {e}"),
        }
    }
}
