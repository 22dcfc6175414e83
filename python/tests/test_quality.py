"""graspspan.quality: bit for bit equal to the Rust library called directly
(python/rust/quality_answers.rs) on the reference set, the hand-derived
interval of a regular tetrahedron pressed toward its centre (ε = mu/√2,
README "Grasp quality"), [0, 0] for grasps the complete test proves not
force closure, every bad-input class, thread counts, and invariance of ε
under scaling positions and torque scale together."""

from __future__ import annotations

import math
import os
import subprocess

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import graspspan
from conftest import DATA, PYTHON_DIR, _cargo, split

TETRA = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], np.float32)
REFERENCE_COUNT = 200  # the first grasps of tests/data/grasps.txt


def bits(a: np.ndarray) -> np.ndarray:
    assert a.dtype == np.float32
    return a.view(np.uint32)


def random_batch(n, seed=3):
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(n, 4, 3))
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    normals = -p + 0.3 * rng.normal(size=(n, 4, 3))
    mu = rng.uniform(0.05, 0.9, size=(n, 4))
    return p.astype(np.float32), normals.astype(np.float32), mu.astype(np.float32)


@pytest.fixture(scope="module")
def rust_quality():
    """The kernel's answers with the default configuration, by grasp index:
    (lower bits, upper bits, force closure, exit, iterations, direction bits)."""
    cmd = [
        _cargo(), "run", "--quiet", "--release", "--no-default-features",
        "--manifest-path", str(PYTHON_DIR / "Cargo.toml"),
        "--example", "quality_answers", "--", str(DATA / "grasps.txt"), str(REFERENCE_COUNT),
    ]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True, env=os.environ).stdout
    rows = [line.split() for line in out.splitlines() if line]
    assert all(len(w) == 12 for w in rows)
    hexes = lambda words: np.array([int(w, 16) for w in words], np.uint32)  # noqa: E731
    return {
        "index": np.array([int(w[0]) for w in rows]),
        "lower": hexes([w[1] for w in rows]),
        "upper": hexes([w[2] for w in rows]),
        "force_closure": np.array([w[3] == "1" for w in rows]),
        "exit": np.array([int(w[4]) for w in rows], np.uint32),
        "iterations": np.array([int(w[5]) for w in rows], np.uint32),
        "direction": np.array([hexes(w[6:12]) for w in rows]),
    }


# --- the Rust library, bit for bit ------------------------------------------


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_quality_equals_rust_bit_for_bit(reference_grasps, rust_quality, dtype):
    grasps = reference_grasps[:REFERENCE_COUNT]
    # Every one of these grasps is accepted, so every index has a line.
    assert np.array_equal(rust_quality["index"], np.arange(len(grasps)))
    q = graspspan.quality(*(a.astype(dtype) for a in split(grasps)))
    assert q.lower.shape == q.upper.shape == (len(grasps),)
    assert q.direction.shape == (len(grasps), 6)
    assert q.exit.dtype == q.iterations.dtype == np.uint32
    assert q.force_closure.dtype == np.bool_
    assert np.array_equal(q.force_closure, rust_quality["force_closure"])
    assert np.array_equal(bits(q.lower), rust_quality["lower"])
    assert np.array_equal(bits(q.upper), rust_quality["upper"])
    assert np.array_equal(q.exit, rust_quality["exit"])
    assert np.array_equal(q.iterations, rust_quality["iterations"])
    assert np.array_equal(bits(q.direction), rust_quality["direction"])


def test_the_reference_comparison_covers_force_closure_intervals(rust_quality):
    # Worth something only if many compared grasps are force closure with a
    # proper interval, refined over several steps.
    closure = rust_quality["force_closure"]
    assert closure.sum() >= 20
    lower = rust_quality["lower"][closure].view(np.float32)
    assert (lower > 0).all()
    assert (rust_quality["iterations"][closure] > 1).any()


def test_verdict_equals_the_complete_test(reference_grasps):
    grasps = split(reference_grasps[:REFERENCE_COUNT])
    assert np.array_equal(
        graspspan.quality(*grasps).force_closure, graspspan.force_closure(*grasps).force_closure
    )


# --- hand-derived and proved-zero answers -----------------------------------


def test_regular_tetrahedron_interval_holds_mu_over_root_two():
    q = graspspan.quality(TETRA, -TETRA, 0.5)
    assert q.lower.shape == () and q.direction.shape == (6,)
    epsilon = np.float32(0.5 / math.sqrt(2.0))
    assert q.force_closure.item() is True
    assert q.exit.item() == graspspan.QualityExit.CONVERGED and q.converged.item()
    assert 0 < q.lower <= epsilon <= q.upper
    assert q.upper - q.lower <= 1e-3 * q.upper
    assert abs(np.linalg.norm(q.direction.astype(np.float64)) - 1) < 1e-5


def test_grasps_not_force_closure_have_the_zero_interval(reference_grasps, rust_reference):
    grasps = reference_grasps[~rust_reference.force_closure][:100]
    assert len(grasps) == 100
    q = graspspan.quality(*split(grasps))
    assert not q.force_closure.any()
    assert (q.lower == 0).all() and (q.upper == 0).all()
    frictionless = graspspan.quality(TETRA, -TETRA, 0.0)
    assert frictionless.lower == 0 and frictionless.upper == 0
    assert frictionless.force_closure.item() is False


# --- parameters, broadcasting ----------------------------------------------------


def test_parameters_broadcast_like_their_expanded_arrays():
    p, n, mu = random_batch(12)
    p, n, mu = p.reshape(3, 4, 4, 3), n.reshape(3, 4, 4, 3), mu.reshape(3, 4, 4)
    center = np.array([0.1, -0.2, 0.05], np.float32)
    scale = np.array([0.7, 0.9, 1.3, 2.0], np.float32)  # broadcasts over the last axis
    shared = graspspan.quality(p, n, mu, center=center, torque_scale=scale, tolerance=1e-2)
    full = graspspan.quality(
        p, n, mu,
        center=np.ascontiguousarray(np.broadcast_to(center, (3, 4, 3))),
        torque_scale=np.ascontiguousarray(np.broadcast_to(scale, (3, 4))).astype(np.float64),
        tolerance=1e-2,
    )
    assert shared.lower.shape == (3, 4) and shared.direction.shape == (3, 4, 6)
    for field in ("lower", "upper", "force_closure", "exit", "iterations", "direction"):
        assert np.array_equal(getattr(shared, field), getattr(full, field)), field
    # The parameters are used: another centre and scale give other intervals.
    default = graspspan.quality(p, n, mu, tolerance=1e-2)
    assert not np.array_equal(default.upper, shared.upper)


def test_a_looser_tolerance_and_an_iteration_cap_are_honoured():
    p, n, mu = random_batch(50)
    tight = graspspan.quality(p, n, mu)
    loose = graspspan.quality(p, n, mu, tolerance=0.1)
    assert (loose.iterations <= tight.iterations).all()
    capped = graspspan.quality(p, n, mu, max_iterations=0)
    assert (capped.iterations == 0).all()
    # Every interval is certified: each contains the tight one's ε.
    closure = tight.force_closure
    assert closure.any()
    for q in (loose, capped):
        assert (q.lower[closure] <= tight.upper[closure]).all()
        assert (tight.lower[closure] <= q.upper[closure]).all()


# --- bad input ------------------------------------------------------------------


def test_a_bad_grasp_is_an_invalid_grasp_error_naming_it():
    p, n, mu = random_batch(6)
    n = n.copy()
    n[4, 2] = 0
    with pytest.raises(graspspan.InvalidGraspError) as caught:
        graspspan.quality(p, n, mu, threads=2)
    assert caught.value.grasp == (4,) and caught.value.contact == 2
    assert caught.value.reason == "zero normal"


@pytest.mark.parametrize(
    "keyword, make, words",
    [
        ("center", lambda c: c.__setitem__((3, 1), np.nan), "grasp 3, quality reference point"),
        ("center", lambda c: c.__setitem__((5, 0), np.inf), "grasp 5, quality reference point"),
        ("torque_scale", lambda s: s.__setitem__(2, 0.0), "grasp 2, torque scale"),
        ("torque_scale", lambda s: s.__setitem__(1, -1.0), "grasp 1, torque scale"),
        ("torque_scale", lambda s: s.__setitem__(4, np.nan), "grasp 4, torque scale"),
        ("torque_scale", lambda s: s.__setitem__(3, 1e300), "grasp 3, torque scale"),
    ],
)
def test_bad_parameters_are_value_errors_naming_the_grasp(keyword, make, words):
    p, n, mu = random_batch(6)
    values = {"center": np.zeros((6, 3)), "torque_scale": np.ones(6)}[keyword]
    make(values)
    with pytest.raises(ValueError, match=words) as caught:
        graspspan.quality(p, n, mu, **{keyword: values}, threads=2)
    assert not isinstance(caught.value, graspspan.InvalidGraspError)


@pytest.mark.parametrize("tolerance", [0.0, -1e-3, np.nan, np.inf, 1e-60])
def test_bad_tolerances_are_value_errors(tolerance):
    with pytest.raises(ValueError, match="grasp 0, tolerance"):
        graspspan.quality(*random_batch(3), tolerance=tolerance)


@pytest.mark.parametrize(
    "kwargs, error, words",
    [
        ({"center": np.zeros((5, 3))}, ValueError, "center of shape"),
        ({"center": np.zeros(2)}, ValueError, "center of shape"),
        ({"torque_scale": np.ones(4)}, ValueError, "torque_scale of shape"),
        ({"center": np.array(["a", "b", "c"])}, TypeError, "center"),
        ({"max_iterations": -1}, ValueError, "max_iterations"),
        ({"max_iterations": 2**40}, ValueError, "max_iterations"),
        ({"max_iterations": 1.5}, TypeError, None),
        ({"threads": 0}, ValueError, "threads"),
    ],
)
def test_bad_arguments_are_refused(kwargs, error, words):
    with pytest.raises(error, match=words):
        graspspan.quality(*random_batch(6), **kwargs)


def test_inputs_are_not_modified():
    p, n, mu = random_batch(5)
    center, scale = np.ones((5, 3), np.float32), np.full(5, 2.0, np.float32)
    before = [a.copy() for a in (p, n, mu, center, scale)]
    graspspan.quality(p, n, mu, center=center, torque_scale=scale)
    for a, b in zip((p, n, mu, center, scale), before):
        assert np.array_equal(a, b)


# --- threads --------------------------------------------------------------------


def test_results_are_identical_for_any_thread_count():
    p, n, mu = random_batch(301)
    one = graspspan.quality(p, n, mu, threads=1)
    assert one.force_closure.any() and not one.force_closure.all()
    for threads in (2, 3, None):
        other = graspspan.quality(p, n, mu, threads=threads)
        for field in ("lower", "upper", "force_closure", "exit", "iterations", "direction"):
            a, b = getattr(one, field), getattr(other, field)
            assert a.dtype == b.dtype and np.array_equal(a.view(np.uint8), b.view(np.uint8))


# --- property: scale invariance ------------------------------------------------


unit = st.floats(-1.0, 1.0, allow_nan=False)


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    factor=st.sampled_from([0.013, 0.3, 2.0, 3.7, 150.0]),
    scale=st.floats(0.5, 2.0),
)
def test_scaling_positions_and_torque_scale_together_keeps_the_interval(seed, factor, scale):
    # The wrenches (f, (p - c) × f / L) are unchanged when p, c and L are all
    # multiplied by one factor (c is the centroid by default): ε is the same,
    # so both certified intervals contain it and agree within the tolerance
    # and f32 rounding.
    p, n, mu = random_batch(1, seed=seed)
    a = graspspan.quality(p, n, mu, torque_scale=scale)
    b = graspspan.quality(p * np.float32(factor), n, mu, torque_scale=scale * factor)
    assume(a.converged.all() and b.converged.all())
    assert np.array_equal(a.force_closure, b.force_closure)
    assert (a.lower <= b.upper).all() and (b.lower <= a.upper).all()
    slack = 2e-3 * np.maximum(a.upper, b.upper) + 1e-6
    assert (np.abs(a.upper - b.upper) <= slack).all()
    assert (np.abs(a.lower - b.lower) <= slack).all()
