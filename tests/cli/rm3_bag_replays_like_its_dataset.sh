#!/usr/bin/env bash
# A real-robot bag from an independent writer (tests/node/write_rm3_bag.mjs: only WhiskerArray,
# wheel odometry, IMU and ArUco PoseStamped, Humble's schema texts, no whiskerbench metadata)
# replays: its odometry scores are the original recording's to within what the 20 Hz frames
# change, and the core's RMSE is within 10 % of the original's. The hostile bags are replayed
# with what is missing said in result.json, or refused with an error naming the problem.
#
# Usage: rm3_bag_replays_like_its_dataset.sh WHISKERBENCH NODE NODE_TESTS_DIR PYTHON3 WORK_DIR
set -euo pipefail
wb=$1 node=$2 node_dir=$3 python=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
cd "$work"

# Development seed 1 (docs/study.md): one loop of the circle, at the bench's 100 Hz.
"$wb" simulate --track circle --loops 1 --seed 1 --quiet -o circle.mcap
bag_topics=(--topic-whiskers /whiskers --topic-odometry /odometry/wheels --topic-imu /imu/data)
write_bag() {  # OUT [writer options]
  local out=$1
  shift
  "$node" "$node_dir/write_rm3_bag.mjs" circle.mcap "$out" "$@" >/dev/null
}

write_bag bag.mcap
"$node" "$node_dir/check_rm3_bag.mjs" circle.mcap bag.mcap
"$wb" replay circle.mcap --config S2 --slam core --quiet -o original >/dev/null
"$wb" replay bag.mcap "${bag_topics[@]}" --topic-truth /aruco/pose --units-from circle.mcap --config S2 --slam core \
  --quiet -o from_bag >/dev/null
"$wb" replay bag.mcap "${bag_topics[@]}" --topic-truth /aruco/pose --config S2 --slam core --quiet -o nominal_units >/dev/null

"$python" - original/result.json from_bag/result.json nominal_units/result.json <<'PY'
import json, sys
original, bag, nominal = (json.load(open(p)) for p in sys.argv[1:4])
assert "whiskerbench" in original["dataset"]["library"], original["dataset"]["library"]
assert bag["rm3_bag"]["units"].endswith("circle.mcap") and bag["rm3_bag"]["scans_outside_coverage"] == 0, bag["rm3_bag"]
# One frame per WhiskerArray: the 20 Hz of the driver against the recording's 100 Hz.
assert bag["frames"] == bag["rm3_bag"]["whisker_messages"] and abs(5 * bag["frames"] - original["frames"]) <= 5, \
    (bag["frames"], original["frames"])
def rel(a, b): return abs(a - b) / b
odom = rel(bag["odom_rmse_m"], original["odom_rmse_m"])
core = rel(bag["est_rmse_m"], original["est_rmse_m"])
print(f"odometry RMSE {bag['odom_rmse_m']:.6f} m from the bag, {original['odom_rmse_m']:.6f} m from the "
      f"recording ({100 * odom:.3f} %); core {bag['est_rmse_m']:.6f} m against {original['est_rmse_m']:.6f} m "
      f"({100 * core:.2f} %); nominal units {nominal['est_rmse_m']:.6f} m")
assert odom < 0.005, "odometry RMSE of the bag is not the recording's"
assert core < 0.10, "core RMSE from the bag is more than 10 % off the recording's"
assert nominal["rm3_bag"]["units"] == "nominal"
PY

# Hostile bags. A storm of has_error flags and missing sensors are replayed, and said.
write_bag storm.mcap --hostile error-storm
"$wb" replay storm.mcap "${bag_topics[@]}" --topic-truth /aruco/pose --units-from circle.mcap --quiet -o storm >/dev/null
write_bag missing.mcap --hostile missing-sensors
"$wb" replay missing.mcap "${bag_topics[@]}" --units-from circle.mcap --config S2 --quiet -o missing >/dev/null
write_bag seven.mcap --hostile seven-rows
"$wb" replay seven.mcap "${bag_topics[@]}" --units-from circle.mcap --config S2 --quiet -o seven >/dev/null
"$python" - storm/result.json missing/result.json seven/result.json <<'PY'
import json, sys
storm, missing, seven = (json.load(open(p)) for p in sys.argv[1:4])
assert storm["rm3_bag"]["unavailable_readings"] > 0 and storm["rm3_bag"]["unzeroed_whiskers"] == [], storm["rm3_bag"]
assert "per_loop" in storm
diagonal = {9 * k for k in range(8)}  # the writer leaves out col == row
assert missing["rm3_bag"]["unzeroed_whiskers"] and set(missing["rm3_bag"]["unzeroed_whiskers"]) <= diagonal, missing["rm3_bag"]
assert "per_loop" not in missing  # no --topic-truth: not scored
row7 = set(range(56, 64))
assert seven["rm3_bag"]["unzeroed_whiskers"] and set(seven["rm3_bag"]["unzeroed_whiskers"]) <= row7, seven["rm3_bag"]
print("storm:", storm["rm3_bag"]["unavailable_readings"], "readings flagged; missing sensors left out:",
      missing["rm3_bag"]["unzeroed_whiskers"], "; row 7 left out:", seven["rm3_bag"]["unzeroed_whiskers"])
PY

# Stamps that go backwards and a whiskers topic of another type are refused, and leave no result.
expect_failure() {  # PATTERN OUT BAG
  local pattern=$1 out=$2 bag=$3
  if "$wb" replay "$bag" "${bag_topics[@]}" --quiet -o "$out" 2>err.txt >/dev/null; then
    echo "replay of $bag should have failed"; exit 1
  fi
  grep -qF -- "$pattern" err.txt || { echo "error does not name '$pattern':"; cat err.txt; exit 1; }
  [ ! -e "$out/result.json" ] || { echo "$out/result.json was written"; exit 1; }
  cat err.txt
}
# Without a bag option the file is taken for a dataset, and the error says how to replay a bag.
if "$wb" replay bag.mcap --quiet -o as_dataset 2>err.txt >/dev/null; then echo "bag replayed as a dataset"; exit 1; fi
grep -qF "no 'whiskerbench' metadata record: expected a whiskerbench dataset written by DatasetWriter (docs/dataset.md); a robot's bag replays with --rm3-bag or --topic-* (docs/dataset.md)" err.txt ||
  { echo "no hint at --rm3-bag:"; cat err.txt; exit 1; }
write_bag unsorted.mcap --hostile unsorted
expect_failure "on /whiskers the stamp 48.200000000000003 s follows 48.25 s: expected header stamps strictly increasing" \
  unsorted unsorted.mcap
write_bag wrong.mcap --hostile wrong-type
expect_failure "topic /whiskers has schema \"std_msgs/msg/String\"" wrong wrong.mcap
echo "rm3 bag replays: ok"
