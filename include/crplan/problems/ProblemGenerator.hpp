#pragma once
// Generating a problem set (docs/problems.md): scene files whose start and goal are certified
// (within the Jones limits, clear of the safety margin by the family's slack), each tried with a
// short planning attempt, and their manifest; deterministic from family, parameters, robot and seed.
#include "crplan/problems/ProblemManifest.hpp"
#include "crplan/problems/ProblemFeasibility.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace crplan
{
    struct GenerationRequest
    {
        std::string family;
        std::string robot{"octarm6"}; ///< a bundled robot's name (environments/robots/<name>.yaml) or a robot file
        unsigned count{10};
        std::uint32_t seed{1};
        std::map<std::string, std::string> parameters; ///< overrides of the family's defaults, as text
        FeasibilitySettings feasibility;
    };

    /// The robot file `robot` names: an existing file as it is, else the bundled
    /// environments/robots/<robot>.yaml; InputError naming --robot and the bundled robots otherwise.
    std::string resolveRobotFile(const std::string &robot);

    /// Checks the request (family, parameters, robot, 1 <= count <= 10000) and generates the set into
    /// `outDir`: DIR/manifest.yaml, DIR/<name>.yaml per problem and the maps some families make,
    /// all written at once at the end (nothing is left in DIR on failure). InputError when a problem
    /// cannot be drawn certified within its attempts (the parameters leave no room).
    ProblemManifest generateProblemSet(const GenerationRequest &request, const std::filesystem::path &outDir);
} // namespace crplan
