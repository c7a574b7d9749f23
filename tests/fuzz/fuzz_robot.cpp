// Robot files (environments/README.md) as loadRobot reads them: YAML text, then parseRobot.
#include "FuzzInput.hpp"

#include "crplan/scene/detail/RobotParser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    crplan::fuzz::accepts(
        [&] { crplan::detail::parseRobot(crplan::yaml::loadText(crplan::fuzz::text(data, size), "fuzz_robot.yaml")); });
    return 0;
}
