"""The closure witnesses of ``force_closure`` checked in exact rational
arithmetic (``fractions.Fraction``), independently of the library: every
float32 value is a dyadic rational, converted exactly by
``Fraction(float(x))``, so cone membership and the signs of the wrench
minors are decided with no rounding at all.

A witness (seven forces ``f_j`` at contacts ``i_j``) proves force closure
when each ``f_j`` lies in its friction cone (``f·n >= 0`` and
``(f·n)²(1 + mu²) >= |f|²|n|²``, ``n`` the raw normal) and the 6×7 matrix
``W`` of the wrenches ``(f_j, p_{i_j} × f_j)`` (torques about the world
origin) has rank 6 and a strictly positive null vector. The null vector of
a rank-6 ``W`` is ``c_j = (−1)^j det(W without column j)``; both conditions
hold exactly when every ``c_j`` is non-zero and all share one sign.

On the reference set and on random sphere grasps: verdict, force_closure,
certificate and witness fields are consistent (proof fields that do not
belong to the verdict are zero; labels 1 and 0 get FORCE_CLOSURE and
NOT_FORCE_CLOSURE), every witness passes the exact check, and mutated
witnesses get the exact verdict the mutation calls for (a negated force or a
duplicated entry refused, a permutation accepted).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

import graspspan
from conftest import split

V = graspspan.Verdict


def exact(values) -> list:
    """float32 values as exact rationals."""
    return [Fraction(float(x)) for x in np.asarray(values, np.float32).ravel()]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]


def force_in_cone(f, n, mu) -> bool:
    """``f`` in the friction cone of raw normal ``n`` and coefficient
    ``mu``, exactly (all three Fractions or lists of them)."""
    along = dot(f, n)
    return along >= 0 and along * along * (1 + mu * mu) >= dot(f, f) * dot(n, n)


def determinant(rows) -> Fraction:
    """Exact determinant by Gaussian elimination with a non-zero pivot."""
    a = [list(r) for r in rows]
    size = len(a)
    det = Fraction(1)
    for k in range(size):
        pivot = next((r for r in range(k, size) if a[r][k] != 0), None)
        if pivot is None:
            return Fraction(0)
        if pivot != k:
            a[k], a[pivot] = a[pivot], a[k]
            det = -det
        det *= a[k][k]
        for r in range(k + 1, size):
            factor = a[r][k] / a[k][k]
            if factor:
                for c in range(k, size):
                    a[r][c] -= factor * a[k][c]
    return det


def witness_proves_closure(
    positions, normals, mu, contacts, forces, extra_contacts=(), extra_forces=(), extra_weights=()
) -> bool:
    """The exact verdict on a witness for one grasp (float32 arrays (4, 3),
    (4, 3), (4,), (7,) and (7, 3), and the used extras): every force in its
    cone, every extra weight positive, the seven basis wrenches of rank 6
    and ``W λ = −Σ_k c_k v_k`` solvable with every ``λ_j > 0``."""

    def wrench(i, f):
        if not 0 <= i < 4 or not np.isfinite(f).all():
            return None
        f = exact(f)
        if not force_in_cone(f, exact(normals[i]), exact(mu[i : i + 1])[0]):
            return None
        return f + cross(exact(positions[i]), f)

    columns = []
    for i, f in zip(np.asarray(contacts).tolist(), np.asarray(forces, np.float32)):
        w = wrench(i, f)
        if w is None:
            return False
        columns.append(w)
    rhs = [Fraction(0)] * 6
    extras = zip(
        np.asarray(extra_contacts).tolist(),
        np.asarray(extra_forces, np.float32).reshape(-1, 3),
        np.asarray(extra_weights, np.float32).tolist(),
    )
    for i, f, c in extras:
        w = wrench(i, f)
        if w is None or not (np.isfinite(c) and c > 0):
            return False
        rhs = [r - Fraction(c) * x for r, x in zip(rhs, w)]
    return positive_solution_exists(columns, rhs)


def positive_solution_exists(columns, b) -> bool:
    """Has ``W λ = b`` (``W`` the 6×7 matrix of ``columns``) a solution with
    every ``λ_j > 0``, and rank 6? The solutions are ``λ0 + t·c``: ``c`` the
    generalized cross product (``c_j = (−1)^j det(W without column j)``),
    ``λ0`` Cramer's solution with ``λ0_s = 0`` for one ``c_s ≠ 0``."""

    def minor(skip, replace=None):
        kept = [k for k in range(7) if k != skip]
        rows = []
        for r in range(6):
            row = [columns[k][r] for k in kept]
            if replace is not None:
                row[replace] = b[r]
            rows.append(row)
        return determinant(rows)

    c = [minor(j) if j % 2 == 0 else -minor(j) for j in range(7)]
    star = next((j for j in range(7) if c[j] != 0), None)
    if star is None:
        return False
    d = minor(star)
    others = [k for k in range(7) if k != star]
    lam = [Fraction(0)] * 7
    for slot, k in enumerate(others):
        lam[k] = minor(star, slot) / d
    low, high = None, None
    for l, ck in zip(lam, c):
        if ck == 0:
            if l <= 0:
                return False
        elif ck > 0:
            low = -l / ck if low is None else max(low, -l / ck)
        else:
            high = -l / ck if high is None else min(high, -l / ck)
    return low is None or high is None or low < high


def check_answers(p, n, mu, answer, labels=None) -> dict:
    """Asserts the fields of a ``force_closure`` answer on float32 grasps
    ``(N, 4, 3)``, ``(N, 4, 3)``, ``(N, 4)`` consistent and every witness
    exact; returns counts per verdict."""
    count = len(p)
    assert answer.verdict.dtype == np.uint8 and answer.verdict.shape == (count,)
    assert answer.force_closure.dtype == np.bool_
    assert answer.witness_contacts.dtype == np.uint8
    assert answer.witness_contacts.shape == (count, 7)
    assert answer.witness_forces.dtype == np.float32
    assert answer.witness_forces.shape == (count, 7, 3)
    verdict = answer.verdict
    assert set(np.unique(verdict).tolist()) <= {int(v) for v in V}
    assert np.array_equal(answer.force_closure, verdict == V.FORCE_CLOSURE)
    certificate = np.concatenate(
        [answer.certificate_force, answer.certificate_torque, answer.certificate_origin], axis=-1
    )
    has_certificate = (certificate != 0).any(axis=-1)
    has_witness = (answer.witness_contacts != 0).any(axis=-1) | (
        answer.witness_forces != 0
    ).any(axis=(-1, -2))
    yes = verdict == V.FORCE_CLOSURE
    no = verdict == V.NOT_FORCE_CLOSURE
    undecided = verdict == V.UNDECIDED
    assert not has_certificate[yes].any(), "a force-closure answer carries a certificate"
    assert has_witness[yes].all()
    assert not has_witness[no].any(), "a not-force-closure answer carries a witness"
    # A wrench certificate has a non-zero force or torque part.
    assert (
        (answer.certificate_force[no] != 0).any(axis=-1)
        | (answer.certificate_torque[no] != 0).any(axis=-1)
    ).all()
    assert not has_certificate[undecided].any() and not has_witness[undecided].any()
    if labels is not None:
        assert (verdict[labels == 1] == V.FORCE_CLOSURE).all()
        assert (verdict[labels == 0] == V.NOT_FORCE_CLOSURE).all()
    assert answer.witness_extra_count.dtype == np.uint8
    assert answer.witness_extra_count.shape == (count,)
    assert answer.witness_extra_contacts.shape == (count, 5)
    assert answer.witness_extra_forces.shape == (count, 5, 3)
    assert answer.witness_extra_weights.shape == (count, 5)
    assert (answer.witness_extra_count <= 5).all()
    assert not answer.witness_extra_count[~yes].any()

    def proves(g):
        k = int(answer.witness_extra_count[g])
        return witness_proves_closure(
            p[g],
            n[g],
            mu[g],
            answer.witness_contacts[g],
            answer.witness_forces[g],
            answer.witness_extra_contacts[g][:k],
            answer.witness_extra_forces[g][:k],
            answer.witness_extra_weights[g][:k],
        )

    failed = [g for g in np.flatnonzero(yes) if not proves(g)]
    assert not failed, f"witnesses failing the exact check: grasps {failed[:10]}"
    return {"yes": int(yes.sum()), "no": int(no.sum()), "undecided": int(undecided.sum())}


def mutations_get_the_exact_verdict(p, n, mu, answer, rng) -> dict:
    """Mutated witnesses of the force-closure answers: one force negated
    (outside its cone) and one entry duplicated into another (rank below 6)
    must fail the exact check, a permutation of the seven entries must pass
    it. Returns the counts."""
    counts = {"negated": 0, "duplicated": 0, "permuted": 0}
    for g in np.flatnonzero(answer.verdict == V.FORCE_CLOSURE):
        contacts = answer.witness_contacts[g]
        forces = answer.witness_forces[g]
        j, k = rng.choice(7, size=2, replace=False)
        negated = forces.copy()
        negated[j] = -negated[j]
        assert not witness_proves_closure(p[g], n[g], mu[g], contacts, negated), g
        counts["negated"] += 1
        dup_contacts, dup_forces = contacts.copy(), forces.copy()
        dup_contacts[j], dup_forces[j] = contacts[k], forces[k]
        assert not witness_proves_closure(p[g], n[g], mu[g], dup_contacts, dup_forces), g
        counts["duplicated"] += 1
        order = rng.permutation(7)
        assert witness_proves_closure(p[g], n[g], mu[g], contacts[order], forces[order]), g
        counts["permuted"] += 1
    return counts


def test_hand_derived_witness_checks():
    """The exact check on hand-derived cases: n = e_z, mu = 3/4, so
    (3, 0, 4) lies on the cone (16·25/16 = 25 = |f|²), (2.999, 0, 4)
    inside, (3.001, 0, 4) outside; and the determinant of a known matrix."""
    n = [Fraction(0), Fraction(0), Fraction(1)]
    mu = Fraction(3, 4)
    assert force_in_cone(exact([3.0, 0.0, 4.0]), n, mu)
    assert force_in_cone(exact([2.999, 0.0, 4.0]), n, mu)
    assert not force_in_cone(exact([3.001, 0.0, 4.0]), n, mu)
    assert not force_in_cone(exact([0.0, 0.0, -1.0]), n, mu)
    m = [[Fraction(v) for v in row] for row in [[0, 2, 1], [1, 0, 0], [3, 1, 4]]]
    assert determinant(m) == -7
    assert determinant([[Fraction(1), Fraction(2)], [Fraction(2), Fraction(4)]]) == 0


def test_reference_witnesses_are_exact_and_fields_consistent(reference_grasps, reference_labels):
    p, n, mu = (np.ascontiguousarray(a) for a in split(reference_grasps))
    answer = graspspan.force_closure(p, n, mu)
    counts = check_answers(p, n, mu, answer, labels=reference_labels[1][:, 5])
    assert counts["yes"] >= 700 and counts["no"] >= 2000, counts
    mutated = mutations_get_the_exact_verdict(p, n, mu, answer, np.random.default_rng(7))
    print("reference:", counts, mutated)
    assert min(mutated.values()) == counts["yes"], mutated


def random_sphere_grasps(rng, count):
    """Contacts on spheres of random centre and radius, inward normals of
    random length tilted by up to about 30°, mu in [0.05, 0.8]; float32."""
    centre = rng.uniform(-2, 2, (count, 1, 3))
    radius = rng.uniform(0.3, 3.0, (count, 1, 1))
    d = rng.normal(size=(count, 4, 3))
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    tilt = rng.normal(size=(count, 4, 3)) * 0.3
    normals = (-d + tilt) * rng.uniform(0.5, 2.0, (count, 4, 1))
    mu = rng.uniform(0.05, 0.8, (count, 4))
    return (
        (centre + radius * d).astype(np.float32),
        normals.astype(np.float32),
        mu.astype(np.float32),
    )


def test_random_witnesses_are_exact_and_fields_consistent():
    rng = np.random.default_rng(20261215)
    p, n, mu = random_sphere_grasps(rng, 3000)
    answer = graspspan.force_closure(p, n, mu)
    counts = check_answers(p, n, mu, answer)
    assert counts["yes"] >= 300 and counts["no"] >= 300, counts
    mutated = mutations_get_the_exact_verdict(p, n, mu, answer, rng)
    print("random:", counts, mutated)
    assert min(mutated.values()) == counts["yes"], mutated


#: Two frictionless contacts pushing against each other along one line, the
#: other two frictional (float32 bit patterns: position, normal, mu per
#: contact): every simplex of seven wrenches has the origin on a face.
OPPOSED_FRICTIONLESS = [
    [0x40AE091B, 0x40CEB661, 0x40077E87, 0xBEF6FE6A, 0xBF525A4F, 0x3E9B62E9, 0x3F0A472D],
    [0xC0D47FAD, 0xC10CE4C5, 0x40A6EDD2, 0x3EF6FE6A, 0x3F525A4F, 0xBE9B62E9, 0x3EE2A217],
    [0xC0B6A5E9, 0xBFF9B49C, 0xC0D1CE6F, 0x3EC58799, 0x3DE4D9B8, 0x3F6A713A, 0x00000000],
    [0x3FDF0CD8, 0x3E541093, 0x41320F3D, 0xBEC58799, 0xBDE4D9B8, 0xBF6A713A, 0x00000000],
]


def test_opposed_frictionless_contacts_get_a_witness_with_extras():
    """The grasp above is proven force closure with extra witness forces;
    the witness passes the exact check, fails it without its extras or with
    an extra weight negated, and the seven basis forces alone do not
    prove it."""
    g = np.array(OPPOSED_FRICTIONLESS, dtype=np.uint32).view(np.float32)
    p, n, mu = g[None, :, 0:3], g[None, :, 3:6], g[None, :, 6]
    answer = graspspan.force_closure(p, n, mu)
    counts = check_answers(p, n, mu, answer)
    assert counts["yes"] == 1, counts
    k = int(answer.witness_extra_count[0])
    assert 1 <= k <= 5
    basis = (p[0], n[0], mu[0], answer.witness_contacts[0], answer.witness_forces[0])
    extras = (
        answer.witness_extra_contacts[0][:k],
        answer.witness_extra_forces[0][:k],
        answer.witness_extra_weights[0][:k],
    )
    assert witness_proves_closure(*basis, *extras)
    assert not witness_proves_closure(*basis)
    negated = extras[2].copy()
    negated[0] = -negated[0]
    assert not witness_proves_closure(*basis, extras[0], extras[1], negated)
