"""scripts/reproduce-table2.py --subset, run into the build tree (docs/results.md, results.csv).

Regenerates two parts (box, cut_cone; coarse meshes, clean and three noise
levels), trains the two leave-one-part-out models on a one-point grid, runs
the four methods with the paper's sweeps (shortened to 40 values) and checks
the CSV (one row per mesh and noise level, every figure equal to
results.json's), the one-page summary (its sections, no per-mesh rows, the
means per noise level equal to the CSV's), the four ROC plots (PNG), and
numbers that would be wrong if the pipeline were:
  - every AUC, partial AUC, precision, recall and F1 in [0, 1];
  - the clean box (90-degree creases, flat faces) is separated perfectly by
    the dihedral threshold: full and partial AUC 1, default F1 1;
  - dih+G's data-term score is the dihedral angle, so its score AUC equals
    the threshold's AUC on every mesh;
  - the swept graph-cut curves of the clean box have AUC > 0.95;
  - noise lowers the threshold's partial AUC on the box (0.5 % vs clean);
  - the claims block counts the noisy meshes (6);
  - SVM+G's sweep is the extended one (the default): on some mesh more
    values than the paper's 40 and a range beyond [-2, 1]; every curve reaches TPR 1 (the last
    bias labels every edge through the data term, and the SVM term's pairs
    only reward (1, 1)), the paper-range AUCs are in [0, 1]; the report
    shows the paper-range column;
  - the models were trained on the degree-encoded features with mesh context
    and a calibrated bias (calibrated_bias in the model files, in [-3, 3]).
"""

import argparse
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import time

ap = argparse.ArgumentParser()
ap.add_argument("--script", required=True)
ap.add_argument("--cli", required=True)
ap.add_argument("--work", required=True)
a = ap.parse_args()

if os.path.isdir(a.work):
    shutil.rmtree(a.work)
out_dir = os.path.join(a.work, "docs")
t0 = time.time()
proc = subprocess.run([sys.executable, a.script, "--subset", "--cli", a.cli, "--work", a.work,
                       "--out-dir", out_dir], capture_output=True, text=True)
seconds = time.time() - t0
if proc.returncode != 0:
    sys.exit("reproduce-table2.py failed:\n%s\n%s" % (proc.stdout[-3000:], proc.stderr[-3000:]))

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


report = json.load(open(os.path.join(a.work, "results.json")))
results = report["results"]
names = sorted(r["name"] for r in results)
expected = sorted("%s_coarse%s" % (p, s) for p in ["box", "cut_cone"]
                  for s in ["", "_noise0.1", "_noise0.25", "_noise0.5"])
check(names == expected, "meshes %s, expected %s" % (names, expected))
methods = ["thres.", "Hys.", "dih+G", "SVM+G"]
by_name = {r["name"]: r for r in results}
for r in results:
    check(r["feature_edges"] > 0 and r["edges"] > r["feature_edges"], "%s counts" % r["name"])
    check(sorted(r["methods"]) == sorted(methods), "%s methods %s" % (r["name"], r["methods"]))
    for k, m in r["methods"].items():
        for field in ["auc", "pauc", "precision", "recall", "f1"]:
            check(0.0 <= m[field] <= 1.0, "%s %s %s = %s" % (r["name"], k, field, m[field]))
        check(m["method_seconds"] >= 0 and m["roc_seconds"] >= 0, "%s %s times" % (r["name"], k))
    check(abs(r["methods"]["dih+G"]["score_auc"] - r["methods"]["thres."]["auc"]) < 2e-6,
          "%s: dih+G score AUC %s != threshold AUC %s" % (
              r["name"], r["methods"]["dih+G"]["score_auc"], r["methods"]["thres."]["auc"]))
box = by_name.get("box_coarse", {"methods": {}})
t = box["methods"].get("thres.", {})
check(t.get("auc") == 1.0 and t.get("pauc") == 1.0 and t.get("f1") == 1.0,
      "clean box threshold: %s" % t)
for k in ["dih+G", "SVM+G"]:
    check(box["methods"].get(k, {}).get("auc", 0) > 0.95, "clean box %s AUC %s" % (
        k, box["methods"].get(k)))
noisy = by_name.get("box_coarse_noise0.5", {"methods": {}})
check(noisy["methods"].get("thres.", {}).get("pauc", 1) < 1.0,
      "noise 0.5 %% box threshold partial AUC %s" % noisy["methods"].get("thres."))
check(report["claims"]["noisy_meshes"] == 6, "claims: %s" % report["claims"])
check(report["info"]["sweep_values"] == 40, "sweep values %s" % report["info"]["sweep_values"])
check(report["info"].get("sweep") == "extended" and report["info"].get("angles") == "degrees"
      and report["info"].get("mesh_context") is True, "run settings %s" % report["info"])
for r in results:
    g = r["methods"].get("SVM+G", {})
    check("paper_auc" in g and "paper_pauc" in g, "%s: no paper-range AUC in %s" % (r["name"], g))
    check(0.0 <= g.get("paper_auc", -1) <= 1.0 and 0.0 <= g.get("paper_pauc", -1) <= 1.0,
          "%s: paper-range AUCs %s" % (r["name"], g))
    check(g.get("sweep_count", 0) >= 40, "%s: SVM+G sweep of %s values" % (r["name"], g))
    if "curve" in g:
        rows = [line.strip().split(",") for line in open(os.path.join(a.work, g["curve"]))][1:]
        top = max(float(t) for f, t, th in rows if th not in ("inf", "-inf"))
        check(top == 1.0, "%s: the extended SVM+G curve stops at TPR %s" % (r["name"], top))
# Extended where decision values lie beyond [-1, 2) (here the box's model-free
# creases); a mesh whose values all lie inside gets no extra bias.
extended = [r["name"] for r in results if r["methods"]["SVM+G"].get("sweep_count", 0) > 40
            and (r["methods"]["SVM+G"]["sweep_first"] < -2.0 or
                 r["methods"]["SVM+G"]["sweep_last"] > 1.0)]
check(len(extended) > 0, "no SVM+G sweep was extended beyond [-2, 1]")
for part in ["box", "cut_cone"]:
    model = open(os.path.join(a.work, "without-%s.model" % part)).read()
    bias = [float(line.split("=")[1]) for line in model.splitlines()
            if line.startswith("calibrated_bias")]
    check(len(bias) == 1 and -3.0 <= bias[0] <= 3.0, "model without %s: calibrated_bias %s"
          % (part, bias))
    check("local_median_dihedral_deg" in model and "dihedral_deg" in model,
          "model without %s lacks the degree features with the local context" % part)

# The per-mesh rows: docs/results.csv, one row per mesh with every figure of results.json.
rows = list(csv.DictReader(open(os.path.join(out_dir, "results.csv"))))
check(sorted(r["name"] for r in rows) == expected, "CSV meshes %s" % [r["name"] for r in rows])
keys = {"thres.": "threshold", "Hys.": "hysteresis", "dih+G": "dihedral_graphcut",
        "SVM+G": "svm_graphcut"}
fields = ["pauc", "auc", "precision", "recall", "f1", "method_seconds", "roc_seconds"]
header = rows[0].keys() if rows else []
for column in (["name", "part", "variant", "noise_pct", "edges", "feature_edges",
                "training_seconds", "svm_graphcut_paper_pauc", "svm_graphcut_paper_auc"]
               + ["%s_%s" % (k, f) for k in keys.values() for f in fields]):
    check(column in header, "CSV has no column %s" % column)
for row in rows:
    r = by_name.get(row["name"])
    if r is None:
        continue
    check(int(row["edges"]) == r["edges"] and int(row["feature_edges"]) == r["feature_edges"]
          and float(row["noise_pct"]) == r["noise"] and row["part"] == r["part"],
          "CSV row %s: %s" % (row["name"], row))
    check(abs(float(row["training_seconds"]) - r["train_seconds"]) < 1e-3,
          "CSV %s training_seconds" % row["name"])
    for label, key in keys.items():
        for f in fields:
            tolerance = 1e-3 if f.endswith("seconds") else 1e-6
            check(abs(float(row["%s_%s" % (key, f)]) - r["methods"][label][f]) <= tolerance,
                  "CSV %s %s_%s = %s, results.json %s" % (row["name"], key, f,
                                                         row["%s_%s" % (key, f)],
                                                         r["methods"][label][f]))
    check(abs(float(row["svm_graphcut_paper_pauc"]) - r["methods"]["SVM+G"]["paper_pauc"]) <= 1e-6,
          "CSV %s paper partial AUC" % row["name"])

# The one-page summary: its sections, and per noise level the means of the CSV's rows.
text = open(os.path.join(out_dir, "results.md")).read()
for section in ["## Run", "Command:", "reproduce-table2.py", "## Table 2: mean AUC per noise level",
                "## Default operating points: mean F1 per noise level", "## ROC curves",
                "## The issue's claims on this run", "SVM+G, bias in [-2, 1]", "results.csv"]:
    check(section in text, "summary has no '%s'" % section)
for name in expected:
    check("| %s |" % name not in text, "the summary has a per-mesh row (%s)" % name)
check(len(text) < 8000, "summary of %d characters, not one page" % len(text))
def numbers(line):
    return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?", line.split("|", 2)[2])]


# Printed to 0.1 % and 0.001 from the unrounded figures; the CSV has 6 decimals.
for level, title in [(0.0, "clean"), (0.1, "noise 0.1 %"), (0.25, "noise 0.25 %"),
                     (0.5, "noise 0.5 %")]:
    at = [row for row in rows if abs(float(row["noise_pct"]) - level) < 1e-9]
    lines = [l for l in text.splitlines() if l.startswith("| %s |" % title)]
    check(len(lines) == 2, "summary rows of %s: %s" % (title, lines))
    if len(lines) != 2 or not at:
        continue
    mean = lambda column: sum(float(row[column]) for row in at) / len(at)
    want = [len(at), len(at), sum(int(row["edges"]) for row in at),
            sum(int(row["feature_edges"]) for row in at)]
    for k in list(keys.values()) + ["svm_graphcut_paper"]:
        want += [100 * mean(k + "_pauc"), 100 * mean(k + "_auc")]
    got = numbers(lines[0])
    check(len(got) == len(want) and all(abs(g - w) <= 0.0501 for g, w in zip(got, want)),
          "summary AUC row %s, from the CSV %s" % (lines[0], want))
    want = [mean(k + "_f1") for k in keys.values()]
    got = numbers(lines[1])
    check(len(got) == len(want) and all(abs(g - w) <= 0.000501 for g, w in zip(got, want)),
          "summary F1 row %s, from the CSV %s" % (lines[1], want))
for png in ["roc-clean.png", "roc-noise0.1.png", "roc-noise0.25.png", "roc-noise0.5.png"]:
    path = os.path.join(out_dir, "images", png)
    ok = os.path.isfile(path) and open(path, "rb").read(8) == b"\x89PNG\r\n\x1a\n"
    check(ok, "no PNG %s" % path)
    check("images/%s" % png in text, "report does not show %s" % png)

print("reproduce-table2 --subset: %.0f s, %d meshes" % (seconds, len(results)))
if failures:
    sys.exit("FAILED:\n  " + "\n  ".join(failures))
print("OK")
