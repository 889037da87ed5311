#!/usr/bin/env bash
# The output a user opens in ParaView, checked with ParaView itself (Debian's 5.11): the quick
# start (2D dam break, 2 ranks) and the CI explosion (inputs/tnt55g_ci.yaml to 10 ms of the
# bubble stage, 2 ranks: its 1D shock stage's index and its 3D bubble stage's) opened with the
# three XDMF readers by tests/paraview/check_xdmf.py under a private Xvfb display.
# Without pvpython or Xvfb it exits 77 (CTest: skipped) and says how to get them.
#   paraview_readers.sh UWX MPIEXEC SRC WORK
set -euo pipefail
uwx=$1 mpiexec=$2 src=$3 work=$4
if ! command -v pvpython >/dev/null || ! command -v Xvfb >/dev/null; then
  echo "paraview_readers: skipped: pvpython and Xvfb are not installed (Debian paraview," \
       "python3-paraview, xvfb; scripts/install-deps --paraview installs them)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
run() { "$mpiexec" --oversubscribe -np 2 "$uwx" "$@" --quiet; }
run "$src/inputs/quickstart.yaml" -o "$work/quickstart"
run "$src/inputs/tnt55g_ci.yaml" -o "$work/explosion" --set time.end=0.01 \
    --set output.interval=0.005
# A display of our own: the first free number from 90 up.
display=90
while [ -e "/tmp/.X${display}-lock" ] || [ -e "/tmp/.X11-unix/X${display}" ]; do
  display=$((display + 1))
done
Xvfb ":$display" -screen 0 1024x768x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X${display}" ] && break; sleep 0.1; done
# ParaView's own messages (and its stack traces) go to the log; check_xdmf.py prints ok/FAIL.
DISPLAY=":$display" pvpython "$src/tests/paraview/check_xdmf.py" \
    "$work/quickstart/quickstart.xmf" "$work/explosion/tnt55g_ci.xmf" \
    "$work/explosion/tnt55g_ci_shock.xmf" 2>"$work/pvpython.log" || {
  echo "paraview_readers: pvpython failed; its messages:"; tail -n 40 "$work/pvpython.log"; exit 1; }
