"""Random CAD parts for training the FeatureLines SVM (gmsh + OpenCASCADE).

``build(seed)`` builds one random solid in the current (empty) gmsh model,
deterministically from the seed (every choice is drawn from numpy's PCG64
generator seeded with it), leaves the model synchronized and returns a
one-line description of what was built.  Sizes are in millimetres (the part
is 20 to 200 mm long).  ``brep_summary()`` measures the solid from its B-rep
(volume, bounding box, length of its sharp curves) and rejects solids whose
ground truth would be ambiguous.

What is drawn (docs/dataset.md, "Random training parts"):

- a stock: box, thin plate, prism on a random polygon (optionally with a
  draft), cylinder (disc, block or long shaft), revolved random profile
  (stepped shafts, cones, optionally with a bore), open tray with thin
  walls, thin-walled tube, or a random profile (roof, L, U, T, tapered bar)
  extruded along Y;
- edge treatments of the stock with occ.fillet / occ.chamfer (random sizes;
  a fillet or chamfer that OpenCASCADE cannot compute is retried at half
  size, then dropped, and the description says so);
- shallow creases on purpose: polygon and profile vertices that turn by 10
  to 25 degrees, drafts, low roofs, bevels and V-grooves of 10 to 40
  degrees, flats on shafts;
- features: through and blind holes (flat or drill-point bottoms),
  counterbores, countersinks, pockets (sharp, rounded corners, rounded
  floors or drafted walls), slots, steps, bosses (sharp, chamfered or
  rounded tops, hollow, filleted feet), ribs, grooves, cross holes,
  keyways, with sizes from under 1 % to about half of the part.
- with `threads` (generate_training_set.py --threaded), threads (p 0.7 on
  a part with a cylindrical span, a bore or a tube):
  runs of 3 to 24 grooves (rings, not a helix) of pitch logU(1, 6) % of
  the part, flanks, crest flats and sharp or flat roots: closely spaced
  creases (crests of about 30 to 70 degrees, shallower where the wall is
  thin; sharp roots twice the crest), drawn from a random stream of their own
  after everything else, so that the rest of the part does not depend on
  them.

A build that fails (a boolean that does not give one solid, a B-rep with a
curve whose crease angle is within 1 to 9 degrees, i.e. near the 5-degree
feature angle of the ground truth, or a curve shorter than 1e-4 of the
part) raises BuildError; scripts/generate_training_set.py then builds an
alternate seed and records it.
"""

import math

import gmsh
import numpy as np

import dataset_parts as dp

occ = gmsh.model.occ

MIN_CREASE_DEG = 10.0       # shallowest crease built on purpose
# an equal-distance chamfer splits the turn of its edge in two: only on
# edges that turn by at least this much (others are filleted)
MIN_CHAMFER_TURN_DEG = 2 * MIN_CREASE_DEG + 4.0
AMBIGUOUS_DEG = (1.0, 9.0)  # B-rep crease angles rejected (feature angle 5)
MIN_CURVE = 1e-4            # shortest curve, relative to the part size
# smallest fillet radius, relative to the part size: the curved-surface
# size bounds of the meshers (elements per turn) make the element count of
# a fillet grow as its length / radius
MIN_FILLET = 0.004
# threads (build(..., threads=True) only): the chance that a part with a
# cylindrical span, a bore or a tube gets one, and the key of their own
# random stream
THREAD_CHANCE = 0.7
THREAD_STREAM = 7


class BuildError(RuntimeError):
    pass


# --------------------------------------------------------------------------
# plane polygons (numpy)
# --------------------------------------------------------------------------
def poly_sdf(P, q):
    """Signed distance of the points q (m x 2) to the boundary of the simple
    polygon P (n x 2): positive inside."""
    q = np.atleast_2d(np.asarray(q, dtype=float))
    a = P
    b = np.roll(P, -1, axis=0)
    ab = b - a
    aq = q[:, None, :] - a[None]
    t = np.clip(np.einsum("mnk,nk->mn", aq, ab)
                / np.einsum("nk,nk->n", ab, ab), 0.0, 1.0)
    d = np.linalg.norm(aq - t[..., None] * ab[None], axis=2).min(axis=1)
    y = q[:, 1][:, None]
    cross = (a[None, :, 1] > y) != (b[None, :, 1] > y)
    dy = np.where(cross, b[None, :, 1] - a[None, :, 1], 1.0)
    xint = a[None, :, 0] + (y - a[None, :, 1]) * (b[None, :, 0]
                                                  - a[None, :, 0]) / dy
    inside = np.sum(cross & (q[:, 0][:, None] < xint), axis=1) % 2 == 1
    return np.where(inside, d, -d)


def turning(P):
    """Signed turning angle (degrees) at every vertex of the polygon P
    (positive: convex for a counter-clockwise polygon)."""
    din = P - np.roll(P, 1, axis=0)
    dout = np.roll(P, -1, axis=0) - P
    c = din[:, 0] * dout[:, 1] - din[:, 1] * dout[:, 0]
    d = np.einsum("ij,ij->i", din, dout)
    return np.degrees(np.arctan2(c, d))


def poly_area(P):
    x, y = P[:, 0], P[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def edge_lengths(P):
    return np.linalg.norm(np.roll(P, -1, axis=0) - P, axis=1)


def is_simple(P):
    """No two non-adjacent edges of P intersect."""
    n = len(P)
    A = P
    B = np.roll(P, -1, axis=0)

    def orient(p, q, r):
        return np.sign((q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1])
                       - (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0]))
    for i in range(n):
        for j in range(i + 2, n):
            if i == 0 and j == n - 1:
                continue
            if (orient(A[i], B[i], A[j]) != orient(A[i], B[i], B[j])
                    and orient(A[j], B[j], A[i])
                    != orient(A[j], B[j], B[i])):
                return False
    return True


def offset_polygon(P, d):
    """Polygon whose edges are those of the counter-clockwise P moved
    inwards by d (parallel edges: the faces of a draft are planes)."""
    e = np.roll(P, -1, axis=0) - P
    n = np.stack([-e[:, 1], e[:, 0]], axis=1)
    n /= np.linalg.norm(n, axis=1)[:, None]
    nprev = np.roll(n, 1, axis=0)
    return P + d * (nprev + n) / (1.0 + np.einsum("ij,ij->i", nprev,
                                                  n))[:, None]


def polygon_ok(P, size, min_turn=MIN_CREASE_DEG, max_turn=150.0,
               min_edge=0.04):
    if len(P) < 3 or poly_area(P) <= 0 or not is_simple(P):
        return False
    t = np.abs(turning(P))
    return (t.min() >= min_turn and t.max() <= max_turn
            and edge_lengths(P).min() >= min_edge * size)


def drop_flat_vertices(P, min_turn=MIN_CREASE_DEG):
    """Removes, one at a time, the vertex that turns least while it turns
    by less than min_turn degrees."""
    while len(P) > 3:
        t = np.abs(turning(P))
        i = int(np.argmin(t))
        if t[i] >= min_turn:
            break
        P = np.delete(P, i, axis=0)
    return P


# --------------------------------------------------------------------------
# gmsh helpers
# --------------------------------------------------------------------------
def _sync():
    occ.synchronize()


def curves_of(dimtags):
    """Curve tags of the boundary of the given volumes (synchronized)."""
    faces = gmsh.model.getBoundary(dimtags, combined=False, oriented=False)
    return sorted(set(abs(t) for _, t in gmsh.model.getBoundary(
        faces, combined=False, oriented=False)))


def bbox(dim, tag):
    b = gmsh.model.getBoundingBox(dim, tag)
    return np.array(b[:3]), np.array(b[3:])


def rotate_z(tags, angle, x=0.0, y=0.0):
    if angle:
        occ.rotate([(3, t) for t in tags], x, y, 0, 0, 0, 1, angle)


def move(tags, dx, dy, dz=0.0):
    occ.translate([(3, t) for t in tags], dx, dy, dz)


def halfspace(p, n, size):
    """Box holding the part's side n.(x - p) > 0 of the plane through p
    (within 6 size of p)."""
    n = np.asarray(n, dtype=float)
    n /= np.linalg.norm(n)
    L = 6.0 * size
    b = occ.addBox(-L, -L, 0, 2 * L, 2 * L, L)
    axis = np.cross([0.0, 0.0, 1.0], n)
    s = float(np.linalg.norm(axis))
    if s > 1e-12:
        occ.rotate([(3, b)], 0, 0, 0, axis[0], axis[1], axis[2],
                   math.atan2(s, n[2]))
    elif n[2] < 0:
        occ.rotate([(3, b)], 0, 0, 0, 1, 0, 0, math.pi)
    occ.translate([(3, b)], float(p[0]), float(p[1]), float(p[2]))
    return b


def prism_xy(P, z0, z1):
    return dp.extruded_polygon_xy([tuple(map(float, p)) for p in P],
                                  z1 - z0, z0=z0)


def poly_wire(P, z):
    pts = [occ.addPoint(float(x), float(y), z) for x, y in P]
    lines = [occ.addLine(pts[i], pts[(i + 1) % len(pts)])
             for i in range(len(pts))]
    return occ.addWire(lines)


def revolved(profile):
    """Solid of revolution about Z of the closed (r, z) polygon."""
    p = [occ.addPoint(float(r), 0, float(z)) for r, z in profile]
    lines = [occ.addLine(p[i], p[(i + 1) % len(p)]) for i in range(len(p))]
    s = occ.addPlaneSurface([occ.addCurveLoop(lines)])
    out = occ.revolve([(2, s)], 0, 0, 0, 0, 0, 1, 2 * math.pi)
    v = [t for d, t in out if d == 3][0]
    # a copy: gmsh 4.8 loses track of curves of the revolved solid when it
    # is transformed later (occ.rotate); the copy is a fresh shape
    c = occ.copy([(3, v)])[0][1]
    occ.remove([(3, v)], recursive=True)
    occ.remove([(2, s)], recursive=True)
    return c


def brep_summary(size=None):
    """See _brep_summary; gmsh errors become BuildError."""
    try:
        return _brep_summary(size)
    except BuildError:
        raise
    except Exception as e:
        raise BuildError("B-rep query failed: %s" % e)


def _brep_summary(size=None):
    """Measures the single solid of the model from its B-rep: volume,
    bounding box, number of curves, length of the sharp curves (crease
    angle above the 5-degree feature angle everywhere) and of the smooth
    ones, smallest crease angle.  The exact angle between the two surfaces
    of every curve is sampled at 17 points (gmsh.model.getNormal after
    reparametrizeOnSurface, unsigned: min(angle, 180 - angle)).  Raises
    BuildError when a curve is not between two surfaces (or a seam), when
    a sample lies within AMBIGUOUS_DEG (near the feature angle, or a
    knife edge) or a curve is both smooth and sharp, or when a curve is
    shorter than MIN_CURVE of the part size."""
    vols = gmsh.model.getEntities(3)
    if len(vols) != 1:
        raise BuildError("%d volumes" % len(vols))
    vol = vols[0][1]
    bnd = sorted(abs(t) for _, t in gmsh.model.getBoundary(
        [(3, vol)], oriented=False))
    if sorted(t for _, t in gmsh.model.getEntities(2)) != bnd:
        raise BuildError("surfaces that do not bound the solid")
    lo, hi = bbox(3, vol)
    if size is None:
        size = float((hi - lo).max())
    pts = np.array([gmsh.model.getValue(0, t, []) for _, t in
                    gmsh.model.getEntities(0)]).reshape(-1, 3)
    out = dict(volume=occ.getMass(3, vol), bbox=(lo.tolist(), hi.tolist()),
               vertex_bbox=(pts.min(0).tolist(), pts.max(0).tolist()),
               curves=0, feature_curves=0, smooth_curves=0, seams=0,
               feature_length=0.0, smooth_length=0.0, min_crease=180.0,
               min_curve=float("inf"))
    frac = (np.arange(17) + 0.5) / 17.0
    for _, c in gmsh.model.getEntities(1):
        length = occ.getMass(1, c)
        if length <= 1e-9 * size:
            continue  # degenerate (apex, pole)
        out["curves"] += 1
        out["min_curve"] = min(out["min_curve"], length)
        up = sorted(set(abs(int(s))
                        for s in gmsh.model.getAdjacencies(1, c)[0]))
        if len(up) == 1:
            out["seams"] += 1
            continue
        if len(up) != 2:
            raise BuildError("curve %d on %d surfaces" % (c, len(up)))
        t0, t1 = [float(x[0])
                  for x in gmsh.model.getParametrizationBounds(1, c)]
        ts = (t0 + (t1 - t0) * frac).tolist()
        on_c = np.asarray(gmsh.model.getValue(1, c, ts)).reshape(-1, 3)
        n = []
        for s in up:
            uv = gmsh.model.reparametrizeOnSurface(1, c, ts, s)
            on_s = np.asarray(gmsh.model.getValue(2, s, uv)).reshape(-1, 3)
            if np.abs(on_s - on_c).max() > 1e-6 * size:  # as gd.extract
                _, uv = gmsh.model.getClosestPoint(2, s, on_c.ravel().tolist())
            v = np.asarray(gmsh.model.getNormal(s, uv)).reshape(-1, 3)
            n.append(v / np.maximum(np.linalg.norm(v, axis=1),
                                    1e-300)[:, None])
        a = np.degrees(np.arccos(np.clip(np.abs(np.einsum(
            "ij,ij->i", n[0], n[1])), 0.0, 1.0)))
        amb = (a > AMBIGUOUS_DEG[0]) & (a < AMBIGUOUS_DEG[1])
        sharp = a >= AMBIGUOUS_DEG[1]
        if amb.any() or (sharp.any() and not sharp.all()):
            raise BuildError("curve %d (%s): crease angle %.2f..%.2f degrees, "
                             "near the feature angle" % (
                                 c, gmsh.model.getType(1, c), a.min(),
                                 a.max()))
        if sharp.all():
            out["feature_curves"] += 1
            out["feature_length"] += length
            out["min_crease"] = min(out["min_crease"], float(a.min()))
        else:
            out["smooth_curves"] += 1
            out["smooth_length"] += length
    if out["min_curve"] < MIN_CURVE * size:
        raise BuildError("a curve of length %.3g (%.2g of the part)" % (
            out["min_curve"], out["min_curve"] / size))
    return out


# --------------------------------------------------------------------------
# the random part
# --------------------------------------------------------------------------
class RandomPart:
    """One random solid; `log` collects the description."""

    def __init__(self, seed, threads=False):
        self.seed = int(seed)
        self.with_threads = bool(threads)
        self.rng = np.random.Generator(np.random.PCG64(self.seed))
        self.log = []
        self.vol = None
        self.S = None        # part size (mm)
        self.foot = None     # polygon (XY) of the face that top features use
        self.H = None        # its height (the face looks up, material below)
        self.floor = 0.0     # lowest z of the material under the top face
        self.top_tool = None  # z above everything (top of the tools)
        self.lowering = []   # functions q (m x 2) -> z lowering the top face
        self.taken = []      # (x, y, radius, z low): feature columns
        self.margin = 0.0    # distance of features from the top face border
        self.axis = None     # (radius, z0, z1) cylindrical spans for sides
        self.box_sides = None  # (L, W, H, corner allowance, edge allowance)
        self.profile = None  # (polygon XZ, width) of a profile stock
        self.top_fillet = 0.0  # radius of a fillet of the top perimeter
        self.corner = 0.0    # size of the vertical edge treatments
        self.round_max = 0.0  # largest profile edge fillet / chamfer
        self.side_used = []  # (z0, z1) of the shaft features on the spans
        self.bore = None     # (radius, (r, z) profile) of a revolved bore
        self.tube = None     # (R, wall, H) of a tube stock
        self.tube_foot = 0.0  # top of its flange
        # threads come from a stream of their own, drawn after everything
        # else, so that the draws of the rest of the part do not depend on
        # them
        self.thread_rng = np.random.Generator(
            np.random.PCG64([self.seed, THREAD_STREAM]))

    # ---- random draws
    def u(self, a, b):
        return float(a + (b - a) * self.rng.random())

    def logu(self, a, b):
        return float(math.exp(self.u(math.log(a), math.log(b))))

    def chance(self, p):
        return bool(self.rng.random() < p)

    def pick(self, seq, p=None):
        if p is not None:
            p = np.asarray(p, dtype=float) / np.sum(p)
        return seq[int(self.rng.choice(len(seq), p=p))]

    def note(self, fmt, *args):
        self.log.append(fmt % args)

    # ---- booleans with the current solid
    def cut(self, tools):
        self.vol = dp.cut(self.vol, tools)
        _sync()

    def fuse(self, tools):
        self.vol = dp.fuse(self.vol, tools)
        _sync()

    def _replace(self, out, what):
        vols = [t for d, t in out if d == 3]
        if len(vols) == 1:
            new = occ.getMass(3, vols[0])
            old = occ.getMass(3, self.vol)
            if 0 < new and abs(new - old) < 0.5 * old:
                occ.remove([(3, self.vol)], recursive=True)
                _sync()
                self.vol = vols[0]
                return True
        occ.remove(out, recursive=True)
        _sync()
        return False

    def fillet(self, curves, r, what, vol=None):
        """occ.fillet of `curves` of the solid (or of the tool `vol`) with
        radius r; on failure r / 2, then dropped.  Returns the radius used
        (0: dropped) and, for a tool, its new tag."""
        return self._round(curves, r, what, vol, None)

    def chamfer(self, curves, d, what, vol=None):
        """Equal-distance chamfer (occ.chamfer); like fillet."""
        return self._round(curves, d, what, vol, "chamfer")

    def _round(self, curves, r, what, vol, kind):
        _sync()
        target = self.vol if vol is None else vol
        if not curves:
            return 0.0, target
        if kind is None and r < MIN_FILLET * self.S:
            self.note("%s fillet %.3g below %g of the part: not made", what,
                      r, MIN_FILLET)
            return 0.0, target
        for rr in (r, 0.5 * r):
            if kind is None and rr < MIN_FILLET * self.S:
                break
            try:
                if kind == "chamfer":
                    surf = [int(gmsh.model.getAdjacencies(1, c)[0][0])
                            for c in curves]
                    out = occ.chamfer([target], curves, surf, [rr],
                                      removeVolume=False)
                else:
                    out = occ.fillet([target], curves, [rr],
                                     removeVolume=False)
                _sync()
            except Exception:
                _sync()
                continue
            if vol is None:
                if self._replace(out, what):
                    self.note("%s %s %.3g", what, kind or "fillet", rr)
                    return rr, self.vol
            else:
                vols = [t for d, t in out if d == 3]
                if len(vols) == 1:
                    occ.remove([(3, vol)], recursive=True)
                    _sync()
                    self.note("%s %s %.3g", what, kind or "fillet", rr)
                    return rr, vols[0]
                occ.remove(out, recursive=True)
                _sync()
        self.note("%s %s %.3g dropped (OpenCASCADE failed)", what,
                  kind or "fillet", r)
        return 0.0, target

    # ---- top face geometry
    def ztop(self, q):
        q = np.atleast_2d(q)
        z = np.full(len(q), self.H)
        for f in self.lowering:
            z = np.minimum(z, f(q))
        return z

    def disc(self, x, y, r, n=24):
        a = np.linspace(0, 2 * math.pi, n, endpoint=False)
        return np.r_[[[x, y]], np.c_[x + r * np.cos(a), y + r * np.sin(a)],
                     np.c_[x + 0.5 * r * np.cos(a), y + 0.5 * r * np.sin(a)]]

    def zrange(self, pts):
        z = self.ztop(pts)
        return float(z.min()), float(z.max())

    def flat(self, pts):
        return self.zrange(pts)[0] >= self.H - 1e-9 * self.S

    def fits(self, pts, x, y, rad, zlow, gap):
        """The feature outline pts (bounding circle (x, y, rad)) is inside
        the top face, and clear of the columns of earlier features."""
        if poly_sdf(self.foot, pts).min() < self.margin:
            return False
        for cx, cy, cr, cz in self.taken:
            if math.hypot(x - cx, y - cy) < rad + cr + gap:
                return False
        return True

    def spot(self, rad, extra=0.0, tries=40):
        """Random point of the top face where a disc of radius rad (plus
        `extra` margin) fits; None if none found."""
        lo, hi = self.foot.min(axis=0), self.foot.max(axis=0)
        gap = 0.02 * self.S
        for _ in range(tries):
            x, y = self.u(lo[0], hi[0]), self.u(lo[1], hi[1])
            if self.fits(self.disc(x, y, rad + extra), x, y, rad, 0, gap):
                return x, y
        return None

    def take(self, x, y, rad, zlow):
        self.taken.append((x, y, rad, zlow))

    # ------------------------------------------------------------------
    # stocks: each sets vol, S and the top-face description
    # ------------------------------------------------------------------
    def random_polygon(self, R):
        for _ in range(200):
            if self.chance(0.35):
                n = self.pick([3, 4, 5, 6, 6, 8])
                a = self.u(0, 2 * math.pi) + np.arange(n) * 2 * math.pi / n
                rad = np.full(n, R)
            else:
                n = int(self.rng.integers(4, 9))
                g = self.rng.random(n) + 0.4
                a = self.u(0, 2 * math.pi) + np.cumsum(g) / g.sum() \
                    * 2 * math.pi
                rad = R * (0.55 + 0.45 * self.rng.random(n))
            P = np.c_[rad * np.cos(a), rad * np.sin(a)]
            shallow = []
            for _ in range(int(self.rng.integers(0, 3))):
                i = int(self.rng.integers(len(P)))
                A, B = P[i], P[(i + 1) % len(P)]
                th = self.u(MIN_CREASE_DEG, 25.0)
                e = B - A
                L = float(np.linalg.norm(e))
                nout = np.array([e[1], -e[0]]) / L
                sgn = self.pick([1.0, -1.0])
                M = 0.5 * (A + B) + sgn * nout * 0.5 * L * math.tan(
                    math.radians(th / 2))
                P = np.insert(P, i + 1, M, axis=0)
                shallow.append(th * sgn)
            P = drop_flat_vertices(P)
            if polygon_ok(P, 2 * R, min_edge=0.06) and \
                    poly_sdf(P, [P.mean(axis=0)])[0] > 0.25 * R:
                return P - P.mean(axis=0), shallow
        n = 6
        a = np.arange(n) * 2 * math.pi / n
        return np.c_[R * np.cos(a), R * np.sin(a)], []

    def stock_prism(self, kind):
        """box, plate, prism (random polygon, optional draft)."""
        S = self.S = self.logu(20.0, 200.0)
        if kind in ("box", "plate"):
            L, W = S, S * self.u(0.3, 1.0)
            P = np.array([[0, 0], [L, 0], [L, W], [0, W]], dtype=float)
            shallow = []
        else:
            P, shallow = self.random_polygon(S / 2)
            P = P * (S / float((P.max(0) - P.min(0)).max()))
            P -= P.min(axis=0)
        ext = P.max(0) - P.min(0)
        if kind == "plate":
            H = S * self.logu(0.012, 0.05)
        else:
            H = S * self.u(0.12, 0.8)
        draft = 0.0
        top = P
        if kind == "prism" and self.chance(0.35):
            for _ in range(4):
                draft = self.u(2.0, 15.0)
                top = offset_polygon(P, H * math.tan(math.radians(draft)))
                if polygon_ok(top, S, min_edge=0.03) and np.all(
                        np.sign(turning(top)) == np.sign(turning(P))):
                    break
                H *= 0.6
            else:
                draft, top = 0.0, P
        if draft:
            w0, w1 = poly_wire(P, 0.0), poly_wire(top, H)
            out = occ.addThruSections([w0, w1], makeSolid=True,
                                      makeRuled=True)
            self.vol = [t for d, t in out if d == 3][0]
        else:
            self.vol = prism_xy(P, 0.0, H)
        _sync()
        if kind == "prism":
            self.note("prism on a %d-gon %.3g x %.3g, height %.3g%s%s",
                      len(P), ext[0], ext[1], H,
                      ", vertices turning %s deg" % "/".join(
                          "%.1f" % t for t in shallow) if shallow else "",
                      ", draft %.3g deg" % draft if draft else "")
        else:
            self.note("%s %.3g x %.3g x %.3g", kind, ext[0], ext[1], H)
        self.H, self.foot, self.floor = H, top, 0.0
        self.margin = 0.015 * S
        # edge treatments: vertical edges, top and bottom perimeters
        turn = np.abs(turning(P))
        elen = edge_lengths(P)
        corner = 0.0
        rounded = np.zeros(len(P), dtype=bool)  # vertical edges filleted
        if self.chance(0.5):
            sel = [i for i in range(len(P)) if self.chance(0.7)] or [0]
            lim = min(0.4 * min(elen[i - 1], elen[i])
                      / math.tan(math.radians(turn[i] / 2)) for i in sel)
            r = min(lim, S * self.logu(0.005, 0.25))
            curves = []
            for i in sel:
                a, b = np.r_[P[i], 0.0], np.r_[top[i], H]
                lo, hi = np.minimum(a, b), np.maximum(a, b)
                curves += [c for c in dp.curves_in_box(*lo, *hi)
                           if bbox(1, c)[1][2] - bbox(1, c)[0][2] > 0.99 * H]
            if self.chance(0.75) or min(turn[i] for i in sel) \
                    < MIN_CHAMFER_TURN_DEG:
                rr, _ = self.fillet(curves, r, "%d vertical edges" % len(sel))
                rounded[sel] = rr > 0
            else:
                rr, _ = self.chamfer(curves, r, "%d vertical edges" % len(sel))
            corner = rr
        self.margin += corner
        self.corner = corner
        ztop_d = 0.0
        for where, z in (("top", H), ("bottom", 0.0)):
            if not self.chance(0.35 if where == "top" else 0.2):
                continue
            lo, hi = np.r_[np.minimum(P.min(0), top.min(0)), z], \
                np.r_[np.maximum(P.max(0), top.max(0)), z]
            curves = dp.curves_in_box(*lo, *hi)
            d = min(0.3 * H, 0.2 * elen.min(), S * self.logu(0.005, 0.06))
            # a perimeter fillet needs rounded corners (at a sharp corner
            # the two fillets meet along a crease that fades from 0 degrees);
            # two 45-degree chamfers meet at a crease of ~ turn / sqrt 2
            if where == "top" and rounded.all() and self.chance(0.5):
                rr, _ = self.fillet(curves, min(d, 0.9 * corner),
                                    "top perimeter")
                self.top_fillet = rr
            elif np.all(rounded | (turn >= 16.0)):
                if rounded.any():  # a wider chamfer breaks OpenCASCADE's
                    d = min(d, 0.8 * corner)
                rr, _ = self.chamfer(curves, d, where + " perimeter")
            else:
                continue
            if where == "top":
                self.margin += rr
            ztop_d = max(ztop_d, rr)
        self.top_tool = H + 0.05 * S
        if kind in ("box", "plate"):
            self.box_sides = (P[1, 0], P[2, 1], H, corner, ztop_d)

    def stock_cylinder(self):
        shape = self.pick(["disc", "block", "shaft"], [0.3, 0.4, 0.3])
        S = self.S = self.logu(20.0, 200.0)
        if shape == "disc":
            R, H = S / 2, S * self.logu(0.03, 0.3)
        elif shape == "block":
            R, H = S / 2 * self.u(0.3, 1.0), S * self.u(0.3, 1.0)
        else:
            H, R = S, S / 2 / self.u(4.0, 16.0)
        self.vol = occ.addCylinder(0, 0, 0, 0, 0, H, R)
        _sync()
        self.note("cylinder R %.3g H %.3g (%s)", R, H, shape)
        ends = [0.0, 0.0]
        for k, z in enumerate((0.0, H)):
            if not self.chance(0.5):
                continue
            curves = dp.curves_in_box(-R, -R, z, R, R, z)
            d = min(0.3 * H, 0.4 * R, S * self.logu(0.005, 0.08))
            if self.chance(0.4):
                rr, _ = self.fillet(curves, d, "%s rim" % ("bottom", "top")[k])
                if k == 1:
                    self.top_fillet = rr
            else:
                rr, _ = self.chamfer(curves, d,
                                     "%s rim" % ("bottom", "top")[k])
            ends[k] = rr
        a = np.linspace(0, 2 * math.pi, 72, endpoint=False)
        Rf = R * math.cos(math.pi / 72)
        self.H, self.foot, self.floor = H, np.c_[Rf * np.cos(a),
                                                 Rf * np.sin(a)], 0.0
        self.margin = 0.015 * S + ends[1]
        self.top_tool = H + 0.05 * S
        self.axis = [(R, ends[0], H - ends[1])]

    def random_profile(self, S, hollow):
        """Closed (r, z) polygon of a solid of revolution: stations from the
        bottom (z = 0) to the top, with cones, cylinders and shoulders whose
        consecutive directions differ by at least MIN_CREASE_DEG; a bore
        (walls down to 1.5 % of S) when `hollow`.  Returns (polygon, long
        shaft, bore radius)."""
        long_ = self.chance(0.4)
        H = S
        rmax = S / 2 * (self.u(0.08, 0.2) if long_ else self.u(0.3, 1.0))
        bore = rmax * self.u(0.15, 0.6) if hollow else 0.0
        rmin = max(bore + 0.015 * S, 0.25 * rmax)
        if rmin > 0.8 * rmax:
            bore, rmin = 0.0, 0.25 * rmax
        for _ in range(200):
            n = int(self.rng.integers(2, 7))
            z = np.sort(self.rng.random(n - 1)) * H
            z = np.r_[0.0, z, H]
            pts = [(self.u(rmin, rmax), 0.0)]
            for k in range(1, n + 1):
                r_prev = pts[-1][0]
                kind = self.pick(["cyl", "cone", "shoulder"],
                                 [0.45, 0.3, 0.25])
                if kind == "cone":
                    r = self.u(rmin, rmax)
                    pts.append((r, z[k]))
                else:
                    pts.append((r_prev, z[k]))
                    if kind == "shoulder" and k < n:
                        pts.append((self.u(rmin, rmax), z[k]))
            if self.chance(0.5):  # end chamfer at the bottom
                r0 = pts[0][0]
                c = min(0.3 * r0, 0.3 * (z[1] - z[0])) * self.u(0.2, 1.0)
                pts = [(r0 - c, 0.0), (r0, c)] + pts[1:]
            inner = [(bore, H), (bore, 0.0)] if bore > 0 else [(0.0, H),
                                                               (0.0, 0.0)]
            Q = np.array(pts + inner)
            keep = np.r_[True, np.linalg.norm(np.diff(Q, axis=0), axis=1)
                         > 1e-9 * S]
            Q = Q[keep]
            Q = drop_flat_vertices(Q)
            if len(Q) < 4 or poly_area(Q) <= 0:  # counter-clockwise in (r, z)
                continue
            t = np.abs(turning(Q))
            on_axis = Q[:, 0] < 1e-9 * S
            ok = polygon_ok(Q, S, max_turn=170.0, min_edge=0.02) if bore \
                else (is_simple(Q) and t[~on_axis].min() >= MIN_CREASE_DEG
                      and t.max() <= 170.0
                      and edge_lengths(Q).min() >= 0.02 * S)
            if ok and Q[:, 0].max() > 0:
                return Q, long_, bore
        raise BuildError("no valid profile")

    def stock_revolved(self):
        S = self.S = self.logu(20.0, 200.0)
        Q, long_, bore = self.random_profile(S, self.chance(0.3))
        self.vol = revolved(Q)
        _sync()
        outer = Q[Q[:, 0] > bore + 1e-9 * S]
        self.note("revolved profile of %d points, R %.3g..%.3g, H %.3g%s%s",
                  len(Q), outer[:, 0].min(), outer[:, 0].max(), S,
                  ", bore R %.3g" % bore if bore else "",
                  " (long shaft)" if long_ else "")
        # cylindrical spans of the outer profile for side features
        spans = []
        for (r0, z0), (r1, z1) in zip(Q[:-1], Q[1:]):
            if abs(r0 - r1) < 1e-9 * S and r0 > bore + 1e-9 * S and \
                    abs(z1 - z0) > 0.08 * S:
                spans.append((r0, min(z0, z1), max(z0, z1)))
        self.axis = spans
        # top face: the disc (or annulus) at z = H, where top-down tools
        # stay inside the narrowest radius
        top = Q[np.abs(Q[:, 1] - S) < 1e-9 * S]
        rt = min(float(top[:, 0].max()) if len(top) else 0.0,
                 float(outer[:, 0].min()))
        self.H, self.floor, self.top_tool = S, 0.0, S + 0.05 * S
        if rt - bore < 0.1 * S:
            self.H = None
        a = np.linspace(0, 2 * math.pi, 72, endpoint=False)
        self.foot = np.c_[rt * np.cos(a), rt * np.sin(a)] * math.cos(
            math.pi / 72)
        self.margin = 0.015 * S
        if bore:
            self.taken.append((0.0, 0.0, bore, -1e30))
            self.bore = (bore, Q)
        # fillets / chamfers of shoulder circles
        for i in range(1, len(Q) - 1):
            r, z = Q[i]
            if r <= bore + 1e-9 * S or not self.chance(0.25):
                continue
            curves = [c for c in dp.curves_in_box(-r, -r, z, r, r, z)
                      if bbox(1, c)[1][0] > r - 1e-6 * S]
            lim = 0.3 * min(edge_lengths(Q)[i - 1], edge_lengths(Q)[i])
            d = min(lim, S * self.logu(0.005, 0.05))
            if self.chance(0.6) or abs(turning(Q)[i]) < MIN_CHAMFER_TURN_DEG:
                self.fillet(curves, d, "circle at z %.3g" % z)
            else:
                self.chamfer(curves, d, "circle at z %.3g" % z)

    def stock_tray(self):
        S = self.S = self.logu(20.0, 200.0)
        L, W = S, S * self.u(0.4, 1.0)
        H = S * self.u(0.15, 0.6)
        t = S * self.logu(0.012, 0.05)
        tf = S * self.logu(0.012, 0.06)
        self.note("open tray %.3g x %.3g x %.3g, walls %.3g, floor %.3g",
                  L, W, H, t, tf)
        outer = occ.addBox(0, 0, 0, L, W, H)
        _sync()
        ro = 0.0
        if self.chance(0.6):
            ro = min(0.3 * W, S * self.logu(0.01, 0.2))
            vert = [c for c in curves_of([(3, outer)])
                    if bbox(1, c)[1][2] - bbox(1, c)[0][2] > 0.99 * H]
            ro, outer = self.fillet(vert, ro, "outer corners", vol=outer)
        inner = occ.addBox(t, t, tf, L - 2 * t, W - 2 * t, H)
        _sync()
        ri = max(ro - t, 0.0) if ro and self.chance(0.7) else \
            (S * self.logu(0.005, 0.1) if self.chance(0.5) else 0.0)
        if ri > 0:
            vert = [c for c in curves_of([(3, inner)])
                    if bbox(1, c)[1][2] - bbox(1, c)[0][2] > 0.99 * H]
            ri, inner = self.fillet(vert, ri, "inner corners", vol=inner)
        rf = 0.0
        if ri > 0 and self.chance(0.4):
            bot = [c for c in curves_of([(3, inner)])
                   if bbox(1, c)[1][2] < tf + 1e-6 * S]
            rf = min(0.5 * H, 0.9 * ri, S * self.logu(0.005, 0.08))
            rf, inner = self.fillet(bot, rf, "floor edges", vol=inner)
        self.vol = dp.cut(outer, inner)
        _sync()
        if self.chance(0.4):
            rim = dp.curves_in_box(0, 0, H, L, W, H)
            self.chamfer(rim, 0.4 * t * self.u(0.3, 1.0), "rim")
        m = t + max(ri, rf)
        self.H, self.floor = tf, 0.0
        self.foot = np.array([[m, m], [L - m, m], [L - m, W - m],
                              [m, W - m]], dtype=float)
        self.margin = 0.015 * S
        self.top_tool = H + 0.05 * S
        self.tray = (L, W, H, t, tf, max(ri, ro))

    def stock_tube(self):
        S = self.S = self.logu(20.0, 200.0)
        H = S
        R = S / 2 * self.u(0.15, 1.0)
        t = min(0.5 * R, S * self.logu(0.012, 0.08))
        self.vol = dp.cut(occ.addCylinder(0, 0, 0, 0, 0, H, R),
                          occ.addCylinder(0, 0, -1, 0, 0, H + 2, R - t))
        _sync()
        self.note("tube R %.3g, wall %.3g, H %.3g", R, t, H)
        if self.chance(0.4):
            tf = S * self.logu(0.015, 0.08)
            Rf = R * self.u(1.2, 1.8)
            fl = dp.cut(occ.addCylinder(0, 0, 0, 0, 0, tf, Rf),
                        occ.addCylinder(0, 0, -1, 0, 0, tf + 2, R - t))
            self.fuse(fl)
            self.tube_foot = tf + min(tf, t, Rf - R)  # and a foot fillet
            self.note("flange R %.3g thick %.3g", Rf, tf)
            if self.chance(0.5):
                foot = [c for c in dp.curves_in_box(-R, -R, tf, R, R, tf)
                        if bbox(1, c)[1][0] > R - 1e-6 * S]
                self.fillet(foot, min(tf, t, Rf - R) * self.u(0.2, 0.8),
                            "flange foot")
        for z in (0.0, H):
            if self.chance(0.4):
                curves = dp.curves_in_box(-R, -R, z, R, R, z)
                self.chamfer(curves, 0.3 * t * self.u(0.3, 1.0),
                             "end z %.3g" % z)
        self.tube = (R, t, H)
        self.H = None

    def stock_profile(self):
        S = self.S = self.logu(20.0, 200.0)
        kind = self.pick(["roof", "L", "U", "T", "taper"])
        t = S * self.logu(0.015, 0.1)
        Wy = S * self.u(0.2, 1.0)
        for _ in range(100):
            if kind == "roof":
                w = S * self.u(0.4, 1.0)
                h1 = w * self.u(0.2, 0.6)
                a1 = math.radians(self.u(5.0, 25.0))
                a2 = math.radians(self.u(5.0, 25.0))
                xr = w * self.u(0.3, 0.7)
                zr = h1 + (w - xr) * math.tan(a1)
                h0 = zr - xr * math.tan(a2)
                pts = [(0, 0), (w, 0), (w, h1), (xr, zr), (0, h0)]
                if self.chance(0.4):  # flat ridge
                    f = w * self.u(0.05, 0.25)
                    pts = [(0, 0), (w, 0), (w, h1), (xr + f / 2, zr),
                           (xr - f / 2, zr), (0, h0)]
                    h0 = zr - (xr - f / 2) * math.tan(a2)
                    pts[-1] = (0, h0)
            elif kind == "L":
                w, h = S * self.u(0.3, 1.0), S * self.u(0.3, 1.0)
                pts = [(0, 0), (w, 0), (w, t), (t, t), (t, h), (0, h)]
            elif kind == "U":
                w, h = S * self.u(0.3, 1.0), S * self.u(0.2, 0.8)
                pts = [(0, 0), (w, 0), (w, h), (w - t, h), (w - t, t),
                       (t, t), (t, h), (0, h)]
            elif kind == "T":
                w, h = S * self.u(0.3, 1.0), S * self.u(0.3, 1.0)
                tw = t * self.u(0.6, 1.5)
                pts = [(0, h - t), (w / 2 - tw / 2, h - t),
                       (w / 2 - tw / 2, 0),
                       (w / 2 + tw / 2, 0), (w / 2 + tw / 2, h - t),
                       (w, h - t), (w, h), (0, h)]
            else:
                w, h = S * self.u(0.2, 0.6), S * self.u(0.1, 0.4)
                d = h * math.tan(math.radians(self.u(MIN_CREASE_DEG, 35.0)))
                pts = [(0, 0), (w, 0), (w - d, h), (d, h)]
            P = np.array(pts, dtype=float)
            if self.chance(0.4):  # shallow bevel of a convex corner
                tu = turning(P)
                i = int(self.rng.integers(len(P)))
                if tu[i] > 2 * MIN_CREASE_DEG + 5:
                    A, B, C = P[i - 1], P[i], P[(i + 1) % len(P)]
                    f = self.u(0.1, 0.35)
                    P = np.insert(np.delete(P, i, axis=0), i,
                                  [B + f * (A - B), B + f * (C - B)], axis=0)
            P = drop_flat_vertices(P)
            if polygon_ok(P, S, max_turn=170.0, min_edge=0.01) and \
                    (kind != "roof" or h0 > 0.2 * h1):
                break
        else:
            raise BuildError("no valid profile")
        self.vol = dp.extruded_polygon([tuple(p) for p in P], Wy)
        _sync()
        ext = P.max(0) - P.min(0)
        self.note("%s profile %.3g x %.3g (thickness %.3g) extruded %.3g "
                  "along Y, turning %s deg", kind, ext[0], ext[1], t, Wy,
                  "/".join("%.1f" % a for a in turning(P)))
        self.profile = (P, Wy)
        # fillets / chamfers of the edges along Y
        tu = turning(P)
        el = edge_lengths(P)
        for i in range(len(P)):
            if not self.chance(0.3):
                continue
            x, z = P[i]
            curves = dp.curves_in_box(x, 0, z, x, Wy, z)
            lim = 0.4 * min(el[i - 1], el[i]) / math.tan(math.radians(
                abs(tu[i]) / 2))
            r = min(lim, S * self.logu(0.005, 0.1))
            if kind in ("L", "U", "T"):
                r = min(r, 0.8 * t)
            self.round_max = max(self.round_max, r)
            if tu[i] < MIN_CHAMFER_TURN_DEG or self.chance(0.5):
                self.fillet(curves, r, "edge at (%.3g, %.3g)" % (x, z))
            else:
                self.chamfer(curves, r, "edge at (%.3g, %.3g)" % (x, z))
        self.H = None

    # ------------------------------------------------------------------
    # shallow creases cut into the top face
    # ------------------------------------------------------------------
    def top_modifiers(self):
        """Roof planes, V-grooves, grooves and steps across the top face
        (not when its border is filleted: their planes would cut the
        fillet nearly tangentially)."""
        S, H = self.S, self.H
        n = int(self.rng.choice(3, p=[0.35, 0.45, 0.2]))
        if self.top_fillet:
            return
        normals = []
        for _ in range(n):
            kind = self.pick(["roof", "vgroove", "groove", "step"],
                             [0.4, 0.25, 0.15, 0.2])
            g = self.u(0, 2 * math.pi)
            gv = np.array([math.cos(g), math.sin(g)])
            s = self.foot @ gv
            room = H - self.floor
            if kind == "roof":
                a = math.radians(self.u(MIN_CREASE_DEG, 25.0))
                nrm = np.r_[math.sin(a) * gv, math.cos(a)]
                if any(math.degrees(math.acos(min(1.0, abs(float(nrm @ m)))))
                       < 12.0 for m in normals):
                    continue
                e = min(0.6 * room / math.tan(a),
                        (s.max() - s.min()) * self.u(0.15, 1.0))
                c = s.max() - e
                p0 = np.r_[c * gv, H]
                self.cut(halfspace(p0, nrm, S))
                self.lowering.append(lambda q, gv=gv, c=c, a=a: H - math.tan(a)
                                     * (q @ gv - c))
                normals.append(nrm)
                self.note("roof plane %.1f deg", math.degrees(a))
            elif kind in ("vgroove", "groove"):
                c = self.u(s.min() + 0.25 * (s.max() - s.min()),
                           s.max() - 0.25 * (s.max() - s.min()))
                L = 4.0 * S
                if kind == "vgroove":
                    a = math.radians(self.u(MIN_CREASE_DEG, 40.0))
                    depth = min(0.45 * room, S * self.logu(0.01, 0.1))
                    w = depth / math.tan(a)
                    if w > 0.3 * (s.max() - s.min()):
                        continue
                    e = 0.05 * S
                    pts = [(-w - e / math.tan(a), H + e), (0.0, H - depth),
                           (w + e / math.tan(a), H + e)]
                    self.lowering.append(
                        lambda q, gv=gv, c=c, a=a, depth=depth:
                        H - depth + math.tan(a) * np.abs(q @ gv - c))
                    self.note("V-groove %.1f deg, depth %.3g",
                              math.degrees(a), depth)
                else:
                    depth = min(0.45 * room, S * self.logu(0.01, 0.15))
                    w = S * self.logu(0.02, 0.15)
                    if w > 0.3 * (s.max() - s.min()):
                        continue
                    pts = [(-w / 2, H + 0.05 * S), (-w / 2, H - depth),
                           (w / 2, H - depth), (w / 2, H + 0.05 * S)]
                    self.lowering.append(
                        lambda q, gv=gv, c=c, w=w, depth=depth:
                        np.where(np.abs(q @ gv - c) < w / 2 + 0.02 * S,
                                 H - depth, np.inf))
                    self.note("groove w %.3g depth %.3g", w, depth)
                tool = dp.extruded_polygon(pts, L, y0=-L / 2)
                occ.rotate([(3, tool)], 0, 0, 0, 0, 0, 1, g)
                occ.translate([(3, tool)], c * gv[0], c * gv[1], 0)
                self.cut(tool)
            elif kind == "step":
                # parallel to an edge of the top face (polygons), a chord
                # of at most 70 degrees (circles)
                P = self.foot
                if len(P) > 20:
                    w = self.u(0.1, 0.6) * (s.max() - s.min()) / 2
                else:
                    i = int(self.rng.integers(len(P)))
                    e = P[(i + 1) % len(P)] - P[i]
                    gv = np.array([e[1], -e[0]]) / np.linalg.norm(e)
                    g = math.atan2(gv[1], gv[0])
                    s = P @ gv
                    w = self.u(0.1, 0.4) * (s.max() - s.min())
                depth = room * self.u(0.15, 0.6)
                c = s.max() - w
                p0 = np.r_[c * gv, H - depth]
                tool = halfspace(p0, np.r_[gv, 0.0], S)
                cap = halfspace(p0, [0, 0, 1.0], S)
                inter, _ = occ.intersect([(3, tool)], [(3, cap)])
                self.cut([t for d, t in inter if d == 3])
                self.lowering.append(
                    lambda q, gv=gv, c=c, depth=depth:
                    np.where(q @ gv > c - 0.02 * S, H - depth, np.inf))
                self.note("step %.3g wide, %.3g deep", w, depth)

    # ------------------------------------------------------------------
    # features on the top face
    # ------------------------------------------------------------------
    def mouth(self, x, y, r, z):
        return [c for c in dp.curves_in_box(x - r, y - r, z, x + r, y + r, z)
                if bbox(1, c)[1][0] - bbox(1, c)[0][0] > 0.2 * r]

    def feature_hole(self):
        S = self.S
        kind = self.pick(["through", "blind", "counterbore", "countersink"],
                         [0.4, 0.3, 0.15, 0.15])
        r = S * self.logu(0.006, 0.12)
        R2 = r * self.u(1.4, 2.2) if kind in ("counterbore",
                                                "countersink") else r
        p = self.spot(R2)
        if p is None:
            return
        x, y = p
        zmin, zmax = self.zrange(self.disc(x, y, R2))
        room = zmin - self.floor
        if room < 0.02 * S:
            return
        tools = []
        zlow = -1e30
        if kind == "blind":
            depth = room * self.u(0.2, 0.75)
            zb = zmin - depth
            tools.append(occ.addCylinder(x, y, zb, 0, 0, self.top_tool - zb,
                                         r))
            point = self.chance(0.5) and zb - 0.6 * r > self.floor + 0.01 * S
            if point:
                tools.append(occ.addCone(x, y, zb, 0, 0, -0.6 * r, r, 0))
            zlow = zb - 0.6 * r
            self.note("blind hole r %.3g depth %.3g%s", r, depth,
                      ", drill point" if point else "")
        else:
            tools.append(occ.addCylinder(x, y, self.floor - 0.05 * S, 0, 0,
                                         self.top_tool - self.floor
                                         + 0.05 * S, r))
            if kind == "counterbore":
                d = room * self.u(0.1, 0.45)
                tools.append(occ.addCylinder(x, y, zmin - d, 0, 0,
                                             self.top_tool - zmin + d, R2))
                self.note("counterbored hole r %.3g, R %.3g depth %.3g",
                          r, R2, d)
            elif kind == "countersink":
                d = min(R2 - r, 0.45 * room)
                e = self.top_tool - zmin
                tools.append(occ.addCone(x, y, zmin - d, 0, 0, d + e, R2 - d,
                                         R2 + e))
                self.note("countersunk hole r %.3g, R %.3g", r, R2)
            else:
                self.note("through hole r %.3g", r)
        self.cut(tools)
        self.take(x, y, R2, zlow)
        if kind in ("through", "blind") and self.flat(self.disc(x, y, r)) \
                and self.chance(0.3):
            curves = self.mouth(x, y, r, self.H)
            d = r * self.u(0.1, 0.4)
            if self.chance(0.5):
                self.chamfer(curves, d, "hole mouth")
            else:
                self.fillet(curves, d, "hole mouth")

    def _box_tool(self, w, l, z0, z1):
        return occ.addBox(-w / 2, -l / 2, z0, w, l, z1 - z0)

    def _rect(self, w, l, th, x, y):
        c, s = math.cos(th), math.sin(th)
        u = np.linspace(-0.5, 0.5, 9)
        loc = np.r_[np.c_[u * w, -l / 2 + 0 * u], np.c_[u * w, l / 2 + 0 * u],
                    np.c_[-w / 2 + 0 * u, u * l], np.c_[w / 2 + 0 * u, u * l],
                    [[0, 0]]]
        return np.c_[x + c * loc[:, 0] - s * loc[:, 1],
                     y + s * loc[:, 0] + c * loc[:, 1]]

    def place_rect(self, w, l, tries=40):
        lo, hi = self.foot.min(axis=0), self.foot.max(axis=0)
        gap = 0.02 * self.S
        for _ in range(tries):
            x, y = self.u(lo[0], hi[0]), self.u(lo[1], hi[1])
            th = self.u(0, math.pi)
            pts = self._rect(w, l, th, x, y)
            if self.fits(pts, x, y, 0.5 * math.hypot(w, l), 0, gap):
                return x, y, th, pts
        return None

    def place_cut(self, w, l, min_room):
        """place_rect, with at least min_room of material under the lowest
        point of the top inside the rectangle: (x, y, angle, outline,
        that lowest point, room) or None."""
        p = self.place_rect(w, l)
        if p is None:
            return None
        zmin = self.zrange(p[3])[0]
        room = zmin - self.floor
        if room < min_room:
            return None
        return p + (zmin, room)

    def feature_pocket(self):
        S = self.S
        w, l = S * self.logu(0.04, 0.5), S * self.logu(0.04, 0.5)
        p = self.place_cut(w, l, 0.03 * S)
        if p is None:
            return
        x, y, th, pts, zmin, room = p
        depth = room * self.u(0.15, 0.7)
        z0 = zmin - depth
        style = self.pick(["sharp", "corners", "floor", "draft"])
        if style == "draft":
            dr = self.u(3.0, 15.0)
            grow = (self.top_tool - z0) * math.tan(math.radians(dr))
            w0 = poly_wire(np.array([[-w / 2, -l / 2], [w / 2, -l / 2],
                                     [w / 2, l / 2], [-w / 2, l / 2]]), z0)
            W, L = w + 2 * grow, l + 2 * grow
            w1 = poly_wire(np.array([[-W / 2, -L / 2], [W / 2, -L / 2],
                                     [W / 2, L / 2], [-W / 2, L / 2]]),
                           self.top_tool)
            out = occ.addThruSections([w0, w1], makeSolid=True,
                                      makeRuled=True)
            tool = [t for d, t in out if d == 3][0]
            pts = self._rect(W, L, th, x, y)
            if poly_sdf(self.foot, pts).min() < self.margin:
                occ.remove([(3, tool)], recursive=True)
                _sync()
                return
            desc = "drafted %.3g deg" % dr
        else:
            tool = self._box_tool(w, l, z0, self.top_tool)
            _sync()
            desc = "sharp"
            if style in ("corners", "floor"):
                rc = min(w, l) * self.u(0.05, 0.45)
                vert = [c for c in curves_of([(3, tool)])
                        if bbox(1, c)[1][2] - bbox(1, c)[0][2]
                        > 0.99 * (self.top_tool - z0)]
                rc, tool = self.fillet(vert, rc, "pocket corners", vol=tool)
                desc = "corner r %.3g" % rc
                if style == "floor" and rc:
                    bot = [c for c in curves_of([(3, tool)])
                           if bbox(1, c)[1][2] < z0 + 1e-6 * S]
                    rf = min(rc, depth) * self.u(0.2, 0.9)
                    rf, tool = self.fillet(bot, rf, "pocket floor", vol=tool)
                    desc += ", floor r %.3g" % rf
        rotate_z([tool], th)
        move([tool], x, y)
        self.cut(tool)
        self.take(x, y, float(np.max(np.hypot(pts[:, 0] - x, pts[:, 1] - y))),
                  z0)
        self.note("pocket %.3g x %.3g depth %.3g (%s)", w, l, depth, desc)

    def feature_slot(self):
        S = self.S
        r = S * self.logu(0.008, 0.08)
        ln = S * self.logu(0.03, 0.4)
        p = self.place_cut(ln + 2 * r, 2 * r, 0.02 * S)
        if p is None:
            return
        x, y, th, pts, zmin, room = p
        through = self.chance(0.5)
        z0 = self.floor - 0.05 * S if through else zmin - room * self.u(
            0.2, 0.7)
        tool = dp.slot_tool_z(-ln / 2, ln / 2, 0.0, z0, self.top_tool, r)
        rotate_z([tool], th)
        move([tool], x, y)
        self.cut(tool)
        self.take(x, y, ln / 2 + r, z0)
        self.note("%s slot %.3g long, r %.3g", "through" if through
                  else "blind", ln, r)

    def feature_boss(self):
        S = self.S
        rb = S * self.logu(0.015, 0.2)
        hb = S * self.logu(0.02, 0.4)
        p = self.spot(rb)
        if p is None:
            return
        x, y = p
        pts = self.disc(x, y, rb)
        zmin, zmax = self.zrange(pts)
        flat = self.flat(pts)
        z0 = self.H if flat else zmin - 0.3 * (zmin - self.floor)
        z1 = zmax + hb
        tool = occ.addCylinder(x, y, z0, 0, 0, z1 - z0, rb)
        _sync()
        top = self.pick(["sharp", "chamfer", "round"])
        desc = top
        if top != "sharp":
            curves = [c for c in curves_of([(3, tool)])
                      if bbox(1, c)[0][2] > z1 - 1e-6 * S]
            d = min(0.5 * rb, 0.5 * hb) * self.u(0.1, 0.9)
            if top == "chamfer":
                d, tool = self.chamfer(curves, d, "boss top", vol=tool)
            else:
                d, tool = self.fillet(curves, d, "boss top", vol=tool)
            desc = "%s %.3g" % (top, d)
        self.fuse(tool)
        self.take(x, y, rb, -1e30)
        self.note("boss r %.3g h %.3g (%s top)", rb, hb, desc)
        if flat and self.chance(0.4):
            self.fillet(self.mouth(x, y, rb, self.H),
                        min(rb, hb) * self.u(0.05, 0.4), "boss foot")
        if top == "sharp" and self.chance(0.3):
            rh = rb * self.u(0.2, 0.7)
            depth = (z1 - zmin) * self.u(0.3, 0.9)
            self.cut(occ.addCylinder(x, y, z1 - depth, 0, 0, 0.1 * S + depth,
                                     rh))
            self.note("hole r %.3g depth %.3g in the boss", rh, depth)
        self.top_tool = max(self.top_tool, z1 + 0.05 * S)

    def feature_rib(self):
        S = self.S
        t = S * self.logu(0.01, 0.04)
        ln = S * self.u(0.15, 0.7)
        hr = S * self.logu(0.03, 0.35)
        p = self.place_rect(ln, t)
        if p is None:
            return
        x, y, th, pts = p
        zmin, zmax = self.zrange(pts)
        flat = self.flat(pts)
        z0 = self.H if flat else zmin - 0.3 * (zmin - self.floor)
        tool = self._box_tool(ln, t, z0, zmax + hr)
        rotate_z([tool], th)
        move([tool], x, y)
        self.fuse(tool)
        self.take(x, y, 0.5 * math.hypot(ln, t), -1e30)
        self.top_tool = max(self.top_tool, zmax + hr + 0.05 * S)
        self.note("rib %.3g long, %.3g thick, %.3g high", ln, t, hr)

    def top_features(self, n):
        kinds = ["hole", "pocket", "slot", "boss", "rib"]
        for _ in range(n):
            k = self.pick(kinds, [0.42, 0.2, 0.13, 0.15, 0.1])
            getattr(self, "feature_" + k)()

    # ------------------------------------------------------------------
    # features on the sides
    # ------------------------------------------------------------------
    def strip_clear(self, p0, d, half, z_lo):
        """No earlier feature column within `half` of the horizontal line
        p0 + t d (both ways) reaches above z_lo."""
        for cx, cy, cr, cz in self.taken:
            v = np.array([cx, cy]) - p0
            dist = abs(v[0] * d[1] - v[1] * d[0])
            if dist < half + cr + 0.02 * self.S and cz < z_lo + 1e-9:
                return False
        return True

    def box_cross_holes(self):
        L, W, H, corner, ea = self.box_sides
        S = self.S
        for _ in range(int(self.rng.integers(0, 3))):
            along_x = self.chance(0.5)
            span = W if along_x else L
            r = S * self.logu(0.006, 0.08)
            zlo = ea + r + 0.02 * S
            zhi = min(self.zrange(self.foot)[0], H - ea) - r - 0.02 * S
            if zhi <= zlo or span - 2 * (corner + r + 0.02 * S) <= 0:
                continue
            z = self.u(zlo, zhi)
            c = self.u(corner + r + 0.02 * S, span - corner - r - 0.02 * S)
            if along_x:
                p0, d = np.array([0.0, c]), np.array([1.0, 0.0])
            else:
                p0, d = np.array([c, 0.0]), np.array([0.0, 1.0])
            if not self.strip_clear(p0, d, r, z + r):
                continue
            e = 0.05 * S
            if along_x:
                t = occ.addCylinder(-e, c, z, L + 2 * e, 0, 0, r)
            else:
                t = occ.addCylinder(c, -e, z, 0, W + 2 * e, 0, r)
            self.cut(t)
            self.note("cross hole r %.3g along %s", r, "X" if along_x else "Y")

    def shaft_features(self):
        """Grooves, flats, cross holes, keyways on the cylindrical spans."""
        S = self.S
        used = []
        for _ in range(int(self.rng.choice(4, p=[0.3, 0.35, 0.25, 0.1]))):
            if not self.axis:
                break
            R, za, zb = self.axis[int(self.rng.integers(len(self.axis)))]
            kind = self.pick(["groove", "flat", "cross", "keyway", "radial"])
            m = 0.02 * S
            inner = max([math.hypot(cx, cy) + cr for cx, cy, cr, cz
                         in self.taken] + [0.0])
            if kind == "groove":
                w = min(0.4 * (zb - za), S * self.logu(0.01, 0.08))
                d = min(R * self.u(0.05, 0.3), R - inner - m)
                if d < 0.01 * S or zb - za - w < 2 * m:
                    continue
                z = self.u(za + m, zb - m - w)
                if any(z < b + m and z + w > a - m for a, b in used):
                    continue
                style = self.pick(["square", "V", "round"])
                if style == "square":
                    ring = dp.cut(occ.addCylinder(0, 0, z, 0, 0, w, R + m),
                                  occ.addCylinder(0, 0, z - 1, 0, 0, w + 2,
                                                  R - d))
                elif style == "V":
                    a = math.atan2(w / 2, d)
                    e = m
                    prof = [(R + e, z - e * math.tan(a)),
                            (R + e, z + w + e * math.tan(a)),
                            (R - d, z + w / 2)]
                    ring = revolved(prof)
                else:
                    rg = w / 2
                    d = min(d, rg)
                    ring = occ.addTorus(0, 0, z + w / 2, R + rg - d, rg)
                self.cut(ring)
                used.append((z, z + w))
                self.note("%s groove w %.3g depth %.3g at z %.3g", style, w,
                          d, z)
            elif kind == "flat":
                psi = math.radians(self.u(12.0, 50.0))
                c = R * math.cos(psi)
                if c < inner + m:
                    continue
                z0 = self.u(za + m, 0.5 * (za + zb))
                z1 = min(zb - m, z0 + (zb - za) * self.u(0.2, 0.8))
                if z1 - z0 < 2 * m:
                    continue
                g = self.u(0, 2 * math.pi)
                tool = occ.addBox(c, -2 * R, z0, 2 * R, 4 * R, z1 - z0)
                rotate_z([tool], g)
                self.cut(tool)
                self.side_used.append((z0, z1))
                self.note("flat at %.1f deg to the shaft, z %.3g..%.3g",
                          math.degrees(psi), z0, z1)
            elif kind in ("cross", "radial"):
                r = min(0.3 * R, S * self.logu(0.005, 0.06))
                if zb - za < 2 * (r + m):
                    continue
                z = self.u(za + r + m, zb - r - m)
                if any(z - r < b + m and z + r > a - m for a, b in used):
                    continue
                g = self.u(0, math.pi)
                d = np.array([math.cos(g), math.sin(g)])
                if not self.strip_clear(np.zeros(2), d, r, z + r):
                    continue
                if kind == "cross":
                    t = occ.addCylinder(-(R + m) * d[0], -(R + m) * d[1], z,
                                        2 * (R + m) * d[0], 2 * (R + m) * d[1],
                                        0, r)
                else:
                    depth = (R - inner) * self.u(0.2, 0.8)
                    t = occ.addCylinder((R + m) * d[0], (R + m) * d[1], z,
                                        -(m + depth) * d[0],
                                        -(m + depth) * d[1], 0, r)
                self.cut(t)
                used.append((z - r, z + r))
                self.note("%s hole r %.3g at z %.3g", kind, r, z)
            else:
                w = R * self.u(0.2, 0.5)
                d = min(R * self.u(0.1, 0.3), R - inner - m)
                if d < 0.01 * S:
                    continue
                z0 = self.u(za + m, 0.5 * (za + zb))
                z1 = min(zb - m, z0 + (zb - za) * self.u(0.2, 0.6))
                if z1 - z0 < 2 * m:
                    continue
                g = self.u(0, 2 * math.pi)
                tool = occ.addBox(R - d, -w / 2, z0, d + m + R * 0.1, w,
                                  z1 - z0)
                rotate_z([tool], g)
                self.cut(tool)
                self.side_used.append((z0, z1))
                self.note("keyway w %.3g depth %.3g, z %.3g..%.3g", w, d,
                          z0, z1)
        self.side_used.extend(used)

    def tray_features(self):
        """Ribs across the tray (wall to wall) and holes through both walls;
        a hole crossing a rib passes above it, parallel ones keep apart."""
        L, W, H, t, tf, rc = self.tray
        S = self.S
        gap = 0.02 * S
        items = []  # (along_x, c, half width, z low, z high)

        def clear(along_x, c, half, zlo, zhi):
            for ax, cc, hh, lo, hi in items:
                if ax == along_x and abs(c - cc) < half + hh + gap:
                    return False
                if ax != along_x and zlo < hi + gap and zhi > lo - gap:
                    return False
            p0 = np.array([0.0, c]) if along_x else np.array([c, 0.0])
            d = np.array([1.0, 0.0]) if along_x else np.array([0.0, 1.0])
            return self.strip_clear(p0, d, half, 1e30)
        for _ in range(int(self.rng.integers(0, 3))):
            along_x = self.chance(0.5)
            span = W if along_x else L
            if self.chance(0.5):
                tr = S * self.logu(0.01, 0.035)
                hr = (H - tf) * self.u(0.2, 0.8)
                lo, hi = t + rc + tr + 0.03 * S, span - t - rc - tr - 0.03 * S
                if hi <= lo:
                    continue
                c = self.u(lo, hi)
                if not clear(along_x, c, tr / 2, 0.0, tf + hr):
                    continue
                if along_x:
                    tool = occ.addBox(t / 2, c - tr / 2, tf / 2, L - t, tr,
                                      hr + tf / 2)
                else:
                    tool = occ.addBox(c - tr / 2, t / 2, tf / 2, tr, W - t,
                                      hr + tf / 2)
                self.fuse(tool)
                items.append((along_x, c, tr / 2, 0.0, tf + hr))
                self.note("rib %.3g thick, %.3g high across the tray", tr, hr)
            else:
                r = (H - tf) * self.logu(0.03, 0.25)
                lo, hi = rc + t + r + gap, span - rc - t - r - gap
                zlo, zhi = tf + r + gap, H - r - gap
                if hi <= lo or zhi <= zlo:
                    continue
                c, z = self.u(lo, hi), self.u(zlo, zhi)
                if not clear(along_x, c, r, z - r, z + r):
                    continue
                e = 0.05 * S
                if along_x:
                    tool = occ.addCylinder(-e, c, z, L + 2 * e, 0, 0, r)
                else:
                    tool = occ.addCylinder(c, -e, z, 0, W + 2 * e, 0, r)
                self.cut(tool)
                items.append((along_x, c, r, z - r, z + r))
                self.note("hole r %.3g through the walls", r)

    def tube_features(self):
        R, t, H = self.tube
        S = self.S
        used = []
        for _ in range(int(self.rng.integers(1, 4))):
            r = min(0.3 * H, 0.6 * R, S * self.logu(0.008, 0.1))
            z = self.u(r + 0.1 * S, H - r - 0.05 * S)
            if any(abs(z - a) < r + b + 0.02 * S for a, b in used):
                continue
            g = self.u(0, 2 * math.pi)
            d = np.array([math.cos(g), math.sin(g)])
            if self.chance(0.6):
                tool = occ.addCylinder(0.5 * (R - t) * d[0],
                                       0.5 * (R - t) * d[1], z,
                                       (0.5 * R + t) * d[0],
                                       (0.5 * R + t) * d[1], 0, r)
                self.note("radial hole r %.3g at z %.3g", r, z)
            else:
                ln = min(H - z - r - 0.05 * S, S * self.logu(0.02, 0.3))
                if ln < 0.01 * S:
                    continue
                b = occ.addBox(0.5 * (R - t), -r, z, 0.5 * R + t, 2 * r, ln)
                c1 = occ.addCylinder(0.5 * (R - t), 0, z, 0.5 * R + t, 0, 0, r)
                c2 = occ.addCylinder(0.5 * (R - t), 0, z + ln, 0.5 * R + t,
                                     0, 0, r)
                tool = dp.fuse(b, [c1, c2])
                rotate_z([tool], g)
                z = z + ln / 2
                r = r + ln / 2
                self.note("slot %.3g long, %.3g wide through the wall", ln,
                          2 * (r - ln / 2))
            self.cut(tool)
            used.append((z, r))
        self.side_used += [(z - r, z + r) for z, r in used]

    def profile_features(self):
        """Holes along Y through the profile, vertical holes through the
        material under strips free of profile vertices."""
        P, Wy = self.profile
        S = self.S
        lo, hi = P.min(axis=0), P.max(axis=0)
        gap = 0.02 * S + self.round_max
        yholes, vholes = [], []  # (x, z, r), (x, r)
        for _ in range(int(self.rng.integers(0, 4))):
            r = S * self.logu(0.006, 0.1)
            if self.chance(0.5):
                for _ in range(30):
                    x, z = self.u(lo[0], hi[0]), self.u(lo[1], hi[1])
                    if poly_sdf(P, [[x, z]])[0] < r + gap or any(
                            math.hypot(x - a, z - b) < r + c + gap
                            for a, b, c in yholes) or any(
                            abs(x - a) < r + c + gap for a, c in vholes):
                        continue
                    self.cut(occ.addCylinder(x, -0.05 * S, z, 0,
                                             Wy + 0.1 * S, 0, r))
                    yholes.append((x, z, r))
                    self.note("hole r %.3g along Y", r)
                    break
            else:
                if Wy < 2 * (r + gap):
                    continue
                for _ in range(30):
                    x = self.u(lo[0], hi[0])
                    if np.any(np.abs(P[:, 0] - x) < r + gap) or any(
                            abs(x - a) < r + c + gap for a, _, c in yholes):
                        continue
                    A, B = P, np.roll(P, -1, axis=0)
                    crosses = (np.minimum(A[:, 0], B[:, 0]) < x) & \
                        (np.maximum(A[:, 0], B[:, 0]) > x)
                    e = B[crosses] - A[crosses]
                    slope = np.degrees(np.arctan2(np.abs(e[:, 1]),
                                                  np.abs(e[:, 0])))
                    if not len(slope) or slope.max() > 50.0:
                        continue
                    y = self.u(r + gap, Wy - r - gap)
                    if any(abs(x - a) < r + c + gap for a, c in vholes):
                        continue
                    self.cut(occ.addCylinder(x, y, lo[1] - 0.05 * S, 0, 0,
                                             hi[1] - lo[1] + 0.1 * S, r))
                    vholes.append((x, r))
                    self.note("vertical hole r %.3g", r)
                    break

    # ------------------------------------------------------------------
    # ---- threads
    def thread_profile(self, r0, outward, z0, p, n, h, fr, fc, e_max):
        """The (r, z) points, in order of z, of `n` grooves of pitch `p` and
        depth `h` cut into the cylinder of radius r0 from z0 (into the material:
        inwards from an outer surface, outwards from a bore when
        `outward`): flanks, a root flat of width fr (0: a sharp root) and
        crest flats of width fc, which are the cylinder itself. The polygon
        runs a little outside the cylinder between the grooves, so that no
        face of the tool lies on it; the caller closes the polygon outside
        the cylinder."""
        fw = (p - fr - fc) / 2.0
        slope = fw / h  # axial run of a flank per radial depth
        e = min(0.4 * fc / slope, 0.5 * h, e_max)
        sgn = 1.0 if outward else -1.0
        root, out = r0 + sgn * h, r0 - sgn * e
        pts = []
        for i in range(n):
            z = z0 + i * p
            pts += [(out, z - e * slope), (root, z + fw)]
            if fr > 0:
                pts.append((root, z + fw + fr))
            pts.append((out, z + 2 * fw + fr + e * slope))
        return pts

    def thread_turns(self, p, h, fr, fc):
        """Crease angles (degrees) of the crest and root of a thread."""
        fw = (p - fr - fc) / 2.0
        flank = math.degrees(math.atan2(h, fw))  # flank against the axis
        return flank, (flank if fr > 0 else 2 * flank)

    def threads(self):
        """A thread-like run of grooves (rings, not a helix) on a cylindrical
        span, in a revolved bore or on a tube: closely spaced creases whose
        flanks are one or two triangles wide on most meshes, as on threaded
        shafts, nuts and serrations (docs/dataset.md)."""
        if not self.with_threads:
            return
        rng = self.thread_rng
        u = lambda a, b: float(a + (b - a) * rng.random())
        S = self.S
        m = 0.02 * S
        # (into the material outwards?, radius, z range, room for the depth)
        sites = []
        inner = max([math.hypot(cx, cy) + cr for cx, cy, cr, cz
                     in self.taken] + [0.0])
        for r0, za, zb in self.axis or []:
            # clear of shoulder fillets
            sites.append((False, r0, za + 3 * m, zb - 3 * m, r0 - inner - m))
        if self.bore is not None:
            r0, Q = self.bore
            outer = Q[Q[:, 0] > r0 + 1e-9 * S]
            sites.append((True, r0, m, S - m,
                          float(outer[:, 0].min()) - r0 - m))
        if self.tube is not None:
            R, t, H = self.tube
            sites += [(False, R, self.tube_foot + m, H - m, t),
                      (True, R - t, m, H - m, t)]
        if not sites or rng.random() >= THREAD_CHANCE:
            return
        outward, r0, lo, hi, room = sites[int(rng.integers(len(sites)))]
        p = S * math.exp(u(math.log(0.01), math.log(0.06)))
        h = p * u(0.3, 0.7)
        fc = p * u(0.08, 0.3)
        fr = 0.0 if rng.random() < 0.4 else p * u(0.05, 0.25)
        n_want = int(rng.integers(4, 25))
        h = min(h, 0.4 * room)
        crest, root = self.thread_turns(p, h, fr, fc)
        n = min(n_want, int((hi - lo) / p))
        if h < 0.002 * S or n < 3 or not (MIN_CREASE_DEG <= min(crest, root)
                                          and max(crest, root) <= 170.0):
            return
        for _ in range(8):  # a place clear of the other side features
            z0 = u(lo, hi - n * p)
            z1 = z0 + n * p
            if not any(z0 < b + m and z1 > a - m for a, b in self.side_used):
                break
        else:
            return
        rt = max(0.5 * r0, r0 - m) if outward else r0 + m
        pts = self.thread_profile(r0, outward, z0, p, n, h, fr, fc,
                                  0.5 * abs(rt - r0))
        prof = [(rt, pts[0][1])] + pts + [(rt, pts[-1][1])]
        self.cut(revolved(prof))
        self.note("%s thread of %d grooves on R %.6g, pitch %.6g depth %.6g, "
                  "root flat %.6g (crest %.1f, root %.1f deg), z %.3g..%.3g",
                  "inner" if outward else "outer", n, r0, p, h, fr, crest,
                  root, z0, z1)

    def build(self):
        kind = self.pick(["box", "plate", "prism", "cylinder", "revolved",
                          "tray", "tube", "profile"],
                         [0.16, 0.1, 0.18, 0.14, 0.14, 0.1, 0.08, 0.1])
        if kind in ("box", "plate", "prism"):
            self.stock_prism(kind)
        elif kind == "cylinder":
            self.stock_cylinder()
        elif kind == "revolved":
            self.stock_revolved()
        elif kind == "tray":
            self.stock_tray()
        elif kind == "tube":
            self.stock_tube()
        else:
            self.stock_profile()
        if kind in ("box", "plate", "prism", "cylinder"):
            self.top_modifiers()
        if self.H is not None:
            n = int(self.rng.integers(0, 4 if kind == "plate" else 6))
            self.top_features(n)
        if self.box_sides is not None and kind == "box":
            self.box_cross_holes()
        if self.axis:
            self.shaft_features()
        if kind == "tray":
            self.tray_features()
        if kind == "tube":
            self.tube_features()
        if kind == "profile":
            self.profile_features()
        self.threads()
        _sync()
        return "; ".join(self.log)


def build(seed, summary=None, threads=False):
    """Builds the random part of `seed` in the current (empty) gmsh model
    (synchronized, one volume) and returns its description; with
    `threads`, the part may get a thread (THREAD_CHANCE), and is otherwise
    the same part as without.  Raises
    BuildError when the part cannot be built or its B-rep fails
    brep_summary's checks; `summary` (a dict) receives brep_summary's
    result."""
    part = RandomPart(seed, threads)
    try:
        desc = part.build()
    except BuildError:
        raise
    except Exception as e:  # OpenCASCADE through gmsh, dp.cut/fuse
        raise BuildError("%s (after: %s)" % (e, "; ".join(part.log)))
    try:
        res = brep_summary(part.S)
        if summary is not None:
            summary.update(res)
    except BuildError as e:
        raise BuildError("%s (part: %s)" % (e, desc))
    return desc
