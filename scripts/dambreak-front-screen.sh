#!/usr/bin/env bash
# Screens scene overrides for the dam-break surge front: runs dambreak_front_probe at
# dt_max x 0.98, 0.99, 1.00, 1.01, 1.02 (one run's mean |dZ| moves by about +-0.01 with such
# a change) and prints the mean, min and max of mean |dZ| against the K&O MPS curve.
# Usage: scripts/dambreak-front-screen.sh [BUILD_DIR] [KEY=VALUE...], e.g.
#   scripts/dambreak-front-screen.sh build solver.gradient=pmin solver.source=standard
# A time.dt_max given here is the base of the perturbation.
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
for f in 0.98 0.99 1.00 1.01 1.02; do
  dt=$(awk -v b="$base" -v f="$f" 'BEGIN { printf "%.8g", b * f }')
  { "$build/tests/mps/dambreak_front_probe" "time.dt_max=$dt" "${args[@]}" || true; } | awk '/^mean/ { print $5 } /^failed/ { print "failed" }'
done | awk -v what="${*:-defaults}" '$1 == "failed" { bad++; next }
  { s += $1; n++; if (n == 1 || $1 < lo) lo = $1; if ($1 > hi) hi = $1 }
  END { if (n) printf "%s: mean |dZ| vs K&O MPS %.3f (min %.3f, max %.3f, %d runs)", what, s / n, lo, hi, n;
        else printf "%s: no run finished", what; printf "%s\n", bad ? sprintf(", %d runs failed", bad) : "" }'
