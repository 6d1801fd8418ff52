"""Threads of the random training parts (scripts/random_parts.py, run by
Debian's /usr/bin/python3 with gmsh and numpy).

Builds two threaded parts (seed 6: an outer thread with root flats; seed
72: an inner thread with sharp roots) twice, with threads (build(...,
threads=True), generate_training_set.py --threaded) and without, and checks
from their B-reps:
  - without threads the part is the same part: the description is the
    threaded one without its thread note (threads draw from a stream of
    their own), and the volume is larger;
  - the thread adds its sharp circles: 4 a groove with a root flat, 3 with
    a sharp root (crest and flank, flank and root), of the described radii
    (the feature length grows by 2 pi n (2 R + k (R -+ depth)), within
    0.5 %);
  - the smallest crease angle of the part is at most the thread's;
  - generate_training_set.py --seeds (how a set of threaded parts is
    generated, docs/dataset.md) refuses a list that is not one of distinct
    non-negative integers, with a one-line message and exit code 2.
"""

import argparse
import math
import re
import subprocess
import sys
import tempfile

ap = argparse.ArgumentParser()
ap.add_argument("--scripts", required=True)
args = ap.parse_args()
sys.path.insert(0, args.scripts)
import gmsh  # noqa: E402
import random_parts as rp  # noqa: E402

NOTE = re.compile(r"(outer|inner) thread of (\d+) grooves on R ([\d.e+-]+), "
                  r"pitch ([\d.e+-]+) depth ([\d.e+-]+), root flat "
                  r"([\d.e+-]+) \(crest ([\d.]+), root ([\d.]+) deg\)")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def built(seed, threads):
    gmsh.model.add("part%d_%d" % (seed, threads))
    summary = {}
    desc = rp.build(seed, summary, threads=threads)
    gmsh.model.remove()
    return desc, summary


gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
for seed, kind, flat in ((6, "outer", True), (72, "inner", False)):
    desc, threaded = built(seed, True)
    plain_desc, plain = built(seed, False)
    m = NOTE.search(desc)
    check(m is not None and m.group(1) == kind,
          "seed %d: an %s thread in '%s'" % (seed, kind, desc))
    if m is None:
        continue
    n, R, p, h, fr = int(m.group(2)), *map(float, m.group(3, 4, 5, 6))
    crest, root = float(m.group(7)), float(m.group(8))
    check((fr > 0) == flat, "seed %d: root flat %g" % (seed, fr))
    note = "; " + desc[m.start():].split("; ")[0]
    check(desc.replace(note, "") == plain_desc,
          "seed %d: without threads the same part: '%s'" % (seed, plain_desc))
    check(plain["volume"] > threaded["volume"],
          "seed %d: volume %.6g without threads > %.6g" % (
              seed, plain["volume"], threaded["volume"]))
    k = 2 if flat else 1
    added = threaded["feature_curves"] - plain["feature_curves"]
    check(added == n * (2 + k),
          "seed %d: %d sharp curves added for %d grooves" % (seed, added, n))
    r_root = R + h if kind == "inner" else R - h
    want = 2 * math.pi * n * (2 * R + k * r_root)
    got = threaded["feature_length"] - plain["feature_length"]
    check(abs(got - want) <= 5e-3 * want,
          "seed %d: sharp length added %.6g, circles %.6g" % (seed, got, want))
    unsigned = [min(a, 180.0 - a) for a in (crest, root)]
    check(threaded["min_crease"] <= min(unsigned) + 0.1,
          "seed %d: smallest crease %.2f <= the thread's %.2f" % (
              seed, threaded["min_crease"], min(unsigned)))
gmsh.finalize()

with tempfile.TemporaryDirectory() as out:
    for bad in ("6,x", "6,6", "-1", ""):
        r = subprocess.run([sys.executable, args.scripts +
                            "/generate_training_set.py", "--out", out,
                            "--seeds", bad], capture_output=True, text=True)
        lines = r.stderr.strip().splitlines()
        check(r.returncode == 2 and "--seeds" in lines[-1],
              "--seeds '%s': exit %d, '%s'" % (bad, r.returncode,
                                               lines[-1] if lines else ""))
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
