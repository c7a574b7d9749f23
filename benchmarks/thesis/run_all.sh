#!/usr/bin/env bash
# The thesis experiment (docs/experiment.md) with `crplan thesis-sweep`: the eight experiments
# {planar, spatial} × {eq49, eq50} × {obs1, obs2} at δ = 1, and a δ-sensitivity sweep, each into
# RESULTS_DIR/<name>/ (runs.csv, summary.json) with its progress log in RESULTS_DIR/<name>.log.
# Finished experiments (summary.json present) are skipped, so the script can be resumed.
#
#   benchmarks/thesis/run_all.sh [RESULTS_DIR]          # default benchmarks/thesis/results
#
# Environment: CRPLAN (the binary, default build/release/crplan), THREADS (default nproc),
# EXPERIMENTS (default "planar spatial"), STEPS (δ values of the sensitivity sweep, default
# "0.5 2 4"; empty: none; δ = 1 is the main run), MODES (default "default thesis-compat": the
# project's capsule body with motion checks, and the thesis' own point body and axis distance),
# MARGINS (default "0": safety margins in cm, each through `--safety-margin`; a margin M > 0 writes
# into RESULTS_DIR/MODE-marginM/ instead of RESULTS_DIR/MODE/), FORCE=1 re-runs finished experiments.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
crplan=${CRPLAN:-$here/../../build/release/crplan}
results=${1:-$here/results}
threads=${THREADS:-$(nproc)}
experiments=${EXPERIMENTS:-planar spatial}
steps=${STEPS-0.5 2 4}
modes=${MODES:-default thesis-compat}
margins=${MARGINS:-0}

# sweep NAME ARGS…: one `crplan thesis-sweep` into $results/NAME.
sweep() {
    local name=$1
    shift
    if [[ -f "$results/$name/summary.json" && -z "${FORCE:-}" ]]; then
        echo "$name: done already"
        return
    fi
    local started=$SECONDS
    mkdir -p "$(dirname "$results/$name")"
    "$crplan" thesis-sweep "$@" --threads "$threads" --out "$results/$name" 2>"$results/$name.log"
    echo "$name: $(tail -n 1 "$results/$name.log") (script wall clock $((SECONDS - started)) s)"
}

# mode_flags MODE: the thesis-sweep flags of a mode.
mode_flags() {
    [[ $1 == thesis-compat ]] && echo --thesis-compat || true
}

for margin in $margins; do
    for mode in $modes; do
        dir=$mode
        [[ $margin == 0 ]] || dir=$mode-margin$margin
        for experiment in $experiments; do
            for attractive in eq49 eq50; do
                for obstacle in obs1 obs2; do
                    # shellcheck disable=SC2046  # mode_flags is empty or one flag
                    sweep "$dir/$experiment-$attractive-$obstacle" --experiment "$experiment" \
                        --attractive "$attractive" --obstacle "$obstacle" --step 1 --safety-margin "$margin" \
                        $(mode_flags "$mode")
                done
            done
            # δ is not stated in the thesis: its effect on the eq49/obs1 experiment.
            for step in $steps; do
                # shellcheck disable=SC2046
                sweep "$dir/$experiment-eq49-obs1-step$step" --experiment "$experiment" \
                    --attractive eq49 --obstacle obs1 --step "$step" --safety-margin "$margin" $(mode_flags "$mode")
            done
        done
    done
done
