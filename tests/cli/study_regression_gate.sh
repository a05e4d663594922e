#!/usr/bin/env bash
# study --baseline OLD/study.json --max-regression PCT: a study gated against
# an identical baseline passes; against one made better on purpose it writes
# its outputs, names the cell that got worse on stderr and in report.md, and
# exits non-zero; within the allowed percent, or where a cell is only in one
# of the two, it passes. A bad baseline fails before any simulation.
# Usage: study_regression_gate.sh WHISKERBENCH PYTHON3 OUTPUT_DIR
set -euo pipefail
wb=$1
python=$2
out=$3
rm -rf "$out"
mkdir -p "$out"
grid=(study --tracks line --configs S2,N3 --estimators odometry --loops 1 --no-render -q -j 2 -o "$out/study")
phase=$out/study/phase1
# A baseline that is not a study's fails before anything is simulated.
echo '{"per_loop": []}' >"$out/not_a_study.json"
if "$wb" "${grid[@]}" --baseline "$out/not_a_study.json" >/dev/null 2>&1; then echo "a bad baseline passed"; exit 1; fi
[[ ! -e $out/study/datasets ]] || { echo "a bad baseline was found only after simulating"; exit 1; }
"$wb" "${grid[@]}" >/dev/null
cp "$phase/study.json" "$out/baseline.json"

# The baseline's S2 cell 10 % better than this build gives (this build: 11 % worse);
# a baseline without N3 (a new cell).
"$python" - "$out" <<'PY'
import json, sys
out = sys.argv[1]
study = json.load(open(f"{out}/baseline.json"))
runs = study["runs"]
study["runs"] = [run for run in runs if run["config"] != "N3"]
json.dump(study, open(f"{out}/without_n3.json", "w"), indent=2)
study["runs"] = runs
next(run for run in runs if run["config"] == "S2")["est_rmse_m"] *= 0.9
json.dump(study, open(f"{out}/better.json", "w"), indent=2)
PY

expect_pass() {
  "$wb" "${grid[@]}" "$@" >"$out/stdout" 2>"$out/stderr" || { cat "$out/stdout" "$out/stderr"; exit 1; }
}
expect_pass --baseline "$out/baseline.json" --max-regression 0
grep -q "No cell regressed." "$phase/report.md"
"$python" -c 'import json, sys; assert json.load(open(sys.argv[1]))["regressions"]["passed"] is True' "$phase/study.json"

if "$wb" "${grid[@]}" --baseline "$out/better.json" --max-regression 5 >"$out/stdout" 2>"$out/stderr"; then
  echo "the gate passed a study 11 % worse than its baseline"; exit 1
fi
grep -q "^regressed    line S2 odometry seed 100: estimate RMSE .* (+11.1 %, allowed +5.0 %)$" "$out/stderr" || { cat "$out/stderr"; exit 1; }
grep -q "1 cell(s) regressed against the baseline '$out/better.json'" "$out/stderr" || { cat "$out/stderr"; exit 1; }
if grep -q "N3" "$out/stderr"; then echo "N3 did not regress but is named"; cat "$out/stderr"; exit 1; fi
grep -q "^## Regressions against the baseline$" "$phase/report.md"
grep -q "^| line | 100 | S2 | odometry | none | .* | +11.1 | 0 | 0 | RMSE |$" "$phase/report.md"
"$python" -c 'import json, sys
gate = json.load(open(sys.argv[1]))["regressions"]
assert gate["passed"] is False and [c["config"] for c in gate["regressed"]] == ["S2"], gate' "$phase/study.json"

expect_pass --baseline "$out/better.json" --max-regression 12
expect_pass --baseline "$out/without_n3.json"
grep -q "^new          line N3 odometry seed 100: not in the baseline$" "$out/stdout" || { cat "$out/stdout"; exit 1; }
echo "gate: passes on an identical baseline, fails naming S2 on a better one, passes within 12 % and with a new cell"
