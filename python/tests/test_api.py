"""Shapes, broadcasting, dtypes, threads, errors and the version of the
Python API. Expected values come from hand-built grasps (a regular
tetrahedron pressed toward its centre is force closure for mu = 0.5 and not
for mu = 0; parallel normals cannot span the forces) and from the same call
on the fully expanded, contiguous float32 batch."""

from __future__ import annotations

import re
import sys
from importlib import metadata

import numpy as np
import pytest

import graspspan
from conftest import REPO, split

TETRA = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], np.float32)
UP = np.tile(np.array([0, 0, 1], np.float32), (4, 1))


def expanded(positions, normals, mu):
    """The batch broadcast by NumPy and copied to contiguous float32."""
    positions, normals, mu = (np.asarray(a, np.float32) for a in (positions, normals, mu))
    batch = np.broadcast_shapes(positions.shape[:-2], normals.shape[:-2], mu.shape[:-1])
    return (
        np.ascontiguousarray(np.broadcast_to(positions, batch + (4, 3))),
        np.ascontiguousarray(np.broadcast_to(normals, batch + (4, 3))),
        np.ascontiguousarray(np.broadcast_to(mu, batch + (4,))),
    )


def random_batch(n, seed=1, dtype=np.float32):
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(n, 4, 3))
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    normals = -p + 0.3 * rng.normal(size=(n, 4, 3))
    mu = rng.uniform(0.05, 0.9, size=(n, 4))
    return p.astype(dtype), normals.astype(dtype), mu.astype(dtype)


# --- hand-derived answers ----------------------------------------------------


def test_hand_built_grasps():
    assert graspspan.filter(TETRA, -TETRA, 0.5).item() is True
    assert graspspan.force_closure(TETRA, -TETRA, 0.5).force_closure.item() is True
    assert graspspan.force_closure_gjk(TETRA, -TETRA, 0.5).item() is True
    frictionless = graspspan.force_closure(TETRA, -TETRA, 0.0)
    assert frictionless.force_closure.item() is False
    assert np.abs(frictionless.certificate_torque).max() > 0
    pushed = graspspan.filter_report(TETRA, UP, 0.5)
    assert pushed.forces.item() is False and pushed.passes.item() is False
    # The force certificate separates the cones: every normal is (0, 0, 1).
    assert pushed.force_certificate[2] > 0.99


# --- shapes and broadcasting ------------------------------------------------------


@pytest.mark.parametrize(
    "p_shape, n_shape, mu_shape, batch",
    [
        ((4, 3), (4, 3), (), ()),
        ((7, 4, 3), (4, 3), (), (7,)),
        ((7, 4, 3), (7, 4, 3), (7, 4), (7,)),
        ((7, 4, 3), (1, 4, 3), (7, 1), (7,)),
        ((2, 1, 4, 3), (3, 4, 3), (4,), (2, 3)),
        ((2, 3, 4, 3), (2, 3, 4, 3), (3, 4), (2, 3)),
        ((5, 1, 4, 3), (1, 6, 4, 3), (5, 6, 1), (5, 6)),
        ((0, 4, 3), (4, 3), (), (0,)),
    ],
)
def test_broadcast_batches_equal_the_expanded_batch(p_shape, n_shape, mu_shape, batch):
    rng = np.random.default_rng(len(p_shape) + 10 * len(mu_shape))
    p = rng.normal(size=p_shape)
    n = rng.normal(size=n_shape)
    mu = rng.uniform(0.1, 1.0, size=mu_shape)
    full = expanded(p, n, mu)

    got = graspspan.filter(p, n, mu)
    assert got.shape == batch and got.dtype == np.bool_
    assert np.array_equal(got, graspspan.filter(*full))

    r, rf = graspspan.filter_report(p, n, mu), graspspan.filter_report(*full)
    assert r.forces.shape == batch and r.torques.shape == batch + (4,)
    assert r.force_certificate.shape == batch + (3,)
    assert r.torque_certificates.shape == batch + (4, 3)
    assert r.force_certificate.dtype == np.float32
    for a, b in zip((r.forces, r.torques, r.force_certificate, r.torque_certificates),
                    (rf.forces, rf.torques, rf.force_certificate, rf.torque_certificates)):
        assert np.array_equal(a, b)

    c, cf = graspspan.force_closure(p, n, mu), graspspan.force_closure(*full)
    assert c.force_closure.shape == batch
    for name in ("certificate_force", "certificate_torque", "certificate_origin"):
        assert getattr(c, name).shape == batch + (3,)
        assert np.array_equal(getattr(c, name), getattr(cf, name))
    assert np.array_equal(c.force_closure, cf.force_closure)

    g = graspspan.force_closure_gjk(p, n, mu)
    assert g.shape == batch and np.array_equal(g, graspspan.force_closure_gjk(*full))


def test_strided_and_fortran_inputs_equal_contiguous_ones():
    p, n, mu = random_batch(300, dtype=np.float64)
    wide = np.zeros((300, 4, 6))
    wide[..., ::2] = p  # a strided view
    fortran = np.asfortranarray(n)
    reversed_mu = mu[::-1].copy()[::-1]  # negative strides
    want = graspspan.filter_report(p, n, mu)
    got = graspspan.filter_report(wide[..., ::2], fortran, reversed_mu)
    assert np.array_equal(got.torque_certificates, want.torque_certificates)
    assert np.array_equal(got.forces, want.forces)


@pytest.mark.parametrize(
    "p_shape, n_shape, mu_shape, words",
    [
        ((7, 4, 3), (6, 4, 3), (), "shapes do not broadcast"),
        ((7, 4, 3), (7, 4, 3), (6, 4), "shapes do not broadcast"),
        ((4, 2), (4, 3), (), "positions must have shape (..., 4, 3), got (4, 2)"),
        ((3, 3), (4, 3), (), "positions must have shape (..., 4, 3), got (3, 3)"),
        ((4, 3), (5, 4), (), "normals must have shape (..., 4, 3), got (5, 4)"),
        ((3,), (4, 3), (), "positions must have shape (..., 4, 3), got (3,)"),
        ((4, 3), (4, 3), (3,), "mu must be a scalar or have shape (..., 4), got (3,)"),
    ],
)
def test_shapes_that_do_not_fit_are_refused_before_any_work(p_shape, n_shape, mu_shape, words):
    # NaN everywhere: a grasp error would be raised if any grasp were read.
    p, n, mu = np.full(p_shape, np.nan), np.full(n_shape, np.nan), np.full(mu_shape, np.nan)
    for function in (graspspan.filter, graspspan.filter_report,
                     graspspan.force_closure, graspspan.force_closure_gjk):
        with pytest.raises(ValueError) as caught:
            function(p, n, mu)
        assert not isinstance(caught.value, graspspan.InvalidGraspError)
        assert words in str(caught.value)


# --- dtypes -------------------------------------------------------------------


def test_float32_and_float64_are_read_alike_when_values_are_float32():
    p, n, mu = random_batch(2000)
    want = graspspan.force_closure(p, n, mu)
    got = graspspan.force_closure(p.astype(np.float64), n.astype(np.float64), mu.astype(np.float64))
    assert np.array_equal(got.force_closure, want.force_closure)
    assert np.array_equal(got.certificate_torque, want.certificate_torque)


def test_float64_is_rounded_to_nearest_float32():
    p, n, mu = random_batch(2000, dtype=np.float64)
    want = graspspan.filter_report(p.astype(np.float32), n.astype(np.float32), mu.astype(np.float32))
    got = graspspan.filter_report(p, n, mu)
    assert np.array_equal(got.torque_certificates, want.torque_certificates)


def test_lists_integers_big_endian_and_mixed_dtypes():
    as_list = graspspan.filter(TETRA.astype(int).tolist(), (-TETRA).astype(int).tolist(), 0.5)
    assert as_list.item() is True
    p, n, mu = random_batch(500, dtype=np.float64)
    want = graspspan.filter(p, n, mu)
    assert np.array_equal(graspspan.filter(p.astype(">f8"), n.astype(">f4"), mu), want)
    assert np.array_equal(
        graspspan.filter(p.astype(np.float32), n, mu.astype(np.float32)),
        graspspan.filter(*(a.astype(np.float32) for a in (p, n, mu))),
    )


def test_non_numeric_dtypes_are_a_type_error():
    with pytest.raises(TypeError, match="positions"):
        graspspan.filter(TETRA.astype(complex), -TETRA, 0.5)
    with pytest.raises(TypeError, match="mu"):
        graspspan.filter(TETRA, -TETRA, "0.5")


def test_inputs_are_not_modified():
    p, n, mu = random_batch(100)
    before = [a.copy() for a in (p, n, mu)]
    graspspan.force_closure(p, n, mu)
    for a, b in zip((p, n, mu), before):
        assert np.array_equal(a, b)


# --- bad input ------------------------------------------------------------------


BAD = [
    ("positions", (2,), np.nan, "non-finite", "NaN or infinite value"),
    ("positions", (0,), np.inf, "non-finite", "NaN or infinite value"),
    ("normals", (1,), -np.inf, "non-finite", "NaN or infinite value"),
    ("mu", (), np.nan, "non-finite", "NaN or infinite value"),
    ("normals", None, 0.0, "zero normal", "zero normal"),
    ("mu", (), -0.25, "negative friction", "negative friction coefficient"),
]


@pytest.mark.parametrize("field, component, value, reason, words", BAD)
@pytest.mark.parametrize("threads", [1, 2])
def test_bad_input_names_grasp_index_contact_and_reason(field, component, value, reason, words, threads):
    p, n, mu = (a.reshape(3, 5, *a.shape[1:]).copy() for a in random_batch(15))
    arrays = {"positions": p, "normals": n, "mu": mu}
    grasp, contact = (2, 1), 3
    target = arrays[field]
    if component is None:  # the whole vector
        target[grasp + (contact,)] = value
    else:
        target[grasp + (contact,) + component] = value
    # A second bad grasp later in the batch: the first in batch order is named.
    p[2, 4, 0, 0] = np.nan
    for function in (graspspan.filter, graspspan.filter_report,
                     graspspan.force_closure, graspspan.force_closure_gjk):
        with pytest.raises(graspspan.InvalidGraspError) as caught:
            function(p, n, mu, threads=threads)
        e = caught.value
        assert isinstance(e, ValueError)
        assert (e.grasp, e.contact, e.reason) == (grasp, contact, reason)
        assert str(e) == f"grasp (2, 1), contact {contact}: {words}"


def test_float64_values_beyond_float32_are_refused_not_saturated():
    p, n, mu = random_batch(4, dtype=np.float64)
    p[3, 1, 2] = 1e300  # finite in float64, infinite in float32
    with pytest.raises(graspspan.InvalidGraspError, match="grasp 3, contact 1"):
        graspspan.filter(p, n, mu)


def test_a_bad_grasp_shared_by_broadcasting_is_named_at_the_first_index():
    p, _, mu = random_batch(6)
    with pytest.raises(graspspan.InvalidGraspError) as caught:
        graspspan.filter(p, np.zeros((4, 3)), mu)
    assert caught.value.grasp == (0,) and caught.value.contact == 0


# --- threads -------------------------------------------------------------------


def test_results_are_identical_for_any_thread_count():
    p, n, mu = random_batch(20001, seed=7)
    one = graspspan.filter(p, n, mu, threads=1)
    assert 0 < one.sum() < len(one)
    for threads in (2, 3, 8, 10**6, None):  # 10**6 exceeds the cap
        assert np.array_equal(graspspan.filter(p, n, mu, threads=threads), one)
    r1 = graspspan.filter_report(p[:3000], n[:3000], mu[:3000], threads=1)
    r2 = graspspan.filter_report(p[:3000], n[:3000], mu[:3000], threads=2)
    assert np.array_equal(r1.torque_certificates, r2.torque_certificates)
    c1 = graspspan.force_closure(p[:3000], n[:3000], mu[:3000], threads=1)
    c2 = graspspan.force_closure(p[:3000], n[:3000], mu[:3000], threads=2)
    for name in ("force_closure", "certificate_force", "certificate_torque", "certificate_origin"):
        assert np.array_equal(getattr(c1, name), getattr(c2, name))
    g1 = graspspan.force_closure_gjk(p[:3000], n[:3000], mu[:3000], threads=1)
    assert np.array_equal(g1, graspspan.force_closure_gjk(p[:3000], n[:3000], mu[:3000], threads=2))


@pytest.mark.parametrize("threads, error", [(0, ValueError), (-1, ValueError), (1.5, TypeError), (True, TypeError)])
def test_bad_thread_counts_are_refused(threads, error):
    with pytest.raises(error):
        graspspan.filter(TETRA, -TETRA, 0.5, threads=threads)


@pytest.mark.parametrize("facets", [-1, 0, 2, 65, 2**40])
def test_bad_facet_counts_are_refused(facets):
    with pytest.raises(ValueError, match="facets"):
        graspspan.force_closure_gjk(TETRA, -TETRA, 0.5, facets)


def test_facet_counts_at_the_bounds_are_accepted():
    for facets in (3, 64):
        assert graspspan.force_closure_gjk(TETRA, -TETRA, 0.5, facets).item() is True


# --- version ----------------------------------------------------------------------


def root_version() -> str:
    text = (REPO / "Cargo.toml").read_text()
    if sys.version_info >= (3, 11):
        import tomllib

        return tomllib.loads(text)["package"]["version"]
    package = text.split("[package]", 1)[1].split("\n[", 1)[0]
    return re.search(r'^version\s*=\s*"([^"]+)"', package, re.M).group(1)


def test_version_equals_the_kernel_crate_version():
    assert graspspan.__version__ == root_version()
    assert metadata.version("graspspan") == root_version()


def test_the_package_docstring_examples_run():
    import doctest

    result = doctest.testmod(graspspan)
    assert result.attempted >= 4 and result.failed == 0
