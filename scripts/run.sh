#!/usr/bin/env bash
# The main job from a fresh Debian 12 machine: installs what is missing, builds the shaker
# binary and runs the main job: the default scene, then one small scene per motion model.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "${SHAKER_JOBS:-$(nproc)}" --target shaker
# The main job: the shipped default scene (two actors who notice each other, check their
# watches, shuffle closer and touch hands), rendered and measured into out/.
build/engine/app/shaker run --out out "$@"
# One small scene per motion model, measured (no frames) into out/scenes/<scene>/.
for scene in scenes/*.toml; do
  name=$(basename "$scene" .toml)
  [ "$name" = default ] && continue
  build/engine/app/shaker run "$scene" --no-render --out "out/scenes/$name"
done
