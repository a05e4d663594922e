#!/usr/bin/env bash
# `export` writes the same bytes twice from the same dataset and options, prints
# the SHA-256 of what it wrote, writes other bytes with another compression, and
# a refused or interrupted export leaves nothing behind. Leaves OUTPUT_DIR/contacts.mcap and
# the command's output, OUTPUT_DIR/contacts.txt, for the independent reader
# (tests/node/read_contacts.mjs).
# Usage: export_contacts.sh WHISKERBENCH DATASET OUTPUT_DIR
set -euo pipefail
wb=$1
dataset=$2
out=$3
rm -rf "$out"
mkdir -p "$out"
fail() { echo "$*"; exit 1; }

"$wb" export "$dataset" --config S2 --quiet -o "$out/contacts.mcap" >"$out/contacts.txt"
"$wb" export "$dataset" --config S2 --quiet -o "$out/again.mcap" >/dev/null
cmp "$out/contacts.mcap" "$out/again.mcap" || fail "the same export gave other bytes"
printed=$(sed -n 's/^sha256 *//p' "$out/contacts.txt")
[[ $printed == $(sha256sum "$out/contacts.mcap" | cut -d' ' -f1) ]] ||
  fail "printed sha256 '$printed' is not the file's"
grep -Eq "^frames +[1-9][0-9]* PointCloud2 on /whiskers/contacts" "$out/contacts.txt" || fail "no frames line"

"$wb" export "$dataset" --config S2 --compression none --quiet -o "$out/uncompressed.mcap" >/dev/null
if cmp -s "$out/contacts.mcap" "$out/uncompressed.mcap"; then fail "--compression none wrote the zstd bytes"; fi

# Not a dataset: refused after the output was created, which is then removed.
if "$wb" export "$0" --quiet -o "$out/refused.mcap" >/dev/null 2>"$out/refused.err"; then
  fail "exported a file that is not a dataset"
fi
grep -q "McapReader" "$out/refused.err" || fail "unexpected error: $(cat "$out/refused.err")"
if compgen -G "$out/*.partial-*" >/dev/null || [[ -e $out/refused.mcap ]]; then
  fail "a refused export left $(ls "$out")"
fi
# SIGINT: stopped at the next frame, nothing left (60 s of the line: about 2 s of exporting, long enough to interrupt).
"$wb" simulate --track line --duration 60 --quiet -o "$out/line_60s.mcap" >/dev/null
"$wb" export "$out/line_60s.mcap" --quiet -o "$out/interrupted.mcap" >/dev/null 2>"$out/interrupted.err" &
pid=$!
sleep 0.8
kill -INT $pid
if wait $pid; then fail "export finished before SIGINT or ignored it"; fi
grep -q "interrupted; no export written to '$out/interrupted.mcap'" "$out/interrupted.err" ||
  fail "unexpected error: $(cat "$out/interrupted.err")"
if compgen -G "$out/interrupted.mcap*" >/dev/null; then fail "SIGINT left $(ls "$out"/interrupted.mcap*)"; fi
echo "export: same bytes twice, sha256 as printed, nothing left by a refusal or SIGINT"
