//! Rigid motions for invariance tests: rotations from quaternions, applied in
//! f64 to f32 vectors.

use graspspan::Vec3;
use rand::Rng;

/// Rotation matrix of the unit quaternion `q / |q|`.
pub fn rotation(q: [f64; 4]) -> [[f64; 3]; 3] {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    let [w, x, y, z] = q.map(|c| c / n);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// A uniformly random rotation (a quaternion drawn in the unit ball).
pub fn random_rotation<R: Rng>(rng: &mut R) -> [[f64; 3]; 3] {
    let q: [f64; 4] = loop {
        let q = [0, 1, 2, 3].map(|_| rng.gen_range(-1.0..1.0f64));
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        if n > 0.1 && n < 1.0 {
            break q;
        }
    };
    rotation(q)
}

/// `scale · m v + shift`, computed in f64 and rounded to f32.
pub fn apply(m: &[[f64; 3]; 3], v: Vec3, shift: [f64; 3], scale: f64) -> Vec3 {
    let a = [v.x as f64, v.y as f64, v.z as f64];
    let r =
        [0, 1, 2].map(|i| scale * (m[i][0] * a[0] + m[i][1] * a[1] + m[i][2] * a[2]) + shift[i]);
    Vec3::new(r[0] as f32, r[1] as f32, r[2] as f32)
}
