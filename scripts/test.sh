#!/usr/bin/env bash
# The test suite on a fresh Debian 12 machine: install what is missing (with
# Node.js and the npm readers, and numpy, that the independent checks use),
# build, run ctest on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh --tests
npm ci --prefix tests/node --no-audit --no-fund --loglevel=error
scripts/build.sh
ctest --test-dir build -j2 --output-on-failure
