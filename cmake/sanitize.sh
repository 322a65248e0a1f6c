#!/bin/bash
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer (the `sanitize` preset of
# CMakePresets.json, in build-sanitize/) and runs the test suite under it:
#   cmake/sanitize.sh [CTEST_ARGS...]        e.g. cmake/sanitize.sh -L unit
# Any sanitizer report fails the test that produced it: UBSan is built not to recover, ASan stops
# at its first error, and LeakSanitizer makes a leaking process exit non-zero.
#
# What runs differently from the normal suite:
# - python_test and python_examples_test import the sanitized Python module into Debian's
#   (unsanitized) python3, so ASan's runtime is preloaded (it must come first), with libstdc++
#   after it (loaded only later, with the module, libstdc++ leaves ASan's __cxa_throw interceptor
#   unresolved and the first C++ exception aborts with "CHECK failed: real___cxa_throw"), and
#   leak checking is off for those two: the interpreter keeps its own allocations until exit by
#   design, and LeakSanitizer would report them, not vamir's.
# - VAMIR_SANITIZED=1 tells the tests that bound a refusal's peak memory to allow for ASan's
#   shadow memory and quarantine (tests/cli_support.py).
# - install_example_test is skipped: it builds a user's project against the installed static
#   libraries, which, built with ASan, link only into a program that is itself built with
#   -fsanitize; that test checks the package, which the normal suite covers.
# Reports in third-party code (OpenVDB, TBB, OpenMesh) only are suppressed, each documented in
# cmake/sanitize.supp with the report and why it is not vamir's.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-sanitize

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  launcher=()
  command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake --preset sanitize "${launcher[@]}" > /dev/null
fi
jobs=$(nproc 2> /dev/null || echo 2)
nice -n 10 cmake --build "$build" -j "$jobs"

supp="$PWD/cmake/sanitize.supp"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp"
export LSAN_OPTIONS="suppressions=$supp"
export VAMIR_SANITIZED=1

status=0
nice -n 10 ctest --test-dir "$build" -j "$jobs" --output-on-failure \
  -E '^(python_test|python_examples_test|install_example_test)$' "$@" || status=$?

if [[ -n "$(find "$build/python" -name '*.so' 2> /dev/null)" ]]; then
  preload="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libstdc++.so)"
  LD_PRELOAD="$preload" ASAN_OPTIONS="detect_leaks=0" nice -n 10 \
    ctest --test-dir "$build" --output-on-failure -R '^(python_test|python_examples_test)$' \
    "$@" || status=$?
fi
exit $status
