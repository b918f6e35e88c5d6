#!/usr/bin/env bash
# The main job on a bundled sample: installs what is missing, builds, bakes samples/spot.obj,
# prints what `emesh info` says, renders a picture, and opens the viewer where there is a display.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" -DINKFIN_BUILD_TESTS=OFF
build=${INKFIN_BUILD_DIR:-$root/build}
out=$root/out
mkdir -p "$out"

"$build/bin/inkbake" "$root/samples/spot.obj" -o "$out/spot.emesh" -v
"$build/bin/emesh" info "$out/spot.emesh"
"$build/bin/inkview" "$out/spot.emesh" --headless -o "$out/spot.png" --view 140,20 --size 800x800 --alpha 0.3 --line-width 5 --msaa 4
echo "rendered $out/spot.png"
if [[ -n "${DISPLAY:-}" || -n "${WAYLAND_DISPLAY:-}" ]]; then
  "$build/bin/inkview" "$out/spot.emesh"
else
  echo "no display: skipping the viewer window (run: $build/bin/inkview $out/spot.emesh)"
fi
