#!/usr/bin/python3
"""Evaluation of three methods on labelled meshes that nothing was fitted to.

  /usr/bin/python3 scripts/evaluate.py --data build/realcad [--data build/dataset]
      [--cli build/bin/featurelines] [--model Data/featurelines-default.model]
      [--jobs 1] [--threads 1] [--subset] [--markdown docs/results-real-cad.md] [--csv FILE]

For every mesh of every --data directory (NAME.off with NAME.edges; the
directory's manifest.tsv when there is one, as written by
scripts/cad_models.py and scripts/generate_dataset.py) runs
`featurelines evaluate` with

  thres.   --method threshold (dihedral angle >= 30 degrees)
  dih+G    --method dihedral-graphcut (defaults; theta_true swept for the ROC)
  default  --method svm-graphcut with --model (default: the shipped model) and
           --sweep extended (the bias swept for the ROC, as in docs/results.md)

and reports, per mesh and per noise level (clean, 0.1, 0.25, 0.5 %), the
full ROC AUC, the AUC over FPR in [0, 0.01] divided by 0.01 and the F1 at
the method's default operating point, the per-level means over the meshes
with feature edges (meshes without any, such as the smooth sphere and torus,
are listed but left out of the means and counts, as in docs/results.md), and
two counts: clean meshes where the default method's F1 is more than 0.01
below the threshold's, noisy meshes where it is above dih+G's. Writes a
Markdown report (--markdown) and a CSV of every row (--csv, default the
report's name with .csv). Nothing is trained or tuned here: the CLI and the
model are used as given. See docs/evaluation.md.
"""

import argparse
import concurrent.futures
import csv
import datetime
import hashlib
import importlib.util
import json
import math
import os
import platform
import re
import shlex
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# The Table 2 command's `featurelines evaluate` runner and output parser
# (one definition of how the numbers are read).
_spec = importlib.util.spec_from_file_location(
    "reproduce_table2", os.path.join(HERE, "reproduce-table2.py"))
table2 = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(table2)

# (label, CSV key, --method, extra options; None: the model's options)
METHODS = [
    ("thres.", "threshold", "threshold", []),
    ("dih+G", "dihedral_graphcut", "dihedral-graphcut", []),
    ("default", "default", "svm-graphcut", None),
]
LEVELS = [0.0, 0.1, 0.25, 0.5]
F1_MARGIN = 0.01  # clean meshes: default F1 < threshold F1 - F1_MARGIN
SUBSET_PARTS = 2  # --subset: the first parts with feature edges of each directory
NOISE_RE = re.compile(r"_noise([0-9.]+)$")


def rel(path):
    """A path as the report shows it: relative to the repository when it
    is inside it."""
    p = os.path.abspath(path)
    r = os.path.relpath(p, ROOT)
    return p if r.startswith("..") else r


def sha1_of(path):
    h = hashlib.sha1()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def count_pairs(path):
    with open(path) as f:
        return sum(1 for line in f if line.strip() and not line.startswith("#"))


def count_edges(path):
    """Unique undirected edges of the faces of an ASCII OFF file."""
    with open(path) as f:
        tok = f.read().split()
    nv, nf = int(tok[1]), int(tok[2])
    k = 4 + 3 * nv
    edges = set()
    for _ in range(nf):
        n = int(tok[k])
        ids = [int(x) for x in tok[k + 1:k + 1 + n]]
        k += 1 + n
        for i in range(n):
            a, b = ids[i], ids[(i + 1) % n]
            edges.add((min(a, b), max(a, b)))
    return len(edges)


def meshes_of(directory):
    """Rows (name, part, variant, noise, edges, feature_edges, off, truth)
    of a data directory: its manifest.tsv, or every NAME.off with a
    NAME.edges beside it (noise from a _noiseS suffix)."""
    manifest = os.path.join(directory, "manifest.tsv")
    rows = []
    if os.path.isfile(manifest):
        with open(manifest) as f:
            head = f.readline().rstrip("\n").split("\t")
            for line in f:
                if line.strip():
                    r = dict(zip(head, line.rstrip("\n").split("\t")))
                    rows.append(dict(name=r["name"], part=r.get("part", r["name"]),
                                     variant=r.get("variant", "-"),
                                     noise=float(r.get("noise_pct", 0)),
                                     edges=int(r["edges"]) if "edges" in r else None,
                                     feature_edges=int(r["feature_edges"])
                                     if "feature_edges" in r else None))
    else:
        for f in sorted(os.listdir(directory)):
            if f.endswith(".off") and os.path.isfile(os.path.join(directory, f[:-4] + ".edges")):
                name = f[:-4]
                m = NOISE_RE.search(name)
                rows.append(dict(name=name, part=NOISE_RE.sub("", name), variant="-",
                                 noise=float(m.group(1)) if m else 0.0, edges=None,
                                 feature_edges=None))
    for r in rows:
        r["off"] = os.path.join(directory, r["name"] + ".off")
        r["truth"] = os.path.join(directory, r["name"] + ".edges")
        for p in (r["off"], r["truth"]):
            if not os.path.isfile(p):
                raise RuntimeError("%s: listed in the manifest but missing" % p)
        if r["feature_edges"] is None:
            r["feature_edges"] = count_pairs(r["truth"])
        if r["edges"] is None:
            r["edges"] = count_edges(r["off"])
    return rows


def level_of(noise):
    for level in LEVELS:
        if abs(noise - level) < 1e-9:
            return level
    return None


def run_key(a, r, cli_sha1, model_sha1):
    """What a mesh's result depends on: the CLI, the model, the options and
    the two input files (a result stored under another key is not reused)."""
    files = [(os.path.getsize(p), os.path.getmtime(p)) for p in (r["off"], r["truth"])]
    return dict(cli_sha1=cli_sha1, model_sha1=model_sha1, sweep=a.sweep,
                exact_features=a.exact_features,
                sweep_values=a.sweep_values, max_fpr=a.max_fpr, files=files)


def evaluate_mesh(a, r, work, key):
    """The three methods on mesh r. Every result is stored in
    WORK/results/DATASET/NAME.json; with --resume a stored result of the
    same key is reused (a stopped run continues where it was)."""
    stored = os.path.join(work, "results", r["dataset"], r["name"] + ".json")
    if a.resume and os.path.isfile(stored):
        with open(stored) as f:
            old = json.load(f)
        if old.get("key") == json.loads(json.dumps(key)):
            return dict(r, methods=old["methods"], reused=True)
    out = dict(r, methods={}, reused=False)
    for label, name, method, extra in METHODS:
        if extra is None:
            extra = ["--model", a.model, "--sweep", a.sweep]
            if a.exact_features:
                extra.append("--exact-features")
        curve = os.path.join(work, "curves", "%s.%s.%s.csv" % (r["dataset"], r["name"], name))
        m = table2.evaluate(a.cli, r["off"], r["truth"], method, extra, curve, a.threads,
                            a.sweep_values, a.max_fpr)
        out["methods"][label] = m
    os.makedirs(os.path.dirname(stored), exist_ok=True)
    with open(stored + ".tmp", "w") as f:
        json.dump(dict(key=key, methods=out["methods"]), f)
    os.replace(stored + ".tmp", stored)
    return out


def mean(values):
    values = list(values)
    return sum(values) / len(values) if values else float("nan")


def summarize(results):
    """Per-level means over the meshes with feature edges, and the two
    counts, for one group of results."""
    scored = [r for r in results if r["feature_edges"] > 0]
    s = dict(meshes=len(results), scored=len(scored), edges=sum(r["edges"] for r in results),
             feature_edges=sum(r["feature_edges"] for r in results), means={})
    for label, _, _, _ in METHODS:
        s["means"][label] = {k: mean(r["methods"][label][k] for r in scored)
                             for k in ("auc", "pauc", "precision", "recall", "f1")}
    s["default_below_threshold"] = sorted(
        r["name"] for r in scored
        if r["methods"]["default"]["f1"] < r["methods"]["thres."]["f1"] - F1_MARGIN)
    s["default_above_dihg"] = sorted(
        r["name"] for r in scored
        if r["methods"]["default"]["f1"] > r["methods"]["dih+G"]["f1"])
    return s


def cell(m):
    return "%.4f / %.4f / %.3f" % (m["auc"], m["pauc"], m["f1"])


def level_title(level):
    return "clean" if level == 0 else "noise %g %%" % level


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def git_commit():
    try:
        head = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short=12", "HEAD"],
                              capture_output=True, text=True).stdout.strip()
        return head or "unknown"
    except OSError:
        return "unknown"


def model_info(path):
    keys = ("feature_count", "C", "gamma", "calibrated_bias", "training_meshes", "cv_auc")
    values = {}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.startswith("["):
                break
            if "=" in line and not line.startswith("#"):
                k, v = [x.strip() for x in line.split("=", 1)]
                if k in keys:
                    values[k] = v
    return ", ".join("%s %s" % (k, values[k]) for k in keys if k in values)


def markdown(info, groups):
    L = ["<!-- written by scripts/evaluate.py; do not edit by hand -->",
         "# %s" % info["title"], "",
         "How the meshes are made, the methods, and how to rerun this: "
         "[evaluation.md](evaluation.md#evaluation-on-real-cad-models).", "",
         "## Run", "",
         "- date: %s" % info["date"],
         "- machine: %s, %d cores (%s)" % (info["cpu"], info["cores"], info["system"]),
         "- CLI: `%s` (sha1 %s), repository commit %s" % (info["cli"], info["cli_sha1"],
                                                          info["commit"]),
         "- model of the default method: `%s` (sha1 %s; %s)" % (info["model"],
                                                               info["model_sha1"],
                                                               info["model_info"]),
         "- command: `%s`" % info["command"]] + (
             ["- run: %s" % info["label"]] if info.get("label") else []) + [
         "- methods, each with the CLI's defaults: thres. = `--method threshold` (%s); "
         "dih+G = `--method dihedral-graphcut` (%s; ROC by sweeping theta_true); default = "
         "`--method svm-graphcut` with the model above (%s; ROC by sweeping the bias, "
         "`--sweep %s`); %d swept values" % (
             table2.DEFAULTS["thres."], table2.DEFAULTS["dih+G"], table2.DEFAULTS["SVM+G"],
             info["sweep"], info["sweep_values"]),
         "- %d meshes, %d CLI runs, %.0f s wall clock%s (method + ROC time the CLI reports: %s)"
         % (info["meshes"], info["runs"], info["seconds"],
            " (%d meshes' results stored by an earlier run of the same CLI, model and options, "
            "--resume)" % info["reused"] if info["reused"] else "", ", ".join(
                "%s %.0f s" % (k, v) for k, v in info["method_seconds"].items())),
         "",
         "Each cell: full ROC AUC / AUC over FPR in [0, %g] divided by %g / F1 at the "
         "method's default operating point. Means over the meshes with feature edges; "
         "meshes without any (smooth controls) are listed with \"-\" and left out of the "
         "means and counts." % (info["max_fpr"], info["max_fpr"])]
    for g in groups:
        L += ["", "## %s: %s" % (g["label"], g["path"]), ""]
        L.append("| level | meshes | edges | feature edges | thres. | dih+G | default | "
                 "default F1 < thres. F1 - %g | default F1 > dih+G F1 |" % F1_MARGIN)
        L.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
        for level, s in g["levels"]:
            L.append("| %s | %d | %d | %d | %s | %s | %s | %d | %d |" % (
                level_title(level), s["scored"], s["edges"], s["feature_edges"],
                cell(s["means"]["thres."]), cell(s["means"]["dih+G"]),
                cell(s["means"]["default"]), len(s["default_below_threshold"]),
                len(s["default_above_dihg"])))
        clean = [s for level, s in g["levels"] if level == 0]
        noisy = [s for level, s in g["levels"] if level > 0]
        L.append("")
        if clean:
            c = clean[0]
            L.append("- clean meshes where the default method's F1 is more than %g below the "
                     "threshold's: **%d of %d**%s" % (
                         F1_MARGIN, len(c["default_below_threshold"]), c["scored"],
                         " (" + ", ".join(c["default_below_threshold"]) + ")"
                         if c["default_below_threshold"] else ""))
        if noisy:
            L.append("- noisy meshes where the default method's F1 is above dih+G's: "
                     "**%d of %d**" % (sum(len(s["default_above_dihg"]) for s in noisy),
                                       sum(s["scored"] for s in noisy)))
        if len({v for v, _, _ in g["variants"]}) > 1:
            L += ["", "By mesher setting (means over the meshes with feature edges):", ""]
            L.append("| setting | level | meshes | thres. | dih+G | default | "
                     "default F1 < thres. F1 - %g | default F1 > dih+G F1 |" % F1_MARGIN)
            L.append("|---|---|---:|---:|---:|---:|---:|---:|")
            for variant, level, s in g["variants"]:
                L.append("| %s | %s | %d | %s | %s | %s | %d | %d |" % (
                    variant, level_title(level), s["scored"], cell(s["means"]["thres."]),
                    cell(s["means"]["dih+G"]), cell(s["means"]["default"]),
                    len(s["default_below_threshold"]), len(s["default_above_dihg"])))
        for level, _ in g["levels"]:
            at = [r for r in g["results"] if r["level"] == level]
            L += ["", "### %s, %s" % (g["label"], level_title(level)), ""]
            L.append("| mesh | edges | feature edges | thres. | dih+G | default |")
            L.append("|---|---:|---:|---:|---:|---:|")
            for r in at:
                if r["feature_edges"] > 0:
                    cells = [cell(r["methods"][k]) for k, _, _, _ in METHODS]
                else:
                    cells = ["- / - / %.3f" % r["methods"][k]["f1"] for k, _, _, _ in METHODS]
                L.append("| %s | %d | %d | %s |" % (r["name"], r["edges"], r["feature_edges"],
                                                   " | ".join(cells)))
    L.append("")
    return "\n".join(L)


CSV_FIELDS = ["precision", "recall", "f1", "auc", "pauc", "method_seconds", "roc_seconds"]


def write_csv(path, results):
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["dataset", "name", "part", "variant", "noise_pct", "edges", "feature_edges"]
                   + ["%s_%s" % (key, field) for _, key, _, _ in METHODS for field in CSV_FIELDS])
        for r in results:
            w.writerow([r["dataset"], r["name"], r["part"], r["variant"], "%g" % r["noise"],
                        r["edges"], r["feature_edges"]] +
                       ["" if field in ("auc", "pauc") and not r["feature_edges"] else
                        "%.6f" % r["methods"][label][field] if "seconds" not in field else
                        "%.3f" % r["methods"][label][field]
                        for label, _, _, _ in METHODS for field in CSV_FIELDS])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--data", action="append", metavar="DIR",
                    help="a data directory (repeatable; default build/realcad)")
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "bin", "featurelines"))
    ap.add_argument("--model", default=os.path.join(ROOT, "Data", "featurelines-default.model"),
                    help="model of the default method (default: the shipped one)")
    ap.add_argument("--jobs", type=int, default=1, help="meshes evaluated at once")
    ap.add_argument("--threads", type=int, default=1, help="threads of each CLI run")
    ap.add_argument("--subset", action="store_true",
                    help="quick run: the first %d parts with feature edges of each "
                    "directory, one mesher setting, 40 swept values" % SUBSET_PARTS)
    ap.add_argument("--parts", help="comma-separated parts (manifest column) to keep")
    ap.add_argument("--variants", help="comma-separated mesher settings to keep")
    ap.add_argument("--noise", default=",".join("%g" % n for n in LEVELS[1:]),
                    help="noise levels besides clean (default %(default)s; 'none')")
    ap.add_argument("--sweep", default="extended", choices=["paper", "extended"],
                    help="bias sweep of the default method's ROC (default extended)")
    ap.add_argument("--sweep-values", type=int, default=200)
    ap.add_argument("--exact-features", action="store_true",
                    help="the default method without its approximate neighbourhoods (the "
                         "reference they are measured against)")
    ap.add_argument("--max-fpr", type=float, default=0.01)
    ap.add_argument("--markdown", default=os.path.join(ROOT, "docs", "results-real-cad.md"))
    ap.add_argument("--csv", help="CSV of every row (default: --markdown with .csv)")
    ap.add_argument("--work", help="ROC curves and per-mesh results (default build/evaluate)")
    ap.add_argument("--resume", action="store_true",
                    help="reuse the per-mesh results of an earlier run with the same CLI, "
                    "model, options and files (WORK/results)")
    ap.add_argument("--title", default="Evaluation on real CAD models")
    ap.add_argument("--label", default="", help="a line saying what this run is, for the report")
    a = ap.parse_args(argv)
    command = "/usr/bin/python3 scripts/evaluate.py " + " ".join(
        shlex.quote(rel(x) if os.path.exists(x) and os.path.isabs(x) else x)
        for x in (argv if argv is not None else sys.argv[1:]))
    data = a.data or [os.path.join(ROOT, "build", "realcad")]
    for p in (a.cli, a.model):
        if not os.path.isfile(p):
            ap.error("no such file: %s" % p)
    if a.subset:
        a.sweep_values = min(a.sweep_values, 40)
    levels = [0.0] + ([] if a.noise == "none" else [float(x) for x in a.noise.split(",")])
    for level in levels:
        if level_of(level) is None:
            ap.error("noise level %g is not one of %s" % (level, LEVELS))
    work = a.work or os.path.join(ROOT, "build", "evaluate")
    os.makedirs(os.path.join(work, "curves"), exist_ok=True)
    cli_sha1, model_sha1 = sha1_of(a.cli), sha1_of(a.model)
    csv_path = a.csv or os.path.splitext(a.markdown)[0] + ".csv"

    rows, labels = [], []
    for d in data:
        if not os.path.isdir(d):
            ap.error("no data directory %s" % d)
        label = os.path.basename(os.path.normpath(d))
        if label in labels:
            label = rel(d).replace(os.sep, "_")
        labels.append(label)
        at = meshes_of(d)
        for r in at:
            r["dataset"], r["level"] = label, level_of(r["noise"])
        at = [r for r in at if r["level"] in levels]
        if a.parts:
            at = [r for r in at if r["part"] in a.parts.split(",")]
        if a.variants:
            at = [r for r in at if r["variant"] in a.variants.split(",")]
        if a.subset:
            parts = sorted({r["part"] for r in at if r["feature_edges"] > 0})[:SUBSET_PARTS]
            variants = sorted({r["variant"] for r in at if r["part"] in parts})[:1]
            at = [r for r in at if r["part"] in parts and r["variant"] in variants]
        if not at:
            ap.error("%s: no mesh selected" % d)
        rows += at
    rows.sort(key=lambda r: (labels.index(r["dataset"]), r["level"], r["part"], r["variant"],
                             r["name"]))

    t0 = time.time()
    done = [0]

    lock = threading.Lock()

    def one(r):
        res = evaluate_mesh(a, r, work, run_key(a, r, cli_sha1, model_sha1))
        with lock:  # one whole line at a time
            done[0] += 1
            sys.stdout.write("[%d/%d] %-60s %s%s\n" % (
                done[0], len(rows), r["dataset"] + "/" + r["name"], "  ".join(
                    "%s %s" % (k, cell(m)) for k, m in res["methods"].items()),
                " (stored)" if res["reused"] else ""))
            sys.stdout.flush()
        return res

    with concurrent.futures.ThreadPoolExecutor(max(1, a.jobs)) as pool:
        results = list(pool.map(one, rows))
    seconds = time.time() - t0

    groups = []
    for label, d in zip(labels, data):
        at = [r for r in results if r["dataset"] == label]
        g = dict(label=label, path=rel(d), results=at, levels=[], variants=[])
        for level in levels:
            sel = [r for r in at if r["level"] == level]
            if sel:
                g["levels"].append((level, summarize(sel)))
        variants = sorted({r["variant"] for r in at})
        for v in variants:
            for level in levels:
                sel = [r for r in at if r["level"] == level and r["variant"] == v]
                if sel:
                    g["variants"].append((v, level, summarize(sel)))
        groups.append(g)

    method_seconds = {label: sum(r["methods"][label]["method_seconds"] +
                                 r["methods"][label]["roc_seconds"] for r in results)
                      for label, _, _, _ in METHODS}
    info = dict(title=a.title,
                date=datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"),
                cpu=cpu_model(), cores=os.cpu_count() or 0,
                system="%s %s" % (platform.system(), platform.machine()),
                cli=rel(a.cli), cli_sha1=cli_sha1[:12], commit=git_commit(),
                model=rel(a.model), model_sha1=model_sha1, model_info=model_info(a.model),
                reused=sum(r["reused"] for r in results),
                command=command, label=a.label, sweep=a.sweep, sweep_values=a.sweep_values,
                max_fpr=a.max_fpr, meshes=len(results), runs=len(results) * len(METHODS),
                seconds=seconds, method_seconds=method_seconds)
    os.makedirs(os.path.dirname(os.path.abspath(a.markdown)), exist_ok=True)
    text = markdown(info, groups)
    with open(a.markdown, "w") as f:
        f.write(text)
    write_csv(csv_path, results)

    print()
    for g in groups:
        print("%s (%s): means over the meshes with feature edges, AUC / AUC[0,%g] / F1"
              % (g["label"], g["path"], a.max_fpr))
        for level, s in g["levels"]:
            print("  %-12s %3d meshes  %s  default F1 < thres. F1 - %g: %d  "
                  "default F1 > dih+G F1: %d" % (
                      level_title(level), s["scored"], "  ".join(
                          "%s %s" % (k, cell(s["means"][k])) for k, _, _, _ in METHODS),
                      F1_MARGIN, len(s["default_below_threshold"]),
                      len(s["default_above_dihg"])))
    print("%d meshes, %.0f s; wrote %s and %s" % (len(results), seconds, rel(a.markdown),
                                                  rel(csv_path)))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except RuntimeError as e:
        sys.exit("evaluate.py: %s" % e)
