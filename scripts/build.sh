#!/usr/bin/env bash
# Configures and builds inkfin in build/ (or $INKFIN_BUILD_DIR) with Ninja. Extra arguments go to
# cmake; the build type defaults to Release.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${INKFIN_BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" --parallel "$(nproc)"
