#!/usr/bin/env bash
# CI's fuzz stage: builds the libFuzzer targets with clang under ASan + UBSan in build-fuzz/
# and runs each for a fixed time (default 60 s; FUZZ_SECONDS=N) on the corpus kept in
# tests/fuzz/corpus. A crash, sanitizer report, leak, timeout (> 10 s an input) or an
# input over 2 GiB fails the stage; the input that did it is left in build-fuzz/findings/.
# Inputs the run finds new coverage with go to build-fuzz/corpus-*, never into the tree.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-60}
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DBREAKWAVE_FUZZ=ON -DBREAKWAVE_BUILD_ENGINE=OFF \
  -DBREAKWAVE_BUILD_BAKE=OFF -DBREAKWAVE_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}"
cmake --build build-fuzz -j"$(nproc)" --target asset_fuzzer create_fuzzer
mkdir -p build-fuzz/findings
for fuzzer in asset_fuzzer create_fuzzer; do
  echo "== $fuzzer: ${seconds} s on tests/fuzz/corpus"
  mkdir -p "build-fuzz/corpus-$fuzzer"
  build-fuzz/tests/fuzz/$fuzzer -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix=build-fuzz/findings/ "build-fuzz/corpus-$fuzzer" tests/fuzz/corpus
done
