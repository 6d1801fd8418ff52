#!/usr/bin/env python3
"""Checks that `featurelines detect` gives the same feature edges on a mesh
and on copies of it that do not change the surface.

For every OFF mesh given (with NAME.edges beside it, F1 is reported too),
the copies are: every triangle reversed; a random third of the triangles
reversed (inconsistent winding); a random rotation; a translation by 1000
times the part's size; uniform scales by 1e-4 and 1e4; vertices and
triangles shuffled. Each copy is run through `detect` with each method
asked for, its feature edges mapped back to the original vertex ids and
compared with those of the original mesh: the count of edges whose label
differs and the F1 difference. Exit status 1 when a copy differs by more
than --max-f1-change in F1 (docs/features.md, "Invariance").

    /usr/bin/python3 scripts/invariance-check.py build/realcad/*_iso.off --jobs 2
"""
import argparse
import concurrent.futures
import os
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
METHODS = ["svm-graphcut", "dihedral-graphcut", "threshold"]


def read_off(path):
    with open(path) as f:
        words = [w for line in f for w in line.split("#", 1)[0].split()]
    if not words or words[0] != "OFF":
        raise ValueError(f"{path}: not an OFF file")
    nv, nf = int(words[1]), int(words[2])
    points = np.array(words[4:4 + 3 * nv], dtype=float).reshape(nv, 3)
    faces, k = [], 4 + 3 * nv
    for _ in range(nf):
        n = int(words[k])
        if n != 3:
            raise ValueError(f"{path}: face with {n} vertices")
        faces.append([int(w) for w in words[k + 1:k + 4]])
        k += 4
    return points, np.array(faces, dtype=np.int64)


def write_off(path, points, faces):
    with open(path, "w") as f:
        f.write(f"OFF\n{len(points)} {len(faces)} 0\n")
        np.savetxt(f, points, fmt="%.17g")
        np.savetxt(f, np.hstack([np.full((len(faces), 1), 3), faces]), fmt="%d")


def random_rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q *= np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


def copies(points, faces, rng):
    """(name, points, faces, old id of every new vertex)."""
    identity = np.arange(len(points))
    size = float(np.linalg.norm(points.max(0) - points.min(0)))
    yield "reversed", points, faces[:, ::-1], identity
    flip = rng.random(len(faces)) < 1.0 / 3.0
    mixed = faces.copy()
    mixed[flip] = mixed[flip][:, ::-1]
    yield "mixed winding", points, mixed, identity
    yield "rotated", points @ random_rotation(rng).T, faces, identity
    yield "translated", points + 1000.0 * size * np.array([1.0, -0.7, 0.3]), faces, identity
    yield "scaled 1e-4", points * 1e-4, faces, identity
    yield "scaled 1e4", points * 1e4, faces, identity
    order = rng.permutation(len(points))  # new vertex i is old vertex order[i]
    new_id = np.empty_like(order)
    new_id[order] = np.arange(len(order))
    shuffled = new_id[faces][rng.permutation(len(faces))]
    yield "renumbered", points[order], shuffled, order


def feature_edges(cli, mesh, method, out, old_id):
    """Feature edges of detect, as sorted pairs of original vertex ids."""
    run = subprocess.run([cli, "detect", mesh, "-o", out, "--method", method, "--threads", "1"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        raise RuntimeError(f"detect {mesh} --method {method}: {run.stderr.strip()}")
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(out)
    reader.Update()
    lines = reader.GetOutput().GetLines()
    pairs = vtk_to_numpy(lines.GetConnectivityArray()).reshape(-1, 2) if lines.GetNumberOfCells() else \
        np.zeros((0, 2), dtype=np.int64)
    pairs = np.sort(old_id[pairs], axis=1)
    return {(int(a), int(b)) for a, b in pairs}


def read_truth(path):
    truth = set()
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            a, b = map(int, line.split()[:2])
            truth.add((min(a, b), max(a, b)))
    return truth


def f1(found, truth):
    if truth is None:
        return float("nan")
    tp = len(found & truth)
    return 2.0 * tp / max(1, len(found) + len(truth))


def check_mesh(args, mesh):
    name = os.path.splitext(os.path.basename(mesh))[0]
    truth_file = os.path.splitext(mesh)[0] + ".edges"
    truth = read_truth(truth_file) if os.path.exists(truth_file) else None
    points, faces = read_off(mesh)
    rng = np.random.default_rng(args.seed)
    rows = []
    with tempfile.TemporaryDirectory() as work:
        out = os.path.join(work, "out.vtp")
        reference = {m: feature_edges(args.cli, mesh, m, out, np.arange(len(points)))
                     for m in args.methods}
        for label, p, t, old_id in copies(points, faces, rng):
            copy = os.path.join(work, "copy.off")
            write_off(copy, p, t)
            for m in args.methods:
                found = feature_edges(args.cli, copy, m, out, old_id)
                rows.append((name, label, m, len(found ^ reference[m]), len(reference[m]),
                             f1(found, truth) - f1(reference[m], truth)))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("meshes", nargs="+", help="OFF meshes (NAME.edges beside them for F1)")
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "bin", "featurelines"))
    ap.add_argument("--methods", default=",".join(METHODS), help="comma-separated methods")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=1, help="meshes checked at once")
    ap.add_argument("--max-f1-change", type=float, default=0.005)
    args = ap.parse_args()
    args.methods = args.methods.split(",")
    worst = 0.0
    print("| mesh | copy | method | edges labelled differently | feature edges | F1 change |")
    print("|---|---|---|---:|---:|---:|")
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for rows in pool.map(lambda m: check_mesh(args, m), args.meshes):
            for name, label, m, differ, total, change in rows:
                print(f"| {name} | {label} | {m} | {differ} | {total} | {change:+.4f} |", flush=True)
                if not np.isnan(change):
                    worst = max(worst, abs(change))
    print(f"\nlargest F1 change: {worst:.4f} (allowed {args.max_f1_change})")
    return 1 if worst > args.max_f1_change else 0


if __name__ == "__main__":
    sys.exit(main())
