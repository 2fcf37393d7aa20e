#!/usr/bin/env bash
# Installs what is missing and builds the Release tree in build/ (shared by demo.sh and test.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
