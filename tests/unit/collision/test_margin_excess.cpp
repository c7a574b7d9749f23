// CollisionWorld::marginExcess, the clearance lower bound that certifies motions (docs/motion-model.md
// §4), against the exact clearance on random limit-valid configurations of the bundled scenes: never
// above the true excess, above 0 exactly when the configuration is valid, and within the documented
// factor of the true excess (or of what was asked): 1.25 from the searches, 4 where the distance fields
// may answer (BodyOptions::fieldBounds).
#include "Randomized.hpp"
#include "Scenes.hpp"

#include "crplan/base/ShapeSampling.hpp"
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/JonesLimits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace crplan
{
    namespace
    {
        TEST(MarginExcess, IsALowerBoundThatKeepsTheVerdict)
        {
            ompl::RNG rng(3);
            for (const char *file : {"octarm6_pipe.yaml", "octarm6_pipe_octomap.yaml", "octarm6_geb079.yaml",
                                     "octarm6_rubble.yaml"})
                for (const double margin : {0.0, 0.5})
                    for (const bool fields : {false, true})
                    {
                        Scene scene = test::bundledScene(file);
                        scene.safetyMargin = margin;
                        BodyOptions options;
                        options.fieldBounds = fields;
                        const CollisionWorld world(scene, options);
                        const double factor = fields ? 4.0 : 1.25;
                        unsigned valid = 0;
                        for (std::size_t trial = 0; trial < test::trials(150); ++trial)
                        {
                            Shape shape;
                            for (std::size_t i = 0; i < scene.robot.size(); ++i)
                                shape.push_back(sampleSection(JonesLimits(scene.robot.section(i)), rng, scene.motionMode));
                            const double excess = world.clearance(shape.data()) - margin;
                            for (const double enough : {std::numeric_limits<double>::infinity(), 2.0})
                            {
                                const double bound = world.marginExcess(shape.data(), enough);
                                ASSERT_LE(bound, excess + 1e-12) << file << " trial " << trial << " fields " << fields;
                                ASSERT_EQ(bound > 0.0, excess > 0.0) << file << " trial " << trial << " fields " << fields;
                                if (excess > 0.0)
                                    ASSERT_GE(bound, std::min(excess, enough) / factor - 1e-9)
                                        << file << " trial " << trial << (fields ? " with fields" : "");
                            }
                            valid += excess > 0.0;
                        }
                        EXPECT_GT(valid, 0u) << file;
                    }
        }

        TEST(MarginExcess, IsMinusInfinityOutsideTheLimits)
        {
            const Scene &scene = test::bundledScene("octarm6_pipe.yaml");
            const CollisionWorld world(scene);
            Shape shape = scene.start.shape;
            shape[0].s = scene.robot.section(0).lMax + 1.0;
            EXPECT_EQ(world.marginExcess(shape.data(), 1.0), -std::numeric_limits<double>::infinity());
        }
    } // namespace
} // namespace crplan
