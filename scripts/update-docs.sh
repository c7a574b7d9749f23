#!/usr/bin/env bash
# Refreshes the pictures the README shows (docs/pipe_<planner>.png, docs/teleop_window.png) from a run of the
# main job.
# The main job itself writes only under out/, so a checkout stays clean until this is run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/demo.sh"
for planner in greedy_potential RRTConnect; do
  cp "$root/out/pipe_$planner.png" "$root/docs/pipe_$planner.png"
  echo "update-docs: docs/pipe_$planner.png"
done
# The teleop window at the end of the bundled session (needs SDL2 and xvfb-run).
xvfb-run -a "$root/build/release/crplan" teleop "$root/environments/octarm6_pipe.yaml" \
  --input "$root/examples/teleop_session.csv" --mapping "$root/examples/teleop_mapping.yaml" --rate 1000 \
  --screenshot "$root/docs/teleop_window.png" >/dev/null
echo "update-docs: docs/teleop_window.png"
