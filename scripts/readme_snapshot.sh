#!/usr/bin/env bash
# The README's snapshot: the 8-shape driven 5 times (the thesis's final test:
# configuration S2, 5 loops) on test seed 100, replayed with the SLAM core and
# drawn by `whiskerbench render`. Writes docs/images/readme_eight_5loops.png
# and prints the per-loop errors the caption quotes. Run after scripts/build.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
wb=build/apps/whiskerbench
$wb simulate --track eight --loops 5 --seed 100 --quiet -o "$work/eight.mcap"
$wb replay "$work/eight.mcap" --config S2 --slam core -o "$work/run"
$wb render "$work/run" --width 1200 --height 800 -o docs/images/readme_eight_5loops.png
