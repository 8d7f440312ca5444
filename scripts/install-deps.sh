#!/usr/bin/env bash
# Installs what tarsus needs from Debian packages. Idempotent, quiet, safe to re-run.
# Usage: scripts/install-deps.sh [--test]   (--test adds what the test suite needs)
set -euo pipefail

build_pkgs=(g++ cmake make pkg-config libeigen3-dev libopenmesh-dev nlohmann-json3-dev
  libcli11-dev libtomlplusplus-dev libsqlite3-dev)
test_pkgs=(libgtest-dev libgmock-dev libbenchmark-dev python3-scipy)

want=("${build_pkgs[@]}")
if [[ "${1:-}" == "--test" ]]; then want+=("${test_pkgs[@]}"); fi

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
