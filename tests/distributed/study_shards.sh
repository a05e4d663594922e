#!/usr/bin/env bash
# Shared by the distributed tests: the small study they shard, its unsharded
# run, and the comparison of a merge with it.
#   grid             the study's arguments (without -o and --shard)
#   run_unsharded W OUT   the whole study into OUT
#   same_as_unsharded W OUT MERGED   fails unless MERGED's study.json and
#                    report.md are the bytes of the unsharded one's
grid=(study --tracks line,circle --configs S2,N3 --estimators odometry,core --loops 1 -q -j 1)

run_unsharded() {
  "$1" "${grid[@]}" -o "$2/unsharded" >/dev/null
}

same_as_unsharded() {
  local out=$2 merged=$3
  cmp "$out/unsharded/phase1/study.json" "$merged/phase1/study.json"
  cmp "$out/unsharded/phase1/report.md" "$merged/phase1/report.md"
  cmp "$out/unsharded/phase1/snapshots/circle.png" "$merged/phase1/snapshots/circle.png"
  for run in "$out"/unsharded/phase1/runs/*/*/; do
    cmp "$run/estimate.tum" "$merged/phase1/runs/${run#"$out"/unsharded/phase1/runs/}estimate.tum"
  done
}
