#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build,
# simulate the thesis circle track (3 loops, seed 7) into out/circle.mcap.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh
mkdir -p out
build/apps/whiskerbench simulate --track circle --loops 3 --seed 7 -o out/circle.mcap
