#include "crplan/experiment/PathMeasures.hpp"
#include "crplan/core/ConfigurationDistances.hpp"

#include "crplan/core/BackboneSampler.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/core/JonesLimits.hpp"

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
