"""The clean-part rule on a part of curved surfaces (run by Debian's
/usr/bin/python3 with gmsh and numpy; docs/graph-cut.md, "Clean-part
creases").

Generates training part rp0243 with threads (scripts/generate_training_set.py
--seeds 243 --threaded: a shaft with a chamfered rim and a 9-groove thread,
33-degree crests), its Delaunay mesh rp0243_m0 (27,456 edges, 1,322
feature edges; 3.3 % of its edges exactly flat, 9.9 % flat: below the 10 % of
flat edges that made a part clean before exactly flat ones counted), and
checks with the CLI that the default method (svm-graphcut, the shipped
model) is not below the 30-degree threshold's F1 - 0.01 on it (0.711 and
0.711; 0.138 when the part was not taken for clean).
"""

import argparse
import json
import os
import shutil
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--generator", required=True)
ap.add_argument("--cli", required=True)
ap.add_argument("--out", required=True)
args = ap.parse_args()

shutil.rmtree(args.out, ignore_errors=True)
subprocess.run([sys.executable, args.generator, "--out", args.out, "--seeds",
                "243", "--threaded"], check=True, stdout=subprocess.DEVNULL)
mesh = os.path.join(args.out, "rp0243_m0")
header = open(mesh + ".edges").read()
if "outer thread of 9 grooves" not in header:
    print("FAIL: rp0243 has no 9-groove thread:",
          [l for l in header.splitlines() if l.startswith("# part")])
    sys.exit(1)


def f1(method):
    out = subprocess.run([args.cli, "evaluate", mesh + ".off", "--truth",
                          mesh + ".edges", "--method", method, "--json",
                          "--sweep-values", "2", "--threads", "2"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)["f1"]


default, threshold = f1("svm-graphcut"), f1("threshold")
ok = default >= threshold - 0.01
print("%s default F1 %.4f, threshold F1 %.4f" % ("ok  " if ok else "FAIL",
                                                 default, threshold))
sys.exit(0 if ok else 1)
