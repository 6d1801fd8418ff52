#!/usr/bin/python3
"""Localisation bound: how well can any edge labelling do on a noisy mesh?

The ground truth of a noisy copy (scripts/generate_dataset.py, `_noiseS`)
is that of its clean original: the mesh edges that lie on a B-rep curve
before the vertices moved.  Where the noise is a large fraction of the edge
length, the crease edges and their neighbours one row away are mixed up by
the noise itself.  This script measures how far by an oracle that knows
the true feature curves exactly (the clean original's feature edges) and
looks at the noisy mesh only through the positions of its vertices:

  score(e) = -(largest distance of the noisy edge's points, its endpoints
             and the points at 1/4, 1/2 and 3/4, to the true curves) / mean
             edge length - alpha (1 - |cos|),

with cos the cosine between the noisy edge and the nearest true curve
segment.  The bound is the best F1 over every threshold of that score and
over alpha in ALPHAS.  It is an oracle, not a proof: a labelling that used
the mesh's connectivity (chains of edges) could in principle beat it; none
of the project's methods sees more than the noisy mesh.

  /usr/bin/python3 scripts/localisation-bound.py [--jobs N] [--csv FILE]
      DIR_OR_NOISY_OFF...

A directory stands for every NAME_noiseS.off in it with its NAME_noiseS.edges;
the clean original is read from the "noisy copy of SOURCE.off" line of the
edges header, in the same directory.  Prints one row per mesh (noise %,
its sigma over the mean edge length, bound F1), then the mean bound per noise
level.  See docs/evaluation.md, "What the noise allows".
"""

import argparse
import concurrent.futures
import os
import re
import sys

import numpy as np
from scipy.spatial import cKDTree

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import generate_dataset as gd  # noqa: E402  (read_off, read_edges, normalize_points)

ALPHAS = (0.0, 0.25, 0.5, 1.0, 2.0)
SAMPLES_PER_TRUE_EDGE = 17  # a curve sample every 1/16 of a true edge
EDGE_POINTS = (0.0, 0.25, 0.5, 0.75, 1.0)
SOURCE_RE = re.compile(r"#\s*noisy copy of (\S+)\.off")
NOISY_OFF_RE = re.compile(r"_noise([0-9.]+)\.off$")  # NAME_noiseS.off, S in %


def source_of(truth_path):
    """Clean original (OFF path) named by a noisy copy's edges header."""
    with open(truth_path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            m = SOURCE_RE.match(line.strip())
            if m:
                return os.path.join(os.path.dirname(truth_path), m.group(1) + ".off")
    raise RuntimeError("%s: no 'noisy copy of SOURCE.off' line in its header" % truth_path)


def best_f1(score, truth):
    """Best F1 over every threshold of score. Equal scores are taken in
    edge order, so a threshold may split a tie: an oracle's figure may be
    that much optimistic, never pessimistic."""
    order = np.argsort(-score, kind="mergesort")
    tp = np.cumsum(truth[order])
    labelled = np.arange(1, len(score) + 1)
    return float((2.0 * tp / (labelled + truth.sum())).max())


def bound(noisy_off):
    truth_path = noisy_off[:-4] + ".edges"
    _, pairs = gd.read_edges(truth_path)
    clean_off = source_of(truth_path)
    V0, F0 = gd.read_off(clean_off)
    V1, F1 = gd.read_off(noisy_off)
    if F0.shape != F1.shape or (F0 != F1).any() or V0.shape != V1.shape:
        raise RuntimeError("%s: triangles differ from those of %s" % (noisy_off, clean_off))
    V0 = gd.normalize_points(V0)  # the frame of the noisy copy
    E = gd.edge_table(F0)[0]
    true_keys = set(map(tuple, np.sort(pairs, axis=1).tolist()))
    truth = np.array([(int(a), int(b)) in true_keys for a, b in E])
    mean_edge = float(np.linalg.norm(V0[E[:, 1]] - V0[E[:, 0]], axis=1).mean())
    # sigma per coordinate, as the noise is specified (docs/dataset.md)
    noise_over_edge = float(np.sqrt(((V1 - V0) ** 2).mean()) / mean_edge)
    row = dict(name=os.path.basename(noisy_off)[:-4], edges=len(E),
               feature_edges=int(truth.sum()), noise_over_edge=noise_over_edge)
    if not truth.any():
        row["bound_f1"] = None
        return row
    T = E[truth]
    t = np.linspace(0.0, 1.0, SAMPLES_PER_TRUE_EDGE)[:, None, None]
    samples = (V0[T[:, 0]][None] * (1 - t) + V0[T[:, 1]][None] * t).reshape(-1, 3)
    segment_of_sample = np.tile(np.arange(len(T)), SAMPLES_PER_TRUE_EDGE)
    tree = cKDTree(samples)
    a, b = V1[E[:, 0]], V1[E[:, 1]]
    distance = np.zeros(len(E))
    for f in EDGE_POINTS:
        distance = np.maximum(distance, tree.query(a * (1 - f) + b * f)[0])
    _, nearest = tree.query(0.5 * (a + b))
    tangent = V0[T[:, 1]] - V0[T[:, 0]]
    tangent /= np.linalg.norm(tangent, axis=1)[:, None]
    direction = b - a
    direction /= np.maximum(np.linalg.norm(direction, axis=1), 1e-300)[:, None]
    cosine = np.abs((direction * tangent[segment_of_sample[nearest]]).sum(1))
    row["bound_f1"] = max(best_f1(-distance / mean_edge - alpha * (1.0 - cosine), truth)
                          for alpha in ALPHAS)
    return row


def noisy_meshes(paths):
    out = []
    for p in paths:
        if os.path.isdir(p):
            out += sorted(os.path.join(p, f) for f in os.listdir(p)
                          if NOISY_OFF_RE.search(f)
                          and os.path.isfile(os.path.join(p, f[:-4] + ".edges")))
        elif NOISY_OFF_RE.search(p) and os.path.isfile(p):
            out.append(p)
        else:
            raise RuntimeError("%s: not a directory or a NAME_noiseS.off file" % p)
    return out


def bounds(meshes, jobs):
    """bound() of every mesh, printed as it comes."""
    rows = []
    with concurrent.futures.ProcessPoolExecutor(max(1, jobs)) as ex:
        for path, row in zip(meshes, ex.map(bound, meshes)):
            row["noise_pct"] = float(NOISY_OFF_RE.search(path).group(1))
            rows.append(row)
            f1 = "-" if row["bound_f1"] is None else "%.4f" % row["bound_f1"]
            print("%-60s noise %5g %%  sigma/edge %6.3f  bound F1 %s" % (
                row["name"], row["noise_pct"], row["noise_over_edge"], f1), flush=True)
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("paths", nargs="+", metavar="DIR_OR_NOISY_OFF")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--csv", help="write the rows to this CSV file")
    a = ap.parse_args(argv)
    try:
        meshes = noisy_meshes(a.paths)
    except RuntimeError as e:
        print("localisation-bound: %s" % e, file=sys.stderr)
        return 2
    if not meshes:
        print("localisation-bound: no noisy mesh (NAME_noiseS.off with its .edges) given",
              file=sys.stderr)
        return 2
    try:
        rows = bounds(meshes, a.jobs)
    except (RuntimeError, OSError, ValueError) as e:
        print("localisation-bound: %s" % e, file=sys.stderr)
        return 2
    levels = sorted({r["noise_pct"] for r in rows})
    for level in levels:
        v = [r["bound_f1"] for r in rows if r["noise_pct"] == level and r["bound_f1"] is not None]
        if v:
            print("noise %g %%: mean bound F1 %.4f over %d meshes" % (level, sum(v) / len(v), len(v)))
    if a.csv:
        with open(a.csv, "w", newline="\n") as f:
            f.write("name,noise_pct,edges,feature_edges,noise_over_edge,bound_f1\n")
            for r in rows:
                f.write("%s,%g,%d,%d,%.6f,%s\n" % (
                    r["name"], r["noise_pct"], r["edges"], r["feature_edges"],
                    r["noise_over_edge"], "" if r["bound_f1"] is None else "%.6f" % r["bound_f1"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
