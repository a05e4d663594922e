#!/usr/bin/env bash
# A small study gives the same study.json bytes with one job and with two, and
# again after its recording was damaged (the cache re-simulates it); the
# records hold the fields other tools read.
set -euo pipefail
wb=$1
out=$2
rm -rf "$out"
grid=(study --tracks line --configs S2,N3 --estimators odometry,core --loops 1 --rerun -q -o "$out")
"$wb" "${grid[@]}" -j 1 >/dev/null
cp "$out/phase1/study.json" "$out/study_one_job.json"
"$wb" "${grid[@]}" -j 2 >/dev/null
cmp "$out/study_one_job.json" "$out/phase1/study.json"

head -c 1000 "$out/datasets/line_1loops_seed100.mcap" > "$out/truncated" && mv "$out/truncated" "$out/datasets/line_1loops_seed100.mcap"
"$wb" "${grid[@]}" -j 2 2>"$out/stderr" >/dev/null || { cat "$out/stderr"; exit 1; }
cmp "$out/study_one_job.json" "$out/phase1/study.json"

for key in '"track": "line"' '"config": "S2"' '"config": "N3"' '"estimator": "odometry"' '"estimator": "core"' '"seed": 1' '"loops": 1' \
           '"odom_rmse_m"' '"est_rmse_m"' '"per_loop"' '"odom_centralized_rmse_m"' '"est_centralized_rmse_m"' \
           '"difference_pct"' '"loop_closures"' '"accepted"' '"rejected"' '"false"'; do
  grep -q "$key" "$out/phase1/study.json" || { echo "study.json lacks $key"; exit 1; }
done
grep -q "Difference to odometry per configuration" "$out/phase1/report.md"
echo "study.json identical with -j 1, -j 2 and after re-simulating a damaged recording"
