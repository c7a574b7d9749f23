// Distance fields (DistanceField.hpp) and the potentials' field clearances (FieldClearances.hpp):
// known values, continuity, the file round trip, and agreement with the exact clearances on the
// bundled octomap and mesh scenes.
#include "crplan/base/ShapeSampling.hpp"
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/collision/DistanceField.hpp"
#include "crplan/collision/FieldClearances.hpp"
#include "crplan/collision/detail/FieldLookup.hpp"
#include "crplan/collision/detail/GridDistanceTransform.hpp"
#include "crplan/core/detail/SampleBatch.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include "Files.hpp"
#include "Obstacles.hpp"
#include "Randomized.hpp"
#include "Robots.hpp"

#include <gtest/gtest.h>

#include <octomap/OcTree.h>
#include <sys/stat.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>
#include <limits>

namespace crplan
{
    namespace
    {
        /// No cache: every test builds what it checks.
        DistanceFieldOptions uncached(double resolution = 0.0)
        {
            DistanceFieldOptions options;
            options.resolution = resolution;
            options.cacheDirectory.clear();
            return options;
        }

        /// The field of the 10 cm voxel cube centred at (20, 0, 50) cm (5 cm voxels, scale 100).
        DistanceField cubeField()
        {
            return buildDistanceField(test::octomapObstacle(test::voxelCube(), 100.0), test::octArm(), uncached())
                .field;
        }

        /// Each obstacle's clearance of the body of `shape` as the potentials read it: the backbone's
        /// sections one after another, as ClearancePotential passes them.
        std::vector<double> fieldClearances(const FieldClearances &fields, const Robot &robot, const Shape &shape)
        {
            const BackboneSampler sampler(16);
            const Backbone backbone = sampler.sample(robot, shape);
            const std::size_t perSection = sampler.pointsPerSection();
            std::vector<double> out(fields.obstacleCount(), std::numeric_limits<double>::infinity());
            SampleBatch section;
            for (std::size_t i = 0; i < robot.size(); ++i)
            {
                section.assign(&backbone.points[i * perSection], perSection + 1, 16, arcChordSagitta(shape[i], 16));
                fields.lowerObstacleClearances(section, robot.section(i).radius, out.data());
            }
            return out;
        }
    } // namespace

    TEST(DistanceField, CellCentresHoldTheDistanceToTheNearestOccupiedCentre)
    {
        const DistanceField field = cubeField();
        ASSERT_EQ(field.resolution(), 5.0);
        // The cube's voxels are whole cells: centres at 17.5 and 22.5 cm along x; the centre
        // 12.5 cm beyond the cube's face along x is 15 cm from the nearest occupied centre.
        EXPECT_NEAR(field.distance(22.5, 2.5, 52.5), 0.0, 1e-6);
        EXPECT_NEAR(field.distance(37.5, 2.5, 52.5), 15.0, 1e-5);
        EXPECT_NEAR(field.distance(37.5, 12.5, 52.5), std::hypot(15.0, 10.0), 1e-5);
    }

    TEST(DistanceField, InterpolationIsContinuousAndLinearAlongAnAxis)
    {
        const DistanceField field = cubeField();
        // Along x beyond the cube the centre values grow by one cell per cell: linear in between.
        EXPECT_NEAR(field.distance(33.0, 2.5, 52.5), 10.5, 1e-5);
        // Across a cell face the value does not jump.
        for (double x = 20.0; x < 60.0; x += 2.5)
            EXPECT_NEAR(field.distance(x - 1e-7, 7.0, 51.0), field.distance(x + 1e-7, 7.0, 51.0), 1e-5) << x;
    }

    TEST(DistanceField, PastTheGridTheDistanceContinuesThroughTheNearestCentre)
    {
        const DistanceField field = cubeField();
        const Eigen::AlignedBox3d box = field.bounds();
        const Eigen::Vector3d edge(box.max().x() - 2.5, 2.5, 52.5); // the last centre along x
        EXPECT_NEAR(field.distance(edge + Eigen::Vector3d(30.0, 0.0, 0.0)), field.distance(edge) + 30.0, 1e-5);
        EXPECT_GE(field.distance(box.max() + Eigen::Vector3d::Constant(1.0)), field.distance(box.max()));
    }

    TEST(DistanceField, AnEmptyMapIsInfinitelyFar)
    {
        const auto empty = std::make_shared<octomap::OcTree>(0.05);
        empty->updateNode(0.0, 0.0, 1.0, false); // known free, nothing occupied
        const DistanceField field =
            buildDistanceField(test::octomapObstacle(empty, 100.0), test::octArm(), uncached()).field;
        EXPECT_EQ(field.cellCount(), 0u);
        EXPECT_EQ(field.distance(0.0, 0.0, 0.0), std::numeric_limits<double>::infinity());
    }

    TEST(DistanceField, SavedFieldsLoadEqualAndBadFilesAreInputErrors)
    {
        const DistanceField field = cubeField();
        const test::TempDir dir;
        const std::string path = dir.file("cube.field");
        field.save(path);
        const DistanceField loaded = DistanceField::load(path);
        ASSERT_EQ(loaded.cells(), field.cells());
        EXPECT_EQ(loaded.bounds().min(), field.bounds().min());
        for (int z = 0; z < field.cells().z(); ++z)
            for (int y = 0; y < field.cells().y(); ++y)
                for (int x = 0; x < field.cells().x(); ++x)
                    ASSERT_EQ(loaded.value(x, y, z), field.value(x, y, z));
        EXPECT_THROW(DistanceField::load(dir.write("bad.field", "not a field")), InputError);
        EXPECT_THROW(DistanceField::load(dir.file("missing.field")), InputError);
    }

    TEST(DistanceField, TheCacheReturnsTheFieldItStored)
    {
        const test::TempDir dir;
        DistanceFieldOptions options = uncached();
        options.cacheDirectory = dir.file("fields");
        const Obstacle cube = test::octomapObstacle(test::voxelCube(), 100.0);
        const DistanceFieldBuild built = buildDistanceField(cube, test::octArm(), options);
        EXPECT_FALSE(built.fromCache);
        const DistanceFieldBuild cached = buildDistanceField(cube, test::octArm(), options);
        EXPECT_TRUE(cached.fromCache);
        EXPECT_EQ(cached.cacheFile, built.cacheFile);
        EXPECT_EQ(cached.field.distance(31.0, 4.0, 47.0), built.field.distance(31.0, 4.0, 47.0));
        // Another resolution is another field.
        options.resolution = 10.0;
        EXPECT_FALSE(buildDistanceField(cube, test::octArm(), options).fromCache);
    }

    /// Every cache entry read is checked (issue #26, row 15): a corrupt byte anywhere, a cut-short
    /// file, another source's entry under this key's name and a FIFO are each reported once, never
    /// used, and replaced by the field built anew; the next build reads the replacement silently.
    TEST(DistanceField, ABadCacheEntryIsReportedOnceRebuiltAndNeverUsed)
    {
        const test::TempDir dir;
        std::vector<std::string> reports;
        DistanceFieldOptions options = uncached();
        options.cacheDirectory = dir.file("fields");
        options.report = [&](const std::string &message) { reports.push_back(message); };
        const Obstacle cube = test::octomapObstacle(test::voxelCube(), 100.0);
        const DistanceFieldBuild built = buildDistanceField(cube, test::octArm(), options);
        ASSERT_FALSE(built.cacheFile.empty());
        const std::string good = test::readFile(built.cacheFile);
        // The same obstacle moved: a valid entry of another source.
        Obstacle moved = cube;
        moved.pose.translation().x() += 5.0;
        const std::string foreign = test::readFile(buildDistanceField(moved, test::octArm(), options).cacheFile);
        ASSERT_TRUE(reports.empty());

        const auto flipped = [&](std::size_t at)
        {
            std::string bytes = good;
            bytes[at] = char(bytes[at] ^ 0x40);
            return bytes;
        };
        const struct
        {
            std::string name, bytes, reason;
        } bad[] = {{"a value", flipped(good.size() / 2), "checksum"},
                   {"the cell counts", flipped(50), "distance field"},
                   {"an error bound", flipped(70), "checksum"},
                   {"the origin", flipped(20), "checksum"},
                   {"the checksum", flipped(good.size() - 1), "checksum"},
                   {"cut short", good.substr(0, good.size() - 100), "truncated"},
                   {"overlong", good + "x", "overlong"},
                   {"empty", "", "not a crplan distance field"},
                   {"another source's", foreign, "built from another obstacle"}};
        for (const auto &c : bad)
        {
            SCOPED_TRACE(c.name);
            reports.clear();
            dir.write("fields/" + std::filesystem::path(built.cacheFile).filename().string(), c.bytes);
            const DistanceFieldBuild rebuilt = buildDistanceField(cube, test::octArm(), options);
            EXPECT_FALSE(rebuilt.fromCache);
            ASSERT_EQ(reports.size(), 1u);
            EXPECT_NE(reports[0].find(built.cacheFile), std::string::npos) << reports[0];
            EXPECT_NE(reports[0].find(c.reason), std::string::npos) << reports[0];
            EXPECT_EQ(rebuilt.field.distance(31.0, 4.0, 47.0), built.field.distance(31.0, 4.0, 47.0));
            EXPECT_EQ(test::readFile(built.cacheFile), good); // replaced
            EXPECT_TRUE(buildDistanceField(cube, test::octArm(), options).fromCache);
            EXPECT_EQ(reports.size(), 1u); // once
        }

        // A FIFO would block the read: refused unopened.
        reports.clear();
        std::filesystem::remove(built.cacheFile);
        ASSERT_EQ(::mkfifo(built.cacheFile.c_str(), 0600), 0);
        EXPECT_FALSE(buildDistanceField(cube, test::octArm(), options).fromCache);
        ASSERT_EQ(reports.size(), 1u);
        EXPECT_NE(reports[0].find("not a regular file"), std::string::npos) << reports[0];
        EXPECT_TRUE(std::filesystem::is_regular_file(built.cacheFile));
    }

    TEST(DistanceField, PrimitivesAndBadResolutionsAreInputErrors)
    {
        EXPECT_THROW(buildDistanceField(test::sphere({0, 0, 50}, 5), test::octArm(), uncached()), InputError);
        const Obstacle cube = test::octomapObstacle(test::voxelCube(), 100.0);
        EXPECT_THROW(buildDistanceField(cube, test::octArm(), uncached(-1.0)), InputError);
    }

    /// On random valid configurations of the bundled scenes with octomaps or meshes, each field
    /// obstacle's clearance as the potentials read it agrees with CollisionWorld's exact one within
    /// the field's error bound plus half the longest capsule (the field is read at capsule ends)
    /// wherever the body comes within the grid's band (16 of its 32 cells, to be sure the nearest
    /// point is inside the grid); farther, it is never below the exact one by more than that.
    class FieldClearancesOnBundledScenes : public testing::TestWithParam<const char *>
    {
    };

    TEST_P(FieldClearancesOnBundledScenes, AgreeWithTheExactClearanceWithinTheBound)
    {
        const Scene scene = loadScene(bundledFile(GetParam()));
        const CollisionWorld world(scene);
        const FieldClearances fields(world, DistanceFieldOptions{}); // the planners' fields, cached
        const BackboneSampler sampler(16);
        ompl::RNG rng(13);
        std::size_t checked = 0, near = 0;
        double worst = 0.0;
        for (std::size_t trial = 0; checked < test::trials(200) && trial < 100000; ++trial)
        {
            const Shape shape = sampleShape(scene.robot, rng, scene.motionMode);
            if (world.inCollision(shape.data()))
                continue;
            ++checked;
            std::vector<double> exact(world.obstacleCount());
            world.obstacleClearances(shape.data(), exact.data());
            const std::vector<double> approximate = fieldClearances(fields, scene.robot, shape);
            const Backbone backbone = sampler.sample(scene.robot, shape);
            double longest = 0.0;
            for (std::size_t k = 1; k < backbone.points.size(); ++k)
                longest = std::max(longest, (backbone.points[k] - backbone.points[k - 1]).norm());
            for (std::size_t o = 0; o < world.obstacleCount(); ++o)
            {
                const DistanceField *field = fields.field(o);
                if (field == nullptr)
                {
                    EXPECT_NEAR(approximate[o], exact[o], 1e-9 * (1.0 + exact[o])) << "primitive " << o;
                    continue;
                }
                const double bound = field->errorBound() + 0.5 * longest;
                if (exact[o] > 16.0 * field->resolution())
                {
                    EXPECT_GE(approximate[o], exact[o] - bound)
                        << GetParam() << " obstacle " << o << " trial " << trial;
                    continue;
                }
                ++near;
                EXPECT_NEAR(approximate[o], exact[o], bound) << GetParam() << " obstacle " << o << " trial " << trial;
                worst = std::max(worst, std::abs(approximate[o] - exact[o]) / field->resolution());
            }
        }
        EXPECT_EQ(checked, test::trials(200));
        if (!test::sanitized()) // a tenth of the trials there: too few come near the rock
            EXPECT_GE(near, 10u) << "too few configurations near the obstacles to test the bound";
        RecordProperty("worst_error_in_cells", std::to_string(worst));
    }

    // Built once per world and shared, so planners made one after another (a benchmark's runs, a
    // sweep's weights) do not each build or read the fields again.
    TEST(DistanceField, AWorldBuildsItsFieldsOnceAndOnlyWhenItHasMapsOrMeshes)
    {
        const CollisionWorld rubble(loadScene(bundledFile("octarm6_rubble.yaml")));
        const auto first = rubble.distanceFields();
        ASSERT_NE(first, nullptr);
        EXPECT_EQ(rubble.distanceFields(), first);
        EXPECT_EQ(first->obstacleCount(), rubble.obstacleCount());
        EXPECT_EQ(CollisionWorld(loadScene(bundledFile("octarm6_pipe.yaml"))).distanceFields(), nullptr);
    }

    INSTANTIATE_TEST_SUITE_P(OctomapsAndMeshes, FieldClearancesOnBundledScenes,
                             testing::Values("octarm6_pipe_octomap.yaml", "octarm6_geb079.yaml",
                                             "octarm6_rubble.yaml"));
} // namespace crplan

namespace crplan
{
    namespace
    {
        /// The scene of the building scan (environments/maps/geb079.bt, 8 cm voxels) turned by `rpy`
        /// so that its corridor's floor and walls stand around the arm, written to `dir`.
        Scene scanScene(const test::TempDir &dir, const std::string &rpy)
        {
            const std::string environments = std::string(CRPLAN_SOURCE_DIR) + "/environments/";
            return loadScene(dir.write(
                "scan.yaml", "robot: " + environments + "robots/octarm6.yaml\nmotion: spatial\nobstacles:\n"
                             "  - {name: scan, type: octomap, file: " + environments + "maps/geb079.bt, "
                             "position: [100, 70, -1506], rpy: " + rpy + ", scale: 100}\n"
                             "start: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]]}\n"
                             "goal: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]], tolerance: 15}\n"));
        }

        std::size_t zeroCells(const DistanceField &field)
        {
            std::size_t zeros = 0;
            for (int z = 0; z < field.cells().z(); ++z)
                for (int y = 0; y < field.cells().y(); ++y)
                    for (int x = 0; x < field.cells().x(); ++x)
                        zeros += field.value(x, y, z) == 0.0f;
            return zeros;
        }

        /// Exact distance from `p` (world) to the occupied leaves of an octomap obstacle, and the
        /// finest voxels inside `box`, by brute force over the leaves.
        struct Leaves
        {
            explicit Leaves(const Obstacle &o)
                : toMap(o.pose.inverse())
                , scale(o.scale)
            {
                for (auto it = o.octree->begin_leafs(); it != o.octree->end_leafs(); ++it)
                    if (o.octree->isNodeOccupied(*it))
                    {
                        const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
                        const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * it.getSize());
                        boxes.emplace_back(c - half, c + half);
                        // A pruned leaf's finest voxels, one by one.
                        const double res = o.octree->getResolution();
                        const int per = int(std::lround(it.getSize() / res));
                        for (int i = 0; i < per; ++i)
                            for (int j = 0; j < per; ++j)
                                for (int k = 0; k < per; ++k)
                                    voxels.push_back(o.pose * (scale * (c - half + res * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5))));
                        centres.push_back(o.pose * (scale * c));
                    }
            }
            double distance(const Eigen::Vector3d &p) const
            {
                const Eigen::Vector3d local = toMap * p / scale;
                double best = std::numeric_limits<double>::infinity();
                for (const Eigen::AlignedBox3d &b : boxes)
                    best = std::min(best, b.exteriorDistance(local));
                return scale * best;
            }
            Eigen::Isometry3d toMap;
            double scale;
            std::vector<Eigen::AlignedBox3d> boxes;
            std::vector<Eigen::Vector3d> voxels; ///< the finest voxels' centres (world)
            std::vector<Eigen::Vector3d> centres;
        };
    } // namespace

    TEST(DistanceField, AQuarterTurnedMapIsBuiltCellForCell)
    {
        // rpy [0, −1.5708, 0] is 4e-6 from a quarter turn about y: the voxels still fall on cells,
        // so the field has a zero cell per voxel inside its grid, as the unrotated map has (the
        // rule for other rotations marks every cell within half a diagonal: a cell more all round).
        const test::TempDir dir;
        const Scene scene = scanScene(dir, "[0, -1.5708, 0]");
        const Obstacle &scan = scene.obstacles[0];
        const DistanceField field = buildDistanceField(scan, scene.robot, uncached()).field;
        ASSERT_EQ(field.resolution(), 8.0);
        const Leaves leaves(scan);
        const long inside = std::count_if(leaves.voxels.begin(), leaves.voxels.end(),
                                          [&](const Eigen::Vector3d &c) { return field.bounds().contains(c); });
        ASSERT_GT(inside, 1000);
        EXPECT_EQ(long(zeroCells(field)), inside);
        // The exact check sees the true pose: the snap's displacement is part of the error bound.
        EXPECT_LT(field.errors().under, 0.9 * field.resolution());
        Eigen::Matrix3d permutation;
        EXPECT_TRUE(detail::nearAxisPermutation(scan.pose.linear(), 1e-5, permutation));
        EXPECT_FALSE(detail::nearAxisPermutation(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY()).toRotationMatrix(), 1e-5,
                                         permutation));
    }

    TEST(DistanceField, ErrorBoundsHoldAgainstExactDistancesOnRandomPoints)
    {
        // docs/potentials.md §4.4 "Error bound": value − over ≤ D ≤ value + under at every point
        // of the grid, D the exact distance to the voxels. Points are drawn near the scan's voxels
        // (where discretisation shows), for the map on cells (a quarter turn) and turned freely.
        const test::TempDir dir;
        ompl::RNG rng(79);
        for (const char *rpy : {"[0, -1.5708, 0]", "[0.3, -1.2, 0.5]"})
        {
            const Scene scene = scanScene(dir, rpy);
            const Obstacle &scan = scene.obstacles[0];
            const DistanceField field = buildDistanceField(scan, scene.robot, uncached()).field;
            const Leaves leaves(scan);
            const double h = field.resolution();
            double over = 0.0, under = 0.0;
            for (int n = 0, tried = 0; n < 400 && tried < 100000; ++tried)
            {
                const Eigen::Vector3d &near = leaves.centres[std::size_t(rng.uniformInt(0, int(leaves.centres.size()) - 1))];
                const Eigen::Vector3d p = near + 3.0 * h * Eigen::Vector3d(rng.uniformReal(-1, 1), rng.uniformReal(-1, 1),
                                                                         rng.uniformReal(-1, 1));
                if (!field.bounds().contains(p))
                    continue;
                ++n;
                const double exact = leaves.distance(p), value = field.distance(p);
                ASSERT_GE(exact, value - field.errors().over) << rpy << " at " << p.transpose();
                ASSERT_LE(exact, value + field.errors().under) << rpy << " at " << p.transpose();
                over = std::max(over, value - exact);
                under = std::max(under, exact - value);
            }
            RecordProperty(std::string("observed_over_under_cells ") + rpy,
                           std::to_string(over / h) + " " + std::to_string(under / h));
            std::printf("%s: observed over %.3f h (bound %.3f h), under %.3f h (bound %.3f h)\n", rpy, over / h,
                        field.errors().over / h, under / h, field.errors().under / h);
        }
    }
} // namespace crplan

// Lanes4 values cross no library boundary here (-Wpsabi's note does not apply, as in Lanes.hpp).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace crplan
{
    TEST(DistanceField, FourPointsAtOnceEqualOneAtATime)
    {
        const DistanceField field = cubeField();
        ompl::RNG rng(5);
        const Eigen::AlignedBox3d box = field.bounds();
        for (int trial = 0; trial < 200; ++trial)
        {
            double xyz[3][4];
            for (int l = 0; l < 4; ++l)
                for (int r = 0; r < 3; ++r) // some inside the grid, some past it
                    xyz[r][l] = rng.uniformReal(box.min()[r] - 20.0, box.max()[r] + 20.0);
            const Lanes4 d = field.distanceAt(loadLanes(xyz[0]), loadLanes(xyz[1]), loadLanes(xyz[2]));
            for (int l = 0; l < 4; ++l)
                ASSERT_EQ(d[l], field.distance(xyz[0][l], xyz[1][l], xyz[2][l])) << trial << " lane " << l;
        }
    }
} // namespace crplan

namespace crplan
{
    TEST(DistanceField, CapsuleBoundsAreBelowTheExactClearanceAndCertifyNearTheMap)
    {
        // docs/potentials.md §4.4 "Contact": lowerClearancesAndBounds' bound (the field's lower
        // bounds at a capsule's two ends, joined by the two-ball bound) never exceeds the exact
        // clearance, and certifies every body clear by more than the field's over-estimate and a
        // few millimetres; the contact test restricted to the capsules segmentBound leaves
        // uncertain is inCollision's. The pipe map's 0.5 cm cells: over-estimate 0.61 cm; the old
        // rule (least field clearance less 0.61 cm and half the longest capsule, 1.67 cm) left every
        // body nearer than 2.3 cm to the exact check.
        const Scene scene = loadScene(bundledFile("octarm6_pipe_octomap.yaml"));
        const CollisionWorld world(scene);
        const FieldClearances fields(world, DistanceFieldOptions{});
        const double over = fields.field(0)->errors().over;
        const BackboneSampler sampler(16);
        const std::size_t perSection = sampler.pointsPerSection();
        ompl::RNG rng(8);
        std::size_t near = 0, certifiedNear = 0, contacts = 0, witnesses = 0;
        for (int n = 0; n < 1000; ++n)
        {
            const Shape shape = sampleShape(scene.robot, rng, scene.motionMode);
            const Backbone backbone = sampler.sample(scene.robot, shape);
            double minima[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
            SampleBatch section;
            for (std::size_t i = 0; i < scene.robot.size(); ++i)
            {
                section.assign(&backbone.points[i * perSection], perSection + 1, 16, arcChordSagitta(shape[i], 16));
                fields.lowerClearancesAndBounds(section, scene.robot.section(i).radius, minima);
            }
            const double exact = world.clearance(shape.data());
            EXPECT_LE(minima[1], exact + 1e-9) << "configuration " << n;
            if (exact > over + 0.5 && exact < 3.0)
            {
                ++near;
                certifiedNear += minima[1] > 0.0;
            }
            const bool contact = world.inCollision(shape.data());
            contacts += contact;
            using Known = CollisionWorld::CapsuleKnown;
            const auto certified = [&](const Eigen::Vector3d &a, const Eigen::Vector3d &b, double r)
            { return fields.segmentBound(a, b) - r > 1e-9 ? Known::Clear : Known::Unknown; };
            EXPECT_EQ(world.inCollision(shape.data(), certified), contact) << "configuration " << n;
            // A witness is a proof: a capsule it finds touching is in contact by the exact test.
            bool witnessed = false;
            for (std::size_t k = 1; k < backbone.points.size(); ++k)
                witnessed = witnessed || fields.touchWitness(backbone.points[k - 1], backbone.points[k],
                                                             scene.robot.section(std::min<std::size_t>(
                                                                 (k - 1) / perSection, scene.robot.size() - 1)).radius);
            if (witnessed)
                EXPECT_TRUE(contact) << "configuration " << n;
            witnesses += witnessed;
        }
        EXPECT_GT(contacts, 0u);
        EXPECT_GT(witnesses, contacts / 2) << "the witness finds too few contacts";
        EXPECT_GE(near, 10u) << "too few configurations between 1.1 and 3 cm from the pipe";
        EXPECT_EQ(certifiedNear, near);
    }
} // namespace crplan
