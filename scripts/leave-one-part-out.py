#!/usr/bin/python3
"""Leave-one-part-out generalisation of the SVM edge classifier (docs/svm.md).

For every part of the data set that has feature edges: train a model on all
the meshes of all the other parts (every resolution, clean and noisy, the
smooth controls included), then evaluate it on the left-out part's meshes,
clean and noisy, next to the dihedral-angle threshold on the same meshes
(ROC AUC of FeatureScore, featurelines evaluate). Prints a Markdown table.

  /usr/bin/python3 scripts/leave-one-part-out.py --dataset build/dataset \\
      [--model Data/featurelines-default.model] [--noise 0.5] [--out table.md]

By default the (C, gamma) of --model (the shipped model, chosen by
cross-validation over whole parts) is reused for every left-out part, a
one-point grid that keeps the run short; --log2c/--log2g give a grid instead
(MIN:MAX:STEP, as featurelines train). Features are read from the cache of
scripts/train-default-model.sh (DATASET/features) when present.
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def read_manifest(path):
    with open(path) as f:
        head = f.readline().rstrip("\n").split("\t")
        rows = [dict(zip(head, line.rstrip("\n").split("\t"))) for line in f if line.strip()]
    return rows


def model_header(path):
    values = {}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line == "[scaling]":
                break
            if "=" in line and not line.startswith("#"):
                k, v = line.split("=", 1)
                values[k.strip()] = v.strip()
    return values


def evaluate(cli, mesh, truth, method, threads):
    cmd = [cli, "evaluate", mesh, "--truth", truth, "--threads", str(threads), "--json"] + method
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError("%s: %s" % (" ".join(cmd), out.stderr.strip().splitlines()[-1:]))
    j = json.loads(out.stdout)

    # rounded as the text output prints them (NaN for null)
    def printed(value):
        return float("nan") if value is None else float("%.6f" % value)
    return printed(j["auc"]), printed(j["partial_auc"])


def mean(values):
    values = [v for v in values if not math.isnan(v)]
    return sum(values) / len(values) if values else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dataset", default=os.path.join(ROOT, "build", "dataset"))
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "bin", "featurelines"))
    ap.add_argument("--model", default=os.path.join(ROOT, "Data", "featurelines-default.model"),
                    help="model whose (C, gamma) and sample settings are reused")
    ap.add_argument("--log2c", help="grid of log2 C (default: the model's C)")
    ap.add_argument("--log2g", help="grid of log2 gamma (default: the model's gamma)")
    ap.add_argument("--noise", default="0.5",
                    help="comma-separated noise levels of the noisy columns (default 0.5)")
    ap.add_argument("--parts", help="comma-separated parts to leave out (default: all "
                    "with feature edges)")
    ap.add_argument("--training-samples", help="final-model subsample (default: the model's)")
    ap.add_argument("--search-samples", help="grid-search subsample (default: the model's)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--work", help="directory of the models and lists "
                    "(default DATASET/leave-one-part-out)")
    ap.add_argument("--out", help="also write the table to this file")
    a = ap.parse_args()

    a.dataset = os.path.abspath(a.dataset)
    rows = read_manifest(os.path.join(a.dataset, "manifest.tsv"))
    work = a.work or os.path.join(a.dataset, "leave-one-part-out")
    os.makedirs(work, exist_ok=True)
    header = model_header(a.model)
    log2c = a.log2c or "%g:%g:1" % ((math.log2(float(header["C"])),) * 2)
    log2g = a.log2g or "%g:%g:1" % ((math.log2(float(header["gamma"])),) * 2)
    noise_levels = [float(x) for x in a.noise.split(",")] if a.noise else []
    parts = sorted({r["part"] for r in rows})
    with_features = [p for p in parts
                     if sum(int(r["feature_edges"]) for r in rows if r["part"] == p) > 0]
    chosen = a.parts.split(",") if a.parts else with_features

    results = []
    t0 = time.time()
    for part in chosen:
        done = os.path.join(work, "result-%s.json" % part)
        if os.path.exists(done):  # a rerun resumes where it stopped
            with open(done) as f:
                results.append(json.load(f))
            continue
        train = [r for r in rows if r["part"] != part]
        test = [r for r in rows if r["part"] == part]
        listfile = os.path.join(work, "without-%s.list" % part)
        with open(listfile, "w") as f:
            for r in train:
                f.write("%s %s %s\n" % (os.path.join(a.dataset, r["name"] + ".off"),
                                        os.path.join(a.dataset, r["name"] + ".edges"),
                                        r["part"]))
        model = os.path.join(work, "without-%s.model" % part)
        t1 = time.time()
        cmd = [a.cli, "train", "--out", model, listfile,
               "--cache", os.path.join(a.dataset, "features"),
               "--group-folds", "--folds", "3", "--log2c", log2c, "--log2g", log2g,
               "--samples-per-mesh", header["samples_per_mesh"],
               "--feature-weight", header["feature_weight"],
               "--search-samples", a.search_samples or header["search_samples"],
               "--training-samples", a.training_samples or header["training_samples"],
               "--max-support-vectors", header["max_support_vectors"],
               "--seed", header["seed"], "--threads", str(a.threads)]
        out = subprocess.run(cmd, capture_output=True, text=True)
        if out.returncode != 0:
            sys.exit("training without %s failed: %s" % (part, out.stderr.strip()))
        train_seconds = time.time() - t1
        sv = re.search(r"(\d+) support vectors", out.stdout).group(1)
        line = dict(part=part, meshes=len(test), sv=sv, train_seconds=train_seconds,
                    edges=sum(int(r["edges"]) for r in test if float(r["noise_pct"]) == 0),
                    features=sum(int(r["feature_edges"]) for r in test
                                 if float(r["noise_pct"]) == 0))
        for label, level in [("clean", 0.0)] + [("noise%g" % n, n) for n in noise_levels]:
            meshes = [r for r in test if abs(float(r["noise_pct"]) - level) < 1e-9]
            dih, svm, dih_p, svm_p = [], [], [], []
            for r in meshes:
                off = os.path.join(a.dataset, r["name"] + ".off")
                truth = os.path.join(a.dataset, r["name"] + ".edges")
                d = evaluate(a.cli, off, truth, ["--method", "threshold"], a.threads)
                s = evaluate(a.cli, off, truth, ["--method", "svm", "--model", model], a.threads)
                dih.append(d[0])
                dih_p.append(d[1])
                svm.append(s[0])
                svm_p.append(s[1])
            line[label] = (mean(dih), mean(svm), mean(dih_p), mean(svm_p), len(meshes))
        results.append(line)
        with open(done, "w") as f:
            json.dump(line, f)
        print("%-16s trained in %5.0f s (%s SVs); " % (part, train_seconds, sv)
              + "; ".join("%s dihedral %.4f svm %.4f" % (k, line[k][0], line[k][1])
                          for k in ["clean"] + ["noise%g" % n for n in noise_levels]),
              file=sys.stderr, flush=True)

    labels = ["clean"] + ["noise%g" % n for n in noise_levels]
    names = {"clean": "clean"}
    names.update({"noise%g" % n: "noise %g %%" % n for n in noise_levels})
    out = []
    out.append("Leave-one-part-out on %s: %d parts, each model trained on the other %d parts "
               "(log2 C %s, log2 gamma %s, final model on %s samples); mean over the left-out part's meshes of the ROC AUC "
               "(and of the AUC over FPR in [0, 0.01] / 0.01), dihedral angle threshold vs SVM. "
               "%.0f s in all." % (os.path.basename(os.path.normpath(a.dataset)), len(results),
                                   len(parts) - 1, log2c, log2g,
                                   a.training_samples or header["training_samples"],
                                   time.time() - t0))
    out.append("")
    head = "| part | meshes per column | clean edges | clean feature edges |"
    rule = "|---|---|---|---|"
    for k in labels:
        head += " %s: dihedral AUC | %s: SVM AUC | %s: dihedral AUC[0,0.01] | %s: SVM AUC[0,0.01] |" % (
            (names[k],) * 4)
        rule += "---|---|---|---|"
    out.append(head)
    out.append(rule)
    for line in results:
        row = "| %s | %d | %d | %d |" % (line["part"], line["clean"][4], line["edges"],
                                         line["features"])
        for k in labels:
            row += " %.4f | %.4f | %.4f | %.4f |" % tuple(line[k][:4])
        out.append(row)
    row = "| **mean** | | | |"
    for k in labels:
        row += " **%.4f** | **%.4f** | **%.4f** | **%.4f** |" % tuple(
            mean([line[k][i] for line in results]) for i in range(4))
    out.append(row)
    text = "\n".join(out) + "\n"
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
