#include "crplan/base/ShapeSampling.hpp"

#include <cmath>

namespace crplan
{
    SectionShape sampleSection(const JonesLimits &limits, ompl::RNG &rng, MotionMode motion)
    {
        const SectionParams &p = limits.params();
        SectionShape shape;
        shape.s = rng.uniformReal(p.lMin, p.lMax);
        if (motion == MotionMode::PlanarYZ)
        {
            shape.phi = rng.uniformBool() ? M_PI / 2.0 : -M_PI / 2.0;
            shape.kappa = limits.kappaMax(shape.s, shape.phi) * rng.uniform01();
        }
        else
        {
            shape.phi = rng.uniformReal(-M_PI, M_PI);
            shape.kappa = limits.kappaMax(shape.s, shape.phi) * std::sqrt(rng.uniform01());
        }
        return shape;
    }

    Shape sampleShape(const Robot &robot, ompl::RNG &rng, MotionMode motion)
    {
        Shape shape(robot.size());
        for (std::size_t i = 0; i < robot.size(); ++i)
            shape[i] = sampleSection(JonesLimits(robot.section(i)), rng, motion);
        return shape;
    }
}  // namespace crplan
