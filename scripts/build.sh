#!/usr/bin/env bash
# Configures and builds crplan in build/<type> (default Release). Extra arguments go to cmake.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
type="${CRPLAN_BUILD_TYPE:-Release}"
dir="${CRPLAN_BUILD_DIR:-$root/build/$(echo "$type" | tr '[:upper:]' '[:lower:]')}"
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE="$type" "$@" >/dev/null
cmake --build "$dir" -j"$(nproc)"
echo "$dir"
