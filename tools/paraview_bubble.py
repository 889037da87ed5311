"""The bubble of a uwx run as ParaView shows it: the particles interpolated onto a volume
(Point Volume Interpolator, Voronoi kernel), the gas surface as the 0.5 contour of
`gas_fraction`, and a slice through the bubble's centre coloured by pressure. Written as a
pvpython script so that the docs' picture is the menu path docs/input.md describes.

usage: DISPLAY=:77 pvpython tools/paraview_bubble.py OUT/case.xmf OUT.png [--time T]
       [--mirror x_lo,z_lo] [--centre X,Y,Z] [--radius H] [--range LO,HI]
Under Xvfb (`Xvfb :77 -screen 0 1600x1200x24 &`); --force-offscreen-rendering crashes with
Debian's ParaView 5.11. --mirror reflects a quarter model across its symmetry planes (the faces
given, as in output.bubble_symmetry), --centre puts the slice through that point (default: the
middle of the gas), --radius the Gaussian kernel's radius for the pressure slice (default
1.3 times the particle spacing, from the `volume` field: h of the explosion inputs), --range
the pressure colour range [Pa].
"""
import argparse
import os

from paraview.simple import (ColorBy, Contour, CreateView, GetColorTransferFunction,
                             GetScalarBar, PointVolumeInterpolator, Reflect, Render,
                             SaveScreenshot, Show, Slice, Threshold, Xdmf3ReaderS)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("xmf")
    ap.add_argument("png")
    ap.add_argument("--time", type=float, default=None, help="output time [s] (default: the first)")
    ap.add_argument("--mirror", default="", help="faces to reflect across, e.g. x_lo,z_lo")
    ap.add_argument("--centre", default=None, help="slice centre X,Y,Z [m]")
    ap.add_argument("--radius", type=float, default=None, help="Gaussian kernel radius [m]")
    ap.add_argument("--range", default=None, help="pressure colour range LO,HI [Pa]")
    a = ap.parse_args()

    reader = Xdmf3ReaderS(FileName=[os.path.abspath(a.xmf)])  # a relative path loses its folder
    times = list(reader.TimestepValues)
    t = times[0] if a.time is None else min(times, key=lambda s: abs(s - a.time))
    src = reader
    planes = {"x_lo": "X Min", "x_hi": "X Max", "y_lo": "Y Min", "y_hi": "Y Max",
              "z_lo": "Z Min", "z_hi": "Z Max"}
    for face in [f for f in a.mirror.split(",") if f]:
        src = Reflect(Input=src, Plane=planes[face], CopyInput=1)
    # The particles near the bubble, onto a volume: Filters > Alphabetical > Point Volume
    # Interpolator, Kernel Voronoi (or Gaussian with radius ~ h), then Contour at 0.5.
    gas = Threshold(Input=src, Scalars=["POINTS", "gas_fraction"], LowerThreshold=0.01,
                    UpperThreshold=1.0)
    gas.UpdatePipeline(t)
    b = gas.GetDataInformation().GetBounds()
    pad = 0.6 * max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    centre = ([float(v) for v in a.centre.split(",")] if a.centre else
              [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])])
    if a.radius is None:  # 1.3 dx, dx from the particle volumes (or the box per particle)
        v = src.PointData["volume"]
        if v is not None:
            dx = (0.5 * (v.GetRange()[0] + v.GetRange()[1])) ** (1.0 / 3.0)
        else:
            info = src.GetDataInformation()
            bb = info.GetBounds()
            dx = ((bb[1] - bb[0]) * (bb[3] - bb[2]) * (bb[5] - bb[4]) /
                  info.GetNumberOfPoints()) ** (1.0 / 3.0)
        a.radius = 1.3 * dx

    def onto_volume(kernel):
        f = PointVolumeInterpolator(Input=src, Source="Bounded Volume")
        f.Kernel = kernel
        if kernel == "GaussianKernel":
            f.Kernel.Radius = a.radius
        f.Source.Origin = [c - pad for c in centre]
        f.Source.Scale = [2 * pad] * 3
        f.Source.Resolution = [80, 80, 80]
        return f

    surface = Contour(Input=onto_volume("VoronoiKernel"), ContourBy=["POINTS", "gas_fraction"],
                      Isosurfaces=[0.5])
    cut = Slice(Input=onto_volume("GaussianKernel"))
    cut.SliceType.Origin = centre
    cut.SliceType.Normal = [0.0, 0.0, 1.0]

    view = CreateView("RenderView")
    view.ViewSize = [1200, 900]
    view.ViewTime = t
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 0
    s = Show(cut, view)
    ColorBy(s, ("POINTS", "pressure"))
    lut = GetColorTransferFunction("pressure")
    lut.ApplyPreset("Cool to Warm", True)
    if a.range:
        lo, hi = (float(v) for v in a.range.split(","))
        lut.RescaleTransferFunction(lo, hi)
    s.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "pressure [Pa]"
    bar.ComponentTitle = ""
    bar.TitleColor = [0.0, 0.0, 0.0]
    bar.LabelColor = [0.0, 0.0, 0.0]
    c = Show(surface, view)
    c.DiffuseColor = [0.9, 0.9, 0.9]
    c.Opacity = 0.6
    view.CameraPosition = [centre[0] + 1.2 * pad, centre[1] + 0.9 * pad, centre[2] + 2.6 * pad]
    view.CameraFocalPoint = centre
    view.CameraViewUp = [0.0, 1.0, 0.0]
    Render(view)
    SaveScreenshot(a.png, view, ImageResolution=[1200, 900])
    print("wrote %s (t = %.6g s)" % (a.png, t))


if __name__ == "__main__":
    main()
