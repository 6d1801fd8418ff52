"""Graph Cut ROC through the plugin (pvpython): Graph Cut Edge Labeler (dih+G)
-> Edge Ground Truth -> Graph Cut ROC on Data/fandisk, 200 sweep values; the
AUC, partial AUC and F1 must equal the ones `featurelines evaluate --method
dihedral-graphcut` prints for the same mesh (same filters, same sweep), and
the table must have 202 rows (200 operating points and the two endpoints)
with monotone FPR and TPR."""

import argparse
import json
import os
import subprocess
import sys

from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403

ap = argparse.ArgumentParser()
ap.add_argument("--plugin", required=True)
ap.add_argument("--data", required=True)
ap.add_argument("--temp", required=True)
ap.add_argument("--cli", required=True)
a = ap.parse_args()

LoadPlugin(a.plugin, remote=False, ns=globals())
mesh = OFFReader(FileName=[os.path.join(a.data, "fandisk.off")])
gc = GraphCutEdgeLabeler(Input=mesh)
gc.DataTerm = "Dihedral angle (dih+G)"
gt = EdgeGroundTruth(Input=gc, GroundTruthFile=os.path.join(a.data, "fandisk.edges"))
roc = GraphCutROC(Input=gt)
roc.SweepValues = 200
roc.MaxFPR = 0.01
roc.UpdatePipeline()
table = sm.Fetch(roc)
fd = table.GetFieldData()
got = {k: fd.GetArray(k).GetValue(0) for k in ["AUC", "PartialAUC", "F1"]}

out = json.loads(subprocess.run(
    [a.cli, "evaluate", os.path.join(a.data, "fandisk.off"), "--truth",
     os.path.join(a.data, "fandisk.edges"), "--method", "dihedral-graphcut", "--json"],
    capture_output=True, text=True, check=True).stdout)
want = {"AUC": out["auc"], "PartialAUC": out["partial_auc"], "F1": out["f1"]}
failures = []
for k in want:
    if abs(got[k] - want[k]) > 2e-6:
        failures.append("%s: plugin %.6f, CLI %.6f" % (k, got[k], want[k]))
if table.GetNumberOfRows() != 202:
    failures.append("rows %d, expected 202" % table.GetNumberOfRows())
fpr = table.GetColumnByName("FPR")
tpr = table.GetColumnByName("TPR")
for i in range(1, table.GetNumberOfRows()):
    if fpr.GetValue(i) < fpr.GetValue(i - 1) or tpr.GetValue(i) < tpr.GetValue(i - 1):
        failures.append("not monotone at row %d" % i)
        break
if not (0.9 < got["AUC"] < 1.0):
    failures.append("AUC %s out of range" % got["AUC"])
print("Graph Cut ROC: %s" % got)
if failures:
    sys.exit("FAILED: " + "; ".join(failures))
print("OK")
