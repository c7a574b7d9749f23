#pragma once
// The robots the tests use: the bundled OctArm VI and one section of it.
#include "crplan/core/Robot.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"

namespace crplan::test
{
    /// The OctArm VI as bundled (environments/robots/octarm6.yaml, docs/kinematics.md §1).
    inline Robot octArm()
    {
        return loadRobot(bundledFile("robots/octarm6.yaml"));
    }

    /// A one-section robot with the OctArm VI base section's parameters: l in [28, 42], d = 3,
    /// dead length 6, radius 4.5.
    inline Robot oneSection()
    {
        return Robot("one", {{28.0, 42.0, 3.0, 6.0, 4.5}});
    }
} // namespace crplan::test
