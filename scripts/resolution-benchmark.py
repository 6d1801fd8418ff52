#!/usr/bin/python3
"""Resolution series: the same CAD part meshed at several densities, clean
and noisy, through the threshold, dih+G and the default method.

Each part of scripts/dataset_parts.py is meshed by gmsh (Frontal-Delaunay,
curvature-adapted, as the data set's "fine" variant) at each target edge
count, with its exact B-rep ground truth (scripts/generate_dataset.py); a
copy gets Gaussian noise of --noise % of the largest bounding-box side.
`featurelines evaluate` gives each method's default-operating-point F1 and
AUC.  The default's F1 should not move with the resolution: its features
are defined at scales relative to the part (docs/features.md).

  /usr/bin/python3 scripts/resolution-benchmark.py \\
      [--parts bracket,slotted_plate] [--edges 12000,45000,120000,240000] \\
      [--noise 0.25] [--out build/resolution] [--sweep-values 200] [--markdown FILE]

Prints one row per mesh and method, then the spread (max - min) of each
method's F1 over the densities.  On the noisy copies, "bound F1" is the
F1 an oracle that knows the true curves reaches from the noisy vertex
positions (scripts/localisation-bound.py).  See docs/benchmarks.md.
"""

import argparse
import importlib.util
import json
import os
import platform
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

METHODS = [("thres.", "threshold"), ("dih+G", "dihedral-graphcut"),
           ("default", "svm-graphcut")]


def mesh_worker(job):
    """Child process: mesh one part at one target, write OFF + edges (and
    the noisy copy).  Prints a JSON summary."""
    import gmsh
    import generate_dataset as gd
    variant = "res%d" % job["edges"]
    gd.VARIANTS[variant] = dict(gd.VARIANTS["fine"], target_edges=job["edges"])
    gmsh.initialize(readConfigFiles=False)
    try:
        gd.set_common_options()
        vol, opts, h, zscale, volume = gd.calibrated_mesh(job["part"], variant)
        m = gd.extract(vol, zscale, volume)
    finally:
        gmsh.finalize()
    name = "%s_%d" % (job["part"], job["edges"])
    out = job["out"]
    gd.write_off(os.path.join(out, name + ".off"), m["V"], m["F"])
    header, fe = gd.write_edges(os.path.join(out, name + ".edges"), name,
                                job["part"], variant, opts, h, zscale, m)
    rows = [dict(name=name, noise=0.0, triangles=len(m["F"]),
                 edges=len(m["E"]), feature_edges=int(m["feature"].sum()))]
    if job["noise"] > 0:
        nn = gd.noise_name(name, job["noise"])
        seed = gd.noise_seed(name, job["noise"])
        gd.write_off(os.path.join(out, nn + ".off"),
                     gd.add_noise(m["V"], job["noise"], seed), m["F"])
        gd.write_noisy_edges(os.path.join(out, nn + ".edges"), nn, name,
                             job["noise"], seed, header, fe)
        rows.append(dict(rows[0], name=nn, noise=job["noise"]))
    print(json.dumps(rows))


def evaluate(cli, mesh, method, threads, sweep_values=200):
    """F1, AUC and seconds printed by `featurelines evaluate`."""
    t0 = time.time()
    p = subprocess.run([cli, "evaluate", mesh + ".off", "--truth",
                        mesh + ".edges", "--method", method,
                        "--threads", str(threads),
                        "--sweep-values", str(sweep_values), "--json"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    if p.returncode != 0:
        raise RuntimeError("%s %s: %s" % (mesh, method, p.stderr.strip()))
    j = json.loads(p.stdout)
    # rounded as the text output prints them (NaN for null)
    values = {key: float("nan") if j[name] is None else float("%.6f" % j[name])
              for key, name in (("F1", "f1"), ("AUC", "auc"))}
    values["seconds"] = time.time() - t0
    return values


def load_localisation_bound():
    """scripts/localisation-bound.py as a module (its name has a hyphen)."""
    spec = importlib.util.spec_from_file_location(
        "localisation_bound", os.path.join(HERE, "localisation-bound.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--parts", default="bracket,slotted_plate")
    ap.add_argument("--edges", default="12000,45000,120000,240000",
                    help="target edge counts (comma-separated)")
    ap.add_argument("--noise", type=float, default=0.25)
    ap.add_argument("--out", default=os.path.join(HERE, "..", "build",
                                                  "resolution"))
    ap.add_argument("--cli", default=os.environ.get(
        "FEATURELINES", os.path.join(HERE, "..", "build", "bin",
                                     "featurelines")))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--sweep-values", type=int, default=200,
                    help="values of the graph-cut methods' ROC sweeps (AUC)")
    ap.add_argument("--markdown", help="also write the table to this file")
    ap.add_argument("--mesh-only", action="store_true",
                    help="only make the meshes (kept in --out for later runs)")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.worker:
        mesh_worker(json.loads(a.worker))
        return 0
    if not os.access(a.cli, os.X_OK):
        sys.exit("resolution-benchmark: '%s' not found: build first" % a.cli)
    os.makedirs(a.out, exist_ok=True)
    meshes = []
    for part in a.parts.split(","):
        for edges in [int(x) for x in a.edges.split(",")]:
            name = "%s_%d" % (part, edges)
            summary = os.path.join(a.out, name + ".json")
            if not os.path.exists(summary):
                job = dict(part=part, edges=edges, noise=a.noise, out=a.out)
                p = subprocess.run([sys.executable, os.path.abspath(__file__),
                                    "--worker", json.dumps(job)],
                                   stdout=subprocess.PIPE,
                                   universal_newlines=True)
                if p.returncode != 0:
                    sys.exit("resolution-benchmark: meshing %s failed" % name)
                with open(summary, "w") as f:
                    f.write(p.stdout.strip().splitlines()[-1])
            with open(summary) as f:
                for row in json.load(f):
                    meshes.append(dict(row, part=part))
    if a.mesh_only:
        return 0
    lines = ["| part | noise % | triangles | edges | feature edges | "
             + " | ".join("%s F1" % label for label, _ in METHODS)
             + " | default AUC | default s | bound F1 |",
             "|---|---|---|---|---|" + "---|" * len(METHODS) + "---|---|---|"]
    spread = {}
    localisation = load_localisation_bound()
    for m in meshes:
        path = os.path.join(a.out, m["name"])
        r = {label: evaluate(a.cli, path, method, a.threads, a.sweep_values)
             for label, method in METHODS}
        bound = localisation.bound(path + ".off")["bound_f1"] if m["noise"] > 0 else None
        lines.append("| %s | %g | %d | %d | %d | %s | %.4f | %.1f | %s |" % (
            m["part"], m["noise"], m["triangles"], m["edges"],
            m["feature_edges"],
            " | ".join("%.4f" % r[label]["F1"] for label, _ in METHODS),
            r["default"]["AUC"], r["default"]["seconds"],
            "-" if bound is None else "%.4f" % bound))
        print(lines[-1], flush=True)
        for label, _ in METHODS:
            spread.setdefault((m["part"], m["noise"], label), []).append(
                r[label]["F1"])
        if bound is not None:
            spread.setdefault((m["part"], m["noise"], "bound"), []).append(bound)
    labels = [label for label, _ in METHODS] + ["bound"]
    lines += ["", "| part | noise % | " + " | ".join(
        "%s F1 spread" % label for label in labels) + " |",
        "|---|---|" + "---|" * len(labels)]
    keys = sorted({(p, n) for p, n, _ in spread})
    for part, noise in keys:
        lines.append("| %s | %g | %s |" % (part, noise, " | ".join(
            "%.4f" % (max(spread[(part, noise, label)]) -
                      min(spread[(part, noise, label)]))
            if (part, noise, label) in spread else "-" for label in labels)))
    text = "\n".join(lines)
    print("\n" + text)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write("<!-- generated by scripts/resolution-benchmark.py on %s, "
                    "%s, %d cores -->\n\n" % (time.strftime("%Y-%m-%d"),
                                              platform.processor() or
                                              platform.machine(),
                                              os.cpu_count()))
            f.write(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
