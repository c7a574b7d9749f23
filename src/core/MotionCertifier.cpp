#include "crplan/core/MotionCertifier.hpp"

namespace crplan
{
    MotionCertifier::MotionCertifier(const Robot &robot, MotionMode motion, ShapeInterpolation interpolation,
                                     unsigned samplesPerSection, ShapeExcess excess, CertificationSettings settings)
        : robot_(robot)
        , motion_(motion)
        , interpolation_(interpolation)
        , samplesPerSection_(samplesPerSection)
        , excess_(std::move(excess))
        , settings_(settings)
    {
    }

    std::optional<double> MotionCertifier::rate(const SectionShape *from, const SectionShape *to) const
    {
        if (!limitsHoldAlong(robot_, motion_, interpolation_, from, to))
            return std::nullopt;
        return MotionBound(robot_, motion_, interpolation_, from, to, samplesPerSection_).clearanceRate();
    }

    void MotionCertifier::shapeAt(const SectionShape *from, const SectionShape *to, double t, Shape &out) const
    {
        for (std::size_t i = 0; i < robot_.size(); ++i)
            out[i] = interpolateShape(robot_.section(i), motion_, interpolation_, from[i], to[i], t);
    }

    MarginExcess MotionCertifier::along(const SectionShape *from, const SectionShape *to) const
    {
        return [this, from, to, shape = Shape(robot_.size())](double t, double enough) mutable
        {
            shapeAt(from, to, t, shape);
            return excess_(shape.data(), enough);
        };
    }

    bool MotionCertifier::certifies(const SectionShape *from, const SectionShape *to) const
    {
        const std::optional<double> r = rate(from, to);
        if (!r)
            return false;
        const double enough = settings_.enough(*r);
        const double end = excess_(to, enough);
        return end > 0.0 && certifyMotion(*r, excess_(from, enough), end, along(from, to), settings_);
    }

    double MotionCertifier::certifiedPrefix(const SectionShape *from, const SectionShape *to) const
    {
        const std::optional<double> r = rate(from, to);
        if (!r)
            return 0.0;
        const double enough = settings_.enough(*r);
        double t = crplan::certifiedPrefix(*r, excess_(from, enough), excess_(to, enough), along(from, to), settings_);
        if (t >= 1.0)
            return 1.0;
        // The prefix must also certify as a motion of its own, as a re-check of the path will see
        // it (from `from` to the shape at t, with its own stretches): back off until it does.
        Shape at(robot_.size());
        for (int attempt = 0; attempt < 4 && t > 0.0; ++attempt, t *= 0.5)
        {
            shapeAt(from, to, t, at);
            if (certifies(from, at.data()))
                return t;
        }
        return 0.0;
    }
} // namespace crplan
