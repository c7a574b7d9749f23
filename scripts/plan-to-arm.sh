#!/usr/bin/env bash
# Issue 24's end-to-end check (docs/motion-model.md §6): for every bundled scene and planner, the
# path `crplan plan` returns (exit 0 or 3) converts with `crplan trajectory` (exit 0), and every
# sample written re-reads within the limits and clear of the scene's margin (`crplan check`).
# Usage: scripts/plan-to-arm.sh [CRPLAN] [OUT_DIR]; prints one line per scene and planner.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
crplan="${1:-$root/build/release/crplan}"
out="${2:-$root/out/plan-to-arm}"
mkdir -p "$out"
planners=(greedy_potential best_first_potential RRTConnect RRTstar PRM BITstar KPIECE1 FMT)
failures=0
for scene in "$root"/environments/*.yaml; do
  name="$(basename "$scene" .yaml)"
  for planner in "${planners[@]}"; do
    path="$out/$name-$planner.json" traj="$out/$name-$planner.csv"
    start=$(date +%s.%N)
    "$crplan" plan "$scene" --planner "$planner" --seed 1 --out "$path" > "$out/$name-$planner.plan.txt" 2>&1
    plan=$?
    line="$name $planner: plan exit $plan"
    if [ "$plan" = 0 ] || [ "$plan" = 3 ]; then
      "$crplan" trajectory "$path" --scene "$scene" --rate 100 --max-actuator-speed 5 -o "$traj" \
        > "$out/$name-$planner.traj.txt" 2>&1
      traj_rc=$?
      line="$line, trajectory exit $traj_rc"
      [ "$traj_rc" = 0 ] || failures=$((failures + 1))
      if [ "$traj_rc" = 0 ]; then
        # Every written sample re-read: within the limits and clear of the margin.
        bad=$(/usr/bin/python3 "$root/scripts/recheck-trajectory.py" "$crplan" "$scene" "$traj")
        line="$line, samples failing re-check: $bad"
        [ "$bad" = 0 ] || failures=$((failures + 1))
      fi
    fi
    echo "$line ($(printf '%.1f' "$(echo "$(date +%s.%N) - $start" | bc)") s)"
  done
done
echo "failures: $failures"
[ "$failures" = 0 ]
