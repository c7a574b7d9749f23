#!/usr/bin/env bash
# Installs dependencies, builds everything (Release) and runs the whole test suite with ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
# Tests and benchmarks on explicitly: the demo configures the same build directory without them.
dir="$("$root/scripts/build.sh" -DCRPLAN_BUILD_TESTS=ON -DCRPLAN_BUILD_BENCHMARKS=ON | tail -n 1)"
ctest --test-dir "$dir" --output-on-failure --no-tests=error -j"$(nproc)"
