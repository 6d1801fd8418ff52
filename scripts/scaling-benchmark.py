#!/usr/bin/python3
"""Cost of the whole default method against the resolution of one CAD part.

The part (scripts/dataset_parts.py) is meshed by gmsh at each target edge
count, as scripts/resolution-benchmark.py does (the meshes are shared with
it, in --out), and `featurelines detect --timings` runs the default method
(or --method) on each, clean or with --noise % of vertex noise.  Prints one
row per mesh: triangles, the wall and CPU seconds of each step (read, edge
features and their groups, SVM, graph cut, write), the peak memory, and the
growth exponent of the total wall time between consecutive sizes
(log(t2 / t1) / log(n2 / n1), 1 for linear cost).

  /usr/bin/python3 scripts/scaling-benchmark.py [--part bracket] \\
      [--edges 96000,380000,1500000] [--noise 0] [--threads 2] \\
      [--exact-features] [--markdown FILE]

See docs/benchmarks.md ("Scaling with the resolution").
"""

import argparse
import math
import os
import platform
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))

STEPS = ["read", "edge features", "first four", "tangent plane", "curvature",
         "saliency", "SVM", "graph cut", "write", "total"]


def mesh(part, edges, noise, out):
    """Path (without .off) of the part meshed at edges, made if missing."""
    name = "%s_%d" % (part, edges)
    if not os.path.exists(os.path.join(out, name + ".json")):
        subprocess.run([sys.executable, os.path.join(HERE, "resolution-benchmark.py"),
                        "--parts", part, "--edges", str(edges), "--noise",
                        str(noise if noise > 0 else 0.25), "--out", out, "--mesh-only"],
                       check=True)
    if noise > 0:
        name += "_noise%g" % noise
    return os.path.join(out, name)


def detect(cli, path, method, threads, exact):
    """{step: (wall, cpu)}, the peak RSS in MB and the triangle count."""
    # The output is written (the write step is part of the cost), then removed.
    out = path + ".scaling.vtp"
    cmd = [cli, "detect", path + ".off", "-o", out, "--method", method,
           "--threads", str(threads), "--timings"]
    if exact:
        cmd.append("--exact-features")
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    if p.returncode != 0:
        raise RuntimeError("%s: %s" % (path, p.stderr.strip()))
    os.remove(out)
    steps, peak = {}, None
    for line in p.stdout.splitlines():
        m = re.match(r"^\s*([a-zA-Z][a-zA-Z ]*?)\s+([0-9.]+)(?:\s+([0-9.]+))?\s*$", line)
        if m and m.group(1) in STEPS:
            steps[m.group(1)] = (float(m.group(2)),
                                 float(m.group(3)) if m.group(3) else None)
        m = re.match(r"^peak RSS ([0-9.]+) MB", line)
        if m:
            peak = float(m.group(1))
    with open(path + ".off") as f:
        f.readline()
        triangles = int(f.readline().split()[1])
    return steps, peak, triangles


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--part", default="bracket")
    ap.add_argument("--edges", default="96000,380000,1500000",
                    help="target edge counts (comma-separated)")
    ap.add_argument("--noise", type=float, default=0.0)
    ap.add_argument("--method", default="svm-graphcut")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--exact-features", action="store_true")
    ap.add_argument("--out", default=os.path.join(HERE, "..", "build", "resolution"))
    ap.add_argument("--cli", default=os.environ.get(
        "FEATURELINES", os.path.join(HERE, "..", "build", "bin", "featurelines")))
    ap.add_argument("--markdown", help="also write the table to this file")
    a = ap.parse_args(argv)
    if not os.access(a.cli, os.X_OK):
        sys.exit("scaling-benchmark: '%s' not found: build first" % a.cli)
    os.makedirs(a.out, exist_ok=True)
    header = ("| triangles | " + " | ".join(
        "%s wall / CPU s" % s if s in ("edge features", "SVM", "graph cut", "total", "read",
                                       "write") else "%s wall s" % s for s in STEPS)
        + " | peak MB | growth |")
    lines = [header, "|" + "---|" * (len(STEPS) + 3)]
    print(header)
    previous = None
    for edges in [int(x) for x in a.edges.split(",")]:
        path = mesh(a.part, edges, a.noise, a.out)
        steps, peak, triangles = detect(a.cli, path, a.method, a.threads, a.exact_features)
        cells = []
        for s in STEPS:
            wall, cpu = steps.get(s, (None, None))
            if wall is None:
                cells.append("")
            elif cpu is None:
                cells.append("%.2f" % wall)
            else:
                cells.append("%.2f / %.2f" % (wall, cpu))
        growth = ""
        total = steps["total"][0]
        if previous:
            growth = "%.2f" % (math.log(total / previous[1]) / math.log(triangles / previous[0]))
        previous = (triangles, total)
        row = "| %d | %s | %.0f | %s |" % (triangles, " | ".join(cells), peak, growth)
        lines.append(row)
        print(row, flush=True)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write("<!-- generated by scripts/scaling-benchmark.py on %s, %s, %d threads -->\n"
                    % (time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), platform.node(),
                       a.threads))
            f.write("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
