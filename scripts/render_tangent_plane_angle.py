"""Renders a noisy mesh twice, side by side, every edge coloured by its angle:
the dihedral angle on the left, the tangent-plane angle at the largest scale
on the right (docs/tangent-plane-angle.md). Run with pvpython under a display:

xvfb-run -a pvpython render_tangent_plane_angle.py --plugin FeatureLines.so \
    --mesh Data/fandisk.off --png docs/images/tangent-plane-angle-fandisk.png
"""
import argparse
import os

from paraview.simple import *  # noqa: F401,F403 (LoadPlugin adds the plugin's proxies here)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--mesh", required=True, help=".off mesh (normalised, then made noisy)")
    parser.add_argument("--png", required=True)
    parser.add_argument("--sigma", type=float, default=0.5, help="noise, %% of the largest side")
    parser.add_argument("--scale", default="28%", help="component of TangentPlaneAngle shown")
    parser.add_argument("--range", type=float, default=60.0, help="colour range 0..RANGE degrees")
    parser.add_argument("--size", default="1000,800", help="size of each of the two views")
    parser.add_argument("--camera", default="1.0,-1.6,1.2", help="camera direction")
    parser.add_argument("--zoom", type=float, default=1.2, help="camera dolly after the reset")
    args = parser.parse_args()

    LoadPlugin(args.plugin, remote=False, ns=globals())
    reader = globals()["OFFReader"](FileName=[args.mesh])
    noisy = globals()["MeshNoise"](Input=reader, Sigma=args.sigma, Seed=3, Normalize=1)
    lines = globals()["TangentPlaneAngle"](Input=noisy)
    lines.UpdatePipeline()
    names = [lines.CellData["TangentPlaneAngle"].GetComponentName(i)
             for i in range(lines.CellData["TangentPlaneAngle"].GetNumberOfComponents())]
    component = names.index(args.scale)

    width, height = [int(v) for v in args.size.split(",")]
    layout = CreateLayout("tangent plane angle")
    layout.SplitHorizontal(0, 0.5)
    direction = [float(v) for v in args.camera.split(",")]
    views = []
    for cell, (array, title) in enumerate([
            ("DihedralAngle", "dihedral angle (degrees)"),
            ("TangentPlaneAngle", "tangent-plane angle at %s (degrees)" % args.scale)]):
        view = CreateView("RenderView")
        AssignViewToLayout(view=view, layout=layout, hint=cell + 1)
        view.OrientationAxesVisibility = 0
        view.Background = [1.0, 1.0, 1.0]
        try:
            view.UseColorPaletteForBackground = 0
        except AttributeError:
            pass
        surface = Show(noisy, view)
        surface.ColorArrayName = [None, ""]
        surface.DiffuseColor = [0.85, 0.86, 0.88]
        edges = Show(lines, view)
        edges.LineWidth = 2.0
        ColorBy(edges, ("CELLS", array))
        lut = GetColorTransferFunction(array)
        if array == "TangentPlaneAngle":
            lut.VectorMode = "Component"
            lut.VectorComponent = component
        lut.ApplyPreset("Inferno (matplotlib)", True)
        lut.RescaleTransferFunction(0.0, args.range)
        lut.AutomaticRescaleRangeMode = "Never"
        bar = GetScalarBar(lut, view)
        bar.Title = title
        bar.ComponentTitle = ""
        bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
        edges.SetScalarBarVisibility(view, True)
        view.CameraPosition = direction
        view.CameraFocalPoint = [0.0, 0.0, 0.0]
        view.CameraViewUp = [0.0, 0.0, 1.0]
        ResetCamera(view)
        view.GetActiveCamera().Dolly(args.zoom)
        views.append(view)
    layout.SetSize(2 * width, height)
    SaveScreenshot(args.png, layout, SaveAllViews=1, ImageResolution=[2 * width, height])
    print("wrote", os.path.abspath(args.png))


if __name__ == "__main__":
    main()
