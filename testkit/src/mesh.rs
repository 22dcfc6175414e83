//! Test objects for the Section VI experiment: a small std-only OBJ reader,
//! area-weighted surface sampling with inward normals, and the paper's random
//! four-contact grasps (four independent surface samples, friction cones of a
//! given half-angle).
//!
//! ```no_run
//! use graspspan_testkit::mesh;
//! let mesh = mesh::Mesh::load_model("spot")?;
//! let mut rng = mesh::seeded_rng(1);
//! let mu = mesh::mu_of_half_angle_deg(10.0);
//! let grasp: graspspan::Grasp = mesh::random_grasp(&mesh, mu, &mut rng);
//! # Ok::<(), String>(())
//! ```
//!
//! Faces of the shipped models are wound so that the right-hand normal points
//! out of the object; the inward contact normal is the negated face normal.

use std::path::{Path, PathBuf};

use graspspan::{Contact, Grasp, Vec3};
use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The four shipped models (files `models/<name>.obj`), in a fixed order.
pub const MODELS: [&str; 4] = ["stanford-bunny", "teapot", "spot", "rocker-arm"];

/// The seeded RNG used by the examples, tests and benches.
pub type SeededRng = ChaCha8Rng;

/// A ChaCha8 RNG from a 64-bit seed: the same seed gives the same grasps on
/// every platform.
pub fn seeded_rng(seed: u64) -> SeededRng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// Path of a shipped model, `models/<name>.obj` of the repository.
pub fn model_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../models")
        .join(format!("{name}.obj"))
}

/// Coulomb friction coefficient of a cone with the given half-angle
/// (degrees): `mu = tan(half_angle)`.
pub fn mu_of_half_angle_deg(half_angle_deg: f64) -> f32 {
    half_angle_deg.to_radians().tan() as f32
}

/// A triangle mesh with a sampling table.
#[derive(Clone, Debug)]
pub struct Mesh {
    /// Vertex positions.
    pub vertices: Vec<[f32; 3]>,
    /// Triangles as vertex indices, wound so the right-hand normal points out.
    pub triangles: Vec<[u32; 3]>,
    /// Running sum of triangle areas (`cumulative_area[i]` = area of
    /// triangles `0..=i`), for area-weighted sampling.
    cumulative_area: Vec<f64>,
}

impl Mesh {
    /// Reads a shipped model by name (see [`MODELS`]).
    pub fn load_model(name: &str) -> Result<Mesh, String> {
        Mesh::load_obj(model_path(name))
    }

    /// Reads an OBJ file: `v x y z` and `f i j k ...` lines (polygons are fan
    /// triangulated; `i/t/n` and negative indices are accepted); every other
    /// line is ignored.
    pub fn load_obj(path: impl AsRef<Path>) -> Result<Mesh, String> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Mesh::parse_obj(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Parses OBJ text (see [`Mesh::load_obj`]).
    pub fn parse_obj(text: &str) -> Result<Mesh, String> {
        let mut vertices = Vec::new();
        let mut triangles = Vec::new();
        for (line_no, line) in text.lines().enumerate() {
            let mut words = line.split_whitespace();
            let result = match words.next() {
                Some("v") => parse_vertex(words).map(|v| vertices.push(v)),
                Some("f") => parse_face(words, vertices.len(), &mut triangles),
                _ => Ok(()),
            };
            result.map_err(|e| format!("line {}: {e}", line_no + 1))?;
        }
        Mesh::from_parts(vertices, triangles)
    }

    /// A mesh from vertices and triangles (indices must be in range).
    pub fn from_parts(vertices: Vec<[f32; 3]>, triangles: Vec<[u32; 3]>) -> Result<Mesh, String> {
        if triangles
            .iter()
            .flatten()
            .any(|&i| i as usize >= vertices.len())
        {
            return Err("face index out of range".into());
        }
        let mut total = 0.0f64;
        let cumulative_area: Vec<f64> = triangles
            .iter()
            .map(|t| {
                total += triangle_outward_area_vector(&vertices, t)
                    .iter()
                    .map(|c| c * c)
                    .sum::<f64>()
                    .sqrt()
                    * 0.5;
                total
            })
            .collect();
        if !(total > 0.0 && total.is_finite()) {
            return Err("mesh has no area".into());
        }
        Ok(Mesh {
            vertices,
            triangles,
            cumulative_area,
        })
    }

    /// Total surface area.
    pub fn area(&self) -> f64 {
        self.cumulative_area.last().copied().unwrap_or(0.0)
    }

    /// A point uniformly distributed over the surface (area weighted), with
    /// the unit inward normal of its triangle.
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> ([f32; 3], [f32; 3]) {
        let u = rng.gen::<f64>() * self.area();
        // First triangle whose running area exceeds u: zero-area triangles
        // are never chosen.
        let i = self
            .cumulative_area
            .partition_point(|&c| c <= u)
            .min(self.triangles.len() - 1);
        let t = self.triangles[i];
        let [a, b, c] = t.map(|k| self.vertices[k as usize].map(f64::from));
        // Uniform barycentric coordinates (square-root warp).
        let s = rng.gen::<f64>().sqrt();
        let r = rng.gen::<f64>();
        let (wa, wb, wc) = (1.0 - s, s * (1.0 - r), s * r);
        let position = [0, 1, 2].map(|k| (wa * a[k] + wb * b[k] + wc * c[k]) as f32);
        let n = triangle_outward_area_vector(&self.vertices, &t);
        let len = n.iter().map(|c| c * c).sum::<f64>().sqrt();
        let inward = n.map(|c| (-c / len) as f32);
        (position, inward)
    }

    /// A contact at a random surface point, pressing along the inward normal.
    pub fn random_contact<R: Rng + ?Sized>(&self, mu: f32, rng: &mut R) -> Contact {
        let (p, n) = self.sample(rng);
        Contact::new(Vec3::new(p[0], p[1], p[2]), Vec3::new(n[0], n[1], n[2]), mu)
    }
}

/// The paper's random grasp (Section VI): four independent area-weighted
/// surface samples with inward normals, all with friction coefficient `mu`
/// (use [`mu_of_half_angle_deg`] for a half-angle).
pub fn random_grasp<R: Rng + ?Sized>(mesh: &Mesh, mu: f32, rng: &mut R) -> Grasp {
    Grasp::new([(); 4].map(|_| mesh.random_contact(mu, rng)))
}

/// `count` random grasps from a fixed seed.
pub fn random_grasps(mesh: &Mesh, mu: f32, count: usize, seed: u64) -> Vec<Grasp> {
    let mut rng = seeded_rng(seed);
    (0..count)
        .map(|_| random_grasp(mesh, mu, &mut rng))
        .collect()
}

/// `(b - a) x (c - a)` in f64: twice the area, pointing out of the object.
fn triangle_outward_area_vector(vertices: &[[f32; 3]], t: &[u32; 3]) -> [f64; 3] {
    let [a, b, c] = t.map(|k| vertices[k as usize].map(f64::from));
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

fn parse_vertex<'a>(mut words: impl Iterator<Item = &'a str>) -> Result<[f32; 3], String> {
    let mut v = [0.0f32; 3];
    for c in v.iter_mut() {
        let w = words.next().ok_or("vertex with fewer than 3 coordinates")?;
        *c = w.parse().map_err(|_| format!("bad coordinate {w:?}"))?;
        if !c.is_finite() {
            return Err(format!("non-finite coordinate {w:?}"));
        }
    }
    Ok(v)
}

fn parse_face<'a>(
    words: impl Iterator<Item = &'a str>,
    vertex_count: usize,
    triangles: &mut Vec<[u32; 3]>,
) -> Result<(), String> {
    let indices = words
        .map(|w| resolve_index(w, vertex_count))
        .collect::<Result<Vec<u32>, String>>()?;
    if indices.len() < 3 {
        return Err("face with fewer than 3 vertices".into());
    }
    for k in 1..indices.len() - 1 {
        triangles.push([indices[0], indices[k], indices[k + 1]]);
    }
    Ok(())
}

/// OBJ index (1-based, or negative = relative to the end) to 0-based.
fn resolve_index(word: &str, vertex_count: usize) -> Result<u32, String> {
    let first = word.split('/').next().unwrap_or("");
    let i: i64 = first
        .parse()
        .map_err(|_| format!("bad face index {word:?}"))?;
    let resolved = if i > 0 {
        i - 1
    } else {
        vertex_count as i64 + i
    };
    if i == 0 || resolved < 0 || resolved >= vertex_count as i64 {
        return Err(format!("face index {word:?} out of range"));
    }
    Ok(resolved as u32)
}
