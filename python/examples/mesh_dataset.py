"""A grasp data set on a real mesh, decided by graspspan.

Loads a shipped model (``models/*.obj``) with trimesh, samples random
four-fingered surface grasps as the paper's Section VI does (four independent
area-weighted surface samples, inward normal = minus the face normal, cones of
half-angle 10°, mu = tan 10°), runs the filter on all of them, the exact
complete test on the grasps that pass (with a progress bar), re-checks every
"not force closure" certificate in float64, prints counts and timings, and
saves a figure of the force-closure grasps' contact points on the mesh.

    python python/examples/mesh_dataset.py                       # 10^6 grasps on the bunny
    python python/examples/mesh_dataset.py --grasps 20000 --model spot --output spot.png
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

import graspspan

REPO = Path(__file__).resolve().parents[2]
MODELS = ["stanford-bunny", "teapot", "spot", "rocker-arm"]
CERTIFICATE_SLACK = 1e-5  # the library's published certificate slack


def load_mesh(name: str):
    """A shipped model as a trimesh mesh, faces as wound in the file (their
    right-hand normals point out of the object)."""
    import trimesh

    return trimesh.load(REPO / "models" / f"{name}.obj", process=False, force="mesh")


SAMPLING_CHUNK = 100_000  # grasps per call of trimesh's sampler


def sample_grasps(mesh, count: int, seed: int = 1, show_progress: bool = False):
    """`count` grasps of four independent area-weighted surface samples:
    float32 positions and unit inward normals, each (count, 4, 3). Drawn in
    chunks of SAMPLING_CHUNK grasps, chunk k from seed `seed + k`, so the
    grasps depend only on `count` and `seed`."""
    import trimesh

    positions = np.empty((count, 4, 3), np.float32)
    normals = np.empty((count, 4, 3), np.float32)
    face_normals = np.asarray(mesh.face_normals)
    starts = range(0, count, SAMPLING_CHUNK)
    if show_progress:
        starts = progress(starts, len(starts), "sampling")
    for k, start in enumerate(starts):
        stop = min(start + SAMPLING_CHUNK, count)
        points, faces = trimesh.sample.sample_surface(mesh, 4 * (stop - start), seed=seed + k)
        positions[start:stop] = np.asarray(points).reshape(-1, 4, 3)
        normals[start:stop] = -face_normals[faces].reshape(-1, 4, 3)
    return positions, normals


def wrench_certificates_hold(positions, normals, mu, answer: graspspan.ForceClosure):
    """float64 check of every "not force closure" certificate, independent of
    the library: with g_i = force + torque × (p_i − origin), every force of
    contact i's cone has g_i·f >= 0, i.e. g_i·n̂_i >= |g_i| sin(atan mu), up to
    the published slack. Returns (checked, held)."""
    rejected = ~answer.force_closure
    p = positions[rejected].astype(np.float64)
    n = normals[rejected].astype(np.float64)
    f = answer.certificate_force[rejected].astype(np.float64)
    t = answer.certificate_torque[rejected].astype(np.float64)
    o = answer.certificate_origin[rejected].astype(np.float64)
    lever = p - o[:, None, :]
    g = f[:, None, :] + np.cross(t[:, None, :], lever)
    n_hat = n / np.linalg.norm(n, axis=-1, keepdims=True)
    sin_half = mu / np.sqrt(1.0 + mu * mu)
    slack = CERTIFICATE_SLACK * (
        np.linalg.norm(f, axis=-1)[:, None]
        + np.linalg.norm(t, axis=-1)[:, None] * np.linalg.norm(lever, axis=-1)
    )
    holds = np.einsum("gck,gck->gc", g, n_hat) >= np.linalg.norm(g, axis=-1) * sin_half - slack
    return int(rejected.sum()), int(holds.all(axis=1).sum())


def progress(iterable, total: int, description: str):
    """tqdm's bar when it is installed, else a plain printed one."""
    try:
        from tqdm import tqdm

        return tqdm(iterable, total=total, desc=description, unit="batch")
    except ImportError:
        return _plain_progress(iterable, total, description)


def _plain_progress(iterable, total, description):
    for done, item in enumerate(iterable, 1):
        yield item
        filled = 30 * done // max(total, 1)
        print(f"\r{description} [{'#' * filled}{'.' * (30 - filled)}] {done}/{total}",
              end="", flush=True)
    print()


def timed(function, *args, **kwargs):
    wall, cpu = time.perf_counter(), time.process_time()
    result = function(*args, **kwargs)
    return result, time.perf_counter() - wall, time.process_time() - cpu


def save_figure(mesh, contacts: np.ndarray, shown_grasps: int, total_grasps: int,
                title: str, output: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    fig = plt.figure(figsize=(8, 8))
    ax = fig.add_subplot(projection="3d")
    triangles = np.asarray(mesh.vertices)[np.asarray(mesh.faces)]
    ax.add_collection3d(Poly3DCollection(triangles, facecolor=(0.75, 0.75, 0.78, 0.25),
                                         edgecolor="none"))
    if len(contacts):
        c = contacts.reshape(-1, 3)
        colours = np.repeat(np.arange(len(contacts)), 4)
        ax.scatter(c[:, 0], c[:, 1], c[:, 2], s=3, c=colours, cmap="viridis", depthshade=False)
    lo, hi = np.asarray(mesh.bounds)
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2
    for axis, set_lim in zip(range(3), (ax.set_xlim, ax.set_ylim, ax.set_zlim)):
        set_lim(centre[axis] - half, centre[axis] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=20, azim=30, vertical_axis="y")  # the models are y-up
    ax.set_title(f"{title}\ncontact points of {shown_grasps} of {total_grasps} force-closure grasps")
    fig.tight_layout()
    fig.savefig(output, dpi=120)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", choices=MODELS, default="stanford-bunny")
    parser.add_argument("--grasps", type=lambda s: int(float(s)), default=10**6,
                        help="number of random grasps (default 10^6; 1e5 is accepted)")
    parser.add_argument("--half-angle", type=float, default=10.0,
                        help="friction cone half-angle in degrees (default 10)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=None, help="default: every core")
    parser.add_argument("--batch", type=int, default=20000,
                        help="grasps per call of the complete test (progress granularity)")
    parser.add_argument("--figure-grasps", type=int, default=1500,
                        help="at most this many force-closure grasps are drawn")
    parser.add_argument("--output", type=Path, default=None,
                        help="figure file (default: <model>-force-closure.png here)")
    args = parser.parse_args(argv)
    if args.grasps < 1 or args.batch < 1:
        parser.error("--grasps and --batch must be positive")
    output = args.output or Path(f"{args.model}-force-closure.png")

    mesh, load_s, _ = timed(load_mesh, args.model)
    (positions, normals), sample_s, _ = timed(sample_grasps, mesh, args.grasps, args.seed,
                                              show_progress=True)
    mu = np.float32(np.tan(np.radians(args.half_angle)))
    print(f"{args.model}: {len(mesh.faces)} triangles, loaded in {load_s:.2f} s; "
          f"{args.grasps} grasps sampled in {sample_s:.2f} s; mu = tan {args.half_angle}° = {mu:.6f}")

    passes, filter_wall, filter_cpu = timed(
        graspspan.filter, positions, normals, mu, threads=args.threads)
    survivors = np.flatnonzero(passes)
    print(f"filter: {len(survivors)} of {args.grasps} pass ({100 * len(survivors) / args.grasps:.2f} %), "
          f"{1e9 * filter_wall / args.grasps:.0f} ns/grasp wall, "
          f"{1e9 * filter_cpu / args.grasps:.0f} ns/grasp CPU (all threads)")

    p, n = positions[survivors], normals[survivors]
    parts = []
    starts = range(0, len(survivors), args.batch)
    wall, cpu = time.perf_counter(), time.process_time()
    for start in progress(starts, len(starts), "complete test"):
        stop = start + args.batch
        parts.append(graspspan.force_closure(p[start:stop], n[start:stop], mu, threads=args.threads))
    exact_wall, exact_cpu = time.perf_counter() - wall, time.process_time() - cpu
    answer = graspspan.ForceClosure(*(
        np.concatenate([getattr(a, name) for a in parts]) if parts
        else np.zeros((0,) + shape, dtype)
        for name, shape, dtype in [("force_closure", (), bool), ("verdict", (), np.uint8),
                                   ("certificate_force", (3,), np.float32),
                                   ("certificate_torque", (3,), np.float32),
                                   ("certificate_origin", (3,), np.float32),
                                   ("witness_contacts", (7,), np.uint8),
                                   ("witness_forces", (7, 3), np.float32),
                                   ("witness_extra_count", (), np.uint8),
                                   ("witness_extra_contacts", (5,), np.uint8),
                                   ("witness_extra_forces", (5, 3), np.float32),
                                   ("witness_extra_weights", (5,), np.float32)]
    ))
    closure = int(answer.force_closure.sum())
    per = 1e9 / max(len(survivors), 1)
    print(f"complete test on the {len(survivors)} survivors: {closure} force closure "
          f"({100 * closure / args.grasps:.2f} % of all grasps), "
          f"{len(survivors) - closure} filter false positives; "
          f"{exact_wall:.2f} s wall, {per * exact_wall:.0f} ns/grasp wall, "
          f"{per * exact_cpu:.0f} ns/grasp CPU")
    checked, held = wrench_certificates_hold(p, n, mu, answer)
    print(f"certificates re-checked in float64: {held} of {checked} hold")

    fc = np.flatnonzero(answer.force_closure)
    shown = fc[np.linspace(0, len(fc) - 1, min(len(fc), args.figure_grasps)).astype(int)] if len(fc) else fc
    save_figure(mesh, p[shown], len(shown), closure,
                f"{args.model}, {args.grasps} random grasps, half-angle {args.half_angle}°", output)
    print(f"figure: {output}")
    return 0 if held == checked else 1


if __name__ == "__main__":
    raise SystemExit(main())
