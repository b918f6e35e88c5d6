#!/usr/bin/env bash
# Installs the Debian packages inkfin needs, and only those that are missing.
# Usage: scripts/install-deps.sh [--tests | --bench]
#   --tests adds what the test suite needs (including the benchmark's smoke run),
#   --bench adds that and what the benchmark compares against (Blender).
set -euo pipefail

packages=(
  # build
  cmake ninja-build g++ pkg-config
  # inkbake: importers and geometry
  libtinygltf-dev nlohmann-json3-dev libdraco-dev libosd-dev libeigen3-dev libsuitesparse-dev
  # command lines
  libcli11-dev
  # inkview: window, GL loader, headless EGL, math, PNG
  libglfw3-dev libepoxy-dev libegl-dev libgl-dev libglm-dev libstb-dev
  # inkview's settings panel (Dear ImGui; its GLFW and OpenGL 3 backends ship as sources)
  libimgui-dev
  # Mesa's software rasterizer: renders headless (EGL surfaceless) on a machine without a GPU
  libgl1-mesa-dri libegl-mesa0
)
if [[ "${1:-}" == "--tests" || "${1:-}" == "--bench" ]]; then
  packages+=(libgtest-dev libgmock-dev libbenchmark-dev libxxhash-dev glslang-tools xvfb xauth
             # the install test builds a project against the package with Make as well as Ninja
             make
             # inkview --turntable encodes .mp4 and .gif with ffmpeg; the tests count frames with ffprobe
             ffmpeg
             # the benchmark (its smoke run is a test): parse floor, GLB converter, table and plot
             libtinyobjloader-dev gltfpack python3 python3-matplotlib)
fi
if [[ "${1:-}" == "--bench" ]]; then
  packages+=(blender)  # the peer: Freestyle lines
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo=""
[[ $(id -u) -eq 0 ]] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
