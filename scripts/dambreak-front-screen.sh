#!/usr/bin/env bash
# Screens scene overrides for the dam-break surge front: runs dambreak_front_probe at
# dt_max x 0.98, 0.99, 1.00, 1.01, 1.02 (one run's mean |dZ| moves by about +-0.01 with such
# a change) and prints each run's mean |dZ| against the K&O MPS curve, then their mean, min
# and max: the spread the validation's bars are chosen from (tests/mps/dambreak_test.cpp).
# Usage: [FACTORS="0.98 0.99 ..."] scripts/dambreak-front-screen.sh [BUILD_DIR] [KEY=VALUE...], e.g.
#   scripts/dambreak-front-screen.sh build solver.gradient=pmin solver.source=standard
# A time.dt_max given here is the base of the perturbation; FACTORS replaces the five factors.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
base=0.001
args=()
for a in "$@"; do
  if [[ $a == time.dt_max=* ]]; then base=${a#time.dt_max=}; else args+=("$a"); fi
done
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
for f in ${FACTORS:-0.98 0.99 1.00 1.01 1.02}; do
  dt=$(awk -v b="$base" -v f="$f" 'BEGIN { printf "%.8g", b * f }')
  { "$build/tests/mps/dambreak_front_probe" "time.dt_max=$dt" "${args[@]}" || true; } |
    awk -v f="$f" '/^mean/ { print f, $5 } /^failed/ { print f, "failed" }'
done | awk -v what="${*:-defaults}" '{ printf "dt_max x %s: %s\n", $1, $2 } $2 == "failed" { bad++; next }
  { s += $2; n++; if (n == 1 || $2 < lo) lo = $2; if ($2 > hi) hi = $2 }
  END { if (n) printf "%s: mean |dZ| vs K&O MPS %.3f (min %.3f, max %.3f, %d runs)", what, s / n, lo, hi, n;
        else printf "%s: no run finished", what; printf "%s\n", bad ? sprintf(", %d runs failed", bad) : "" }'
