#!/usr/bin/env bash
# The unit tests under AddressSanitizer + UndefinedBehaviorSanitizer, in build-asan/.
# The engine (Mesa) and the long validation runs are left out: this build hunts memory
# errors in our own code.
set -euo pipefail
cd "$(dirname "$0")/.."
# OpenMP threads that spin on a shared 2-core machine slow the solver up to 10x; wait passively.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
./scripts/install-deps.sh
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBREAKWAVE_SANITIZE=ON \
  -DBREAKWAVE_BUILD_ENGINE=OFF -DBREAKWAVE_BUILD_BENCHMARKS=OFF
cmake --build build-asan -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -L unit
