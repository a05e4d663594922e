#!/usr/bin/env bash
# Killing simulate or study at any moment leaves no truncated file under a final
# name, and a re-run of a killed study continues from the complete replays and
# ends with the same study.json as a run that was never killed.
set -euo pipefail
wb=$1
out=$2
rm -rf "$out"
mkdir -p "$out"

"$wb" simulate --track line --quiet -o "$out/killed.mcap" &
pid=$!
sleep 1.5
kill -KILL $pid
wait $pid || true
[[ ! -e "$out/killed.mcap" ]] || { echo "SIGKILL left a dataset under its final name"; exit 1; }

"$wb" simulate --track line --quiet -o "$out/interrupted.mcap" 2>"$out/interrupted.err" &
pid=$!
sleep 1.5
kill -INT $pid
if wait $pid; then echo "simulate ignored SIGINT"; exit 1; fi
grep -q "interrupted; no dataset written" "$out/interrupted.err"
if compgen -G "$out/interrupted.mcap*" >/dev/null; then echo "SIGINT left $(ls "$out"/interrupted.mcap*)"; exit 1; fi

grid=(study --tracks line --configs S2,N3,S1,N1 --estimators odometry,core --loops 1 -j 1 -q --no-render)
"$wb" "${grid[@]}" -o "$out/reference" >/dev/null
mkdir -p "$out/killed"
cp -r "$out/reference/datasets" "$out/killed/"  # the same recording: the study goes straight to replaying
"$wb" "${grid[@]}" -o "$out/killed" >/dev/null &
pid=$!
for _ in $(seq 1 600); do
  compgen -G "$out/killed/phase1/runs/line/*/cell.json" >/dev/null && break
  sleep 0.05
done
kill -KILL $pid
wait $pid || true
[[ ! -e "$out/killed/phase1/study.json" ]] || { echo "the study finished before it could be killed"; exit 1; }
# Every run folder with a result under its final name is complete and readable.
for run in "$out"/killed/phase1/runs/line/*/; do
  [[ -e "$run/result.json" ]] || continue
  "$wb" render "$run" -o "$out/check.png" >/dev/null
done

"$wb" "${grid[@]}" -o "$out/killed" | tee "$out/rerun.out" | grep -E "^replays +8, [1-7] reused" >/dev/null ||
  { cat "$out/rerun.out"; echo "the re-run did not continue from the completed replays"; exit 1; }
cmp "$out/reference/phase1/study.json" "$out/killed/phase1/study.json"
echo "no truncated output after SIGKILL/SIGINT; the killed study resumed to the same study.json"
