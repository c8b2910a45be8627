#!/usr/bin/env bash
# Installs the Debian 12 packages hatch needs, only those that are missing (idempotent,
# quiet when everything is there). Run as root (or with sudo available).
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libopenimageio-dev libgtest-dev clang-format
  libassimp-dev nlohmann-json3-dev libglm-dev libpng-dev
  libglfw3-dev libimgui-dev xvfb xauth xdotool libx11-dev
  libeigen3-dev
  clang-14 libfuzzer-14-dev libclang-rt-14-dev
)
# --model-data: also the public model files docs/real_models.md is measured on (not needed to
# build or test; docs/figures/real_models/render.sh uses them).
if [ "${1:-}" = "--model-data" ]; then
  packages+=(assimp-testmodels glmark2-data libcgal-demo flightgear-data-models)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "hatch: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
