#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default test suite (everything not
# labelled slow). Usage: scripts/test.sh [extra ctest args], e.g. scripts/test.sh -L slow
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --test
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTARSUS_BUILD_TESTS=ON >/dev/null
cmake --build build -j"$(nproc)"
if (($#)); then
  ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
else
  ctest --test-dir build --output-on-failure -j"$(nproc)" -LE slow
fi
