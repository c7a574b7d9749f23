#pragma once
// A problem set's manifest, DIR/manifest.yaml (docs/problems.md "Files"): the family, its
// parameters and seed, the robot, and per problem its scene file, seed and feasibility.
#include "crplan/problems/ProblemFamily.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace crplan
{
    /// What a short planning attempt found out about a problem.
    struct Feasibility
    {
        bool feasible{false};  ///< a planner found an exact path; otherwise unknown
        std::string planner;   ///< the planner tried
        unsigned iterations{0}; ///< its loop's iterations until it stopped (deterministic)
        double seconds{0.0};   ///< wall time of the attempt (the one thing in the files that varies)
    };

    struct ProblemRecord
    {
        std::string name;   ///< e.g. "pipes_003"
        std::string scene;  ///< the scene file, relative to the manifest's folder
        std::uint32_t seed{0}; ///< the problem's own seed, derived from the set's
        Feasibility feasibility;
    };

    struct ProblemManifest
    {
        std::string family;
        std::string robot;      ///< the robot's name
        std::string robotFile;  ///< the robot file as given to the generator
        std::uint32_t seed{1};
        FamilyParameters parameters;
        std::vector<ProblemRecord> problems;
        std::string directory;  ///< where it was read from (absolute); empty when made in memory

        /// Absolute path of problem i's scene (directory / scene).
        std::string scenePath(std::size_t i) const;
    };

    inline constexpr const char *manifestFileName = "manifest.yaml";

    /// The manifest as YAML text; every number written exactly (io::exactDecimal).
    std::string manifestText(const ProblemManifest &manifest);

    /// Reads `path`, a manifest file or the folder holding manifest.yaml: unknown or missing keys,
    /// wrong types, a family or parameter unknown, duplicate problem names, scene files that do not
    /// exist throw InputError naming the file and key.
    ProblemManifest loadProblemManifest(const std::string &path);
} // namespace crplan
