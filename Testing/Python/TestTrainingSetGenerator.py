"""Training-set generator test (scripts/generate_training_set.py, run by
Debian's /usr/bin/python3 with gmsh and numpy).

Generates three random parts (seeds 2961..2963: a disc with a step, a roof
plane, a slot, a countersunk hole and a drafted pocket; an open tray with
thin walls, a boss and a rib; a box with chamfers, a groove and a slot),
two meshes each (isotropic, CAD-export-like and stretched settings drawn by
the generator), into the build tree, and checks, from the files:
  - the generator's own --check passes; the manifest has the data set's
    columns first (name, part, ...), then the extra ones, 12 rows (3 parts
    x 2 meshes x clean + noisy), every mesh of a part has the part id;
  - every mesh is closed, manifold, consistently oriented and connected,
    its ground-truth pairs are mesh edges (generate_dataset's file check);
  - the triangles are reversed (signed volume < 0) exactly when the
    manifest says so, and both orientations occur;
  - the recorded scale: |signed volume| = scale^3 x the B-rep volume of
    the header (within the generator's volume tolerance for the mesh's
    elements per turn: 5 to 12 %), and the mesh moved back by the
    header's transform (rotation with det +1) has the largest side
    size_mm;
  - every mesh has feature edges, their length / scale is the length of
    the B-rep's sharp curves (chords: -5 % .. 0), equal for both meshes of
    a part within 5 %;
  - a noisy copy keeps triangles and ground truth, its displacement is the
    announced percentage of scale x size_mm;
  - --check-only rejects corrupted copies (a flipped triangle, a wrong
    scale in the manifest, a ground-truth pair that is not a mesh edge);
  - a second run with --jobs 2 gives identical bytes.
"""

import argparse
import filecmp
import json
import os
import shutil
import subprocess
import sys

import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("--generator", required=True)
ap.add_argument("--out", required=True)
args = ap.parse_args()

sys.path.insert(0, os.path.dirname(os.path.abspath(args.generator)))
import generate_dataset as gd  # noqa: E402
import generate_training_set as gt  # noqa: E402

FIRST_SEED, PARTS = 2961, 3
failures = []


def check(cond, what):
    print(("ok    " if cond else "FAIL  ") + what)
    if not cond:
        failures.append(what)


def run(*extra):
    cmd = [sys.executable, args.generator] + list(extra)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    return p.returncode, p.stdout


shutil.rmtree(args.out, ignore_errors=True)
out = os.path.join(args.out, "a")
rc, log = run("--out", out, "--parts", str(PARTS), "--first-seed",
              str(FIRST_SEED), "--check")
print(log)
check(rc == 0, "generator --check exits 0")

with open(os.path.join(out, "manifest.tsv")) as f:
    head = f.readline().rstrip("\n").split("\t")
check(head[:len(gd.MANIFEST_COLUMNS)] == gd.MANIFEST_COLUMNS
      and head[len(gd.MANIFEST_COLUMNS):] == gt.MANIFEST_EXTRA,
      "manifest columns: the data set's, then %s" % ",".join(
          gt.MANIFEST_EXTRA))
rows = gt.read_manifest(os.path.join(out, "manifest.tsv"))
parts = ["rp%04d" % s for s in range(FIRST_SEED, FIRST_SEED + PARTS)]
check(len(rows) == 4 * PARTS, "%d meshes listed (%d)" % (4 * PARTS,
                                                         len(rows)))
check(sorted(set(r["part"] for r in rows)) == parts
      and all(r["name"].startswith(r["part"] + "_m") for r in rows),
      "part ids %s, every mesh named after its part" % ",".join(parts))
check(set(r["variant"] for r in rows) >= {"cadlike", "stretched"}
      and set(r["variant"] for r in rows) & {"frontal", "delaunay"},
      "isotropic, CAD-export-like and stretched meshes drawn (%s)"
      % ",".join(sorted(set(r["variant"] for r in rows))))


def load(name, folder=out):
    V, F = gd.read_off(os.path.join(folder, name + ".off"))
    h, P = gd.read_edges(os.path.join(folder, name + ".edges"))
    return V, F, h, P


def feature_length(V, P, scale):
    """Length of the feature edges P in the part's unit (mm)."""
    return float(np.sum(np.linalg.norm(V[P[:, 0]] - V[P[:, 1]], axis=1))) / scale


def back(V, h):
    """Points moved back to the part's frame by the header's transform."""
    s = float(h["scale"])
    R = np.array([float(x) for x in h["rotation"].split()]).reshape(3, 3)
    t = np.array([float(x) for x in h["translation"].split()])
    return (V - t) @ R / s, R, s


by_name = {r["name"]: r for r in rows}
flen = {}
orientations = set()
for r in rows:
    name = r["name"]
    V, F, h, P = load(name)
    bad, info = gd.check_files(out, name)
    rev = r["reversed"] == "1"
    orientations.add(rev)
    bad = [b for b in bad if not (rev and b.startswith("inward"))]
    check(not bad, "%s: closed, manifold, oriented, connected, ground "
          "truth on mesh edges %s" % (name, bad or ""))
    vol = gd.signed_volume(V, F)
    check((vol < 0) == rev, "%s: %s triangles (signed volume %.3g)" % (
        name, "reversed" if rev else "outward", vol))
    Q, R, s = back(V, h)
    check(abs(np.linalg.det(R) - 1) < 1e-12
          and np.abs(R @ R.T - np.eye(3)).max() < 1e-12
          and 1e-3 <= s <= 1e3 and s == float(r["scale"]),
          "%s: rotation, scale %.4g as in the manifest" % (name, s))
    size = float(r["size_mm"])
    pct = float(r["noise_pct"])
    side = float((Q.max(0) - Q.min(0)).max())
    check(abs(side - size) <= max(1e-9, 0.12 * pct) * size,
          "%s: largest side moved back %.6g mm = size_mm %.6g" % (
              name, side, size))
    check(len(P) > 0, "%s: %d feature edges" % (name, len(P)))
    if pct == 0:
        bvol = float(h["brep_volume_mm3"])
        vtol = gt.volume_tolerance(json.loads(h["mesher_settings"]))
        check(abs(abs(vol) / s ** 3 - bvol) < vtol * bvol,
              "%s: |volume| / scale^3 %.6g mm3 = B-rep volume %.6g (%.3g %%)"
              % (name, abs(vol) / s ** 3, bvol, 100 * vtol))
        L = feature_length(V, P, s)
        Lb = float(h["brep_curves"].split("length ")[1].split()[0])
        check(0.95 * Lb <= L <= Lb * (1 + 1e-6), "%s: feature edges %.6g mm "
              "long, B-rep sharp curves %.6g mm" % (name, L, Lb))
        flen.setdefault(r["part"], []).append(L)
    else:
        V0, F0, _, P0 = load(r["source"])
        check(np.array_equal(F, F0) and np.array_equal(P, P0),
              "%s: triangles and ground truth of %s" % (name, r["source"]))
        rms = 100 * float(np.sqrt(np.mean((V - V0) ** 2))) / (s * size)
        check(abs(rms - pct) < 0.05 * pct, "%s: noise rms %.4g %% of the "
              "part (announced %g %%)" % (name, rms, pct))
check(orientations == {False, True}, "outward and reversed meshes drawn")
for p, L in sorted(flen.items()):
    check(len(L) == 2 and abs(L[0] - L[1]) < 0.05 * max(L),
          "%s: both meshes have the same feature length (%s mm)" % (
              p, ", ".join("%.6g" % x for x in L)))

# the file check rejects corrupted copies (one part: its 4 meshes)
part0 = [r for r in rows if r["part"] == parts[0]]


def corrupted(what, edit, message):
    d = os.path.join(args.out, "bad")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    for r in part0:
        for ext in (".off", ".edges"):
            shutil.copy(os.path.join(out, r["name"] + ext), d)
    rr = [dict(r) for r in part0]
    edit(d, rr)
    gt.write_table(os.path.join(d, "manifest.tsv"), head, rr)
    rc, log = run("--check-only", d)
    check(rc == 1 and message in log, "--check-only rejects %s (%r)" % (
        what, message))


clean0 = part0[0]["name"]


def flip(d, rr):
    V, F = gd.read_off(os.path.join(d, clean0 + ".off"))
    F[0] = F[0, [0, 2, 1]]
    gd.write_off(os.path.join(d, clean0 + ".off"), V, F)


def wrong_scale(d, rr):
    rr[0]["scale"] = "%.17g" % (1.01 * float(rr[0]["scale"]))


def not_an_edge(d, rr):
    V, F = gd.read_off(os.path.join(d, clean0 + ".off"))
    E, _, _ = gd.edge_table(F)
    keys = set(map(tuple, E.tolist()))
    i = next((a, b) for a in range(len(V)) for b in range(a + 1, len(V))
             if (a, b) not in keys)
    path = os.path.join(d, clean0 + ".edges")
    with open(path) as f:
        lines = f.read().splitlines()
    k = next(j for j, x in enumerate(lines) if x and not x.startswith("#"))
    lines[k] = "%d %d" % i
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


corrupted("a flipped triangle", flip, "orientation")
corrupted("a wrong scale in the manifest", wrong_scale, "header scale")
corrupted("a ground-truth pair that is not a mesh edge", not_an_edge,
          "not mesh edges")

# --dense: the dense mesh of the first part, the same part as its other
# meshes (the same sharp curves), at the dense target edge count
dense = os.path.join(args.out, "dense")
rc, log = run("--out", dense, "--parts", "1", "--first-seed",
              str(FIRST_SEED), "--dense", "--check")
check(rc == 0, "--dense --check exits 0")
drows = gt.read_manifest(os.path.join(dense, "manifest.tsv")) if rc == 0 \
    else []
dclean = [r for r in drows if float(r["noise_pct"]) == 0]
check(len(drows) == 2 and len(dclean) == 1
      and dclean[0]["name"] == "%s_m%d" % (parts[0], gt.DENSE_MESH)
      and dclean[0]["variant"] == "dense",
      "--dense writes %s_m%d, clean and noisy (%s)" % (
          parts[0], gt.DENSE_MESH, ",".join(r["name"] for r in drows)))
if dclean:
    lo_edges = gt.DENSE_TARGET_EDGES[0]
    check(int(dclean[0]["edges"]) >= 0.8 * lo_edges
          and int(dclean[0]["edges"]) > 4 * max(
              int(r["edges"]) for r in part0),
          "the dense mesh has %s edges (target >= %d, the part's other "
          "meshes %s)" % (dclean[0]["edges"], lo_edges,
                          ",".join(r["edges"] for r in part0
                                   if float(r["noise_pct"]) == 0)))
    Vd, _, hd, Pd = load(dclean[0]["name"], dense)
    Ld = feature_length(Vd, Pd, float(hd["scale"]))
    L0 = flen[parts[0]]
    check(abs(Ld - max(L0)) < 0.05 * max(L0),
          "the dense mesh is the same part: feature edges %.6g mm long "
          "(the other meshes %s mm)" % (Ld, ", ".join("%.6g" % x
                                                       for x in L0)))

# determinism, whatever the number of jobs
out2 = os.path.join(args.out, "b")
rc, log = run("--out", out2, "--parts", str(PARTS), "--first-seed",
              str(FIRST_SEED), "--jobs", "2")
files = sorted(os.listdir(out))
same = rc == 0 and files == sorted(os.listdir(out2)) and all(
    filecmp.cmp(os.path.join(out, f), os.path.join(out2, f), shallow=False)
    for f in files)
check(same, "a second run (--jobs 2) gives identical bytes (%d files)"
      % len(files))

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
