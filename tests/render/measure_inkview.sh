#!/usr/bin/env bash
# Measures inkview (issue 3's numbers; not a test, timings are not asserted anywhere):
#   start to first frame, split into EGL context, map+check, programs, upload and first draw;
#   frame time of each pass and fin mode at 1024x1024; the GPU memory of each fin mode.
# Usage: tests/render/measure_inkview.sh BUILD_DIR [MODEL.emesh | MODEL.obj ...]
# Without models it bakes samples/spot.obj and, where ../shared/testdata is present, the
# Stanford bunny (69k triangles). Frame times are medians of 20 frames: on a shared machine,
# compare the ratios to the fill of the same run, not the milliseconds across runs.
set -euo pipefail
build=${1:?usage: measure_inkview.sh BUILD_DIR [MODEL ...]}
shift
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
inkview="$build/bin/inkview"
inkbake="$build/bin/inkbake"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

models=("$@")
if [ ${#models[@]} -eq 0 ]; then
  models=("$root/samples/spot.obj")
  bunny="$root/../shared/testdata/real/stanford-bunny.obj"
  [ -f "$bunny" ] && models+=("$bunny")
fi

for model in "${models[@]}"; do
  file="$model"
  if [[ "$model" != *.emesh ]]; then
    file="$work/$(basename "${model%.*}").emesh"
    "$inkbake" "$model" -o "$file" >/dev/null
  fi
  echo "== $(basename "$model")"
  for fins in paper pulled geometry; do
    # Three cold starts each; the fastest is the least disturbed by other work on the machine.
    for run in 1 2 3; do
      "$inkview" "$file" --headless -o "$work/out.png" --view 30,15 --fins "$fins" --profile 2>&1 | grep 'first frame'
    done | sort -t'>' -k2 -n | head -n 1
  done
  "$inkview" "$file" --headless -o "$work/out.png" --view 30,15 --bench 20 2>&1 | grep '^bench:'
done
