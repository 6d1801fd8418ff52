"""CAD parts of the FeatureLines labelled data set (gmsh + OpenCASCADE).

Every builder creates exactly one solid with ``gmsh.model.occ`` in the
current (empty) gmsh model and leaves the model synchronized.  Sizes are in
plain engineering units (millimetres, 10..100): nothing is normalised.

Used by ``generate_dataset.py``; see ``docs/dataset.md`` for the list.
"""

import math

import gmsh

occ = gmsh.model.occ
EPS = 1e-3


# --------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------
def _sync():
    occ.synchronize()


def _volume():
    """Tag of the single volume of the model (after synchronize)."""
    vols = gmsh.model.getEntities(3)
    if len(vols) != 1:
        raise RuntimeError("expected one volume, got %r" % (vols,))
    return vols[0][1]


def curves_in_box(x0, y0, z0, x1, y1, z1, eps=EPS):
    """Tags of the curves lying entirely inside the box (synchronized)."""
    ents = gmsh.model.getEntitiesInBoundingBox(
        x0 - eps, y0 - eps, z0 - eps, x1 + eps, y1 + eps, z1 + eps, 1)
    return sorted(t for _, t in ents)


def surfaces_in_box(x0, y0, z0, x1, y1, z1, eps=EPS):
    ents = gmsh.model.getEntitiesInBoundingBox(
        x0 - eps, y0 - eps, z0 - eps, x1 + eps, y1 + eps, z1 + eps, 2)
    return sorted(t for _, t in ents)


def extruded_polygon(pts_xz, dy, y0=0.0):
    """Prism: polygon given in the XZ plane (at y=y0) extruded by dy along Y."""
    p = [occ.addPoint(x, y0, z) for x, z in pts_xz]
    lines = [occ.addLine(p[i], p[(i + 1) % len(p)]) for i in range(len(p))]
    loop = occ.addCurveLoop(lines)
    s = occ.addPlaneSurface([loop])
    out = occ.extrude([(2, s)], 0, dy, 0)
    return [t for d, t in out if d == 3][0]


def extruded_polygon_xy(pts_xy, dz, z0=0.0):
    """Prism: polygon given in the XY plane (at z=z0) extruded by dz along Z."""
    p = [occ.addPoint(x, y, z0) for x, y in pts_xy]
    lines = [occ.addLine(p[i], p[(i + 1) % len(p)]) for i in range(len(p))]
    loop = occ.addCurveLoop(lines)
    s = occ.addPlaneSurface([loop])
    out = occ.extrude([(2, s)], 0, 0, dz)
    return [t for d, t in out if d == 3][0]


def rect_wire(x0, y0, x1, y1, z):
    p = [occ.addPoint(x0, y0, z), occ.addPoint(x1, y0, z),
         occ.addPoint(x1, y1, z), occ.addPoint(x0, y1, z)]
    lines = [occ.addLine(p[i], p[(i + 1) % 4]) for i in range(4)]
    return occ.addWire(lines)


def fuse(a, b):
    """Fuse volume tags (a: tag, b: tag or list) -> single volume tag."""
    bl = b if isinstance(b, list) else [b]
    out, _ = occ.fuse([(3, a)], [(3, t) for t in bl])
    vols = [t for d, t in out if d == 3]
    if len(vols) != 1:
        raise RuntimeError("fuse gave %r" % (out,))
    return vols[0]


def cut(a, b):
    bl = b if isinstance(b, list) else [b]
    out, _ = occ.cut([(3, a)], [(3, t) for t in bl])
    vols = [t for d, t in out if d == 3]
    if len(vols) != 1:
        raise RuntimeError("cut gave %r" % (out,))
    return vols[0]


def fillet(vol, curves, r):
    _sync()
    if not curves:
        raise RuntimeError("fillet: no curve selected")
    out = occ.fillet([vol], curves, [r])
    vols = [t for d, t in out if d == 3]
    if len(vols) != 1:
        raise RuntimeError("fillet gave %r" % (out,))
    return vols[0]


def chamfer(vol, curves, surfaces, d):
    """Equal-distance chamfer of `curves`; `surfaces` (one per curve) is the
    reference face of each curve."""
    _sync()
    if not curves:
        raise RuntimeError("chamfer: no curve selected")
    out = occ.chamfer([vol], curves, surfaces, [d])
    vols = [t for d, t in out if d == 3]
    if len(vols) != 1:
        raise RuntimeError("chamfer gave %r" % (out,))
    return vols[0]


def adjacent_surface(curve, candidates):
    """One surface of `candidates` that is bounded by `curve`."""
    up, _ = gmsh.model.getAdjacencies(1, curve)
    for s in up:
        if s in candidates:
            return int(s)
    raise RuntimeError("curve %d not on surfaces %r" % (curve, candidates))


def slot_tool(x0, x1, ya, yb, zc, r):
    """Stadium-shaped through tool along X: centres (ya, zc) .. (yb, zc)."""
    b = occ.addBox(x0, ya, zc - r, x1 - x0, yb - ya, 2 * r)
    c1 = occ.addCylinder(x0, ya, zc, x1 - x0, 0, 0, r)
    c2 = occ.addCylinder(x0, yb, zc, x1 - x0, 0, 0, r)
    return fuse(b, [c1, c2])


def slot_tool_z(xa, xb, yc, z0, z1, r):
    """Stadium-shaped tool along Z: centres (xa, yc) .. (xb, yc)."""
    b = occ.addBox(xa, yc - r, z0, xb - xa, 2 * r, z1 - z0)
    c1 = occ.addCylinder(xa, yc, z0, 0, 0, z1 - z0, r)
    c2 = occ.addCylinder(xb, yc, z0, 0, 0, z1 - z0, r)
    return fuse(b, [c1, c2])


# --------------------------------------------------------------------------
# parts
# --------------------------------------------------------------------------
def part_sphere():
    """Smooth control (paper): sphere R=25, no feature edge."""
    occ.addSphere(0, 0, 0, 25)
    _sync()


def part_torus():
    """Smooth control (paper): torus R=30, r=10, no feature edge."""
    occ.addTorus(0, 0, 0, 30, 10)
    _sync()


def part_box():
    """Plain box 60x40x30: its 12 B-rep edges are 90-degree creases (the
    known-count reference of the tests), faces planar."""
    occ.addBox(0, 0, 0, 60, 40, 30)
    _sync()


def part_cylinder():
    """Plain cylinder R=15, H=50: two circular 90-degree creases."""
    occ.addCylinder(0, 0, 0, 0, 0, 50, 15)
    _sync()


def part_cone():
    """Full cone R=20, H=40 (apex), one circular crease."""
    occ.addCone(0, 0, 0, 0, 0, 40, 20, 0)
    _sync()


def part_cut_cone():
    """Frustum R=25..12, H=30, with a coaxial through-hole R=6 whose top
    edge is chamfered (1.5)."""
    v = occ.addCone(0, 0, 0, 0, 0, 30, 25, 12)
    h = occ.addCylinder(0, 0, -1, 0, 0, 32, 6)
    v = cut(v, h)
    _sync()
    top = curves_in_box(-6, -6, 30, 6, 6, 30)
    tops = surfaces_in_box(-12, -12, 30, 12, 12, 30)
    v = chamfer(v, top, [adjacent_surface(c, tops) for c in top], 1.5)
    _sync()


def part_chamfer_box():
    """Box 60x40x30: vertical edges filleted (R6, smooth), the top boundary
    chamfered (2.5, 45-degree creases), bottom edges sharp."""
    v = occ.addBox(0, 0, 0, 60, 40, 30)
    _sync()
    vert = [c for c in curves_in_box(0, 0, 0, 60, 40, 30)
            if abs(gmsh.model.getBoundingBox(1, c)[5]
                   - gmsh.model.getBoundingBox(1, c)[2] - 30) < 1e-6]
    v = fillet(v, vert, 6)
    _sync()
    top = curves_in_box(0, 0, 30, 60, 40, 30)
    tops = surfaces_in_box(0, 0, 30, 60, 40, 30)
    v = chamfer(v, top, [adjacent_surface(c, tops) for c in top], 2.5)
    _sync()


def part_roof_box():
    """Box 60x40x25 whose top is two planes meeting at 160 degrees (a 20
    degree ridge crease), plus a shallow 12-degree bevel along one end."""
    a = math.tan(math.radians(10.0))
    b = math.tan(math.radians(22.0))  # 22 - 10 = 12 degree crease
    pts = [(0, 0), (60, 0), (60, 25), (30, 25 + 30 * a),
           (10, 25 + 10 * a), (0, 25 + 10 * a - 10 * b)]
    extruded_polygon(pts, 40)
    _sync()


def part_pyramid_frustum():
    """Base box 60x50x15 topped by a low pyramid frustum (slopes 18.4 and
    26.6 degrees: shallow creases to its top and between its sides)."""
    base = occ.addBox(0, 0, 0, 60, 50, 15)
    w0 = rect_wire(0, 0, 60, 50, 15)
    w1 = rect_wire(15, 10, 45, 40, 20)
    out = occ.addThruSections([w0, w1], makeSolid=True, makeRuled=True)
    top = [t for d, t in out if d == 3][0]
    fuse(base, top)
    _sync()


def part_valley_plate():
    """Plate 80x50 whose top has a shallow concave V (12-degree crease), a
    28-degree bevel on one edge and two through-holes."""
    a = math.tan(math.radians(6.0))
    pts = [(0, 0), (80, 0), (80, 12), (40, 12 - 40 * a), (8, 12 - 8 * a),
           (0, 12 - 8 * a - 8 * math.tan(math.radians(34.0)))]
    v = extruded_polygon(pts, 50)
    h1 = occ.addCylinder(20, 25, -1, 0, 0, 20, 5)
    h2 = occ.addCylinder(62, 25, -1, 0, 0, 20, 4)
    cut(v, [h1, h2])
    _sync()


def part_pipe_tee():
    """Pipe tee: main pipe R12 (bore 8) along X, branch R8 (bore 5) along Z;
    curved intersection creases, inner and outer."""
    m = occ.addCylinder(-40, 0, 0, 80, 0, 0, 12)
    b = occ.addCylinder(0, 0, 0, 0, 0, 35, 8)
    v = fuse(m, b)
    mb = occ.addCylinder(-41, 0, 0, 82, 0, 0, 8)
    bb = occ.addCylinder(0, 0, 0, 0, 0, 36, 5)
    cut(v, [mb, bb])
    _sync()


def part_cup():
    """Cup (paper's 'cup'): cylinder R25 H40 hollowed (wall 3, bottom 4),
    inner bottom edge filleted R4 (smooth), outer bottom edge filleted R2,
    handle = half torus fused on the side."""
    v = occ.addCylinder(0, 0, 0, 0, 0, 40, 25)
    inner = occ.addCylinder(0, 0, 4, 0, 0, 40, 22)
    v = cut(v, inner)
    _sync()
    c_in = curves_in_box(-22, -22, 4, 22, 22, 4)
    c_out = curves_in_box(-25, -25, 0, 25, 25, 0)
    v = fillet(v, c_in + c_out, 2)
    # handle: half torus in the XZ plane, outside the cup wall
    h = occ.addTorus(0, 0, 0, 11, 3.5, angle=math.pi)
    occ.rotate([(3, h)], 0, 0, 0, 1, 0, 0, math.pi / 2)
    occ.rotate([(3, h)], 0, 0, 0, 0, 1, 0, -math.pi / 2)
    occ.translate([(3, h)], 22.5, 0, 20)
    fuse(v, h)
    _sync()


def part_screw():
    """Screw: hexagonal head (with a slot) on a shank R6 whose tip is a
    conical chamfer."""
    r = 12.0
    hexa = [(r * math.cos(math.pi / 3 * k), r * math.sin(math.pi / 3 * k))
            for k in range(6)]
    head = extruded_polygon_xy(hexa, 8, z0=40)
    shank = occ.addCylinder(0, 0, 4, 0, 0, 36, 6)
    tip = occ.addCone(0, 0, 0, 0, 0, 4, 3.5, 6)
    v = fuse(head, [shank, tip])
    slot = occ.addBox(-13, -1.25, 45, 26, 2.5, 4)
    cut(v, slot)
    _sync()


def part_slotted_plate():
    """Plate 100x60x8, corners filleted R10 (smooth), three holes (one
    countersunk by a cone), two slots."""
    v = occ.addBox(0, 0, 0, 100, 60, 8)
    _sync()
    vert = [c for c in curves_in_box(0, 0, 0, 100, 60, 8)
            if abs(gmsh.model.getBoundingBox(1, c)[5]
                   - gmsh.model.getBoundingBox(1, c)[2] - 8) < 1e-6]
    v = fillet(v, vert, 10)
    tools = [occ.addCylinder(15, 15, -1, 0, 0, 10, 4),
             occ.addCylinder(15, 45, -1, 0, 0, 10, 4),
             occ.addCylinder(85, 30, -1, 0, 0, 10, 5),
             occ.addCone(85, 30, 5, 0, 0, 3.001, 5, 8.001),
             slot_tool_z(35, 65, 18, -1, 9, 4),
             slot_tool_z(35, 65, 42, -1, 9, 4)]
    cut(v, tools)
    _sync()


def part_pill():
    """Cylinder R10 L50 with a hemispherical cap (tangent, smooth) at one
    end and a chamfered flat end at the other: sharp and smooth circles."""
    c = occ.addCylinder(0, 0, 0, 0, 0, 50, 10)
    s = occ.addSphere(0, 0, 50, 10)
    v = fuse(c, s)
    _sync()
    bot = curves_in_box(-10, -10, 0, 10, 10, 0)
    bots = surfaces_in_box(-10, -10, 0, 10, 10, 0)
    chamfer(v, bot, [adjacent_surface(k, bots) for k in bot], 2)
    _sync()


def part_gear():
    """Spur-like gear: disk R30 (thickness 10) with 12 trapezoidal teeth, a
    hub bore R8 with a keyway, a raised hub R14 chamfered."""
    disk = occ.addCylinder(0, 0, 0, 0, 0, 10, 30)
    teeth = []
    for k in range(12):
        t = extruded_polygon_xy([(29, -3.2), (36, -1.8), (36, 1.8),
                                 (29, 3.2)], 10)
        occ.rotate([(3, t)], 0, 0, 0, 0, 0, 1, 2 * math.pi * k / 12)
        teeth.append(t)
    hub = occ.addCylinder(0, 0, 10, 0, 0, 5, 14)
    v = fuse(disk, teeth + [hub])
    bore = occ.addCylinder(0, 0, -1, 0, 0, 17, 8)
    key = occ.addBox(6, -2.5, -1, 5, 5, 17)
    v = cut(v, [bore, key])
    _sync()
    top = [c for c in curves_in_box(-14, -14, 15, 14, 14, 15)
           if gmsh.model.getType(1, c) == "Circle"
           and gmsh.model.getBoundingBox(1, c)[3] > 13]
    tops = surfaces_in_box(-14, -14, 15, 14, 14, 15)
    chamfer(v, top, [adjacent_surface(c, tops) for c in top], 1.5)
    _sync()


def part_fandisk():
    """Fandisk-like block 100x60: sloped front (38.7 degrees), a shallow
    26.6-degree bevel at the back, a concave cylindrical valley on the top,
    a conical boss with a filleted (smooth) foot, a triangular notch."""
    pts = [(0, 0), (100, 0), (100, 34), (88, 40), (15, 40), (0, 28)]
    v = extruded_polygon(pts, 60)
    valley = occ.addCylinder(50, -1, 70, 0, 62, 0, 35)
    v = cut(v, valley)
    boss = occ.addCone(76, 30, 38, 0, 0, 12, 10, 5)
    v = fuse(v, boss)
    _sync()
    foot = [c for c in curves_in_box(66, 20, 40, 86, 40, 40)
            if gmsh.model.getType(1, c) == "Circle"]
    v = fillet(v, foot, 3)
    notch = occ.addWedge(30, 48, -1, 20, 13, 42, ltx=0)
    cut(v, notch)
    _sync()


def part_joint():
    """'Joint'-like part with many features: base 80x40x12 with corner
    holes and a pocket, a boss R14 with a bore, a fork of two lugs with
    rounded (tangent) tops and a cross hole."""
    v = occ.addBox(0, 0, 0, 80, 40, 12)
    boss = occ.addCylinder(20, 20, 12, 0, 0, 26, 14)
    lugs = []
    for y0 in (0.0, 31.0):
        lug = occ.addBox(50, y0, 12, 30, 9, 18)
        top = occ.addCylinder(65, y0, 30, 0, 9, 0, 15)
        lugs.append(fuse(lug, top))
    v = fuse(v, [boss] + lugs)
    tools = [occ.addCylinder(20, 20, -1, 0, 0, 40, 7),
             occ.addCylinder(65, -1, 30, 0, 42, 0, 6),
             occ.addBox(38, 10, 6, 8, 20, 7),
             occ.addCylinder(5, 5, -1, 0, 0, 14, 2.5),
             occ.addCylinder(5, 35, -1, 0, 0, 14, 2.5),
             occ.addCylinder(75, 20, -1, 0, 0, 14, 3)]
    v = cut(v, tools)
    _sync()
    # chamfer the bore mouth on top of the boss
    mouth = [c for c in curves_in_box(13, 13, 38, 27, 27, 38)
             if gmsh.model.getBoundingBox(1, c)[3] < 27.5]
    tops = surfaces_in_box(6, 6, 38, 34, 34, 38)
    chamfer(v, mouth, [adjacent_surface(c, tops) for c in mouth], 1.5)
    _sync()


def part_bracket():
    """L-bracket (the default mesh): base 100x60x12 tapered at its end by a
    12-degree slope (shallow crease), upright 12x60x70 with a 26.6-degree
    bevel on its top (shallow crease), inner bend filleted R8 (smooth), the
    base end corners rounded R6 (smooth), two through-holes in the base (one
    chamfered), a slot through the upright, outer upright edges chamfered."""
    t12 = math.tan(math.radians(12.0))
    pts = [(0, 0), (100, 0), (100, 12 - 30 * t12), (70, 12), (12, 12),
           (12, 70), (6, 70), (0, 67)]
    v = extruded_polygon(pts, 60)
    _sync()
    bend = curves_in_box(12, 0, 12, 12, 60, 12)
    v = fillet(v, bend, 8)
    _sync()
    ends = [c for c in curves_in_box(100, 0, 0, 100, 60, 12)
            if abs(gmsh.model.getBoundingBox(1, c)[4]
                   - gmsh.model.getBoundingBox(1, c)[1]) < 1e-6]
    v = fillet(v, ends, 6)
    _sync()
    outer = [c for c in curves_in_box(0, 0, 0, 0, 60, 67)
             if abs(gmsh.model.getBoundingBox(1, c)[4]
                    - gmsh.model.getBoundingBox(1, c)[1]) < 1e-6]
    outs = surfaces_in_box(0, 0, 0, 0, 60, 67)
    v = chamfer(v, outer, [adjacent_surface(c, outs) for c in outer], 3)
    tools = [occ.addCylinder(45, 15, -1, 0, 0, 15, 5),
             occ.addCylinder(45, 45, -1, 0, 0, 15, 5),
             slot_tool(-1, 13, 22, 38, 45, 5)]
    v = cut(v, tools)
    _sync()
    hole = curves_in_box(40, 40, 12, 50, 50, 12)
    tops = surfaces_in_box(12, 0, 12, 70, 60, 12)
    chamfer(v, hole, [adjacent_surface(c, tops) for c in hole], 1.5)
    _sync()


# name -> builder (its docstring describes the part); data set order
PARTS = {
    "sphere": part_sphere,
    "torus": part_torus,
    "box": part_box,
    "cylinder": part_cylinder,
    "cone": part_cone,
    "cut_cone": part_cut_cone,
    "chamfer_box": part_chamfer_box,
    "roof_box": part_roof_box,
    "pyramid_frustum": part_pyramid_frustum,
    "valley_plate": part_valley_plate,
    "pipe_tee": part_pipe_tee,
    "cup": part_cup,
    "screw": part_screw,
    "slotted_plate": part_slotted_plate,
    "pill": part_pill,
    "gear": part_gear,
    "fandisk": part_fandisk,
    "joint": part_joint,
    "bracket": part_bracket,
}


def describe(name):
    doc = PARTS[name].__doc__ or ""
    return " ".join(doc.split())


def build(name):
    """Build part `name` in the current gmsh model; return its volume tag."""
    PARTS[name]()
    _sync()
    return _volume()
