"""Per-grasp cost of ``graspspan.filter`` from Python, next to the Rust
``filter_batch`` on one thread, on the same grasps.

The grasps are the paper's Section VI random grasps on a shipped mesh (four
area-weighted surface samples, inward normals, half-angle 10°), sampled as
``examples/mesh_dataset.py`` does. Python is timed at ``threads=1`` and
``threads=2`` (CPU time of the process, which sums the threads, and wall
time); Rust by ``rust/bench_filter_batch.rs`` (CPU time of its thread, and
wall time) on the same float32 values, written to a temporary file. Runs
alternate between the two so that load from other processes hits both;
medians are printed.

    python python/bench.py                      # 10^6 grasps, 5 rounds
    python python/bench.py --grasps 1e5 --rounds 3
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import graspspan

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "examples"))
from mesh_dataset import MODELS, load_mesh, sample_grasps  # noqa: E402


def rust_filter_batch(path: Path) -> dict:
    cargo = shutil.which("cargo") or str(Path.home() / ".cargo" / "bin" / "cargo")
    out = subprocess.run(
        [cargo, "run", "--quiet", "--release", "--no-default-features",
         "--manifest-path", str(HERE / "Cargo.toml"), "--example", "bench_filter_batch",
         "--", str(path), "1"],
        check=True, capture_output=True, text=True, env=os.environ,
    ).stdout.split()
    return {out[i]: float(out[i + 1]) for i in range(0, len(out), 2)}


def python_filter(positions, normals, mu, threads: int):
    wall, cpu = time.perf_counter(), time.process_time()
    passes = graspspan.filter(positions, normals, mu, threads=threads)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    n = len(positions)
    return int(passes.sum()), 1e9 * cpu / n, 1e9 * wall / n


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--grasps", type=lambda s: int(float(s)), default=10**6)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--model", choices=MODELS, default="stanford-bunny")
    args = parser.parse_args(argv)

    positions, normals = sample_grasps(load_mesh(args.model), args.grasps, seed=1)
    mu = np.float32(np.tan(np.radians(10.0)))
    rows = np.concatenate(
        [positions, normals, np.full(positions.shape[:-1] + (1,), mu, np.float32)], axis=-1)

    rust_cpu, rust_wall = [], []
    py = {1: ([], []), 2: ([], [])}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "grasps.f32"
        rows.astype("<f4").tofile(path)
        rust_filter_batch(path)  # build, and warm the file cache
        for _ in range(args.rounds):
            r = rust_filter_batch(path)
            rust_cpu.append(r["cpu_ns_median"])
            rust_wall.append(r["wall_ns_median"])
            for threads, (cpu, wall) in py.items():
                passes, c, w = python_filter(positions, normals, mu, threads)
                if passes != int(r["passes"]):
                    raise SystemExit(f"Python and Rust disagree: {passes} vs {r['passes']} pass")
                cpu.append(c)
                wall.append(w)

    med = statistics.median
    rc, rw = med(rust_cpu), med(rust_wall)
    print(f"{args.grasps} grasps on {args.model}, half-angle 10°, {int(r['passes'])} pass; "
          f"medians of {args.rounds} rounds; ns per grasp")
    print(f"{'':34} {'CPU':>8} {'wall':>8} {'CPU / Rust':>11} {'wall / Rust':>12}")
    print(f"{'Rust filter_batch, 1 thread':34} {rc:8.1f} {rw:8.1f} {1:11.3f} {1:12.3f}")
    for threads, (cpu, wall) in py.items():
        c, w = med(cpu), med(wall)
        print(f"{f'graspspan.filter, threads={threads}':34} {c:8.1f} {w:8.1f} "
              f"{c / rc:11.3f} {w / rw:12.3f}")
    print(f"wall speed-up threads=2 over threads=1: {med(py[1][1]) / med(py[2][1]):.2f}x "
          f"({os.cpu_count()} cores; CPU at threads=2 is the sum over both threads)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
