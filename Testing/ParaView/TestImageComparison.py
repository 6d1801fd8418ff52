"""pvpython image comparison: the Dihedral Angle Threshold filter's feature
edges over the mesh (fandisk from Data/), rendered with paraview.simple and
compared with Testing/Data/Baseline/PythonDihedralAngleThreshold.png by
vtkTesting (the regression test of VTK's own tests, threshold 5: the rendering here is deterministic, the same picture gives 0). Also checks
that the picture shows the feature edges: the share of red pixels. The lines
are thick and strongly coloured on purpose: vtkImageDifference forgives
shifts of one pixel and channel differences below 105. With
--feature-angle 60 (16 edges fewer) the comparison fails.

Without a baseline (a new test) the image is written to --temp and the test
fails: look at it, then copy it to the baseline folder."""
import argparse
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting
from vtkmodules.util.numpy_support import vtk_to_numpy

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", required=True)
parser.add_argument("--baseline-dir", required=True)
parser.add_argument("--temp", required=True)
parser.add_argument("--threshold", type=float, default=5.0)
parser.add_argument("--feature-angle", type=float, default=30.0,
                    help="of the filter (another value must fail the comparison)")
args = parser.parse_args()
os.makedirs(args.temp, exist_ok=True)

NAME = "PythonDihedralAngleThreshold"
LoadPlugin(args.plugin, remote=False, ns=globals())
mesh = OFFReader(FileName=[os.path.join(args.data, "fandisk.off")])
lines = DihedralAngleThreshold(Input=mesh, FeatureAngle=args.feature_angle)

view = CreateView("RenderView")
view.ViewSize = [400, 300]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 1.0]

surface = Show(mesh, view)
surface.ColorArrayName = [None, ""]
surface.DiffuseColor = [0.80, 0.82, 0.86]
surface.AmbientColor = [0.80, 0.82, 0.86]

# The feature edges only (ParaView's Threshold on FeatureEdge), thick and red.
features = Threshold(Input=lines, Scalars=["CELLS", "FeatureEdge"],
                     LowerThreshold=0.5, UpperThreshold=1.0)
edges = Show(features, view)
ColorBy(edges, None)
edges.DiffuseColor = [0.85, 0.05, 0.05]
edges.AmbientColor = [0.85, 0.05, 0.05]
edges.LineWidth = 4.0

view.CameraPosition = [1.0, -1.6, 1.2]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
ResetCamera(view)
Render(view)

image = os.path.join(args.temp, NAME + ".png")
SaveScreenshot(image, view, ImageResolution=[400, 300])

failures = []
reader = vtkPNGReader()
reader.SetFileName(image)
reader.Update()
pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
red = ((pixels[:, 0] > 150) & (pixels[:, 1] < 90) & (pixels[:, 2] < 90)).mean()
print("red (feature edge) pixels: %.2f %%" % (100 * red))
if not 0.005 < red < 0.25:
    failures.append("the picture does not show the feature edges (%.2f %% red pixels)" % (100 * red))

baseline = os.path.join(args.baseline_dir, NAME + ".png")
if not os.path.exists(baseline):
    failures.append("no baseline %s: new image %s" % (baseline, image))
else:
    testing = vtkTesting()
    for arg in ("-V", baseline, "-T", args.temp):
        testing.AddArgument(arg)
    if testing.RegressionTest(image, args.threshold) != vtkTesting.PASSED:
        failures.append("image differs from the baseline (see %s)" % args.temp)

# Release the view before the interpreter ends (an X error at exit otherwise).
Delete(edges)
Delete(surface)
Delete(view)
del edges, surface, view

for f in failures:
    print("FAIL", f)
print("passed" if not failures else "%d failed" % len(failures))
sys.exit(1 if failures else 0)
