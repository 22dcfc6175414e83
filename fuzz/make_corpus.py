#!/usr/bin/env python3
"""Writes the starting corpus of every fuzz target under fuzz/corpus/<target>/.

Seeds: a few grasps of every family of the reference set (tests/data: the
degenerate-* catalogue, collinear, fan-plane-edge, near-* boundary grasps and
typical ones), the bad grasps of bad.txt, and hand-made bit patterns the
reference set cannot spell (NaN payloads, subnormals, -0.0, f32::MAX,
huge friction). Each seed is encoded in the byte layout its target decodes
(see fuzz/src/lib.rs and each target): f32 little-endian bit patterns,
preceded by the target's control bytes.

Deterministic: run `python3 fuzz/make_corpus.py` from the repository root;
it rewrites the corpus directories (about 100 files per target).
"""

import os
import shutil
import struct
from collections import defaultdict

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "tests", "data")
OUT = os.path.join(ROOT, "fuzz", "corpus")
PER_FAMILY = 4
BAD_SEEDS = 16


def f32_bits(text):
    """The f32 bit pattern of a decimal printed with 9 significant digits."""
    return struct.unpack("<I", struct.pack("<f", float(text)))[0]


def read_grasps(name):
    with open(os.path.join(DATA, name)) as f:
        return [[f32_bits(t) for t in line.split()] for line in f if line.strip()]


def reference_seeds():
    grasps = read_grasps("grasps.txt")
    with open(os.path.join(DATA, "labels.txt")) as f:
        families = [line.split()[0] for line in f if line.strip()]
    chosen = defaultdict(list)
    for g, fam in zip(grasps, families):
        if len(chosen[fam]) < PER_FAMILY:
            chosen[fam].append(g)
    seeds = [g for fam in sorted(chosen) for g in chosen[fam]]
    return seeds + read_grasps("bad.txt")[:BAD_SEEDS]


def bits(x):
    return struct.unpack("<I", struct.pack("<f", x))[0]


def handmade_seeds():
    """Tetrahedron grasps with one exotic bit pattern in each field kind."""
    tetra = [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]
    base = []
    for p in tetra:
        base += [bits(x) for x in p] + [bits(-x) for x in p] + [bits(0.5)]
    exotic = [
        0x7FC00001,  # quiet NaN with a payload
        0xFFA00000,  # signalling-looking negative NaN
        0x7F800000,  # +inf
        0x80000000,  # -0.0
        0x00000001,  # smallest subnormal
        0x807FFFFF,  # largest negative subnormal
        0x7F7FFFFF,  # f32::MAX
        0xFF7FFFFF,  # -f32::MAX
        0x00800000,  # smallest normal
        0x3F800001,  # 1 + ulp
    ]
    seeds = [list(base)]
    for field, value in [(0, exotic[0]), (3, exotic[1]), (6, exotic[2]), (6, exotic[3]),
                         (10, exotic[4]), (3, exotic[5]), (7, exotic[6]), (14, exotic[7]),
                         (20, exotic[8]), (27, exotic[9])]:
        g = list(base)
        g[field] = value
        seeds.append(g)
    # Whole-grasp scalings: subnormal normals, huge positions, huge friction.
    g = list(base)
    for k in range(4):
        g[7 * k + 3:7 * k + 6] = [bits(x * 1e-40) for x in (-1, -1, -1)]
    seeds.append(g)
    g = list(base)
    for k in range(4):
        g[7 * k:7 * k + 3] = [bits(x * 1e38) for x in tetra[k]]
    seeds.append(g)
    g = list(base)
    for k in range(4):
        g[7 * k + 6] = bits(1e30)
    seeds.append(g)
    # Zero normal (both signs of zero).
    g = list(base)
    g[3:6] = [0x80000000, 0, 0x80000000]
    seeds.append(g)
    return seeds


def pack(words):
    return struct.pack("<%dI" % len(words), *words)


def encodings(grasp):
    """(target, bytes) for one 28-word grasp."""
    g = pack(grasp)
    contact = [grasp[7 * k:7 * k + 7] for k in range(4)]
    origin = grasp[0:3]
    out = [("filter", g), ("filter_report", g), ("force_closure", g),
           ("filter_batch", bytes([1]) + g), ("filter_batch", bytes([4]) + g * 4)]
    for count in (3, 4):
        body = pack([w for c in contact[:count] for w in c])
        out.append(("forces_span", bytes([count]) + body))
        out.append(("torques_span", bytes([count]) + pack(origin) + body))
    out.append(("force_closure_gjk", bytes([0]) + pack([29]) + g))  # 3 + 29 = 32 facets
    out.append(("verifiers", pack([0]) + bytes([4]) + pack(grasp[3:6] * 2 + origin) + g))
    return out


def control_seeds():
    """Counts and codes at and beyond the edges of the contract."""
    g = pack(handmade_seeds()[0])
    c = g[:28]
    return [
        ("filter_batch", bytes([0x80])),  # count 0 with NULL arrays
        ("filter_batch", bytes([0])),
        ("forces_span", bytes([0])),
        ("forces_span", bytes([5]) + c * 5),
        ("torques_span", bytes([0]) + pack([0, 0, 0])),
        ("torques_span", bytes([5]) + pack([0, 0, 0]) + c * 5),
        ("torques_span", bytes([4]) + pack([0x7FC00000, 0, 0]) + g),
        ("force_closure_gjk", bytes([1]) + pack([2]) + g),
        ("force_closure_gjk", bytes([1]) + pack([65]) + g),
        ("force_closure_gjk", bytes([1]) + pack([0xFFFFFFFF]) + g),
        ("force_closure_gjk", bytes([0]) + pack([0]) + g),  # 3 facets
        ("force_closure_gjk", bytes([0]) + pack([61]) + g),  # 64 facets
        ("verifiers", pack([6]) + bytes([0]) + pack([0] * 9)),
        ("verifiers", pack([0xFFFFFFFF]) + bytes([5]) + pack([0] * 9) + c * 5),
    ]


def main():
    if os.path.isdir(OUT):
        shutil.rmtree(OUT)
    counts = defaultdict(int)
    seeds = reference_seeds() + handmade_seeds()
    items = [e for s in seeds for e in encodings(s)] + control_seeds()
    for target, data in items:
        d = os.path.join(OUT, target)
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, "seed-%04d" % counts[target]), "wb") as f:
            f.write(data)
        counts[target] += 1
    total = sum(len(d) for _, d in items)
    for t in sorted(counts):
        print("%-18s %4d seeds" % (t, counts[t]))
    print("total %d bytes" % total)


if __name__ == "__main__":
    main()
