#!/usr/bin/env bash
# Refreshes the pictures the README shows (docs/pipe_<planner>.png) from a run of the main job.
# The main job itself writes only under out/, so a checkout stays clean until this is run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/demo.sh"
for planner in greedy_potential RRTConnect; do
  cp "$root/out/pipe_$planner.png" "$root/docs/pipe_$planner.png"
  echo "update-docs: docs/pipe_$planner.png"
done
