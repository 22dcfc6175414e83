//! The magnitude band: does a certificate exist that separates every *true*
//! (circular) cone up to a relative slack `σ`, with exact arithmetic?
//!
//! A certificate `d` with relative slack `σ` (the published check,
//! `|g_i| sin θ_i − g_i·n̂_i <= σ·S_i(d)`, see `check.rs`) proves "does not
//! span" only for a grasp moved by about `σ` (a torque certificate that is
//! off by `σ|v||r|` separates the sets of contacts moved by `σ|r|`). So a
//! "no" answer is excused where the exact answer is "spans" but such a
//! certificate exists: the grasp is within the magnitude band `σ` of the
//! boundary, although outside the 1e-3 rad angle band of `oracle.rs`.
//!
//! The search is independent of the kernel: for each of the `2D` faces of
//! the cube `|d|_inf = 1`, Kelley's cutting-plane method maximises the
//! weighted margin `t` subject to `w_i·f·g_i(d) >= t` for cuts `f` on the
//! boundary of the true cones (first the 16 generators of each inscribed
//! pyramid, then at each step the worst point `f = cos θ n̂ − sin θ ĝ_⊥` of
//! every cone for the current `d`), each LP solved by a small dense simplex
//! ([`max_margin`]), then a compass search on the exact violation from
//! the best directions; the torque question also tries the levers'
//! directions (where one torque set vanishes). The weight `w_i = cos θ_i / ρ_i` (with `ρ_i` the
//! nominal scale of contact `i`: 1, `|r_i|`, `1 + |r_i|`) makes the cut
//! margin a first-order copy of the published check's margin. Every
//! candidate is then checked against the published condition on the true
//! cones in f64 (`check::*_violation`): "found" is a proof, the LP only
//! supplies directions. The LP value is an upper bound of the true optimum
//! (a relaxation), which settles "none exists" when it is below
//! `−2√D·σ` on every face (the first-order relation between the two margins
//! leaves a factor of at most `√D` from `|d|`; the 2 covers second order).

use crate::check::{force_violation, torque_violation, wrench_violation};
use crate::oracle::{cross3, dot3, norm3, sub3, unit3, v64};
use graspspan::{Contact, Grasp};

/// What the search found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Magnitude {
    /// A direction whose exact relative violation is at most `σ` (the value
    /// is that violation).
    Within(f64),
    /// The LP bound proves no such direction exists.
    Outside,
    /// Neither (the cutting planes did not settle it).
    Undecided,
}

/// One contact as the search sees it: `g = M d`, unit axis, `sin θ`,
/// `cos θ`, and the weight from its nominal scale (`a` for a direction
/// `d[..split]` alone, `a + b` when `d[split..]` adds a second part scaled
/// by `b`).
struct Row<const D: usize> {
    m: [[f64; D]; 3],
    axis: [f64; 3],
    sin: f64,
    cos: f64,
    weight: f64,
}

impl<const D: usize> Row<D> {
    fn new(c: &Contact, m: [[f64; D]; 3], split: usize, a: f64, b: f64) -> Row<D> {
        let mu = c.mu as f64;
        let (sin, cos) = (mu / (1.0 + mu * mu).sqrt(), 1.0 / (1.0 + mu * mu).sqrt());
        let nominal = if split == D { a } else { a + b };
        Row {
            m,
            axis: unit3(v64(c.normal)),
            sin,
            cos,
            weight: cos / nominal,
        }
    }

    fn g(&self, d: &[f64; D]) -> [f64; 3] {
        self.m
            .map(|row| row.iter().zip(d).map(|(x, y)| x * y).sum())
    }

    /// The boundary point of the cone with the least `f·g` (or the axis
    /// side when `g` has no tangential part).
    fn worst_force(&self, g: [f64; 3]) -> [f64; 3] {
        let along = dot3(g, self.axis);
        let tangential = sub3(g, self.axis.map(|x| x * along));
        let t = norm3(tangential);
        if t <= 1e-300 {
            let (e1, _) = any_orthogonal(self.axis);
            return [0, 1, 2].map(|k| self.cos * self.axis[k] + self.sin * e1[k]);
        }
        [0, 1, 2].map(|k| self.cos * self.axis[k] - self.sin * tangential[k] / t)
    }

    /// The cut `w·f·M d >= t` as a coefficient vector on `d`.
    fn cut(&self, f: [f64; 3]) -> [f64; D] {
        let mut a = [0.0; D];
        for (k, row) in self.m.iter().enumerate() {
            for (j, x) in row.iter().enumerate() {
                a[j] += self.weight * f[k] * x;
            }
        }
        a
    }

    /// The inscribed pyramid's generators (boundary points of the cone).
    fn generators(&self, count: usize) -> Vec<[f64; 3]> {
        let (e1, e2) = any_orthogonal(self.axis);
        (0..count)
            .map(|k| {
                let (s, c) = (std::f64::consts::TAU * k as f64 / count as f64).sin_cos();
                [0, 1, 2].map(|i| self.cos * self.axis[i] + self.sin * (c * e1[i] + s * e2[i]))
            })
            .collect()
    }
}

fn any_orthogonal(n: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let helper = if n[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = unit3(cross3(n, helper));
    (e1, cross3(n, e1))
}

/// `g = d × r` as a matrix on `d`.
fn cross_matrix(r: [f64; 3]) -> [[f64; 3]; 3] {
    [[0.0, r[2], -r[1]], [-r[2], 0.0, r[0]], [r[1], -r[0], 0.0]]
}

/// Maximises `t` over `d` with `d[k] = sign`, `|d[l]| <= 1`, subject to
/// `a_j·d >= t` for every cut `a_j`, by the primal simplex on
/// `y = d + 1 ∈ [0, 2]`, `τ = t + T0 >= 0` (all constraints `<=` with a
/// non-negative right-hand side, so the slack basis is feasible; Bland's
/// rule, so it terminates). Returns `(d, t)`.
pub fn max_margin<const D: usize>(cuts: &[[f64; D]], k: usize, sign: f64) -> ([f64; D], f64) {
    let free: Vec<usize> = (0..D).filter(|&l| l != k).collect();
    let nv = free.len() + 1; // y's, then τ
    let m = cuts.len() + free.len();
    let cols = nv + m + 1;
    let rhs = cols - 1;
    let t0 = 1.0
        + cuts
            .iter()
            .map(|a| a.iter().map(|x| x.abs()).sum::<f64>())
            .fold(0.0, f64::max);
    let mut t = vec![0.0f64; (m + 1) * cols];
    for (i, a) in cuts.iter().enumerate() {
        // τ − Σ a_l y_l <= T0 + a_k·sign − Σ a_l.
        for (j, &l) in free.iter().enumerate() {
            t[i * cols + j] = -a[l];
        }
        t[i * cols + nv - 1] = 1.0;
        t[i * cols + rhs] = t0 + a[k] * sign - free.iter().map(|&l| a[l]).sum::<f64>();
    }
    for (j, _) in free.iter().enumerate() {
        let i = cuts.len() + j;
        t[i * cols + j] = 1.0;
        t[i * cols + rhs] = 2.0;
    }
    for i in 0..m {
        t[i * cols + nv + i] = 1.0;
    }
    let obj = m * cols;
    t[obj + nv - 1] = -1.0; // reduced cost of τ (maximise)
    let mut basis: Vec<usize> = (nv..nv + m).collect();
    for _ in 0..100_000 {
        let Some(q) = (0..nv + m).find(|&j| t[obj + j] < -1e-13) else {
            break;
        };
        let mut leave: Option<(usize, f64)> = None;
        for i in 0..m {
            let a = t[i * cols + q];
            if a > 1e-13 {
                let ratio = t[i * cols + rhs].max(0.0) / a;
                let better = match leave {
                    None => true,
                    Some((l, r)) => ratio < r || (ratio == r && basis[i] < basis[l]),
                };
                if better {
                    leave = Some((i, ratio));
                }
            }
        }
        let Some((p, _)) = leave else { break };
        let inv = 1.0 / t[p * cols + q];
        for j in 0..cols {
            t[p * cols + j] *= inv;
        }
        for i in 0..=m {
            if i != p {
                let f = t[i * cols + q];
                if f != 0.0 {
                    for j in 0..cols {
                        t[i * cols + j] -= f * t[p * cols + j];
                    }
                }
            }
        }
        basis[p] = q;
    }
    let mut x = vec![0.0; nv];
    for (i, &b) in basis.iter().enumerate() {
        if b < nv {
            x[b] = t[i * cols + rhs];
        }
    }
    let mut d = [0.0; D];
    d[k] = sign;
    for (j, &l) in free.iter().enumerate() {
        d[l] = (x[j] - 1.0).clamp(-1.0, 1.0);
    }
    (d, x[nv - 1] - t0)
}

/// Cutting planes on every cube face; `violation` is the exact published
/// check's relative violation of a direction.
fn search<const D: usize>(
    rows: &[Row<D>],
    seeds: &[[f64; D]],
    sigma: f64,
    violation: impl Fn(&[f64; D]) -> Option<f64>,
) -> Magnitude {
    let mut all_outside = true;
    // Every direction the cutting planes proposed (and the seeds), for
    // the local refinement after them.
    let mut proposed: Vec<([f64; D], f64)> = Vec::new();
    for seed in seeds {
        if let Some(v) = violation(seed) {
            if v <= sigma {
                return Magnitude::Within(v);
            }
            proposed.push((*seed, v));
        }
    }
    for k in 0..D {
        for sign in [1.0, -1.0] {
            let mut cuts: Vec<[f64; D]> = rows
                .iter()
                .flat_map(|r| r.generators(16).into_iter().map(|f| r.cut(f)))
                .collect();
            let mut outside = false;
            for _ in 0..40 {
                let (d, t) = max_margin(&cuts, k, sign);
                if let Some(v) = violation(&d) {
                    if v <= sigma {
                        return Magnitude::Within(v);
                    }
                    proposed.push((d, v));
                }
                if t < -2.0 * (D as f64).sqrt() * sigma {
                    outside = true;
                    break;
                }
                let before = cuts.len();
                for r in rows {
                    let g = r.g(&d);
                    let f = r.worst_force(g);
                    let cut = r.cut(f);
                    let value: f64 = cut.iter().zip(&d).map(|(a, x)| a * x).sum();
                    if value < t - 1e-15 {
                        cuts.push(cut);
                    }
                }
                if cuts.len() == before {
                    break;
                }
            }
            all_outside &= outside;
        }
    }
    if all_outside {
        return Magnitude::Outside;
    }
    // The cutting planes optimise a first-order copy of the violation; a
    // pattern search on the exact violation itself, from their eight best
    // directions, settles what second-order terms left just above σ.
    proposed.sort_by(|a, b| a.1.total_cmp(&b.1));
    for &(d, v) in proposed.iter().take(8) {
        if let Some(w) = refine(d, v, &violation).filter(|&w| w <= sigma) {
            return Magnitude::Within(w);
        }
    }
    Magnitude::Undecided
}

/// Compass search on the exact violation: each coordinate moved by ±step,
/// a move kept when it lowers the violation, the step halved when none
/// does; at most 60 halvings and 8,000 evaluations. Returns the lowest
/// violation found (each one computed by the exact published check).
fn refine<const D: usize>(
    mut d: [f64; D],
    mut v: f64,
    violation: &impl Fn(&[f64; D]) -> Option<f64>,
) -> Option<f64> {
    let mut step = 1e-2 * d.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut evaluations = 0;
    for _ in 0..60 {
        let mut moved = false;
        for i in 0..D {
            for delta in [step, -step] {
                let mut trial = d;
                trial[i] += delta;
                evaluations += 1;
                if let Some(w) = violation(&trial).filter(|&w| w < v) {
                    d = trial;
                    v = w;
                    moved = true;
                }
            }
        }
        if evaluations > 8_000 {
            break;
        }
        if !moved {
            step *= 0.5;
        }
    }
    Some(v)
}

/// Force question: `g_i = d`, scale `|d|`.
pub fn force_magnitude(contacts: &[Contact], sigma: f64) -> Magnitude {
    let id = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let rows: Vec<Row<3>> = contacts
        .iter()
        .map(|c| Row::new(c, id, 3, 1.0, 0.0))
        .collect();
    search(&rows, &[], sigma, |d| force_violation(contacts, *d))
}

/// Torque question about `origin`: `g_i = d × r_i`, scale `|d||r_i|`.
pub fn torque_magnitude(contacts: &[Contact], origin: [f64; 3], sigma: f64) -> Magnitude {
    let rows: Vec<Row<3>> = contacts
        .iter()
        .filter_map(|c| {
            let r = sub3(v64(c.position), origin);
            let l = norm3(r);
            // A contact at the origin has the torque set {0}: no condition.
            (l > 0.0).then(|| Row::new(c, cross_matrix(r), 3, l, 0.0))
        })
        .collect();
    // Seeds: the levers' directions. Along `±r_j` contact j's torque set
    // vanishes and, for nearly collinear contacts, every other one nearly
    // does: the slack-limited certificates sit there, on a ridge of the
    // violation that neither the first-order cuts nor the local moves
    // climb onto from afar.
    let seeds: Vec<[f64; 3]> = contacts
        .iter()
        .map(|c| sub3(v64(c.position), origin))
        .filter(|r| norm3(*r) > 0.0)
        .flat_map(|r| {
            let u = unit3(r);
            [u, u.map(|x| -x)]
        })
        .collect();
    search(&rows, &seeds, sigma, |d| {
        torque_violation(contacts, origin, *d)
    })
}

/// Wrench question about the centroid `c` (levers `r_i = p_i − c` divided by
/// the largest, `L`): `g_i = d_f + d_τ × r_i/L`, scale
/// `|d_f| + |d_τ||r_i|/L`; the certificate is `(d_f, d_τ/L)` about `c`.
pub fn wrench_magnitude(grasp: &Grasp, sigma: f64) -> Magnitude {
    let cs = &grasp.contacts;
    let ps: Vec<[f64; 3]> = cs.iter().map(|c| v64(c.position)).collect();
    let centroid = [0, 1, 2].map(|i| ps.iter().map(|p| p[i]).sum::<f64>() / 4.0);
    let l = ps
        .iter()
        .map(|p| norm3(sub3(*p, centroid)))
        .fold(0.0f64, f64::max);
    let l = if l > 0.0 { l } else { 1.0 };
    let rows: Vec<Row<6>> = cs
        .iter()
        .zip(&ps)
        .map(|(c, p)| {
            let r = sub3(*p, centroid).map(|x| x / l);
            let x = cross_matrix(r);
            let m = [0, 1, 2].map(|i| {
                let mut row = [0.0; 6];
                row[i] = 1.0;
                row[3..].copy_from_slice(&x[i]);
                row
            });
            Row::new(c, m, 3, 1.0, norm3(r))
        })
        .collect();
    search(&rows, &[], sigma, |d| {
        let f = [d[0], d[1], d[2]];
        let t = [d[3] / l, d[4] / l, d[5] / l];
        wrench_violation(cs, centroid, f, t)
    })
}

/// Closure question: a wrench certificate about the centroid, or a filter
/// certificate (force, or torques about a contact: wrench certificates with
/// zero torque or zero force about other origins, whose slack is measured
/// differently). `Outside` here only covers certificates about the centroid
/// (the slack of the published wrench check depends on the origin).
pub fn closure_magnitude(grasp: &Grasp, sigma: f64) -> Magnitude {
    let cs = &grasp.contacts;
    let mut answers = vec![force_magnitude(cs, sigma)];
    answers.extend(
        cs.iter()
            .map(|c| torque_magnitude(cs, v64(c.position), sigma)),
    );
    answers.push(wrench_magnitude(grasp, sigma));
    if let Some(w) = answers.iter().find(|a| matches!(a, Magnitude::Within(_))) {
        return *w;
    }
    // "Outside" needs every construction to be out; the wrench search
    // covers every certificate about the centroid, the others are shortcuts.
    match answers.last() {
        Some(Magnitude::Outside) => Magnitude::Outside,
        _ => Magnitude::Undecided,
    }
}
