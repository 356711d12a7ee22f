#!/usr/bin/env bash
# Installs every Debian 12 package vsl needs to build, render and test.
# Non-interactive and idempotent; returns at once when all are present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git python3 python3-matplotlib python3-distributed
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools spirv-tools
  libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libopenexr-dev
  libdraco-dev libmeshoptimizer-dev
  libembree-dev libnanoflann-dev libtbb-dev
  libglfw3-dev libimgui-dev xvfb xauth
  libgtest-dev libbenchmark-dev clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
