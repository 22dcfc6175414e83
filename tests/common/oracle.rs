//! Bracketing truths from polyhedral cones and linear programming, in f64,
//! independent of the paper's construction (see `lp.rs`).
//!
//! Each circular cone (half-angle `θ = atan(mu)`) is replaced by
//! - the inner pyramid: `sides` generators inscribed in the cone of half-angle
//!   `θ − 1e-3` (a single ray when that is <= 0), contained in the shrunk cone;
//! - the outer pyramid: `sides` generators circumscribing the cone of
//!   half-angle `θ + 1e-3` (all of R^3 when that reaches 90°: the positive
//!   hull of such a cone is R^3), containing the grown cone.
//!
//! Positive spanning is monotone in the sets, so "inner spans" proves the
//! shrunk cones span (`Truth::Yes`: the kernel must say Spans) and "outer
//! fails" proves the grown cones fail (`Truth::No`: the kernel must say
//! DoesNotSpan). Anything else is `Truth::Band`.

use super::lp::positively_spans;
use graspspan::{Contact, Grasp, Vec3};

/// Half-angle margin of the tolerance band (rad).
pub const BAND: f64 = 1e-3;

/// The bracketed answer to one positive-span question.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Truth {
    /// Still spans with every cone shrunk by [`BAND`].
    Yes,
    /// Still fails with every cone grown by [`BAND`].
    No,
    /// Inside the tolerance band: either answer is acceptable.
    Band,
}

impl Truth {
    /// Does a kernel answer `spans` agree (Band accepts both)?
    pub fn accepts(self, spans: bool) -> bool {
        match self {
            Truth::Yes => spans,
            Truth::No => !spans,
            Truth::Band => true,
        }
    }
}

/// Which pyramid of a cone.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// Inscribed in the shrunk cone.
    Inner,
    /// Circumscribed about the grown cone.
    Outer,
}

/// f64 copy of an f32 vector (exact).
pub fn v64(v: Vec3) -> [f64; 3] {
    [v.x as f64, v.y as f64, v.z as f64]
}

pub fn sub3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub fn cross3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub fn dot3(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn norm3(a: [f64; 3]) -> f64 {
    dot3(a, a).sqrt()
}

/// Unit vector (exact power-of-two prescaling so subnormal/huge input works).
pub fn unit3(a: [f64; 3]) -> [f64; 3] {
    let m = a[0].abs().max(a[1].abs()).max(a[2].abs());
    let s = a.map(|x| x / m);
    let n = norm3(s);
    s.map(|x| x / n)
}

/// Two unit vectors completing `n` (unit) to an orthonormal frame.
fn frame(n: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let helper = if n[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else if n[1].abs() < 0.6 {
        [0.0, 1.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    let e1 = unit3(cross3(n, helper));
    let e2 = cross3(n, e1);
    (e1, e2)
}

/// The generators of one pyramid of a contact's friction cone.
pub fn cone_generators(c: &Contact, side: Side, sides: usize) -> Vec<[f64; 3]> {
    let n = unit3(v64(c.normal));
    let theta = (c.mu as f64).atan();
    let alpha = match side {
        Side::Inner => theta - BAND,
        Side::Outer => theta + BAND,
    };
    if alpha <= 0.0 {
        return vec![n];
    }
    if alpha >= std::f64::consts::FRAC_PI_2 {
        // A cone of half-angle >= 90° has R^3 as positive hull.
        return vec![
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ];
    }
    let (e1, e2) = frame(n);
    // Inscribed: generators on the cone. Circumscribed: the polygon's
    // vertices at radius tan α / cos(π/K), so its edges touch the circle.
    let radial = match side {
        Side::Inner => alpha.sin(),
        Side::Outer => alpha.sin() / (std::f64::consts::PI / sides as f64).cos(),
    };
    let axial = alpha.cos();
    (0..sides)
        .map(|k| {
            let phi = 2.0 * std::f64::consts::PI * k as f64 / sides as f64;
            let (s, co) = phi.sin_cos();
            [0, 1, 2].map(|i| axial * n[i] + radial * (co * e1[i] + s * e2[i]))
        })
        .collect()
}

/// The polyhedral bracketing oracle with `sides` generators per pyramid.
#[derive(Clone, Copy, Debug)]
pub struct Oracle {
    /// Generators per pyramid (e.g. 48).
    pub sides: usize,
}

impl Default for Oracle {
    fn default() -> Self {
        Oracle { sides: 48 }
    }
}

fn decide<const D: usize>(what: &str, w: &[[f64; D]]) -> bool {
    positively_spans(w).unwrap_or_else(|| panic!("LP iteration cap hit ({what}): {w:?}"))
}

impl Oracle {
    /// An oracle with `sides` generators per pyramid.
    pub fn new(sides: usize) -> Oracle {
        Oracle { sides }
    }

    fn bracket(&self, spans: impl Fn(Side) -> bool) -> Truth {
        if spans(Side::Inner) {
            Truth::Yes
        } else if !spans(Side::Outer) {
            Truth::No
        } else {
            Truth::Band
        }
    }

    /// Force generators of all contacts.
    pub fn force_vectors(&self, contacts: &[Contact], side: Side) -> Vec<[f64; 3]> {
        contacts
            .iter()
            .flat_map(|c| cone_generators(c, side, self.sides))
            .collect()
    }

    /// Torque generators `(p_i − o) × f` of all contacts about `origin`.
    pub fn torque_vectors(
        &self,
        contacts: &[Contact],
        origin: [f64; 3],
        side: Side,
    ) -> Vec<[f64; 3]> {
        contacts
            .iter()
            .flat_map(|c| {
                let r = sub3(v64(c.position), origin);
                cone_generators(c, side, self.sides)
                    .into_iter()
                    .map(move |f| cross3(r, f))
            })
            .collect()
    }

    /// Wrench generators `(f, (p_i − c) × f / L)`, `c` the centroid and `L`
    /// the largest distance from it (1 when all positions coincide).
    pub fn wrench_vectors(&self, grasp: &Grasp, side: Side) -> Vec<[f64; 6]> {
        let ps: Vec<[f64; 3]> = grasp.contacts.iter().map(|c| v64(c.position)).collect();
        let centroid = [0, 1, 2].map(|i| ps.iter().map(|p| p[i]).sum::<f64>() / ps.len() as f64);
        let l = ps
            .iter()
            .map(|p| norm3(sub3(*p, centroid)))
            .fold(0.0f64, f64::max);
        let l = if l > 0.0 { l } else { 1.0 };
        grasp
            .contacts
            .iter()
            .zip(&ps)
            .flat_map(|(c, p)| {
                let r = sub3(*p, centroid).map(|x| x / l);
                cone_generators(c, side, self.sides)
                    .into_iter()
                    .map(move |f| {
                        let t = cross3(r, f);
                        [f[0], f[1], f[2], t[0], t[1], t[2]]
                    })
            })
            .collect()
    }

    /// Do the friction cones of 1..4 contacts positively span R^3?
    pub fn force_truth(&self, contacts: &[Contact]) -> Truth {
        self.bracket(|s| decide("force", &self.force_vectors(contacts, s)))
    }

    /// Do the torque sets of 1..4 contacts about `origin` positively span R^3?
    pub fn torque_truth(&self, contacts: &[Contact], origin: Vec3) -> Truth {
        let o = v64(origin);
        self.bracket(|s| decide("torque", &self.torque_vectors(contacts, o, s)))
    }

    /// Is the grasp force closure (wrenches positively span R^6)?
    pub fn closure_truth(&self, grasp: &Grasp) -> Truth {
        self.bracket(|s| decide("closure", &self.wrench_vectors(grasp, s)))
    }

    /// The five filter questions: force, then torques about each contact.
    pub fn filter_truths(&self, grasp: &Grasp) -> [Truth; 5] {
        let c = &grasp.contacts;
        [
            self.force_truth(c),
            self.torque_truth(c, c[0].position),
            self.torque_truth(c, c[1].position),
            self.torque_truth(c, c[2].position),
            self.torque_truth(c, c[3].position),
        ]
    }
}
