#!/usr/bin/env bash
# Installs the Debian 12 packages Pomegranate-VK needs to build, test and run its
# demos. Idempotent: packages already present (checked with dpkg -s) are skipped, and
# apt is only touched when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  mesa-vulkan-drivers libvulkan-dev vulkan-tools vulkan-validationlayers
  glslang-tools glslang-dev spirv-tools spirv-headers
  libglm-dev libgtest-dev libpng-dev nlohmann-json3-dev libxcb1-dev
  xvfb xauth gfxreconstruct imagemagick python3
  piglit
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg -s "$p" >/dev/null 2>&1; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
