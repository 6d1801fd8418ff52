#!/usr/bin/python3
"""Labelled CAD triangle-mesh data set for FeatureLines.

Builds CAD solids with gmsh + OpenCASCADE (scripts/dataset_parts.py), meshes
their surfaces with several gmsh mesher settings and writes, per mesh,

  NAME.off    ASCII OFF, one closed, outward-oriented triangle surface
  NAME.edges  ground-truth feature edges: '#' header, then "i j" (0-based
              vertex ids, i < j, sorted), one feature edge per line

plus DIR/manifest.tsv.  Ground truth comes from the B-rep, not from the
mesh: a mesh edge is a feature edge when it is a 1D mesh element of a B-rep
curve across which the exact outward normals of the two surfaces differ by
more than FEATURE_ANGLE_DEG, or when it is a border edge.

Run with Debian's interpreter (it has gmsh and numpy):

  /usr/bin/python3 scripts/generate_dataset.py --out build/dataset --check
  /usr/bin/python3 scripts/generate_dataset.py --default-data Data
  /usr/bin/python3 scripts/generate_dataset.py --list

See docs/dataset.md.
"""

import argparse
import json
import math
import os
import resource
import subprocess
import sys
import time
import zlib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import gmsh  # noqa: E402

import dataset_parts  # noqa: E402

FEATURE_ANGLE_DEG = 5.0

ALGORITHMS = {1: "MeshAdapt", 5: "Delaunay", 6: "Frontal-Delaunay"}

# Mesher settings (variants).  `target_edges` calibrates the mesh size h
# (see calibrated_mesh); `curvature` is Mesh.MeshSizeFromCurvature (elements
# per 2 pi radians).
#  coarse, fine, medium: isotropic sizes, curvature-adapted.
#  cadlike: imitates a CAD tessellation export: no curvature sizing, curves
#    finely subdivided (size h on lines, >= 36 points per circle) but face
#    interiors coarse (size 8 h, no size propagation from the boundary), with
#    MeshAdapt: many fans of long thin triangles along the curves.
#  stretched: anisotropic long thin triangles.  gmsh has no anisotropic 2D
#    mesher for CAD surfaces, so the solid is compressed by 1/stretch along Z
#    (occ.dilate), meshed isotropically, and the vertices are mapped back:
#    triangles on faces parallel to Z are stretched `stretch` times along Z,
#    so that cylinders with a vertical axis become strips of long thin
#    triangles.  Exact normals map back with the inverse transpose.
VARIANTS = {
    "coarse": dict(algorithm=6, target_edges=4000, curvature=12),
    "fine": dict(algorithm=5, target_edges=16000, curvature=20),
    "cadlike": dict(algorithm=1, target_edges=3000, cadlike=True,
                    interior_factor=8.0, circle_points=36, curve_points=8,
                    turn_points=12),
    "stretched": dict(algorithm=6, target_edges=5000, curvature=0,
                      stretch=5.0, turn_points=12),
    # only used for the default mesh Data/bracket.off
    "medium": dict(algorithm=6, target_edges=11000, curvature=16),
}
DATASET_VARIANTS = ["coarse", "fine", "cadlike", "stretched"]
# (part, variant) pairs left out of the data set, with the reason
EXCLUDED = {
    ("cup", "stretched"): "gmsh 4.8 aborts (uncaught C++ exception) "
    "meshing the compressed cup at every attempt",
}

# Data/ (the files the README works with): (file name, part, variant)
DEFAULT_DATA = [
    ("bracket", "bracket", "medium"),
    ("sphere", "sphere", "coarse"),
    ("chamfer_box", "chamfer_box", "coarse"),
    ("roof_box", "roof_box", "coarse"),
    ("fandisk", "fandisk", "coarse"),
    ("cylinder_cadlike", "cylinder", "cadlike"),
]


# --------------------------------------------------------------------------
# gmsh session and meshing
# --------------------------------------------------------------------------
def _set(name, value):
    gmsh.option.setNumber(name, value)


def set_common_options():
    _set("General.Terminal", 0)
    _set("General.Verbosity", 1)
    _set("General.NumThreads", 1)
    _set("Mesh.MaxNumThreads1D", 1)
    _set("Mesh.MaxNumThreads2D", 1)
    _set("Mesh.MaxNumThreads3D", 1)
    _set("Geometry.OCCParallel", 0)
    _set("Mesh.RandomSeed", 1)
    _set("Mesh.RandomFactor", 1e-9)
    _set("Mesh.ElementOrder", 1)
    _set("Mesh.RecombineAll", 0)
    _set("Mesh.Smoothing", 1)


def mesher_options(variant, h):
    """gmsh options (name -> value) of `variant` at mesh size h."""
    v = VARIANTS[variant]
    opts = {"Mesh.Algorithm": v["algorithm"],
            "Mesh.MeshSizeExtendFromBoundary": 0}
    if v.get("cadlike"):
        opts.update({"Mesh.MeshSizeMax": v["interior_factor"] * h,
                     "Mesh.MeshSizeMin": 0,
                     "Mesh.MeshSizeFromPoints": 1,  # point sizes = h
                     "Mesh.MeshSizeFromCurvature": 0,
                     "Mesh.MinimumCirclePoints": v["circle_points"],
                     "Mesh.MinimumCurvePoints": v["curve_points"]})
    else:
        opts.update({"Mesh.MeshSizeMax": h,
                     "Mesh.MeshSizeMin": h / 12.0,
                     "Mesh.MeshSizeFromPoints": 0,
                     "Mesh.MeshSizeFromCurvature": v["curvature"],
                     "Mesh.MinimumCirclePoints": 7,
                     "Mesh.MinimumCurvePoints": 3})
    return opts


def build_model(part, variant):
    """Fresh gmsh model of `part` (compressed along Z for a stretched
    variant).  Returns (volume tag, z scale back to the real part, surface
    volume of the real part)."""
    gmsh.clear()
    set_common_options()
    gmsh.model.add(part)
    vol = dataset_parts.build(part)
    volume = gmsh.model.occ.getMass(3, vol)  # of the real part
    zscale = float(VARIANTS[variant].get("stretch", 1.0))
    turn = VARIANTS[variant].get("turn_points")
    bounds = surface_size_bounds(turn, zscale) if turn else {}
    if zscale != 1.0:
        def topology():
            return [(t, sorted(abs(int(c)) for c in
                               gmsh.model.getAdjacencies(2, t)[1]))
                    for _, t in gmsh.model.getEntities(2)]
        before = topology()
        gmsh.model.occ.dilate([(3, vol)], 0, 0, 0, 1, 1, 1.0 / zscale)
        gmsh.model.occ.synchronize()
        vol = dataset_parts._volume()
        if bounds and topology() != before:  # bounds keyed by surface tag
            raise MeshError("dilate changed the surface tags")
    set_size_bounds(bounds)
    _BOUNDS.clear()
    _BOUNDS.update(bounds)
    return vol, zscale, volume


_BOUNDS = {}  # size bounds of the current model (surface tag -> size)


def surface_size_bounds(turn_points, zscale):
    """Mesh-size bound per curved surface of the real part: 2 pi / (n k),
    k the largest principal curvature found at 9 x 9 parametric points, n
    = turn_points, so that a mesh edge turns by at most 2 pi / n of the
    surface normal.  For a stretched variant (meshed compressed by 1/zscale
    along Z, then stretched back) the bound of a surface whose normal has a
    Z component somewhere is divided by zscale: the stretch lengthens its
    edges up to zscale times.  Surfaces whose normals are all horizontal
    (cylinders, cones... along Z) keep their bound: their curvature
    directions are horizontal and not stretched.  Planes get no bound."""
    out = {}
    g = np.linspace(0.0, 1.0, 9)
    uu, vv = np.meshgrid(g, g)
    for _, s in gmsh.model.getEntities(2):
        b0, b1 = gmsh.model.getParametrizationBounds(2, s)
        uv = np.c_[b0[0] + uu.ravel() * (b1[0] - b0[0]),
                   b0[1] + vv.ravel() * (b1[1] - b0[1])].ravel().tolist()
        kmax, kmin, _, _ = gmsh.model.getPrincipalCurvatures(s, uv)
        k = float(np.max(np.abs(np.r_[kmax, kmin])))
        if not (k > 1e-9) or not np.isfinite(k):
            continue
        bound = 2.0 * math.pi / (turn_points * k)
        if zscale != 1.0:
            n = np.asarray(gmsh.model.getNormal(s, uv)).reshape(-1, 3)
            if np.max(np.abs(n[:, 2])) > 1e-6:
                bound /= zscale
        out[s] = bound
    return out


def set_size_bounds(bounds):
    """Mesh size callback: min of gmsh's size and the bound of the surface
    being meshed (curves: of their adjacent surfaces)."""
    if not bounds:
        gmsh.model.mesh.removeSizeCallback()
        return
    cb = dict(((2, s), b) for s, b in bounds.items())
    for _, c in gmsh.model.getEntities(1):
        up = [bounds[int(s)] for s in gmsh.model.getAdjacencies(1, c)[0]
              if int(s) in bounds]
        if up:
            cb[(1, c)] = min(up)

    def size(dim, tag, x, y, z):
        return cb.get((dim, tag), 1e22)
    gmsh.model.mesh.setSizeCallback(size)


def build_and_mesh(part, variant, h, attempt=0):
    """Fresh gmsh model of `part`, meshed (2D) with `variant` at size h.
    A third attempt (after two gmsh crashes) changes the algorithm."""
    vol, zscale, volume = build_model(part, variant)
    opts = mesher_options(variant, h)
    if attempt >= 2:
        opts["Mesh.Algorithm"] = {6: 5, 5: 6, 1: 6}[opts["Mesh.Algorithm"]]
    if _BOUNDS:  # the curvature bounds must not be overridden
        opts["Mesh.MeshSizeMin"] = min(opts["Mesh.MeshSizeMin"],
                                       min(_BOUNDS.values()))
    for k, val in opts.items():
        _set(k, val)
    if VARIANTS[variant].get("cadlike"):
        gmsh.model.mesh.setSize(gmsh.model.getEntities(0), h)
    gmsh.model.mesh.generate(2)
    return vol, opts, zscale, volume


def count_mesh_edges():
    tris = []
    for _, s in gmsh.model.getEntities(2):
        types, _, nodes = gmsh.model.mesh.getElements(2, s)
        for ty, nd in zip(types, nodes):
            tris.append(np.asarray(nd, dtype=np.int64).reshape(-1, 3))
    t = np.concatenate(tris)
    e = np.sort(np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]]),
                axis=1)
    return len(np.unique(e[:, 0] * (int(e.max()) + 1) + e[:, 1]))


def total_area():
    return sum(gmsh.model.occ.getMass(2, s)
               for _, s in gmsh.model.getEntities(2))


def calibrated_mesh(part, variant, attempt=0, max_iter=5):
    """Mesh `part` so that its edge count is near the variant's target.

    The first size comes from the B-rep area (an equilateral mesh of size h
    has about 3.46 A / h^2 edges); it is then corrected a few times by
    (edges / target)^(1/p), p = 2 (1.5 for cadlike, whose edges mostly sit
    on curves).  Every trial rebuilds the model from scratch, so the final
    mesh depends on its (recorded) size h only.  h stays within [h0 / 3,
    3 h0] of the first size h0: on parts whose size is set by the curvature
    bounds the target cannot be reached.  `attempt` > 0 (a retry after gmsh
    crashed) starts from a 7 % smaller size per attempt."""
    v = VARIANTS[variant]
    target = v["target_edges"]
    p = 1.5 if v.get("cadlike") else 2.0
    build_model(part, variant)
    h = math.sqrt(3.46 * total_area() / target)
    if v.get("cadlike"):
        h /= 3.0
    h0 = h * (1.0 - 0.07 * attempt)
    h = float("%.4g" % h0)
    for it in range(max_iter):
        vol, opts, zscale, volume = build_and_mesh(part, variant, h, attempt)
        ne = count_mesh_edges()
        ratio = ne / float(target)
        if 0.8 <= ratio <= 1.25 or it == max_iter - 1:
            break
        hn = float("%.4g" % min(3 * h0, max(h0 / 3,
                                            h * ratio ** (1.0 / p))))
        if hn == h:
            break
        h = hn
    return vol, opts, h, zscale, volume


# --------------------------------------------------------------------------
# mesh extraction, orientation and ground truth
# --------------------------------------------------------------------------
class MeshError(RuntimeError):
    pass


def tri_normals(V, F):
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    a = np.linalg.norm(n, axis=1)
    return n / np.maximum(a, 1e-300)[:, None], 0.5 * a


def edge_table(F):
    """Unique undirected edges of F and, for each, its incident triangles.

    Returns E (ne x 2, i < j, sorted lexicographically), the list of
    incident triangles per edge as (ne x 2) array (-1 where missing) and the
    count of incident triangles per edge."""
    m = len(F)
    he = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    tri = np.tile(np.arange(m), 3)
    lo = he.min(axis=1)
    hi = he.max(axis=1)
    n = int(F.max()) + 1
    key = lo * n + hi
    order = np.argsort(key, kind="stable")
    ks = key[order]
    uniq, start, count = np.unique(ks, return_index=True, return_counts=True)
    E = np.stack([uniq // n, uniq % n], axis=1)
    inc = -np.ones((len(uniq), 2), dtype=np.int64)
    inc[:, 0] = tri[order[start]]
    two = count >= 2
    inc[two, 1] = tri[order[start[two] + 1]]
    return E, inc, count


def orient_consistently(F):
    """Flip triangles so that neighbours agree (BFS); one pass per
    connected component.  Requires a manifold mesh.  Returns (F, ncomp)."""
    F = F.copy()
    m = len(F)
    E, inc, count = edge_table(F)
    if np.any(count != 2):
        raise MeshError("not a closed 2-manifold: %d edges with 1 triangle, "
                        "%d with >2" % (np.sum(count == 1),
                                        np.sum(count > 2)))
    # direction of each edge in each incident triangle (+1: i->j appears)
    def has_dir(t, i, j):
        f = F[t]
        return ((f[:, 0] == i) & (f[:, 1] == j)) | \
               ((f[:, 1] == i) & (f[:, 2] == j)) | \
               ((f[:, 2] == i) & (f[:, 0] == j))
    d0 = has_dir(inc[:, 0], E[:, 0], E[:, 1])
    d1 = has_dir(inc[:, 1], E[:, 0], E[:, 1])
    same = d0 == d1  # same direction: the two triangles disagree
    nbr = [[] for _ in range(m)]
    for (a, b), s in zip(inc.tolist(), same.tolist()):
        nbr[a].append((b, s))
        nbr[b].append((a, s))
    flip = np.zeros(m, dtype=bool)
    seen = np.zeros(m, dtype=bool)
    ncomp = 0
    comp = np.zeros(m, dtype=np.int64)
    for seed in range(m):
        if seen[seed]:
            continue
        ncomp += 1
        seen[seed] = True
        comp[seed] = ncomp - 1
        stack = [seed]
        while stack:
            t = stack.pop()
            ft = flip[t]
            for u, s in nbr[t]:
                want = ft ^ s
                if not seen[u]:
                    seen[u] = True
                    flip[u] = want
                    comp[u] = ncomp - 1
                    stack.append(u)
                elif flip[u] != want:
                    raise MeshError("non-orientable surface")
    F[flip] = F[flip][:, [0, 2, 1]]
    return F, ncomp, comp


def signed_volume(V, F):
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.sum(np.einsum("ij,ij->i", a, np.cross(b, c)))) / 6.0


def curve_params(c, lines, tag_xyz, tol):
    """Curve parameters (u0, u1) of the end nodes of the 1D elements
    `lines` (node tags, in mesh order) of curve c, checked against the
    node coordinates with gmsh.model.getValue."""
    ntag, _, par = gmsh.model.mesh.getNodes(1, c, includeBoundary=False,
                                            returnParametricCoord=True)
    pmap = dict(zip(np.asarray(ntag).tolist(), np.asarray(par).tolist()))
    tmin, tmax = [float(x[0]) for x in gmsh.model.getParametrizationBounds(1, c)]
    nl = len(lines)
    for ends in ((tmin, tmax), (tmax, tmin)):
        u = np.empty((nl, 2))
        ok = True
        for k, (a, b) in enumerate(lines.tolist()):
            for j, n in enumerate((a, b)):
                if n in pmap:
                    u[k, j] = pmap[n]
                elif k == 0 and j == 0:
                    u[k, j] = ends[0]
                elif k == nl - 1 and j == 1:
                    u[k, j] = ends[1]
                else:
                    ok = False
        if not ok:
            continue
        xyz = np.asarray(gmsh.model.getValue(1, c, u.ravel().tolist()))
        xyz = xyz.reshape(nl, 2, 3)
        ref = np.stack([tag_xyz(lines[:, 0]), tag_xyz(lines[:, 1])], axis=1)
        if np.max(np.abs(xyz - ref)) <= tol:
            return u
    raise MeshError("cannot recover the parameters of curve %d" % c)


def extract(vol, zscale=1.0, vol_cad=None, tol=1e-6):
    """Mesh of the model as (V, F, tri_surf) plus ground truth.

    vol: the volume tag of the solid, or a list of the tags of disjoint
    solids (their surfaces become separate closed components, each
    oriented outward; scripts/cad_models.py).

    tol: geometric tolerance of the B-rep, relative to the bounding-box
    diagonal: mesh nodes must lie on their curve within it, and a curve
    point whose (u, v) from gmsh.model.reparametrizeOnSurface is farther
    than it from the point is projected onto the surface instead
    (gmsh.model.getClosestPoint). 1e-6 for the data set's exact solids;
    imported STEP files need more (their vertices and curves lie on their
    surfaces only within the file's tolerances).

    zscale: the model was compressed by 1/zscale along Z (stretched
    variant); vertices are scaled back by zscale and the exact normals by
    1/zscale (inverse transpose), before any angle is measured.

    Returns a dict with V (nv x 3), F (nf x 3, outward oriented), E (all
    edges), feature mask over E, exact angle over E (nan off curves), and
    bookkeeping for the header and the self-check."""
    # ---- triangles, with the B-rep surface of each
    vols = list(vol) if isinstance(vol, (list, tuple)) else [vol]
    surfs = [s for _, s in gmsh.model.getEntities(2)]
    bnd = sorted(abs(t) for _, t in gmsh.model.getBoundary(
        [(3, v) for v in vols], oriented=False))
    if sorted(surfs) != bnd:
        raise MeshError("surfaces %r are not the boundary %r of the solid"
                        % (surfs, bnd))
    T, TS = [], []
    for s in surfs:
        types, _, nodes = gmsh.model.mesh.getElements(2, s)
        for ty, nd in zip(types, nodes):
            if ty != 2:
                raise MeshError("surface %d has element type %d" % (s, ty))
            a = np.asarray(nd, dtype=np.int64).reshape(-1, 3)
            T.append(a)
            TS.append(np.full(len(a), s, dtype=np.int64))
    T = np.concatenate(T)
    TS = np.concatenate(TS)
    ntags, coords, _ = gmsh.model.mesh.getNodes()
    ntags = np.asarray(ntags, dtype=np.int64)
    coords = np.asarray(coords).reshape(-1, 3)
    xyz_of = np.full((int(ntags.max()) + 1, 3), np.nan)
    xyz_of[ntags] = coords
    used = np.unique(T)
    V = xyz_of[used] * np.array([1.0, 1.0, zscale])
    if np.isnan(V).any():
        raise MeshError("triangle node without coordinates")
    F = np.searchsorted(used, T)
    index_of = -np.ones(int(ntags.max()) + 1, dtype=np.int64)
    index_of[used] = np.arange(len(used))

    diag = float(np.linalg.norm(V.max(0) - V.min(0)))
    # duplicated vertices would break the conformity
    q = np.round((V - V.min(0)) / (1e-9 * diag)).astype(np.int64)
    if len(np.unique(q, axis=0)) != len(V):
        raise MeshError("duplicate vertex positions")
    if len(np.unique(np.sort(F, axis=1), axis=0)) != len(F):
        raise MeshError("duplicate triangles")

    # ---- orientation: consistent by propagation, then outward
    F, ncomp, comp = orient_consistently(F)
    for k in range(ncomp):
        sel = comp == k
        if signed_volume(V, F[sel]) < 0:
            F[sel] = F[sel][:, [0, 2, 1]]
    vol_mesh = signed_volume(V, F)
    if vol_cad is None:
        vol_cad = sum(gmsh.model.occ.getMass(3, v) for v in vols) * zscale
    N, A = tri_normals(V, F)

    E, inc, _ = edge_table(F)
    ne = len(E)
    nv = len(V)
    ekey = E[:, 0] * nv + E[:, 1]

    def edge_ids(i, j):
        lo, hi = np.minimum(i, j), np.maximum(i, j)
        pos = np.searchsorted(ekey, lo * nv + hi)
        if np.any(pos >= ne) or np.any(ekey[np.minimum(pos, ne - 1)]
                                       != lo * nv + hi):
            raise MeshError("1D element is not a triangle edge")
        return pos

    # ---- B-rep curves: exact normals of both surfaces at edge midpoints
    on_curve = np.full(ne, -1, dtype=np.int64)  # curve tag per edge
    angle = np.full(ne, np.nan)                  # exact angle (degrees)
    border = np.zeros(ne, dtype=bool)
    seam = np.zeros(ne, dtype=bool)
    records = []  # (edge ids, surface, exact normals, triangle normals)
    reparam_err = 0.0  # largest distance curve point - its (u, v) on a surface
    curve_info = []
    for _, c in gmsh.model.getEntities(1):
        types, _, nodes = gmsh.model.mesh.getElements(1, c)
        if len(types) == 0:
            continue  # degenerate curve (pole, apex): no mesh edge
        if list(types) != [1]:
            raise MeshError("curve %d has element types %r" % (c, types))
        lines = np.asarray(nodes[0], dtype=np.int64).reshape(-1, 2)
        u = curve_params(c, lines, lambda t: xyz_of[t], tol * diag)
        tmid = u.mean(axis=1)
        ids = edge_ids(index_of[lines[:, 0]], index_of[lines[:, 1]])
        if np.any(on_curve[ids] >= 0):
            raise MeshError("mesh edge on two curves")
        on_curve[ids] = c
        t0, t1 = inc[ids, 0], inc[ids, 1]
        s0 = TS[t0]
        s1 = np.where(t1 >= 0, TS[np.maximum(t1, 0)], -1)
        up = set(int(x) for x in gmsh.model.getAdjacencies(1, c)[0])
        kinds = set()
        for k in range(len(ids)):
            if t1[k] < 0:
                border[ids[k]] = True
                kinds.add("border")
            elif s0[k] == s1[k]:
                seam[ids[k]] = True
                kinds.add("seam")
            else:
                kinds.add("crease")
            for s in (s0[k], s1[k]):
                if s >= 0 and int(s) not in up:
                    raise MeshError("curve %d: triangle of surface %d is "
                                    "not adjacent" % (c, s))
        # exact normals, per surface, for the edges between two surfaces
        two = (t1 >= 0) & (s0 != s1)
        if np.any(two):
            for side in (0, 1):
                tt = (t0 if side == 0 else t1)[two]
                ss = (s0 if side == 0 else s1)[two]
                for s in np.unique(ss):
                    sel = ss == s
                    uv = gmsh.model.reparametrizeOnSurface(
                        1, c, tmid[two][sel].tolist(), int(s))
                    on_s = np.asarray(gmsh.model.getValue(2, int(s), uv))
                    on_c = np.asarray(gmsh.model.getValue(
                        1, c, tmid[two][sel].tolist()))
                    far = np.abs(on_s - on_c).reshape(-1, 3).max(axis=1) \
                        > tol * diag
                    if np.any(far):
                        uv = np.asarray(uv).reshape(-1, 2)
                        _, puv = gmsh.model.getClosestPoint(
                            2, int(s), on_c.reshape(-1, 3)[far].ravel()
                            .tolist())
                        uv[far] = np.asarray(puv).reshape(-1, 2)
                        uv = uv.ravel().tolist()
                        on_s = np.asarray(gmsh.model.getValue(2, int(s), uv))
                    reparam_err = max(reparam_err, float(np.max(np.abs(
                        on_s - on_c))))
                    n = np.asarray(gmsh.model.getNormal(int(s), uv))
                    n = n.reshape(-1, 3) * np.array([1.0, 1.0, 1.0 / zscale])
                    n /= np.maximum(np.linalg.norm(n, axis=1), 1e-300)[:, None]
                    records.append((ids[two][sel], side, int(s), n,
                                    N[tt[sel]]))
        curve_info.append((c, gmsh.model.getType(1, c), len(ids), kinds))

    # one sign per surface: orient gmsh's normal like the outward triangles
    # next to the curves (majority of the boundary edges of the surface)
    vote = {}
    for ids, side, s, n, nt in records:
        vote[s] = vote.get(s, 0.0) + float(np.sum(np.sign(
            np.einsum("ij,ij->i", n, nt))))
    sign = {s: (1.0 if v >= 0 else -1.0) for s, v in vote.items()}
    disagree = 0
    nrm = [np.full((ne, 3), np.nan), np.full((ne, 3), np.nan)]
    for ids, side, s, n, nt in records:
        n = n * sign[s]
        disagree += int(np.sum(np.einsum("ij,ij->i", n, nt) <= 0))
        nrm[side][ids] = n
    crease = ~np.isnan(nrm[0][:, 0])
    d = np.einsum("ij,ij->i", nrm[0][crease], nrm[1][crease])
    angle[crease] = np.degrees(np.arccos(np.clip(d, -1.0, 1.0)))
    # mesh edges between two surfaces must all lie on curves
    sA = TS[inc[:, 0]]
    sB = np.where(inc[:, 1] >= 0, TS[np.maximum(inc[:, 1], 0)], -1)
    off_curve = np.sum((sA != sB) & (on_curve < 0))
    if off_curve:
        raise MeshError("%d mesh edges between two surfaces are not on a "
                        "curve" % off_curve)

    feature = border | (crease & (np.nan_to_num(angle) > FEATURE_ANGLE_DEG))

    # curve summary
    ncurv = dict(feature=0, smooth=0, seam=0, mixed=0)
    for c, ctype, n, kinds in curve_info:
        sel = on_curve == c
        f = feature[sel]
        if "seam" in kinds and len(kinds) == 1:
            ncurv["seam"] += 1
        elif f.all():
            ncurv["feature"] += 1
        elif not f.any():
            ncurv["smooth"] += 1
        else:
            ncurv["mixed"] += 1
    near = crease & (np.abs(np.nan_to_num(angle) - FEATURE_ANGLE_DEG) < 3.0)
    return dict(V=V, F=F, E=E, inc=inc, N=N, A=A, TS=TS, feature=feature,
                angle=angle, border=border, seam=seam, on_curve=on_curve,
                ncurves=len(curve_info), curve_counts=ncurv,
                sign_disagree=disagree, near_threshold=int(np.sum(near)),
                vol_mesh=vol_mesh, vol_cad=vol_cad, ncomp=ncomp,
                reparam_err=reparam_err)


# --------------------------------------------------------------------------
# self-check (independent of the B-rep normals: discrete dihedral angles)
# --------------------------------------------------------------------------
def planar_surfaces():
    """Tags of the planar surfaces of the model: gmsh type "Plane", or both
    principal curvatures zero at 25 points (planes stay planes under the
    affine map of the stretched variant but become B-spline surfaces)."""
    out = set()
    g = np.linspace(0.1, 0.9, 5)
    uu, vv = np.meshgrid(g, g)
    for _, s in gmsh.model.getEntities(2):
        if gmsh.model.getType(2, s) == "Plane":
            out.add(s)
            continue
        b0, b1 = gmsh.model.getParametrizationBounds(2, s)
        uv = np.c_[b0[0] + uu.ravel() * (b1[0] - b0[0]),
                   b0[1] + vv.ravel() * (b1[1] - b0[1])].ravel().tolist()
        kmax, kmin, _, _ = gmsh.model.getPrincipalCurvatures(s, uv)
        if np.max(np.abs(np.r_[kmax, kmin])) < 1e-9:
            out.add(s)
    return out


def self_check(m, planar, components=1):
    """Self-check of an extracted mesh m; `components`: the number of
    closed components expected (1: one solid)."""
    E, inc, N, feature = m["E"], m["inc"], m["N"], m["feature"]
    closed = inc[:, 1] >= 0
    dih = np.full(len(E), 180.0)
    d = np.einsum("ij,ij->i", N[inc[closed, 0]], N[inc[closed, 1]])
    dih[closed] = np.degrees(np.arccos(np.clip(d, -1.0, 1.0)))
    TS = m["TS"]
    sA = TS[inc[:, 0]]
    sB = np.where(closed, TS[np.maximum(inc[:, 1], 0)], -1)
    planar_tri = np.isin(TS, sorted(planar))
    inside_plane = closed & (sA == sB) & planar_tri[inc[:, 0]]
    pp = closed & (sA != sB) & planar_tri[inc[:, 0]] & \
        planar_tri[np.maximum(inc[:, 1], 0)]
    fd = dih[feature]
    V, F = m["V"], m["F"]
    ang = np.full(len(F), 180.0)
    for k in range(3):
        a = V[F[:, (k + 1) % 3]] - V[F[:, k]]
        b = V[F[:, (k + 2) % 3]] - V[F[:, k]]
        c = np.einsum("ij,ij->i", a, b) / np.maximum(
            np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1), 1e-300)
        ang = np.minimum(ang, np.degrees(np.arccos(np.clip(c, -1, 1))))
    res = dict(
        feature_edges=int(feature.sum()),
        feat_min=float(fd.min()) if len(fd) else float("nan"),
        feat_median=float(np.median(fd)) if len(fd) else float("nan"),
        feat_below5=int(np.sum(fd < 5.0)),
        normal_over20=int(np.sum(~feature & (dih > 20.0))),
        normal_max=float(dih[~feature].max()) if (~feature).any() else 0.0,
        plane_max=float(dih[inside_plane].max()) if inside_plane.any()
        else 0.0,
        pp_err=float(np.max(np.abs(dih[pp] - m["angle"][pp])))
        if pp.any() else 0.0,
        vol_err=abs(m["vol_mesh"] - m["vol_cad"]) / m["vol_cad"],
        sign_disagree=m["sign_disagree"],
        ncomp=m["ncomp"],
        min_angle=float(ang.min()),
        thin_pct=100.0 * float(np.mean(ang < 10.0)),
    )
    ok = (res["plane_max"] < 1e-3 and res["pp_err"] < 1e-3
          and res["ncomp"] == components and m["vol_mesh"] > 0
          and res["vol_err"] < 0.05 and res["sign_disagree"] == 0)
    res["ok"] = ok
    return res


CHECK_HEADER = ("name\tedges\tfeat\tfeat_dih_min\tfeat_dih_med\tfeat_dih<5"
                "\tnormal_dih>20\tnormal_dih_max\tplanar_dih_max"
                "\tplane_pair_err\tvol_err\tsign_disagree\tmin_tri_angle"
                "\ttri_angle<10(%)\tok")


def check_line(name, ne, r):
    return ("%s\t%d\t%d\t%.2f\t%.2f\t%d\t%d\t%.2f\t%.1e\t%.1e\t%.1e\t%d"
            "\t%.2f\t%.1f\t%s"
            % (name, ne, r["feature_edges"], r["feat_min"], r["feat_median"],
               r["feat_below5"], r["normal_over20"], r["normal_max"],
               r["plane_max"], r["pp_err"], r["vol_err"],
               r["sign_disagree"], r["min_angle"], r["thin_pct"],
               "ok" if r["ok"] else "FAIL"))


# --------------------------------------------------------------------------
# output
# --------------------------------------------------------------------------
def write_off(path, V, F):
    with open(path, "w", newline="\n") as f:
        f.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        f.write("".join("%.17g %.17g %.17g\n" % tuple(p)
                        for p in V.tolist()))
        f.write("".join("3 %d %d %d\n" % tuple(t) for t in F.tolist()))


def write_edges(path, name, part, variant, opts, h, zscale, m, attempt=0,
                description=None, extra=()):
    """Writes NAME.edges; `description` replaces the part builder's
    docstring (a part that is not in dataset_parts), `extra` are more
    '# key: value' header lines, written before the format line."""
    FE = m["E"][m["feature"]]  # E is sorted, i < j
    cc = m["curve_counts"]
    if description is None:
        description = dataset_parts.describe(part)
    lines = [
        "# FeatureLines ground truth: feature edges of %s.off" % name,
        "# part: %s - %s" % (part, description),
        "# variant: %s%s" % (variant, "" if not attempt else
                             " (attempt %d: gmsh crashed before)" % attempt),
        "# mesher: gmsh %s + OpenCASCADE, 2D mesh; %s" % (
            gmsh.__version__, ", ".join(
                "%s=%s" % (k, ("%.6g" % v) if isinstance(v, float) else v)
                for k, v in sorted(opts.items()))),
        "# mesh size h: %.6g (Mesh.Algorithm %d = %s)%s" % (
            h, opts["Mesh.Algorithm"], ALGORITHMS[opts["Mesh.Algorithm"]],
            "" if zscale == 1.0 else "; meshed compressed by 1/%g along Z "
            "(occ.dilate), vertices scaled back by %g" % (zscale, zscale)),
        "# rule: a mesh edge is a feature edge iff it is a 1D mesh element "
        "of a B-rep curve across which the exact outward normals of the two "
        "surfaces (gmsh.model.getNormal at the edge midpoint) differ by "
        "more than the feature angle, or a border edge. Seams of periodic "
        "surfaces and tangent (fillet) curves are normal edges.",
        "# feature_angle_deg: %g" % FEATURE_ANGLE_DEG,
        "# vertices: %d" % len(m["V"]),
        "# triangles: %d" % len(m["F"]),
        "# edges: %d" % len(m["E"]),
        "# feature_edges: %d" % len(FE),
        "# border_edges: %d" % int(m["border"].sum()),
        "# curves: %d (feature %d, smooth %d, seam %d, mixed %d)" % (
            m["ncurves"], cc["feature"], cc["smooth"], cc["seam"],
            cc["mixed"]),
        "# curve_edges_within_3deg_of_threshold: %d" % m["near_threshold"],
    ] + list(extra) + [
        "# format: one feature edge per line, two 0-based vertex ids of the "
        "OFF file, i < j, sorted",
    ]
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")
        f.write("".join("%d %d\n" % (i, j) for i, j in FE.tolist()))
    return lines, FE


# --------------------------------------------------------------------------
# noisy copies (the paper's protocol)
# --------------------------------------------------------------------------
NOISE_PCT = (0.1, 0.25, 0.5)


def noise_name(name, pct):
    return "%s_noise%g" % (name, pct)


def noise_seed(name, pct):
    """Seed of the noisy copy of mesh `name` at `pct` %: CRC-32 of the
    ASCII string "NAME/noisePCT" (PCT printed with %g), so that a mesh gets
    the same noise whatever subset of the data set is generated."""
    return zlib.crc32(("%s/noise%g" % (name, pct)).encode("ascii"))


def normalize_points(V):
    """Bounding-box centre to 0, largest bounding-box side to 1 (as
    fl::addGaussianNoise with normalize = true)."""
    lo, hi = V.min(axis=0), V.max(axis=0)
    largest = float((hi - lo).max())
    return (V - 0.5 * (lo + hi)) / largest


def add_noise(V, pct, seed):
    """Normalised copy of V plus Gaussian noise of standard deviation
    pct % of the largest side (= pct / 100 after normalisation) on every
    coordinate; numpy's PCG64 generator seeded with `seed`, draws in
    vertex order x, y, z."""
    rng = np.random.Generator(np.random.PCG64(seed))
    return normalize_points(V) + rng.standard_normal(V.shape) * (pct / 100.0)


def write_noisy_edges(path, name, source, pct, seed, header, FE):
    lines = [
        "# FeatureLines ground truth: feature edges of %s.off" % name,
        "# noisy copy of %s.off: normalised (bounding-box centre at 0, "
        "largest side 1), then Gaussian noise on every coordinate" % source,
        "# noise_sigma_pct: %g (of the largest bounding-box side)" % pct,
        "# noise_seed: %d (numpy PCG64, draws in vertex order x y z)" % seed,
        "# vertex ids and triangles are those of %s.off; the ground truth "
        "is that of the clean original" % source,
    ] + header[1:]
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")
        f.write("".join("%d %d\n" % (i, j) for i, j in FE.tolist()))


# --------------------------------------------------------------------------
# one job: a part meshed with one variant, and its noisy copies
# --------------------------------------------------------------------------
def make_mesh(job):
    """Worker: build, mesh, label and write one mesh and its noisy copies.
    Returns one summary row per file written."""
    name, part, variant, out = job["name"], job["part"], job["variant"], \
        job["out"]
    t0 = time.time()
    gmsh.initialize(readConfigFiles=False)
    try:
        set_common_options()
        vol, opts, h, zscale, volume = calibrated_mesh(
            part, variant, job.get("attempt", 0))
        m = extract(vol, zscale, volume)
        write_off(os.path.join(out, name + ".off"), m["V"], m["F"])
        header, FE = write_edges(os.path.join(out, name + ".edges"), name,
                                 part, variant, opts, h, zscale, m,
                                 job.get("attempt", 0))
        res = self_check(m, planar_surfaces()) if job["check"] else None
    finally:
        gmsh.finalize()
    base = dict(part=part, variant=variant, vertices=len(m["V"]),
                triangles=len(m["F"]), edges=len(m["E"]),
                feature_edges=int(m["feature"].sum()), source=name,
                mixed=m["curve_counts"]["mixed"], near=m["near_threshold"])
    rows = [dict(base, name=name, noise=0.0, seed=0, check=res,
                 seconds=time.time() - t0)]
    for pct in job["noise"]:
        t1 = time.time()
        nn = noise_name(name, pct)
        seed = noise_seed(name, pct)
        write_off(os.path.join(out, nn + ".off"),
                  add_noise(m["V"], pct, seed), m["F"])
        write_noisy_edges(os.path.join(out, nn + ".edges"), nn, name, pct,
                          seed, header, FE)
        rows.append(dict(base, name=nn, noise=pct, seed=seed, check=None,
                         seconds=time.time() - t1))
    return rows


ATTEMPTS = 3


def run_job(job, script=None, failures=None, timeout=None,
            skip_after_timeout=False):
    """Runs make_mesh(job) in a child process (gmsh 4.8 aborts on a few
    meshes: that must not kill the generator).  After a crash the job is
    retried with attempt = 1, 2 (smaller size, then another algorithm);
    the attempt is recorded in the ground-truth header.  Returns the rows,
    or None when every attempt failed.  `script`: the program whose
    `--worker JSON` runs the job (default this one); `failures`: a list
    that gets (attempt, exit code, last line of stderr) per failed
    attempt; `timeout`: seconds after which an attempt is stopped and
    counts as failed (exit code None); `skip_after_timeout`: an attempt
    that timed out is followed by the last one (another algorithm: a
    smaller size does not help a mesher that hangs)."""
    attempt = 0
    while attempt < ATTEMPTS:
        job = dict(job, attempt=attempt)
        attempt += 1
        try:
            p = subprocess.run([sys.executable,
                                os.path.abspath(script or __file__),
                                "--worker", json.dumps(job)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               universal_newlines=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            if failures is not None:
                failures.append((job["attempt"], None,
                                 "timeout after %g s" % timeout))
            sys.stderr.write("%s: attempt %d stopped after %g s\n" % (
                job["name"], job["attempt"], timeout))
            if skip_after_timeout:
                attempt = max(attempt, ATTEMPTS - 1)
            continue
        if p.returncode == 0:
            return json.loads(p.stdout.strip().splitlines()[-1])
        last = (p.stderr.strip().splitlines() or [""])[-1]
        if failures is not None:
            failures.append((job["attempt"], p.returncode, last))
        sys.stderr.write("%s: attempt %d failed (exit %d): %s\n" % (
            job["name"], job["attempt"], p.returncode, last))
    return None


def run(jobs, njobs):
    """Runs the jobs, njobs at a time; rows in job order (deterministic)."""
    from concurrent.futures import ThreadPoolExecutor
    with ThreadPoolExecutor(max(1, njobs)) as pool:
        results = list(pool.map(run_job, jobs))
    failed = [j["name"] for j, r in zip(jobs, results) if r is None]
    return [r for rows in results if rows for r in rows], failed


MANIFEST_COLUMNS = ["name", "part", "variant", "noise_pct", "seed",
                    "source", "vertices", "triangles", "edges",
                    "feature_edges"]


def write_manifest(path, rows):
    with open(path, "w", newline="\n") as f:
        f.write("\t".join(MANIFEST_COLUMNS) + "\n")
        for r in rows:
            f.write("%s\t%s\t%s\t%g\t%d\t%s\t%d\t%d\t%d\t%d\n" % (
                r["name"], r["part"], r["variant"], r["noise"], r["seed"],
                r["source"], r["vertices"], r["triangles"], r["edges"],
                r["feature_edges"]))


def read_manifest(path):
    with open(path) as f:
        head = f.readline().rstrip("\n").split("\t")
        if head != MANIFEST_COLUMNS:
            raise MeshError("%s: unexpected header %r" % (path, head))
        rows = []
        for line in f:
            v = line.rstrip("\n").split("\t")
            if len(v) != len(head):
                raise MeshError("%s: bad line %r" % (path, line))
            rows.append(dict(zip(head, v)))
    return rows


# --------------------------------------------------------------------------
# file check: reads the written files back, independent of the generator
# --------------------------------------------------------------------------
def read_off(path):
    with open(path) as f:
        tok = f.read().split()
    if not tok or tok[0] != "OFF":
        raise MeshError("%s: not an OFF file" % path)
    nv, nf = int(tok[1]), int(tok[2])
    k = 4
    V = np.array(tok[k:k + 3 * nv], dtype=float).reshape(nv, 3)
    k += 3 * nv
    rec = np.array(tok[k:], dtype=np.int64)
    if len(rec) != 4 * nf:
        raise MeshError("%s: faces are not all triangles" % path)
    rec = rec.reshape(nf, 4)
    if np.any(rec[:, 0] != 3):
        raise MeshError("%s: faces are not all triangles" % path)
    return V, rec[:, 1:].copy()


def read_edges(path):
    header, pairs = {}, []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.startswith("#"):
                kv = line[1:].split(":", 1)
                if len(kv) == 2:
                    header[kv[0].strip()] = kv[1].strip()
            elif line:
                a, b = line.split()
                pairs.append((int(a), int(b)))
    return header, np.array(pairs, dtype=np.int64).reshape(-1, 2)


def n_components(n, a, b):
    """Number of connected components of the graph on n nodes with the
    undirected edges (a[k], b[k]): min-label propagation with pointer
    jumping, numpy only."""
    lab = np.arange(n)
    while True:
        m = np.minimum(lab[a], lab[b])
        new = lab.copy()
        np.minimum.at(new, a, m)
        np.minimum.at(new, b, m)
        while True:
            nn = new[new]
            if np.array_equal(nn, new):
                break
            new = nn
        if np.array_equal(new, lab):
            return len(np.unique(lab))
        lab = new


def check_files(out, name, source=None, noise=0.0):
    """Checks NAME.off and NAME.edges in `out`: a closed, edge- and
    vertex-manifold, consistently and outward oriented, connected triangle
    surface without duplicate or unused points, repeated or degenerate
    triangles; the ground truth lists distinct mesh edges (i < j, sorted)
    and matches its header. A noisy copy has the triangles and the ground
    truth of its clean source, and its displacement from the normalised
    source has the announced standard deviation. The surface is connected,
    or has as many closed components as the header's `components` line
    says (disjoint solids, scripts/cad_models.py). Returns (problems,
    info)."""
    V, F = read_off(os.path.join(out, name + ".off"))
    header, P = read_edges(os.path.join(out, name + ".edges"))
    bad = []
    nv, nf = len(V), len(F)
    if not np.isfinite(V).all():
        bad.append("non-finite coordinates")
    if F.min() < 0 or F.max() >= nv:
        return ["vertex index out of range"], {}
    if len(np.unique(F)) != nv:
        bad.append("%d unused vertices" % (nv - len(np.unique(F))))
    if len(np.unique(V, axis=0)) != nv:
        bad.append("duplicate points")
    diag = float(np.linalg.norm(V.max(0) - V.min(0)))
    q = np.round((V - V.min(0)) / (1e-9 * diag)).astype(np.int64)
    if len(np.unique(q, axis=0)) != nv:
        bad.append("points closer than 1e-9 of the diagonal")
    if np.any((F[:, 0] == F[:, 1]) | (F[:, 1] == F[:, 2])
              | (F[:, 2] == F[:, 0])):
        bad.append("triangles with a repeated vertex")
    if len(np.unique(np.sort(F, axis=1), axis=0)) != nf:
        bad.append("repeated triangles")
    _, area = tri_normals(V, F)
    if np.any(area <= 1e-14 * diag * diag):
        bad.append("%d zero-area triangles"
                   % int(np.sum(area <= 1e-14 * diag * diag)))
    E, inc, count = edge_table(F)
    if np.any(count == 1):
        bad.append("%d border edges (not closed)" % int(np.sum(count == 1)))
    if np.any(count > 2):
        bad.append("%d non-manifold edges" % int(np.sum(count > 2)))
    # directed half-edges: each once, each with its reverse (oriented)
    h0 = F.ravel()
    h1 = F[:, [1, 2, 0]].ravel()
    key = h0 * nv + h1
    order = np.argsort(key)
    ks = key[order]
    if len(np.unique(ks)) != len(ks):
        bad.append("inconsistent orientation (a directed edge twice)")
    rk = h1 * nv + h0
    pos = np.minimum(np.searchsorted(ks, rk), len(ks) - 1)
    has_twin = ks[pos] == rk
    if not has_twin.all():
        bad.append("%d half-edges without reverse" % int(np.sum(~has_twin)))
    twin = order[pos]
    # vertex manifold: around each vertex the triangles form one fan.
    # Out-half-edge 3t+k (v -> F[t,k+1]) is followed, turning around v, by
    # the reverse of the half-edge 3t+(k+2)%3 that enters v.
    hh = np.arange(3 * nf)
    t, k = hh // 3, hh % 3
    succ = twin[3 * t + (k + 2) % 3]
    ok = has_twin[3 * t + (k + 2) % 3]
    nfans = n_components(3 * nf, hh[ok], succ[ok])
    if has_twin.all() and nfans != len(np.unique(F)):
        bad.append("%d non-manifold vertices" % (nfans - len(np.unique(F))))
    # connected, outward
    two = inc[:, 1] >= 0
    ncomp = n_components(nf, inc[two, 0], inc[two, 1])
    if ncomp != int(header.get("components", "1")):
        bad.append("%d connected components" % ncomp)
    vol = signed_volume(V, F)
    if vol <= 0:
        bad.append("inward orientation (signed volume %g)" % vol)
    euler = nv - len(E) + nf
    # ground truth
    ekey = E[:, 0] * nv + E[:, 1]
    if len(P):
        if np.any(P[:, 0] >= P[:, 1]) or P.min() < 0 or P.max() >= nv:
            bad.append("ground truth pair not 0 <= i < j < vertices")
        pk = np.minimum(P[:, 0], P[:, 1]) * nv + np.maximum(P[:, 0], P[:, 1])
        if np.any(np.diff(pk) <= 0):
            bad.append("ground truth not sorted or repeated")
        pos = np.minimum(np.searchsorted(ekey, pk), len(ekey) - 1)
        if np.any(ekey[pos] != pk):
            bad.append("%d ground-truth pairs are not mesh edges"
                       % int(np.sum(ekey[pos] != pk)))
    for field, value in (("vertices", nv), ("triangles", nf),
                         ("edges", len(E)), ("feature_edges", len(P))):
        if header.get(field) != str(value):
            bad.append("header %s %r != %d" % (field, header.get(field),
                                               value))
    info = dict(vertices=nv, triangles=nf, edges=len(E),
                feature_edges=len(P), euler=euler, volume=vol)
    if source:
        V0, F0 = read_off(os.path.join(out, source + ".off"))
        _, P0 = read_edges(os.path.join(out, source + ".edges"))
        if F0.shape != F.shape or np.any(F0 != F):
            bad.append("triangles differ from %s" % source)
        if P0.shape != P.shape or np.any(P0 != P):
            bad.append("ground truth differs from %s" % source)
        if F0.shape == F.shape:
            d = V - normalize_points(V0)
            rms = float(np.sqrt(np.mean(d * d)))
            info["noise_rms_pct"] = 100.0 * rms
            if abs(100.0 * rms - noise) > 0.05 * noise:
                bad.append("noise rms %.4g %% != %g %%" % (100 * rms, noise))
            largest = float((V.max(0) - V.min(0)).max())
            if abs(largest - 1.0) > 10.0 * noise / 100.0:
                bad.append("largest side %.4g, not normalised" % largest)
    return bad, info


def check_dir(out, rows):
    """File check of every mesh of `rows` (manifest rows); prints one line
    per mesh and returns the number of failing meshes."""
    print("name\tvertices\tedges\tfeature_edges\teuler\tnoise_rms_pct\tcheck")
    nbad = 0
    for r in rows:
        noise = float(r["noise_pct"])
        src = r["source"] if noise > 0 else None
        try:
            bad, info = check_files(out, r["name"], src, noise)
        except (MeshError, OSError, ValueError) as e:
            bad, info = [str(e)], {}
        nbad += bool(bad)
        print("%s\t%s\t%s\t%s\t%s\t%s\t%s" % (
            r["name"], info.get("vertices", "-"), info.get("edges", "-"),
            info.get("feature_edges", "-"), info.get("euler", "-"),
            ("%.4f" % info["noise_rms_pct"]) if "noise_rms_pct" in info
            else "-", "; ".join(bad) if bad else "ok"))
    print("file check: %d of %d meshes ok" % (len(rows) - nbad, len(rows)))
    return nbad


def dir_size(out, rows):
    return sum(os.path.getsize(os.path.join(out, r["name"] + ext))
               for r in rows for ext in (".off", ".edges"))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1],
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", help="output directory of the full data set")
    ap.add_argument("--parts", help="comma-separated part names (default all)")
    ap.add_argument("--variants", help="comma-separated variants (default "
                    + ",".join(DATASET_VARIANTS) + ")")
    ap.add_argument("--noise", default=",".join("%g" % p for p in NOISE_PCT),
                    help="comma-separated noise levels in %% of the largest "
                    "side for the noisy copies of --out, or 'none' "
                    "(default %(default)s)")
    ap.add_argument("--default-data", "--data-dir", dest="default_data",
                    metavar="DIR", help="regenerate the default meshes of "
                    "Data/ (" + ", ".join(n for n, _, _ in DEFAULT_DATA)
                    + ") into DIR")
    ap.add_argument("--list", action="store_true",
                    help="list parts and variants and exit")
    ap.add_argument("--check", action="store_true",
                    help="after generating, self-check every clean mesh "
                    "(discrete dihedral angles against the B-rep ground "
                    "truth) and check every file written (closed, manifold, "
                    "oriented, ground-truth edges are mesh edges); exit 1 on "
                    "any failure")
    ap.add_argument("--check-only", metavar="DIR",
                    help="only check the files listed in DIR/manifest.tsv")
    ap.add_argument("--jobs", type=int, default=1,
                    help="parallel processes (output is identical)")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)

    if a.worker:  # child process of run_job: one job, rows as JSON
        rows = make_mesh(json.loads(a.worker))
        print(json.dumps(rows, default=lambda x: x.item()))
        return 0

    if a.list:
        print("parts:")
        for p in dataset_parts.PARTS:
            print("  %-16s %s" % (p, dataset_parts.describe(p)))
        print("variants:")
        for v, s in VARIANTS.items():
            print("  %-8s %s" % (v, s))
        print("noise levels (%%): %s" % ", ".join("%g" % p for p in NOISE_PCT))
        print("default data (--default-data): "
              + ", ".join("%s=%s/%s" % d for d in DEFAULT_DATA))
        return 0

    if a.check_only:
        rows = read_manifest(os.path.join(a.check_only, "manifest.tsv"))
        return 1 if check_dir(a.check_only, rows) else 0

    if a.default_data:
        out = a.default_data
        jobs = [dict(name=n, part=p, variant=v, out=out, check=a.check,
                     noise=[]) for n, p, v in DEFAULT_DATA]
    elif a.out:
        out = a.out
        parts = a.parts.split(",") if a.parts else list(dataset_parts.PARTS)
        variants = a.variants.split(",") if a.variants else DATASET_VARIANTS
        for p in parts:
            if p not in dataset_parts.PARTS:
                ap.error("unknown part %r (see --list)" % p)
        for v in variants:
            if v not in VARIANTS:
                ap.error("unknown variant %r (see --list)" % v)
        try:
            noise = [] if a.noise == "none" else \
                [float(x) for x in a.noise.split(",")]
        except ValueError:
            ap.error("--noise: comma-separated numbers or 'none'")
        if any(not (x > 0) for x in noise):
            ap.error("--noise levels must be positive")
        jobs = [dict(name="%s_%s" % (p, v), part=p, variant=v, out=out,
                     check=a.check, noise=noise)
                for p in parts for v in variants if (p, v) not in EXCLUDED]
        for (p, v), why in sorted(EXCLUDED.items()):
            if p in parts and v in variants:
                print("left out: %s_%s (%s)" % (p, v, why))
    else:
        ap.error("give --out DIR, --default-data DIR, --check-only DIR or "
                 "--list")
    os.makedirs(out, exist_ok=True)

    t0 = time.time()
    rows, failed = run(jobs, max(1, a.jobs))
    elapsed = time.time() - t0
    cpu = sum(resource.getrusage(w).ru_utime + resource.getrusage(w).ru_stime
              for w in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
    write_manifest(os.path.join(out, "manifest.tsv"), rows)
    print("name\tvertices\ttriangles\tedges\tfeature_edges\tmixed_curves"
          "\tnear_threshold\tseconds")
    for r in rows:
        print("%(name)s\t%(vertices)d\t%(triangles)d\t%(edges)d\t"
              "%(feature_edges)d\t%(mixed)d\t%(near)d\t%(seconds).1f" % r)
    clean = [r for r in rows if r["noise"] == 0]
    print("total: %d meshes (%d clean, %d parts), %d edges, %d feature "
          "edges, %.1f MB, %.1f s (%.1f s CPU)" % (
              len(rows), len(clean), len(set(r["part"] for r in rows)),
              sum(r["edges"] for r in rows),
              sum(r["feature_edges"] for r in rows),
              dir_size(out, rows) / 1e6, elapsed, cpu))
    for n in failed:
        print("FAILED: %s (gmsh crashed %d times)" % (n, ATTEMPTS))
    if a.check:
        print()
        print(CHECK_HEADER)
        bad = 0
        for r in clean:
            print(check_line(r["name"], r["edges"], r["check"]))
            bad += not r["check"]["ok"]
        print("self-check: %d of %d clean meshes ok" % (len(clean) - bad,
                                                       len(clean)))
        print()
        mrows = read_manifest(os.path.join(out, "manifest.tsv"))
        bad += check_dir(out, mrows)
        return 1 if bad or failed else 0
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
