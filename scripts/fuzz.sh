#!/usr/bin/env bash
# Runs one libFuzzer target longer than CTest does, from its corpus in the repository, and merges
# into that corpus what it found that covers new code (docs/fuzzing.md).
#   scripts/fuzz.sh TARGET [SECONDS]     TARGET: style bvh cleanup style_export mjcf cli_options
# Inputs up to 1 MiB; an input slower than 10 s or over 2 GB is a finding. Findings (crash-*,
# timeout-*, oom-*, slow-unit-*) are written to tests/fuzz/regressions/TARGET/, where the
# fuzz_TARGET_regressions test replays them: fix the bug, keep the input.
# BUILD_DIR (default build) is a configured build tree of this checkout.
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
target="${1:-}"
seconds="${2:-600}"
build="${BUILD_DIR:-$root/build}"
targets="style bvh cleanup style_export mjcf cli_options"
if [ -z "$target" ] || ! printf '%s\n' $targets | grep -qx "$target"; then
  echo "usage: scripts/fuzz.sh TARGET [SECONDS]   (TARGET: $targets)" >&2
  exit 2
fi
case "$seconds" in '' | *[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number" >&2; exit 2 ;; esac

cmake --build "$build" --target shaker_fuzzers -j2
fuzzer="$build/tests/fuzz/project/${target}_fuzzer"
corpus="$root/tests/fuzz/corpus/$target"
findings="$root/tests/fuzz/regressions/$target"
dict="$root/tests/fuzz/dict/$target.dict"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/found" "$findings"
dict_arg=()
[ -f "$dict" ] && dict_arg=("-dict=$dict")

status=0
"$fuzzer" -max_total_time="$seconds" -max_len=1048576 -timeout=10 -rss_limit_mb=2048 \
  -report_slow_units=5 -artifact_prefix="$findings/" "${dict_arg[@]}" \
  "$work/found" "$corpus" || status=$?

# Merge: of what the run found, only the inputs (up to 64 KiB, to keep the corpus small) that
# reach code the corpus does not go into the corpus; the seeds stay as they are.
"$fuzzer" -merge=1 -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
  "$corpus" "$work/found" >/dev/null 2>&1
bytes=$(cat "$corpus"/* | wc -c)
echo "fuzz.sh: $target: corpus $(ls "$corpus" | wc -l) inputs, $bytes bytes" >&2
if [ "$bytes" -gt 262144 ]; then
  echo "fuzz.sh: the corpus is over 256 KiB: keep a minimised subset before committing" \
    "(git checkout tests/fuzz/corpus/$target restores the committed one)" >&2
fi
if [ "$status" -ne 0 ]; then
  echo "fuzz.sh: $target found a problem (exit $status); the input is in $findings" >&2
fi
exit "$status"
