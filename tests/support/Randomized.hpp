#pragma once
// Support for randomized tests: trial counts (scaled down under the sanitizers, where everything
// runs ~10x slower) and random robots, sections and base poses.
#include "crplan/core/JonesLimits.hpp"
#include "crplan/core/Robot.hpp"

#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace crplan::test
{
    /// CI's sanitizer run (CRPLAN_SANITIZED=1, ASan+UBSan), where everything is slower: trials()
    /// scales work down, and big maps and long searches are checked in part or skipped.
    inline bool sanitized()
    {
        const char *flag = std::getenv("CRPLAN_SANITIZED");
        return flag && std::string(flag) == "1";
    }

    /// `release` trials normally, a tenth of them under the sanitizers.
    inline std::size_t trials(std::size_t release)
    {
        return sanitized() ? release / 10 : release;
    }

    /// Valid section parameters over a wide range. d is chosen from a random cap θ_cap < 2π on
    /// l_max·kappaBound() (which bounds the subtended angle θ = s·κ), so that every limit-valid
    /// shape is a unique arc: the closed-form IK returns θ in [0, 2π).
    inline SectionParams randomSectionParams(ompl::RNG &rng)
    {
        SectionParams p;
        p.lMin = rng.uniformReal(5.0, 60.0);
        p.lMax = p.lMin * rng.uniformReal(1.05, 2.0);
        const double thetaCap = rng.uniformReal(0.3, 5.5);
        p.d = 2.0 * p.lMax * (p.lMax - p.lMin) / ((2.0 * p.lMin + p.lMax) * thetaCap);
        p.deadLength = rng.uniform01() < 0.2 ? 0.0 : rng.uniformReal(0.5, 10.0);
        p.radius = rng.uniformReal(0.5, 5.0);
        return p;
    }

    inline BasePose randomBasePose(ompl::RNG &rng)
    {
        BasePose pose;
        for (int k = 0; k < 3; ++k)
        {
            pose.position[k] = rng.uniformReal(-100.0, 100.0);
            pose.rpy[k] = rng.uniformReal(-M_PI, M_PI);
        }
        return pose;
    }

    /// 1 to `maxSections` random sections on a random base pose.
    inline Robot randomRobot(ompl::RNG &rng, int maxSections = 6)
    {
        std::vector<SectionParams> sections(rng.uniformInt(1, maxSections));
        for (SectionParams &p : sections)
            p = randomSectionParams(rng);
        return Robot("random", sections, randomBasePose(rng));
    }
} // namespace crplan::test
