#!/usr/bin/python3
"""The field files of a uwx run, read through its XDMF index (`<case>.xmf`) as ParaView reads
them: one entry per output time, each field by its attribute name (`position` for the
geometry), read from the HDF5 file the index names. Debian's /usr/bin/python3 has numpy and
h5py (python3-numpy, python3-h5py).

    from xdmf_series import series, index_of, read
    for t, fields in series(index_of("out/dam_break_2d")):
        x = read(fields["position"])

usage: /usr/bin/python3 tools/xdmf_series.py RUN_FOLDER_OR_XMF   (lists times and fields)
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np


def _local(tag):
    return tag.rsplit("}", 1)[-1]


def index_of(path):
    """The .xmf of a run folder (the first in name order), or `path` itself if it is one."""
    if path.endswith(".xmf"):
        return path
    found = sorted(glob.glob(os.path.join(path, "*.xmf")))
    if not found:
        sys.exit(f"{path}: no .xmf index in this folder")
    return found[0]


def series(xmf):
    """[(time, {field name: (h5 file, dataset)})], one entry per output time, in time order."""
    folder = os.path.dirname(os.path.abspath(xmf))
    out = []
    for grid in ET.parse(xmf).getroot().iter():
        if _local(grid.tag) != "Grid" or grid.get("GridType") != "Uniform":
            continue
        time, fields = float("nan"), {}
        for child in grid:
            tag = _local(child.tag)
            if tag == "Time":
                time = float(child.get("Value"))
            elif tag in ("Geometry", "Attribute"):
                name = "position" if tag == "Geometry" else child.get("Name")
                item = next((d for d in child if _local(d.tag) == "DataItem"), None)
                if item is not None and ":" in (item.text or ""):
                    file, dataset = item.text.strip().split(":", 1)
                    fields[name] = (os.path.join(folder, file), dataset)
        out.append((time, fields))
    out.sort(key=lambda entry: entry[0])
    return out


def read(ref):
    """The array of one field reference from series()."""
    file, dataset = ref
    with h5py.File(file, "r") as h5:
        return np.array(h5[dataset])


if __name__ == "__main__":
    for t, fields in series(index_of(sys.argv[1])):
        print(f"t = {t:.6g} s: {', '.join(sorted(fields))}")
