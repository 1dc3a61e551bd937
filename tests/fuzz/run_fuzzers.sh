#!/usr/bin/env bash
# Runs every fuzz target of a clang build tree (-DTOPO_FUZZ=ON) for a bounded time on its seed
# corpus and kept regressions. Exits 1 if any target reports a finding (crash, invariant
# violation, sanitizer report, hang past the per-input timeout, out of memory, leak).
#
#   tests/fuzz/run_fuzzers.sh BUILD_DIR [SECONDS_PER_TARGET]   (default 60)
set -uo pipefail

build=${1:?usage: run_fuzzers.sh BUILD_DIR [SECONDS_PER_TARGET]}
seconds=${2:-60}
here=$(cd "$(dirname "$0")" && pwd)
work="$build/fuzz-work"

# A hang is an input that takes this long; a valid table set takes milliseconds.
per_input_timeout=10
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

dict_of() {
  case "$1" in
    event_file) echo "$here/events.dict" ;;
    *) echo "$here/tables.dict" ;;
  esac
}

# One target: new inputs go to a scratch corpus under the build tree, never into the repository.
run_one() {
  local target=$1 exe="$build/tests/fuzz/fuzz_$1"
  local out="$work/$target"
  rm -rf "$out" && mkdir -p "$out/corpus" "$out/artifacts"
  local seeds=("$here/corpus/$target")
  [ -d "$here/regressions/$target" ] && seeds+=("$here/regressions/$target")
  echo "fuzz: $target for ${seconds}s"
  "$exe" -max_total_time="$seconds" -timeout="$per_input_timeout" -rss_limit_mb=2048 \
    -dict="$(dict_of "$target")" -artifact_prefix="$out/artifacts/" -print_final_stats=1 \
    "$out/corpus" "${seeds[@]}" >"$out/log.txt" 2>&1
  local rc=$?
  grep -E '^(stat::number_of_executed_units|stat::new_units_added)' "$out/log.txt" | sed 's/^/  /'
  if [ $rc -ne 0 ]; then
    echo "fuzz: $target FOUND A PROBLEM (exit $rc); last lines of $out/log.txt:" >&2
    tail -n 40 "$out/log.txt" >&2
    echo "fuzz: inputs kept in $out/artifacts/ (add them to tests/fuzz/regressions/$target/)" >&2
  fi
  return $rc
}

targets=()
for exe in "$build"/tests/fuzz/fuzz_*; do
  [ -x "$exe" ] && targets+=("${exe##*/fuzz_}")
done
if [ ${#targets[@]} -eq 0 ]; then
  echo "fuzz: no fuzz targets in $build/tests/fuzz (configure with -DTOPO_FUZZ=ON)" >&2
  exit 1
fi

failed=()
for target in "${targets[@]}"; do
  run_one "$target" || failed+=("$target")
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz: findings in: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: ${#targets[@]} targets, ${seconds}s each, no findings"
