#!/usr/bin/env bash
# Installs the Debian 12 packages ps1x builds and tests with. Idempotent; needs root (or sudo).
set -euo pipefail
pkgs=(g++ clang cmake ninja-build pkg-config git
  glslang-dev glslang-tools spirv-tools
  libvulkan-dev mesa-vulkan-drivers vulkan-tools vulkan-validationlayers
  libglm-dev libopenimageio-dev libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev libboost-wave-dev libboost-thread-dev libxxhash-dev clang-format
  libclang-rt-14-dev chromium)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
