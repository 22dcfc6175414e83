//! A small dense simplex (phase 1 only) deciding positive spanning of a finite
//! vector set in R^D, independent of the paper's construction.
//!
//! `W` (columns `w_j`) positively spans R^D iff `rank W = D` and `W l = 0` for
//! some `l >= 1` (componentwise). With `l = 1 + y`, the second condition is
//! the feasibility of `W y = −W 1, y >= 0`, decided by phase 1 of the simplex
//! method with one artificial variable per row. Every vector is normalised
//! first (positive scaling changes no positive hull), so the tolerances are
//! relative.

/// Pivot-element tolerance.
const PIVOT_TOL: f64 = 1e-11;
/// Reduced-cost tolerance (entering column must improve by more than this).
const COST_TOL: f64 = 1e-11;
/// Relative tolerance on the final phase-1 objective and on rank.
pub const RANK_TOL: f64 = 1e-9;

/// Unit copies of the non-zero vectors (zero vectors never help spanning).
pub fn normalized<const D: usize>(w: &[[f64; D]]) -> Vec<[f64; D]> {
    w.iter()
        .filter_map(|v| {
            let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            (n > 0.0 && n.is_finite()).then(|| v.map(|x| x / n))
        })
        .collect()
}

/// Numerical rank of unit vectors by Gram–Schmidt with column pivoting:
/// a direction counts when its residual exceeds [`RANK_TOL`].
pub fn rank<const D: usize>(unit: &[[f64; D]]) -> usize {
    let mut res: Vec<[f64; D]> = unit.to_vec();
    for r in 0..D {
        let best = res
            .iter()
            .enumerate()
            .map(|(i, v)| (i, dot(v, v)))
            .max_by(|a, b| a.1.total_cmp(&b.1));
        let Some((i, n2)) = best else { return r };
        if n2.sqrt() <= RANK_TOL {
            return r;
        }
        let q = res[i].map(|x| x / n2.sqrt());
        for v in res.iter_mut() {
            let c = dot(v, &q);
            for k in 0..D {
                v[k] -= c * q[k];
            }
        }
    }
    D
}

fn dot<const D: usize>(a: &[f64; D], b: &[f64; D]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Is `W l = 0` feasible with `l >= 1`? `None` if the iteration cap is hit.
pub fn strictly_positive_null_combination<const D: usize>(unit: &[[f64; D]]) -> Option<bool> {
    let n = unit.len();
    if n == 0 {
        return Some(false);
    }
    let cols = n + D + 1; // y, artificials, rhs
    let rhs = n + D;
    let mut t = vec![0.0f64; (D + 1) * cols];
    let mut basis: Vec<usize> = (n..n + D).collect();
    let mut max_b = 0.0f64;
    for i in 0..D {
        let b: f64 = -unit.iter().map(|w| w[i]).sum::<f64>();
        let s = if b < 0.0 { -1.0 } else { 1.0 };
        for (j, w) in unit.iter().enumerate() {
            t[i * cols + j] = s * w[i];
        }
        t[i * cols + n + i] = 1.0;
        t[i * cols + rhs] = s * b;
        max_b = max_b.max((s * b).abs());
    }
    // Objective row (phase 1: minimise the sum of artificials), in reduced
    // costs: r_j = −Σ_i T_ij for structural columns; rhs holds −objective.
    let obj = D * cols;
    for j in 0..n {
        t[obj + j] = -(0..D).map(|i| t[i * cols + j]).sum::<f64>();
    }
    t[obj + rhs] = -(0..D).map(|i| t[i * cols + rhs]).sum::<f64>();

    let cap = 50 * (n + D) + 1000;
    let mut degenerate_run = 0usize;
    for _ in 0..cap {
        // Dantzig's rule, switching to Bland's rule after degenerate pivots
        // (which guarantees termination).
        let bland = degenerate_run > 2 * D;
        let mut enter = None;
        let mut best = -COST_TOL;
        for j in 0..n + D {
            let r = t[obj + j];
            if r < best {
                enter = Some(j);
                if bland {
                    break;
                }
                best = r;
            }
        }
        let Some(q) = enter else {
            let objective = -t[obj + rhs];
            return Some(objective <= RANK_TOL * (1.0 + max_b));
        };
        let mut leave: Option<(usize, f64)> = None;
        for i in 0..D {
            let a = t[i * cols + q];
            if a > PIVOT_TOL {
                let ratio = t[i * cols + rhs].max(0.0) / a;
                let better = match leave {
                    None => true,
                    Some((l, r)) => {
                        ratio < r - 1e-15 || (ratio <= r + 1e-15 && basis[i] < basis[l])
                    }
                };
                if better {
                    leave = Some((i, ratio));
                }
            }
        }
        // Phase 1 is bounded below by 0; an unbounded ray means the reduced
        // cost was noise: stop and read the objective.
        let Some((p, ratio)) = leave else {
            let objective = -t[obj + rhs];
            return Some(objective <= RANK_TOL * (1.0 + max_b));
        };
        degenerate_run = if ratio <= 1e-15 {
            degenerate_run + 1
        } else {
            0
        };
        pivot(&mut t, cols, D + 1, p, q);
        basis[p] = q;
    }
    None
}

fn pivot(t: &mut [f64], cols: usize, rows: usize, p: usize, q: usize) {
    let inv = 1.0 / t[p * cols + q];
    for j in 0..cols {
        t[p * cols + j] *= inv;
    }
    t[p * cols + q] = 1.0;
    for i in 0..rows {
        if i == p {
            continue;
        }
        let f = t[i * cols + q];
        if f != 0.0 {
            for j in 0..cols {
                t[i * cols + j] -= f * t[p * cols + j];
            }
            t[i * cols + q] = 0.0;
        }
    }
}

/// Does the finite set `w` positively span R^D? `None` if the LP did not
/// finish within its iteration cap.
pub fn positively_spans<const D: usize>(w: &[[f64; D]]) -> Option<bool> {
    let unit = normalized(w);
    if rank(&unit) < D {
        return Some(false);
    }
    strictly_positive_null_combination(&unit)
}
