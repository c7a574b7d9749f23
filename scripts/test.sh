#!/usr/bin/env bash
# Installs dependencies, builds everything (Release) and runs the whole test suite with ctest; prints
# each phase's time at the end (stderr).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/phases.sh"
phase "dependencies"
"$root/scripts/install-deps.sh"
phase "configure and build (tests and benchmarks)"
# Tests, benchmarks and the Python module on explicitly: the demo may have configured the same build
# directory without them (and before the Python packages were installed).
dir="$("$root/scripts/build.sh" -DCRPLAN_BUILD_TESTS=ON -DCRPLAN_BUILD_BENCHMARKS=ON -DCRPLAN_BUILD_PYTHON=ON \
  | tail -n 1)"
phase "ctest"
ctest --test-dir "$dir" --output-on-failure --no-tests=error -j"$(nproc)"
