#!/usr/bin/env python3
"""Independent oracle for the certified Ferrari-Canny interval of graspspan.

The measure is the one of Ferrari & Canny, "Planning optimal grasps" (ICRA
1992): epsilon is the radius of the largest ball about the origin inside the
convex hull W of the contact wrench disks
    D_i = {(f, (p_i - c) x f / L) : f = n_i + t, t orthogonal to n_i, |t| <= mu_i}.

For every grasp of a dump written by `cargo run --release --example
quality_dump` (grasp data, reference point c, torque scale L and the library's
interval [lower, upper]), this script builds, from the grasp data alone,
pyramids inscribed in every disk (m vertices at radius mu) and circumscribed
about it (m vertices at radius mu / cos(pi/m)), and asks qhull
(scipy.spatial.ConvexHull, default options; 'QJ' is never used) for the
smallest facet distance of each hull: the inscribed hull lies inside W, so its
epsilon is a lower bound `lo_m`; the circumscribed hull contains W, so its
epsilon is an upper bound `hi_m` (0 where the origin is not interior).

A violation is any of
  - a force-closure interval that misses a bracket [lo_m, hi_m], m in SIDES;
  - a force-closure interval not inside the 64-sided bracket widened by its
    width on each side;
  - a grasp the library calls not force closure with lower or upper != 0,
    or whose inscribed 64-sided hull has the origin deeper inside than the
    library's certificate slack allows (lo_64 > SLACK * size).
Rounding allowance of the comparisons: 1e-9 relative plus 1e-12 absolute
(qhull's own facet distances are accurate to about 1e-13 here).

Usage: quality_oracle.py DUMP [--limit N] [--sides 16,32] [--sparse-sides 64]
       [--save-brackets FILE] [--brackets FILE]
       [--sparse-every 8] [--jobs 2] [--time-qhull 8,32] [--reference-quality FILE]
The sparse sides (qhull on 4 x 64 = 256 points in 6D takes about 3 s per hull
here, 32 sides 0.3 s, 16 sides 0.03 s) are computed for every Nth
force-closure grasp only; "inside the 64-gon bracket" is checked there.
"""
import argparse
import math
import sys
import time

import numpy as np
from scipy.spatial import ConvexHull
from scipy.spatial import QhullError

REL = 1e-9
ABS = 1e-12
# The complete test's rejections hold within the kernel's magnitude band
# (CERTIFICATE_SLACK = 1e-5 of the wrench set's size).
SLACK = 1e-5
MESHES = ("stanford-bunny", "teapot", "spot", "rocker-arm")


def parse_dump(path):
    rows = []
    with open(path) as f:
        for line in f:
            t = line.split()
            if len(t) != 11 + 28:
                continue
            rows.append({
                "source": t[0],
                "index": int(t[1]),
                "fc": t[2] == "1",
                "exit": int(t[3]),
                "iterations": int(t[4]),
                "lower": float(t[5]),
                "upper": float(t[6]),
                "center": np.array([float(x) for x in t[7:10]]),
                "scale": float(t[10]),
                "contacts": np.array([float(x) for x in t[11:]]).reshape(4, 7),
                # The grasp and its convention as written: the brackets
                # depend on nothing else (see --save-brackets).
                "key": " ".join(t[7:]),
            })
    return rows


def tangent_frame(n):
    a = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = np.cross(n, a)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(n, e1)
    return e1, e2


def pyramid_wrenches(row, sides, radius_factor):
    """4*sides wrenches: pyramid edges (f = n + r (cos, sin)) of every disk."""
    c, L = row["center"], row["scale"]
    out = []
    phi = 2.0 * math.pi * np.arange(sides) / sides
    for k in range(4):
        p = row["contacts"][k, 0:3]
        n = row["contacts"][k, 3:6]
        n = n / np.linalg.norm(n)
        mu = row["contacts"][k, 6]
        e1, e2 = tangent_frame(n)
        r = mu * radius_factor
        f = n[None, :] + r * (np.cos(phi)[:, None] * e1[None, :] + np.sin(phi)[:, None] * e2[None, :])
        tau = np.cross((p - c) / L, f)
        out.append(np.hstack([f, tau]))
    return np.vstack(out)


def hull_epsilon(points):
    """Smallest facet distance of the hull from the origin; 0 if not interior
    (or if qhull finds the points flat: no interior at all)."""
    try:
        hull = ConvexHull(points)
    except QhullError:
        return 0.0
    # equations: unit normal . x + offset <= 0 inside; distance = -offset.
    d = -hull.equations[:, -1]
    return max(0.0, float(d.min()))


def bracket(row, sides):
    lo = hull_epsilon(pyramid_wrenches(row, sides, 1.0))
    hi = hull_epsilon(pyramid_wrenches(row, sides, 1.0 / math.cos(math.pi / sides)))
    return lo, hi


def size_of(row):
    """Largest wrench norm of the disks (the scale of the slack)."""
    c, L = row["center"], row["scale"]
    s = 0.0
    for k in range(4):
        p = row["contacts"][k, 0:3]
        mu = row["contacts"][k, 6]
        s = max(s, math.sqrt(1 + mu * mu) * (1 + np.linalg.norm((p - c) / L)))
    return s


def check(row, sides, cached=None):
    """List of violation strings for one grasp, and its brackets (those of
    `cached`, brackets saved by an earlier run on the same grasp data, where
    it has every side needed)."""
    bad = []
    lower, upper = row["lower"], row["upper"]
    name = f'{row["source"]} {row["index"]}'
    if not row["fc"]:
        # Only the inscribed hull matters: it must not hold the origin
        # deeper than the certificate slack.
        m = max(sides)
        if cached and m in cached:
            lo = cached[m][0]
        else:
            lo = hull_epsilon(pyramid_wrenches(row, m, 1.0))
        if lower != 0.0 or upper != 0.0:
            bad.append(f"{name}: not force closure but interval [{lower}, {upper}]")
        if lo > SLACK * size_of(row):
            bad.append(f"{name}: not force closure but inscribed {m}-gon epsilon {lo}")
        return bad, {m: (lo, float("nan"))}
    brackets = {m: cached[m] if cached and m in cached else bracket(row, m) for m in sides}
    if not (lower <= upper):
        bad.append(f"{name}: empty interval [{lower}, {upper}]")
    for m, (lo, hi) in brackets.items():
        allow = REL * max(hi, upper) + ABS
        if lower > hi + allow or upper < lo - allow:
            bad.append(f"{name}: [{lower:.9g}, {upper:.9g}] misses the {m}-gon bracket [{lo:.9g}, {hi:.9g}]")
    m = max(sides)
    if m >= 64:
        lo, hi = brackets[m]
        w = hi - lo
        allow = REL * hi + ABS
        if lower < lo - w - allow or upper > hi + w + allow:
            bad.append(f"{name}: [{lower:.9g}, {upper:.9g}] not within the {m}-gon bracket [{lo:.9g}, {hi:.9g}] widened by {w:.3g}")
    return bad, brackets


def check_task(task):
    row, sides, cached = task
    return check(row, sides, cached)


def load_brackets(path):
    """Brackets saved by --save-brackets: one line `side lo hi | key`."""
    saved = {}
    with open(path) as f:
        for line in f:
            head, _, key = line.rstrip("\n").partition(" | ")
            t = head.split()
            if len(t) == 3 and key:
                saved.setdefault(key, {})[int(t[0])] = (float(t[1]), float(t[2]))
    return saved


def time_qhull(rows, sides, repeats=1):
    times = []
    for row in rows:
        pts = pyramid_wrenches(row, sides, 1.0)
        t0 = time.process_time()
        for _ in range(repeats):
            hull_epsilon(pts)
        times.append((time.process_time() - t0) / repeats)
    return float(np.median(times)) if times else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dump")
    ap.add_argument("--limit", type=int, default=0, help="check at most N grasps (0: all)")
    ap.add_argument("--sides", default="16,32", help="bracket sides for every grasp")
    ap.add_argument("--sparse-sides", default="64", help="bracket sides for every Nth force-closure grasp")
    ap.add_argument("--sparse-every", type=int, default=8)
    ap.add_argument("--jobs", type=int, default=1, help="worker processes")
    ap.add_argument("--select", default="", help="qhull-check only rows whose source matches this regex")
    ap.add_argument("--time-qhull", default="", help="pyramid sides to time qhull at, e.g. 8,32")
    ap.add_argument("--time-limit", type=int, default=200, help="grasps timed per side count")
    ap.add_argument("--save-brackets", default="",
                    help="write every bracket computed to FILE, to reuse with --brackets")
    ap.add_argument("--brackets", default="",
                    help="brackets saved by --save-brackets on the same grasp data: qhull runs only "
                         "for the sides they lack (the intervals are checked anew)")
    ap.add_argument("--reference-quality", default="",
                    help="the reference set's quality.txt (index lo32 hi32 lo64 hi64) to check too")
    a = ap.parse_args()
    sides = [int(s) for s in a.sides.split(",") if s]
    sparse = [int(s) for s in a.sparse_sides.split(",") if s]
    rows = parse_dump(a.dump)
    saved = load_brackets(a.brackets) if a.brackets else {}
    if a.limit:
        rows = rows[: a.limit]
    tasks = []
    k = 0
    import re
    checked = [r for r in rows if re.search(a.select, r["source"])] if a.select else rows
    for row in checked:
        use = list(sides)
        if row["fc"]:
            if sparse and a.sparse_every > 0 and k % a.sparse_every == 0:
                use += sparse
            k += 1
        tasks.append((row, sorted(set(use)), saved.get(row["key"])))
    violations = []
    inside = 0
    narrower = 0
    sparse_checked = 0
    fc = 0
    t0 = time.process_time()
    wall0 = time.time()
    if a.jobs > 1:
        import multiprocessing
        with multiprocessing.Pool(a.jobs) as pool:
            results = pool.map(check_task, tasks, chunksize=4)
    else:
        results = [check_task(t) for t in tasks]
    if a.save_brackets:
        with open(a.save_brackets, "w") as f:
            for (row, _, _), (_, brackets) in zip(tasks, results):
                for m, (lo, hi) in sorted(brackets.items()):
                    f.write(f"{m} {lo!r} {hi!r} | {row['key']}\n")
    for (row, use, _), (bad, brackets) in zip(tasks, results):
        violations += bad
        if row["fc"]:
            fc += 1
            m = max(use)
            if m >= 64:
                sparse_checked += 1
                lo, hi = brackets[m]
                if row["lower"] >= lo * (1 - REL) - ABS and row["upper"] <= hi * (1 + REL) + ABS:
                    inside += 1
                if row["upper"] - row["lower"] <= hi - lo:
                    narrower += 1
    elapsed = time.process_time() - t0
    if a.reference_quality:
        by_index = {r["index"]: r for r in rows if not r["source"] in MESHES}
        with open(a.reference_quality) as f:
            for line in f:
                t = line.split()
                if len(t) != 5 or int(t[0]) not in by_index:
                    continue
                r = by_index[int(t[0])]
                for lo, hi in ((float(t[1]), float(t[2])), (float(t[3]), float(t[4]))):
                    if lo < 0 or hi < 0:
                        continue
                    allow = REL * max(hi, r["upper"]) + 1e-9
                    if r["lower"] > hi + allow or r["upper"] < lo - allow:
                        violations.append(f'reference {t[0]}: [{r["lower"]}, {r["upper"]}] misses the stored bracket [{lo}, {hi}]')
    print(f"grasps checked: {len(checked)} ({fc} force closure), qhull brackets at {sides} sides "
          f"(+{sparse} on every {a.sparse_every}th force-closure grasp), {time.time() - wall0:.0f} s wall")
    if sparse:
        print(f"force-closure intervals inside the {sparse}-gon bracket: {inside}/{sparse_checked}; "
              f"no wider than it: {narrower}/{sparse_checked}")
    exits = {}
    for r in checked:
        if r["fc"]:
            exits[r["exit"]] = exits.get(r["exit"], 0) + 1
    print("exits of force-closure grasps (0 converged, 1 capacity, 2 iteration cap, 3 degenerate):", dict(sorted(exits.items())))
    if a.time_qhull:
        timed = [r for r in rows if r["fc"] and r["source"] in MESHES][: a.time_limit]
        for m in [int(s) for s in a.time_qhull.split(",") if s]:
            med = time_qhull(timed, m)
            print(f"qhull on {m}-sided inscribed pyramids: median {med * 1e3:.2f} ms CPU per force-closure grasp ({len(timed)} grasps)")
    print(f"violations: {len(violations)}")
    for v in violations[:50]:
        print("  " + v)
    return 1 if violations else 0


if __name__ == "__main__":
    sys.exit(main())
