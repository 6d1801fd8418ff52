"""scripts/localisation-bound.py on Data's bracket and noisy copies of it.

The bound is exactly 1 on a copy without noise (every feature edge lies on
the true curves, no other edge does), falls with the noise, and matches
between the printed rows and the CSV; a noisy copy without its source or
with other triangles, and a mesh not named NAME_noiseS.off, are one-line
errors with exit status 2.
"""

import argparse
import csv
import importlib.util
import os
import subprocess
import sys


def load_module(path, name):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def check(condition, message):
    if not condition:
        print("FAIL: " + message)
        sys.exit(1)


def header_lines(path):
    with open(path) as f:
        return [line.rstrip("\n") for line in f if line.startswith("#")]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--script", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    scripts = os.path.dirname(os.path.abspath(a.script))
    sys.path.insert(0, scripts)
    gd = load_module(os.path.join(scripts, "generate_dataset.py"), "generate_dataset")
    os.makedirs(a.work, exist_ok=True)

    V, F = gd.read_off(os.path.join(a.data, "bracket.off"))
    _, FE = gd.read_edges(os.path.join(a.data, "bracket.edges"))
    header = header_lines(os.path.join(a.data, "bracket.edges"))
    gd.write_off(os.path.join(a.work, "bracket.off"), V, F)
    names = []
    for pct in (0.0, 0.25, 0.5):
        name = "bracket_noise%g" % pct
        seed = gd.noise_seed("bracket", pct)
        gd.write_off(os.path.join(a.work, name + ".off"), gd.add_noise(V, pct, seed), F)
        gd.write_noisy_edges(os.path.join(a.work, name + ".edges"), name, "bracket", pct, seed,
                             header, FE)
        names.append(name)
    table = os.path.join(a.work, "bound.csv")
    run = subprocess.run([sys.executable, a.script, "--jobs", "2", "--csv", table, a.work],
                         capture_output=True, text=True)
    print(run.stdout, run.stderr)
    check(run.returncode == 0, "exit status %d" % run.returncode)
    rows = {r["name"]: r for r in csv.DictReader(open(table))}
    check(sorted(rows) == sorted(names), "rows %s" % sorted(rows))
    bound = {n: float(rows[n]["bound_f1"]) for n in names}
    check(bound["bracket_noise0"] == 1.0, "no noise: bound %r, not 1" % bound["bracket_noise0"])
    check(float(rows["bracket_noise0"]["noise_over_edge"]) == 0.0, "no noise: sigma not 0")
    # Measured 0.9949 and 0.8404 (sigma 0.099 and 0.195 mean edge lengths;
    # the noise is seeded, so the figures are exact).
    check(0.985 < bound["bracket_noise0.25"] < 1.0, "0.25 %%: bound %r" % bound["bracket_noise0.25"])
    check(0.83 < bound["bracket_noise0.5"] < 0.85, "0.5 %%: bound %r" % bound["bracket_noise0.5"])
    check(int(rows["bracket_noise0.25"]["feature_edges"]) == len(FE), "feature edge count")
    for n in names:
        check("%s " % n in run.stdout and "bound F1 %.4f" % bound[n] in run.stdout,
              "printed row of " + n)

    # Errors: a noisy copy whose edges header names no source, and one whose
    # triangles are not its source's.
    bad = os.path.join(a.work, "bad")
    os.makedirs(bad, exist_ok=True)
    gd.write_off(os.path.join(bad, "nosource_noise0.1.off"), V, F)
    with open(os.path.join(bad, "nosource_noise0.1.edges"), "w") as f:
        f.write("# no source line\n0 1\n")
    run = subprocess.run([sys.executable, a.script, os.path.join(bad, "nosource_noise0.1.off")],
                         capture_output=True, text=True)
    check(run.returncode == 2 and "no 'noisy copy of SOURCE.off' line" in run.stderr
          and len(run.stderr.strip().splitlines()) == 1, "no source: %r" % run.stderr)
    gd.write_off(os.path.join(bad, "bracket.off"), V, F[::-1])
    gd.write_off(os.path.join(bad, "bracket_noise0.1.off"), V, F)
    gd.write_noisy_edges(os.path.join(bad, "bracket_noise0.1.edges"), "bracket_noise0.1", "bracket",
                         0.1, 1, header, FE)
    run = subprocess.run([sys.executable, a.script, bad + "/bracket_noise0.1.off"],
                         capture_output=True, text=True)
    check(run.returncode == 2 and "triangles differ" in run.stderr
          and len(run.stderr.strip().splitlines()) == 1, "other triangles: %r" % run.stderr)
    run = subprocess.run([sys.executable, a.script, os.path.join(bad, "bracket.off")],
                         capture_output=True, text=True)
    check(run.returncode == 2 and "not a directory or a NAME_noiseS.off file" in run.stderr
          and len(run.stderr.strip().splitlines()) == 1, "a clean mesh given: %r" % run.stderr)
    print("PASS")


if __name__ == "__main__":
    main()
