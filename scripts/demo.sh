#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build, bake the default beach, play it
# headless; writes out/beach.bwave, out/beach.png and out/bench.json, prints the summary.
set -euo pipefail
cd "$(dirname "$0")/.."
# OpenMP threads that spin on a shared 2-core machine slow the solver up to 10x, while a
# passive wait turns every barrier into a futex sleep. A short spin before sleeping is as fast
# as libgomp's default spin on an idle machine (beach, 2 threads: 5.7 s against 5.3-6.0 s for
# 2500 steps, 6.0-6.4 s passive), with 8.2-8.3 s of CPU against 6.8-7.1 passive and 10.5-11.8
# spinning (docs/performance.md).
export GOMP_SPINCOUNT=${GOMP_SPINCOUNT:-10000}
./scripts/build.sh
mkdir -p out
./build/bake/breakwave-bake bake data/scenes/beach.toml -o out/beach.bwave
./build/bake/breakwave-bake info out/beach.bwave
# Game scale (the breaker 1.5 m high) by default; the picture is the crest view at the
# moment the crest overturns most (the first measured frame), the timings that view's.
./build/engine/breakwave-bench out/beach.bwave --frames 300 --lines 256 --size 1280x720 \
  --camera crest --time overturn --warmup 0 --png-frame 0 --png out/beach.png --json out/bench.json
echo "demo: wrote out/beach.bwave, out/beach.png, out/bench.json"
