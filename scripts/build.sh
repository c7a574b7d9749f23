#!/usr/bin/env bash
# Configures and builds crplan in build/<type> (default Release). Arguments go to cmake's configure
# step, except `--target NAME` (repeatable), which builds only NAME and what it needs (default:
# everything). Prints the build directory last.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
type="${CRPLAN_BUILD_TYPE:-Release}"
dir="${CRPLAN_BUILD_DIR:-$root/build/$(echo "$type" | tr '[:upper:]' '[:lower:]')}"
options=()
targets=()
while [ $# -gt 0 ]; do
  if [ "$1" = "--target" ]; then
    targets+=(--target "${2:?--target needs a name}")
    shift 2
  else
    options+=("$1")
    shift
  fi
done
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE="$type" "${options[@]}" >/dev/null
cmake --build "$dir" -j"$(nproc)" "${targets[@]}"
echo "$dir"
