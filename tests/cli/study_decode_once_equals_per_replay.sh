#!/usr/bin/env bash
# A study that decodes each recording once for all its configurations writes
# the same study.json and run outputs, byte for byte, as one that reads and
# decodes the recording for every replay (--decode-per-replay).
set -euo pipefail
wb=$1
out=$2
rm -rf "$out"
grid=(study --tracks line --configs S2,N3,N8 --estimators odometry,thesis,core --loops 1 --no-render -q -j 2)
"$wb" "${grid[@]}" -o "$out/once" >/dev/null
mkdir -p "$out/per_replay" && cp -r "$out/once/datasets" "$out/per_replay/"
"$wb" "${grid[@]}" -o "$out/per_replay" --decode-per-replay >/dev/null
cmp "$out/once/phase1/study.json" "$out/per_replay/phase1/study.json"
runs=0
for run in "$out"/once/phase1/runs/*/*/; do
  other=$out/per_replay/phase1/runs/${run#"$out"/once/phase1/runs/}
  for file in estimate.tum map.pcd odom.tum groundtruth.tum; do cmp "$run/$file" "$other/$file"; done
  runs=$((runs + 1))
done
[[ $runs -eq 9 ]] || { echo "expected 9 runs, found $runs"; exit 1; }
echo "decoded once and per replay: the same study.json and the same outputs of all $runs runs"
