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
"""

from __future__ import annotations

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
    "__version__",
    "filter",
    "filter_report",
    "force_closure",
    "force_closure_gjk",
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


@dataclass(frozen=True)
class ForceClosure:
    """The exact complete test's answers, per grasp.

    ``force_closure`` (batch shape, bool). For every ``False`` the wrench
    certificate ``(certificate_force, certificate_torque)`` about
    ``certificate_origin`` (each ``(..., 3)``, float32) proves it: for every
    contact ``i`` and every force ``f`` of its cone,
    ``force·f + torque·((p_i − origin) × f) >= 0`` (within the library's
    certificate slack). Zeros where the grasp is force closure.
    """

    force_closure: np.ndarray
    certificate_force: np.ndarray
    certificate_torque: np.ndarray
    certificate_origin: np.ndarray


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
    the wrench disks. ``False`` always carries a verified certificate; where
    no certificate can be verified the answer is ``True``, the conservative
    side (exact outside a band of 1e-3 rad of cone half-angle).
    See :class:`ForceClosure`.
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


# ---------------------------------------------------------------------------
# graspspan.quality — RESERVED. The grasp quality measure (a certified
# interval of the Ferrari–Canny measure) is not bound yet: it will wrap the
# kernel's quality function, with the conventions above (broadcast batches,
# threads, InvalidGraspError naming the grasp), returning per grasp its lower
# and upper bounds, force-closure verdict, exit reason, iteration count,
# witness direction and certificate. Until then the name is left undefined.
# ---------------------------------------------------------------------------
