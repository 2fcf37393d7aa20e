#!/usr/bin/env bash
# Installs the Debian 12 packages breakwave needs to build, test and render headless.
# Idempotent: asks apt only for what is missing. Not root: prints the apt command.
set -euo pipefail

# The one list of packages (build tools, libraries, headless Mesa, test tools).
PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libglm-dev libzstd-dev
  libeigen3-dev libtomlplusplus-dev libcli11-dev
  libsdl2-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libgbm1 libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
)

# Optional: only scripts/trade-report.sh needs it, to draw docs/images/trade-*.png
# (`./scripts/install-deps.sh --plots` installs the list above and these).
PLOT_PACKAGES=(gnuplot-nox)

if [[ "${1:-}" == "--list" ]]; then
  printf '%s\n' "${PACKAGES[@]}"
  exit 0
fi
if [[ "${1:-}" == "--plots" ]]; then
  PACKAGES+=("${PLOT_PACKAGES[@]}")
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

cmd="apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "install-deps: missing packages: ${missing[*]}" >&2
  echo "install-deps: run as root:  sudo sh -c '$cmd'" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
