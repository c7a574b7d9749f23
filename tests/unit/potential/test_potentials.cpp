// The potential terms (Potentials.hpp, docs/potentials.md) against hand computations, and their
// normalisation over a neighbourhood.
#include "crplan/potential/Potentials.hpp"

#include "crplan/base/ShapeSampling.hpp"
#include "crplan/collision/FieldClearances.hpp"
#include "crplan/core/detail/SampleBatch.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include "Files.hpp"
#include "Robots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace crplan;

namespace
{
    using test::oneSection;
} // namespace

TEST(Potentials, NormalisationKeepsInfinityAndDefinesPlateaus)
{
    std::vector<double> v{2.0, 4.0, std::numeric_limits<double>::infinity(), 3.0};
    normalisePotentials(v);
    EXPECT_DOUBLE_EQ(v[0], 0.0);
    EXPECT_DOUBLE_EQ(v[1], 1.0);
    EXPECT_TRUE(std::isinf(v[2]));
    EXPECT_DOUBLE_EQ(v[3], 0.5);
    std::vector<double> flat{5.0, 5.0};
    normalisePotentials(flat);
    EXPECT_EQ(flat, std::vector<double>({0.0, 0.0}));
}

TEST(Potentials, KnownValues)
{
    const Points a{{0, 0, 0}, {0, 0, 0}}, b{{3, 4, 0}, {0, 0, 12}};
    EXPECT_DOUBLE_EQ(attractivePotential(a.data(), b.data(), 2, AttractiveVariant::Eq49), 13.0);
    EXPECT_DOUBLE_EQ(attractivePotential(a.data(), b.data(), 2, AttractiveVariant::Eq50), 17.0);
    const Robot robot = oneSection();
    const SectionShape mid{35.0, 0.0, 0.0}, top{42.0, 0.0, 0.0}, beyond{43.0, 0.0, 0.0};
    EXPECT_DOUBLE_EQ(limitPotential(robot, &mid, 2), 0.0);
    EXPECT_DOUBLE_EQ(limitPotential(robot, &top, 2), 1.0);
    EXPECT_DOUBLE_EQ(limitPotential(robot, &top, 4), 1.0);
    const SectionShape quarter{38.5, 0.0, 0.0}; // halfway between mid and top: (2·3.5/14)^2
    EXPECT_DOUBLE_EQ(limitPotential(robot, &quarter, 2), 0.25);
    EXPECT_TRUE(std::isinf(limitPotential(robot, &beyond, 2)));
}

namespace crplan
{
    TEST(Potentials, ContactVerdictOnAQuarterTurnedScanIsTheExactChecks)
    {
        // docs/potentials.md §4.4 "Contact": the clearance term reads the scan's distance field,
        // but is infinite exactly where CollisionWorld::inCollision says contact. The building scan
        // turned a quarter turn about y stands around the arm (floor and walls); the field alone
        // (contact iff a field clearance ≤ the margin) disagrees with the exact check there.
        const test::TempDir dir;
        const std::string environments = std::string(CRPLAN_SOURCE_DIR) + "/environments/";
        const Scene scene = loadScene(dir.write(
            "scan.yaml", "robot: " + environments + "robots/octarm6.yaml\nmotion: spatial\nobstacles:\n"
                         "  - {name: scan, type: octomap, file: " + environments + "maps/geb079.bt, "
                         "position: [100, 70, -1506], rpy: [0, -1.5708, 0], scale: 100}\n"
                         "start: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]]}\n"
                         "goal: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]], tolerance: 15}\n"));
        const CollisionWorld world(scene);
        const auto potential = makeClearancePotential(world, ObstacleVariant::Obs1);
        const auto fields = world.distanceFields();
        ASSERT_NE(fields, nullptr);
        const BackboneSampler sampler(16);
        ompl::RNG rng(24);
        int contacts = 0, fieldDisagrees = 0;
        for (int n = 0; n < 300; ++n)
        {
            const Shape shape = sampleShape(scene.robot, rng);
            const Backbone backbone = sampler.sample(scene.robot, shape);
            const bool contact = world.inCollision(shape.data());
            ASSERT_EQ(!std::isfinite(potential->evaluate(shape.data(), backbone)), contact) << "configuration " << n;
            contacts += contact;
            // The field's own rule, as the potentials had it.
            double fieldClearance = std::numeric_limits<double>::infinity();
            SampleBatch section;
            for (std::size_t i = 0; i < scene.robot.size(); ++i)
            {
                section.assign(&backbone.points[i * 18], 19, 16, arcChordSagitta(shape[i], 16));
                fields->lowerObstacleClearances(section, scene.robot.section(i).radius, &fieldClearance);
            }
            fieldDisagrees += (fieldClearance <= world.safetyMargin()) != contact;
        }
        EXPECT_GT(contacts, 10);
        EXPECT_LT(contacts, 290);
        EXPECT_GT(fieldDisagrees, 0) << "the scene no longer shows the field's disagreement";
    }
} // namespace crplan
