#!/usr/bin/env bash
# Installs dependencies, builds everything (Release) and runs the whole test suite with ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
dir="$("$root/scripts/build.sh" | tail -n 1)"
ctest --test-dir "$dir" --output-on-failure -j"$(nproc)"
