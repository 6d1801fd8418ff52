#!/usr/bin/python3
"""Random labelled CAD meshes for training the FeatureLines SVM.

Builds random CAD parts (scripts/random_parts.py, one per seed), meshes each
twice with randomly drawn gmsh settings and densities, labels the feature
edges from the B-rep exactly as the data set does (scripts/generate_dataset.py:
meshing, ground truth, self-check, noise and file writers are reused), then
moves every mesh to a random frame (rotation, translation, unit scale from
1e-3 to 1e3) and reverses the triangles of half of them.  Every mesh has a
clean and a noisy copy.

  /usr/bin/python3 scripts/generate_training_set.py --out build/training
  /usr/bin/python3 scripts/generate_training_set.py --out DIR --parts 3 \\
      --first-seed 100 --check
  /usr/bin/python3 scripts/generate_training_set.py --check-only DIR

Files (docs/dataset.md, "Random training parts"): NAME.off, NAME.edges as
in the data set, DIR/manifest.tsv (the data set's columns, then
MANIFEST_EXTRA), DIR/alternates.tsv (parts whose first seed failed, and
why).
"""

import argparse
import json
import math
import os
import resource
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import generate_dataset as gd  # noqa: E402

PART_NAME = "rp%04d"
MESHES_PER_PART = 2
ALTERNATES = 5        # seeds tried per part (the seed, then alternates)
THREADED = [False]    # --threaded: parts may get threads (random_parts)
KINDS = ["frontal", "delaunay", "cadlike", "stretched"]
KIND_P = [0.35, 0.3, 0.15, 0.2]
# target edge counts per kind: lo (hi / lo)^(u^TARGET_POWER), u uniform.
# MeshAdapt (the CAD-export-like mesher) is 10 to 50 times slower than the
# others on these parts: coarser targets (as CAD exports are), fewer
# calibration meshings (gd.calibrated_mesh's max_iter)
TARGET_EDGES = dict(frontal=(3000, 50000), delaunay=(3000, 50000),
                    cadlike=(2000, 8000), stretched=(3000, 15000))
TARGET_POWER = 2.5
CALIBRATION_MESHINGS = dict(frontal=3, delaunay=3, cadlike=2, stretched=3)
# --dense: one more mesh per part (mesh index DENSE_MESH: the same part, its
# own plan drawn as the others' are), Frontal-Delaunay or Delaunay at a
# target edge count log-uniform in DENSE_TARGET_EDGES. Noise of a fixed
# fraction of the part is a larger angle on a finer mesh (the noise over the
# edge length grows as the square root of the triangle count): TARGET_EDGES
# stop where 0.25 % noise is still a small angle, these reach what it does
# to a part of 100k to 200k triangles (docs/dataset.md, "Dense meshes").
DENSE_MESH = 2
DENSE_TARGET_EDGES = (60000, 300000)
CALIBRATION_MESHINGS["dense"] = 2
# The mesh indices this run makes: 0 .. MESHES_PER_PART - 1, or DENSE_MESH
# alone with --dense (set by main before any part is made).
MESH_INDICES = list(range(MESHES_PER_PART))
SCALE_LOG10 = (-3.0, 3.0)
TRANSLATION = 5.0     # translation components: uniform +-5 scaled sizes
NOISE_PCT = gd.NOISE_PCT
TIMEOUT = 900.0       # seconds per mesh attempt
MANIFEST_EXTRA = ["target_edges", "scale", "reversed", "mesh", "build_seed",
                  "alternate", "size_mm", "volume_mm3", "feature_length_mm",
                  "attempt", "h"]


def alternate_seed(seed, k):
    """Build seed of alternate k of part `seed` (k = 0: the seed)."""
    return int(seed) + 1000000 * int(k)


def mesh_plan(seed, k):
    """Mesher settings, frame, orientation and noise level of mesh k of part
    `seed`, drawn from numpy's PCG64 seeded with [seed, k] (independent of
    the alternate, so that an alternate part gets the same plan)."""
    rng = np.random.Generator(np.random.PCG64([int(seed), int(k)]))
    if k == DENSE_MESH:
        kind = "dense"
        lo, hi = DENSE_TARGET_EDGES
        target = int(round(lo * (hi / lo) ** rng.random()))
    else:
        kind = KINDS[int(rng.choice(len(KINDS), p=KIND_P))]
        lo, hi = TARGET_EDGES[kind]
        target = int(round(lo * (hi / lo) ** (rng.random() ** TARGET_POWER)))
    if kind == "dense":
        settings = dict(algorithm=6 if rng.random() < 0.5 else 5,
                        curvature=int(rng.integers(10, 25)))
    elif kind in ("frontal", "delaunay"):
        settings = dict(algorithm=6 if kind == "frontal" else 5,
                        curvature=int(rng.integers(10, 25)))
    elif kind == "cadlike":
        settings = dict(algorithm=1, cadlike=True,
                        interior_factor=round(float(rng.uniform(4, 12)), 2),
                        circle_points=int(rng.integers(12, 37)),
                        curve_points=int(rng.integers(4, 11)),
                        turn_points=int(rng.integers(8, 15)))
    else:
        settings = dict(algorithm=6, curvature=0,
                        stretch=round(float(rng.uniform(2.0, 4.0)), 2),
                        turn_points=int(rng.integers(8, 13)))
    settings["target_edges"] = target
    q = rng.standard_normal(4)
    q /= np.linalg.norm(q)
    w, x, y, z = q
    R = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    scale = float(10.0 ** rng.uniform(*SCALE_LOG10))
    shift = rng.uniform(-TRANSLATION, TRANSLATION, 3).tolist()
    reverse = bool(rng.random() < 0.5)
    noise = float(NOISE_PCT[int(rng.integers(len(NOISE_PCT)))])
    return dict(kind=kind, settings=settings, rotation=R, scale=scale,
                shift=shift, reversed=reverse, noise_pct=noise)


# --------------------------------------------------------------------------
# worker: one mesh of one part
# --------------------------------------------------------------------------
def transform(V, job, size):
    """p' = s R p + t, t = s size shift (size: the part's largest side)."""
    R = np.asarray(job["rotation"])
    s = job["scale"]
    t = s * size * np.asarray(job["shift"])
    return s * (V @ R.T) + t, t


def volume_tolerance(settings):
    """Largest relative volume error accepted: 5 %, or 1.2 times the area
    deficit of the regular polygon with the coarsest elements-per-turn
    count of the settings, 1 - n / (2 pi) sin(2 pi / n) (n = 8: 12 %), the
    deficit of a cylinder meshed with n elements around."""
    n = settings.get("turn_points") or settings.get("curvature")
    return max(0.05, 1.2 * (1.0 - n / (2 * math.pi) * math.sin(
        2 * math.pi / n)))


def self_check_ok(res, m, settings):
    """gd.self_check's verdict with the volume tolerance of the settings
    (gd's is 5 %, for 12 or more elements per turn)."""
    return (res["plane_max"] < 1e-3 and res["pp_err"] < 1e-3
            and res["ncomp"] == 1 and m["vol_mesh"] > 0
            and res["vol_err"] < volume_tolerance(settings)
            and res["sign_disagree"] == 0)


def make_mesh(job):
    """Builds, meshes, labels and writes one mesh (clean and noisy copy).
    Returns the manifest rows, or {"status": "rejected", "reason": ...}
    when the part cannot be built or its labels would be ambiguous (the
    caller then builds an alternate part); raises on mesher problems (the
    caller retries with a smaller size, then another algorithm)."""
    import shutil
    import tempfile
    import gmsh
    import dataset_parts
    import random_parts
    name, part, out = job["name"], job["part"], job["out"]
    bseed = job["build_seed"]
    attempt = job.get("attempt", 0)
    t0 = time.time()
    # The part is built once and saved as a BREP file, which every
    # (re)meshing of the calibration imports (20 to 30 times faster than
    # building; the imported solid has compact tags, which occ.dilate of the
    # stretched variant keeps).  The data set's mesher settings and part
    # registries get this mesh's drawn settings and the import.
    variant = "random_" + job["kind"]
    gd.VARIANTS[variant] = job["settings"]
    tmp = tempfile.mkdtemp(prefix="random_parts-")
    cache = os.path.join(tmp, "part.brep")
    brep = {}

    def builder():
        gmsh.model.occ.importShapes(cache)
        gmsh.model.occ.synchronize()
    dataset_parts.PARTS[part] = builder
    gmsh.initialize(readConfigFiles=False)
    try:
        gd.set_common_options()
        gmsh.model.add(part)
        try:
            desc = random_parts.build(bseed, brep,
                                      threads=job.get("threaded", False))
        except random_parts.BuildError as e:
            return dict(status="rejected", reason="build: %s" % e)
        gmsh.write(cache)
        vol, opts, h, zscale, volume = gd.calibrated_mesh(
            part, variant, attempt,
            max_iter=CALIBRATION_MESHINGS[job["kind"]])
        m = gd.extract(vol, zscale, volume)
        res = gd.self_check(m, gd.planar_surfaces())
    finally:
        gmsh.finalize()
        shutil.rmtree(tmp, ignore_errors=True)
    if m["near_threshold"] or m["curve_counts"]["mixed"]:
        return dict(status="rejected", reason="%d curve edges within 3 "
                    "degrees of the feature angle, %d curves partly sharp"
                    % (m["near_threshold"], m["curve_counts"]["mixed"]))
    lo, hi = np.asarray(brep["bbox"][0]), np.asarray(brep["bbox"][1])
    if m.get("reparam_err", 0.0) > 1e-5 * float(np.linalg.norm(hi - lo)):
        return dict(status="rejected", reason="curve points %.3g away from "
                    "their (u, v) on a surface: exact normals not trusted"
                    % m["reparam_err"])
    if not self_check_ok(res, m, job["settings"]):
        raise gd.MeshError("self-check failed: " + gd.check_line(
            name, len(m["E"]), res))
    V, F = m["V"], m["F"]
    size = float((V.max(0) - V.min(0)).max())
    Vt, t = transform(V, job, size)
    Ft = F[:, [0, 2, 1]] if job["reversed"] else F
    R = np.asarray(job["rotation"])
    s = job["scale"]
    extra = [
        "# training_part: %s, mesh %s, build seed %d (alternate %d)" % (
            part, "%d (the dense one)" % job["mesh"] if job["mesh"] ==
            DENSE_MESH else "%d of %d" % (job["mesh"], MESHES_PER_PART),
            bseed, job["alternate"]),
        "# mesher_settings: %s" % json.dumps(job["settings"],
                                             sort_keys=True),
        "# brep_volume_mm3: %.10g" % brep["volume"],
        "# brep_bbox_mm: %s (OpenCASCADE's, may be loose)" % " ".join(
            "%.10g" % v for v in brep["bbox"][0] + brep["bbox"][1]),
        "# brep_vertices_bbox_mm: %s (of the B-rep vertices)" % " ".join(
            "%.10g" % v for v in brep["vertex_bbox"][0]
            + brep["vertex_bbox"][1]),
        "# brep_curves: %d (sharp %d, length %.10g mm; smooth %d, length "
        "%.10g mm; seams %d); smallest sharp angle %.4g deg" % (
            brep["curves"], brep["feature_curves"], brep["feature_length"],
            brep["smooth_curves"], brep["smooth_length"], brep["seams"],
            brep["min_crease"]),
        "# size_mm: %.10g (largest bounding-box side of the labelled mesh)"
        % size,
        "# transform: labelled in the part's frame (mm), then p' = s R p + t",
        "# scale: %.17g" % s,
        "# rotation: %s" % " ".join("%.17g" % v for v in R.ravel()),
        "# translation: %s" % " ".join("%.17g" % v for v in t),
        "# orientation: %s" % ("reversed (every triangle inward-facing, "
                               "signed volume < 0)" if job["reversed"]
                               else "outward"),
    ]
    gd.write_off(os.path.join(out, name + ".off"), Vt, Ft)
    header, FE = gd.write_edges(os.path.join(out, name + ".edges"), name,
                                part, variant, opts, h, zscale, m, attempt,
                                description=desc, extra=extra)
    base = dict(part=part, variant=job["kind"], vertices=len(V),
                triangles=len(F), edges=len(m["E"]),
                feature_edges=int(m["feature"].sum()), source=name,
                target_edges=job["settings"]["target_edges"],
                scale="%.17g" % s, reversed=int(job["reversed"]),
                mesh=job["mesh"], build_seed=bseed,
                alternate=job["alternate"], size_mm="%.10g" % size,
                volume_mm3="%.10g" % brep["volume"],
                feature_length_mm="%.10g" % brep["feature_length"],
                attempt=attempt, h="%.6g" % h)
    rows = [dict(base, name=name, noise=0.0, seed=0,
                 seconds=time.time() - t0)]
    pct = job["noise_pct"]
    nn = gd.noise_name(name, pct)
    nseed = gd.noise_seed(name, pct)
    lo, hi = V.min(axis=0), V.max(axis=0)
    Vn = gd.add_noise(V, pct, nseed) * size + 0.5 * (lo + hi)
    gd.write_off(os.path.join(out, nn + ".off"), transform(Vn, job, size)[0],
                 Ft)
    procedure = [header[0], "# then mapped back to the part's frame (times "
                 "the largest side, plus the bounding-box centre) and moved "
                 "by the transform of %s.off (its scale, rotation, "
                 "translation and orientation)" % name]
    gd.write_noisy_edges(os.path.join(out, nn + ".edges"), nn, name, pct,
                         nseed, procedure + header[1:], FE)
    rows.append(dict(base, name=nn, noise=pct, seed=nseed, seconds=0.0))
    return rows


# --------------------------------------------------------------------------
# parent: parts, alternates, manifest
# --------------------------------------------------------------------------
def outputs(out, name, pct):
    return [os.path.join(out, n + ext)
            for n in (name, gd.noise_name(name, pct))
            for ext in (".off", ".edges")]


def describe_failure(failures):
    parts = []
    for attempt, code, last in failures:
        what = "stopped" if code is None else (
            "signal %d" % -code if code < 0 else "exit %d" % code)
        parts.append("attempt %d: %s: %s" % (attempt, what, last))
    return " | ".join(parts)


def make_part(seed, out):
    """All meshes of part `seed`, trying alternate seeds when the part is
    rejected or gmsh fails on every attempt.  Returns (rows, records) with
    one record (part, alternate, build seed, reason) per rejected
    alternate."""
    part = PART_NAME % seed
    records = []
    for alt in range(ALTERNATES):
        bseed = alternate_seed(seed, alt)
        rows, reason = [], None
        for k in MESH_INDICES:
            job = dict(mesh_plan(seed, k), name="%s_m%d" % (part, k),
                       threaded=THREADED[0],
                       part=part, mesh=k, build_seed=bseed, alternate=alt,
                       out=out)
            failures = []
            r = gd.run_job(job, script=__file__, failures=failures,
                           timeout=TIMEOUT)
            if r is None:
                reason = "mesh %d: %s" % (k, describe_failure(failures))
            elif isinstance(r, dict):
                reason = "mesh %d: %s" % (k, r["reason"])
            if reason:
                break
            rows += r
        if reason is None:
            return rows, records
        records.append((part, alt, bseed, reason.replace("\t", " ")
                        .replace("\n", " ")))
        sys.stderr.write("%s: alternate %d (seed %d) rejected: %s\n" % (
            part, alt, bseed, reason))
        for k in MESH_INDICES:
            for p in outputs(out, "%s_m%d" % (part, k),
                             mesh_plan(seed, k)["noise_pct"]):
                if os.path.exists(p):
                    os.remove(p)
    return [], records


def write_table(path, columns, rows):
    with open(path, "w", newline="\n") as f:
        f.write("\t".join(columns) + "\n")
        for r in rows:
            f.write("\t".join(str(r[c]) for c in columns) + "\n")


def write_manifest(path, rows):
    for r in rows:
        r["noise_pct"] = "%g" % r["noise"]
    write_table(path, gd.MANIFEST_COLUMNS + MANIFEST_EXTRA, rows)


def read_manifest(path):
    with open(path) as f:
        head = f.readline().rstrip("\n").split("\t")
        if head[:len(gd.MANIFEST_COLUMNS)] != gd.MANIFEST_COLUMNS:
            raise gd.MeshError("%s: unexpected header %r" % (path, head))
        rows = []
        for line in f:
            v = line.rstrip("\n").split("\t")
            if len(v) != len(head):
                raise gd.MeshError("%s: bad line %r" % (path, line))
            rows.append(dict(zip(head, v)))
    return rows


# --------------------------------------------------------------------------
# file check
# --------------------------------------------------------------------------
def header_floats(header, key, n):
    v = header[key].split()[:n]
    if len(v) != n:
        raise ValueError("%s: %d numbers expected" % (key, n))
    return np.array([float(x) for x in v])


def check_mesh(out, r, source=None):
    """Checks one written mesh (a manifest row r; source: the row of its
    clean copy for a noisy one): the data set's file check (closed,
    manifold, oriented, ground-truth pairs are mesh edges...), with the
    orientation the manifest announces; the transform of the header is a
    rotation and the manifest's scale; moved back to the part's frame the
    mesh has the size of the manifest, a bounding box between those of the
    B-rep's vertices and of the B-rep, and (clean copy) the B-rep's volume
    within volume_tolerance of its settings; the feature edges of a clean
    copy are 95 to 100 % as long as the B-rep's sharp curves; a noisy copy
    has the triangles and ground truth of its source and the announced
    noise.  Returns the list of problems."""
    name = r["name"]
    bad, info = gd.check_files(out, name)
    rev = r["reversed"] == "1"
    if rev:
        bad = [b for b in bad if not b.startswith("inward orientation")]
        if info and info["volume"] >= 0:
            bad.append("announced reversed, signed volume %g" % info["volume"])
    if not info:
        return bad
    V, F = gd.read_off(os.path.join(out, name + ".off"))
    header, P = gd.read_edges(os.path.join(out, name + ".edges"))
    try:
        s = float(header["scale"])
        R = header_floats(header, "rotation", 9).reshape(3, 3)
        t = header_floats(header, "translation", 3)
        vol = float(header["brep_volume_mm3"])
        bb = header_floats(header, "brep_bbox_mm", 6)
        vb = header_floats(header, "brep_vertices_bbox_mm", 6)
        vtol = volume_tolerance(json.loads(header["mesher_settings"]))
        flen = float(header["brep_curves"].split("length ")[1].split()[0])
    except (KeyError, IndexError, ValueError) as e:
        return bad + ["header: %s" % e]
    if abs(s - float(r["scale"])) > 1e-12 * s:
        bad.append("header scale %r != manifest %r" % (s, r["scale"]))
    if np.abs(R @ R.T - np.eye(3)).max() > 1e-12 or np.linalg.det(R) < 0:
        bad.append("rotation is not a rotation")
    Q = (V - t) @ R / s  # back to the part's frame (mm)
    size = float(r["size_mm"])
    ext = Q.max(0) - Q.min(0)
    noise = float(r["noise_pct"])
    tol = max(1e-9, 12 * noise / 100.0) * size
    if abs(ext.max() - size) > tol:
        bad.append("largest side %.6g mm != size_mm %.6g" % (ext.max(), size))
    # every B-rep vertex is a mesh vertex, every mesh vertex is on the B-rep
    tol += 1e-7 * size
    mb = np.r_[Q.min(0), Q.max(0)]
    if np.any(mb[:3] > vb[:3] + tol) or np.any(mb[3:] < vb[3:] - tol) or \
            np.any(mb[:3] < bb[:3] - tol) or np.any(mb[3:] > bb[3:] + tol):
        bad.append("bounding box %s not between the B-rep vertices' %s and "
                   "the B-rep's %s" % (mb, vb, bb))
    mvol = gd.signed_volume(V, F) / s ** 3 * (-1 if rev else 1)
    if not source and abs(mvol - vol) > vtol * vol:
        bad.append("volume %.6g mm3 != B-rep %.6g (tolerance %.3g %%)" % (
            mvol, vol, 100 * vtol))
    flen_mesh = float(np.sum(np.linalg.norm(Q[P[:, 0]] - Q[P[:, 1]],
                                            axis=1))) if len(P) else 0.0
    if flen > 0 and not len(P):
        bad.append("no feature edge, the B-rep has sharp curves")
    if not source and not (0.95 * flen <= flen_mesh <= flen * (1 + 1e-6)):
        bad.append("feature edges %.6g mm long, B-rep sharp curves %.6g"
                   % (flen_mesh, flen))
    if source:
        V0, F0 = gd.read_off(os.path.join(out, source["name"] + ".off"))
        _, P0 = gd.read_edges(os.path.join(out, source["name"] + ".edges"))
        if F0.shape != F.shape or np.any(F0 != F):
            bad.append("triangles differ from %s" % source["name"])
        if P0.shape != P.shape or np.any(P0 != P):
            bad.append("ground truth differs from %s" % source["name"])
        if V0.shape == V.shape:
            rms = float(np.sqrt(np.mean((V - V0) ** 2))) / (s * size)
            if abs(100 * rms - noise) > 0.05 * noise:
                bad.append("noise rms %.4g %% != %g %%" % (100 * rms, noise))
    return bad


def check_dir(out, rows):
    """Checks every mesh of the manifest rows and the manifest itself (part
    ids, meshes per part, a clean source for every noisy copy); prints one
    line per failing mesh and returns the number of problems."""
    nbad = 0
    by_name = {r["name"]: r for r in rows}
    per_part = {}
    for r in rows:
        per_part.setdefault(r["part"], []).append(r)
        src = None
        if float(r["noise_pct"]) > 0:
            src = by_name.get(r["source"])
            if src is None or float(src["noise_pct"]) != 0:
                print("%s: source %s is not a clean mesh of the manifest"
                      % (r["name"], r["source"]))
                nbad += 1
                continue
        elif r["source"] != r["name"]:
            print("%s: a clean mesh must be its own source" % r["name"])
            nbad += 1
        try:
            bad = check_mesh(out, r, src)
        except (gd.MeshError, OSError, ValueError) as e:
            bad = [str(e)]
        if bad:
            print("%s: %s" % (r["name"], "; ".join(bad)))
            nbad += 1
    for p, rr in sorted(per_part.items()):
        if len(rr) != 2 * len(MESH_INDICES) or any(
                not x["name"].startswith(p + "_") for x in rr):
            print("%s: %d meshes (expected %d named %s_*)" % (
                p, len(rr), 2 * len(MESH_INDICES), p))
            nbad += 1
    print("file check: %d meshes, %d parts, %d problems" % (
        len(rows), len(per_part), nbad))
    return nbad


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1],
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", help="output directory")
    ap.add_argument("--parts", type=int, default=520,
                    help="number of parts (default %(default)s)")
    ap.add_argument("--first-seed", type=int, default=0,
                    help="seed of the first part (parts are seeds S, S+1, "
                    "...; default %(default)s)")
    ap.add_argument("--seeds", metavar="S,S,...",
                    help="seeds of the parts, instead of --parts and "
                    "--first-seed (e.g. the threaded parts of a range)")
    import random_parts
    ap.add_argument("--threaded", action="store_true",
                    help="parts may get threads (p %g where a part has a "
                    "shaft, bore or tube; docs/dataset.md); the other parts "
                    "are those without it" % random_parts.THREAD_CHANCE)
    ap.add_argument("--jobs", type=int, default=1,
                    help="parts meshed in parallel (output is identical)")
    ap.add_argument("--check", action="store_true",
                    help="check every file written (exit 1 on a problem)")
    ap.add_argument("--check-only", metavar="DIR",
                    help="only check the meshes listed in DIR/manifest.tsv")
    ap.add_argument("--dense", action="store_true",
                    help="only the dense mesh of each part (mesh %d: %d to "
                    "%d target edges, Frontal-Delaunay or Delaunay), clean "
                    "and noisy; with --check-only: check a folder written "
                    "with --dense" % ((DENSE_MESH,) + DENSE_TARGET_EDGES))
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.dense:
        MESH_INDICES[:] = [DENSE_MESH]
    THREADED[0] = a.threaded

    if a.worker:  # child process of gd.run_job
        rows = make_mesh(json.loads(a.worker))
        print(json.dumps(rows, default=lambda x: x.item()))
        return 0
    if a.check_only:
        rows = read_manifest(os.path.join(a.check_only, "manifest.tsv"))
        return 1 if check_dir(a.check_only, rows) else 0
    if not a.out:
        ap.error("give --out DIR or --check-only DIR")
    if a.parts < 1 or a.first_seed < 0:
        ap.error("--parts must be positive, --first-seed non-negative")
    if a.seeds is not None:
        try:
            seeds = [int(x) for x in a.seeds.split(",")]
        except ValueError:
            seeds = []
        if not seeds or min(seeds) < 0 or len(set(seeds)) != len(seeds):
            ap.error("--seeds: distinct non-negative integers separated by "
                     "commas, not '%s'" % a.seeds)
    else:
        seeds = list(range(a.first_seed, a.first_seed + a.parts))
    out = a.out
    os.makedirs(out, exist_ok=True)

    t0 = time.time()
    from concurrent.futures import ThreadPoolExecutor
    with ThreadPoolExecutor(max(1, a.jobs)) as pool:
        results = list(pool.map(lambda s: make_part(s, out), seeds))
    elapsed = time.time() - t0
    cpu = sum(resource.getrusage(w).ru_utime + resource.getrusage(w).ru_stime
              for w in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
    rows = [r for rr, _ in results for r in rr]
    records = [x for _, rec in results for x in rec]
    write_manifest(os.path.join(out, "manifest.tsv"), rows)
    write_table(os.path.join(out, "alternates.tsv"),
                ["part", "alternate", "build_seed", "reason"],
                [dict(zip(["part", "alternate", "build_seed", "reason"], x))
                 for x in records])
    failed = [PART_NAME % s for s, (rr, _) in zip(seeds, results) if not rr]
    clean = [r for r in rows if r["noise"] == 0]
    print("name\tvariant\ttarget_edges\tedges\tfeature_edges\tattempt"
          "\tseconds")
    for r in clean:
        print("%(name)s\t%(variant)s\t%(target_edges)d\t%(edges)d\t"
              "%(feature_edges)d\t%(attempt)d\t%(seconds).1f" % r)
    print("total: %d parts, %d meshes (%d clean), %d edges, %d feature "
          "edges, %d alternates, %.1f MB, %.1f s (%.1f s CPU)" % (
              len(set(r["part"] for r in rows)), len(rows), len(clean),
              sum(r["edges"] for r in rows),
              sum(r["feature_edges"] for r in rows), len(records),
              gd.dir_size(out, rows) / 1e6, elapsed, cpu))
    for p in failed:
        print("FAILED: %s (every alternate rejected, see alternates.tsv)" % p)
    if a.check:
        mrows = read_manifest(os.path.join(out, "manifest.tsv"))
        return 1 if check_dir(out, mrows) or failed else 0
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
