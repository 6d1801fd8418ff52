"""pvpython test: the plugin loads from the build tree and each foundation
filter runs through paraview.simple on a mesh from Data/, with its output
checked against numbers computed here from the output arrays."""
import argparse
import os
import subprocess
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtk.numpy_interface import dataset_adapter as dsa
import numpy as np

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", required=True)
parser.add_argument("--temp", required=True)
parser.add_argument("--cli", required=True)
args = parser.parse_args()

failures = []
passes = []
# fl::DefaultTangentPlaneSampleBudget (Filters/flTangentPlaneAngle.h).
SAMPLE_BUDGET = 512


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    (passes if condition else failures).append(message)


LoadPlugin(args.plugin, remote=False, ns=globals())
mesh_file = os.path.join(args.data, "bracket.off")
truth_file = os.path.join(args.data, "bracket.edges")

opened = OpenDataFile(mesh_file)
check(opened is not None and opened.GetXMLName() == "OFFReader",
      "ParaView's file dialog opens .off with the OFF Reader")
reader = OFFReader(FileName=[mesh_file])
mesh = servermanager.Fetch(reader)
check(mesh.GetNumberOfPolys() > 1000, "OFF Reader reads %d triangles" % mesh.GetNumberOfPolys())

threshold = DihedralAngleThreshold(Input=reader, FeatureAngle=30.0)
out = dsa.WrapDataObject(servermanager.Fetch(threshold))
angle = out.CellData["DihedralAngle"]
etype = out.CellData["EdgeType"]
feature = out.CellData["FeatureEdge"]
check(out.GetNumberOfPoints() == mesh.GetNumberOfPoints(), "threshold keeps the mesh's points")
check(out.GetNumberOfCells() == 3 * mesh.GetNumberOfPolys() // 2,
      "one line per edge of a closed mesh (%d lines)" % out.GetNumberOfCells())
expected = (angle >= 30.0) | (etype != 0)
check(np.array_equal(feature.astype(bool), expected), "FeatureEdge == (DihedralAngle >= 30)")
check(np.array_equal(out.CellData["FeatureScore"], angle), "FeatureScore is the dihedral angle")
n_threshold = int(feature.sum())

hysteresis = DihedralHysteresis(Input=reader, HighAngle=40.0, LowAngle=20.0)
hys = dsa.WrapDataObject(servermanager.Fetch(hysteresis))
hf = hys.CellData["FeatureEdge"].astype(bool)
check(np.all(hf[(angle >= 40.0)]), "hysteresis keeps every seed")
check(not np.any(hf[(angle < 20.0) & (etype == 0)]), "hysteresis never takes an edge below low")
check(int(hf.sum()) >= int(((angle >= 40.0) | (etype != 0)).sum()), "hysteresis >= its seeds")

noise = MeshNoise(Input=reader, Sigma=0.5, Seed=3, Normalize=1)
noisy = dsa.WrapDataObject(servermanager.Fetch(noise))
pts = noisy.Points
size = pts.max(axis=0) - pts.min(axis=0)
check(abs(size.max() - 1.0) < 0.05, "normalised noisy mesh has a largest side near 1 (%.3f)" % size.max())
check(noisy.GetNumberOfCells() == mesh.GetNumberOfCells(), "noise keeps the cells")
on_noisy = dsa.WrapDataObject(servermanager.Fetch(DihedralAngleThreshold(Input=noise)))
check(int(on_noisy.CellData["FeatureEdge"].sum()) > n_threshold,
      "noise adds false positives to the threshold (%d > %d)"
      % (int(on_noisy.CellData["FeatureEdge"].sum()), n_threshold))

truth = EdgeGroundTruth(Input=reader, GroundTruthFile=truth_file)
gt = dsa.WrapDataObject(servermanager.Fetch(truth)).CellData["GroundTruth"]
listed = sum(1 for line in open(truth_file) if line.split("#")[0].strip())
check(int(gt.sum()) == listed, "GroundTruth marks the %d edges of the file" % listed)

# A .vtp written by the CLI loads in this ParaView (inline binary data).
vtp = os.path.join(args.temp, "bracket-cli.vtp")
subprocess.run([args.cli, "detect", mesh_file, "-o", vtp, "--all-edges", "--method", "threshold"],
               check=True, capture_output=True)
back = dsa.WrapDataObject(servermanager.Fetch(XMLPolyDataReader(FileName=[vtp])))
check(back.GetNumberOfCells() == out.GetNumberOfCells(), "CLI .vtp reads back in ParaView")
check(np.array_equal(back.CellData["FeatureEdge"], feature), "CLI and filter agree edge for edge")

# SVM Trainer and SVM Edge Classifier (Plugin/SVMTrainer.xml, Plugin/SVMEdgeClassifier.xml): train on two Data
# meshes through paraview.simple, classify the bracket, check the arrays and
# the AUC of d(e) computed here.
def auc(score, truth):
    """ROC AUC with ties counted half (Mann-Whitney)."""
    order = np.argsort(score, kind="mergesort")
    ranks = np.empty(len(score))
    s = score[order]
    i = 0
    while i < len(s):
        j = i
        while j + 1 < len(s) and s[j + 1] == s[i]:
            j += 1
        ranks[order[i:j + 1]] = 0.5 * (i + j) + 1.0
        i = j + 1
    pos = truth.astype(bool)
    n1, n0 = pos.sum(), (~pos).sum()
    return (ranks[pos].sum() - n1 * (n1 + 1) / 2.0) / (n1 * n0)


model_file = os.path.join(args.temp, "pvpython-svm.model")
if os.path.exists(model_file):
    os.remove(model_file)
training = []
for name in ("chamfer_box", "roof_box"):
    r = OFFReader(FileName=[os.path.join(args.data, name + ".off")])
    training.append(EdgeGroundTruth(Input=EdgeFeatureVector(Input=r),
                                    GroundTruthFile=os.path.join(args.data, name + ".edges")))
trainer = SVMTrainer(Input=training, OutputFile=model_file, Folds=3,
                     Log2CRange=[1, 5, 4], Log2GammaRange=[-5, -3, 2])
grid = servermanager.Fetch(trainer)
check(os.path.exists(model_file), "SVM Trainer writes the model file")
check(grid.GetNumberOfRows() == 4, "SVM Trainer's table has one row per grid point (%d)"
      % grid.GetNumberOfRows())
cv_auc = grid.GetFieldData().GetArray("CrossValidatedAUC").GetValue(0)
check(0.9 < cv_auc <= 1.0, "cross-validated AUC of the trained model %.4f" % cv_auc)
creased_file = os.path.join(args.temp, "pvpython-svm-creased.model")
creased = SVMTrainer(Input=training, OutputFile=creased_file, Folds=3, SamplesPerMesh=100,
                     CreasedShare=0.5, Log2CRange=[1, 1, 2], Log2GammaRange=[-3, -3, 2])
creased.UpdatePipeline()
creased_header = open(creased_file).read() if os.path.exists(creased_file) else ""
check("creased_share = 0.5\n" in creased_header and "training_set_samples = 200\n" in creased_header,
      "SVM Trainer's Creased Share is recorded in the model")
bracket_features = EdgeFeatureVector(Input=reader)
classifier = SVMEdgeClassifier(Input=bracket_features, ModelFile=model_file, Bias=-0.25)
svm = dsa.WrapDataObject(servermanager.Fetch(classifier))
d = np.asarray(svm.CellData["SVMDecision"])
svm_type = np.asarray(svm.CellData["EdgeType"])
check(len(d) == out.GetNumberOfCells(), "SVM Edge Classifier: one decision per edge")
check(np.array_equal(svm.CellData["FeatureScore"], d), "FeatureScore is SVMDecision")
check(np.array_equal(svm.CellData["FeatureEdge"].astype(bool), (d > -0.25) | (svm_type != 0)),
      "FeatureEdge == (d(e) > Bias)")
svm_truth = dsa.WrapDataObject(servermanager.Fetch(
    EdgeGroundTruth(Input=classifier, GroundTruthFile=truth_file))).CellData["GroundTruth"]
svm_auc = auc(d, np.asarray(svm_truth))
check(svm_auc > 0.85, "AUC of d(e) on the unseen bracket (2 training meshes) %.4f" % svm_auc)
default_model = os.path.join(args.data, "featurelines-default.model")
if os.path.exists(default_model):
    # The features the shipped model was trained on (as vtkFeatureLines'
    # MatchModel picks them): its names say which variant.
    shipped_text = open(default_model).read()
    shipped_degrees = " dihedral_deg\n" in shipped_text
    shipped_context = " local_median_dihedral_deg\n" in shipped_text
    check(shipped_degrees and shipped_context,
          "the shipped model is trained on the Edge Feature Vector's defaults (degrees, local context)")
    shipped_features = EdgeFeatureVector(
        Input=reader, AngleEncoding="Degrees" if shipped_degrees else "Cosine",
        MeshContext=1 if shipped_context else 0)
    default = dsa.WrapDataObject(servermanager.Fetch(
        SVMEdgeClassifier(Input=shipped_features)))
    dd = np.asarray(default.CellData["SVMDecision"])
    used = default.GetFieldData().GetAbstractArray("ModelFile").GetValue(0)
    check(os.path.samefile(used, default_model),
          "with no model file the classifier uses the shipped model (%s)" % used)
    check(auc(dd, np.asarray(svm_truth)) > 0.97, "shipped model on the bracket: AUC %.4f"
          % auc(dd, np.asarray(svm_truth)))

# Edge Feature Vector (Plugin/EdgeFeatureVector.xml): by default the 44
# named components of the invariant set (angles in degrees, scales in % of
# the radius of gyration, dimensionless curvatures, then the mesh context);
# with Angle Encoding Cosine and Mesh Context off 43 cosines, and with the
# paper's scales, reference and curvature settings the paper's 43. Checked
# against the DihedralAngle, EdgeType and TangentPlaneAngle arrays here.
from vtkmodules.util.numpy_support import vtk_to_numpy  # dsa reshapes 9 components to 3x3
efv = EdgeFeatureVector(Input=reader)
check(efv.AngleEncoding == "Degrees" and efv.MeshContext == 1,
      "Edge Feature Vector defaults: Angle Encoding Degrees, Mesh Context on")
efv_data = servermanager.Fetch(efv)
efv_array = efv_data.GetCellData().GetArray("EdgeFeatures")
check(efv_array is not None and efv_array.GetNumberOfComponents() == 44,
      "Edge Feature Vector writes 44 EdgeFeatures components by default")
efv_names = [efv_array.GetComponentName(i) for i in range(efv_array.GetNumberOfComponents())]
check(efv_names[:4] == ["dihedral_deg", "opposite_vertex_normals_deg",
                        "max_dihedral_at_vertices_deg", "normal_variation_deg"]
      and efv_names[4] == "tpa_02_rg_deg" and efv_names[12] == "tpa_18_rg_deg"
      and efv_names[13] == "kmin_01_rg_abs_kr" and efv_names[42] == "saliency_12_rg_abs_kr"
      and efv_names[43] == "local_median_dihedral_deg",
      "degree features are named in the documented order")
efv_values = vtk_to_numpy(efv_array)
efv_dihedral = vtk_to_numpy(efv_data.GetCellData().GetArray("DihedralAngle"))
efv_type = vtk_to_numpy(efv_data.GetCellData().GetArray("EdgeType"))
efv_tpa = vtk_to_numpy(efv_data.GetCellData().GetArray("TangentPlaneAngle"))
check(efv_tpa.shape == (efv_data.GetNumberOfCells(), 9), "TangentPlaneAngle has 9 scales")
check(np.allclose(efv_values[:, 0], efv_dihedral, rtol=0, atol=1e-9),
      "dihedral_deg == DihedralAngle")
check(np.allclose(efv_values[:, 4:13], efv_tpa, rtol=0, atol=1e-9),
      "tpa_XX_deg == TangentPlaneAngle")
# local_median_dihedral_deg by its definition: the median (upper middle)
# interior DihedralAngle of the edges touching the edge's endpoints or their
# neighbours, from the edge lines' own connectivity.
efv_lines = vtk_to_numpy(efv_data.GetLines().GetConnectivityArray()).reshape(-1, 2)
vertex_edges = {}
for e, (a, b) in enumerate(efv_lines.tolist()):
    vertex_edges.setdefault(a, []).append(e)
    vertex_edges.setdefault(b, []).append(e)
local_ok = 0
for e, (a, b) in enumerate(efv_lines.tolist()):
    near = {a, b}
    for v in (a, b):
        near.update(x for f in vertex_edges[v] for x in efv_lines[f].tolist())
    ring = sorted({f for v in near for f in vertex_edges[v] if efv_type[f] == 0})
    angles = sorted(efv_dihedral[f] for f in ring)
    local_ok += int(efv_values[e, 43] == angles[len(angles) // 2])
check(local_ok == len(efv_lines),
      "local_median_dihedral_deg is the median interior DihedralAngle around each edge "
      "(%d of %d)" % (local_ok, len(efv_lines)))
check(efv_data.GetFieldData().GetAbstractArray("EdgeFeaturesAngleEncoding").GetValue(0) == "degrees"
      and efv_data.GetFieldData().GetArray("EdgeFeaturesMeshContext").GetValue(0) == 1
      and efv_data.GetFieldData().GetArray("EdgeFeaturesLocalContext").GetValue(0) == 1,
      "field data EdgeFeaturesAngleEncoding degrees, EdgeFeaturesMeshContext 1, "
      "EdgeFeaturesLocalContext 1")
check(efv_data.GetFieldData().GetArray("EdgeFeaturesVersion").GetValue(0) == 1,
      "EdgeFeaturesVersion is 1")
def optional_features(prop, label, field):
    """Checks that the Edge Feature Vector's option prop is off by default
    (field data field 0) and returns the EdgeFeatures array and its values
    with it on."""
    check(getattr(efv, prop) == 0
          and efv_data.GetFieldData().GetArray(field).GetValue(0) == 0,
          "%s off by default, %s 0" % (label, field))
    data = servermanager.Fetch(EdgeFeatureVector(Input=reader, **{prop: 1}))
    array = data.GetCellData().GetArray("EdgeFeatures")
    return data, array, vtk_to_numpy(array)


# Parallel Crease (off by default): one more component before the mesh
# context. The bracket's creases lie between planes: most of its crease
# edges (>= 60 degrees, interior) have no parallel crease at their opposite
# vertices; border edges have 180.
_, parallel_array, parallel_values = optional_features(
    "ParallelCrease", "Parallel Crease", "EdgeFeaturesParallelCrease")
creases = (efv_type == 0) & (efv_dihedral >= 60)
isolated = np.mean(parallel_values[creases, 43] == 0)
check(parallel_array.GetNumberOfComponents() == 45
      and parallel_array.GetComponentName(43) == "parallel_crease_deg"
      and np.array_equal(parallel_values[:, 44], efv_values[:, 43])
      and creases.sum() > 100 and isolated > 0.5
      and np.all(parallel_values[efv_type != 0, 43] == 180),
      "Parallel Crease: parallel_crease_deg 0 on %.0f %% of the bracket's creases, 180 on "
      "borders" % (100 * isolated))
# Mean-Normal Angle (off by default): three more components before the
# mesh context, mna_02/04/06_rg_deg. The bracket is clean and its creases
# lie between planes: on most crease edges (>= 60 degrees, interior) the
# mean normals of the two sides meet at the crease's angle, as the
# tangent-plane angle does; border edges have 180.
mean_data, mean_array, mean_values = optional_features(
    "MeanNormalAngle", "Mean-Normal Angle", "EdgeFeaturesMeanNormalAngle")
agree = np.mean(np.abs(mean_values[creases, 43] - efv_tpa[creases, 0]) < 2.0)
check(mean_array.GetNumberOfComponents() == 47
      and [mean_array.GetComponentName(i) for i in (43, 44, 45)]
      == ["mna_02_rg_deg", "mna_04_rg_deg", "mna_06_rg_deg"]
      and np.array_equal(mean_values[:, 46], efv_values[:, 43])
      and np.array_equal(mean_values[:, :43], efv_values[:, :43])
      and agree > 0.5 and np.all(mean_values[efv_type != 0, 43] == 180)
      and mean_data.GetFieldData().GetArray("EdgeFeaturesMeanNormalAngle").GetValue(0) == 1,
      "Mean-Normal Angle: mna_02_rg_deg within 2 degrees of tpa_02_rg_deg on %.0f %% of the "
      "bracket's creases, 180 on borders" % (100 * agree))
# Tangent Plane Sample Budget: the default's spheres hold fewer triangles
# than the budget on the bracket (exact but for the flat spheres, within
# their tolerance, fl::DefaultTangentPlaneFlatTolerance); a budget of 8
# samples them.
check(efv.TangentPlaneSampleBudget == SAMPLE_BUDGET
      and efv_data.GetFieldData().GetArray("EdgeFeaturesTangentPlaneSampleBudget").GetValue(0)
      == SAMPLE_BUDGET, "Tangent Plane Sample Budget %d by default, in the field data" % SAMPLE_BUDGET)
efv.TangentPlaneSampleBudget = 0
exact_tpa = vtk_to_numpy(servermanager.Fetch(efv).GetCellData().GetArray("TangentPlaneAngle"))
efv.TangentPlaneSampleBudget = 8
sampled_tpa = vtk_to_numpy(servermanager.Fetch(efv).GetCellData().GetArray("TangentPlaneAngle"))
efv.TangentPlaneSampleBudget = SAMPLE_BUDGET
check(np.max(np.abs(exact_tpa - efv_tpa)) <= 0.01 and not np.array_equal(sampled_tpa, efv_tpa)
      and np.mean(np.abs(sampled_tpa - efv_tpa)) < 2.0,
      "budget 0 within 0.01 degrees of the default on the bracket (max %.2g); budget 8 samples "
      "(mean change %.3f degrees)"
      % (np.max(np.abs(exact_tpa - efv_tpa)), np.mean(np.abs(sampled_tpa - efv_tpa))))

efv.AngleEncoding = "Cosine"
efv.MeshContext = 0
paper_data = servermanager.Fetch(efv)
paper_array = paper_data.GetCellData().GetArray("EdgeFeatures")
check(paper_array.GetNumberOfComponents() == 43,
      "Angle Encoding Cosine, Mesh Context off: 43 components")
paper_names = [paper_array.GetComponentName(i) for i in range(43)]
check(paper_names[:4] == ["cos_dihedral", "cos_opposite_vertex_normals",
                          "min_cos_dihedral_at_vertices", "normal_variation"]
      and paper_names[4] == "cos_tpa_02_rg" and paper_names[13] == "kmin_01_rg_abs_kr"
      and paper_names[42] == "saliency_12_rg_abs_kr",
      "cosine features are named in the documented order")
paper_values = vtk_to_numpy(paper_array)
check(np.allclose(paper_values[:, 0], np.cos(np.radians(efv_dihedral)), atol=1e-9),
      "cos_dihedral == cos(DihedralAngle)")
check(np.allclose(paper_values[:, 4:13], np.cos(np.radians(efv_tpa)), atol=1e-9),
      "cos_tpa_XX == cos(TangentPlaneAngle)")
check(np.allclose(np.degrees(np.arccos(np.clip(paper_values[:, 1], -1, 1))), efv_values[:, 1],
                  rtol=0, atol=1e-5),
      "opposite_vertex_normals_deg == acos(cos_opposite_vertex_normals)")
check(np.array_equal(paper_values[:, 13:43], efv_values[:, 13:43]),
      "curvature and saliency do not depend on the angle encoding")
check(paper_data.GetFieldData().GetAbstractArray("EdgeFeaturesAngleEncoding").GetValue(0) == "cosine"
      and paper_data.GetFieldData().GetArray("EdgeFeaturesMeshContext").GetValue(0) == 0,
      "field data EdgeFeaturesAngleEncoding cosine, EdgeFeaturesMeshContext 0")
# The paper's settings: its scales, reference and curvatures per unit length.
efv.ScaleReference = "Smallest bounding-box side"
efv.TangentPlaneScales = [4, 7, 10, 13, 16, 19, 22, 25, 28]
efv.CurvatureScales = [1, 5, 9, 13, 17]
efv.ScaleFreeCurvature = 0
efv.CurvatureBallArea = "Mesh area in the ball"
efv.CurvatureMinimumRadiusFactor = 3
efv.AbsoluteCurvatures = 0
paper_array = servermanager.Fetch(efv).GetCellData().GetArray("EdgeFeatures")
paper_names = [paper_array.GetComponentName(i) for i in range(paper_array.GetNumberOfComponents())]
check(len(paper_names) == 43 and paper_names[4] == "cos_tpa_04" and paper_names[13] == "kmin_01"
      and paper_names[37] == "kmax_minus_kmin_17" and paper_names[42] == "saliency_17",
      "the paper's settings give the paper's 43 names in the documented order")
efv.CurvatureScales = [2, 8]
efv_small = servermanager.Fetch(efv).GetCellData().GetArray("EdgeFeatures")
check(efv_small.GetNumberOfComponents() == 4 + 9 + 10 + 2
      and efv_small.GetComponentName(4 + 9 + 10 + 1) == "saliency_08",
      "Curvature Scales [2, 8] give 25 components ending with saliency_08")

# Tangent Plane Angle (Plugin/TangentPlaneAngle.xml): on a triangulated Box
# source the angle is 90 on the box's edges and 0 elsewhere at every scale;
# on the noisy bracket it separates the ground-truth edges much better than
# the dihedral angle; the CLI's features command gives the same numbers.
def cell_array(data, name):
    """A cell array as an (n, components) numpy array (dsa would make 9
    components a 3x3 tensor)."""
    array = data.GetCellData().GetArray(name)
    return np.array([array.GetTuple(i) for i in range(array.GetNumberOfTuples())])


box = Triangulate(Input=Box(XLength=1.0, YLength=0.8, ZLength=0.6))
tpa_box = TangentPlaneAngle(Input=box)
check(list(tpa_box.Scales) == [4, 7, 10, 13, 16, 19, 22, 25, 28] and tpa_box.ScaleReference == "Smallest bounding-box side"
      and abs(tpa_box.AcceptanceAngle - 23.0) < 1e-12, "Tangent Plane Angle defaults are the paper's")
tb = dsa.WrapDataObject(servermanager.Fetch(tpa_box))
tb_angle = cell_array(tb, "TangentPlaneAngle")
tb_array = tb.GetCellData().GetArray("TangentPlaneAngle")
check(tb_angle.shape[1] == 9 and tb_array.GetComponentName(0) == "4%"
      and tb_array.GetComponentName(8) == "28%",
      "TangentPlaneAngle has 9 components named 4%..28%")
creases = np.asarray(tb.CellData["DihedralAngle"]) > 45.0
check(int(creases.sum()) == 12 and len(creases) == 18, "the box has %d crease edges" % int(creases.sum()))
check(np.allclose(tb_angle[creases], 90.0, atol=1e-9) and np.allclose(tb_angle[~creases], 0.0, atol=1e-9),
      "box: 90 on its edges, 0 elsewhere, at every scale")

noisy_bracket = MeshNoise(Input=reader, Sigma=0.5, Seed=3, Normalize=1)
tpa_noisy = TangentPlaneAngle(Input=noisy_bracket)
tn = dsa.WrapDataObject(servermanager.Fetch(tpa_noisy))
tn_truth = dsa.WrapDataObject(servermanager.Fetch(
    EdgeGroundTruth(Input=tpa_noisy, GroundTruthFile=truth_file))).CellData["GroundTruth"].astype(bool)
tn_large = cell_array(tn, "TangentPlaneAngle")[:, 8]
tn_dihedral = np.asarray(tn.CellData["DihedralAngle"])
normal_edges = ~tn_truth & (np.asarray(tn.CellData["EdgeType"]) == 0)


def separation(score):
    """Fraction of (feature, normal) edge pairs ordered right (the ROC AUC)."""
    order = np.argsort(score, kind="mergesort")
    ranks = np.empty(len(score))
    ranks[order] = np.arange(1, len(score) + 1)
    n1 = int(tn_truth.sum())
    return (ranks[tn_truth].sum() - n1 * (n1 + 1) / 2.0) / (n1 * int((~tn_truth).sum()))


auc_tpa, auc_dih = separation(tn_large), separation(tn_dihedral)
check(auc_tpa > 0.92 and auc_tpa > auc_dih + 0.03,
      "noisy bracket: AUC of TangentPlaneAngle at 28%% %.4f > dihedral %.4f" % (auc_tpa, auc_dih))
check(np.median(tn_large[normal_edges]) < 0.5 * np.median(tn_dihedral[normal_edges]),
      "noisy bracket: median on normal edges %.2f (tangent plane) < half of %.2f (dihedral)"
      % (np.median(tn_large[normal_edges]), np.median(tn_dihedral[normal_edges])))

tpa_mean = TangentPlaneAngle(Input=reader, Scales=[3, 6], ScaleReference="Mean edge length",
                             RetestRejected=0)
tm = dsa.WrapDataObject(servermanager.Fetch(tpa_mean))
tm_array = tm.GetCellData().GetArray("TangentPlaneAngle")
check(tm_array.GetNumberOfComponents() == 2 and tm_array.GetComponentName(1) == "6x",
      "Scales and Scale Reference (mean edge length) reach the filter")
# The command's default feature set is approximate (flat spheres within
# 0.01 degrees, docs/features.md); exact, it is the filter to the bit.
features_vtp = os.path.join(args.temp, "bracket-features.vtp")
fb_tpa = {}
for exact in (True, False):
    subprocess.run([args.cli, "features", mesh_file, "-o", features_vtp, "--scales", "3,6",
                    "--reference", "mean-edge", "--no-retest"]
                   + (["--exact-features"] if exact else []), check=True, capture_output=True)
    fb = dsa.WrapDataObject(servermanager.Fetch(XMLPolyDataReader(FileName=[features_vtp])))
    fb_tpa[exact] = cell_array(fb, "TangentPlaneAngle")
check(np.array_equal(fb_tpa[True], cell_array(tm, "TangentPlaneAngle"))
      and np.max(np.abs(fb_tpa[False] - fb_tpa[True])) <= 0.01,
      "featurelines features --exact-features and the filter agree edge for edge, the "
      "default within 0.01 degrees")

# Graph Cut Edge Labeler and Feature Lines (Plugin/GraphCutEdgeLabeler.xml,
# Plugin/FeatureLines.xml):
# the energy of equation (1) recomputed here from the output arrays equals
# the GraphCutEnergy field; Feature Lines gives the labeler's labels, its
# polylines cover the feature edges, and the CLI writes the same polylines.
labeler = GraphCutEdgeLabeler(Input=reader, DataTerm="Dihedral angle (dih+G)")
check(labeler.DihedralMu == 2.0 and labeler.DihedralBeta == 1e-3 and labeler.SVMMu == 0.1
      and labeler.SVMBeta == 0.0 and labeler.DihedralLambda == 15.0 and labeler.SVMSigma == 10.0,
      "Graph Cut Edge Labeler defaults are the paper's for each data term")
gcd = servermanager.Fetch(labeler)
gc = dsa.WrapDataObject(gcd)
gc_label = np.asarray(gc.CellData["FeatureEdge"]).astype(int)
gc_theta = np.radians(np.asarray(gc.CellData["DihedralAngle"]))
gc_type = np.asarray(gc.CellData["EdgeType"])
check(np.array_equal(gc.CellData["FeatureScore"], gc.CellData["DihedralAngle"]),
      "dih+G: FeatureScore stays the dihedral angle")
conn = vtk_to_numpy(gcd.GetLines().GetConnectivityArray()).reshape(-1, 2)
points = np.asarray(gc.Points)
incident = {}
for e, (a, b) in enumerate(conn):
    incident.setdefault(a, []).append(e)
    incident.setdefault(b, []).append(e)
pairs, turning = [], []
for v, es in incident.items():
    for i in range(len(es)):
        for j in range(i + 1, len(es)):
            a = conn[es[i]][1] if conn[es[i]][0] == v else conn[es[i]][0]
            b = conn[es[j]][1] if conn[es[j]][0] == v else conn[es[j]][0]
            u, w = points[a] - points[v], points[b] - points[v]
            cos_uw = np.dot(u, w) / (np.linalg.norm(u) * np.linalg.norm(w))
            pairs.append((es[i], es[j]))
            turning.append(np.pi - np.arccos(np.clip(cos_uw, -1.0, 1.0)))
pairs, turning = np.array(pairs), np.array(turning)
theta_true = np.radians(65.0)
data = np.where(gc_label == 1, (2 * theta_true - gc_theta) ** 2, gc_theta ** 2)
la, lb = gc_label[pairs[:, 0]], gc_label[pairs[:, 1]]
alpha = np.exp(-15.0 * (np.abs(np.cos(gc_theta[pairs[:, 0]]) - np.cos(gc_theta[pairs[:, 1]])) / 10.0
                        + 1.0 - np.cos(turning)))
eh = np.where(la != lb, 0.0, np.where(la == 0, 1e-3, alpha))
energy = data.sum() - 2.0 * 2.0 * eh.sum()  # mu = 2, each unordered pair twice
reported = gcd.GetFieldData().GetArray("GraphCutEnergy").GetValue(0)
check(abs(energy - reported) < 1e-9 * abs(energy),
      "dih+G: energy recomputed here %.6f == GraphCutEnergy %.6f (%d pairs)"
      % (energy, reported, len(pairs)))
check(np.all(gc_label[gc_type != 0] == 1), "dih+G: border and non-manifold edges are features")
threshold_65 = ((np.degrees(gc_theta) >= 65.0) | (gc_type != 0)).astype(int)
data_65 = np.where(threshold_65 == 1, (2 * theta_true - gc_theta) ** 2, gc_theta ** 2)
ta, tb_ = threshold_65[pairs[:, 0]], threshold_65[pairs[:, 1]]
eh_65 = np.where(ta != tb_, 0.0, np.where(ta == 0, 1e-3, alpha))
check(data_65.sum() - 4.0 * eh_65.sum() >= energy - 1e-9 * abs(energy),
      "dih+G: its energy is not above the threshold's at theta_true")

one_shot = FeatureLines(Input=reader, Method="dihedral-graphcut", OutputMode="All edges")
check(one_shot.Method == "dihedral-graphcut", "Feature Lines: method by name")
fl_all = dsa.WrapDataObject(servermanager.Fetch(one_shot))
check(np.array_equal(np.asarray(fl_all.CellData["FeatureEdge"]), gc_label),
      "Feature Lines (dihedral-graphcut, all edges) == Graph Cut Edge Labeler")
one_shot.OutputMode = "Feature edges"
fl_edges = servermanager.Fetch(one_shot)
check(fl_edges.GetNumberOfCells() == int(gc_label.sum()),
      "Feature Lines feature edges: %d lines" % fl_edges.GetNumberOfCells())
one_shot.OutputMode = "Polylines"
fl_poly_data = servermanager.Fetch(one_shot)
fl_poly = dsa.WrapDataObject(fl_poly_data)
n_lines = fl_poly_data.GetNumberOfCells()
lengths = np.linalg.norm(points[conn[:, 0]] - points[conn[:, 1]], axis=1)
check(np.array_equal(np.asarray(fl_poly.CellData["FeatureLineId"]), np.arange(n_lines))
      and int(np.asarray(fl_poly.CellData["FeatureLineEdges"]).sum()) == int(gc_label.sum()),
      "polylines: FeatureLineId 0..%d, their edges are the %d feature edges"
      % (n_lines - 1, int(gc_label.sum())))
check(abs(np.asarray(fl_poly.CellData["FeatureLineLength"]).sum() - lengths[gc_label == 1].sum())
      < 1e-9 * lengths.sum(), "polylines: total FeatureLineLength == length of the feature edges")
poly_vtp = os.path.join(args.temp, "bracket-polylines.vtp")
subprocess.run([args.cli, "detect", mesh_file, "-o", poly_vtp, "--method", "dihedral-graphcut",
                "--polylines"], check=True, capture_output=True)
cli_poly = dsa.WrapDataObject(servermanager.Fetch(XMLPolyDataReader(FileName=[poly_vtp])))
check(cli_poly.GetNumberOfCells() == n_lines
      and np.array_equal(cli_poly.CellData["FeatureLineLength"], fl_poly.CellData["FeatureLineLength"]),
      "featurelines detect --polylines == Feature Lines polylines (%d lines)" % n_lines)

# SVM+G with the model trained above: the one-shot filter equals the chain
# Edge Feature Vector -> SVM Edge Classifier -> Graph Cut Edge Labeler, and
# with beta = 0 the cut keeps every edge the SVM itself calls a feature.
svm_local = SVMEdgeClassifier(Input=bracket_features, ModelFile=model_file)
svm_chain = GraphCutEdgeLabeler(Input=svm_local)
sg = dsa.WrapDataObject(servermanager.Fetch(svm_chain))
sg_label = np.asarray(sg.CellData["FeatureEdge"]).astype(bool)
local_label = np.asarray(dsa.WrapDataObject(servermanager.Fetch(svm_local)).CellData["FeatureEdge"]).astype(bool)
check(np.array_equal(sg.CellData["FeatureScore"], sg.CellData["SVMDecision"]),
      "SVM+G: FeatureScore stays SVMDecision")
check(np.all(sg_label[local_label]) and int(sg_label.sum()) >= int(local_label.sum()),
      "SVM+G (beta 0) keeps the SVM's %d feature edges and adds %d"
      % (int(local_label.sum()), int(sg_label.sum() - local_label.sum())))
sg_one = FeatureLines(Input=reader, Method="svm-graphcut", ModelFile=model_file, OutputMode="All edges")
check(np.array_equal(np.asarray(dsa.WrapDataObject(servermanager.Fetch(sg_one)).CellData["FeatureEdge"]).astype(bool),
                     sg_label), "Feature Lines (svm-graphcut) == the three-filter chain")
check(sg_one.ExactFeatures == 0, "Feature Lines: Exact Features off by default")
sg_exact = FeatureLines(Input=reader, Method="svm-graphcut", ModelFile=model_file,
                        OutputMode="All edges", ExactFeatures=1)
check(np.array_equal(np.asarray(dsa.WrapDataObject(servermanager.Fetch(sg_exact)).CellData["FeatureEdge"]).astype(bool),
                     sg_label), "Feature Lines with Exact Features: the same edges on the bracket")

# Graph Cut ROC's Extend Bias Sweep (Plugin/GraphCutSweepROC.xml): off by default;
# on, more biases than the paper's 40 here, and PaperAUC / PaperPartialAUC
# are the areas of the sweep without it.
sg_truth = EdgeGroundTruth(Input=sg_one, GroundTruthFile=truth_file)
roc_paper = GraphCutROC(Input=sg_truth, SweepValues=40)
check(roc_paper.ExtendBiasSweep == 0, "Graph Cut ROC: Extend Bias Sweep off by default")
roc_extended = GraphCutROC(Input=sg_truth, SweepValues=40, ExtendBiasSweep=1)
t_paper = servermanager.Fetch(roc_paper)
t_extended = servermanager.Fetch(roc_extended)
fp, fe = t_paper.GetFieldData(), t_extended.GetFieldData()
check(fp.GetArray("PaperAUC") is None and fe.GetArray("ExtendedSweep").GetValue(0) == 1,
      "Graph Cut ROC: PaperAUC and ExtendedSweep only with Extend Bias Sweep")
check(fe.GetArray("SweepValues").GetValue(0) > 40
      and t_extended.GetNumberOfRows() > t_paper.GetNumberOfRows()
      and (fe.GetArray("SweepFirst").GetValue(0) < -2 or fe.GetArray("SweepLast").GetValue(0) > 1),
      "Extend Bias Sweep adds %d biases beyond [-2, 1]"
      % (fe.GetArray("SweepValues").GetValue(0) - 40))
check(abs(fe.GetArray("PaperAUC").GetValue(0) - fp.GetArray("AUC").GetValue(0)) < 1e-12
      and abs(fe.GetArray("PaperPartialAUC").GetValue(0) - fp.GetArray("PartialAUC").GetValue(0)) < 1e-12,
      "PaperAUC %.6f == AUC without the extension" % fe.GetArray("PaperAUC").GetValue(0))

print("%d passed, %d failed" % (len(passes), len(failures)))
sys.exit(1 if failures else 0)
