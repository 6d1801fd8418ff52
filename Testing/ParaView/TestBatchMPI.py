"""CTest Batch.SerialVsMPI: scripts/featurelines_batch.py over a folder of
meshes, serially with pvbatch and with `mpirun -np 2 pvbatch --symmetric`.
Checks that both runs write the same result files, byte for byte, and the
same summary rows (mesh, edges, feature edges, filter), that the MPI run
shared the meshes between both ranks, and, for the filters the CLI also has,
that each mesh's feature-edge count equals the CLI's."""
import argparse
import csv
import filecmp
import os
import re
import shutil
import subprocess
import sys

parser = argparse.ArgumentParser()
parser.add_argument("--pvbatch", required=True)
parser.add_argument("--mpirun", required=True)
parser.add_argument("--script", required=True)
parser.add_argument("--plugin", required=True)
parser.add_argument("--cli", required=True)
parser.add_argument("--data", required=True)
parser.add_argument("--meshes", required=True, help="comma-separated mesh files in --data")
parser.add_argument("--work", required=True)
parser.add_argument("--filter", default="auto")
args = parser.parse_args()

failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message, flush=True)
    if not condition:
        failures.append(message)


shutil.rmtree(args.work, ignore_errors=True)
inputs = os.path.join(args.work, "meshes")
os.makedirs(inputs)
names = args.meshes.split(",")
for name in names:
    os.symlink(os.path.join(args.data, name), os.path.join(inputs, name))

batch = [args.script, "--plugin", args.plugin, "--input", inputs, "--filter", args.filter]
serial_out = os.path.join(args.work, "serial")
mpi_out = os.path.join(args.work, "mpi")
mpirun = [args.mpirun, "-np", "2"]
if hasattr(os, "geteuid") and os.geteuid() == 0:
    mpirun += ["--allow-run-as-root"]
mpirun += ["--oversubscribe"]
env = dict(os.environ, OMPI_MCA_rmaps_base_oversubscribe="1")
runs = {
    "serial": [args.pvbatch] + batch + ["--output", serial_out],
    "mpi": mpirun + [args.pvbatch, "--symmetric"] + batch + ["--output", mpi_out],
}
for label, command in runs.items():
    print("running:", " ".join(command), flush=True)
    result = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, timeout=240)
    print(result.stdout, flush=True)
    check(result.returncode == 0, "%s run exits 0 (%d)" % (label, result.returncode))
    if result.returncode != 0:
        sys.exit(1)


def read_rows(folder):
    with open(os.path.join(folder, "summary.csv"), newline="") as f:
        return list(csv.DictReader(f))


serial_rows = read_rows(serial_out)
mpi_rows = read_rows(mpi_out)
check([r["mesh"] for r in serial_rows] == sorted(names), "serial summary has every mesh, sorted")
key = ("mesh", "edges", "feature_edges", "filter", "method")
check([tuple(r[k] for k in key) for r in serial_rows] == [tuple(r[k] for k in key) for r in mpi_rows],
      "serial and MPI summaries agree on mesh, edges, feature edges, filter")
check({r["rank"] for r in serial_rows} == {"0"}, "serial run is rank 0 only")
check({r["rank"] for r in mpi_rows} == {"0", "1"}, "MPI run shares the meshes between ranks 0 and 1")
for name in names:
    stem = os.path.splitext(name)[0] + ".vtp"
    a, b = os.path.join(serial_out, stem), os.path.join(mpi_out, stem)
    check(os.path.exists(a) and os.path.exists(b) and filecmp.cmp(a, b, shallow=False),
          "%s identical in the serial and MPI runs" % stem)
for folder in (serial_out, mpi_out):
    leftovers = [f for f in os.listdir(folder) if f.startswith(".")]
    check(not leftovers, "no temporary or per-rank file left in %s (%s)" % (folder, leftovers))
total = sum(int(r["feature_edges"]) for r in serial_rows)
check(total > 0 and all(int(r["feature_edges"]) >= 0 for r in serial_rows),
      "feature edges found (%d in all) and counted on every mesh" % total)

# The filters the CLI runs too: the same counts, mesh by mesh.
cli_methods = {"DihedralAngleThreshold": "threshold", "DihedralHysteresis": "hysteresis"}
method = cli_methods.get(serial_rows[0]["filter"]) or serial_rows[0]["method"]
check(serial_rows[0]["filter"] != "FeatureLines" or method,
      "Feature Lines rows name their method (%s)" % method)
if method:
    for row in serial_rows:
        out = subprocess.run([args.cli, "detect", os.path.join(inputs, row["mesh"]), "-o",
                              os.path.join(args.work, "cli.vtp"), "--method", method],
                             check=True, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                             text=True).stdout
        counts = re.search(r": (\d+) edges, (\d+) feature edges", out)
        check(counts and int(counts.group(1)) == int(row["edges"]),
              "%s: edges equal the CLI's (%s)" % (row["mesh"], row["edges"]))
        check(counts and int(counts.group(2)) == int(row["feature_edges"]),
              "%s: feature edges equal the CLI's %s (%s)"
              % (row["mesh"], method, counts.group(2) if counts else "?"))

print("%d failed" % len(failures))
sys.exit(1 if failures else 0)
