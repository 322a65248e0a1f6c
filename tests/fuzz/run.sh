#!/bin/bash
# Runs vamir's fuzz targets (tests/fuzz/*.cpp), one at a time, each for a bounded time:
#   tests/fuzz/run.sh [SECONDS] [TARGET...]
# SECONDS per target (default 60); the targets default to all of them (fractions_vtk, ...,
# mesh_stl: see VAMIR_FUZZ_TARGETS in tests/fuzz/CMakeLists.txt). The build directory
# (VAMIR_FUZZ_BUILD, default build-fuzz) is configured with the `fuzz` preset when it has no
# cache yet, and the targets are (re)built. Each target starts from its seed corpus
# (tests/fuzz/corpus/<target>) and keeps what it finds in <build>/fuzz-corpus/<target>, so a
# later run goes on from there; a finding (crash, leak, sanitizer report, timeout, out of memory)
# is written to <build>/fuzz-findings/<target>/. Exits 1 when any target had a finding.
#
# Limits per input: -timeout (seconds, VAMIR_FUZZ_TIMEOUT, default 20: the inputs are a few KB,
# so a reader that takes longer is stuck), -rss_limit_mb (VAMIR_FUZZ_RSS_MB, default 2048, also
# the limit of a single allocation: more is a reader trusting a declared size). Runs under
# `nice -n 10`.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
seconds="${1:-60}"
shift || true
build="${VAMIR_FUZZ_BUILD:-$root/build-fuzz}"
timeout_s="${VAMIR_FUZZ_TIMEOUT:-20}"
rss_mb="${VAMIR_FUZZ_RSS_MB:-2048}"

if ! [[ "$seconds" =~ ^[0-9]+$ ]] || ((seconds < 1)); then
  echo "run.sh: SECONDS must be a positive integer, not '$seconds'" >&2
  exit 2
fi

all_targets() {
  sed -n '/^set(VAMIR_FUZZ_TARGETS/,/^)/p' "$here/CMakeLists.txt" | sed '1d;$d' | tr -s ' \n' '\n' |
    sed '/^$/d'
}
if (($# > 0)); then targets=("$@"); else mapfile -t targets < <(all_targets); fi
for t in "${targets[@]}"; do
  if [[ ! -f "$here/$t.cpp" ]]; then
    echo "run.sh: no fuzz target '$t' (known: $(all_targets | tr '\n' ' '))" >&2
    exit 2
  fi
done

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  launcher=()
  command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  (cd "$root" && cmake --preset fuzz -B "$build" "${launcher[@]}" > /dev/null)
fi
jobs=$(nproc 2> /dev/null || echo 2)
nice -n 10 cmake --build "$build" -j "$jobs" --target $(printf 'fuzz_%s ' "${targets[@]}")

# Reports name source lines; a UBSan report stops the run (the build does not recover either).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# Third-party leaks only, each documented there (OpenVDB's on corrupt files).
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/cmake/sanitize.supp}"

summary=()
failed=0
for t in "${targets[@]}"; do
  work="$build/fuzz-corpus/$t"
  findings="$build/fuzz-findings/$t"
  log="$build/fuzz-logs/$t.log"
  mkdir -p "$work" "$findings" "$(dirname "$log")"
  echo "== $t: $seconds s (log: $log)"
  status=0
  nice -n 10 "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout="$timeout_s" \
    -rss_limit_mb="$rss_mb" -print_final_stats=1 -artifact_prefix="$findings/" \
    "$work" "$here/corpus/$t" > "$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  # libFuzzer's own clock; a run cut short by a finding ends earlier.
  took=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  if ((status == 0)); then
    result="clean"
  else
    result="FINDING (exit $status): $(grep -m1 -E '^==[0-9]+==ERROR|^SUMMARY|runtime error|uncaught exception|terminate called' "$log" || echo "see the log")"
    failed=1
  fi
  summary+=("$(printf '%-16s %6s s %10s runs  %s' "$t" "${took:-?}" "${runs:-?}" "$result")")
  tail -n 3 "$log"
done

echo
echo "target           seconds   executions  result"
printf '%s\n' "${summary[@]}"
exit $failed
