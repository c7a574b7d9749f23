#include "crplan/RobotLoader.hpp"

#include "crplan/YamlFields.hpp"

namespace crplan
{
    Robot parseRobot(const yaml::Field &root)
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
                p.l_min = s.child("l_min").toPositive();
                p.l_max = s.child("l_max").toPositive();
                p.d = s.child("d").toPositive();
                p.dead_length = s.child("dead_length").toNonNegative();
                p.radius = s.child("radius").toPositive();
                if (!(p.l_min < p.l_max))
                    s.child("l_max").fail("must exceed l_min = " + std::to_string(p.l_min));
                sections.push_back(p);
            }
            return Robot(name, std::move(sections), {}, root.path());
    }

    Robot loadRobot(const std::string &path)
    {
        return parseRobot(yaml::loadFile(path));
    }
}  // namespace crplan
