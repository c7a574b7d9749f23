#!/usr/bin/env bash
# The main job: installs dependencies, builds, and runs crplan on the bundled default scene
# (the thesis' OctArm VI and pipe, SPEC §7). Outputs go to out/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" -DCRPLAN_BUILD_TESTS=OFF -DCRPLAN_BUILD_BENCHMARKS=OFF >/dev/null
crplan="$root/build/release/crplan"
robot="$root/environments/robots/octarm6.yaml"

echo "== OctArm VI start configuration (SPEC §7): forward kinematics and Jones limits"
"$crplan" fk --robot "$robot" --skp "30 0 0; 30 0 0; 35 0 0"
echo
echo "== Inverse kinematics of the thesis goal end-points"
"$crplan" ik --robot "$robot" --xyz "0 -3 35; 0 -29 58; 0 -65 81"
