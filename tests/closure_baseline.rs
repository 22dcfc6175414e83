//! The paper's linearized complete test (`force_closure_gjk`, GJK on the
//! primitive wrenches of inscribed pyramids) against an f64 LP on the same
//! pyramids (the baseline must agree with a GraspIt!-style peer wherever
//! both are certain).
//!
//! The pyramid is the one the library documents: edge `k` of contact `i` is
//! `cos θ·n̂ + sin θ·(cos φ_k a + sin φ_k b)`, `φ_k = 2πk/m`, `a` the unit
//! `n̂ × e` for the coordinate axis `e` with the smallest `|n̂|` component,
//! `b = n̂ × a`. The truth brackets it in angle: the same edges at
//! `θ − 1e-3` positively span R^6 (Yes: the baseline must say force
//! closure) with a ball of relative radius 1e-4 about the origin inside
//! their hull, or at `θ + 1e-3` still fail (No: it must not); else Band.
//! `GRASPSPAN_BASELINE_GRASPS` sets the count (default 8,000 LP-decided
//! grasps that pass the filter, plus rejected ones sampled 1 in 8).

use graspspan_testkit as kit;
use graspspan_testkit::mesh;

use graspspan::{filter, force_closure_gjk, Grasp};
use graspspan_testkit::lp::positively_spans;
use graspspan_testkit::oracle::{cross3, dot3, sub3, unit3, v64};
use graspspan_testkit::Truth;
use rand::Rng;

const BAND: f64 = 1e-3;

/// Radius of the ball about the origin a Yes needs, relative to the
/// largest primitive wrench (see [`pyramid_truth`]).
const MAGNITUDE_BAND: f64 = 1e-4;

/// The library's tangent basis (see the module docs).
fn tangent_basis(n: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let abs = n.map(f64::abs);
    let pick = if abs[0] <= abs[1] && abs[0] <= abs[2] {
        [1.0, 0.0, 0.0]
    } else if abs[1] <= abs[2] {
        [0.0, 1.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    let a = unit3(cross3(n, pick));
    (a, cross3(n, a))
}

/// The `4·sides` primitive wrenches at half-angles `θ_i + delta`, torques
/// about the centroid divided by the largest lever.
fn pyramid_wrenches(g: &Grasp, sides: usize, delta: f64) -> Vec<[f64; 6]> {
    let ps: Vec<[f64; 3]> = g.contacts.iter().map(|c| v64(c.position)).collect();
    let centroid = [0, 1, 2].map(|i| ps.iter().map(|p| p[i]).sum::<f64>() / 4.0);
    let radius = ps
        .iter()
        .map(|p| dot3(sub3(*p, centroid), sub3(*p, centroid)).sqrt())
        .fold(0.0f64, f64::max);
    let radius = if radius > 0.0 { radius } else { 1.0 };
    let mut out = Vec::new();
    for (c, p) in g.contacts.iter().zip(&ps) {
        let n = unit3(v64(c.normal));
        let theta = (f64::from(c.mu).atan() + delta).clamp(0.0, std::f64::consts::FRAC_PI_2);
        let (a, b) = tangent_basis(n);
        let r = sub3(*p, centroid).map(|x| x / radius);
        for k in 0..sides {
            let phi = 2.0 * std::f64::consts::PI * k as f64 / sides as f64;
            let (s, co) = phi.sin_cos();
            let f: [f64; 3] =
                std::array::from_fn(|j| theta.cos() * n[j] + theta.sin() * (co * a[j] + s * b[j]));
            let t = cross3(r, f);
            out.push([f[0], f[1], f[2], t[0], t[1], t[2]]);
        }
    }
    out
}

fn spans(w: &[[f64; 6]]) -> bool {
    positively_spans(w).expect("LP iteration cap")
}

/// Is the ball of radius `MAGNITUDE_BAND·(largest wrench norm)` about the
/// origin inside the hull of `w`? Checked on the cross-polytope of that
/// radius: `q` is interior to the hull exactly when the vectors `w − q`
/// positively span R^6.
fn ball_inside(w: &[[f64; 6]]) -> bool {
    let largest = w
        .iter()
        .map(|v| v.iter().map(|x| x * x).sum::<f64>().sqrt())
        .fold(0.0f64, f64::max);
    let radius = MAGNITUDE_BAND * largest;
    (0..12).all(|k| {
        let mut q = [0.0; 6];
        q[k % 6] = if k < 6 { radius } else { -radius };
        let shifted: Vec<[f64; 6]> = w
            .iter()
            .map(|v| std::array::from_fn(|i| v[i] - q[i]))
            .collect();
        spans(&shifted)
    })
}

/// Yes: the pyramids shrunk by 1e-3 rad contain a ball of radius
/// `MAGNITUDE_BAND` (relative) about the origin; No: grown by 1e-3 rad they
/// still do not positively span; else Band. The magnitude part matters
/// where the hull is thin for reasons no angle changes (frictionless
/// contacts, nearly collinear levers): there the origin can be 1e-7 inside
/// a hull that spans "robustly" in angle, and f32 cannot resolve that.
fn pyramid_truth(g: &Grasp, sides: usize) -> Truth {
    let inner = pyramid_wrenches(g, sides, -BAND);
    if spans(&inner) && ball_inside(&inner) {
        Truth::Yes
    } else if spans(&pyramid_wrenches(g, sides, BAND)) {
        Truth::Band
    } else {
        Truth::No
    }
}

fn count(var: &str, default: usize) -> usize {
    std::env::var(var)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[derive(Default, Debug)]
struct Tally {
    yes: usize,
    no: usize,
    band: usize,
    missed: Vec<String>,
    unsound: Vec<String>,
}

fn run_family(
    name: &str,
    sides: u32,
    n: usize,
    mut grasp: impl FnMut(&mut rand_chacha::ChaCha8Rng) -> Grasp,
    seed: u64,
) -> Tally {
    let mut rng = kit::rng(seed);
    let mut t = Tally::default();
    let mut drawn = 0usize;
    while t.yes + t.no + t.band < n {
        drawn += 1;
        let g = grasp(&mut rng);
        // The filter rejects most grasps, and then the baseline must say
        // "not" (closure_random checks that chain): decide a sample.
        if !filter(&g).unwrap() && !drawn.is_multiple_of(8) {
            continue;
        }
        let answer = force_closure_gjk(&g, sides).unwrap().is_force_closure();
        match pyramid_truth(&g, sides as usize) {
            Truth::Yes => {
                t.yes += 1;
                if !answer {
                    t.missed.push(kit::describe(&g));
                }
            }
            Truth::No => {
                t.no += 1;
                if answer {
                    t.unsound.push(kit::describe(&g));
                }
            }
            Truth::Band => t.band += 1,
        }
    }
    println!(
        "{name} ({sides} sides): {} grasps, yes {}, no {}, band {}; missed {}, unsound {}",
        t.yes + t.no + t.band,
        t.yes,
        t.no,
        t.band,
        t.missed.len(),
        t.unsound.len()
    );
    t
}

#[test]
fn baseline_agrees_with_an_lp_on_its_own_pyramids() {
    let n = count("GRASPSPAN_BASELINE_GRASPS", 8_000);
    let meshes: Vec<mesh::Mesh> = mesh::MODELS
        .iter()
        .map(|m| mesh::Mesh::load_model(m).unwrap_or_else(|e| panic!("{m}: {e}")))
        .collect();
    let mu10 = mesh::mu_of_half_angle_deg(10.0);
    let mut mesh_index = 0usize;
    let mut on_mesh = |rng: &mut rand_chacha::ChaCha8Rng| {
        mesh_index += 1;
        let m = &meshes[mesh_index % meshes.len()];
        let sample = |r: &mut rand_chacha::ChaCha8Rng| {
            let (p, n) = m.sample(r);
            (p.map(f64::from), n.map(f64::from))
        };
        if rng.gen_bool(0.5) {
            kit::gen::mesh_grasp(rng, sample, |_| mu10)
        } else {
            kit::gen::mesh_grasp(rng, sample, kit::gen::mixed_mu)
        }
    };
    let tallies = [
        run_family("mesh", 32, n / 2, &mut on_mesh, 0xba5e_0032),
        run_family("mesh", 8, n / 4, &mut on_mesh, 0xba5e_0008),
        run_family("sphere", 32, n / 8, kit::gen::sphere_grasp, 0xba5e_5032),
        run_family("box", 32, n / 16, kit::gen::box_grasp, 0xba5e_b032),
        run_family(
            "mixed-mu",
            32,
            n / 16,
            kit::gen::mixed_mu_grasp,
            0xba5e_3032,
        ),
    ];
    for t in &tallies {
        assert!(
            t.unsound.is_empty(),
            "baseline yes, pyramids robustly not: {:?}",
            t.unsound
        );
        assert!(t.yes > 0 && t.no > 0, "both answers must occur: {t:?}");
    }
    let missed: Vec<&String> = tallies.iter().flat_map(|t| &t.missed).collect();
    assert!(
        missed.is_empty(),
        "{} pyramid-force-closure grasps missed by the baseline, e.g. {:?}",
        missed.len(),
        &missed[..missed.len().min(3)]
    );
}

/// A symmetric Bullet-harness grasp (seed 1) on which the pivots of the
/// 8-sided baseline's interior search can cycle between two simplices with
/// the origin on a shared lower-dimensional face; the search must break the
/// cycle. qhull puts the origin 0.029
/// inside the 8-sided hull; the LP here must agree before the baseline is
/// asked.
#[test]
#[allow(clippy::excessive_precision)] // exact f32 values of the harness dump
fn symmetric_pivot_cycle_is_broken() {
    let f: [f32; 28] = [
        -0.2066818,
        0.21405888,
        -0.6206084,
        0.18443625,
        0.59908456,
        0.7791541,
        0.25909618,
        0.025725909,
        0.32500374,
        0.15510432,
        -0.020256605,
        -0.99905634,
        -0.038421404,
        1.4446349,
        -0.13331185,
        0.014555448,
        -0.17607166,
        0.5688964,
        -0.007909242,
        0.82237124,
        1.432314,
        0.08311948,
        0.13144901,
        0.87191737,
        -0.25313973,
        -0.74886167,
        -0.6124758,
        1.1672199,
    ];
    let c = |i: usize| {
        graspspan::Contact::new(
            graspspan::Vec3::new(f[7 * i], f[7 * i + 1], f[7 * i + 2]),
            graspspan::Vec3::new(f[7 * i + 3], f[7 * i + 4], f[7 * i + 5]),
            f[7 * i + 6],
        )
    };
    let g = Grasp::new([c(0), c(1), c(2), c(3)]);
    for sides in [8u32, 32] {
        assert_eq!(
            pyramid_truth(&g, sides as usize),
            Truth::Yes,
            "{sides} sides"
        );
        assert!(
            force_closure_gjk(&g, sides).unwrap().is_force_closure(),
            "{sides} sides"
        );
    }
}
