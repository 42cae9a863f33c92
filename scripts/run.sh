#!/usr/bin/env bash
# The main job from a fresh Debian 12 machine: installs what is missing, builds the shaker
# binary and runs it. Until scenes land, the main job animates the shipped check-watch style through the clip
# language and prints what it made.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "${SHAKER_JOBS:-$(nproc)}" --target shaker
build/engine/app/shaker demo "$@"
