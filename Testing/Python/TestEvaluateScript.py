"""scripts/evaluate.py on small meshes of Data/, run into the build tree.

Two data directories: one without a manifest (roof_box, fandisk and a copy
of fandisk with 0.5 % noise made by `featurelines noise`; noise level from
the _noise0.5 name), one with a manifest.tsv (sphere, chamfer_box and
roof_box with 0.25 % noise). Checks numbers that would be wrong if the
script were:
  - every mesh has the three methods, its edge count is the number of
    distinct edges of its OFF file and its feature-edge count the number of
    pairs of its .edges file;
  - the threshold's F1, AUC and AUC[0,0.01] of every mesh, and dih+G's and
    the default method's on one mesh, equal what `featurelines evaluate`
    prints when run directly with the same options;
  - the noise levels: fandisk_noise0.5 at 0.5 %, roof_box_noise0.25 at
    0.25 %, the others clean;
  - the clean roof_box (12 and 20-degree creases between flat faces) is
    separated perfectly by the dihedral angle (AUC and AUC[0,0.01] 1), and
    noise lowers the threshold's AUC[0,0.01] on fandisk;
  - the report's per-level means and its two counts equal those recomputed
    from the CSV, over the meshes with feature edges only (the sphere, with
    none, is left out: the second directory's clean means are chamfer_box's);
  - the report names the model by its sha1 and gives the command line;
  - --resume reuses every stored result (the same CSV, no CLI run), except
    for a mesh whose file changed, which is evaluated again.
"""

import argparse
import csv
import hashlib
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
ap.add_argument("--data", required=True, help="the repository's Data/")
ap.add_argument("--work", required=True)
a = ap.parse_args()

failures = []


def check(condition, message):
    print(("ok    " if condition else "FAIL  ") + message)
    if not condition:
        failures.append(message)


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("%s failed (%d):\n%s\n%s" % (" ".join(cmd), p.returncode, p.stdout[-3000:],
                                            p.stderr[-3000:]))
    return p.stdout


if os.path.isdir(a.work):
    shutil.rmtree(a.work)
dir_a = os.path.join(a.work, "meshes")
dir_b = os.path.join(a.work, "listed")
os.makedirs(dir_a)
os.makedirs(dir_b)
model = os.path.join(a.data, "featurelines-default.model")


def copy(name, directory, new_name=None):
    for ext in (".off", ".edges"):
        shutil.copy(os.path.join(a.data, name + ext),
                    os.path.join(directory, (new_name or name) + ext))


def noisy(name, directory, sigma, seed):
    out = "%s_noise%g" % (name, sigma)
    run([a.cli, "noise", os.path.join(a.data, name + ".off"), "-o",
         os.path.join(directory, out + ".off"), "--sigma", str(sigma), "--seed", str(seed),
         "--normalize"])
    shutil.copy(os.path.join(a.data, name + ".edges"), os.path.join(directory, out + ".edges"))
    return out


copy("roof_box", dir_a)
copy("fandisk", dir_a)
noisy("fandisk", dir_a, 0.5, 3)
copy("sphere", dir_b)
copy("chamfer_box", dir_b)
noisy("roof_box", dir_b, 0.25, 5)
with open(os.path.join(dir_b, "manifest.tsv"), "w") as f:
    f.write("name\tpart\tvariant\tnoise_pct\tseed\tsource\n")
    f.write("sphere\tsphere\tcoarse\t0\t0\tsphere\n")
    f.write("chamfer_box\tchamfer_box\tcoarse\t0\t0\tchamfer_box\n")
    f.write("roof_box_noise0.25\troof_box\tcoarse\t0.25\t5\troof_box\n")

report = os.path.join(a.work, "report.md")
table = os.path.join(a.work, "report.csv")
t0 = time.time()
command = [sys.executable, a.script, "--data", dir_a, "--data", dir_b, "--cli", a.cli,
           "--model", model, "--markdown", report, "--work", os.path.join(a.work, "work"),
           "--sweep-values", "40", "--jobs", "2"]
out = run(command)
print("evaluate.py: %.1f s" % (time.time() - t0))

rows = list(csv.DictReader(open(table)))
by_name = {r["name"]: r for r in rows}
expected = {"roof_box": ("meshes", 0.0), "fandisk": ("meshes", 0.0),
            "fandisk_noise0.5": ("meshes", 0.5), "sphere": ("listed", 0.0),
            "chamfer_box": ("listed", 0.0), "roof_box_noise0.25": ("listed", 0.25)}
check(sorted(by_name) == sorted(expected), "meshes %s" % sorted(by_name))
methods = ["threshold", "dihedral_graphcut", "default"]


def edges_of_off(path):
    tok = open(path).read().split()
    nv, nf = int(tok[1]), int(tok[2])
    k, edges = 4 + 3 * nv, set()
    for _ in range(nf):
        n = int(tok[k])
        ids = [int(x) for x in tok[k + 1:k + 1 + n]]
        k += 1 + n
        edges.update((min(ids[i], ids[(i + 1) % n]), max(ids[i], ids[(i + 1) % n]))
                     for i in range(n))
    return len(edges)


def printed(text, key):
    """A figure of `featurelines evaluate --json` by its label in the text output."""
    name = {"F1": "f1", "AUC": "auc"}.get(key, "partial_auc" if key.startswith("AUC[") else key)
    value = json.loads(text)[name]
    return float("nan") if value is None else value


for name, (dataset, level) in expected.items():
    r = by_name.get(name)
    if r is None:
        continue
    directory = dir_a if dataset == "meshes" else dir_b
    off = os.path.join(directory, name + ".off")
    truth = os.path.join(directory, name + ".edges")
    check(r["dataset"] == dataset and float(r["noise_pct"]) == level,
          "%s: data set %s, noise %s" % (name, r["dataset"], r["noise_pct"]))
    pairs = sum(1 for line in open(truth) if line.strip() and not line.startswith("#"))
    check(int(r["feature_edges"]) == pairs and int(r["edges"]) == edges_of_off(off),
          "%s: %s edges, %s feature edges" % (name, r["edges"], r["feature_edges"]))
    for m in methods:
        check(r["%s_f1" % m] != "", "%s: %s has an F1" % (name, m))
    # the threshold, as the CLI prints it
    text = run([a.cli, "evaluate", off, "--truth", truth, "--method", "threshold",
                "--threads", "1", "--json"])
    for key, column in (("F1", "f1"), ("AUC", "auc"), ("AUC[0,0.01]", "pauc")):
        if column != "f1" and pairs == 0:
            check(r["threshold_" + column] == "", "%s: no %s without feature edges" % (name, key))
            continue
        check(abs(float(r["threshold_" + column]) - printed(text, key)) < 1e-6,
              "%s: threshold %s %s = the CLI's %s" % (name, key, r["threshold_" + column],
                                                      printed(text, key)))

off = os.path.join(dir_a, "fandisk_noise0.5.off")
truth = os.path.join(dir_a, "fandisk_noise0.5.edges")
r = by_name["fandisk_noise0.5"]
for column, method, extra in (("dihedral_graphcut", "dihedral-graphcut", []),
                              ("default", "svm-graphcut",
                               ["--model", model, "--sweep", "extended"])):
    text = run([a.cli, "evaluate", off, "--truth", truth, "--method", method, "--threads", "1",
                "--sweep-values", "40", "--json"] + extra)
    for key, field in (("F1", "f1"), ("AUC", "auc"), ("AUC[0,0.01]", "pauc")):
        check(abs(float(r["%s_%s" % (column, field)]) - printed(text, key)) < 1e-6,
              "fandisk_noise0.5: %s %s %s = the CLI's %s" % (
                  column, key, r["%s_%s" % (column, field)], printed(text, key)))

rb = by_name["roof_box"]
check(float(rb["threshold_auc"]) == 1.0 and float(rb["threshold_pauc"]) == 1.0,
      "clean roof_box: threshold AUC %s, AUC[0,0.01] %s" % (rb["threshold_auc"],
                                                            rb["threshold_pauc"]))
check(float(by_name["fandisk_noise0.5"]["threshold_pauc"]) <
      float(by_name["fandisk"]["threshold_pauc"]) - 0.1,
      "noise lowers the threshold's AUC[0,0.01] on fandisk (%s -> %s)" % (
          by_name["fandisk"]["threshold_pauc"], by_name["fandisk_noise0.5"]["threshold_pauc"]))

# The report's summary rows against the CSV.
text = open(report).read()
labels = {"threshold": "thres.", "dihedral_graphcut": "dih+G", "default": "default"}
for dataset in ("meshes", "listed"):
    section = text.split("## %s:" % dataset, 1)[-1].split("\n## ", 1)[0]
    for level, title in ((0.0, "clean"), (0.25, "noise 0.25 %"), (0.5, "noise 0.5 %")):
        at = [r for r in rows if r["dataset"] == dataset and float(r["noise_pct"]) == level
              and int(r["feature_edges"]) > 0]
        line = re.search(r"^\| %s \|.*$" % re.escape(title), section, re.M)
        if not at:
            check(line is None, "%s: no %s row" % (dataset, title))
            continue
        if line is None:
            check(False, "%s: a %s row" % (dataset, title))
            continue
        cells = [c.strip() for c in line.group(0).strip("|").split("|")]
        check(int(cells[1]) == len(at), "%s %s: %s meshes with feature edges (%d)" % (
            dataset, title, cells[1], len(at)))
        for i, m in enumerate(methods):
            auc, pauc, f1 = [float(x) for x in cells[4 + i].split("/")]
            want = [sum(float(r["%s_%s" % (m, k)]) for r in at) / len(at)
                    for k in ("auc", "pauc", "f1")]
            check(abs(auc - want[0]) < 6e-5 and abs(pauc - want[1]) < 6e-5
                  and abs(f1 - want[2]) < 6e-4,
                  "%s %s %s means %s = CSV %s" % (dataset, title, labels[m], cells[4 + i],
                                                  ["%.4f" % w for w in want]))
        below = sum(float(r["default_f1"]) < float(r["threshold_f1"]) - 0.01 for r in at)
        above = sum(float(r["default_f1"]) > float(r["dihedral_graphcut_f1"]) for r in at)
        check(int(cells[7]) == below and int(cells[8]) == above,
              "%s %s counts %s, %s = CSV %d, %d" % (dataset, title, cells[7], cells[8], below,
                                                    above))
clean_b = re.search(r"^\| clean \|.*$", text.split("## listed:", 1)[-1], re.M).group(0)
cb = by_name["chamfer_box"]
check(clean_b.split("|")[5].strip() == "%.4f / %.4f / %.3f" % (
    float(cb["threshold_auc"]), float(cb["threshold_pauc"]), float(cb["threshold_f1"])),
    "listed, clean: the means are chamfer_box's alone (the sphere is left out): %s"
    % clean_b.split("|")[5].strip())
sha1 = hashlib.sha1(open(model, "rb").read()).hexdigest()
check(sha1 in text, "the report gives the model's sha1 %s" % sha1)
check("scripts/evaluate.py --data" in text and "## Run" in text and "cores" in text,
      "the report gives the command, the machine")
check("| sphere | " in text and "- / - /" in text, "the sphere is listed without AUC")

# --resume: everything stored; then one changed file is evaluated again.
first = open(table).read()
out = run(command + ["--resume"])
lines = [l for l in out.splitlines() if l.startswith("[")]
check(len(lines) == 6 and all(l.endswith("(stored)") for l in lines),
      "--resume reuses the 6 stored results")
check(open(table).read() == first, "--resume gives the same CSV")
os.utime(os.path.join(dir_a, "roof_box.edges"))
out = run(command + ["--resume"])
again = [l for l in out.splitlines() if l.startswith("[") and not l.endswith("(stored)")]
check(len(again) == 1 and "/roof_box " in again[0],
      "--resume evaluates the mesh whose file changed again: %s" % again)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
