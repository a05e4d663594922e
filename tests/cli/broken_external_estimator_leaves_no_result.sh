#!/usr/bin/env bash
# A replay whose external estimator crashes, hangs or answers garbage fails
# with an error naming the frame, and its run folder holds no result.
set -euo pipefail
wb=$1 python=$2 child=$3 dataset=$4 out=$5
mkdir -p "$out"
for mode in crash hang garbage; do
  rm -rf "$out/$mode"
  if "$wb" replay "$dataset" --slam "exec:$python $child $mode" --exec-timeout 3 -q -o "$out/$mode" 2>"$out/$mode.err"; then
    echo "$mode: expected the replay to fail"; exit 1
  fi
  grep -q "external estimator '$python $child $mode': frame 5 (stamp" "$out/$mode.err" ||
    { echo "$mode: unexpected error:"; cat "$out/$mode.err"; exit 1; }
  if [[ -n "$(ls -A "$out/$mode" 2>/dev/null)" ]]; then
    echo "$mode: the run folder is not empty:"; ls "$out/$mode"; exit 1
  fi
  cat "$out/$mode.err"
done
