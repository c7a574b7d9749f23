#pragma once
// The one trajectory format of `crplan teleop --out` and `crplan trajectory -o` (docs/trajectories.md §1):
// CSV, a header row, then one row per sample.
#include "crplan/core/Kinematics.hpp"

#include <string>

namespace crplan
{
    /// What a row says about its sample besides the shape.
    struct SampleStatus
    {
        std::string mode;   ///< the teleoperation mode, or "trajectory"
        std::string active; ///< the active sections, "first-last" (1-based)
        double clearance{0.0};
        bool clamped{false};
        bool refused{false};
    };

    class TrajectoryCsv
    {
    public:
        explicit TrajectoryCsv(const Robot &robot)
            : robot_(robot)
        {
        }

        /// t, then per section i: s{i} kappa{i} phi{i} x{i} y{i} z{i} l{i}_1 l{i}_2 l{i}_3, then
        /// within_limits clearance mode active clamped refused.
        std::string header() const;
        /// One row, every number as io::exactDecimal writes it: it re-reads as exactly this sample, and
        /// the same sample always gives the same bytes.
        std::string row(double t, const Shape &shape, const SampleStatus &status) const;
        /// The same sample as one line of JSON, the header's names as keys (numbers as numbers,
        /// mode and active as strings): what a robot driver reads from `teleop --json-lines`.
        std::string jsonLine(double t, const Shape &shape, const SampleStatus &status) const;

    private:
        const Robot &robot_;
    };

    /// "first-last" of a run of sections given 0-based.
    std::string sectionRange(std::size_t first, std::size_t count);
} // namespace crplan
