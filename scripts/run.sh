#!/usr/bin/env bash
# The main job from a fresh Debian 12 machine: installs what is missing, builds the shaker
# binary and runs it. Until scenes land, the main job performs one action of each motion model
# (a reach with the left hand, a check of the watch, a peer, a foot-shuffle) and a script of
# segued actions of all four, each measured and rendered into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "${SHAKER_JOBS:-$(nproc)}" --target shaker
build/engine/app/shaker act reach target=0.3,1.2,0.45 --out out/reach "$@"
build/engine/app/shaker act check-watch hand=right --style impatient --out out/check-watch "$@"
build/engine/app/shaker act peer target=-1,1.6,2 --out out/peer "$@"
build/engine/app/shaker act foot-shuffle displacement=0.3,0,0.2 turn=20 --out out/foot-shuffle "$@"
build/engine/app/shaker act check-watch then reach target=0.3,1.25,0.45 then \
  foot-shuffle displacement=-0.2,0,0.3 turn=-30 then peer target=1,1.6,2 then \
  reach target=-0.3,1.1,0.4 transition-geometry=blend --out out/script "$@"
