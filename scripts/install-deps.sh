#!/usr/bin/env bash
# Installs every Debian 12 package Shaker needs to build and test. Idempotent and quiet when
# everything is already present; run as root (or with sudo available).
set -euo pipefail

# One list for the whole project; each issue adds its packages here.
packages=(
  build-essential cmake pkg-config git
  libvulkan-dev mesa-vulkan-drivers glslang-tools vulkan-validationlayers vulkan-tools
  libglfw3-dev libx11-dev libglm-dev libeigen3-dev libbullet-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  libpng-dev zlib1g-dev
  xvfb xauth
  libmujoco-dev python3-numpy
  nlohmann-json3-dev
  ffmpeg
  libtomlplusplus-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# Node and npm: the machine's own when present (Debian's npm conflicts with a preinstalled
# Node 20), Debian's otherwise. With them the tests' setup installs the npm packages they read
# our files with, pinned, into the build tree (tests/io/CMakeLists.txt): three (BVHLoader,
# GLTFLoader) and gltf-validator (the Khronos glTF validator).
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  missing+=(nodejs npm)
fi

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
