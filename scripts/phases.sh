# Sourced by the build and CI scripts: `phase NAME` starts a phase (ending the one before), and
# when the script exits, however it exits, each phase's wall-clock time and the total are printed
# (to stderr, so that a script's stdout stays its own), e.g. so that CI shows where its hour goes.
phase_names=()
phase_times=()
phase_name=""
phase_start=$SECONDS
phases_start=$SECONDS
phases_label="${phases_label:-$(basename "$0")}"

phase_end() {
  if [ -n "$phase_name" ]; then
    phase_names+=("$phase_name")
    phase_times+=($((SECONDS - phase_start)))
    phase_name=""
  fi
}

phase() {
  phase_end
  phase_name="$1"
  phase_start=$SECONDS
  echo "== $1"
}

phase_clock() { printf '%d:%02d' $(($1 / 60)) $(($1 % 60)); }

phase_report() {
  local status=$? i
  phase_end
  {
    echo "== $phases_label: time per phase (min:s)"
    for i in "${!phase_names[@]}"; do
      printf '  %6s  %s\n' "$(phase_clock "${phase_times[$i]}")" "${phase_names[$i]}"
    done
    printf '  %6s  total%s\n' "$(phase_clock $((SECONDS - phases_start)))" \
      "$([ "$status" -eq 0 ] || echo " (failed, exit $status)")"
  } >&2
  return "$status"
}
trap phase_report EXIT
