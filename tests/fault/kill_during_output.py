#!/usr/bin/env python3
"""Kill during output (issue 21, item 4; docs/reliability.md "Killed during output").

A run that writes a field file every few steps and a checkpoint every 10 steps is killed with
SIGKILL 20 times, at random instants: half of them the moment a .tmp appears in its folder (a
write under way), the others after a random time. After each kill: the .xmf is valid XML and
names only field files that exist and open as HDF5 with the shapes it declares; the newest
complete checkpoint (checkpoint_*.h5, never a .tmp) opens, and the next run restarts from it;
that run removes the .tmp files the kill left (its log names them). The last restart runs to the
end: its tables, field files and final checkpoint are bitwise those of an uninterrupted run.

  kill_during_output.py UWX SRC WORK [--seed N] [--np P] [--kills K]
"""

import argparse
import os
import random
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fault_common import (Failure, check, checkpoint_checksum, checkpoints, mpi_env,  # noqa: E402
                          read_bytes, run, same_field_file, stale_semaphores, tmp_files,
                          uwx_command, xmf_files)


def start(cmd, log_path):
    log = open(log_path, "w")
    p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=mpi_env(),
                         start_new_session=True)
    p.log_file = log
    return p


def session_pids(sid):
    """The processes of session `sid`: the run (uwx, or mpirun and its ranks, which Open MPI
    puts in process groups of their own) and what it started."""
    pids = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
                if int(fields[3]) == sid:  # field 6 of stat: the session
                    pids.append(int(d))
            except (OSError, IndexError, ValueError):
                pass
    return pids


def kill_group(p):
    """SIGKILL to every process of the run at once (as a job killed by its scheduler or a node
    lost); returns the run's status once none is left."""
    for pid in session_pids(p.pid):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    rc = p.wait()
    deadline = time.monotonic() + 10
    while session_pids(p.pid) and time.monotonic() < deadline:
        time.sleep(0.01)
    check(not session_pids(p.pid), f"processes of the killed run are left: {session_pids(p.pid)}")
    p.log_file.close()
    return rc


def wait_for_tmp(p, folder, before, deadline):
    """Poll the folder until a .tmp appears that was not there at the start; its name, or None
    when the run ended or the deadline passed."""
    while time.monotonic() < deadline and p.poll() is None:
        try:
            names = [e.name for e in os.scandir(folder) if e.name.endswith(".tmp")]
        except FileNotFoundError:
            names = []
        new = [n for n in names if n not in before]
        if new:
            return new[0]
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("uwx")
    ap.add_argument("src")
    ap.add_argument("work")
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--kills", type=int, default=20)
    a = ap.parse_args()
    seed = a.seed if a.seed is not None else random.SystemRandom().randrange(1 << 30)
    print(f"kill_during_output: seed {seed} (rerun with --seed {seed}), {a.np} rank(s)")
    rng = random.Random(seed)
    t_start = time.monotonic()

    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    ref, out = os.path.join(a.work, "ref"), os.path.join(a.work, "run")

    def cmd(folder, restart=None, extra=()):
        return uwx_command(a.uwx, a.src, folder, restart, extra, a.np)

    t0 = time.monotonic()
    r = run(cmd(ref))
    t_ref = time.monotonic() - t0
    check(r.returncode == 0, f"the uninterrupted run exited {r.returncode}:\n{r.stdout}{r.stderr}")
    ref_steps = xmf_files(ref)
    print(f"uninterrupted run: {t_ref:.2f} s, {len(ref_steps)} field files, "
          f"{len(checkpoints(ref))} checkpoints kept")

    def compare_with_ref(what):
        """The finished run in `out` against the uninterrupted one: bitwise the same tables,
        field files and final checkpoint."""
        check(not tmp_files(out), f"{what}: the finished run left {tmp_files(out)}")
        for table in ("front.csv", "gauges.csv"):
            check(read_bytes(os.path.join(out, table)) == read_bytes(os.path.join(ref, table)),
                  f"{what}: {table} differs from the uninterrupted run's")
        steps = xmf_files(out)
        check(steps == ref_steps, f"{what}: the index lists {len(steps)} files, the "
              f"uninterrupted run's {len(ref_steps)}")
        for _, fname in steps:
            diff = same_field_file(os.path.join(out, fname), os.path.join(ref, fname),
                               by_id=a.np > 1)
            check(not diff, f"{what}: {fname} differs from the uninterrupted run's: {diff}")
        last, last_ref = checkpoints(out)[-1], checkpoints(ref)[-1]
        check(last[0] == last_ref[0] and
              checkpoint_checksum(last[1]) == checkpoint_checksum(last_ref[1]),
              f"{what}: the final checkpoint {last[1]} differs from {last_ref[1]}")
        return len(steps)

    def check_removed(log, leftovers, what):
        """A restart that got past reading its checkpoint removed the .tmp files of the kill
        before (its log names them)."""
        if "uwx: restarted from" not in log:
            return
        removed = [ln for ln in log.splitlines() if "removed the unfinished writes" in ln]
        for n in leftovers:
            check(removed and n in removed[0], f"{what}: the restart did not remove {n}:\n{log}")

    # Half the kills wait for a write (a new .tmp); the others fall at a random time after the
    # start (the set-up included: ~0.7 s of a run here), up to about half the uninterrupted run.
    horizon = 0.5 * t_ref
    landed = {"field file": 0, "checkpoint": 0, "index": 0, "other .tmp": 0, "between writes": 0}
    restart_from = None
    leftovers = []  # the .tmp files the last kill left, which the next run must remove
    chains = 0  # restart chains that reached the end between two kills
    p = start(cmd(out), os.path.join(a.work, "log_00.txt"))
    k = 0
    while k < a.kills:
        k += 1
        before = set(tmp_files(out)) if os.path.isdir(out) else set()
        at_write = k % 2 == 1
        if at_write:
            # Kill as soon as a new .tmp shows, or up to 2 ms later (the writes here take ~1-10 ms).
            name = wait_for_tmp(p, out, before, time.monotonic() + 3 * horizon)
            if name is not None:
                delay = rng.uniform(0, 0.002)
                end = time.monotonic() + delay
                while time.monotonic() < end:
                    pass
        else:
            time.sleep(rng.uniform(0.0, horizon))
        if p.poll() is not None:  # the chain reached the end first: check it, start another
            rc = p.wait()
            p.log_file.close()
            log = open(p.log_file.name).read()
            check(rc == 0, f"run before kill {k} exited {rc}:\n{log}")
            if restart_from:
                check_removed(log, leftovers, f"before kill {k}")
            compare_with_ref(f"the chain that ended before kill {k}")
            chains += 1
            print(f"kill {k:2}: the restarts reached the end first, bitwise the uninterrupted "
                  "run; a new run starts")
            restart_from, leftovers = None, []
            p = start(cmd(out, extra=["--overwrite"]), os.path.join(a.work, f"log_{k:02}a.txt"))
            k -= 1
            continue
        rc = kill_group(p)
        check(rc == -signal.SIGKILL or a.np > 1, f"kill {k}: the run's status is {rc}")
        log = open(p.log_file.name).read()
        if restart_from:
            check_removed(log, leftovers, f"kill {k}")

        sems = stale_semaphores()
        check(not sems, f"kill {k}: MPI-IO semaphores left that the next open would wait on: "
              f"{sems}")
        tmps = tmp_files(out)
        kinds = [("checkpoint" if t.startswith("checkpoint_") else
                  "index" if t.endswith(".xmf.tmp") else
                  "field file" if t.endswith(".h5.tmp") else "other .tmp") for t in tmps]
        for kind in set(kinds):
            landed[kind] += 1
        if not tmps:
            landed["between writes"] += 1
        steps = xmf_files(out)  # raises on an invalid index or a missing file
        cks = checkpoints(out)
        for step, path in cks[-1:]:
            checkpoint_checksum(path)  # the newest complete one opens
        print(f"kill {k:2} ({'at a write' if at_write else 'at a time'}): "
              f"{len(steps)} field files indexed, newest checkpoint "
              f"{cks[-1][0] if cks else '-'}, left {', '.join(tmps) or 'no .tmp'}")
        leftovers = tmps
        if cks:
            restart_from = cks[-1][1]
            p = start(cmd(out, restart_from), os.path.join(a.work, f"log_{k:02}.txt"))
        else:
            restart_from = None
            p = start(cmd(out, extra=["--overwrite"]), os.path.join(a.work, f"log_{k:02}.txt"))

    # The last restart goes to the end: bitwise the uninterrupted run.
    rc = p.wait(timeout=300)
    p.log_file.close()
    log = open(p.log_file.name).read()
    check(rc == 0, f"the last restart exited {rc}:\n{log}")
    if restart_from:
        check_removed(log, leftovers, "the last restart")
    n_files = compare_with_ref("the last restart")
    where = ", ".join(f"{kind} {n}" for kind, n in landed.items())
    print(f"ok   kill_during_output: {a.kills} kills (seed {seed}; the kills left a .tmp of: "
          f"{where}); {chains + 1} chain(s) of restarts to the end, each with its {n_files} field "
          f"files, front.csv, gauges.csv and final checkpoint bitwise the uninterrupted run's; "
          f"{time.monotonic() - t_start:.1f} s")


if __name__ == "__main__":
    try:
        main()
    except Failure as e:
        print(f"FAIL kill_during_output: {e}")
        sys.exit(1)
