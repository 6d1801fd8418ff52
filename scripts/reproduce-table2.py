#!/usr/bin/python3
"""The paper's Table 2 reproduced (docs/results.md, docs/results.csv): thres., Hys., dih+G and SVM+G.

  /usr/bin/python3 scripts/reproduce-table2.py [--dataset DIR] [--subset]
      [--parts a,b] [--variants coarse] [--out-dir docs] [--cli build/bin/featurelines]

Without --dataset the data set is regenerated (scripts/generate_dataset.py)
into WORK/dataset. The SVM is trained with whole parts left out, the folds of
scripts/leave-one-part-out.py: for each part with feature edges, one model on
every mesh of every other selected part (clean and noisy), and that part's
meshes are evaluated with it only, so no model sees the part it is tested on.
Every mesh is evaluated with `featurelines evaluate` for the four methods: the
threshold and hysteresis ROC from the dihedral angle, the graph-cut ROC by the
paper's sweeps (theta_true over [0, pi], SVM bias over [-2, 1], 200 values,
the cut re-solved at each). Writes WORK/results.json, OUT_DIR/results.csv
(one row per mesh: edges, feature edges, AUC over FPR in [0, 0.01] normalised
and full AUC, precision, recall and F1 at each method's default operating
point, time of each stage), a one-page Markdown summary OUT_DIR/results.md
(run, command, means per noise level, the claims checked) and one ROC plot
per noise level (matplotlib PNG).
--subset is a quick run: two parts, coarse meshes, a one-point training grid.
"""

import argparse
import concurrent.futures
import csv
import datetime
import importlib.util
import json
import math
import os
import platform
import re
import shlex
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# The leave-one-part-out helper's manifest reader (one definition of the folds' input).
_spec = importlib.util.spec_from_file_location("lopo", os.path.join(HERE, "leave-one-part-out.py"))
lopo = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(lopo)

METHODS = [
    ("thres.", "threshold", []),
    ("Hys.", "hysteresis", []),
    ("dih+G", "dihedral-graphcut", []),
    ("SVM+G", "svm-graphcut", None),  # model and --sweep extended added per fold
]
DEFAULTS = {
    "thres.": "dihedral angle >= 30 deg",
    "Hys.": "seeds >= 40 deg, grown >= 20 deg",
    "dih+G": "theta_true 65 deg, mu 2, beta 1e-3, lambda 15, sigma 10",
    "SVM+G": "bias 0, mu 0.1, beta 0, lambda 15, sigma 10",
}
SUBSET_PARTS = "box,cut_cone"


def run(cmd):
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        tail = (out.stderr.strip() or out.stdout.strip()).splitlines()[-1:]
        raise RuntimeError("%s: %s" % (" ".join(cmd), tail))
    return out.stdout


def number(pattern, text):
    m = re.search(pattern, text, re.M)
    if not m:
        raise RuntimeError("no '%s' in the output:\n%s" % (pattern, text))
    return float(m.group(1))


def evaluate(cli, off, truth, method, extra, curve, threads, sweep_values, max_fpr):
    cmd = [cli, "evaluate", off, "--truth", truth, "--method", method, "--threads", str(threads),
           "--max-fpr", repr(max_fpr), "--curve", curve, "--sweep-values", str(sweep_values)]
    text = run(cmd + extra)
    r = dict(auc=number(r"^AUC\s+(\S+)", text),
             pauc=number(r"^AUC\[0,[^\]]*\]\s+(\S+)", text),
             precision=number(r"^precision\s+(\S+)", text),
             recall=number(r"^recall\s+(\S+)", text),
             f1=number(r"^F1\s+(\S+)", text),
             method_seconds=number(r"^seconds\s+method (\S+),", text),
             roc_seconds=number(r"^seconds\s+method \S+, ROC (\S+)", text))
    if method.endswith("graphcut"):
        r["score_auc"] = number(r"^score AUC\s+(\S+)", text)
    m = re.search(r"^sweep\s+\S+ (\S+)\.\.(\S+), (\d+) values", text, re.M)
    if m:
        r["sweep_first"], r["sweep_last"] = float(m.group(1)), float(m.group(2))
        r["sweep_count"] = int(m.group(3))
    if re.search(r"^paper AUC\s", text, re.M):
        r["paper_auc"] = number(r"^paper AUC\s+(\S+)", text)
        r["paper_pauc"] = number(r"^paper AUC\[0,[^\]]*\]\s+(\S+)", text)
    return r


def read_curve(path):
    fpr, tpr = [], []
    with open(path) as f:
        next(f)
        for line in f:
            a, b, _ = line.strip().split(",")
            fpr.append(float(a))
            tpr.append(float(b))
    return fpr, tpr


def interp(fpr, tpr, x):
    """TPR of a monotone step/linear ROC at FPR x (linear between points)."""
    for i in range(1, len(fpr)):
        if fpr[i] >= x:
            if fpr[i] == fpr[i - 1]:
                return tpr[i]
            t = (x - fpr[i - 1]) / (fpr[i] - fpr[i - 1])
            return tpr[i - 1] + t * (tpr[i] - tpr[i - 1])
    return tpr[-1]


def level_name(level):
    return "clean" if level == 0 else "noise %g %%" % level


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dataset", help="an existing data set (default: regenerate into WORK/dataset)")
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "bin", "featurelines"))
    ap.add_argument("--work", help="models, curves, results.json (default OUT_DIR/../build-table2 "
                    "or WORK)", default=None)
    ap.add_argument("--out-dir", default=os.path.join(ROOT, "docs"),
                    help="where results.md, results.csv and images/ go (default docs/)")
    ap.add_argument("--report", default="results.md", help="summary file name in --out-dir (the "
                    "per-mesh rows go to the same name with .csv)")
    ap.add_argument("--parts", help="comma-separated parts (default all; --subset: %s)"
                    % SUBSET_PARTS)
    ap.add_argument("--variants", help="comma-separated mesh variants (default all; --subset: "
                    "coarse)")
    ap.add_argument("--noise", default="0.1,0.25,0.5", help="noise levels besides clean")
    ap.add_argument("--subset", action="store_true",
                    help="quick run: %s, coarse, one-point grid, 40 sweep values" % SUBSET_PARTS)
    ap.add_argument("--log2c", default="1:9:4", help="training grid of log2 C (MIN:MAX:STEP)")
    ap.add_argument("--log2g", default="-7:-1:3", help="training grid of log2 gamma")
    ap.add_argument("--angles", default="degrees", choices=["cosine", "degrees"],
                    help="encoding of the angle features of the trained models (train --angles; "
                    "default degrees, the shipped model's)")
    ap.add_argument("--features", default="invariant", choices=["invariant", "degrees", "paper"],
                    help="train --features: the feature set of the fold models (invariant)")
    ap.add_argument("--curvatures", choices=["signed", "absolute"],
                    help="train --curvatures (default: the set's, absolute)")
    ap.add_argument("--creased-share", default="0.5",
                    help="train --creased-share: share of each mesh's samples drawn from its "
                         "edges of >= 10 degrees (default 0.5, the shipped model's; 0: one draw)")
    ap.add_argument("--context-calibration", action="store_true",
                    help="one bias per bin of the mesh context (train's default); without it "
                         "one bias for every mesh, the shipped model's choice (docs/svm.md)")
    ap.add_argument("--no-mesh-context", action="store_true",
                    help="train without the mesh-context feature (train --no-mesh-context); "
                    "with --angles cosine: the paper's 43 features")
    ap.add_argument("--sweep", default="extended", choices=["paper", "extended"],
                    help="SVM+G bias sweep: the paper's [-2, 1], or extended to every decision "
                    "value (default; the paper-range AUCs are reported beside)")
    ap.add_argument("--reuse-models", action="store_true",
                    help="use WORK/without-PART.model when it exists (training is deterministic: "
                    "the same settings give the same model) and its training time from "
                    "WORK/results.json")
    ap.add_argument("--report-only", action="store_true",
                    help="rewrite the report and plots from WORK/results.json, run nothing")
    ap.add_argument("--training-samples", default="20000")
    ap.add_argument("--search-samples", default="8000")
    ap.add_argument("--sweep-values", type=int, default=200)
    ap.add_argument("--max-fpr", type=float, default=0.01)
    ap.add_argument("--threads", type=int, default=2, help="threads of each CLI run")
    ap.add_argument("--jobs", type=int, default=1,
                    help="CLI runs at once (models after the first two, evaluations)")
    ap.add_argument("--label", default="", help="a line saying what this run is, for the report")
    a = ap.parse_args()
    if a.subset:
        a.parts = a.parts or SUBSET_PARTS
        a.variants = a.variants or "coarse"
        a.log2c, a.log2g = "3:3:1", "-3:-3:1"
        a.sweep_values = min(a.sweep_values, 40)
        a.training_samples, a.search_samples = "3000", "2000"
    work = a.work or os.path.join(ROOT, "build-table2")
    os.makedirs(work, exist_ok=True)
    images = os.path.join(a.out_dir, "images")
    os.makedirs(images, exist_ok=True)
    if a.report_only:
        with open(os.path.join(work, "results.json")) as f:
            report = json.load(f)
        report["claims"] = check_claims(report["results"], report["info"]["noise_levels"])
        levels = [0.0] + report["info"]["noise_levels"]
        report["plots"] = plot_rocs(report["results"], levels, images, work,
                                    report["info"]["max_fpr"])
        write_report(report, a.out_dir, a.report)
        return
    noise_levels = [float(x) for x in a.noise.split(",") if x]
    levels = [0.0] + noise_levels
    timing = {}

    t0 = time.time()
    dataset = a.dataset
    if not dataset:
        dataset = os.path.join(work, "dataset")
        cmd = [sys.executable, os.path.join(HERE, "generate_dataset.py"), "--out", dataset,
               "--noise", ",".join("%g" % n for n in noise_levels), "--jobs", str(a.threads)]
        if a.parts:
            cmd += ["--parts", a.parts]
        if a.variants:
            cmd += ["--variants", a.variants]
        print("generating the data set into %s" % dataset, file=sys.stderr, flush=True)
        run(cmd)
    timing["dataset_seconds"] = time.time() - t0

    rows = lopo.read_manifest(os.path.join(dataset, "manifest.tsv"))
    if a.parts:
        wanted = set(a.parts.split(","))
        rows = [r for r in rows if r["part"] in wanted]
    if a.variants:
        wanted = set(a.variants.split(","))
        rows = [r for r in rows if r["variant"] in wanted]
    rows = [r for r in rows if any(abs(float(r["noise_pct"]) - l) < 1e-9 for l in levels)]
    if not rows:
        sys.exit("reproduce-table2: no mesh of the data set matches the parts/variants chosen")
    parts = sorted({r["part"] for r in rows})
    with_features = [p for p in parts
                     if sum(int(r["feature_edges"]) for r in rows if r["part"] == p) > 0]
    if len(parts) < 2:
        sys.exit("reproduce-table2: leaving a part out needs at least two parts")

    # Leave-one-part-out folds (as scripts/leave-one-part-out.py): one model per
    # part with feature edges, trained on every selected mesh of the other parts.
    models, train_seconds = {}, {}

    previous_train_seconds = {}
    if a.reuse_models and os.path.isfile(os.path.join(work, "results.json")):
        with open(os.path.join(work, "results.json")) as f:
            for r in json.load(f)["results"]:
                if "train_seconds" in r:
                    previous_train_seconds[r["part"]] = r["train_seconds"]

    def train(part):
        model = os.path.join(work, "without-%s.model" % part)
        if a.reuse_models and os.path.isfile(model):
            models[part] = model
            train_seconds[part] = previous_train_seconds.get(part, 0.0)
            print("model without %-16s reused" % part, file=sys.stderr, flush=True)
            return
        listfile = os.path.join(work, "without-%s.list" % part)
        # Cross-validation folds of whole parts; with fewer than 3 training
        # parts (a --subset run) there are too few groups, and each mesh is one.
        group_by_part = len(parts) - 1 >= 3
        with open(listfile, "w") as f:
            for r in rows:
                if r["part"] != part:
                    f.write("%s %s %s\n" % (os.path.join(dataset, r["name"] + ".off"),
                                            os.path.join(dataset, r["name"] + ".edges"),
                                            r["part"] if group_by_part else r["name"]))
        t1 = time.time()
        run([a.cli, "train", "--out", model, listfile, "--cache", os.path.join(work, "features"),
             "--group-folds", "--folds", "3", "--log2c", a.log2c, "--log2g", a.log2g,
             "--samples-per-mesh", "5000", "--feature-weight", "9",
             "--search-samples", a.search_samples, "--training-samples", a.training_samples,
             "--seed", "1", "--threads", str(a.threads), "--angles", a.angles,
             "--creased-share", a.creased_share]
            + (["--no-mesh-context"] if a.no_mesh_context else [])
            + ([] if a.context_calibration else ["--no-context-calibration"])
            + (["--curvatures", a.curvatures] if a.curvatures else [])
            + ["--features", a.features])
        train_seconds[part] = time.time() - t1
        models[part] = model
        print("model without %-16s %6.1f s" % (part, train_seconds[part]), file=sys.stderr,
              flush=True)

    # The first two folds fill the feature cache (every mesh is in one of
    # them), the others only read it and may run at once.
    for part in with_features[:2]:
        train(part)
    with concurrent.futures.ThreadPoolExecutor(max(1, a.jobs)) as pool:
        list(pool.map(train, with_features[2:]))

    curves = os.path.join(work, "curves")
    os.makedirs(curves, exist_ok=True)

    def evaluate_mesh(r):
        entry = dict(name=r["name"], part=r["part"], variant=r["variant"],
                     noise=float(r["noise_pct"]), edges=int(r["edges"]),
                     feature_edges=int(r["feature_edges"]), methods={})
        if entry["feature_edges"] == 0:
            return entry  # no AUC without feature edges (the paper's sphere, torus)
        off = os.path.join(dataset, r["name"] + ".off")
        truth = os.path.join(dataset, r["name"] + ".edges")
        for label, method, extra in METHODS:
            if extra is None:
                extra = ["--model", models[r["part"]], "--sweep", a.sweep]
            curve = os.path.join(curves, "%s.%s.csv" % (r["name"], method))
            m = evaluate(a.cli, off, truth, method, extra, curve, a.threads, a.sweep_values,
                         a.max_fpr)
            m["curve"] = os.path.relpath(curve, work)
            entry["methods"][label] = m
        entry["train_seconds"] = train_seconds[r["part"]]
        print("%-34s " % r["name"] + "  ".join(
            "%s %.4f/%.4f" % (k, v["pauc"], v["auc"]) for k, v in entry["methods"].items()),
            file=sys.stderr, flush=True)
        return entry

    ordered = sorted(rows, key=lambda r: (float(r["noise_pct"]), r["part"], r["variant"]))
    with concurrent.futures.ThreadPoolExecutor(max(1, a.jobs)) as pool:
        results = list(pool.map(evaluate_mesh, ordered))
    timing["total_seconds"] = time.time() - t0

    claims = check_claims(results, noise_levels)
    info = dict(date=datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"),
                machine="%s, %d cores (%s)" % (platform.node(), os.cpu_count() or 0,
                                                platform.processor() or platform.machine()),
                dataset=os.path.abspath(dataset), parts=parts, variants=sorted(
                    {r["variant"] for r in rows}), noise_levels=noise_levels,
                max_fpr=a.max_fpr, sweep_values=a.sweep_values, log2c=a.log2c, log2g=a.log2g,
                training_samples=a.training_samples, subset=a.subset, label=a.label,
                angles=a.angles, mesh_context=not a.no_mesh_context, sweep=a.sweep,
                feature_set=a.features + (" with %s curvatures" % a.curvatures
                                          if a.curvatures else ""),
                context_calibration=a.context_calibration, creased_share=a.creased_share,
                reused_models=a.reuse_models,
                command=command_line(),
                methods=[m[0] for m in METHODS], defaults=DEFAULTS)
    plots = plot_rocs(results, levels, images, work, a.max_fpr)
    report = dict(info=info, timing=timing, results=results, claims=claims, plots=plots)
    with open(os.path.join(work, "results.json"), "w") as f:
        json.dump(report, f, indent=1)
    print(write_report(report, a.out_dir, a.report))


def check_claims(results, noise_levels):
    """The issue's three claims, mesh by mesh."""
    scored = [r for r in results if r["methods"]]
    noisy = [r for r in scored if r["noise"] > 0]
    clean = [r for r in scored if r["noise"] == 0]
    best = [r["name"] for r in noisy
            if r["methods"]["SVM+G"]["pauc"] >= max(v["pauc"] for v in r["methods"].values())]
    f1 = [r["name"] for r in noisy
          if r["methods"]["SVM+G"]["f1"] > r["methods"]["thres."]["f1"]]
    # Equal to 3 decimals (as the report prints F1): a tie, e.g. both perfect.
    f1_ties = [r["name"] for r in noisy if r["name"] not in f1 and
               round(r["methods"]["SVM+G"]["f1"], 3) >= round(r["methods"]["thres."]["f1"], 3)]
    losses = {r["name"]: max(v["auc"] for k, v in r["methods"].items() if k != "SVM+G")
              - r["methods"]["SVM+G"]["auc"] for r in clean}
    per_level = {}
    for level in noise_levels:
        at = [r for r in noisy if abs(r["noise"] - level) < 1e-9]
        per_level["%g" % level] = dict(
            meshes=len(at), svmg_best_pauc=sum(r["name"] in best for r in at),
            svmg_f1_beats_threshold=sum(r["name"] in f1 for r in at),
            svmg_f1_ties_threshold=sum(r["name"] in f1_ties for r in at))
    return dict(
        noisy_meshes=len(noisy),
        svmg_best_pauc=len(best),
        svmg_best_pauc_holds=len(noisy) > 0 and len(best) > len(noisy) / 2,
        svmg_f1_beats_threshold=len(f1),
        svmg_f1_beats_threshold_holds=len(noisy) > 0 and len(f1) == len(noisy),
        f1_failures=sorted(set(r["name"] for r in noisy) - set(f1)),
        svmg_f1_ties_threshold=len(f1_ties),
        f1_losses=sorted(set(r["name"] for r in noisy) - set(f1) - set(f1_ties)),
        clean_meshes=len(clean),
        clean_auc_loss=losses,
        clean_max_auc_loss=max(losses.values()) if losses else float("nan"),
        clean_loss_holds=bool(losses) and max(losses.values()) <= 0.002,
        per_level=per_level)


def plot_rocs(results, levels, images, work, max_fpr):
    """One PNG per noise level: the vertical mean over the meshes of each method's ROC."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no ROC plots", file=sys.stderr)
        return []
    grid = [10 ** (-4 + 4 * i / 200.0) for i in range(201)]
    written = []
    for level in levels:
        at = [r for r in results if r["methods"] and abs(r["noise"] - level) < 1e-9]
        if not at:
            continue
        fig, ax = plt.subplots(figsize=(6, 4.2), dpi=100)
        for label in [m[0] for m in METHODS]:
            mean = [0.0] * len(grid)
            for r in at:
                fpr, tpr = read_curve(os.path.join(work, r["methods"][label]["curve"]))
                for i, x in enumerate(grid):
                    mean[i] += interp(fpr, tpr, x) / len(at)
            pauc = sum(r["methods"][label]["pauc"] for r in at) / len(at)
            ax.plot(grid, mean, label="%s (mean AUC[0,%g] %.3f)" % (label, max_fpr, pauc))
        ax.axvline(max_fpr, color="grey", lw=0.8, ls="--")
        ax.set_xscale("log")
        ax.set_xlim(1e-4, 1)
        ax.set_ylim(0, 1.02)
        ax.set_xlabel("false positive rate")
        ax.set_ylabel("true positive rate (mean over %d meshes)" % len(at))
        ax.set_title("ROC, %s" % level_name(level))
        ax.legend(loc="lower right", fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        name = "roc-%s.png" % ("clean" if level == 0 else "noise%g" % level)
        fig.tight_layout()
        fig.savefig(os.path.join(images, name))
        plt.close(fig)
        written.append(name)
    return written


def command_line():
    """This run's command, the script named relative to the repository when inside it."""
    script = os.path.abspath(sys.argv[0])
    if script.startswith(ROOT + os.sep):
        script = os.path.relpath(script, ROOT)
    return " ".join(shlex.quote(x) for x in [sys.executable, script] + sys.argv[1:])


def csv_columns(labels, results):
    """results.csv's columns: the mesh, then per method (named as the CLI's --method, with
    underscores) its areas, default operating point and times; SVM+G's paper-range areas when
    its sweep was extended."""
    cols = ["name", "part", "variant", "noise_pct", "edges", "feature_edges", "training_seconds"]
    for label, method, _ in METHODS:
        if label in labels:
            key = method.replace("-", "_")
            cols += ["%s_%s" % (key, f) for f in CSV_FIELDS]
    if any("paper_auc" in r["methods"].get("SVM+G", {}) for r in results):
        cols += ["svm_graphcut_paper_pauc", "svm_graphcut_paper_auc"]
    return cols


# Per method: AUC over FPR in [0, max_fpr] / max_fpr, full AUC, the default operating point,
# seconds of the method and of its ROC (or sweep).
CSV_FIELDS = ["pauc", "auc", "precision", "recall", "f1", "method_seconds", "roc_seconds"]


def csv_rows(results, columns):
    """One row per mesh; empty cells where a mesh has no ROC (no feature edges)."""
    methods = {m.replace("-", "_"): label for label, m, _ in METHODS}
    rows = []
    for r in results:
        row = []
        for c in columns:
            if c in ("name", "part", "variant"):
                row.append(r[c])
            elif c == "noise_pct":
                row.append("%g" % r["noise"])
            elif c in ("edges", "feature_edges"):
                row.append("%d" % r[c])
            elif c == "training_seconds":
                row.append("%.3f" % r["train_seconds"] if "train_seconds" in r else "")
            else:
                key, field = next((k, c[len(k) + 1:]) for k in methods if c.startswith(k + "_"))
                m = r["methods"].get(methods[key], {})
                fmt = "%.3f" if field.endswith("seconds") else "%.6f"
                row.append(fmt % m[field] if field in m else "")
        rows.append(row)
    return rows


def write_report(report, out_dir, name):
    """OUT_DIR/NAME (the one-page summary) and the per-mesh rows beside it (NAME with .csv).
    Returns the summary."""
    csv_name = os.path.splitext(name)[0] + ".csv"
    columns = csv_columns(report["info"]["methods"], report["results"])
    with open(os.path.join(out_dir, csv_name), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(columns)
        w.writerows(csv_rows(report["results"], columns))
    text = markdown(report, csv_name)
    with open(os.path.join(out_dir, name), "w") as f:
        f.write(text)
    return text


def markdown(report, csv_name="results.csv"):
    """The one-page summary: the run, means per noise level, ROC plots, the claims."""
    info, results, claims = report["info"], report["results"], report["claims"]
    labels = info["methods"]
    L = []
    L.append("<!-- written by scripts/reproduce-table2.py; do not edit by hand -->")
    L.append("# The paper's Table 2 reproduced")
    L.append("")
    L.append("How the curves are traced, why the interval is FPR in [0, 0.01], and what the "
             "figures mean: [evaluation.md](evaluation.md). Every mesh's figures (edges, feature "
             "edges, both AUCs, precision / recall / F1 at the default operating point, seconds "
             "per stage), one row per mesh and noise level: [%s](%s) (columns below)."
             % (csv_name, csv_name))
    L.append("")
    L.append("## Run")
    L.append("")
    L.append("%s on %s%s. Parts: %s; variants: %s; noise levels: clean, %s %%. "
             "SVM trained with whole parts left out (log2 C %s, log2 gamma %s, %s training "
             "samples); graph-cut curves from %d swept values. %.0f s in all."
             % (info["date"], info["machine"], " (" + info["label"] + ")" if info["label"] else "",
                ", ".join(info["parts"]), ", ".join(info["variants"]),
                ", ".join("%g" % n for n in info["noise_levels"]), info["log2c"], info["log2g"],
                info["training_samples"], info["sweep_values"], report["timing"]["total_seconds"]))
    L.append("")
    if info.get("command"):
        L.append("Command:")
        L.append("")
        L.append("    " + info["command"])
        L.append("")
    L.append("SVM features: %s%s angles%s (docs/features.md)%s. SVM+G bias sweep: %s."
             % ("the %s set, " % info["feature_set"]
                if "feature_set" in info else "", info.get("angles", "cosine"),
                ", with the mesh-context feature" if info.get("mesh_context") else "",
                "" if "context_calibration" not in info else
                (", one calibrated bias per bin of the mesh context" if info["context_calibration"]
                 else ", one calibrated bias for every mesh")
                + ("" if float(info.get("creased_share", 0)) == 0 else
                   ", %s of each mesh's samples drawn from its edges of >= 10 degrees"
                   % info["creased_share"]),
                "the paper's [-2, 1] extended to every decision value (the paper-range areas "
                "in the last column)" if info.get("sweep") == "extended" else "the paper's [-2, 1]"))
    levels = [l for l in [0.0] + info["noise_levels"]
              if any(abs(r["noise"] - l) < 1e-9 for r in results)]
    # (column, method, partial-AUC key, AUC key): the four methods, and the
    # SVM+G areas of the paper's bias range alone when the sweep was extended.
    columns = [(k, k, "pauc", "auc") for k in labels]
    if any("paper_auc" in r["methods"].get("SVM+G", {}) for r in results):
        columns.append(("SVM+G, bias in [-2, 1]", "SVM+G", "paper_pauc", "paper_auc"))
    L.append("")
    L.append("## Table 2: mean AUC per noise level")
    L.append("")
    L.append("Each cell: AUC over FPR in [0, %g] divided by %g (1 = perfect), then the full AUC, "
             "both in %%, averaged over the meshes with feature edges (meshes without any have no "
             "ROC and are left out, as in the paper); #t.e. and #f.e. are the level's edges and "
             "feature edges." % (info["max_fpr"], info["max_fpr"]))
    L.append("")
    L.append("| noise | meshes (with f.e.) | #t.e. | #f.e. | " + " | ".join(c[0] for c in columns)
             + " |")
    L.append("|---|---:|---:|---:|" + "---:|" * len(columns))
    for level in levels:
        at = [r for r in results if abs(r["noise"] - level) < 1e-9]
        scored = [r for r in at if r["methods"]]
        L.append("| %s | %d (%d) | %d | %d | %s |" % (
            level_name(level), len(at), len(scored), sum(r["edges"] for r in at),
            sum(r["feature_edges"] for r in at), " | ".join(
                "%.1f / %.1f" % (100 * sum(r["methods"][k][pk] for r in scored) / len(scored),
                                 100 * sum(r["methods"][k][ak] for r in scored) / len(scored))
                if scored else "-" for _, k, pk, ak in columns)))
    L.append("")
    L.append("## Default operating points: mean F1 per noise level")
    L.append("")
    L.append("What a user gets without tuning: " + "; ".join(
        "%s %s" % (k, v) for k, v in info["defaults"].items()) + ". Means over the meshes "
             "with feature edges; each mesh's precision, recall and F1 are in the CSV.")
    L.append("")
    L.append("| noise | " + " | ".join(labels) + " |")
    L.append("|---|" + "---:|" * len(labels))
    for level in levels:
        at = [r for r in results if abs(r["noise"] - level) < 1e-9 and r["methods"]]
        if at:
            L.append("| %s | %s |" % (level_name(level), " | ".join(
                "%.3f" % (sum(r["methods"][k]["f1"] for r in at) / len(at)) for k in labels)))
    L.append("")
    L.append("## ROC curves")
    L.append("")
    for p in report["plots"]:
        L.append("![%s](images/%s)" % (p, p))
    L.append("")
    L.append("## The issue's claims on this run")
    L.append("")
    L.append("- SVM+G has the highest AUC over FPR in [0, %g] on %d of %d noisy meshes (%s)."
             % (info["max_fpr"], claims["svmg_best_pauc"], claims["noisy_meshes"],
                "holds: most" if claims["svmg_best_pauc_holds"] else "does not hold"))
    L.append("- SVM+G's default F1 beats the threshold's on %d of %d noisy meshes (%s), ties "
             "it (equal to 3 decimals) on %d and is below it on %d%s."
             % (claims["svmg_f1_beats_threshold"], claims["noisy_meshes"],
                "holds" if claims["svmg_f1_beats_threshold_holds"] else "does not hold",
                claims.get("svmg_f1_ties_threshold", 0), len(claims.get("f1_losses", [])),
                ": " + ", ".join(claims["f1_losses"]) if claims.get("f1_losses") else ""))
    L.append("- On clean meshes SVM+G's full AUC is at most %.4f below the best other method "
             "(claim: <= 0.002; %s)." % (claims["clean_max_auc_loss"],
                                        "holds" if claims["clean_loss_holds"] else "does not hold"))
    for level, c in claims["per_level"].items():
        L.append("  - noise %s %%: best partial AUC on %d of %d, F1 above threshold on %d of %d, "
                 "tied on %d" % (level, c["svmg_best_pauc"], c["meshes"],
                                 c["svmg_f1_beats_threshold"], c["meshes"],
                                 c.get("svmg_f1_ties_threshold", 0)))
    L.append("")
    L.append("## %s" % csv_name)
    L.append("")
    L.append("One row per mesh: `name`, `part`, `variant`, `noise_pct` (0 = clean), `edges`, "
             "`feature_edges`, `training_seconds` (the fold's model, shared by the part's meshes), "
             "then per method, named as `featurelines evaluate --method` with underscores "
             "(%s): `_pauc` (AUC over FPR in [0, %g] divided by %g) and `_auc` (full AUC), both "
             "as fractions; `_precision`, `_recall`, `_f1` at the default operating point; "
             "`_method_seconds` (reading the mesh's edges and running the method; for SVM+G the "
             "edge features, the SVM and one graph cut) and `_roc_seconds` (the score ROC, plus "
             "for dih+G and SVM+G the sweep of %d graph cuts), wall clock.%s Meshes without "
             "feature edges have empty method cells."
             % (", ".join("%s = `%s`" % (label, m.replace("-", "_"))
                          for label, m, _ in METHODS if label in labels),
                info["max_fpr"], info["max_fpr"], info["sweep_values"],
                " `svm_graphcut_paper_pauc`, `svm_graphcut_paper_auc`: SVM+G's areas from the "
                "paper's biases [-2, 1] alone." if any(
                    "paper_auc" in r["methods"].get("SVM+G", {}) for r in results) else ""))
    L.append("")
    return "\n".join(L)


if __name__ == "__main__":
    try:
        main()
    except RuntimeError as e:
        sys.exit("reproduce-table2: %s" % e)
