// Path files (`crplan plan --out`, read by render, view and trajectory) for the bundled OctArm VI.
#include "FuzzInput.hpp"

#include "crplan/experiment/PathFile.hpp"

#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const crplan::Robot robot = crplan::loadRobot(crplan::bundledFile("robots/octarm6.yaml"));
    crplan::fuzz::accepts([&]
                          { crplan::parsePathFile(robot, crplan::fuzz::text(data, size), "--path fuzz.json"); });
    return 0;
}
