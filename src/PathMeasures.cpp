#include "crplan/PathMeasures.hpp"

#include "crplan/BackboneSampler.hpp"
#include "crplan/Error.hpp"
#include "crplan/JonesLimits.hpp"

#include <algorithm>
#include <cmath>

namespace crplan
{
    namespace
    {
        /// Σ and max over sections of κ/κ_max(s, φ) (terms of η5/η6); sections whose κ_max is 0
        /// (s at a length limit, so only κ = 0 is allowed) contribute nothing.
        struct CurvatureRatios
        {
            double sum{0.0}, max{0.0};
        };

        CurvatureRatios curvatureRatios(const Robot &robot, const Shape &shape)
        {
            CurvatureRatios ratios;
            for (std::size_t i = 0; i < robot.size(); ++i)
            {
                const double kappaMax = JonesLimits(robot.section(i)).kappaMax(shape[i].s, shape[i].phi);
                if (!(kappaMax > 0.0))
                    continue;
                const double ratio = shape[i].kappa / kappaMax;
                ratios.sum += ratio;
                ratios.max = std::max(ratios.max, ratio);
            }
            return ratios;
        }
    } // namespace

    double workspaceStep(const Robot &robot, const Shape &a, const Shape &b)
    {
        const Points pa = forwardKinematics(robot, a), pb = forwardKinematics(robot, b);
        double squared = 0.0;
        for (std::size_t i = 0; i < pa.size(); ++i)
            squared += (pb[i] - pa[i]).squaredNorm();
        return std::sqrt(squared);
    }

    double actuatorStep(const Robot &robot, const Shape &a, const Shape &b)
    {
        robot.expectOnePerSection(a.size(), "actuatorStep: first configuration's shapes");
        robot.expectOnePerSection(b.size(), "actuatorStep: second configuration's shapes");
        double change = 0.0;
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            const JonesLimits limits(robot.section(i));
            const auto la = limits.actuatorLengths(a[i]), lb = limits.actuatorLengths(b[i]);
            for (std::size_t j = 0; j < la.size(); ++j)
                change += std::abs(lb[j] - la[j]);
        }
        return change;
    }

    PathMeasures measurePath(const Robot &robot, const std::vector<Shape> &path, const ObstaclePotential &obstacle)
    {
        if (path.empty())
            throw InputError("measurePath: the path has no configurations");
        const BackboneSampler sampler;
        PathMeasures m;
        for (std::size_t k = 0; k < path.size(); ++k)
        {
            robot.expectOnePerSection(path[k].size(), "measurePath: configuration " + std::to_string(k));
            if (k > 0)
            {
                m.eta1 += workspaceStep(robot, path[k - 1], path[k]);
                m.eta4 += actuatorStep(robot, path[k - 1], path[k]);
            }
            const double uObs = obstacle.evaluate(path[k].data(), sampler.sample(robot, path[k]));
            m.eta2 += uObs;
            m.eta3 = k == 0 ? uObs : std::max(m.eta3, uObs);
            const CurvatureRatios ratios = curvatureRatios(robot, path[k]);
            m.eta5 += ratios.sum;
            m.eta6 = std::max(m.eta6, ratios.max);
        }
        return m;
    }
} // namespace crplan
