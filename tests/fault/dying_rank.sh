#!/usr/bin/env bash
# A rank that dies, and a rank that finds a bad state, on 4 ranks (issue 21, docs/reliability.md):
#  1. SIGKILL of one rank of 4 mid-run (after its first checkpoint): mpirun and the other ranks
#     are gone within 10 s, with a non-zero exit; --restart from the newest checkpoint on 4
#     ranks finishes the run, and its front.csv and gauges.csv are byte for byte those of an
#     uninterrupted run.
#  2. One rank's particle leaves through an open face (the surge front reaches x_hi: one rank
#     owns it): every rank stops, exit 3, the message once, naming the rank and the particle,
#     without MPI_Abort.
#   dying_rank.sh UWX MPIEXEC SRC WORK
set -euo pipefail
uwx=$1 mpiexec=$2 src=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
cd "$work"
mpirun=("$mpiexec" --oversubscribe -np 4)
case=$src/inputs/quickstart.yaml
common=(--set time.end=0.3 --set "checkpoint.every=40 steps" --set checkpoint.keep=3 --quiet)
fail() {
  echo "FAIL dying_rank: $*" >&2
  exit 1
}

echo "== the uninterrupted run (4 ranks)"
"${mpirun[@]}" "$uwx" "$case" -o ref "${common[@]}" >ref.log 2>&1 || fail "the reference run: $(tail -5 ref.log)"

echo "== SIGKILL of one rank of 4"
"${mpirun[@]}" "$uwx" "$case" -o run "${common[@]}" >run.log 2>&1 &
launcher=$!
for _ in $(seq 600); do
  compgen -G "run/checkpoint_*.h5" >/dev/null && break
  sleep 0.1
done
compgen -G "run/checkpoint_*.h5" >/dev/null || fail "no checkpoint after 60 s: $(tail -5 run.log)"
sleep 0.5
mapfile -t ranks < <(pgrep -P "$launcher" -f "$(basename "$uwx")" || true)
[[ ${#ranks[@]} -eq 4 ]] || fail "expected 4 rank processes under mpirun ($launcher), found ${#ranks[@]}: ${ranks[*]:-}"
victim=${ranks[1]}
start=$(date +%s.%N)
kill -KILL "$victim"
# Stopped: mpirun and every rank process gone.
alive() {
  kill -0 "$launcher" 2>/dev/null && return 0
  for pid in "${ranks[@]}"; do
    [[ -d /proc/$pid && $(awk '{print $3}' "/proc/$pid/stat" 2>/dev/null) != Z ]] && return 0
  done
  return 1
}
stopped=""
for _ in $(seq 200); do
  if ! alive; then
    stopped=$(date +%s.%N)
    break
  fi
  sleep 0.05
done
if [[ -z $stopped ]]; then
  kill -KILL "${ranks[@]}" "$launcher" 2>/dev/null || true
  fail "mpirun or a rank still runs 10 s after a rank was killed"
fi
rc=0
wait "$launcher" || rc=$?
took=$(awk -v a="$start" -v b="$stopped" 'BEGIN { printf "%.2f", b - a }')
[[ $rc -ne 0 ]] || fail "mpirun exited 0 after a rank was killed"
echo "ok   killed rank pid $victim: mpirun and the 3 others gone in $took s, mpirun exit $rc"

ck=$(ls run/checkpoint_*.h5 | sort | tail -1)
echo "== --restart from $ck on 4 ranks"
"${mpirun[@]}" "$uwx" "$case" "${common[@]}" --restart "$ck" >restart.log 2>&1 ||
  fail "the restart: $(tail -5 restart.log)"
for table in front.csv gauges.csv; do
  cmp -s "ref/$table" "run/$table" || fail "run/$table differs from the uninterrupted run's"
done
echo "ok   the restarted run's front.csv and gauges.csv are the uninterrupted run's"

echo "== a particle leaves through an open face on one rank"
rc=0
# The tank cut to 1 m with x_hi open: the surge front leaves it at t ~ 0.23 s.
timeout 120 "${mpirun[@]}" "$uwx" "$case" -o open --set domain.walls.x_hi=none \
  --set "domain.hi=[1.0, 1.5]" --set "gauges=[{name: base, x: [0.02, 0.02]}]" --quiet \
  >open.out 2>open.err || rc=$?
[[ $rc -eq 3 ]] || fail "exit $rc, expected 3: $(tail -5 open.err)"
n=$(grep -c "^uwx: error: " open.err || true)
[[ $n -eq 1 ]] || fail "the error was reported $n times: $(cat open.err)"
grep -q "^uwx: error: rank [0-3] of 4: step [0-9]* (t = [0-9.]* s): particle id [0-9]* left the domain through the open face x_hi" open.err ||
  fail "the message does not name the rank, step and particle: $(cat open.err)"
if grep -q "MPI_ABORT" open.err; then fail "the run was aborted: $(cat open.err)"; fi
echo "ok   $(grep '^uwx: error: ' open.err)"
