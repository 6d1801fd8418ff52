#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the seed corpus of every fuzz target into OUT/<target>/: the
meshes, ground truths and model of Data/ and hand-made edge cases.

usage: seeds.py OUT
"""
import base64
import math
import os
import shutil
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "..", "Data")

# An octahedron: closed, 6 vertices, 8 triangles, 12 edges.
POINTS = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
TRIS = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]


def off(points, faces, keyword="OFF"):
    lines = [keyword, f"{len(points)} {len(faces)} 0"]
    lines += [" ".join(repr(float(c)) for c in p) for p in points]
    lines += [" ".join(str(v) for v in (len(f),) + tuple(f)) for f in faces]
    return "\n".join(lines) + "\n"


OFF_SEEDS = {
    "octahedron.off": off(POINTS, TRIS),
    "quad.off": "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n",
    "comments.off": "# a comment\nOFF # after the keyword\n\n3 1 0\n0 0 0 # point\n1 0 0\n0 1 0\n3 0 1 2\n",
    "counts-next-line.off": "OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
    "coff.off": "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 1 1 1\n",
    "special-values.off": "OFF\n4 2 0\nnan 0 0\ninf -inf 0\n1e308 -1e308 1e-308\n4.9e-324 0 0\n3 0 1 2\n3 1 2 3\n",
    "huge-counts.off": "OFF\n2000000000 2000000000 0\n0 0 0\n",
    "negative-counts.off": "OFF\n-1 5 0\n",
    "out-of-range.off": "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
    "short-face.off": "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
    "huge-face.off": "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n",
    "truncated.off": "OFF\n3 1 0\n0 0 0\n1 0\n",
    "empty.off": "",
}

EDGES_SEEDS = {
    "octahedron.edges": "# equator\n0 2\n2 1\n1 3\n3 0\n",
    "blank-lines.edges": "\n\n  \t\n# only comments\n0 4 # trailing\n",
    "bad.edges": "0 x\n",
    "negative.edges": "-1 2\n",
    "three-ids.edges": "0 1 2\n",
    "huge-ids.edges": "9223372036854775807 0\n2147483648 2147483649\n",
    "not-an-edge.edges": "0 1\n",
    "crlf.edges": "0 2\r\n2 1\r\n",
}


def small_model():
    """The shipped model cut down to its first two support vectors (one of
    each class): a complete, valid model file of a few kB."""
    with open(os.path.join(DATA, "featurelines-default.model")) as f:
        lines = f.read().splitlines()
    out, svs, in_sv = [], [], False
    for line in lines:
        if in_sv:
            svs.append(line)
            continue
        if line.startswith("support_vectors ="):
            line = "support_vectors = 2"
        elif line.startswith("total_sv"):
            line = "total_sv 2"
        elif line.startswith("nr_sv"):
            line = "nr_sv 1 1"
        out.append(line)
        if line == "SV":
            in_sv = True
    positive = next(s for s in svs if not s.startswith("-"))
    negative = next(s for s in svs if s.startswith("-"))
    return "\n".join(out + [positive, negative]) + "\n"


def stl_ascii(points, tris):
    s = "solid fuzz\n"
    for t in tris:
        s += " facet normal 0 0 0\n  outer loop\n"
        for i in t:
            s += "   vertex %g %g %g\n" % points[i]
        s += "  endloop\n endfacet\n"
    return s + "endsolid fuzz\n"


def stl_binary(points, tris, count=None):
    b = b"fuzz".ljust(80, b"\0") + struct.pack("<I", len(tris) if count is None else count)
    for t in tris:
        b += struct.pack("<3f", 0, 0, 0)
        for i in t:
            b += struct.pack("<3f", *points[i])
        b += b"\0\0"
    return b


def ply(points, tris, binary):
    fmt = "binary_little_endian" if binary else "ascii"
    head = (f"ply\nformat {fmt} 1.0\nelement vertex {len(points)}\nproperty float x\n"
            f"property float y\nproperty float z\nelement face {len(tris)}\n"
            "property list uchar int vertex_indices\nend_header\n").encode()
    if binary:
        body = b"".join(struct.pack("<3f", *p) for p in points)
        body += b"".join(struct.pack("<B3i", 3, *t) for t in tris)
    else:
        body = "".join("%g %g %g\n" % p for p in points).encode()
        body += "".join("3 %d %d %d\n" % t for t in tris).encode()
    return head + body


def legacy_vtk(points, tris, binary):
    head = "# vtk DataFile Version 3.0\nfuzz\n%s\nDATASET POLYDATA\n" % (
        "BINARY" if binary else "ASCII")
    if binary:
        b = (head + "POINTS %d float\n" % len(points)).encode()
        b += b"".join(struct.pack(">3f", *p) for p in points)
        b += ("\nPOLYGONS %d %d\n" % (len(tris), 4 * len(tris))).encode()
        b += b"".join(struct.pack(">4i", 3, *t) for t in tris)
        return b + b"\n"
    s = head + "POINTS %d float\n" % len(points)
    s += "".join("%g %g %g\n" % p for p in points)
    s += "POLYGONS %d %d\n" % (len(tris), 4 * len(tris))
    s += "".join("3 %d %d %d\n" % t for t in tris)
    return s.encode()


def vtp(points, tris, binary):
    def array(name, kind, values, fmt, ncomp=1):
        if binary:
            raw = struct.pack("<%d%s" % (len(values), fmt), *values)
            text = base64.b64encode(struct.pack("<I", len(raw)) + raw).decode()
            form = "binary"
        else:
            text = " ".join(str(v) for v in values)
            form = "ascii"
        comp = ' NumberOfComponents="%d"' % ncomp if ncomp > 1 else ""
        return f'<DataArray type="{kind}" Name="{name}"{comp} format="{form}">{text}</DataArray>\n'
    flat = [c for p in points for c in p]
    conn = [i for t in tris for i in t]
    offs = [3 * (k + 1) for k in range(len(tris))]
    s = ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian"'
         ' header_type="UInt32">\n<PolyData>\n'
         f'<Piece NumberOfPoints="{len(points)}" NumberOfVerts="0" NumberOfLines="0"'
         f' NumberOfStrips="0" NumberOfPolys="{len(tris)}">\n<Points>\n')
    s += array("Points", "Float32", flat, "f", 3)
    s += "</Points>\n<Polys>\n"
    s += array("connectivity", "Int32", conn, "i")
    s += array("offsets", "Int32", offs, "i")
    s += "</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n"
    return s.encode()


def obj(points, tris):
    s = "# fuzz\no octahedron\n" + "".join("v %g %g %g\n" % p for p in points)
    s += "vn 0 0 1\nvt 0 0\n"
    s += "".join("f %d/1/1 %d//1 %d\n" % tuple(i + 1 for i in t) for t in tris)
    return s


def reader_seeds():
    # Byte 0 picks the reader: stl ply vtk vtp obj off (FuzzMeshReaders.cxx).
    seeds = {
        "ascii.stl": (0, stl_ascii(POINTS, TRIS).encode()),
        "binary.stl": (0, stl_binary(POINTS, TRIS)),
        "binary-huge-count.stl": (0, stl_binary(POINTS, TRIS[:1], count=2000000000)),
        "ascii.ply": (1, ply(POINTS, TRIS, False)),
        "binary.ply": (1, ply(POINTS, TRIS, True)),
        "huge-count.ply": (1, ply(POINTS, TRIS, False).replace(b"vertex 6", b"vertex 2000000000")),
        "ascii.vtk": (2, legacy_vtk(POINTS, TRIS, False)),
        "binary.vtk": (2, legacy_vtk(POINTS, TRIS, True)),
        "huge-count.vtk": (2, legacy_vtk(POINTS, TRIS, False).replace(b"POINTS 6", b"POINTS 2000000000")),
        "ascii.vtp": (3, vtp(POINTS, TRIS, False)),
        "binary.vtp": (3, vtp(POINTS, TRIS, True)),
        "huge-count.vtp": (3, vtp(POINTS, TRIS, False).replace(b'NumberOfPoints="6"', b'NumberOfPoints="2000000000"')),
        "octahedron.obj": (4, obj(POINTS, TRIS).encode()),
        "negative-ids.obj": (4, b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"),
        "octahedron.off": (5, off(POINTS, TRIS).encode()),
        "huge-counts.off": (5, b"OFF\n2000000000 2000000000 0\n0 0 0\n"),
    }
    return {name: bytes([k]) + body for name, (k, body) in seeds.items()}


def pipeline_seeds():
    # FuzzPipeline.cxx: options byte, point count byte, coordinate selectors
    # (16 + 4 (v + 10) encodes a small value v), then triangle id triples.
    def coord(v):
        return bytes([16 + int(round(4 * (v + 10)))])

    def mesh(options, points, tris, selectors=None):
        b = bytes([options, len(points) - 1])
        for k, p in enumerate(points):
            b += selectors[k] if selectors and k in selectors else b"".join(coord(c) for c in p)
        return b + b"".join(bytes(t) for t in tris)

    cube = [(x, y, z) for x in (0, 2) for y in (0, 2) for z in (0, 2)]
    cube_tris = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1),
                 (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    seeds = {}
    for method in range(8):
        seeds[f"octahedron-{method}"] = mesh(method, POINTS, TRIS)
        seeds[f"cube-{method}"] = mesh(method, cube, cube_tris)
    seeds["nan"] = mesh(4, POINTS, TRIS, {0: bytes([7, 0, 0])})
    seeds["huge"] = mesh(4, POINTS, TRIS, {0: bytes([3, 4, 3]), 1: bytes([14, 14, 14])})
    seeds["tiny"] = mesh(4, POINTS, TRIS, {k: bytes([6, 5, 6]) for k in range(6)})
    seeds["repeated-points"] = mesh(4, POINTS, TRIS, {1: bytes([12, 12, 12]), 2: bytes([13, 13, 13])})
    seeds["repeated-ids"] = mesh(4, POINTS, [(0, 0, 1), (1, 2, 2)] + TRIS)
    seeds["out-of-range"] = mesh(4, POINTS, TRIS + [(0, 6, 255), (254, 1, 2)])
    seeds["duplicate-triangles"] = mesh(4, POINTS, TRIS + TRIS[:3] + [(4, 2, 0)])
    seeds["non-manifold"] = mesh(4, POINTS + [(0, 0, 2)], TRIS + [(0, 2, 6), (2, 0, 6)])
    seeds["flat"] = mesh(4, [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)], [(0, 1, 2), (1, 3, 2)])
    seeds["degenerate"] = mesh(4, [(0, 0, 0), (1, 0, 0), (2, 0, 0), (0, 1, 0)], [(0, 1, 2), (0, 2, 3)])
    raw = struct.pack("<d", math.pi * 1e200)
    seeds["raw-doubles"] = mesh(4, POINTS, TRIS, {0: b"\x0f" + raw + b"\x0f" + raw + b"\x00"})
    return seeds


def write(folder, name, content):
    os.makedirs(folder, exist_ok=True)
    mode = "wb" if isinstance(content, bytes) else "w"
    with open(os.path.join(folder, name), mode) as f:
        f.write(content)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    for name, text in OFF_SEEDS.items():
        write(os.path.join(out, "FuzzOFFReader"), name, text)
    for name, text in EDGES_SEEDS.items():
        write(os.path.join(out, "FuzzEdgesReader"), name, text)
    model = small_model()
    write(os.path.join(out, "FuzzSvmModel"), "two-support-vectors.model", model)
    # Support-vector counts far beyond the file, and counts whose sum overflows.
    write(os.path.join(out, "FuzzSvmModel"), "huge-counts.model",
          model.replace("total_sv 2\n", "total_sv 2000000000\n")
          .replace("nr_sv 1 1\n", "nr_sv 1 1999999999\n")
          .replace("support_vectors = 2\n", "support_vectors = 2000000000\n"))
    write(os.path.join(out, "FuzzSvmModel"), "overflowing-counts.model",
          model.replace("nr_sv 1 1\n", "nr_sv 9223372036854775807 9223372036854775807\n"))
    for name, body in reader_seeds().items():
        write(os.path.join(out, "FuzzMeshReaders"), name, body)
    for name, body in pipeline_seeds().items():
        write(os.path.join(out, "FuzzPipeline"), name, body)
    # Data/: every mesh, ground truth and the shipped model.
    for name in sorted(os.listdir(DATA)):
        src = os.path.join(DATA, name)
        if name.endswith(".off"):
            shutil.copy(src, os.path.join(out, "FuzzOFFReader", name))
            with open(src, "rb") as f:
                write(os.path.join(out, "FuzzMeshReaders"), name, b"\x05" + f.read())
        elif name.endswith(".edges"):
            shutil.copy(src, os.path.join(out, "FuzzEdgesReader", name))
        elif name.endswith(".model"):
            shutil.copy(src, os.path.join(out, "FuzzSvmModel", name))


if __name__ == "__main__":
    main()
