"""A bubble's collapse near a wall or below a free surface as ParaView shows it: at four output
times, the plane through the axis of symmetry coloured by pressure, with the 0.5 contour of
`gas_fraction` (the bubble's surface) drawn on it. The particles are interpolated onto the plane
(Point Dataset Interpolator, Gaussian kernel of radius ~h), as a user would in the GUI:
Filters > Alphabetical > Reflect (the quarter's symmetry planes), Plane source, Point Dataset
Interpolator, Contour.

usage: DISPLAY=:77 pvpython tools/paraview_jet.py OUT/case.xmf OUT.png --times T1,T2,T3,T4
       [--mirror x_lo,z_lo] [--window=X0,X1,Y0,Y1] [--range=LO,HI] [--radius H] [--title TEXT]
       [--size PX]
Under Xvfb (`Xvfb :77 -screen 0 1600x1200x24 &`). The axis is where the mirror planes meet
(x = 0 and z = 0 for --mirror x_lo,z_lo, the jet cases' quarter); the picture is the plane
z = 0 between X0..X1 and Y0..Y1 (default: 2.2 times the gas's extent about it). --radius: the
Gaussian kernel's radius [m] (default the SPH support 2 h = 2.6 times the spacing of the finest
particles, from the `volume` field); --range: the pressure colour range [Pa]. Debian's pvpython 5.11 under Xvfb
aborts now and then as it starts (SIGABRT): run it again.
"""
import argparse
import os

from paraview.simple import (_DisableFirstRenderCameraReset, AssignViewToLayout, ColorBy,
                             Contour, CreateLayout, CreateView, GetColorTransferFunction,
                             GetScalarBar, Plane,
                             PointDatasetInterpolator, Reflect, Render, SaveScreenshot, Show,
                             Text, Threshold, Xdmf3ReaderS)


def nearest(times, t):
    return min(times, key=lambda s: abs(s - t))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("xmf")
    ap.add_argument("png")
    ap.add_argument("--times", required=True, help="four output times T1,T2,T3,T4 [s]")
    ap.add_argument("--mirror", default="x_lo,z_lo", help="faces to reflect across")
    ap.add_argument("--window", default=None, help="X0,X1,Y0,Y1 [m] of the plane z = 0")
    ap.add_argument("--range", default=None, help="pressure colour range LO,HI [Pa]")
    ap.add_argument("--radius", type=float, default=None, help="Gaussian kernel radius [m]")
    ap.add_argument("--title", default="", help="text above each panel, before the time")
    ap.add_argument("--resolution", type=int, default=300, help="plane samples per side")
    ap.add_argument("--size", type=int, default=1000, help="the picture's width and height [px]")
    a = ap.parse_args()
    _DisableFirstRenderCameraReset()  # every panel keeps the camera set below

    reader = Xdmf3ReaderS(FileName=[os.path.abspath(a.xmf)])  # a relative path loses its folder
    times = list(reader.TimestepValues)
    wanted = [nearest(times, float(v)) for v in a.times.split(",")]
    src = reader
    planes = {"x_lo": "X Min", "x_hi": "X Max", "y_lo": "Y Min", "y_hi": "Y Max",
              "z_lo": "Z Min", "z_hi": "Z Max"}
    for face in [f for f in a.mirror.split(",") if f]:
        src = Reflect(Input=src, Plane=planes[face], CopyInput=1)

    if a.window:
        x0, x1, y0, y1 = (float(v) for v in a.window.split(","))
    else:  # the gas at the first time, 2.2 times its extent
        gas = Threshold(Input=src, Scalars=["POINTS", "gas_fraction"], LowerThreshold=0.5,
                        UpperThreshold=1.0)
        gas.UpdatePipeline(wanted[0])
        b = gas.GetDataInformation().GetBounds()
        half = 1.1 * max(b[1] - b[0], b[3] - b[2])
        yc = 0.5 * (b[2] + b[3])
        x0, x1, y0, y1 = -half / 2, half / 2, yc - half / 2, yc + half / 2
    if a.radius is None:  # the support 2 h = 2.6 dx of the finest particles, as SPH sums
        src.UpdatePipeline(wanted[0])
        vmin = src.PointData["volume"].GetRange()[0]
        a.radius = 2.6 * vmin ** (1.0 / 3.0)

    plane = Plane(Origin=[x0, y0, 0.0], Point1=[x1, y0, 0.0], Point2=[x0, y1, 0.0],
                  XResolution=a.resolution,
                  YResolution=int(a.resolution * (y1 - y0) / (x1 - x0)))
    onto = PointDatasetInterpolator(Input=src, Source=plane)
    onto.Kernel = "GaussianKernel"
    onto.Kernel.Radius = a.radius
    onto.NullPointsStrategy = "Closest Point"
    surface = Contour(Input=onto, ContourBy=["POINTS", "gas_fraction"], Isosurfaces=[0.5])

    layout = CreateLayout("jet")
    # Cells 3, 4 (top row) and 5, 6 (bottom row) after the three splits.
    layout.SplitVertical(0, 0.5)
    layout.SplitHorizontal(1, 0.5)
    layout.SplitHorizontal(2, 0.5)
    lut = GetColorTransferFunction("pressure")
    lut.ApplyPreset("Cool to Warm", True)
    if a.range:
        lo, hi = (float(v) for v in a.range.split(","))
    else:  # the range over the four times
        lo, hi = float("inf"), -float("inf")
        for t in wanted:
            onto.UpdatePipeline(t)
            r = onto.PointData["pressure"].GetRange()
            lo, hi = min(lo, r[0]), max(hi, r[1])
    for k, t in enumerate(wanted):
        view = CreateView("RenderView")
        AssignViewToLayout(view=view, layout=layout, hint=3 + k)
        view.ViewTime = t
        view.UseColorPaletteForBackground = 0
        view.Background = [1.0, 1.0, 1.0]
        view.OrientationAxesVisibility = 0
        s = Show(onto, view)
        ColorBy(s, ("POINTS", "pressure"))
        lut.RescaleTransferFunction(lo, hi)  # after ColorBy, which rescales the table to the data
        lut.AutomaticRescaleRangeMode = "Never"
        s.SetScalarBarVisibility(view, k == 0)
        if k == 0:  # across the foot of the first panel
            bar = GetScalarBar(lut, view)
            bar.Orientation = "Horizontal"
            bar.WindowLocation = "Lower Center"
            bar.ScalarBarLength = 0.5
            bar.Title = "pressure [Pa]"
            bar.ComponentTitle = ""
            bar.TitleColor = [0.0, 0.0, 0.0]
            bar.LabelColor = [0.0, 0.0, 0.0]
        c = Show(surface, view)
        ColorBy(c, None)
        c.AmbientColor = [0.0, 0.0, 0.0]
        c.DiffuseColor = [0.0, 0.0, 0.0]
        c.LineWidth = 3.0
        label = Text(Text="%s t = %.4g s" % (a.title, t))
        tl = Show(label, view)
        tl.Color = [0.0, 0.0, 0.0]
        tl.WindowLocation = "Upper Center"
        tl.FontSize = 14
        view.InteractionMode = "2D"
        view.CameraPosition = [0.5 * (x0 + x1), 0.5 * (y0 + y1), 10.0]
        view.CameraFocalPoint = [0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0]
        view.CameraViewUp = [0.0, 1.0, 0.0]
        view.CameraParallelScale = 0.52 * max(y1 - y0, x1 - x0)
        Render(view)
    SaveScreenshot(a.png, layout, ImageResolution=[a.size, a.size])
    print("wrote %s (t = %s s)" % (a.png, ", ".join("%.6g" % t for t in wanted)))


if __name__ == "__main__":
    main()
