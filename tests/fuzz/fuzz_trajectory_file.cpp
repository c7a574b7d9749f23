// Trajectory CSV files (`crplan view --trajectory`, as `trajectory -o` and `teleop --out` write them)
// for the bundled OctArm VI; every accepted row's end-points are finite.
#include "FuzzInput.hpp"

#include "crplan/teleop/TrajectoryFile.hpp"

#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const crplan::Robot robot = crplan::loadRobot(crplan::bundledFile("robots/octarm6.yaml"));
    crplan::fuzz::accepts(
        [&]
        {
            for (const crplan::Shape &shape :
                 crplan::parseTrajectoryFile(robot, crplan::fuzz::text(data, size), "--trajectory fuzz.csv"))
                for (const Eigen::Vector3d &end : crplan::forwardKinematics(robot, shape))
                    if (!end.allFinite())
                        std::abort();
        });
    return 0;
}
