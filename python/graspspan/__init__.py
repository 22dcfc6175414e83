"""graspspan: can this four-fingered grasp possibly be force closure?

Python bindings of the graspspan library, which implements "Positive Span of
Force and Torque Components of Four-Fingered Three-Dimensional Force-Closure
Grasps". A grasp is four frictional point contacts: positions, inward normals
(any non-zero length) and Coulomb friction coefficients ``mu >= 0``.

Every function takes batches: ``positions`` and ``normals`` of shape
``(..., 4, 3)`` and ``mu`` of shape ``(..., 4)`` or a scalar (``(N, 1)``
gives one coefficient per grasp), whose leading dimensions broadcast by
NumPy's rules to the batch shape ``(...)``; a batch shape ``()`` (one grasp)
gives 0-d arrays. float32
and float64 arrays are read directly (float64 is rounded to float32, the
library's precision; integer and smaller float arrays are converted first).
The work runs in Rust with the GIL released, on ``threads`` threads
(``None``: every core), and the answers are identical for every thread count.

A refused grasp (NaN or infinity, zero normal, negative friction) raises
:class:`InvalidGraspError`, a :class:`ValueError` naming the grasp's index in
the batch, the contact and the reason; shapes that do not broadcast raise
:class:`ValueError` before any work. Nothing is returned half-written.

>>> import numpy as np, graspspan
>>> p = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], float)
>>> bool(graspspan.filter(p, -p, 0.5))       # fingers pressing to the centre
True
>>> bool(graspspan.force_closure(p, -p, 0.0).force_closure)   # frictionless
False
>>> q = graspspan.quality(p, -p, 0.5)       # ε = mu/√2 for this grasp
>>> bool(q.lower <= 0.5 / 2 ** 0.5 <= q.upper)
True
"""

from __future__ import annotations

import enum
import operator
from dataclasses import dataclass

import numpy as np

from . import _graspspan
from ._graspspan import InvalidGraspError

__version__: str = _graspspan.__version__

__all__ = [
    "FilterReport",
    "ForceClosure",
    "InvalidGraspError",
    "Quality",
    "QualityExit",
    "Verdict",
    "__version__",
    "filter",
    "filter_report",
    "force_closure",
    "force_closure_gjk",
    "quality",
]


@dataclass(frozen=True)
class FilterReport:
    """All five tests of the filter (Sections IV and V), per grasp.

    ``forces`` (batch shape, bool): do the four friction cones positively span
    R^3? ``torques`` (``(..., 4)``, bool): ``torques[..., k]`` — do the torque
    sets of the other contacts about contact ``k``'s position span R^3?
    ``force_certificate`` (``(..., 3)``, float32) and ``torque_certificates``
    (``(..., 4, 3)``, float32): the separating direction of each test that
    does not span (torques taken about ``p_k``), zeros where the test spans.
    Each certificate was verified by the library before it answered.
    """

    forces: np.ndarray
    torques: np.ndarray
    force_certificate: np.ndarray
    torque_certificates: np.ndarray

    @property
    def passes(self) -> np.ndarray:
        """True where all five tests span (the filter's verdict)."""
        return self.forces & self.torques.all(axis=-1)


class Verdict(enum.IntEnum):
    """The three verdicts of the exact complete test (the values of
    :attr:`ForceClosure.verdict`)."""

    #: Proven not force closure: the wrench certificate proves it.
    NOT_FORCE_CLOSURE = 0
    #: Proven force closure: the closure witness proves it.
    FORCE_CLOSURE = 1
    #: Neither could be proven (only within 1e-3 rad of cone half-angle of
    #: the boundary, or at the numerical limits of the library).
    UNDECIDED = 2


@dataclass(frozen=True)
class ForceClosure:
    """The exact complete test's answers, per grasp, each with its proof.

    ``force_closure`` (batch shape, bool): proven force closure.
    ``verdict`` (batch shape, uint8): a :class:`Verdict` value.

    Where the verdict is ``NOT_FORCE_CLOSURE``, the wrench certificate
    ``(certificate_force, certificate_torque)`` about ``certificate_origin``
    (each ``(..., 3)``, float32) proves it: for every contact ``i`` and every
    force ``f`` of its cone, ``force·f + torque·((p_i − origin) × f) >= 0``
    (within the library's certificate slack).

    Where it is ``FORCE_CLOSURE``, ``witness_forces[..., j, :]``
    (``(..., 7, 3)``, float32) is a force inside the friction cone of contact
    ``witness_contacts[..., j]`` (``(..., 7)``, uint8), and the seven wrenches
    ``(f_j, p × f_j)`` have rank 6. Where every simplex of wrenches has the
    origin on a face (frictionless contacts opposed on one line), the first
    ``witness_extra_count[...]`` (uint8, 0 to 5) of the extra forces
    ``witness_extra_forces[..., k, :]`` (``(..., 5, 3)``, float32) at
    ``witness_extra_contacts[..., k]`` (``(..., 5)``, uint8), also inside
    their cones, with the positive weights ``witness_extra_weights[..., k]``
    (``(..., 5)``, float32), complete it: ``Σ λ_j w_j + Σ_k c_k v_k = 0``
    for some ``λ > 0``, so all of them positively span R^6 (checked by the
    library in rigorously rounded arithmetic before it answered). Without
    extras that is a strictly positive null combination of the seven.

    Proof fields that do not belong to a grasp's verdict are zero.
    """

    force_closure: np.ndarray
    verdict: np.ndarray
    certificate_force: np.ndarray
    certificate_torque: np.ndarray
    certificate_origin: np.ndarray
    witness_contacts: np.ndarray
    witness_forces: np.ndarray
    witness_extra_count: np.ndarray
    witness_extra_contacts: np.ndarray
    witness_extra_forces: np.ndarray
    witness_extra_weights: np.ndarray


def _floats(name: str, x) -> np.ndarray:
    """``x`` as a float32 or float64 array in native byte order (no copy when
    it already is one)."""
    a = np.asarray(x)
    if a.dtype.kind == "f" and a.dtype.itemsize in (4, 8):
        return a.astype(a.dtype.newbyteorder("="), copy=False)
    if a.dtype.kind in "biuf":
        return a.astype(np.float64)
    raise TypeError(f"{name}: expected a real numeric array, got dtype {a.dtype}")


def _threads(threads) -> int:
    """The thread count for the extension: 0 means every core."""
    if threads is None:
        return 0
    if isinstance(threads, bool):
        raise TypeError("threads must be None or a positive integer")
    n = operator.index(threads)
    if n < 1:
        raise ValueError(f"threads must be None or a positive integer, got {n}")
    return n


def _inputs(positions, normals, mu):
    return (
        _floats("positions", positions),
        _floats("normals", normals),
        _floats("mu", mu),
    )


def filter(positions, normals, mu, *, threads=None) -> np.ndarray:
    """The filter (Section III): ``False`` proves the grasp is not force
    closure; ``True`` means it may be. A force-closure grasp always passes.

    Returns a bool array of the batch shape.
    """
    return _graspspan.filter(*_inputs(positions, normals, mu), _threads(threads))


def filter_report(positions, normals, mu, *, threads=None) -> FilterReport:
    """All five tests with their certificates (see :class:`FilterReport`)."""
    return FilterReport(
        *_graspspan.filter_report(*_inputs(positions, normals, mu), _threads(threads))
    )


def force_closure(positions, normals, mu, *, threads=None) -> ForceClosure:
    """The exact complete test on the circular cones: the filter, then GJK on
    the wrench disks, with a three-way verdict. "Not force closure" carries a
    verified certificate, "force closure" a verified witness; "undecided"
    (neither proven) occurs only within 1e-3 rad of cone half-angle of the
    boundary. See :class:`ForceClosure` and :class:`Verdict`.
    """
    return ForceClosure(
        *_graspspan.force_closure(*_inputs(positions, normals, mu), _threads(threads))
    )


def force_closure_gjk(positions, normals, mu, facets=32, *, threads=None) -> np.ndarray:
    """The paper's linearized baseline: GJK on ``facets``-sided pyramids
    (3 to 64) inscribed in the friction cones, without the filter. ``True``
    implies force closure; a force-closure grasp may still get ``False``.

    Returns a bool array of the batch shape.
    """
    return _graspspan.force_closure_gjk(
        *_inputs(positions, normals, mu), operator.index(facets), _threads(threads)
    )


class QualityExit(enum.IntEnum):
    """Why the refinement of a quality interval stopped (the values of
    :attr:`Quality.exit`)."""

    #: ``upper - lower <= tolerance * upper`` (also the exact ``[0, 0]`` of a
    #: grasp proved not force closure).
    CONVERGED = 0
    #: A fixed capacity of the polytope would be exceeded.
    CAPACITY = 1
    #: ``max_iterations`` steps were taken.
    ITERATION_CAP = 2
    #: No certified progress is possible (the origin is within rounding of
    #: the boundary of the wrench space).
    DEGENERATE = 3


@dataclass(frozen=True)
class Quality:
    """The Ferrari–Canny L1 measure ε as a certified interval, per grasp.

    ``lower`` and ``upper`` (batch shape, float32): ``lower <= ε <= upper``,
    both certified (``[0, 0]`` for a grasp that is not force closure).
    ``force_closure`` (bool): the complete test's verdict. ``exit`` (uint32):
    a :class:`QualityExit`; at a cap the interval reached so far.
    ``iterations`` (uint32): refinement steps taken. ``direction``
    (``(..., 6)``, float32): the witness of ``upper``, a unit ``(a, b)``
    (force part, then the part paired with torques divided by the torque
    scale).
    """

    lower: np.ndarray
    upper: np.ndarray
    force_closure: np.ndarray
    exit: np.ndarray
    iterations: np.ndarray
    direction: np.ndarray

    @property
    def converged(self) -> np.ndarray:
        """True where the interval met the tolerance."""
        return self.exit == QualityExit.CONVERGED


def quality(
    positions,
    normals,
    mu,
    *,
    center=None,
    torque_scale=None,
    tolerance=1e-3,
    max_iterations=None,
    threads=None,
) -> Quality:
    """The grasp quality measure: a certified interval of the Ferrari–Canny
    L1 measure ε (the radius of the largest origin-centred ball in the convex
    hull of the contacts' unit wrenches, torques about ``center`` divided by
    ``torque_scale``), refined until ``upper - lower <= tolerance * upper``.

    Per grasp, ``center`` (``(..., 3)``, broadcast to the batch) defaults to
    the contact centroid and ``torque_scale`` (a scalar or broadcast to the
    batch shape) to the largest contact distance from it; ``max_iterations``
    (``None``: what the polytope's capacity allows) caps the refinement
    steps. A non-finite ``center`` or a ``torque_scale`` or ``tolerance``
    that is not finite and positive (in float32) raises :class:`ValueError`
    naming the grasp. See :class:`Quality`.
    """
    if isinstance(max_iterations, bool):
        raise TypeError("max_iterations must be None or a non-negative integer")
    return Quality(
        *_graspspan.quality(
            *_inputs(positions, normals, mu),
            None if center is None else _floats("center", center),
            None if torque_scale is None else _floats("torque_scale", torque_scale),
            float(tolerance),
            None if max_iterations is None else operator.index(max_iterations),
            _threads(threads),
        )
    )
