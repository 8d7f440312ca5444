#!/usr/bin/env bash
# The main job on its defaults: installs what is missing, builds, runs a short real
# evolution in soil (population 20, 30 generations, dry sand, all cores) and writes its
# report. The run directory runs/demo/ is recreated each time; open
# runs/demo/report/index.html in a browser.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target tarsus
tarsus=build/apps/tarsus/tarsus
rm -rf runs/demo
mkdir -p runs
"$tarsus" evolve --env soil --generations 30 --seed 1 --out runs/demo
"$tarsus" report runs/demo -o runs/demo/report
echo "demo: best legs in runs/demo/legs/, report in runs/demo/report/index.html"
