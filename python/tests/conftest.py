"""Shared fixtures: the reference set (tests/data, independent ground truth)
and the Rust library's own answers on it, computed by a Rust program that
calls the kernel directly (python/rust/reference_answers.rs), not through
these bindings."""

from __future__ import annotations

import functools
import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from hypothesis import settings

# CI draws the same examples on every run (a failure there is reproducible);
# elsewhere hypothesis explores new ones each time.
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

PYTHON_DIR = Path(__file__).resolve().parents[1]
REPO = PYTHON_DIR.parent
DATA = REPO / "tests" / "data"


def split(grasps: np.ndarray):
    """(..., 4, 7) rows of `px py pz nx ny nz mu` -> positions, normals, mu."""
    return grasps[..., 0:3], grasps[..., 3:6], grasps[..., 6]


def load_grasps(path: Path) -> np.ndarray:
    """A reference-format grasp file as float32 (N, 4, 7). The values are
    f32 printed with 9 significant digits; float64 parsing then rounding to
    float32 recovers them exactly (checked against Rust's parse in
    test_reference.py)."""
    values = np.loadtxt(path, dtype=np.float64, ndmin=2)
    assert values.shape[1] == 28, path
    return values.astype(np.float32).reshape(-1, 4, 7)


@dataclass
class RustAnswers:
    """The kernel's answers per grasp; floats as uint32 bit patterns."""

    input_bits: np.ndarray  # (N, 28) uint32
    error: list  # per grasp: None or (reason, contact)
    filter: np.ndarray
    forces: np.ndarray
    torques: np.ndarray
    force_certificate: np.ndarray  # (N, 3) uint32
    torque_certificates: np.ndarray  # (N, 4, 3) uint32
    force_closure: np.ndarray
    certificate_force: np.ndarray
    certificate_torque: np.ndarray
    certificate_origin: np.ndarray
    gjk32: np.ndarray


# The Rust program's error words and InvalidGraspError.reason's.
REASONS = {
    "non-finite": "non-finite",
    "zero-normal": "zero normal",
    "negative-friction": "negative friction",
}


def _cargo() -> str:
    cargo = shutil.which("cargo") or str(Path.home() / ".cargo" / "bin" / "cargo")
    if not Path(cargo).exists():
        pytest.fail("cargo is needed to compute the Rust library's reference answers")
    return cargo


def rust_answers(path: Path) -> RustAnswers:
    cmd = [
        _cargo(), "run", "--quiet", "--release", "--no-default-features",
        "--manifest-path", str(PYTHON_DIR / "Cargo.toml"),
        "--example", "reference_answers", "--", str(path),
    ]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True, env=os.environ).stdout
    rows = [line.split() for line in out.splitlines() if line]
    n = len(rows)
    a = RustAnswers(
        input_bits=np.zeros((n, 28), np.uint32), error=[None] * n,
        filter=np.zeros(n, bool), forces=np.zeros(n, bool), torques=np.zeros((n, 4), bool),
        force_certificate=np.zeros((n, 3), np.uint32),
        torque_certificates=np.zeros((n, 4, 3), np.uint32),
        force_closure=np.zeros(n, bool), certificate_force=np.zeros((n, 3), np.uint32),
        certificate_torque=np.zeros((n, 3), np.uint32),
        certificate_origin=np.zeros((n, 3), np.uint32), gjk32=np.zeros(n, bool),
    )
    hexes = lambda words: np.array([int(w, 16) for w in words], np.uint32)  # noqa: E731
    bits = lambda words: np.array([w == "1" for w in words])  # noqa: E731
    for i, w in enumerate(rows):
        assert w[0] == "input"
        a.input_bits[i] = hexes(w[1:29])
        rest = w[29:]
        if rest[0] == "error":
            a.error[i] = (REASONS[rest[1]], int(rest[2]))
            continue
        assert rest[0] == "filter" and rest[2] == "report" and rest[23] == "closure"
        assert rest[34] == "gjk32" and len(rest) == 36
        a.filter[i] = rest[1] == "1"
        a.forces[i] = rest[3] == "1"
        a.torques[i] = bits(rest[4:8])
        a.force_certificate[i] = hexes(rest[8:11])
        a.torque_certificates[i] = hexes(rest[11:23]).reshape(4, 3)
        a.force_closure[i] = rest[24] == "1"
        a.certificate_force[i] = hexes(rest[25:28])
        a.certificate_torque[i] = hexes(rest[28:31])
        a.certificate_origin[i] = hexes(rest[31:34])
        a.gjk32[i] = rest[35] == "1"
    return a


# Each data set is read (or answered by the Rust program) once per test run:
# the fixtures hand out cached values.
@functools.cache
def _once(what: str):
    loaders = {
        "grasps": lambda: load_grasps(DATA / "grasps.txt"),
        "rust_reference": lambda: rust_answers(DATA / "grasps.txt"),
        "bad": lambda: load_grasps(DATA / "bad.txt"),
        "rust_bad": lambda: rust_answers(DATA / "bad.txt"),
    }
    return loaders[what]()


@pytest.fixture
def reference_grasps() -> np.ndarray:
    return _once("grasps")


@pytest.fixture
def reference_labels():
    """(families, labels): labels (N, 6) int of `force t0 t1 t2 t3 closure`,
    each 1 (yes), 0 (no) or 2 (inside the tolerance band)."""
    families, labels = [], []
    for line in (DATA / "labels.txt").read_text().splitlines():
        words = line.split()
        families.append(words[0])
        labels.append([int(x) for x in words[1:]])
    return np.array(families), np.array(labels)


@pytest.fixture
def rust_reference() -> RustAnswers:
    return _once("rust_reference")


@pytest.fixture
def bad_grasps() -> np.ndarray:
    return _once("bad")


@pytest.fixture
def rust_bad() -> RustAnswers:
    return _once("rust_bad")
