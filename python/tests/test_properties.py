"""Properties of the answers (hypothesis): force closure and the five
positive-span tests are invariant under rigid motions and under reordering
the contacts, and a grasp's answer does not depend on the batch around it.

Invariances are checked on well-conditioned grasps: contacts apart from one
another, and the same verdict with every cone's half-angle shrunk and grown
by 0.02 rad. Spanning is monotone in the cone size, so such a verdict holds
with a margin far above the f32 rounding a rigid motion introduces (the
library is exact outside a band of 1e-3 rad)."""

from __future__ import annotations

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import graspspan

MARGIN = 0.02  # rad of cone half-angle

unit = st.floats(-1.0, 1.0, allow_nan=False)
vector = st.tuples(unit, unit, unit)


@st.composite
def grasps(draw):
    """A grasp on the unit sphere: inward normals tilted at random, mu in
    [0.1, 1.2]; float64 arrays (4, 3), (4, 3), (4,)."""
    p = np.array(draw(st.lists(vector, min_size=4, max_size=4)))
    lengths = np.linalg.norm(p, axis=1)
    assume((lengths > 0.2).all())
    p /= lengths[:, None]
    tilt = np.array(draw(st.lists(vector, min_size=4, max_size=4)))
    n = -p + 0.8 * tilt
    assume((np.linalg.norm(n, axis=1) > 0.2).all())
    mu = np.array(draw(st.lists(st.floats(0.1, 1.2), min_size=4, max_size=4)))
    gaps = np.linalg.norm(p[:, None] - p[None], axis=-1)[np.triu_indices(4, 1)]
    assume((gaps > 0.2).all())
    return p, n, mu


@st.composite
def rigid_motions(draw):
    """A rotation (from a unit quaternion) and a translation."""
    q = np.array(draw(st.tuples(unit, unit, unit, unit)))
    assume(np.linalg.norm(q) > 0.1)
    w, x, y, z = q / np.linalg.norm(q)
    rotation = np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])
    translation = np.array(draw(st.tuples(*[st.floats(-5.0, 5.0)] * 3)))
    return rotation, translation


def shifted(mu, angle):
    return np.tan(np.clip(np.arctan(mu) + angle, 0.0, 1.5))


def robust(function, p, n, mu):
    """`function`'s verdict arrays with cones shrunk and grown by MARGIN, and
    whether they agree (then the verdict at mu is decided with margin)."""
    low = function(p, n, shifted(mu, -MARGIN))
    high = function(p, n, shifted(mu, MARGIN))
    return low, all(np.array_equal(a, b) for a, b in zip(low, high))


def report_verdicts(p, n, mu):
    r = graspspan.filter_report(p, n, mu)
    return r.forces, r.torques


def closure_verdict(p, n, mu):
    return (graspspan.force_closure(p, n, mu).force_closure,)


@settings(max_examples=300, deadline=None)
@given(grasps(), rigid_motions())
def test_rigid_motions_keep_every_verdict(grasp, motion):
    p, n, mu = grasp
    rotation, translation = motion
    moved_p = p @ rotation.T + translation
    moved_n = n @ rotation.T
    for function in (report_verdicts, closure_verdict):
        want, decided = robust(function, p, n, mu)
        if not decided:
            continue
        got = function(moved_p, moved_n, mu)
        assert all(np.array_equal(a, b) for a, b in zip(got, want)), function.__name__
    want_filter = graspspan.filter(p, n, mu)
    if robust(lambda *a: (graspspan.filter(*a),), p, n, mu)[1]:
        assert graspspan.filter(moved_p, moved_n, mu) == want_filter


@settings(max_examples=300, deadline=None)
@given(grasps(), st.permutations(range(4)))
def test_contact_order_does_not_matter(grasp, order):
    p, n, mu = grasp
    order = list(order)
    (forces, torques), decided = robust(report_verdicts, p, n, mu)
    if decided:
        got_forces, got_torques = report_verdicts(p[order], n[order], mu[order])
        assert got_forces == forces
        # The torque test about new contact j is the one about old order[j].
        assert np.array_equal(got_torques, torques[order])
    (closure,), decided = robust(closure_verdict, p, n, mu)
    if decided:
        assert graspspan.force_closure(p[order], n[order], mu[order]).force_closure == closure


@st.composite
def any_grasps(draw):
    """Any valid grasp (no conditioning): positions in [-2, 2], normal
    components of magnitude 0.05 to 1 with either sign, mu in [0, 2]."""
    p = np.array(draw(st.lists(st.floats(-2.0, 2.0), min_size=12, max_size=12)))
    size = np.array(draw(st.lists(st.floats(0.05, 1.0), min_size=12, max_size=12)))
    sign = np.array(draw(st.lists(st.sampled_from([-1.0, 1.0]), min_size=12, max_size=12)))
    mu = np.array(draw(st.lists(st.floats(0.0, 2.0), min_size=4, max_size=4)))
    return p.reshape(4, 3), (size * sign).reshape(4, 3), mu


def test_invariance_checks_meet_decided_grasps_of_both_verdicts():
    """The conditioning above leaves most grasps decided, with both answers:
    the invariance tests cannot pass by skipping everything."""
    rng = np.random.default_rng(3)
    p = rng.normal(size=(400, 4, 3))
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    n = -p + 0.8 * rng.uniform(-1, 1, size=(400, 4, 3))
    mu = rng.uniform(0.1, 1.2, size=(400, 4))
    low = graspspan.force_closure(p, n, shifted(mu, -MARGIN)).force_closure
    high = graspspan.force_closure(p, n, shifted(mu, MARGIN)).force_closure
    decided = low == high
    assert decided.mean() > 0.8
    assert 20 < low[decided].sum() < decided.sum() - 20
    forces = graspspan.filter_report(p, n, mu).forces
    assert 20 < forces.sum() < len(forces) - 20


@settings(max_examples=100, deadline=None)
@given(st.lists(any_grasps(), min_size=1, max_size=12), st.integers(1, 3))
def test_an_answer_does_not_depend_on_the_rest_of_the_batch(batch, threads):
    p = np.stack([g[0] for g in batch])
    n = np.stack([g[1] for g in batch])
    mu = np.stack([g[2] for g in batch])
    together = graspspan.force_closure(p, n, mu, threads=threads)
    report = graspspan.filter_report(p, n, mu, threads=threads)
    for i, (gp, gn, gmu) in enumerate(batch):
        alone = graspspan.force_closure(gp, gn, gmu)
        assert together.force_closure[i] == alone.force_closure
        assert np.array_equal(together.certificate_torque[i], alone.certificate_torque)
        assert np.array_equal(report.torque_certificates[i],
                              graspspan.filter_report(gp, gn, gmu).torque_certificates)
