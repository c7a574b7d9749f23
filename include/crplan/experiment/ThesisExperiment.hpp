#pragma once
// The thesis experiment (docs/experiment.md): the greedy potential planner on the pipe scene for each of the
// 64 weight vectors, both legs (start → waypoint → goal), with the path measures of docs/path-measures.md.
#include "crplan/experiment/PathMeasures.hpp"
#include "crplan/potential/PotentialField.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace crplan
{
    /// The 64 weight vectors (α, β, λ) of docs/experiment.md, in this order: for a = π/16 … 7π/16 (outer)
    /// and b = 0 … 8π/16 (inner), (cos a·cos b, cos a·sin b, sin a); then (0, 0, 1). Index 0 is the
    /// thesis' reference vector (cos π/16, 0, sin π/16). At b = 8π/16, α = cos a·cos(π/2) ≈ 6e-17,
    /// as the thesis' own cos(π/2) gave: left as computed, not rounded to 0.
    std::vector<PotentialWeights> thesisWeights();

    enum class ThesisExperiment
    {
        Planar, ///< environments/octarm6_pipe_planar.yaml, planar_yz neighbourhood (9^n candidates)
        Spatial ///< environments/octarm6_pipe.yaml, full neighbourhood (27^n candidates)
    };

    ThesisExperiment parseThesisExperiment(const std::string &name); ///< "planar" | "spatial"
    const char *toString(ThesisExperiment experiment);

    struct SweepSettings
    {
        ThesisExperiment experiment{ThesisExperiment::Planar};
        std::string attractive{"eq49"}; ///< eq49 | eq50 (the planner's `attractive` parameter)
        std::string obstacle{"obs1"};   ///< obs1 | obs2 (the planner's `obstacle` parameter)
        double step{1.0};          ///< lattice δ (cm); the thesis does not state it
        bool thesisCompat{false};  ///< the thesis' own body and obstacle term (docs/planners.md)
        bool waypoint{true};       ///< plan through the scene's waypoint (the thesis did)
        std::size_t maxIterations{1000};
        /// cm: overrides the scene's safety_margin (docs/kinematics.md §3); unset = the scene's own.
        std::optional<double> safetyMargin;
        unsigned threads{0};               ///< runs in parallel; 0 = hardware concurrency (see sweepThreads)
        std::vector<std::size_t> weights;  ///< indices into thesisWeights(), any order; empty = all 64
    };

    /// One weight vector's run.
    struct SweepRun
    {
        std::size_t index{0}; ///< into thesisWeights()
        PotentialWeights weights;
        std::size_t statesLeg1{0}, statesLeg2{0}; ///< configurations each leg recorded (start excluded)
        double goalDistance{0.0};  ///< Σ_i ‖p_i − g_i‖ of the last configuration to the goal
        bool reachedGoal{false};   ///< goalDistance ≤ the scene's tolerance (15, docs/planners.md)
        /// The path re-validated under the run's body model: every state and motion against the
        /// capsule body (crplan::revalidate), or, with thesisCompat, every configuration against
        /// the thesis' point-sample body and the Jones limits (the thesis checked no motions).
        bool revalidated{false};
        std::string invalidReason;        ///< why it did not re-validate
        std::string capsuleInvalidReason; ///< crplan::revalidate's verdict (capsules, motions); empty if valid
        PathMeasures measures;     ///< η1…η6 of the whole path (start included)
        /// Least capsule-body clearance (CollisionWorld::clearance) over the path's configurations.
        double minClearance{0.0};
        double time{0.0};          ///< wall-clock seconds: planning, re-validation, measures

        /// Reaches the goal as docs/planners.md counts it (goal distance sum ≤ 15) and re-validates.
        bool valid() const { return reachedGoal && revalidated; }
        /// A valid path that slides along an obstacle: its minClearance is below kGrazingClearance.
        bool grazing() const;
    };

    /// cm: a clearance this small is numerically zero (far below any arm's tolerance, far above rounding).
    constexpr double kGrazingClearance = 1e-6;

    struct SweepResult
    {
        std::vector<SweepRun> runs; ///< in weight order (ascending index)
        double time{0.0};           ///< wall-clock seconds for the whole sweep
        std::size_t validCount() const;
        std::size_t grazingCount() const; ///< valid runs that graze
    };

    /// Called after each run, serialised (never two at once): the run, how many are done, of how many.
    using SweepProgress = std::function<void(const SweepRun &run, std::size_t done, std::size_t total)>;

    /// The weight indices the sweep runs, ascending: settings.weights, or all 64 when it is empty.
    /// InputError on an index ≥ 64 or a repeated index.
    std::vector<std::size_t> sweepIndices(const SweepSettings &settings);

    /// How many runs the sweep makes at once: settings.threads (or the hardware's concurrency when
    /// it is 0), capped at the number of runs, since each thread makes one run at a time.
    unsigned sweepThreads(const SweepSettings &settings);

    /// InputError on an index ≥ 64, a repeated index, an unknown potential variant, a step that
    /// is not a finite number > 0 or a safety margin that is not a finite number ≥ 0.
    void checkSweepSettings(const SweepSettings &settings);

    /// The safety margin the sweep's runs use: settings.safetyMargin when set, else the scene's.
    double sweepSafetyMargin(const SweepSettings &settings);

    /// Runs the sweep (after checkSweepSettings, so bad settings fail before any run starts): each weight vector through crplan::planScene with the greedy potential
    /// planner (single-threaded, max_iterations as set), the runs in parallel on a thread pool.
    /// Results are deterministic and in weight order whatever the thread count. η2/η3 use the
    /// OBS1 term (eq. 56/57) of the body model the run planned with, so that OBS1 and OBS2 runs
    /// are comparable.
    SweepResult runThesisSweep(const SweepSettings &settings, const SweepProgress &progress = {});
} // namespace crplan
