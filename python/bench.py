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
    python python/bench.py --callgrind 1e5      # instruction counts (valgrind)

``--callgrind N`` counts instructions instead (valgrind's callgrind, which
a shared machine's load does not disturb): the Rust timed call
(``bench_filter_batch``'s ``run``) against the Python extension's whole
``filter`` call (argument checks, conversion, output array), on the same N
grasps, one thread.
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


def callgrind_instructions(command, toggle: str, tmp: Path) -> int:
    out = tmp / "callgrind.out"
    subprocess.run(
        ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
         "--collect-atstart=no", f"--toggle-collect={toggle}", *command],
        check=True, capture_output=True, env=os.environ,
    )
    for line in out.read_text().splitlines():
        if line.startswith("summary:") or line.startswith("totals:"):
            return int(line.split()[1])
    raise SystemExit(f"no instruction total in {out}")


PYTHON_CALL = """
import numpy as np, sys, graspspan
p, n = np.load(sys.argv[1]), np.load(sys.argv[2])
graspspan.filter(p, n, np.float32(np.tan(np.radians(10.0))), threads=1)
"""


def callgrind(positions, normals, rows) -> int:
    if not shutil.which("valgrind"):
        raise SystemExit("--callgrind needs valgrind (apt-get install -y valgrind)")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        rows.astype("<f4").tofile(tmp / "grasps.f32")
        np.save(tmp / "p.npy", positions)
        np.save(tmp / "n.npy", normals)
        rust_filter_batch(tmp / "grasps.f32")  # build
        binary = Path(os.environ.get("CARGO_TARGET_DIR", HERE / "target")) / "release" / "examples" / "bench_filter_batch"
        rust = callgrind_instructions([str(binary), str(tmp / "grasps.f32"), "1"],
                                      "*bench_filter_batch*run*", tmp)
        py = callgrind_instructions([sys.executable, "-c", PYTHON_CALL, str(tmp / "p.npy"),
                                     str(tmp / "n.npy")], "*__pyfunction_filter*", tmp)
    n = len(positions)
    print(f"{n} grasps, one thread, instructions per grasp (callgrind):")
    print(f"  Rust filter_batch   {rust / n:9.1f}")
    print(f"  graspspan.filter    {py / n:9.1f}   ratio {py / rust:.3f}")
    return 0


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
    parser.add_argument("--callgrind", type=lambda s: int(float(s)), default=None, metavar="N",
                        help="count instructions on N grasps instead of timing")
    args = parser.parse_args(argv)
    if args.callgrind:
        args.grasps = args.callgrind

    positions, normals = sample_grasps(load_mesh(args.model), args.grasps, seed=1)
    mu = np.float32(np.tan(np.radians(10.0)))
    rows = np.concatenate(
        [positions, normals, np.full(positions.shape[:-1] + (1,), mu, np.float32)], axis=-1)
    if args.callgrind:
        return callgrind(positions, normals, rows)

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
