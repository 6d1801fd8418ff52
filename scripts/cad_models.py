#!/usr/bin/python3
"""Labelled triangle meshes of real CAD models (STEP / BREP) for FeatureLines.

Reads the gzip'd STEP and BREP files of the real CAD collection (default
../shared/cad/models relative to the repository; --models-dir), meshes each
model with two gmsh mesher settings and writes, in the data set's format
(docs/dataset.md, scripts/generate_dataset.py),

  NAME.off     ASCII OFF, closed, outward-oriented triangle surface
  NAME.edges   ground-truth feature edges ('#' header, then "i j" lines)

with NAME = MODEL_SETTING, noisy copies NAME_noiseS (S = 0.1, 0.25, 0.5 % of
the largest side), DIR/manifest.tsv (the data set's columns) and
DIR/models.tsv (one line per model and setting: outcome, attempt, sizes,
curve counts, or why it failed).

Ground truth from the B-rep, as in the data set: a mesh edge is a feature
edge when it lies on a B-rep curve across which the exact normals of the two
surfaces differ by more than 5 degrees, or when it is a border edge.

  /usr/bin/python3 scripts/cad_models.py --split eval --out build/realcad
  /usr/bin/python3 scripts/cad_models.py --split train --out build/realcad-train
  /usr/bin/python3 scripts/cad_models.py --split eval --models occt_screw,gmsh_part \\
      --settings iso --noise none --out /tmp/x
  /usr/bin/python3 scripts/cad_models.py --list

Evaluation-only models (occt_, gmsh_, b123d_) are never to be trained on or
tuned on; voron0_/voron2_ may be used for training. The model files are
decompressed into a temporary folder and never copied anywhere else. Each
mesh is made in its own child process (gmsh 4.8 can abort on STEP files),
retried after a failure with a 7 % smaller size, then with another
algorithm (after a timeout, --timeout, directly with another algorithm).
See docs/evaluation.md ("Evaluation on real CAD models").
"""

import argparse
import gzip
import hashlib
import json
import os
import shutil
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)

import numpy as np  # noqa: E402

import gmsh  # noqa: E402

import generate_dataset as gd  # noqa: E402

DEFAULT_MODELS_DIR = os.path.join(ROOT, "..", "shared", "cad", "models")

# Which files each split may use (docs/evaluation.md; the collection's
# README): the evaluation models are never trained or tuned on.
SPLITS = {
    "eval": ("occt_", "gmsh_", "b123d_"),
    "train": ("voron0_", "voron2_"),
}

# Mesher settings. The mesh size h is a fraction of the bounding-box
# diagonal of the model (no calibration: real models differ too much in
# their number of curves for an edge-count target).
#  iso: isotropic and curvature-adapted, the data set's "coarse" options
#    (Frontal-Delaunay, Mesh.MeshSizeFromCurvature 12 elements per turn,
#    sizes in [h / 12, h]) at h = 2 % of the diagonal.
#  cadlike: the data set's "cadlike" options (MeshAdapt, curves split at h
#    with >= 36 points per circle and >= 8 per curve, face interiors up to
#    8 h, no size propagation from the boundary: fans of long thin
#    triangles along the curves, as a CAD tessellation export), every curved
#    surface bounded to 12 elements per turn of its largest principal
#    curvature, at h = 1 % of the diagonal.
SETTINGS = {
    "iso": dict(options="coarse", size_pct=2.0),
    "cadlike": dict(options="cadlike", size_pct=1.0),
}
NOISE_PCT = gd.NOISE_PCT
TIMEOUT = 300  # seconds per attempt (meshing takes 1-30 s when it works)
# Geometric tolerance of the imported B-rep, relative to the bounding-box
# diagonal (generate_dataset.extract's tol): STEP vertices lie on their
# curves, and curves on their surfaces, only within the file's tolerances
# (gmsh_917_fusee: a vertex 0.081 mm = 1.7e-4 of the diagonal off the end
# of its curve; gmsh_Solid_56: curve points 0.02 mm = 8e-5 of the diagonal
# off an adjacent surface). A curve point farther than this from its (u, v)
# on an adjacent surface is projected onto the surface; still farther after
# the projection, the B-rep is not consistent enough to trust its normals
# and the mesh fails. 1e-3 of the diagonal is 1/20 of the iso setting's
# mesh size.
TOL = 1e-3
# Self-check bounds (generate_dataset.self_check measures, its own bounds
# are for exact solids): the discrete dihedral angle inside a plane, and its
# difference to the exact angle between two planes, below PLANE_TOL_DEG
# (from the files' tolerances: gmsh_Zylkopf 0.0034 degrees inside its
# planes, voron0_FS_Hotend_Mount_Revo_Voron 0.6; far below the 5-degree
# rule, and a wrong label or a folded mesh is off by far more: 2.5 to 45
# degrees inside the flat-looking B-spline faces of gmsh_917_fusee); mesh
# volume within VOLUME_TOL of the B-rep's; one closed component per solid;
# every exact normal on the side of its triangle's.
PLANE_TOL_DEG = 1.0
VOLUME_TOL = 0.05


class MeshError(gd.MeshError):
    pass


def model_files(models_dir):
    """name -> file of every model in models_dir (NAME.step.gz etc.)."""
    out = {}
    for f in sorted(os.listdir(models_dir)):
        if f.endswith(".gz"):
            base = f[:-3]
            name, ext = os.path.splitext(base)
            if ext.lower() in (".step", ".stp", ".brep"):
                out[name] = f
    return out


def split_of(name):
    for split, prefixes in SPLITS.items():
        if name.startswith(prefixes):
            return split
    return None


def model_notes(models_dir):
    """file -> notes column of the collection's manifest.tsv (beside
    models/), when there is one."""
    path = os.path.join(models_dir, "..", "manifest.tsv")
    notes = {}
    if os.path.isfile(path):
        with open(path) as f:
            head = f.readline().rstrip("\n").split("\t")
            for line in f:
                row = dict(zip(head, line.rstrip("\n").split("\t")))
                if "file" in row:
                    notes[row["file"]] = row.get("notes", "")
    return notes


# --------------------------------------------------------------------------
# model: import, union of the solids, clean-up
# --------------------------------------------------------------------------
def _boundary(dim_tags, combined=False):
    return sorted(set((d, abs(t)) for d, t in gmsh.model.getBoundary(
        dim_tags, combined=combined, oriented=False)))


def _surfaces_of(vol):
    return set(t for _, t in _boundary([(3, vol)]))


def union_of_solids(vols):
    """Boolean union of the solids: occ.fragment of all of them (overlaps
    and touching faces become shared faces), then occ.fuse of every group
    of fragments connected through shared faces. Returns the volume tags
    of the disjoint solids left (no face shared by two of them) and the
    number of fragments fused. occ.fuse alone is not used: on
    gmsh_wrenchnut it returned a solid twice."""
    occ = gmsh.model.occ
    occ.fragment([(3, vols[0])], [(3, v) for v in vols[1:]])
    occ.synchronize()
    frags = [t for _, t in gmsh.model.getEntities(3)]
    surf = {v: _surfaces_of(v) for v in frags}
    parent = {v: v for v in frags}

    def find(v):
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v
    for i, a in enumerate(frags):
        for b in frags[i + 1:]:
            if surf[a] & surf[b]:
                parent[find(a)] = find(b)
    groups = {}
    for v in frags:
        groups.setdefault(find(v), []).append(v)
    fused = 0
    for g in sorted(groups.values()):
        if len(g) < 2:
            continue
        mass = sum(occ.getMass(3, v) for v in g)
        out, _ = occ.fuse([(3, g[0])], [(3, v) for v in g[1:]])
        occ.synchronize()
        if len(out) != 1 or abs(occ.getMass(*out[0]) - mass) > 1e-4 * mass:
            raise MeshError("boolean union of %d touching solids failed "
                            "(%d solids, volume %.6g instead of %.6g)" % (
                                len(g), len(out),
                                sum(occ.getMass(*o) for o in out), mass))
        fused += len(g)
    vols = [t for _, t in gmsh.model.getEntities(3)]
    surf = {v: _surfaces_of(v) for v in vols}
    for i, a in enumerate(vols):
        for b in vols[i + 1:]:
            if surf[a] & surf[b]:
                raise MeshError("solids %d and %d still share a face after "
                                "the union" % (a, b))
    return vols, fused


def remove_free_entities(vols):
    """Removes surfaces, curves and points that do not bound the solids
    (they would be meshed but belong to no solid surface)."""
    keep2 = _boundary([(3, v) for v in vols])
    keep1 = _boundary(keep2)
    keep0 = _boundary(keep1)
    keep = set(keep2) | set(keep1) | set(keep0)
    extra = [e for d in (2, 1, 0) for e in gmsh.model.getEntities(d)
             if (e[0], abs(e[1])) not in keep]
    if extra:
        gmsh.model.occ.remove(extra)
        gmsh.model.occ.synchronize()
    return len(extra)


def shells(vols):
    """Number of closed shells of the solids: connected components of their
    surfaces through shared curves (one per solid unless a solid has an
    internal void)."""
    surfs = sorted(set(t for v in vols for t in _surfaces_of(v)))
    parent = {s: s for s in surfs}

    def find(s):
        while parent[s] != s:
            parent[s] = parent[parent[s]]
            s = parent[s]
        return s
    by_curve = {}
    for s in surfs:
        for _, c in _boundary([(2, s)]):
            by_curve.setdefault(c, []).append(s)
    for ss in by_curve.values():
        for s in ss[1:]:
            parent[find(s)] = find(ss[0])
    return len(set(find(s) for s in surfs))


def load_model(path):
    """Imports the (decompressed) model file into a fresh gmsh model and
    returns (volume tags, info)."""
    gmsh.clear()
    gd.set_common_options()
    gmsh.model.add(os.path.basename(path))
    gmsh.model.occ.importShapes(path)
    gmsh.model.occ.synchronize()
    vols = [t for _, t in gmsh.model.getEntities(3)]
    if not vols:
        raise MeshError("the file holds no solid")
    info = dict(solids_in_file=len(vols), fused=0)
    if len(vols) > 1:
        vols, info["fused"] = union_of_solids(vols)
    info["removed_free_entities"] = remove_free_entities(vols)
    info["solids"] = len(vols)
    info["shells"] = shells(vols)
    if info["shells"] != len(vols):
        raise MeshError("%d shells for %d solids: a solid with an internal "
                        "void (not supported: its inner shell would be "
                        "oriented like an outer one)" % (info["shells"],
                                                         len(vols)))
    lo = np.array(gmsh.model.getBoundingBox(-1, -1)[:3])
    hi = np.array(gmsh.model.getBoundingBox(-1, -1)[3:])
    info["diagonal"] = float(np.linalg.norm(hi - lo))
    info["volume"] = sum(gmsh.model.occ.getMass(3, v) for v in vols)
    return vols, info


def mesh_model(vols, setting, diag, attempt):
    """Meshes (2D) the loaded model with `setting` at its size; attempt 1
    makes h 7 % smaller, attempt 2 changes the algorithm (as the data set's
    retries). Returns (gmsh options, h)."""
    s = SETTINGS[setting]
    h = float("%.4g" % (s["size_pct"] / 100.0 * diag * (1.0 - 0.07 * min(
        attempt, 1))))
    opts = gd.mesher_options(s["options"], h)
    if attempt >= 2:
        opts["Mesh.Algorithm"] = {6: 5, 5: 6, 1: 6}[opts["Mesh.Algorithm"]]
    v = gd.VARIANTS[s["options"]]
    bounds = gd.surface_size_bounds(v["turn_points"], 1.0) \
        if v.get("turn_points") else {}
    # Singular points of B-spline surfaces (a collapsed row of control
    # points: occt_CrankArm, occt_Bottom) give an unbounded curvature and a
    # bound of 1e-15; no bound below h / 12, the iso setting's smallest size.
    bounds = {k: max(b, h / 12.0) for k, b in bounds.items()}
    gd.set_size_bounds(bounds)
    if bounds:  # the curvature bounds must not be overridden
        opts["Mesh.MeshSizeMin"] = min(opts["Mesh.MeshSizeMin"],
                                       min(bounds.values()))
    for k, val in opts.items():
        gmsh.option.setNumber(k, val)
    if v.get("cadlike"):
        gmsh.model.mesh.setSize(gmsh.model.getEntities(0), h)
    gmsh.model.mesh.generate(2)
    return opts, h


def planes():
    """Surfaces of gmsh type Plane: those the self-check tests (dihedral 0
    inside them, exact angle = discrete dihedral between two of them).
    Not generate_dataset.planar_surfaces, which also takes B-spline
    surfaces whose curvature is 0 at 25 sample points: real B-spline faces
    that look flat there can be bent elsewhere (gmsh_917_fusee: up to 2.5
    degrees between two triangles of one such face)."""
    return set(s for _, s in gmsh.model.getEntities(2)
               if gmsh.model.getType(2, s) == "Plane")


def self_check_problems(res, m, solids):
    """The self-check's failures, in words (empty: passed)."""
    bad = []
    if res["plane_max"] >= PLANE_TOL_DEG:
        bad.append("dihedral angle %.3g degrees inside a plane" %
                   res["plane_max"])
    if res["pp_err"] >= PLANE_TOL_DEG:
        bad.append("exact angle between two planes %.3g degrees off the "
                   "discrete dihedral" % res["pp_err"])
    if res["ncomp"] != solids:
        bad.append("%d closed components for %d solids" % (res["ncomp"],
                                                           solids))
    if not m["vol_mesh"] > 0 or res["vol_err"] >= VOLUME_TOL:
        bad.append("mesh volume %.6g, B-rep volume %.6g" % (m["vol_mesh"],
                                                            m["vol_cad"]))
    if res["sign_disagree"]:
        bad.append("%d exact normals against their triangle's" %
                   res["sign_disagree"])
    return bad


def sha1_of(path):
    with open(path, "rb") as f:
        return hashlib.sha1(f.read()).hexdigest()


def make_mesh(job):
    """Worker: one model meshed with one setting, labelled, written, its
    noisy copies written, everything checked. Raises MeshError on any
    failed check (the job is then retried or listed as failed)."""
    name, model, setting, out = job["name"], job["model"], job["setting"], \
        job["out"]
    attempt = job.get("attempt", 0)
    src = os.path.join(job["models_dir"], job["file"])
    t0 = time.time()
    tmp = tempfile.mkdtemp(prefix="cad_models-")
    try:
        path = os.path.join(tmp, job["file"][:-3])
        with gzip.open(src) as f, open(path, "wb") as g:
            shutil.copyfileobj(f, g)
        gmsh.initialize(readConfigFiles=False)
        try:
            gd.set_common_options()
            vols, info = load_model(path)
            opts, h = mesh_model(vols, setting, info["diagonal"], attempt)
            m = gd.extract(vols, 1.0, info["volume"], tol=TOL)
            res = gd.self_check(m, planes(), info["solids"])
        finally:
            gmsh.finalize()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if m["reparam_err"] > TOL * info["diagonal"]:
        raise MeshError("a curve point is %.3g (%.2g of the diagonal) away "
                        "from an adjacent surface: exact normals not trusted"
                        % (m["reparam_err"], m["reparam_err"] /
                           info["diagonal"]))
    bad = self_check_problems(res, m, info["solids"])
    if bad:
        raise MeshError("self-check failed: " + "; ".join(bad))
    description = "real CAD model %s (%s, sha1 %s)%s" % (
        model, job["file"], job["sha1"][:12],
        ": " + job["notes"] if job.get("notes") else "")
    extra = [
        "# source_file: %s (sha1 %s)" % (job["file"], job["sha1"]),
        "# solids: %d in the file; union (occ.fragment, then occ.fuse of "
        "touching fragments): %d disjoint solids" % (info["solids_in_file"],
                                                     info["solids"]),
        "# components: %d" % info["solids"],
        "# mesh_size_pct_of_diagonal: %g (diagonal %.6g)" % (
            SETTINGS[setting]["size_pct"], info["diagonal"]),
        "# attempt: %d (0: the setting; 1: h 7 %% smaller; 2: and the other "
        "algorithm; after a crash or a failed check)" % attempt,
        "# brep_tolerance: %g of the diagonal (curve points farther from an "
        "adjacent surface are projected onto it; largest distance left "
        "%.3g)" % (TOL, m["reparam_err"]),
    ]
    off = os.path.join(out, name + ".off")
    gd.write_off(off, m["V"], m["F"])
    header, FE = gd.write_edges(os.path.join(out, name + ".edges"), name,
                                model, setting, opts, h, 1.0, m, 0,
                                description=description, extra=extra)
    problems, _ = gd.check_files(out, name)
    if problems:
        raise MeshError("file check of %s: %s" % (name, "; ".join(problems)))
    base = dict(part=model, variant=setting, vertices=len(m["V"]),
                triangles=len(m["F"]), edges=len(m["E"]),
                feature_edges=int(m["feature"].sum()), source=name)
    summary = dict(attempt=attempt, h=h, solids_in_file=info["solids_in_file"],
                   solids=info["solids"], curves=m["ncurves"],
                   curve_counts=m["curve_counts"], near=m["near_threshold"],
                   thin_pct=res["thin_pct"], min_angle=res["min_angle"],
                   normal_max=res["normal_max"], feat_min=res["feat_min"],
                   vol_err=res["vol_err"], seconds=time.time() - t0)
    rows = [dict(base, name=name, noise=0.0, seed=0, summary=summary)]
    for pct in job["noise"]:
        nn = gd.noise_name(name, pct)
        seed = gd.noise_seed(name, pct)
        gd.write_off(os.path.join(out, nn + ".off"),
                     gd.add_noise(m["V"], pct, seed), m["F"])
        gd.write_noisy_edges(os.path.join(out, nn + ".edges"), nn, name, pct,
                             seed, header, FE)
        problems, _ = gd.check_files(out, nn, name, pct)
        if problems:
            raise MeshError("file check of %s: %s" % (nn, "; ".join(
                problems)))
        rows.append(dict(base, name=nn, noise=pct, seed=seed))
    return rows


def describe_failure(failures):
    parts = []
    for attempt, code, last in failures:
        if code is None:
            what = "stopped"
        elif code < 0:
            what = "signal %d%s" % (-code, " (SIGABRT)" if code == -6 else "")
        else:
            what = "exit %d" % code
        parts.append("attempt %d: %s: %s" % (attempt, what, last))
    return " | ".join(parts)


def remove_outputs(out, job):
    for n in [job["name"]] + [gd.noise_name(job["name"], p)
                              for p in job["noise"]]:
        for ext in (".off", ".edges"):
            p = os.path.join(out, n + ext)
            if os.path.exists(p):
                os.remove(p)


MODELS_COLUMNS = ["name", "model", "setting", "status", "attempt", "h",
                  "solids_in_file", "solids", "vertices", "triangles", "edges",
                  "feature_edges", "curves", "feature_curves", "smooth_curves",
                  "seam_curves", "mixed_curves", "near_threshold_edges",
                  "thin_tri_pct", "min_tri_angle", "normal_dih_max", "seconds",
                  "reason"]


def models_line(job, rows, failures, seconds):
    if rows:
        r, s = rows[0], rows[0]["summary"]
        cc = s["curve_counts"]
        vals = [job["name"], job["model"], job["setting"], "ok", s["attempt"],
                "%.4g" % s["h"], s["solids_in_file"], s["solids"],
                r["vertices"], r["triangles"], r["edges"], r["feature_edges"],
                s["curves"], cc["feature"], cc["smooth"], cc["seam"],
                cc["mixed"], s["near"], "%.1f" % s["thin_pct"],
                "%.2f" % s["min_angle"], "%.1f" % s["normal_max"],
                "%.1f" % seconds,
                describe_failure(failures) if failures else "-"]
    else:
        vals = [job["name"], job["model"], job["setting"], "FAILED"] + \
            ["-"] * (len(MODELS_COLUMNS) - 6) + ["%.1f" % seconds,
                                                 describe_failure(failures)]
    return "\t".join(str(v) for v in vals)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--split", choices=sorted(SPLITS), default="eval",
                    help="which models: eval (%s) or train (%s); default "
                    "eval" % (", ".join(SPLITS["eval"]),
                              ", ".join(SPLITS["train"])))
    ap.add_argument("--models", help="comma-separated model names (file "
                    "names without .step.gz etc.) of the split; default all")
    ap.add_argument("--settings", default=",".join(SETTINGS),
                    help="comma-separated mesher settings (default "
                    "%(default)s)")
    ap.add_argument("--noise", default=",".join("%g" % p for p in NOISE_PCT),
                    help="noise levels in %% of the largest side, or 'none' "
                    "(default %(default)s)")
    ap.add_argument("--out", help="output directory")
    ap.add_argument("--models-dir", default=DEFAULT_MODELS_DIR,
                    help="the gzip'd STEP/BREP files (default "
                    "../shared/cad/models beside the repository)")
    ap.add_argument("--jobs", type=int, default=1, help="meshes at once")
    ap.add_argument("--timeout", type=float, default=TIMEOUT,
                    help="seconds per attempt (default %(default)g)")
    ap.add_argument("--list", action="store_true",
                    help="list the models of the split and the settings")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)

    if a.worker:  # child process of run_job: one job, rows as JSON
        try:
            rows = make_mesh(json.loads(a.worker))
        except Exception as e:  # one line: the reason listed in models.tsv
            sys.stderr.write("%s: %s\n" % (type(e).__name__, " ".join(
                str(e).split())))
            return 1
        print(json.dumps(rows, default=lambda x: x.item()))
        return 0

    if not os.path.isdir(a.models_dir):
        ap.error("no model directory %s (--models-dir)" % a.models_dir)
    files = model_files(a.models_dir)
    names = [n for n in files if split_of(n) == a.split]
    if a.models:
        wanted = [m for m in a.models.split(",") if m]
        for m in wanted:
            if m not in files:
                ap.error("unknown model %r (see --list)" % m)
            if split_of(m) != a.split:
                ap.error("model %r is not in the %s split" % (m, a.split))
        names = [n for n in names if n in wanted]
    settings = [s for s in a.settings.split(",") if s]
    for s in settings:
        if s not in SETTINGS:
            ap.error("unknown setting %r (%s)" % (s, ", ".join(SETTINGS)))
    if a.list:
        print("models (%s split, %s):" % (a.split, a.models_dir))
        for n in names:
            print("  %s" % files[n])
        print("settings:")
        for s, v in SETTINGS.items():
            print("  %-8s h = %g %% of the diagonal, %s" % (
                s, v["size_pct"], gd.VARIANTS[v["options"]]))
        return 0
    if not a.out:
        ap.error("give --out DIR (or --list)")
    try:
        noise = [] if a.noise == "none" else \
            [float(x) for x in a.noise.split(",")]
    except ValueError:
        ap.error("--noise: comma-separated numbers or 'none'")
    if any(not (x > 0) for x in noise):
        ap.error("--noise levels must be positive")
    os.makedirs(a.out, exist_ok=True)
    notes = model_notes(a.models_dir)
    jobs = []
    for n in names:
        sha1 = sha1_of(os.path.join(a.models_dir, files[n]))
        for s in settings:
            jobs.append(dict(name="%s_%s" % (n, s), model=n, setting=s,
                             file=files[n], sha1=sha1,
                             notes=notes.get(files[n][:-3], "").split(";")[0],
                             models_dir=os.path.abspath(a.models_dir),
                             out=a.out, noise=noise))

    t0 = time.time()

    def one(job):
        failures = []
        t1 = time.time()
        rows = gd.run_job(job, script=__file__, failures=failures,
                          timeout=a.timeout, skip_after_timeout=True)
        if rows is None:
            remove_outputs(a.out, job)
        line = models_line(job, rows, failures, time.time() - t1)
        print(line, flush=True)
        return rows, line

    print("\t".join(MODELS_COLUMNS), flush=True)
    from concurrent.futures import ThreadPoolExecutor
    with ThreadPoolExecutor(max(1, a.jobs)) as pool:
        results = list(pool.map(one, jobs))
    elapsed = time.time() - t0
    rows = [r for rs, _ in results if rs for r in rs]
    gd.write_manifest(os.path.join(a.out, "manifest.tsv"), rows)
    with open(os.path.join(a.out, "models.tsv"), "w", newline="\n") as f:
        f.write("\t".join(MODELS_COLUMNS) + "\n")
        f.write("".join(line + "\n" for _, line in results))
    failed = [j for j, (rs, _) in zip(jobs, results) if not rs]
    clean = [r for r in rows if r["noise"] == 0]
    print("total: %d models, %d settings: %d of %d meshes made (%d with "
          "noisy copies: %d files), %d edges, %d feature edges, %.0f s"
          % (len(names), len(settings), len(clean), len(jobs), len(clean),
             len(rows), sum(r["edges"] for r in clean),
             sum(r["feature_edges"] for r in clean), elapsed))
    for s in settings:
        ok = sum(1 for r in clean if r["variant"] == s)
        print("setting %s: %d of %d models meshed" % (s, ok, len(names)))
    for j, (_, line) in zip(jobs, results):
        if j in failed:
            print("FAILED: %s: %s" % (j["name"], line.split("\t")[-1]))
    return 0 if clean else 1


if __name__ == "__main__":
    sys.exit(main())
