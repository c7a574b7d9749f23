// Closed meshes are solids and open ones surfaces, for every consumer alike: CollisionWorld on
// both of its paths (contact, clearance 0 inside, per-obstacle clearances), the point signed
// distance, the point-sample body check, the voxelizer and the distance field.
#include "crplan/collision/BodyClearance.hpp"
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/collision/DistanceField.hpp"
#include "crplan/collision/PointObstacleDistance.hpp"
#include "crplan/collision/Voxelizer.hpp"
#include "crplan/core/Error.hpp"

#include "Obstacles.hpp"
#include "Scenes.hpp"

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

namespace crplan
{
    namespace
    {
        using test::box;
        using test::cubeMesh;
        using test::sceneWith;

        /// The thesis start (docs/experiment.md): straight up the z axis from the base at the origin
        /// to z = 111, radius 4.5.
        const Shape straight{{30, 0, 0}, {30, 0, 0}, {35, 0, 0}};
        const Eigen::Vector3d aroundArm{0, 0, 50};

        const BodyOptions analytic{};
        const BodyOptions viaFcl{16, false, false};

        /// A cube of edge 300 centred on the arm (it spans z = −100 … 200): no wall within 95 cm.
        Obstacle closedCube() { return cubeMesh(aroundArm, 300); }

        /// The same cube without its top face: a surface, open above the arm.
        Obstacle openCube()
        {
            Obstacle o = closedCube(); // unitCube() scaled by 300
            o.mesh = std::make_shared<TriangleMesh>(test::openBox());
            o.solid = false;
            return o;
        }

        struct Verdict
        {
            bool contact;
            double clearance, own;
        };

        Verdict verdict(const Obstacle &obstacle, const BodyOptions &options, double margin = 0.0,
                        const Robot &robot = test::octArm())
        {
            Scene scene = sceneWith({obstacle}, robot);
            scene.safetyMargin = margin;
            const CollisionWorld world(scene, options);
            double own = -1.0;
            world.obstacleClearances(straight.data(), &own);
            return {world.inCollision(straight.data()), world.clearance(straight.data()), own};
        }

        bool occupiedAt(const octomap::OcTree &tree, const Eigen::Vector3d &p)
        {
            const octomap::OcTreeNode *node = tree.search(p.x(), p.y(), p.z());
            return node && tree.isNodeOccupied(node);
        }
    } // namespace

    TEST(SolidMeshes, ArmInsideAClosedMeshTouchesItAsInsideABox)
    {
        const Obstacle primitive = box(aroundArm, {300, 300, 300}, 0);
        for (const BodyOptions &options : {analytic, viaFcl})
            for (const double margin : {0.0, 1.0})
            {
                SCOPED_TRACE(std::string(options.analyticDistances ? "analytic" : "FCL") + ", margin " +
                             std::to_string(margin));
                const Verdict mesh = verdict(closedCube(), options, margin);
                const Verdict solidBox = verdict(primitive, options, margin);
                EXPECT_TRUE(solidBox.contact);
                EXPECT_EQ(solidBox.clearance, 0.0);
                EXPECT_TRUE(mesh.contact);
                EXPECT_EQ(mesh.clearance, 0.0);
                EXPECT_EQ(mesh.own, 0.0);
            }

        // Inside-out triangles (winding −1 inside) bound the same solid.
        Obstacle insideOut = closedCube();
        auto reversed = std::make_shared<TriangleMesh>(*insideOut.mesh);
        for (Eigen::Vector3i &t : reversed->triangles)
            std::swap(t[1], t[2]);
        insideOut.mesh = reversed;
        EXPECT_TRUE(verdict(insideOut, analytic).contact);
    }

    TEST(SolidMeshes, OpenMeshesAndMeshesDeclaredSurfacesAreHollow)
    {
        // The nearest wall: the lid at z = 200, 89 above the tip, or without it the floor at z = −100,
        // 100 below the base; less the radius 4.5.
        Obstacle hollow = closedCube();
        hollow.solid = false;
        for (const auto &[surface, clearance] : {std::pair{hollow, 84.5}, std::pair{openCube(), 95.5}})
            for (const BodyOptions &options : {analytic, viaFcl})
            {
                const Verdict v = verdict(surface, options);
                EXPECT_FALSE(v.contact);
                EXPECT_NEAR(v.clearance, clearance, 1e-4);
                EXPECT_NEAR(v.own, clearance, 1e-4);
            }
        // A solid must be closed: the open cube cannot be declared one.
        Obstacle openSolid = openCube();
        openSolid.solid = true;
        EXPECT_THROW(CollisionWorld(sceneWith({openSolid})), InputError);
    }

    TEST(SolidMeshes, TheRobotsBasePoseDecidesWhichSolidHoldsIt)
    {
        // The base moved to (500, 0, 0) and turned so that the straight arm runs along +x to 611.
        Robot moved = test::octArm();
        moved.setBasePose(BasePose{{500, 0, 0}, {0, M_PI / 2, 0}});
        for (const BodyOptions &options : {analytic, viaFcl})
        {
            EXPECT_TRUE(verdict(cubeMesh({550, 0, 0}, 300), options, 0.0, moved).contact);
            const Verdict away = verdict(closedCube(), options, 0.0, moved); // the cube left at the origin
            EXPECT_FALSE(away.contact);
            EXPECT_NEAR(away.clearance, 500 - 150 - 4.5, 1e-4);
        }
    }

    TEST(SolidMeshes, BaseWithinASolidsBoundsButOutsideItIsClear)
    {
        // A cube of edge 20 turned 45° about z, centred at (12, 12, 0): the base (the origin) lies in
        // its bounding box (half-width 10·√2 = 14.1) but outside the cube (winding number 0), whose
        // nearest vertical edge is 12·√2 − 10 = 6.97 from the arm's axis.
        const Eigen::Isometry3d pose = BasePose{{12, 12, 0}, {0, 0, M_PI / 4}}.transform();
        const Obstacle mesh = cubeMesh(1.0, pose, 20.0);
        const Obstacle primitive = box({12, 12, 0}, {20, 20, 20}, M_PI / 4);
        const Verdict v = verdict(mesh, analytic), expected = verdict(primitive, analytic);
        EXPECT_FALSE(v.contact);
        EXPECT_NEAR(expected.clearance, 12 * std::sqrt(2.0) - 10 - 4.5, 1e-9);
        EXPECT_NEAR(v.clearance, expected.clearance, 1e-4);
    }

    TEST(SolidMeshes, PointQueriesVoxelsAndFieldsAgreeWithCollisionWorld)
    {
        // A point of the arm's backbone, well inside the cube and 95 cm or more from every wall.
        const Eigen::Vector3d inside{0, 0, 50};
        const Eigen::AlignedBox3d near(inside - Eigen::Vector3d::Constant(4), inside + Eigen::Vector3d::Constant(4));
        DistanceFieldOptions fieldOptions;
        fieldOptions.resolution = 20.0;
        fieldOptions.cacheDirectory.clear();
        for (const Obstacle &mesh : {closedCube(), openCube()})
        {
            SCOPED_TRACE(mesh.solid ? "closed" : "open");
            const bool solid = mesh.solid;
            EXPECT_EQ(verdict(mesh, analytic).contact, solid);
            EXPECT_EQ(signedDistance(mesh, inside) < 0.0, solid);
            EXPECT_NEAR(std::abs(signedDistance(mesh, inside)), 150.0, 1e-9); // the side walls
            EXPECT_EQ(isClear(mesh, inside, 0.0), !solid);
            EXPECT_EQ(bool(findBodyContact(test::octArm(), {mesh}, straight, 0.0)), solid);
            EXPECT_EQ(occupiedAt(*voxelize({mesh}, near, 2.0), inside), solid);
            const DistanceField field = buildDistanceField(mesh, test::octArm(), fieldOptions).field;
            if (solid)
                EXPECT_LE(field.distance(inside), field.errorBound());
            else
                EXPECT_GT(field.distance(inside), 100.0);
        }
    }
} // namespace crplan
