#!/usr/bin/env bash
# The unit tests again, built with AddressSanitizer + UndefinedBehaviorSanitizer
# (CMakePresets.json "asan"; any report fails its test), and a leak check on a
# real replay. Run after scripts/test.sh, which installs the dependencies.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset asan >/dev/null
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan_suppressions.txt"
build-asan/apps/whiskerbench simulate --track line --duration 20 --quiet -o build-asan/leak_check.mcap >/dev/null
build-asan/apps/whiskerbench replay build-asan/leak_check.mcap --config S2 --slam core --quiet -o build-asan/leak_check_run >/dev/null
echo "sanitizers: unit tests and a replay ran without a report"
