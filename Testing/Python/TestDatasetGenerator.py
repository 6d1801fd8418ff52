"""Data set generator test (scripts/generate_dataset.py, run by Debian's
/usr/bin/python3 with gmsh and numpy).

Generates a tiny subset (box, cylinder, sphere; coarse and CAD-export-like
meshes; one noise level) into the build tree and checks its output against
numbers known from the construction of the parts:
  - box 60x40x30: the feature edges are exactly the mesh edges lying on its
    12 B-rep edges (both end points on the same box edge), their total
    length is 4 (60 + 40 + 30) = 520, and they are exactly the edges whose
    two triangles are not coplanar;
  - cylinder R15 H50: the feature edges are the two rim polygons (end
    points on z = 0 or 50 at radius 15), total length within 1 % of 4 pi R;
  - sphere: no feature edge;
  - the noisy copy keeps the triangles and the ground truth, is normalised
    and displaced by the announced sigma;
  - the file check (--check-only) accepts the output and rejects corrupted
    copies (a flipped triangle, a ground-truth pair that is not a mesh edge,
    a duplicated point, an open surface);
  - the output is deterministic (a second run gives identical bytes);
  - with --cli, `featurelines evaluate --method threshold` reads the files
    and finds precision = recall = 1 on the clean box.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys

import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("--generator", required=True)
ap.add_argument("--out", required=True)
ap.add_argument("--cli")
args = ap.parse_args()

sys.path.insert(0, os.path.dirname(os.path.abspath(args.generator)))
import generate_dataset as gd  # noqa: E402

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


out = args.out
shutil.rmtree(out, ignore_errors=True)
rc, log = run("--out", out, "--parts", "box,cylinder,sphere",
              "--variants", "coarse,cadlike", "--noise", "0.5", "--check")
print(log)
check(rc == 0, "generator --check exits 0")

rows = gd.read_manifest(os.path.join(out, "manifest.tsv"))
names = [r["name"] for r in rows]
check(len(rows) == 12, "manifest lists 3 parts x 2 variants x (clean + 1 "
      "noisy) = 12 meshes (%d)" % len(rows))
check("box_cadlike_noise0.5" in names, "noisy copy named NAME_noise0.5")


def load(name):
    V, F = gd.read_off(os.path.join(out, name + ".off"))
    _, P = gd.read_edges(os.path.join(out, name + ".edges"))
    return V, F, P


def lengths(V, P):
    return np.linalg.norm(V[P[:, 0]] - V[P[:, 1]], axis=1)


for variant in ("coarse", "cadlike"):
    # box: the 12 B-rep edges
    V, F, P = load("box_" + variant)
    E, inc, _ = gd.edge_table(F)
    ext = np.array([60.0, 40.0, 30.0])
    tol = 1e-9 * 100
    at_face = (np.abs(V) < tol) | (np.abs(V - ext) < tol)  # nv x 3

    def on_same_box_edge(a, b):
        # both end points have the same two coordinates at a face of the box
        both = at_face[a] & at_face[b] & (np.abs(V[a] - V[b]) < tol)
        return both.sum(axis=1) >= 2

    geo = on_same_box_edge(E[:, 0], E[:, 1])
    truth = set(map(tuple, P.tolist()))
    geo_set = set(map(tuple, E[geo].tolist()))
    check(truth == geo_set, "box_%s: feature edges = mesh edges on the 12 "
          "box edges (%d, %d)" % (variant, len(truth), len(geo_set)))
    check(abs(lengths(V, P).sum() - 520.0) < 1e-6,
          "box_%s: total feature length 520 (%.9g)"
          % (variant, lengths(V, P).sum()))
    N, _ = gd.tri_normals(V, F)
    bent = np.einsum("ij,ij->i", N[inc[:, 0]], N[inc[:, 1]]) < 1 - 1e-9
    check(set(map(tuple, E[bent].tolist())) == truth,
          "box_%s: feature edges = non-coplanar edges (%d)"
          % (variant, int(bent.sum())))

    # cylinder: two rim polygons
    V, F, P = load("cylinder_" + variant)
    r = np.hypot(V[:, 0], V[:, 1])
    ends = np.concatenate([P[:, 0], P[:, 1]])
    rim = (np.abs(r[ends] - 15) < 1e-6) & \
        ((np.abs(V[ends, 2]) < 1e-6) | (np.abs(V[ends, 2] - 50) < 1e-6))
    nrim = int(np.sum((np.abs(r - 15) < 1e-6) & (
        (np.abs(V[:, 2]) < 1e-6) | (np.abs(V[:, 2] - 50) < 1e-6))))
    check(rim.all() and len(P) == nrim,
          "cylinder_%s: feature edges = rim polygons (%d edges, %d rim "
          "points)" % (variant, len(P), nrim))
    L = lengths(V, P).sum()
    check(abs(L - 4 * np.pi * 15) < 0.01 * 4 * np.pi * 15,
          "cylinder_%s: rim length %.4g ~ 4 pi R = %.4g"
          % (variant, L, 4 * np.pi * 15))

    V, F, P = load("sphere_" + variant)
    check(len(P) == 0 and len(F) > 500,
          "sphere_%s: no feature edge (%d triangles)" % (variant, len(F)))

# noisy copy
V0, F0, P0 = load("box_coarse")
V1, F1, P1 = load("box_coarse_noise0.5")
check(np.array_equal(F0, F1) and np.array_equal(P0, P1),
      "noisy box: same triangles and ground truth as the clean box")
d = V1 - (V0 - np.array([30.0, 20.0, 15.0])) / 60.0
rms = float(np.sqrt(np.mean(d * d)))
check(abs(rms - 0.005) < 0.0003, "noisy box: rms displacement %.5f ~ 0.005 "
      "of the largest side" % rms)

# the file check rejects corrupted copies
bad_dir = os.path.join(out, "corrupt")
os.makedirs(bad_dir, exist_ok=True)
V, F, P = load("box_coarse")


def corrupt(tag, V, F, P, expect):
    name = "box_" + tag
    gd.write_off(os.path.join(bad_dir, name + ".off"), V, F)
    with open(os.path.join(bad_dir, name + ".edges"), "w") as f:
        f.write("".join("%d %d\n" % (i, j) for i, j in P.tolist()))
    bad, _ = gd.check_files(bad_dir, name)
    check(any(expect in b for b in bad),
          "file check rejects %s: %s" % (tag, "; ".join(bad) or "accepted"))


Ff = F.copy()
Ff[7] = Ff[7][[0, 2, 1]]
corrupt("flipped", V, Ff, P, "orientation")
inner = np.where(np.abs(V[:, 2] - 30) < 1e-9)[0]
Pn = np.vstack([P, [[int(inner[0]), int(inner[-1])]]])
Pn = np.unique(Pn, axis=0)
corrupt("notedge", V, F, Pn, "not mesh edges")
Vd = np.vstack([V, V[F[0, 0]]])
Fd = F.copy()
Fd[0, 0] = len(V)
corrupt("duplicate", Vd, Fd, P, "duplicate points")
corrupt("open", V, F[1:], P, "border edges")

rc, log = run("--check-only", out)
check(rc == 0 and "file check: 12 of 12 meshes ok" in log,
      "--check-only accepts the generated files")

# deterministic
again = os.path.join(out, "again")
rc, _ = run("--out", again, "--parts", "box", "--variants", "coarse",
            "--noise", "0.5")
same = all(open(os.path.join(out, n), "rb").read()
           == open(os.path.join(again, n), "rb").read()
           for n in ("box_coarse.off", "box_coarse.edges",
                     "box_coarse_noise0.5.off", "box_coarse_noise0.5.edges"))
check(rc == 0 and same, "a second run gives identical files")

if args.cli:
    p = subprocess.run([args.cli, "evaluate", os.path.join(out, "box_coarse.off"),
                        "--truth", os.path.join(out, "box_coarse.edges"),
                        "--method", "threshold", "--angle", "30", "--json"],
                       stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                       universal_newlines=True)
    vals = json.loads(p.stdout) if p.returncode == 0 else {}
    check(p.returncode == 0 and vals.get("precision") == 1.0
          and vals.get("recall") == 1.0,
          "featurelines evaluate reads the box and its .edges: precision "
          "%s recall %s" % (vals.get("precision"), vals.get("recall")))

print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
