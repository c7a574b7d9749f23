#pragma once
// The path files `crplan plan --out` writes, written and read: {"interpolation": "actuator"|"bending",
// "states": [{"skp": [[s, kappa, phi], …], "xyz": [[x, y, z], …]}, …]}; "interpolation" (the motion
// model the path's motions were certified in, docs/motion-model.md) and "xyz" are optional.
#include "crplan/core/ActuatorInterpolation.hpp"
#include "crplan/core/Kinematics.hpp"

#include <optional>
#include <string>
#include <vector>

namespace crplan
{
    /// Every state's shape. InputError naming the file and the entry (states[i].skp[j]) when the
    /// file is unreadable or not JSON, a state has the wrong section count, a value is not a
    /// finite number, s <= 0 or kappa < 0, or a state's `xyz` (when given) is not where forward
    /// kinematics puts `skp` on this robot (a path for another robot).
    std::vector<Shape> readPathFile(const Robot &robot, const std::string &path);

    /// As readPathFile, from the file's `text`; errors begin with `name` (e.g. "--path p.json").
    std::vector<Shape> parsePathFile(const Robot &robot, const std::string &text, const std::string &name);

    /// The file's "interpolation", none when it has none; InputError as readPathFile, or naming an
    /// unknown model.
    std::optional<ShapeInterpolation> readPathInterpolation(const std::string &path);

    /// A path file's whole contents.
    struct PathFileContents
    {
        std::vector<Shape> states;
        std::optional<ShapeInterpolation> interpolation; ///< none when the file names none
    };

    /// The states and the motion model of the file at `path`, errors beginning with `name`; InputError
    /// as readPathFile and readPathInterpolation.
    PathFileContents readPathFileContents(const Robot &robot, const std::string &path, const std::string &name);

    /// The file's text for `path` on `robot` (every state's skp and, for readers that check the robot,
    /// its xyz; every double exactly), its motions certified in `interpolation`.
    std::string pathFileText(const Robot &robot, const std::vector<Shape> &path, ShapeInterpolation interpolation);
} // namespace crplan
