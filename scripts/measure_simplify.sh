#!/usr/bin/env bash
# Measures shape simplification (issue 13): for each scan and for the noisy test sphere, bakes
# with `inkbake --simplify`, renders fill-only and lines-only pictures at S = 0 (exact paper
# shading, `inkview --simplify 0`) and at the default S (no flag), and prints per model what
# tests/render/picture_shapes.h measures: small black islands in the fill (under 0.05% of the
# model's area) and all islands, short ink pieces in the lines (under 30 px) and all pieces, and
# the IoU of the large black shapes (over 1% of the model) against S = 0's. For the sphere also
# the IoU against the noise-free sphere at S = 0 (the issue asks >= 0.9 at the default S, with
# at least 80% fewer small islands and short pieces than at S = 0). Not a test: nothing is asserted.
#
# Usage: scripts/measure_simplify.sh [OPTIONS] [MODEL[@AZ,EL] ...]
#   --build DIR          the build folder (default: build); needs bin/inkbake, bin/inkview and
#                        the test build's bin/measure_shapes and bin/write_scan_sphere
#   --keep DIR           keep the baked files and pictures in DIR (default: a temporary folder, removed)
#   --size WxH           picture size (default: 768x768)
#   --lines-passes LIST  the lines-only render's passes (default: outline, inkview's one line pass by default)
#   --before-simplify    for a build without --simplify yet: bake without it and render S = 0 only,
#                        as plain inkview (what --simplify 0 will draw)
# Models default to the scans of ../shared/testdata/real (each with the view that shows its
# front) and the scan sphere; MODEL@AZ,EL gives a model its --view; the MODEL scan_sphere is the
# test sphere (tests/render/test_meshes.h's make_scan_sphere, written by write_scan_sphere).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build"
keep=""
size=768x768
lines_passes=outline
before_simplify=0
background=ff0000  # a colour the drawing never takes: the fill is black or grey-white, the ink black
models=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=${2:?--build needs a folder}; shift 2 ;;
    --keep) keep=${2:?--keep needs a folder}; shift 2 ;;
    --size) size=${2:?--size needs WxH}; shift 2 ;;
    --lines-passes) lines_passes=${2:?--lines-passes needs a list}; shift 2 ;;
    --before-simplify) before_simplify=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) echo "measure_simplify.sh: unknown option '$1' (see --help)" >&2; exit 1 ;;
    *) models+=("$1"); shift ;;
  esac
done
build=$(cd "$build" && pwd)
bin="$build/bin"
for program in inkbake inkview measure_shapes write_scan_sphere; do
  if [ ! -x "$bin/$program" ]; then
    echo "measure_simplify.sh: $bin/$program is missing; build it:" \
         "cmake --build $build --target inkbake inkview measure_shapes write_scan_sphere" \
         "(a build configured with -DINKFIN_BUILD_TESTS=ON)" >&2
    exit 1
  fi
done
if [ $before_simplify -eq 0 ] && ! "$bin/inkbake" --help 2>&1 | grep -q -- '--simplify'; then
  echo "measure_simplify.sh: this inkbake has no --simplify yet; --before-simplify measures exact shading only" >&2
  exit 1
fi
if [ -n "$keep" ]; then
  mkdir -p "$keep"
  work=$(cd "$keep" && pwd)
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi

# The sphere of the issue's test, noisy and clean, from the test suite's own generator.
"$bin/write_scan_sphere" "$work/scan_sphere.obj"
"$bin/write_scan_sphere" "$work/scan_sphere_clean.obj" --clean
if [ ${#models[@]} -eq 0 ]; then
  real="$root/../shared/testdata/real"
  # The scans among the shared test data: the Stanford bunny three times (the full scan, trimesh's
  # reduced one, and the cleaned OBJ), Demosthenes (photogrammetry) and the Max Planck bust (a
  # decimated scan, its face toward -Z). The rest are modelled or remeshed surfaces.
  for scan in bun_zipper.ply bunny.ply stanford-bunny.obj demosthenes-low-res.obj decimated-max.obj@180,0; do
    if [ -f "$real/${scan%@*}" ]; then
      models+=("$real/$scan")
    else
      echo "measure_simplify.sh: $real/${scan%@*} not found, left out" >&2
    fi
  done
  models+=(scan_sphere)
fi

bake_args=(--simplify)
[ $before_simplify -eq 1 ] && bake_args=()
# The two settings measured: S = 0 and the default; before --simplify exists, plain inkview only.
if [ $before_simplify -eq 1 ]; then
  settings=(exact)
else
  settings=(0 default)
fi
settings_args() {  # the inkview words of a setting
  case "$1" in
    exact|default) ;;
    *) echo --simplify "$1" ;;
  esac
}

# render MODEL.emesh OUT_PREFIX VIEW SETTING: OUT_PREFIX.fill.png and OUT_PREFIX.lines.png
render() {
  local file=$1 out=$2 view=$3 setting=$4 look
  look=(--headless --size "$size" --background "$background")
  [ -n "$view" ] && look+=(--view "$view")
  # shellcheck disable=SC2207  # settings_args prints plain words
  look+=($(settings_args "$setting"))
  "$bin/inkview" "$file" "${look[@]}" --passes fill -o "$out.fill.png"
  "$bin/inkview" "$file" "${look[@]}" --passes "$lines_passes" -o "$out.lines.png"
}

field() {  # field JSON NAME: the value of NAME in measure_shapes' one line
  sed -n "s/.*\"$2\": \([^,}]*\).*/\1/p" <<<"$1"
}

percent_fewer() {  # percent_fewer BEFORE AFTER: how many percent fewer AFTER has, or - when BEFORE is 0
  if [ "$1" -eq 0 ]; then echo -; else echo "$(( (100 * ($1 - $2)) / $1 ))%"; fi
}

# The noise-free sphere at exact shading: the shape the noisy sphere's should keep.
clean_reference=""
bake() {  # bake MODEL OUT.emesh
  "$bin/inkbake" "$1" -o "$2" "${bake_args[@]}" >/dev/null
}

header=$(printf '%-26s %-8s %13s %8s %13s %7s %10s %10s' model S small_islands islands short_pieces pieces iou_vs_S0 iou_clean)
echo "$header"
echo "${header//?/-}"
for entry in "${models[@]}"; do
  model=${entry%@*}
  view=""
  [ "$entry" != "$model" ] && view=${entry##*@}
  [ "$model" = scan_sphere ] && model="$work/scan_sphere.obj"
  name=$(basename "${model%.*}")
  base="$work/$name"
  bake "$model" "$base.emesh"
  is_sphere=0
  if [ "$model" = "$work/scan_sphere.obj" ]; then
    is_sphere=1
    if [ -z "$clean_reference" ]; then
      bake "$work/scan_sphere_clean.obj" "$work/scan_sphere_clean.emesh"
      render "$work/scan_sphere_clean.emesh" "$work/scan_sphere_clean.${settings[0]}" "$view" "${settings[0]}"
      clean_reference="$work/scan_sphere_clean.${settings[0]}.fill.png"
    fi
  fi
  first_small="" first_short=""
  for setting in "${settings[@]}"; do
    render "$base.emesh" "$base.$setting" "$view" "$setting"
    reference="$base.${settings[0]}.fill.png"
    figures=$("$bin/measure_shapes" --fill "$base.$setting.fill.png" --lines "$base.$setting.lines.png" \
                --reference-fill "$reference" --background "$background")
    iou_clean=-
    if [ $is_sphere -eq 1 ]; then
      iou_clean=$(field "$("$bin/measure_shapes" --fill "$base.$setting.fill.png" --lines "$base.$setting.lines.png" \
                             --reference-fill "$clean_reference" --background "$background")" large_iou)
    fi
    small=$(field "$figures" small_islands)
    short=$(field "$figures" short_pieces)
    printf '%-26s %-8s %13s %8s %13s %7s %10s %10s\n' "$name" "$setting" "$small" "$(field "$figures" islands)" \
      "$short" "$(field "$figures" pieces)" "$(field "$figures" large_iou)" "$iou_clean"
    if [ -z "$first_small" ]; then
      first_small=$small first_short=$short
    else
      printf '%-26s %-8s %13s %8s %13s\n' "" "fewer" "$(percent_fewer "$first_small" "$small")" "" \
        "$(percent_fewer "$first_short" "$short")"
    fi
  done
done
[ -n "$keep" ] && echo "pictures and baked files in $work"
exit 0
