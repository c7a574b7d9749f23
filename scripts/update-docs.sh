#!/usr/bin/env bash
# Refreshes the pictures the README shows: from a run of the main job (docs/pipe_<planner>.png), from
# plans of the building scene (best_first_potential through the doorway, docs/geb079_best_first.png, and
# headless Chromium's screenshot of the viewer page of it and RRTConnect, docs/geb079_view.png) and from a
# replay of the bundled joystick session (the teleop window, docs/teleop_window.png).
# The main job itself writes only under out/, so a checkout stays clean until this is run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/demo.sh"
for planner in greedy_potential RRTConnect; do
  cp "$root/out/pipe_$planner.png" "$root/docs/pipe_$planner.png"
  echo "update-docs: docs/pipe_$planner.png"
done
crplan="$root/build/release/crplan"
scene="$root/environments/octarm6_geb079.yaml"
paths=()
for planner in best_first_potential RRTConnect; do
  "$crplan" plan "$scene" --planner "$planner" --seed 1 --out "$root/out/geb079_$planner.json" >/dev/null
  paths+=(--path "$root/out/geb079_$planner.json")
done
"$crplan" render "$scene" --path "$root/out/geb079_best_first_potential.json" --view xy --frames 10 --size 900x700 \
  -o "$root/docs/geb079_best_first.png"
echo "update-docs: docs/geb079_best_first.png"
"$crplan" view "$scene" "${paths[@]}" -o "$root/out/geb079.html"
profile="$(mktemp -d)"
trap 'rm -rf "$profile"' EXIT
chromium --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader --window-size=1200,800 \
  --force-device-scale-factor=1 --user-data-dir="$profile" --virtual-time-budget=3000 \
  --screenshot="$root/docs/geb079_view.png" "file://$root/out/geb079.html#t=0.7&size=1200x800" 2>/dev/null
echo "update-docs: docs/geb079_view.png"
# The teleop window at the end of the bundled session (needs SDL2 and xvfb-run).
xvfb-run -a "$root/build/release/crplan" teleop "$root/environments/octarm6_pipe.yaml" \
  --input "$root/examples/teleop_session.csv" --mapping "$root/examples/teleop_mapping.yaml" --rate 1000 \
  --screenshot "$root/docs/teleop_window.png" >/dev/null
echo "update-docs: docs/teleop_window.png"
