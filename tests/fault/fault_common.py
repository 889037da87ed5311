"""Helpers of the fault tests (tests/fault/*.py): the case they run, the uwx command line, and the
checks of an output folder (the .xmf index, the field files, the tables, the checkpoints)."""

import glob
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

try:
    import h5py
    import numpy as np
except ImportError as e:  # CTest's SKIP_RETURN_CODE
    print(f"SKIP: {e} (the fault tests read the HDF5 output with h5py and numpy)")
    sys.exit(77)

SKIP = 77

# The quick start (2D dam break, 1,250 particles) with a field file every 0.002 s and a checkpoint
# every 10 steps: output is written every few steps, so that a kill often lands inside a write.
CASE_SETTINGS = [
    "time.end=0.08",
    "output.interval=0.002",
    "output.diagnostics_interval=0.0005",
    "checkpoint.every=10 steps",
    "checkpoint.keep=2",
]


class Failure(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Failure(what)


def uwx_command(uwx, src, out, restart=None, extra=(), np_ranks=1, mpiexec="mpirun"):
    cmd = [uwx, os.path.join(src, "inputs", "quickstart.yaml"), "-o", out, "--quiet"]
    for s in CASE_SETTINGS:
        cmd += ["--set", s]
    if restart:
        cmd += ["--restart", restart]
    cmd += list(extra)
    if np_ranks > 1:
        cmd = [mpiexec, "--oversubscribe", "-np", str(np_ranks)] + cmd
    return cmd


def mpi_env():
    env = dict(os.environ)
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    return env


def run(cmd, timeout=120, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=mpi_env(), **kw)


def xmf_files(folder, case="quickstart"):
    """The field files the folder's .xmf names, checked: the index parses as XML, and every
    DataItem names a dataset of a file that exists, opens with h5py and has the declared shape.
    Returns [(time, file name)] in index order ([] when there is no index yet)."""
    xmf = os.path.join(folder, case + ".xmf")
    if not os.path.exists(xmf):
        return []
    try:
        root = ET.parse(xmf).getroot()
    except ET.ParseError as e:
        raise Failure(f"{xmf} is not valid XML: {e}")
    steps = []
    for grid in root.iter("Grid"):
        if grid.get("GridType") != "Uniform":
            continue
        time = float(grid.find("Time").get("Value"))
        names = set()
        for item in grid.iter("DataItem"):
            ref = item.text.strip()
            fname, dset = ref.split(":", 1)
            path = os.path.join(folder, fname)
            check(os.path.isfile(path), f"{xmf} names {fname}, which does not exist")
            dims = tuple(int(d) for d in item.get("Dimensions").split())
            try:
                with h5py.File(path, "r") as f:
                    check(dset.lstrip("/") in f, f"{fname} has no dataset {dset}")
                    check(f[dset].shape == dims,
                          f"{fname}:{dset} has shape {f[dset].shape}, the index says {dims}")
            except OSError as e:
                raise Failure(f"{fname}, named by {xmf}, does not open as HDF5: {e}")
            names.add(fname)
        check(len(names) == 1, f"a grid of {xmf} names {len(names)} files")
        steps.append((time, names.pop()))
    return steps


def checkpoints(folder):
    """The complete checkpoints of the folder (checkpoint_<step>.h5, not .tmp), by step."""
    found = []
    for p in glob.glob(os.path.join(folder, "checkpoint_*.h5")):
        m = re.fullmatch(r"checkpoint_(\d{9})\.h5", os.path.basename(p))
        if m:
            found.append((int(m.group(1)), p))
    return sorted(found)


def checkpoint_checksum(path):
    with h5py.File(path, "r") as f:
        return int(f.attrs["checksum"]), int(f.attrs["step"])


def tmp_files(folder):
    """The unfinished writes in a folder: the .tmp files and what MPI-IO keeps beside one while
    it is open (`<name>.tmp-<job>.lock`, `<name>.tmp.locktest.0`), as uwx recognises them."""
    names = set()
    for pattern in ("*.tmp", "*.h5.tmp-*", "*.h5.tmp.*"):
        names.update(os.path.basename(p) for p in glob.glob(os.path.join(folder, pattern)))
    return sorted(names)


def stale_semaphores(case="quickstart"):
    """Open MPI's sharedfp sm semaphores named after a run's files (/dev/shm/sem.OMPIO_<name>):
    one a killed rank leaves taken makes the next open of that name wait for ever; uwx selects
    the other components, so none should exist."""
    return sorted(glob.glob("/dev/shm/sem.OMPIO_" + case + "*") +
                  glob.glob("/dev/shm/sem.OMPIO_checkpoint_*"))


def same_field_file(a, b, by_id=False):
    """"" when two field files hold bitwise the same datasets and root attributes, else what
    differs. by_id: the rows sorted by particle id, without `rank` and `connectivity` (on several
    ranks the order of the rows follows the decomposition, which a restart makes anew: the
    criterion of cli.rank_count_output and mpi.restart_test)."""
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        if sorted(fa.keys()) != sorted(fb.keys()):
            return f"datasets {sorted(fa.keys())} against {sorted(fb.keys())}"
        for k in ("time", "step", "dimension"):
            if fa.attrs[k] != fb.attrs[k]:
                return f"attribute {k}: {fa.attrs[k]} against {fb.attrs[k]}"
        order_a = np.argsort(fa["id"][()], kind="stable") if by_id else slice(None)
        order_b = np.argsort(fb["id"][()], kind="stable") if by_id else slice(None)
        for k in fa.keys():
            if by_id and k in ("rank", "connectivity"):
                continue
            x, y = fa[k][()][order_a], fb[k][()][order_b]
            if x.dtype != y.dtype or x.shape != y.shape or x.tobytes() != y.tobytes():
                return f"dataset {k} differs"
    return ""


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()
