#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 machine: installs what is missing, builds, runs
# every test. `--sanitize` (or SHAKER_SANITIZE=1) builds with ASan+UBSan into build-asan/.
set -euo pipefail
cd "$(dirname "$0")/.."

sanitize="${SHAKER_SANITIZE:-0}"
for a in "$@"; do
  case "$a" in
    --sanitize) sanitize=1 ;;
    *) echo "test.sh: unknown option '$a' (known: --sanitize)" >&2; exit 2 ;;
  esac
done

scripts/install-deps.sh
jobs="${SHAKER_JOBS:-$(nproc)}"
if [ "$sanitize" = 1 ]; then
  dir=build-asan
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHAKER_SANITIZE=ON -DSHAKER_BUILD_BENCH=OFF >/dev/null
else
  dir=build
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
cmake --build "$dir" -j "$jobs"
ctest --test-dir "$dir" -j "$jobs" --output-on-failure --timeout 600
