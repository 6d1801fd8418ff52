"""Renders a mesh with its feature lines to a PNG (run with pvpython).

pvpython --force-offscreen-rendering render_feature_lines.py --plugin FeatureLines.so \
    --mesh MESH --lines LINES.vtp --png OUT.png [--color-by FeatureEdge]
Needs a display: run under xvfb-run (see docs/building.md).
"""
import argparse
import os

from paraview.simple import *  # noqa: F401,F403 (LoadPlugin adds the plugin's proxies here)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--mesh", required=True)
    parser.add_argument("--lines", required=True)
    parser.add_argument("--png", required=True)
    parser.add_argument("--color-by", default=None,
                        help="cell array of the lines to colour by (default: plain red)")
    parser.add_argument("--size", default="1200,900")
    args = parser.parse_args()

    LoadPlugin(args.plugin, remote=False, ns=globals())
    if args.mesh.lower().endswith(".off"):
        mesh = globals()["OFFReader"](FileName=[args.mesh])
    else:
        mesh = OpenDataFile(args.mesh)
    lines = XMLPolyDataReader(FileName=[args.lines])

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [int(v) for v in args.size.split(",")]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass

    surface = Show(mesh, view)
    surface.ColorArrayName = [None, ""]
    surface.DiffuseColor = [0.78, 0.80, 0.84]
    surface.AmbientColor = [0.78, 0.80, 0.84]

    edges = Show(lines, view)
    edges.LineWidth = 3.0
    edges.RenderLinesAsTubes = 1
    if args.color_by:
        ColorBy(edges, ("CELLS", args.color_by))
        edges.SetScalarBarVisibility(view, True)
    else:
        edges.ColorArrayName = [None, ""]
        edges.DiffuseColor = [0.85, 0.1, 0.1]
        edges.AmbientColor = [0.85, 0.1, 0.1]
    # Lines drawn on top of the surface they lie on.
    surface.Ambient = 0.2
    edges.Interpolation = "Flat"

    view.CameraPosition = [1.0, -1.6, 1.2]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    ResetCamera(view)
    SaveScreenshot(args.png, view, ImageResolution=view.ViewSize)
    print("wrote", os.path.abspath(args.png))


if __name__ == "__main__":
    main()
