#include "crplan/scene/RobotLoader.hpp"
#include "crplan/scene/detail/RobotParser.hpp"

#include "crplan/io/YamlFields.hpp"

namespace crplan
{
    Robot detail::parseRobot(const yaml::Field &root)
    {
            root.expectKeys({"name", "sections"});
            const std::string name = root.has("name") ? root.child("name").toString() : "robot";
            const yaml::Field list = root.child("sections");
            if (list.size() == 0)
                list.fail("expected at least one section");
            std::vector<SectionParams> sections;
            for (std::size_t i = 0; i < list.size(); ++i)
            {
                const yaml::Field s = list.item(i);
                s.expectKeys({"l_min", "l_max", "d", "dead_length", "radius"});
                SectionParams p;
                p.lMin = s.child("l_min").toPositive();
                p.lMax = s.child("l_max").toPositive();
                p.d = s.child("d").toPositive();
                p.deadLength = s.child("dead_length").toNonNegative();
                p.radius = s.child("radius").toPositive();
                if (!(p.lMin < p.lMax))
                    s.child("l_max").fail("must exceed l_min = " + std::to_string(p.lMin));
                sections.push_back(p);
            }
            return Robot(name, std::move(sections), {}, root.path());
    }

    Robot loadRobot(const std::string &path)
    {
        return detail::parseRobot(yaml::loadFile(path));
    }
}  // namespace crplan
