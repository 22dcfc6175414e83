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


def witness_proves_closure(positions, normals, mu, contacts, forces) -> bool:
    """The exact verdict on a witness for one grasp (float32 arrays (4, 3),
    (4, 3), (4,), (7,) and (7, 3))."""
    columns = []
    for i, f in zip(np.asarray(contacts).tolist(), np.asarray(forces, np.float32)):
        if not 0 <= i < 4 or not np.isfinite(f).all():
            return False
        f = exact(f)
        if not force_in_cone(f, exact(normals[i]), exact(mu[i : i + 1])[0]):
            return False
        columns.append(f + cross(exact(positions[i]), f))
    signs = set()
    for j in range(7):
        minor = [[columns[k][r] for k in range(7) if k != j] for r in range(6)]
        d = determinant(minor)
        signs.add((d > 0) - (d < 0) if j % 2 == 0 else (d < 0) - (d > 0))
    return len(signs) == 1 and 0 not in signs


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
    failed = [
        g
        for g in np.flatnonzero(yes)
        if not witness_proves_closure(
            p[g], n[g], mu[g], answer.witness_contacts[g], answer.witness_forces[g]
        )
    ]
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
