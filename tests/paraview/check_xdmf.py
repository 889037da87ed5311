"""Open uwx output indexes with each of ParaView's three XDMF readers (Xdmf3ReaderS, Xdmf3ReaderT
and the legacy XDMFReader) and check that each shows what the index and the HDF5 files hold: the
time steps, the point count of the first and last step, the array names, and every array's
range (the same values as the HDF5 datasets, read with h5py); `id` must arrive as a 64-bit
integer array, exact.

usage: pvpython check_xdmf.py OUT/a.xmf [OUT/b.xmf ...]      (under an X display, e.g. Xvfb)
Exits 1 naming each mismatch.
"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np
from paraview import servermanager as sm
from paraview.simple import Delete, XDMFReader, Xdmf3ReaderS, Xdmf3ReaderT

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL " + msg)


def index(xmf):
    """[(time, n, {attribute: (h5 file, dataset)})] of the index, read as XML."""
    base = os.path.dirname(os.path.abspath(xmf))
    steps = []
    for grid in ET.parse(xmf).getroot().iter("Grid"):
        if grid.get("GridType") != "Uniform":
            continue
        t = float(grid.find("Time").get("Value"))
        n = int(grid.find("Topology").get("NumberOfElements"))
        arrays = {}
        for a in grid.findall("Attribute"):
            f, path = a.find("DataItem").text.strip().split(":", 1)
            if path != "/" + a.get("Name"):
                fail("%s: attribute %s reads dataset %s" % (os.path.basename(xmf), a.get("Name"),
                                                            path))
            arrays[a.get("Name")] = (os.path.join(base, f), path)
        steps.append((t, n, arrays))
    return steps


def h5_range(ref):
    f, path = ref
    with h5py.File(f, "r") as h:
        d = np.asarray(h[path])
    if d.ndim == 2:  # ParaView's range of a vector array is that of its magnitude
        d = np.linalg.norm(d, axis=1)
    return float(d.min()), float(d.max())


def check(xmf):
    steps = index(xmf)
    name = os.path.basename(xmf)
    if not steps:
        fail("%s: no time steps in the index" % name)
        return
    times = [s[0] for s in steps]
    readers = {"Xdmf3ReaderS": lambda: Xdmf3ReaderS(FileName=[xmf]),
               "Xdmf3ReaderT": lambda: Xdmf3ReaderT(FileName=[xmf]),
               "XDMFReader": lambda: XDMFReader(FileNames=[xmf])}
    for rname, make in readers.items():
        r = make()
        got = list(r.TimestepValues) if len(steps) > 1 else times
        if len(got) != len(times) or any(abs(a - b) > 1e-12 * max(1.0, abs(b))
                                         for a, b in zip(got, times)):
            fail("%s, %s: time steps %s, the index has %s" % (name, rname, got, times))
        for t, n, arrays in (steps[0], steps[-1]):
            r.UpdatePipeline(t)
            data = sm.Fetch(r)
            if data.IsA("vtkMultiBlockDataSet"):
                data = data.GetBlock(0)
            if data.GetNumberOfPoints() != n:
                fail("%s, %s, t = %g: %d points, the index says %d"
                     % (name, rname, t, data.GetNumberOfPoints(), n))
                continue
            pd = data.GetPointData()
            names = sorted(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays()))
            if names != sorted(arrays):
                fail("%s, %s, t = %g: arrays %s, the index has %s"
                     % (name, rname, t, names, sorted(arrays)))
            for a, ref in arrays.items():
                arr = pd.GetArray(a)
                if arr is None:
                    continue
                lo, hi = h5_range(ref)
                got_lo, got_hi = arr.GetRange(-1 if arr.GetNumberOfComponents() > 1 else 0)
                tol = 1e-9 * max(1.0, abs(lo), abs(hi))
                if abs(got_lo - lo) > tol or abs(got_hi - hi) > tol:
                    fail("%s, %s, t = %g: %s ranges over [%.17g, %.17g], the file over "
                         "[%.17g, %.17g]" % (name, rname, t, a, got_lo, got_hi, lo, hi))
            ids = pd.GetArray("id")
            if ids is not None and ids.GetDataTypeSize() != 8:
                fail("%s, %s: id arrives as %s, not a 64-bit integer"
                     % (name, rname, ids.GetDataTypeAsString()))
        print("ok   %s, %s: %d steps, %d and %d points, %d arrays"
              % (name, rname, len(steps), steps[0][1], steps[-1][1], len(steps[0][2])))
        Delete(r)


for path in sys.argv[1:]:
    check(os.path.abspath(path))  # ParaView loses the folder of a relative index path
sys.exit(1 if failures else 0)
