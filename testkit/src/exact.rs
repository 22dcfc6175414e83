//! The exact check of a closure witness, in integer arithmetic, written
//! independently of the library's own verifier: every f32 is a dyadic
//! rational `m·2^e`, so cone membership and the signs of the wrench minors
//! are decided with big integers, no rounding anywhere.
//!
//! A witness (seven forces `f_j` at contacts `i_j`) proves force closure
//! when each `f_j` lies in its friction cone (`f·n >= 0` and
//! `(f·n)²(1 + mu²) >= |f|²|n|²`) and the 6×7 matrix `W` of wrenches
//! `w_j = (f_j, p_{i_j} × f_j)` (torques about the world origin) has a
//! strictly positive null vector and rank 6. The null vector of a rank-6
//! `W` is its generalized cross product, `c_j = (−1)^j det(W without
//! column j)`; rank 6 with a positive null vector holds exactly when every
//! `c_j` is non-zero and all have one sign.

use graspspan::{ClosureWitness, Grasp, Vec3};
use num_bigint::BigInt;

/// A dyadic rational `m·2^e`.
#[derive(Clone, Debug)]
struct Dyadic {
    m: BigInt,
    e: i64,
}

impl Dyadic {
    fn of(x: f32) -> Dyadic {
        let bits = x.to_bits();
        let sign = if bits >> 31 == 1 { -1i64 } else { 1 };
        let exponent = ((bits >> 23) & 0xff) as i64;
        let fraction = (bits & 0x7f_ffff) as i64;
        let (m, e) = if exponent == 0 {
            (fraction, -149)
        } else {
            (fraction | 0x80_0000, exponent - 150)
        };
        Dyadic {
            m: BigInt::from(sign * m),
            e,
        }
    }

    fn int(v: i64) -> Dyadic {
        Dyadic {
            m: BigInt::from(v),
            e: 0,
        }
    }

    fn mul(&self, o: &Dyadic) -> Dyadic {
        Dyadic {
            m: &self.m * &o.m,
            e: self.e + o.e,
        }
    }

    fn add(&self, o: &Dyadic) -> Dyadic {
        let e = self.e.min(o.e);
        Dyadic {
            m: (&self.m << (self.e - e) as usize) + (&o.m << (o.e - e) as usize),
            e,
        }
    }

    fn neg(&self) -> Dyadic {
        Dyadic {
            m: -&self.m,
            e: self.e,
        }
    }

    fn sub(&self, o: &Dyadic) -> Dyadic {
        self.add(&o.neg())
    }

    fn sign(&self) -> i32 {
        match self.m.sign() {
            num_bigint::Sign::Minus => -1,
            num_bigint::Sign::NoSign => 0,
            num_bigint::Sign::Plus => 1,
        }
    }
}

fn vec(v: Vec3) -> [Dyadic; 3] {
    [Dyadic::of(v.x), Dyadic::of(v.y), Dyadic::of(v.z)]
}

fn dot(a: &[Dyadic; 3], b: &[Dyadic; 3]) -> Dyadic {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1])).add(&a[2].mul(&b[2]))
}

fn cross(a: &[Dyadic; 3], b: &[Dyadic; 3]) -> [Dyadic; 3] {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}

/// `f` lies in the friction cone of normal `n` and coefficient `mu`,
/// exactly.
pub fn force_in_cone(f: Vec3, n: Vec3, mu: f32) -> bool {
    let (f, n, mu) = (vec(f), vec(n), Dyadic::of(mu));
    let along = dot(&f, &n);
    if along.sign() < 0 {
        return false;
    }
    let widening = Dyadic::int(1).add(&mu.mul(&mu));
    let lhs = along.mul(&along).mul(&widening);
    let rhs = dot(&f, &f).mul(&dot(&n, &n));
    lhs.sub(&rhs).sign() >= 0
}

/// Determinant of a square integer matrix by fraction-free (Bareiss)
/// elimination, exact.
fn determinant(mut a: Vec<Vec<BigInt>>) -> BigInt {
    let n = a.len();
    let mut sign = 1;
    let mut previous = BigInt::from(1);
    for k in 0..n {
        if a[k][k] == BigInt::from(0) {
            match (k + 1..n).find(|&r| a[r][k] != BigInt::from(0)) {
                Some(r) => {
                    a.swap(k, r);
                    sign = -sign;
                }
                None => return BigInt::from(0),
            }
        }
        for i in k + 1..n {
            for j in k + 1..n {
                let v = &a[i][j] * &a[k][k] - &a[i][k] * &a[k][j];
                a[i][j] = v / &previous;
            }
        }
        previous = a[k][k].clone();
    }
    sign * previous
}

/// The independent exact verdict on a witness: true when it proves `grasp`
/// force closure (module docs). A contact index outside the grasp, an
/// extra count above five or a non-positive extra weight is false.
pub fn witness_proves_closure(grasp: &Grasp, witness: &ClosureWitness) -> bool {
    let wrench = |i: usize, f: Vec3| -> Option<[Dyadic; 6]> {
        let c = grasp.contacts.get(i)?;
        if !f.is_finite() || !force_in_cone(f, c.normal, c.mu) {
            return None;
        }
        let (p, fd) = (vec(c.position), vec(f));
        let [t0, t1, t2] = cross(&p, &fd);
        let [f0, f1, f2] = fd;
        Some([f0, f1, f2, t0, t1, t2])
    };
    let mut columns: Vec<[Dyadic; 6]> = Vec::new();
    for (&i, &f) in witness.contacts.iter().zip(witness.forces.iter()) {
        match wrench(i, f) {
            Some(w) => columns.push(w),
            None => return false,
        }
    }
    if witness.extras > witness.extra_forces.len() {
        return false;
    }
    // The extras' weighted sum `g = Σ c_k v_k`.
    let mut g: [Dyadic; 6] = std::array::from_fn(|_| Dyadic::int(0));
    for k in 0..witness.extras {
        let (i, f, c) = (
            witness.extra_contacts[k],
            witness.extra_forces[k],
            witness.extra_weights[k],
        );
        if !(c > 0.0 && c.is_finite()) {
            return false;
        }
        let Some(v) = wrench(i, f) else {
            return false;
        };
        let c = Dyadic::of(c);
        for r in 0..6 {
            g[r] = g[r].add(&c.mul(&v[r]));
        }
    }
    // Each row to integers: one common power of two per row (scaling a row
    // of `[W | g]` by a positive factor changes no solution).
    let mut rows: Vec<Vec<BigInt>> = Vec::new();
    let mut rhs: Vec<BigInt> = Vec::new();
    for r in 0..6 {
        let e = columns
            .iter()
            .map(|c| c[r].e)
            .chain([g[r].e])
            .min()
            .unwrap();
        rows.push(
            columns
                .iter()
                .map(|c| &c[r].m << (c[r].e - e) as usize)
                .collect(),
        );
        rhs.push(-(&g[r].m << (g[r].e - e) as usize));
    }
    positive_solution_exists(&rows, &rhs)
}

/// Does `W λ = b` (6×7, integers) have a solution with every `λ_j > 0`, and
/// `W` rank 6? The solutions are `λ0 + t·c` with `c` the generalized cross
/// product (`c_j = (−1)^j det(W without column j)`, non-zero iff rank 6)
/// and `λ0` the solution with `λ0_{j*} = 0` for one `c_{j*} ≠ 0`
/// (Cramer's rule on the other six columns); the `t` that make every entry
/// positive form an open interval, decided by exact comparisons.
fn positive_solution_exists(rows: &[Vec<BigInt>], b: &[BigInt]) -> bool {
    let zero = BigInt::from(0);
    let without = |skip: usize, replace: Option<(usize, &[BigInt])>| -> BigInt {
        let minor: Vec<Vec<BigInt>> = rows
            .iter()
            .enumerate()
            .map(|(r, row)| {
                let kept: Vec<BigInt> = row
                    .iter()
                    .enumerate()
                    .filter(|&(k, _)| k != skip)
                    .map(|(_, v)| v.clone())
                    .collect();
                match replace {
                    Some((i, column)) => {
                        let mut kept = kept;
                        kept[i] = column[r].clone();
                        kept
                    }
                    None => kept,
                }
            })
            .collect();
        determinant(minor)
    };
    let c: Vec<BigInt> = (0..7)
        .map(|j| {
            let d = without(j, None);
            if j % 2 == 0 {
                d
            } else {
                -d
            }
        })
        .collect();
    let Some(star) = c.iter().position(|x| *x != zero) else {
        return false;
    };
    let d = without(star, None);
    // λ0_i = n[i] / d over the seven indices (n[star] = 0).
    let mut n: Vec<BigInt> = Vec::new();
    let mut slot = 0;
    for j in 0..7 {
        if j == star {
            n.push(zero.clone());
        } else {
            n.push(without(star, Some((slot, b))));
            slot += 1;
        }
    }
    // With d > 0 (negate numerators otherwise), λ = (n + τ c)/d, τ = t·d.
    let n: Vec<BigInt> = if d < zero {
        n.iter().map(|x| -x).collect()
    } else {
        n
    };
    // Bounds on τ as fractions (numerator, positive denominator).
    let mut lower: Option<(BigInt, BigInt)> = None;
    let mut upper: Option<(BigInt, BigInt)> = None;
    for (ni, ci) in n.iter().zip(c.iter()) {
        if *ci == zero {
            if *ni <= zero {
                return false;
            }
        } else if *ci > zero {
            // τ > −n_i / c_i
            let bound = (-ni, ci.clone());
            if lower
                .as_ref()
                .is_none_or(|(a, q)| &bound.0 * q > a * &bound.1)
            {
                lower = Some(bound);
            }
        } else {
            // τ < n_i / |c_i|
            let bound = (ni.clone(), -ci);
            if upper
                .as_ref()
                .is_none_or(|(a, q)| &bound.0 * q < a * &bound.1)
            {
                upper = Some(bound);
            }
        }
    }
    match (lower, upper) {
        (Some((a, p)), Some((b, q))) => a * q < b * p,
        _ => true,
    }
}
