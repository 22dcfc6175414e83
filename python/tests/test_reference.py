"""The bindings against the reference set: bit for bit equal to the Rust
library called directly, and consistent with the set's independent labels
(LP on polyhedral cones bracketing each circular cone by 1e-3 rad)."""

from __future__ import annotations

import numpy as np
import pytest

import graspspan
from conftest import split

YES, NO = 1, 0


def bits(a: np.ndarray) -> np.ndarray:
    assert a.dtype == np.float32
    return a.view(np.uint32)


def test_inputs_are_parsed_as_rust_parses_them(reference_grasps, rust_reference):
    assert np.array_equal(
        bits(reference_grasps.reshape(-1, 28)), rust_reference.input_bits
    )


# The same values in the layouts the bindings read differently: strided views
# into the (N, 4, 7) rows (copied), contiguous float32 (read in place) and
# contiguous float64 (rounded to float32 when read).
LAYOUTS = {
    "views": lambda g: split(g),
    "contiguous-f32": lambda g: tuple(np.ascontiguousarray(a) for a in split(g)),
    "contiguous-f64": lambda g: tuple(a.astype(np.float64) for a in split(g)),
}


@pytest.fixture(params=sorted(LAYOUTS))
def reference_inputs(request, reference_grasps):
    return LAYOUTS[request.param](reference_grasps)


def test_filter_equals_rust(reference_inputs, rust_reference):
    assert all(e is None for e in rust_reference.error)
    got = graspspan.filter(*reference_inputs)
    assert got.dtype == np.bool_ and got.shape == (len(rust_reference.filter),)
    assert np.array_equal(got, rust_reference.filter)


def test_filter_report_equals_rust_bit_for_bit(reference_inputs, rust_reference):
    r = graspspan.filter_report(*reference_inputs)
    assert np.array_equal(r.forces, rust_reference.forces)
    assert np.array_equal(r.torques, rust_reference.torques)
    assert np.array_equal(bits(r.force_certificate), rust_reference.force_certificate)
    assert np.array_equal(bits(r.torque_certificates), rust_reference.torque_certificates)
    assert np.array_equal(r.passes, rust_reference.filter)


def test_force_closure_equals_rust_bit_for_bit(reference_inputs, rust_reference):
    c = graspspan.force_closure(*reference_inputs)
    assert np.array_equal(c.force_closure, rust_reference.force_closure)
    assert np.array_equal(bits(c.certificate_force), rust_reference.certificate_force)
    assert np.array_equal(bits(c.certificate_torque), rust_reference.certificate_torque)
    assert np.array_equal(bits(c.certificate_origin), rust_reference.certificate_origin)


def test_baseline_equals_rust(reference_inputs, rust_reference):
    got = graspspan.force_closure_gjk(*reference_inputs, 32)
    assert np.array_equal(got, rust_reference.gjk32)


def test_both_sides_actually_vary(rust_reference):
    # The comparisons above are only worth something if the answers mix
    # verdicts and the certificates are not all zero.
    for verdict in (rust_reference.filter, rust_reference.force_closure, rust_reference.gjk32):
        assert 0 < verdict.sum() < len(verdict)
    assert (rust_reference.torque_certificates != 0).any()
    assert (rust_reference.certificate_torque != 0).any()


@pytest.mark.parametrize("threads", [1, 2, 3])
def test_reference_answers_for_any_thread_count(reference_grasps, rust_reference, threads):
    p, n, mu = split(reference_grasps)
    assert np.array_equal(graspspan.filter(p, n, mu, threads=threads), rust_reference.filter)
    c = graspspan.force_closure(p, n, mu, threads=threads)
    assert np.array_equal(c.force_closure, rust_reference.force_closure)
    assert np.array_equal(bits(c.certificate_torque), rust_reference.certificate_torque)


# --- independent ground truth: the labels --------------------------------


def test_filter_report_agrees_with_every_decided_label(reference_grasps, reference_labels):
    families, labels = reference_labels
    r = graspspan.filter_report(*split(reference_grasps))
    verdicts = np.column_stack([r.forces, r.torques])
    for test, name in enumerate(["forces", "t0", "t1", "t2", "t3"]):
        label = labels[:, test]
        wrong = ((label == YES) & ~verdicts[:, test]) | ((label == NO) & verdicts[:, test])
        assert not wrong.any(), (name, np.flatnonzero(wrong)[:10], families[wrong][:10])
    # Each decided test takes both values somewhere: the check can fail.
    for test in range(5):
        assert (labels[:, test] == YES).any() and (labels[:, test] == NO).any()


def test_filter_never_rejects_a_force_closure_grasp(reference_grasps, reference_labels):
    _, labels = reference_labels
    passes = graspspan.filter(*split(reference_grasps))
    closure = labels[:, 5]
    assert (closure == YES).sum() > 100
    assert passes[closure == YES].all()
    # A grasp one of whose five tests is decided "no" is rejected.
    assert not passes[(labels[:, :5] == NO).any(axis=1)].any()


def test_force_closure_agrees_with_every_decided_label(reference_grasps, reference_labels):
    families, labels = reference_labels
    c = graspspan.force_closure(*split(reference_grasps))
    closure = labels[:, 5]
    wrong = ((closure == YES) & ~c.force_closure) | ((closure == NO) & c.force_closure)
    assert not wrong.any(), (np.flatnonzero(wrong)[:10], families[wrong][:10])
    assert (closure == NO).sum() > 100


def test_baseline_yes_implies_force_closure(reference_grasps, reference_labels):
    _, labels = reference_labels
    gjk = graspspan.force_closure_gjk(*split(reference_grasps))
    closure = labels[:, 5]
    assert gjk.any()
    assert not gjk[closure == NO].any()


def test_certificates_are_zero_exactly_where_tests_span(reference_grasps):
    r = graspspan.filter_report(*split(reference_grasps))
    assert np.array_equal(r.forces, ~r.force_certificate.any(axis=-1))
    assert np.array_equal(r.torques, ~r.torque_certificates.any(axis=-1))
    c = graspspan.force_closure(*split(reference_grasps))
    nonzero = c.certificate_force.any(axis=-1) | c.certificate_torque.any(axis=-1)
    assert np.array_equal(c.force_closure, ~nonzero)


def test_certificates_separate_the_cones(reference_grasps):
    """An independent f64 check of each force certificate v: every contact's
    cone lies in the half-space v·f >= 0, i.e. n̂·v >= sin(atan mu)·|v| ... up
    to the library's published slack of 1e-5 (|v| = 1)."""
    p, n, mu = (a.astype(np.float64) for a in split(reference_grasps))
    r = graspspan.filter_report(p, n, mu)
    rejected = ~r.forces
    v = r.force_certificate[rejected].astype(np.float64)
    nh = n[rejected] / np.linalg.norm(n[rejected], axis=-1, keepdims=True)
    sin_half = mu[rejected] / np.sqrt(1 + mu[rejected] ** 2)
    cos_half = 1 / np.sqrt(1 + mu[rejected] ** 2)
    # Lowest v·f over unit f of the cone: cos(angle(v, n̂) + half-angle).
    along = np.einsum("gk,gck->gc", v, nh)
    across = np.sqrt(np.maximum(0.0, 1 - along**2))
    lowest = along * cos_half - across * sin_half
    assert rejected.sum() > 100
    assert (lowest >= -1e-5).all(), lowest.min()


# --- bad input ------------------------------------------------------------


@pytest.mark.parametrize(
    "function",
    [graspspan.filter, graspspan.filter_report, graspspan.force_closure, graspspan.force_closure_gjk],
)
@pytest.mark.parametrize("threads", [1, 2])
def test_every_bad_grasp_is_refused_naming_grasp_and_contact(
    function, threads, reference_grasps, bad_grasps, rust_bad
):
    good = reference_grasps[:50]
    assert len(bad_grasps) == 92 and all(e is not None for e in rust_bad.error)
    for k, (bad, (reason, contact)) in enumerate(zip(bad_grasps, rust_bad.error)):
        at = (7 * k) % len(good)
        batch = good.copy()
        batch[at] = bad
        with pytest.raises(graspspan.InvalidGraspError) as caught:
            function(*split(batch), threads=threads)
        e = caught.value
        assert isinstance(e, ValueError)
        assert (e.grasp, e.contact, e.reason) == ((at,), contact, reason), (k, str(e))
        assert str(e).startswith(f"grasp {at}, contact {contact}: ")


def test_wrench_certificates_hold_in_float64(reference_grasps):
    """Each "not force closure" certificate (force a, torque b about o),
    re-checked in f64 independently of the library: with
    g_i = a + b × (p_i − o), every force of contact i's cone has g_i·f >= 0,
    i.e. g_i·n̂_i >= |g_i| sin(atan mu_i), up to the published slack
    1e-5·(|a| + |b|·|p_i − o|)."""
    p, n, mu = (a.astype(np.float64) for a in split(reference_grasps))
    c = graspspan.force_closure(p, n, mu)
    rejected = ~c.force_closure
    a = c.certificate_force[rejected].astype(np.float64)
    b = c.certificate_torque[rejected].astype(np.float64)
    o = c.certificate_origin[rejected].astype(np.float64)
    lever = p[rejected] - o[:, None, :]
    g = a[:, None, :] + np.cross(b[:, None, :], lever)
    n_hat = n[rejected] / np.linalg.norm(n[rejected], axis=-1, keepdims=True)
    sin_half = mu[rejected] / np.sqrt(1 + mu[rejected] ** 2)
    slack = 1e-5 * (np.linalg.norm(a, axis=-1)[:, None]
                    + np.linalg.norm(b, axis=-1)[:, None] * np.linalg.norm(lever, axis=-1))
    holds = np.einsum("gck,gck->gc", g, n_hat) >= np.linalg.norm(g, axis=-1) * sin_half - slack
    # Some certificates come from the complete test proper (force and torque
    # parts), not only from the filter's rejections.
    assert rejected.sum() > 100 and (np.abs(a).max(axis=-1) * np.abs(b).max(axis=-1) > 0).any()
    assert holds.all(), np.flatnonzero(~holds.all(axis=1))[:10]
