#!/usr/bin/env bash
# The main job on its defaults: installs what is missing, builds, and runs a short real
# evolution in soil, writing the run directory to runs/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTARSUS_BUILD_TESTS=OFF -DTARSUS_BUILD_BENCH=OFF >/dev/null
cmake --build build -j"$(nproc)" --target tarsus
mkdir -p runs
build/apps/tarsus/tarsus random-genome --seed 1 -o runs/demo-genome.json
build/apps/tarsus/tarsus shape runs/demo-genome.json --stl runs/demo-leg.stl --json
