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

use crate::lp::positively_spans;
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

/// The generators of one pyramid of a contact's friction cone (computes its
/// own angle table; [`Oracle::generators`] reuses one).
pub fn cone_generators(c: &Contact, side: Side, sides: usize) -> Vec<[f64; 3]> {
    Oracle::new(sides).generators(c, side)
}

/// The polyhedral bracketing oracle with `sides` generators per pyramid.
#[derive(Clone, Debug)]
pub struct Oracle {
    /// Generators per pyramid (e.g. 48).
    sides: usize,
    /// `(cos φ_k, sin φ_k)` for `φ_k = 2πk/sides`.
    circle: Vec<[f64; 2]>,
    /// `1 / cos(π/sides)`: circumscribed polygon vertex radius.
    outer_stretch: f64,
}

impl Default for Oracle {
    /// 48 sides, as the reference set was labelled.
    fn default() -> Self {
        Oracle::new(48)
    }
}

fn decide<const D: usize>(what: &str, w: &[[f64; D]]) -> bool {
    positively_spans(w).unwrap_or_else(|| panic!("LP iteration cap hit ({what}): {w:?}"))
}

/// Generators of every contact's pyramid, for one side.
type PerContact = Vec<Vec<[f64; 3]>>;

/// Torque generators `(p_i − o) × f` of contacts whose force generators are
/// given.
fn torques_of(contacts: &[Contact], gens: &[Vec<[f64; 3]>], origin: [f64; 3]) -> Vec<[f64; 3]> {
    contacts
        .iter()
        .zip(gens)
        .flat_map(|(c, g)| {
            let r = sub3(v64(c.position), origin);
            g.iter().map(move |f| cross3(r, *f))
        })
        .collect()
}

impl Oracle {
    /// An oracle with `sides` generators per pyramid.
    pub fn new(sides: usize) -> Oracle {
        assert!(sides >= 3, "a pyramid needs at least 3 sides");
        let step = 2.0 * std::f64::consts::PI / sides as f64;
        let circle = (0..sides)
            .map(|k| {
                let (s, c) = (step * k as f64).sin_cos();
                [c, s]
            })
            .collect();
        let outer_stretch = 1.0 / (std::f64::consts::PI / sides as f64).cos();
        Oracle {
            sides,
            circle,
            outer_stretch,
        }
    }

    /// Generators per pyramid.
    pub fn sides(&self) -> usize {
        self.sides
    }

    /// The generators of one pyramid of a contact's friction cone.
    pub fn generators(&self, c: &Contact, side: Side) -> Vec<[f64; 3]> {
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
        // vertices stretched by 1/cos(π/K), so its edges touch the circle.
        let (sin_a, axial) = alpha.sin_cos();
        let radial = match side {
            Side::Inner => sin_a,
            Side::Outer => sin_a * self.outer_stretch,
        };
        self.circle
            .iter()
            .map(|[co, s]| [0, 1, 2].map(|i| axial * n[i] + radial * (co * e1[i] + s * e2[i])))
            .collect()
    }

    fn per_contact(&self, contacts: &[Contact], side: Side) -> PerContact {
        contacts.iter().map(|c| self.generators(c, side)).collect()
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
            .flat_map(|c| self.generators(c, side))
            .collect()
    }

    /// Torque generators `(p_i − o) × f` of all contacts about `origin`.
    pub fn torque_vectors(
        &self,
        contacts: &[Contact],
        origin: [f64; 3],
        side: Side,
    ) -> Vec<[f64; 3]> {
        torques_of(contacts, &self.per_contact(contacts, side), origin)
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
                self.generators(c, side).into_iter().map(move |f| {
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

    /// The five filter questions: force, then torques about each contact
    /// (pyramids built once per side and shared by the five questions).
    pub fn filter_truths(&self, grasp: &Grasp) -> [Truth; 5] {
        let c = &grasp.contacts;
        let inner = self.per_contact(c, Side::Inner);
        let mut outer: Option<PerContact> = None;
        let mut answer = |vectors: &dyn Fn(&PerContact) -> Vec<[f64; 3]>, what: &str| {
            if decide(what, &vectors(&inner)) {
                return Truth::Yes;
            }
            let outer = outer.get_or_insert_with(|| self.per_contact(c, Side::Outer));
            if decide(what, &vectors(outer)) {
                Truth::Band
            } else {
                Truth::No
            }
        };
        let force = answer(&|g: &PerContact| g.concat(), "force");
        let torque = |k: usize| {
            let o = v64(c[k].position);
            move |g: &PerContact| torques_of(c, g, o)
        };
        [
            force,
            answer(&torque(0), "torque 0"),
            answer(&torque(1), "torque 1"),
            answer(&torque(2), "torque 2"),
            answer(&torque(3), "torque 3"),
        ]
    }
}
