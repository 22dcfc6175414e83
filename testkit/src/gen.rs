//! Seeded random grasp generators.

use graspspan::{Contact, Grasp, Vec3};
use rand::Rng;

/// Uniform random unit vector.
pub fn random_unit<R: Rng>(rng: &mut R) -> [f64; 3] {
    loop {
        let v = [0, 1, 2].map(|_| rng.gen_range(-1.0f64..1.0));
        let n2 = v.iter().map(|x| x * x).sum::<f64>();
        if n2 > 1e-4 && n2 <= 1.0 {
            return v.map(|x| x / n2.sqrt());
        }
    }
}

/// `n` (unit) tilted by an angle uniform in `[0, max_angle]` in a random
/// direction.
pub fn perturbed<R: Rng>(rng: &mut R, n: [f64; 3], max_angle: f64) -> [f64; 3] {
    let angle = rng.gen_range(0.0..=max_angle);
    let r = random_unit(rng);
    // Component of r orthogonal to n.
    let d = r[0] * n[0] + r[1] * n[1] + r[2] * n[2];
    let t = [r[0] - d * n[0], r[1] - d * n[1], r[2] - d * n[2]];
    let tn = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
    if tn < 1e-9 {
        return n;
    }
    let (s, c) = angle.sin_cos();
    [0, 1, 2].map(|i| c * n[i] + s * t[i] / tn)
}

/// f32 vector from f64 (rounded).
pub fn v32(a: [f64; 3]) -> Vec3 {
    Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32)
}

/// A normal of random length in `[0.5, 2]` (the kernel must normalise it).
fn scaled_normal<R: Rng>(rng: &mut R, n: [f64; 3]) -> Vec3 {
    let s = rng.gen_range(0.5..2.0);
    v32(n.map(|x| x * s))
}

fn typical_mu<R: Rng>(rng: &mut R) -> f32 {
    rng.gen_range(0.05f32..0.8)
}

/// Four contacts on a sphere (random centre and radius), inward normals
/// tilted by up to 30°, mu in [0.05, 0.8].
pub fn sphere_grasp<R: Rng>(rng: &mut R) -> Grasp {
    let radius = rng.gen_range(0.3..3.0);
    let centre = [0, 1, 2].map(|_| rng.gen_range(-2.0..2.0));
    let contact = |rng: &mut R| {
        let d = random_unit(rng);
        let p = [0, 1, 2].map(|i| centre[i] + radius * d[i]);
        let n = perturbed(rng, d.map(|x| -x), 30f64.to_radians());
        Contact::new(v32(p), scaled_normal(rng, n), typical_mu(rng))
    };
    Grasp::new([contact(rng), contact(rng), contact(rng), contact(rng)])
}

/// A random point on the surface of a box `[-h, h]` (face chosen by area)
/// and its inward face normal.
pub fn box_point<R: Rng>(rng: &mut R, h: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let areas = [h[1] * h[2], h[0] * h[2], h[0] * h[1]];
    let total: f64 = areas.iter().sum::<f64>() * 2.0;
    let mut pick = rng.gen_range(0.0..total);
    let mut axis = 0;
    for (i, a) in areas.iter().enumerate() {
        if pick < 2.0 * a {
            axis = i;
            break;
        }
        pick -= 2.0 * a;
        axis = i;
    }
    let sign = if rng.gen_bool(0.5) { 1.0 } else { -1.0 };
    let mut p = [0, 1, 2].map(|i| rng.gen_range(-h[i]..h[i]));
    p[axis] = sign * h[axis];
    let mut n = [0.0; 3];
    n[axis] = -sign;
    (p, n)
}

/// Four contacts on a random box, inward face normals tilted by up to 10°,
/// mu in [0.05, 0.8].
pub fn box_grasp<R: Rng>(rng: &mut R) -> Grasp {
    let h = [0, 1, 2].map(|_| rng.gen_range(0.2..2.0));
    let offset = [0, 1, 2].map(|_| rng.gen_range(-1.0..1.0));
    let contact = |rng: &mut R| {
        let (p, n) = box_point(rng, h);
        let n = perturbed(rng, n, 10f64.to_radians());
        let p = [0, 1, 2].map(|i| p[i] + offset[i]);
        Contact::new(v32(p), scaled_normal(rng, n), typical_mu(rng))
    };
    Grasp::new([contact(rng), contact(rng), contact(rng), contact(rng)])
}

/// A friction coefficient from a wide mix: frictionless, small, typical,
/// large.
pub fn mixed_mu<R: Rng>(rng: &mut R) -> f32 {
    match rng.gen_range(0..10) {
        0..=2 => 0.0,
        3..=4 => rng.gen_range(0.0f32..0.1),
        5..=8 => rng.gen_range(0.1f32..1.5),
        _ => rng.gen_range(1.5f32..20.0),
    }
}

/// A sphere or box grasp whose friction coefficients are redrawn from
/// [`mixed_mu`] (including mu = 0).
pub fn mixed_mu_grasp<R: Rng>(rng: &mut R) -> Grasp {
    let mut g = if rng.gen_bool(0.5) {
        sphere_grasp(rng)
    } else {
        box_grasp(rng)
    };
    for c in g.contacts.iter_mut() {
        c.mu = mixed_mu(rng);
    }
    g
}

/// Positions in a unit cube and normals in any direction: many "no"
/// answers of every kind (fans, half-planes, planes).
pub fn wild_grasp<R: Rng>(rng: &mut R) -> Grasp {
    let contact = |rng: &mut R| {
        let p = [0, 1, 2].map(|_| rng.gen_range(-1.0..1.0));
        let n = random_unit(rng);
        Contact::new(v32(p), scaled_normal(rng, n), mixed_mu(rng))
    };
    Grasp::new([contact(rng), contact(rng), contact(rng), contact(rng)])
}

/// Contacts sampled on a triangle mesh (e.g. [`crate::mesh`]):
/// `sample` returns (point, unit inward normal); the normal is tilted by up
/// to 10°.
pub fn mesh_grasp<R: Rng>(
    rng: &mut R,
    mut sample: impl FnMut(&mut R) -> ([f64; 3], [f64; 3]),
    mu: impl Fn(&mut R) -> f32,
) -> Grasp {
    let mut contact = |rng: &mut R| {
        let (p, n_in) = sample(rng);
        let n = perturbed(rng, n_in, 10f64.to_radians());
        Contact::new(v32(p), scaled_normal(rng, n), mu(rng))
    };
    Grasp::new([contact(rng), contact(rng), contact(rng), contact(rng)])
}
