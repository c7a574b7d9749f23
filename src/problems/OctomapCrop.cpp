#include "crplan/problems/detail/OctomapCrop.hpp"

#include "crplan/collision/PointObstacleDistance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crplan::detail
{
    std::unique_ptr<octomap::OcTree> cropOccupied(const octomap::OcTree &map, const Eigen::Vector3d &lo,
                                                  const Eigen::Vector3d &hi)
    {
        auto crop = std::make_unique<octomap::OcTree>(map.getResolution());
        const double res = map.getResolution();
        const octomap::point3d from(float(lo.x()), float(lo.y()), float(lo.z())), to(float(hi.x()), float(hi.y()), float(hi.z()));
        for (auto it = map.begin_leafs_bbx(from, to), end = map.end_leafs_bbx(); it != end; ++it)
        {
            if (!map.isNodeOccupied(*it))
                continue;
            // A pruned leaf stands for (size / res)^3 finest voxels: keep those inside the box.
            const int n = std::max(1, int(std::lround(it.getSize() / res)));
            const octomap::point3d corner = it.getCoordinate() - octomap::point3d(1, 1, 1) * float(0.5 * it.getSize());
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j)
                    for (int k = 0; k < n; ++k)
                    {
                        const octomap::point3d p = corner + octomap::point3d(float((i + 0.5) * res), float((j + 0.5) * res),
                                                                             float((k + 0.5) * res));
                        if (p.x() >= from.x() && p.y() >= from.y() && p.z() >= from.z() && p.x() <= to.x() &&
                            p.y() <= to.y() && p.z() <= to.z())
                            crop->updateNode(p, true, true);
                    }
        }
        crop->updateInnerOccupancy();
        crop->prune();
        return crop;
    }

    namespace
    {
        /// The distance from `p` to the nearest obstacle (negative inside one).
        double sceneDistance(const std::vector<Obstacle> &obstacles, const Eigen::Vector3d &p)
        {
            double d = std::numeric_limits<double>::infinity();
            for (const Obstacle &o : obstacles)
                d = std::min(d, signedDistance(o, p));
            return d;
        }
    } // namespace

    std::unique_ptr<octomap::OcTree> rayCastMap(const std::vector<Obstacle> &obstacles,
                                                const std::vector<Eigen::Vector3d> &origins, double range,
                                                double resolution, double noise, ProblemRandom &random)
    {
        auto map = std::make_unique<octomap::OcTree>(resolution);
        const int azimuths = 96, elevations = 48;
        for (const Eigen::Vector3d &origin : origins)
        {
            octomap::Pointcloud cloud;
            for (int a = 0; a < azimuths; ++a)
                for (int e = 0; e < elevations; ++e)
                {
                    const double az = 2.0 * M_PI * (a + 0.5) / azimuths, el = M_PI * ((e + 0.5) / elevations - 0.5);
                    const Eigen::Vector3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
                    // Sphere tracing: a step of the distance to the nearest surface never passes one.
                    for (double t = 0.0; t < range;)
                    {
                        const double d = sceneDistance(obstacles, origin + t * dir);
                        if (d < 0.1 * resolution)
                        {
                            const Eigen::Vector3d hit = origin + t * dir + noise * Eigen::Vector3d(random.normal(), random.normal(), random.normal());
                            cloud.push_back(float(hit.x()), float(hit.y()), float(hit.z()));
                            break;
                        }
                        t += std::max(d, 0.1 * resolution);
                    }
                }
            map->insertPointCloud(cloud, octomap::point3d(float(origin.x()), float(origin.y()), float(origin.z())), range);
        }
        // Only what the sensor saw occupied is kept: the free space its rays carved would make the
        // file ten times larger, and planners treat unknown space as free anyway.
        double x0, y0, z0, x1, y1, z1;
        map->getMetricMin(x0, y0, z0);
        map->getMetricMax(x1, y1, z1);
        return cropOccupied(*map, {x0, y0, z0}, {x1, y1, z1});
    }
} // namespace crplan::detail
