#!/usr/bin/env bash
# Runs each libFuzzer target of a WALLSLAM_FUZZ build for SECONDS, from its
# seed corpus (tests/fuzz/corpus/<target>, plus the build's generated seeds),
# keeping the grown corpus in BUILD/fuzz-corpus/<target>. Prints one line per
# target (runs, corpus size, findings); exits non-zero if any target found
# a crash, a leak, a timeout or an out-of-memory (kept in BUILD/fuzz-findings/).
#   scripts/fuzz.sh BUILD SECONDS TARGET...
set -uo pipefail
cd "$(dirname "$0")/.."
BUILD="$1"
SECONDS_EACH="$2"
shift 2
findings=0
mkdir -p "$BUILD/fuzz-findings"
for t in "$@"; do
  bin="$BUILD/bin/fuzz_$t"
  if [ ! -x "$bin" ]; then
    echo "fuzz: $bin not built" >&2
    exit 2
  fi
  work="$BUILD/fuzz-corpus/$t"
  mkdir -p "$work"
  seeds=("tests/fuzz/corpus/$t")
  [ -d "$BUILD/tests/fuzz/corpus_$t" ] && seeds+=("$BUILD/tests/fuzz/corpus_$t")
  log="$BUILD/fuzz-findings/$t.log"
  before=$(ls "$BUILD/fuzz-findings" | grep -c "^$t-" || true)
  # A record that asks the allocator for too much is a clean error in the
  # product (std::bad_alloc), so it is here too.
  ASAN_OPTIONS="allocator_may_return_null=1:${ASAN_OPTIONS:-}" \
  "$bin" "$work" "${seeds[@]}" -max_total_time="$SECONDS_EACH" -timeout=30 -rss_limit_mb=6144 \
    -artifact_prefix="$BUILD/fuzz-findings/$t-" -print_final_stats=1 > "$log" 2>&1
  rc=$?
  after=$(ls "$BUILD/fuzz-findings" | grep -c "^$t-" || true)
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  size=$(ls "$work" | wc -l)
  echo "fuzz $t: ${SECONDS_EACH} s, $runs runs, corpus $size inputs, $((after - before)) findings (exit $rc)"
  if [ "$rc" -ne 0 ] || [ "$after" -gt "$before" ]; then
    findings=$((findings + 1))
    grep -m3 "ERROR\|SUMMARY" "$log" | sed 's/^/    /'
  fi
done
exit $((findings > 0))
