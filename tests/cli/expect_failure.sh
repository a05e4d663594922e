#!/bin/sh
# Usage: expect_failure.sh PATTERN COMMAND...
# Passes when COMMAND exits non-zero and its standard error matches PATTERN.
pattern=$1
shift
err=$(mktemp)
if "$@" 2>"$err" >/dev/null; then
  echo "expected a non-zero exit from: $*"
  rm -f "$err"
  exit 1
fi
if ! grep -q -- "$pattern" "$err"; then
  echo "standard error does not match '$pattern':"
  cat "$err"
  rm -f "$err"
  exit 1
fi
cat "$err"
rm -f "$err"
