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
/// force closure (module docs). A contact index outside the grasp is
/// false.
pub fn witness_proves_closure(grasp: &Grasp, witness: &ClosureWitness) -> bool {
    let mut columns: Vec<[Dyadic; 6]> = Vec::new();
    for (&i, &f) in witness.contacts.iter().zip(witness.forces.iter()) {
        let Some(c) = grasp.contacts.get(i) else {
            return false;
        };
        if !f.is_finite() || !force_in_cone(f, c.normal, c.mu) {
            return false;
        }
        let (p, fd) = (vec(c.position), vec(f));
        let t = cross(&p, &fd);
        let [f0, f1, f2] = fd;
        let [t0, t1, t2] = t;
        columns.push([f0, f1, f2, t0, t1, t2]);
    }
    // Each row to integers: one common power of two per row (scaling a row
    // of W by a positive factor scales every minor alike).
    let rows: Vec<Vec<BigInt>> = (0..6)
        .map(|r| {
            let e = columns.iter().map(|c| c[r].e).min().unwrap();
            columns
                .iter()
                .map(|c| &c[r].m << (c[r].e - e) as usize)
                .collect()
        })
        .collect();
    let mut signs = Vec::new();
    for j in 0..7 {
        let minor: Vec<Vec<BigInt>> = rows
            .iter()
            .map(|row| {
                row.iter()
                    .enumerate()
                    .filter(|&(k, _)| k != j)
                    .map(|(_, v)| v.clone())
                    .collect()
            })
            .collect();
        let d = determinant(minor);
        let s = match d.sign() {
            num_bigint::Sign::Minus => -1,
            num_bigint::Sign::NoSign => 0,
            num_bigint::Sign::Plus => 1,
        };
        signs.push(if j % 2 == 0 { s } else { -s });
    }
    signs.iter().all(|&s| s == signs[0]) && signs[0] != 0
}
