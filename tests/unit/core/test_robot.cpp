// Robots built in code (Robot.hpp): the section parameters are checked as a robot file's are, and
// the base pose must be finite and applies as documented (docs/kinematics.md §1).
#include "crplan/core/Error.hpp"
#include "crplan/core/Robot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace crplan
{
    TEST(Robot, ConstructorRejectsInvalidParameters)
    {
        // The same rules hold for robots built in code (e.g. by a scene reader).
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const SectionParams good{28.0, 42.0, 3.0, 6.0, 4.5};
        struct Case
        {
            SectionParams params;
            const char *field;
        };
        const Case cases[] = {{{nan, 42.0, 3.0, 6.0, 4.5}, "sections[1].l_min"},
                              {{28.0, 28.0, 3.0, 6.0, 4.5}, "sections[1].l_max"},
                              {{28.0, 42.0, -3.0, 6.0, 4.5}, "sections[1].d"},
                              {{28.0, 42.0, 3.0, -6.0, 4.5}, "sections[1].dead_length"},
                              {{28.0, 42.0, 3.0, 6.0, 0.0}, "sections[1].radius"}};
        for (const Case &k : cases)
        {
            try
            {
                Robot("r", {good, k.params}, {}, "made.yaml");
                ADD_FAILURE() << "accepted " << k.field;
            }
            catch (const InputError &e)
            {
                const std::string message = e.what();
                EXPECT_NE(message.find("made.yaml"), std::string::npos) << message;
                EXPECT_NE(message.find(k.field), std::string::npos) << message;
            }
        }
        EXPECT_THROW(Robot("r", {}), InputError);
    }

    TEST(Robot, BasePoseMustBeFinite)
    {
        Robot robot("r", {{28.0, 42.0, 3.0, 6.0, 4.5}});
        BasePose pose;
        pose.rpy.y() = std::numeric_limits<double>::infinity();
        EXPECT_THROW(robot.setBasePose(pose), InputError);
        EXPECT_TRUE(robot.basePose().isIdentity());

        // roll, pitch, yaw apply as Rz(yaw)·Ry(pitch)·Rx(roll): a yaw of π/2 turns x into y.
        pose.rpy = {0.0, 0.0, M_PI / 2};
        pose.position = {1.0, 2.0, 3.0};
        robot.setBasePose(pose);
        EXPECT_LE((robot.base() * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1, 3, 3)).norm(), 1e-15);
    }
} // namespace crplan
