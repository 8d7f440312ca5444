#!/usr/bin/env bash
# Installs what tarsus needs from Debian packages. Idempotent, quiet, safe to re-run.
# Usage: scripts/install-deps.sh [--test]   (--test adds what the test suite needs)
set -euo pipefail

build_pkgs=(g++ cmake make pkg-config libeigen3-dev libopenmesh-dev nlohmann-json3-dev
  libcli11-dev libtomlplusplus-dev libsqlite3-dev libopenmpi-dev openmpi-bin sqlite3 xz-utils)
test_pkgs=(libgtest-dev libgmock-dev libbenchmark-dev calculix-ccx python3-scipy chromium)

want=("${build_pkgs[@]}")
if [[ "${1:-}" == "--test" ]]; then want+=("${test_pkgs[@]}"); fi
# --bench (any position): reference engines for bench/*_compare.sh, not needed by the tests.
bench_pkgs=(liggghts bc)
for a in "$@"; do if [[ "$a" == "--bench" ]]; then want+=("${bench_pkgs[@]}"); fi; done

missing=()
for p in "${want[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# Report assets (web/: three.js and uPlot for `tarsus report`) from the npm registry with
# `npm ci` (Debian's nodejs/npm when npm is missing). Skipped when already installed.
install_web_assets() {
  local web sudo=""
  web="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/web"
  [[ -f "$web/package-lock.json" ]] || return 0
  if [[ -f "$web/node_modules/.package-lock.json" && "$web/node_modules/.package-lock.json" -nt "$web/package-lock.json" ]]; then
    return 0
  fi
  if [[ $(id -u) -ne 0 ]]; then sudo=sudo; fi
  if ! command -v npm >/dev/null 2>&1; then
    echo "install-deps: installing nodejs npm"
    DEBIAN_FRONTEND=noninteractive $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
  fi
  echo "install-deps: npm ci --prefix web"
  npm ci --prefix "$web" --no-audit --no-fund --loglevel=error >/dev/null
}
install_web_assets
