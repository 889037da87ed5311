#!/usr/bin/env python3
"""A full disk (issue 21, item 5; docs/reliability.md "A full disk").

The fault tests' case writes its output to a small tmpfs, which fills during the run, at sizes
chosen so that the disk runs out in different writes; and once under a file size limit (the
`ulimit -f` of a job: SIGXFSZ must not kill it). Each time the run stops with exit code 1 and a
message naming the file and the cause ("No space left on device", "File too large"), without
hanging; what it wrote before is intact: the .xmf is valid and names only complete field files,
bitwise those of a run with room to spare, the tables are whole-row prefixes of that run's, no
.tmp is left, and a restart from the newest checkpoint (in a folder with room) ends bitwise as
that run. Needs root for the mount: skipped (77) where it cannot mount.

  full_disk.py UWX SRC WORK [--np P] [--sizes KIB,KIB,...]

A size given as KIB:nock runs without checkpoint.every (only field files fill the disk).
"""

import argparse
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fault_common import (SKIP, Failure, check, checkpoint_checksum, checkpoints,  # noqa: E402
                          read_bytes, run, same_field_file, tmp_files, uwx_command, xmf_files)

TABLES = ("front.csv", "gauges.csv")


def check_intact(folder, ref, what):
    """The output the failed run left in `folder` against the run with room, `ref`."""
    check(not tmp_files(folder), f"{what}: the failed run left {tmp_files(folder)}")
    steps = xmf_files(folder)  # valid XML naming files that exist and open
    ref_steps = dict((f, t) for t, f in xmf_files(ref))
    for t, fname in steps:
        check(ref_steps.get(fname) == t, f"{what}: the index has {fname} at t = {t}")
        diff = same_field_file(os.path.join(folder, fname), os.path.join(ref, fname))
        check(not diff, f"{what}: {fname} differs from the run with room: {diff}")
    for table in TABLES:
        path = os.path.join(folder, table)
        if not os.path.exists(path):
            continue
        got, full = read_bytes(path), read_bytes(os.path.join(ref, table))
        check(full.startswith(got) and (not got or got.endswith(b"\n")),
              f"{what}: {table} ({len(got)} bytes) is not whole rows of the run with room's")
    return steps


def restart_to_end(uwx, src, folder, ref, work, np_ranks, what):
    """Copy the folder to one with room, restart from its newest checkpoint, compare the end."""
    cks = checkpoints(folder)
    if not cks:
        return "no checkpoint yet"
    room = os.path.join(work, "room")
    shutil.rmtree(room, ignore_errors=True)
    shutil.copytree(folder, room)
    ck = os.path.join(room, os.path.basename(cks[-1][1]))
    r = run(uwx_command(uwx, src, room, ck, np_ranks=np_ranks))
    check(r.returncode == 0, f"{what}: the restart from {ck} exited {r.returncode}:\n"
          f"{r.stdout}{r.stderr}")
    for table in TABLES:
        check(read_bytes(os.path.join(room, table)) == read_bytes(os.path.join(ref, table)),
              f"{what}: after the restart {table} differs from the run with room's")
    last, last_ref = checkpoints(room)[-1], checkpoints(ref)[-1]
    check(checkpoint_checksum(last[1]) == checkpoint_checksum(last_ref[1]),
          f"{what}: after the restart the final checkpoint differs")
    return f"restart from step {cks[-1][0]} ends bitwise as the run with room"


def expect_failure(r, folder, cause, what):
    err = r.stderr
    check(r.returncode == 1, f"{what}: exit {r.returncode}, expected 1\n{r.stdout}{err}")
    check(cause in err, f"{what}: the message does not say '{cause}':\n{err}")
    line = next((ln for ln in err.splitlines() if ln.startswith("uwx: error")), "")
    check(folder in line, f"{what}: the message does not name a file in {folder}:\n{err}")
    return line


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("uwx")
    ap.add_argument("src")
    ap.add_argument("work")
    ap.add_argument("--np", type=int, default=1)
    # 1,250 particles: a field file is 132 KB, a checkpoint 143 KB, the tables grow by ~100 bytes
    # a row: the disk fills in a checkpoint (every 10 steps), or without them in a field file.
    ap.add_argument("--sizes", default="700,1500,1100:nock")
    a = ap.parse_args()
    t_start = time.monotonic()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    ref = os.path.join(a.work, "ref")
    r = run(uwx_command(a.uwx, a.src, ref, np_ranks=a.np))
    check(r.returncode == 0, f"the run with room exited {r.returncode}:\n{r.stdout}{r.stderr}")

    disk = os.path.join(a.work, "disk")
    os.makedirs(disk)
    for spec in a.sizes.split(","):
        size, _, mode = spec.partition(":")
        extra = ["--set", "checkpoint.every=off"] if mode == "nock" else []
        m = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}k", "tmpfs", disk],
                           capture_output=True, text=True)
        if m.returncode != 0:
            print(f"SKIP: cannot mount a tmpfs here ({m.stderr.strip() or m.returncode}): "
                  "the full-disk test needs root")
            sys.exit(SKIP)
        try:
            folder = os.path.join(disk, "run")
            what = f"tmpfs of {size} KiB" + (", no checkpoint.every" if extra else "")
            t0 = time.monotonic()
            r = run(uwx_command(a.uwx, a.src, folder, extra=extra, np_ranks=a.np), timeout=120)
            t_run = time.monotonic() - t0
            line = expect_failure(r, folder, "No space left on device", what)
            steps = check_intact(folder, ref, what)
            restarted = restart_to_end(a.uwx, a.src, folder, ref, a.work, a.np, what)
            print(f"{what}: stopped after {t_run:.1f} s, {len(steps)} field files "
                  f"intact; {restarted}\n  {line}")
        finally:
            subprocess.run(["umount", disk], check=True)

    # The file size limit of a job (`ulimit -f`): below a field file's size, so the first one
    # fails; uwx ignores SIGXFSZ, so the write fails with EFBIG instead of killing the process.
    # The limit is set on the ranks alone, under mpirun: Open MPI's own files (PMIx's store,
    # several MB) do not fit under it, and mpirun would die of SIGXFSZ.
    folder = os.path.join(a.work, "limited")
    limit = 64 * 1024
    cmd = uwx_command(a.uwx, a.src, folder)
    limited = ["mpirun", "--oversubscribe", "-np", str(a.np), sys.executable, "-c",
               "import os, resource, sys; "
               f"resource.setrlimit(resource.RLIMIT_FSIZE, ({limit}, {limit})); "
               "os.execv(sys.argv[1], sys.argv[1:])"] + cmd
    r = run(limited, timeout=120)
    line = expect_failure(r, folder, "File too large", f"ulimit -f {limit // 1024}")
    check_intact(folder, ref, "ulimit -f")
    print(f"file size limit of {limit // 1024} KiB on the ranks:\n  {line}")
    print(f"ok   full_disk ({a.np} rank(s), {time.monotonic() - t_start:.1f} s)")


if __name__ == "__main__":
    try:
        main()
    except Failure as e:
        print(f"FAIL full_disk: {e}")
        sys.exit(1)
    except subprocess.TimeoutExpired as e:
        print(f"FAIL full_disk: the run did not end within {e.timeout} s (a hang?): {e.cmd}")
        sys.exit(1)
