#!/usr/bin/env bash
# Refreshes the pictures the README shows: docs/pipe_<planner>.png from a run of the main job, and
# docs/geb079_best_first.png, best_first_potential through the doorway of the real building map.
# The main job itself writes only under out/, so a checkout stays clean until this is run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/demo.sh"
for planner in greedy_potential RRTConnect; do
  cp "$root/out/pipe_$planner.png" "$root/docs/pipe_$planner.png"
  echo "update-docs: docs/pipe_$planner.png"
done
crplan="$root/build/release/crplan"
"$crplan" plan "$root/environments/octarm6_geb079.yaml" --planner best_first_potential --no-waypoints --seed 1 \
  --out "$root/out/geb079_best_first.json" >/dev/null
"$crplan" render "$root/environments/octarm6_geb079.yaml" --path "$root/out/geb079_best_first.json" --view xy \
  --frames 10 --size 900x700 -o "$root/docs/geb079_best_first.png"
echo "update-docs: docs/geb079_best_first.png"
