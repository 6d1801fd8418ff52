"""Runs a FeatureLines filter over a folder of meshes with pvbatch.

    pvbatch scripts/featurelines_batch.py --plugin FeatureLines.so \\
        --input MESHES/ --output OUT/ [--filter NAME] [--set PROPERTY=VALUE ...]
    mpirun -np 2 pvbatch --symmetric scripts/featurelines_batch.py ...   (same options)

For every mesh (.off, .obj, .vtp, .vtk, .stl, .ply) of --input, sorted by
name, writes OUT/NAME.vtp (every edge with its arrays, inline binary: see
docs/edge-lines-schema.md) and adds a row to OUT/summary.csv:

    mesh,edges,feature_edges,seconds,filter,method,rank

(seconds: the filter's run time, reading excluded; method: the Method of
Feature Lines, empty for the other filters; rank: the MPI process that did
it). Feature Lines runs with Output Mode "All edges" unless --set says
otherwise, so that edges and feature edges are both counted. Progress goes to stdout, one line per mesh.

--filter is the paraview.simple name of a FeatureLines filter (its label
without spaces). The default, "auto", is the full method (FeatureLines) when
the plugin has it, else the best filter it has (see FALLBACK). --set sets a
property of that filter, e.g. --set FeatureAngle=40.

Under MPI (mpirun -np N pvbatch --symmetric: every rank runs this script) the
meshes are dealt round-robin to the ranks; each rank runs its meshes on its
own, so the results are those of the serial run, and rank 0 writes the CSV
once every rank is done. Without --symmetric only rank 0 runs the script and
does every mesh. See docs/paraview.md.
"""
import argparse
import contextlib
import csv
import glob
import os
import signal
import sys
import time

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403 (LoadPlugin adds the plugin's filters here)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkParallelCore import vtkMultiProcessController

# Filters that label edges, best first: the one-shot method, then the
# baselines (paper, table 1).
FALLBACK = ["FeatureLines", "DihedralHysteresis", "DihedralAngleThreshold"]
MESH_EXTENSIONS = (".off", ".obj", ".vtp", ".vtk", ".stl", ".ply")


def parse_value(text):
    """PROPERTY=VALUE value: int, float, comma-separated list, or string."""
    def one(v):
        for kind in (int, float):
            try:
                return kind(v)
            except ValueError:
                pass
        return v
    return [one(v) for v in text.split(",")] if "," in text else one(text)


def choose_filter(name, namespace):
    if name != "auto":
        if name not in namespace:
            raise SystemExit("featurelines_batch: error: the plugin has no filter '%s' (have: %s)"
                             % (name, ", ".join(n for n in FALLBACK if n in namespace)))
        return name
    for candidate in FALLBACK:
        if candidate in namespace:
            return candidate
    raise SystemExit("featurelines_batch: error: the plugin has none of " + ", ".join(FALLBACK))


def make_reader(path):
    """A reader proxy for path: the plugin's OFF reader for .off, ParaView's otherwise."""
    if path.lower().endswith(".off"):
        return globals()["OFFReader"](FileName=[path])
    reader = OpenDataFile(path)
    if reader is None:
        raise RuntimeError("no reader for " + path)
    return reader


def count_feature_edges(lines):
    array = lines.GetCellData().GetArray("FeatureEdge")
    if array is None:
        return -1
    return int((vtk_to_numpy(array) != 0).sum())


@contextlib.contextmanager
def atomic_output(path):
    """Yields a temporary name in path's folder; renames it to path on success.

    On an error or an interrupt the temporary file is removed, so path is
    either the previous file or none, never half written.
    """
    folder, name = os.path.split(path)
    stem, extension = os.path.splitext(name)
    temporary = os.path.join(folder, ".%s.part-%d%s" % (stem, os.getpid(), extension))
    try:
        yield temporary
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)


def run_one(path, filter_name, properties, out_dir):
    """Reads path, runs the filter on it, writes OUT/NAME.vtp; returns a CSV row."""
    reader = make_reader(path)
    algorithm = globals()[filter_name](Input=reader)
    names = algorithm.ListProperties()
    if "OutputMode" in names and "OutputMode" not in properties:
        # Feature Lines: every edge, so that edges and feature edges are counted.
        algorithm.OutputMode = "All edges"
    for key, value in properties.items():
        if key not in names:
            raise SystemExit("featurelines_batch: error: %s has no property %s (has: %s)"
                             % (filter_name, key, ", ".join(names)))
        setattr(algorithm, key, value)
    method = str(algorithm.GetPropertyValue("Method")).strip("'\"") if "Method" in names else ""
    reader.SMProxy.UpdateVTKObjects()
    algorithm.SMProxy.UpdateVTKObjects()
    # The VTK objects behind the proxies run here, in this process, whole
    # (no piece request): the same result on every rank and in serial.
    reader_object = reader.GetClientSideObject()
    filter_object = algorithm.GetClientSideObject()
    reader_object.Update()
    mesh = vtkPolyData.SafeDownCast(reader_object.GetOutputDataObject(0))
    if mesh is None or mesh.GetNumberOfCells() == 0:
        raise RuntimeError("cannot read a mesh from " + path)
    start = time.perf_counter()
    filter_object.Update()
    seconds = time.perf_counter() - start
    lines = vtkPolyData.SafeDownCast(filter_object.GetOutputDataObject(0))
    if lines is None or lines.GetNumberOfCells() == 0:
        raise RuntimeError("%s failed on %s" % (filter_name, path))
    result = vtkPolyData()
    result.ShallowCopy(lines)
    name = os.path.splitext(os.path.basename(path))[0]
    target = os.path.join(out_dir, name + ".vtp")
    with atomic_output(target) as temporary:
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(temporary)
        writer.SetInputData(result)
        writer.SetDataModeToBinary()  # inline: this ParaView cannot read appended data back
        if writer.Write() != 1:
            raise RuntimeError("cannot write " + target)
    Delete(algorithm)
    Delete(reader)
    return {"mesh": os.path.basename(path), "edges": result.GetNumberOfCells(),
            "feature_edges": count_feature_edges(result), "seconds": "%.3f" % seconds,
            "filter": filter_name, "method": method}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plugin", required=True, help="FeatureLines.so")
    parser.add_argument("--input", required=True, help="folder of meshes")
    parser.add_argument("--output", required=True, help="folder of the results")
    parser.add_argument("--filter", default="auto", help="paraview.simple filter name (auto)")
    parser.add_argument("--set", action="append", default=[], metavar="PROPERTY=VALUE",
                        help="filter property (repeatable)")
    parser.add_argument("--csv", default="summary.csv", help="summary file name in --output")
    args = parser.parse_args()

    # SIGTERM unwinds like Ctrl-C, so that atomic_output removes its temporary file.
    signal.signal(signal.SIGTERM, signal.default_int_handler)

    controller = vtkMultiProcessController.GetGlobalController()
    rank = controller.GetLocalProcessId() if controller else 0
    size = controller.GetNumberOfProcesses() if controller else 1

    LoadPlugin(args.plugin, remote=False, ns=globals())
    filter_name = choose_filter(args.filter, globals())
    properties = {}
    for item in args.set:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise SystemExit("featurelines_batch: error: --set wants PROPERTY=VALUE, not " + item)
        properties[key] = parse_value(value)

    meshes = sorted(p for p in glob.glob(os.path.join(args.input, "*"))
                    if p.lower().endswith(MESH_EXTENSIONS))
    if not meshes:
        raise SystemExit("featurelines_batch: error: no mesh in " + args.input)
    os.makedirs(args.output, exist_ok=True)
    mine = meshes[rank::size]
    if rank == 0:
        print("featurelines_batch: %d meshes, filter %s, %d rank(s)" % (len(meshes), filter_name, size),
              flush=True)

    rows = []
    failed = 0
    for k, path in enumerate(mine):
        try:
            row = run_one(path, filter_name, properties, args.output)
        except RuntimeError as error:
            print("[rank %d] %d/%d %s: error: %s" % (rank, k + 1, len(mine), path, error), flush=True)
            failed += 1
            continue
        row["rank"] = rank
        rows.append(row)
        print("[rank %d] %d/%d %s: %d edges, %d feature edges, %s s"
              % (rank, k + 1, len(mine), row["mesh"], row["edges"], row["feature_edges"],
                 row["seconds"]), flush=True)

    # Each rank writes its rows; rank 0 merges them once all are done.
    fields = ["mesh", "edges", "feature_edges", "seconds", "filter", "method", "rank"]
    part = os.path.join(args.output, ".%s.rank%d" % (args.csv, rank))
    with open(part, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writerows(rows)
    if size > 1:
        controller.Barrier()
    if rank == 0:
        merged = []
        for r in range(size):
            name = os.path.join(args.output, ".%s.rank%d" % (args.csv, r))
            with open(name, newline="") as f:
                merged.extend(csv.DictReader(f, fieldnames=fields))
            os.remove(name)
        merged.sort(key=lambda row: row["mesh"])
        with atomic_output(os.path.join(args.output, args.csv)) as temporary:
            with open(temporary, "w", newline="") as f:
                writer = csv.DictWriter(f, fieldnames=fields)
                writer.writeheader()
                writer.writerows(merged)
        print("featurelines_batch: wrote %d results and %s (%d failed)"
              % (len(merged), os.path.join(args.output, args.csv), len(meshes) - len(merged)),
              flush=True)
        # Failures on other ranks show as missing rows.
        failed = len(meshes) - len(merged)
    if size > 1:
        controller.Barrier()
    return 1 if failed else 0


if __name__ == "__main__":
    # Only a failure leaves through sys.exit: under MPI, a rank that exits
    # that way skips MPI_Finalize, which makes mpirun fail, as it should. On
    # success the script ends normally and pvbatch finalizes MPI.
    if main() != 0:
        sys.exit(1)
