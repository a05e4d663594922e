#!/usr/bin/env bash
# examples/python_odometry_icp through replay and study, as a user runs it:
#  - on the 3-loop circle (seed 1) it beats odometry on every loop after the first, with no false closure;
#  - the bench's side is deterministic: the same lines reach the program, and result.json has the same bytes;
#  - a study scores it like the built-in estimators (result.json with the same keys as odometry's).
set -euo pipefail
wb=$1 python=$2 example=$3 recording=$4 out=$5
rm -rf "$out" && mkdir -p "$out"
exec_slam="exec:tee $out/lines.jsonl | $python $example"

"$wb" replay "$recording" --config S2 --slam "$exec_slam" -q -o "$out/first" >/dev/null
mv "$out/lines.jsonl" "$out/first_lines.jsonl"
"$wb" replay "$recording" --config S2 --slam "$exec_slam" -q -o "$out/second" >/dev/null
cmp "$out/first_lines.jsonl" "$out/lines.jsonl"
cmp "$out/first/result.json" "$out/second/result.json"

"$python" - "$out/first/result.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
loops = r["per_loop"]
later = [l["difference_pct"] for l in loops[1:]]
closures = r["loop_closures"]
print("per-loop difference to odometry:", [round(l["difference_pct"], 1) for l in loops],
      "closures accepted", closures["accepted"], "false", closures["false"])
assert len(loops) == 3, "expected 3 loops"
assert all(d > 0 for d in later), "the example does not beat odometry on loops 2 and 3"
assert r["difference_pct"] > 0, "the example does not beat odometry over the run"
assert closures["accepted"] > 0 and closures["false"] == 0, "expected accepted closures, none false"
PY

"$wb" study --tracks line --loops 1 --configs S2 --estimators "odometry,exec:$python $example" --no-render -q \
     -o "$out/study" >/dev/null
"$python" - "$out/study/phase1" "exec:$python $example" <<'PY'
import glob, json, sys
phase, name = sys.argv[1], sys.argv[2]
study = json.load(open(phase + "/study.json"))
runs = [r for r in study["runs"] if r["estimator"] == name]
assert len(runs) == 1, "expected one run of the external estimator in study.json, got %d" % len(runs)
assert runs[0]["est_rmse_m"] > 0
results = {json.load(open(p))["estimator"]: json.load(open(p)) for p in glob.glob(phase + "/runs/line/*/result.json")}
assert set(results[name]) == set(results["odometry"]), "result.json keys differ from odometry's"
print("study: est_rmse_m %.3f m, result.json scored like odometry's" % runs[0]["est_rmse_m"])
PY
