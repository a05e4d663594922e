#!/usr/bin/env bash
# A study run as 3 shards by GNU parallel, two in one folder and one in
# another (as on two machines), merges into the unsharded study's bytes; a
# merge of a shard set that is incomplete, truncated or of another study is
# refused with the folder named, and writes nothing.
set -euo pipefail
wb=$1
out=$2
here=$(dirname "$0")
source "$here/study_shards.sh"
if ! command -v parallel >/dev/null; then echo "skipped: GNU parallel is not installed (apt-get install parallel)"; exit 77; fi
rm -rf "$out" && mkdir -p "$out"
run_unsharded "$wb" "$out"

parallel --halt now,fail=1 "$wb" "${grid[@]}" --shard {}/3 -o "$out/machine_{= \$_ = \$_ > 2 ? 'b' : 'a' =}" \
  '>' /dev/null ::: 1 2 3
"$wb" merge "$out/merged" "$out/machine_a" "$out/machine_b" >/dev/null
same_as_unsharded "$wb" "$out" "$out/merged"

refused() {  # refused PATTERN MERGE_ARGS...: merge fails, says PATTERN, writes nothing
  local pattern=$1; shift
  rm -rf "$out/never"
  if "$wb" merge "$out/never" "$@" 2>"$out/stderr" >/dev/null; then echo "merge $* was accepted"; exit 1; fi
  grep -qF -- "$pattern" "$out/stderr" || { echo "merge $*: expected '$pattern', got:"; cat "$out/stderr"; exit 1; }
  [[ ! -e $out/never ]] || { echo "merge $* wrote $out/never"; exit 1; }
}
refused "merge: shard 3 of 3 is missing" "$out/machine_a"
refused "merge: '$out/unsharded' holds no shard of a study" "$out/machine_a" "$out/unsharded"
refused "merge: shard 1 of 3 is given twice" "$out/machine_a" "$out/machine_a" "$out/machine_b"

cp -r "$out/machine_b" "$out/truncated"
rm "$out/truncated/phase1/runs/circle/N3_core_seed100/cell.json"
refused "merge: the run '$out/truncated/phase1/runs/circle/N3_core_seed100' of shard 3 of 3 is missing or incomplete" \
  "$out/machine_a" "$out/truncated"
head -c 100 "$out/machine_b/phase1/shards/shard-3-of-3.json" > "$out/truncated/phase1/shards/shard-3-of-3.json"
refused "merge: '$out/truncated/phase1/shards/shard-3-of-3.json' is not a complete shard manifest" \
  "$out/machine_a" "$out/truncated"

"$wb" "${grid[@]}" --voxel 0.02 --shard 3/3 -o "$out/foreign" >/dev/null
refused "is of another study than" "$out/machine_a" "$out/foreign"
echo "3 shards by GNU parallel merge into the unsharded study; incomplete, truncated and foreign shards are refused"
