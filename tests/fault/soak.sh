#!/usr/bin/env bash
# Soak (issue 21, docs/reliability.md): the CI-sized explosion run (inputs/tnt55g_ci.yaml: the
# 1D shock stage, the transition, the 3D bubble stage) RUNS times in a row on a random number of
# ranks (1-4), each run's bubble.csv and transition.json byte for byte the first run's.
#   soak.sh UWX MPIEXEC SRC WORK [RUNS [SEED [END]]]   (SEED: of the rank draws; END: time.end in
#                                                        s, the case's 0.08 s if not given)
set -euo pipefail
uwx=$1 mpiexec=$2 src=$3 work=$4 runs=${5:-20} seed=${6:-} end=${7:-}
seed=${seed:-$(date +%s)}
rm -rf "$work"
mkdir -p "$work"
cd "$work"
RANDOM=$seed
set_end=()
[[ -n $end ]] && set_end=(--set "time.end=$end")
echo "== soak: $runs runs of tnt55g_ci${end:+ to t = $end s}, ranks drawn with seed $seed"
first=""
counts=()
t0=$(date +%s)
for k in $(seq -w 1 "$runs"); do
  np=$((RANDOM % 4 + 1))
  counts+=("$np")
  s=$(date +%s)
  if ! "$mpiexec" --oversubscribe -np "$np" "$uwx" "$src/inputs/tnt55g_ci.yaml" -o "run_$k" \
    "${set_end[@]}" --quiet >"run_$k.log" 2>&1; then
    echo "FAIL soak: run $k on $np ranks exited non-zero:" >&2
    tail -5 "run_$k.log" >&2
    exit 1
  fi
  for f in bubble.csv transition.json; do
    [[ -s run_$k/$f ]] || { echo "FAIL soak: run $k wrote no $f" >&2; exit 1; }
  done
  if [[ -z $first ]]; then
    first=run_$k
  else
    for f in bubble.csv transition.json; do
      if ! cmp -s "$first/$f" "run_$k/$f"; then
        echo "FAIL soak: run $k ($np ranks): $f differs from run ${first#run_}'s (seed $seed)" >&2
        exit 1
      fi
    done
    rm -rf "run_$k"  # keep the first run only: each holds its field files
  fi
  echo "ok   run $k: $np ranks, $(($(date +%s) - s)) s, $(wc -l <"$first/bubble.csv") bubble.csv rows identical"
done
echo "ok   $runs runs on ranks ${counts[*]} (seed $seed): bubble.csv and transition.json bitwise the same, $(($(date +%s) - t0)) s"
