#!/usr/bin/env bash
# Quick start, command 2: install what is missing, build, run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
# OpenMP threads that spin on a shared 2-core machine slow the solver up to 10x; wait passively.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
./scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
