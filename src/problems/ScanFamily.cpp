// Real and sensor-like maps: crops of the bundled geb079 building scan around a random base
// position, and maps made by ray-casting a scene of rock meshes and boxes from two viewpoints.
#include "crplan/problems/detail/OctomapCrop.hpp"
#include "crplan/problems/detail/ProblemDraw.hpp"

#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/scene/OctomapLoader.hpp"

#include "crplan/core/Error.hpp"

#include <cmath>
#include <fstream>

namespace crplan::detail
{
    namespace
    {
        /// The .bt file loadOctomap reads, pruned at its maximum likelihood as OcTree::writeBinary
        /// writes it, through crplan's writer (OctoMap's own prints " done." on stderr).
        void writeMap(octomap::OcTree &map, const std::filesystem::path &path)
        {
            map.toMaxLikelihood();
            map.prune();
            std::ofstream out(path, std::ios::binary);
            writeOctomapBinary(map, out);
            if (!out.flush())
                throw InputError("cannot write " + path.string());
        }

        /// A crop of the building map (metres) around a base 20 cm above the floor at a random spot.
        bool cropOfBuilding(ProblemDraw &draw, const octomap::OcTree &geb079, const std::string &file)
        {
            ProblemRandom &random = draw.random();
            double x0, y0, z0, x1, y1, z1;
            geb079.getMetricMin(x0, y0, z0);
            geb079.getMetricMax(x1, y1, z1);
            const Eigen::Vector3d base(random.uniform(x0, x1), random.uniform(y0, y1), 0.20);
            const double half = draw.parameter("crop") * draw.robot().reach() / 100.0;
            const auto crop = cropOccupied(geb079, base - Eigen::Vector3d(half, half, 0.3),
                                           base + Eigen::Vector3d(half, half, half));
            if (occupiedLeafCount(*crop) < std::size_t(draw.parameter("min_voxels")))
                return false;
            writeMap(*crop, draw.directory() / file);
            return draw.tryAdd(octomapText("geb079_crop", file, -100.0 * base, 100.0));
        }

        /// Rocks and boxes around the arm as a depth sensor on two sides sees them.
        bool sensedScene(ProblemDraw &draw, const std::string &file)
        {
            ProblemRandom &random = draw.random();
            const double reach = draw.robot().reach();
            const auto around = [&](double lo, double hi)
            {
                const double r = random.uniform(lo, hi) * reach, a = random.uniform(0.0, 2.0 * M_PI);
                return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), random.uniform(0.1, 0.8) * reach);
            };
            draw.tryAdd(boxText("floor", {0.0, 0.0, -0.1 * reach - 10.0}, {3 * reach, 3 * reach, 20.0}, {0, 0, 0}));
            const std::string rock = bundledFile("meshes/rock.stl");
            for (int i = 0; i < 3; ++i)
                draw.tryAdd(meshText("rock" + std::to_string(i + 1), rock, around(0.35, 0.9),
                                     {random.uniform(-M_PI, M_PI), random.uniform(-M_PI, M_PI), random.uniform(-M_PI, M_PI)},
                                     random.uniform(8.0, 16.0)));
            for (int i = 0; i < 2; ++i)
                draw.tryAdd(boxText("crate" + std::to_string(i + 1), around(0.4, 1.0),
                                    {random.uniform(10, 30), random.uniform(10, 30), random.uniform(10, 30)},
                                    {0.0, 0.0, random.uniform(-M_PI, M_PI)}));
            if (draw.obstacleCount() < 3)
                return false;
            const Scene meshScene = parseScene(draw.sceneText(), draw.name() + ".yaml", draw.directory().string());
            const double side = random.uniform(0.0, 2.0 * M_PI);
            std::vector<Eigen::Vector3d> sensors;
            for (double a : {side, side + 0.6 * M_PI})
                sensors.emplace_back(1.4 * reach * std::cos(a), 1.4 * reach * std::sin(a), 0.9 * reach);
            const auto map = rayCastMap(meshScene.obstacles, sensors, 3.0 * reach, draw.parameter("resolution"),
                                        0.1 * draw.parameter("resolution"), random);
            writeMap(*map, draw.directory() / file);
            return true;
        }
    } // namespace

    bool drawScan(ProblemDraw &draw, const octomap::OcTree &geb079)
    {
        const Shape start = draw.randomShape(0.15), goal = draw.randomShape(0.9);
        if (!draw.setStartGoal(start, goal))
            return false;
        const std::string file = draw.name() + ".bt";
        if (draw.random().uniform(0.0, 1.0) >= draw.parameter("sensor_share"))
            return cropOfBuilding(draw, geb079, file);
        if (!sensedScene(draw, file))
            return false;
        draw.setStartGoal(start, goal); // the sensed map replaces the scene it was made from
        return draw.tryAdd(octomapText("sensed", file, Eigen::Vector3d::Zero(), 1.0));
    }
} // namespace crplan::detail
