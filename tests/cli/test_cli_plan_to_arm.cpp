// One truth from planner to arm (docs/motion-model.md): what `crplan plan` returns, `crplan
// trajectory` converts, and every sample it writes re-reads within the Jones limits and clear of
// the scene's margin. The thesis' headline plan (greedy_potential on the pipe) used to fail here:
// its planner sampled motions at 1% of the extent and stepped over a thin contact.
#include "CliRunner.hpp"
#include "Files.hpp"
#include "crplan/teleop/TrajectoryFile.hpp"

#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <gtest/gtest.h>

#include <string>

using crplan::test::runCrplan;

namespace
{
    /// Plans `scene` with `planner`, converts the path and re-checks every written sample.
    void planConvertAndRecheck(const std::string &sceneName, const std::string &planner, const std::string &time)
    {
        const crplan::test::TempDir dir;
        const std::string scene = crplan::bundledFile(sceneName), path = dir.file("p.json"),
                          trajectory = dir.file("t.csv");
        const auto plan = runCrplan({"plan", scene, "--planner", planner, "--seed", "1", "--time", time, "--out", path});
        ASSERT_TRUE(plan.exitCode == 0 || plan.exitCode == 3) << plan.describe();
        const auto converted = runCrplan({"trajectory", path, "--scene", scene, "--rate", "100",
                                          "--max-actuator-speed", "5", "-o", trajectory});
        ASSERT_EQ(converted.exitCode, 0) << sceneName << " " << planner << ": " << converted.describe();
        const crplan::Scene loaded = crplan::loadScene(scene);
        const crplan::CollisionWorld world(loaded);
        const std::vector<crplan::Shape> samples = crplan::readTrajectoryFile(loaded.robot, trajectory);
        ASSERT_GT(samples.size(), 1u);
        for (std::size_t k = 0; k < samples.size(); ++k)
        {
            ASSERT_TRUE(crplan::withinLimits(loaded.robot, samples[k].data())) << planner << " sample " << k;
            ASSERT_FALSE(world.inCollision(samples[k].data())) << planner << " sample " << k;
        }
    }
} // namespace

TEST(CliPlanToArm, TheThesisHeadlinePlanExecutes)
{
    planConvertAndRecheck("octarm6_pipe.yaml", "greedy_potential", "5");
}

TEST(CliPlanToArm, RRTConnectPathsExecuteOnEveryBundledScene)
{
    for (const char *scene : {"octarm6_pipe.yaml", "octarm6_pipe_planar.yaml", "octarm6_pipe_octomap.yaml",
                              "octarm6_geb079.yaml", "octarm6_rubble.yaml"})
        planConvertAndRecheck(scene, "RRTConnect", "2");
}
