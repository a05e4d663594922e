#!/usr/bin/env bash
# `score` on a replay's own TUM files reproduces every figure of its
# result.json to 1e-9: the scorer is the replay's metrics, for trajectories
# from anywhere.
# Usage: score_reproduces_replay.sh WHISKERBENCH PYTHON3 COMPARE_SCRIPT OUTPUT_DIR
set -euo pipefail
wb=$1
python=$2
compare=$3
out=$4
rm -rf "$out"
mkdir -p "$out"
# 80 s of the line: two loops, the second cut short by the end of the data.
"$wb" simulate --track line --duration 80 --quiet -o "$out/line.mcap" >/dev/null
"$wb" replay "$out/line.mcap" --config S2 --slam core --quiet -o "$out/run" >/dev/null
run=$out/run
# A TUM file knows no loops: they come from result.json, rounded to the
# files' 1 ns stamp resolution (the replay's stamps differ from the files' by
# up to an ulp, and the last loop ends on the last stamp).
ends=$("$python" -c 'import json, sys
print(",".join("%.9f" % loop["end_s"] for loop in json.load(open(sys.argv[1]))["per_loop"]))' "$run/result.json")
"$wb" score "$run/groundtruth.tum" "$run/estimate.tum" --loop-ends "$ends" --json "$out/estimate.json" >/dev/null
"$wb" score "$run/groundtruth.tum" "$run/estimate.tum" --loop-ends "$ends" --align se2 \
  --json "$out/estimate_se2.json" >/dev/null
"$wb" score "$run/groundtruth.tum" "$run/odom.tum" --loop-ends "$ends" --json "$out/odometry.json" >/dev/null
"$python" "$compare" "$run/result.json" "$out/estimate.json" "$out/estimate_se2.json" "$out/odometry.json"
