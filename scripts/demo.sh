#!/usr/bin/env bash
# The main job: installs dependencies, builds, and plans the bundled default scene (the thesis'
# OctArm VI and pipe, docs/experiment.md) with the greedy potential-field planner and with RRTConnect.
# Paths, summaries, pictures and the 3-D viewer page with both paths (out/pipe.html) go to out/ only
# (scripts/update-docs.sh refreshes the README's pictures in docs/ from them).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# Only what the job runs: the packages that build and run crplan, and the crplan command itself.
"$root/scripts/install-deps.sh" --build
dir="$("$root/scripts/build.sh" -DCRPLAN_BUILD_TESTS=OFF -DCRPLAN_BUILD_BENCHMARKS=OFF --target crplan_cli | tail -n 1)"
crplan="$dir/crplan"
scene="$root/environments/octarm6_pipe.yaml"
out="$root/out"
mkdir -p "$out"

echo "== OctArm VI start configuration (docs/experiment.md): kinematics, Jones limits, clearance in the pipe scene"
"$crplan" check "$scene" --xyz "0 0 30; 0 0 66; 0 0 107"
echo
for planner in greedy_potential RRTConnect; do
  echo "== plan $scene with $planner (start → waypoint → goal)"
  status=0
  "$crplan" plan "$scene" --planner "$planner" --seed 1 --out "$out/pipe_$planner.json" \
    --render "$out/pipe_$planner.png" || status=$?
  # 0: goal reached; 3: a valid path that stops short of the goal; anything else is an error.
  [ "$status" -eq 0 ] || [ "$status" -eq 3 ] || exit "$status"
  echo "   path: $out/pipe_$planner.json, picture: $out/pipe_$planner.png"
  # What plan calls valid the arm can execute (docs/motion-model.md): the path as actuator commands.
  "$crplan" trajectory "$out/pipe_$planner.json" --scene "$scene" --rate 100 --max-actuator-speed 5 \
    -o "$out/pipe_$planner.csv"
  echo "   trajectory (100 Hz, actuators at most 5 cm/s): $out/pipe_$planner.csv"
  echo
done
paths=()
for planner in greedy_potential RRTConnect; do
  [ -f "$out/pipe_$planner.json" ] && paths+=(--path "$out/pipe_$planner.json")
done
echo "== 3-D viewer page of the scene and both paths (open it in a browser)"
"$crplan" view "$scene" "${paths[@]}" -o "$out/pipe.html"
echo "   $out/pipe.html"
