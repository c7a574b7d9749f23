#include "crplan/Kinematics.hpp"

#include <cmath>

namespace crplan
{
    Eigen::Vector3d sectionPoint(const SectionShape &shape, double t)
    {
        const double arc = t * shape.s;
        if (shape.kappa == 0.0)
            return {0.0, 0.0, arc};
        const double theta = arc * shape.kappa;
        const double half = std::sin(0.5 * theta);
        const double radial = 2.0 * half * half / shape.kappa;  // (1 − cos θ)/κ without cancellation
        return {radial * std::cos(shape.phi), radial * std::sin(shape.phi), std::sin(theta) / shape.kappa};
    }

    Eigen::Matrix3d sectionRotation(const SectionShape &shape)
    {
        // Rodrigues' formula for θ about k = (−sin φ, cos φ, 0), expanded (eq. 37).
        const double theta = shape.theta();
        const double half = std::sin(0.5 * theta);
        const double v = 2.0 * half * half;  // 1 − cos θ
        const double ct = 1.0 - v, st = std::sin(theta);
        const double c = std::cos(shape.phi), s = std::sin(shape.phi);
        Eigen::Matrix3d R;
        R << ct + v * s * s, -v * s * c, st * c,  //
            -v * s * c, ct + v * c * c, st * s,   //
            -st * c, -st * s, ct;
        return R;
    }

    namespace
    {
        /// Advances `frame` from a section's base to the end of its dead length; returns the
        /// arc's world end-point.
        Eigen::Vector3d advance(Frame &frame, const SectionShape &shape, double deadLength)
        {
            const Eigen::Vector3d end = frame.apply(sectionEndpoint(shape));
            frame.R = frame.R * sectionRotation(shape);
            frame.p = end + deadLength * frame.R.col(2);
            return end;
        }

        Frame baseFrame(const Robot &robot)
        {
            return {robot.base().rotation(), robot.base().translation()};
        }
    }  // namespace

    void forwardKinematics(const Robot &robot, const SectionShape *shape, Eigen::Vector3d *out)
    {
        Frame frame = baseFrame(robot);
        for (std::size_t i = 0; i < robot.size(); ++i)
            out[i] = advance(frame, shape[i], robot.section(i).dead_length);
    }

    Points forwardKinematics(const Robot &robot, const Shape &shape)
    {
        Points out(robot.size());
        forwardKinematics(robot, shape.data(), out.data());
        return out;
    }

    std::vector<SectionFrames> sectionFrames(const Robot &robot, const Shape &shape)
    {
        std::vector<SectionFrames> frames(robot.size());
        Frame frame = baseFrame(robot);
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            frames[i].base = frame;
            frames[i].arcEnd.p = advance(frame, shape[i], robot.section(i).dead_length);
            frames[i].arcEnd.R = frame.R;
            frames[i].deadEnd = frame;
        }
        return frames;
    }

    IkFailure solveSection(const Eigen::Vector3d &local, double phiIfStraight, SectionShape &out,
                           const IkOptions &options)
    {
        const double x = local.x(), y = local.y(), z = local.z();
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
            return IkFailure::NonFinite;
        const double r2 = x * x + y * y;
        const double r = std::sqrt(r2);
        if (r <= options.onAxisTolerance)
        {
            // Singular cases of SPEC §3: straight section, origin, or behind the base.
            if (z > options.onAxisTolerance)
            {
                out = {z, 0.0, phiIfStraight};
                return IkFailure::None;
            }
            return z < -options.onAxisTolerance ? IkFailure::OnNegativeAxis : IkFailure::AtOrigin;
        }
        // eq. 38-47. θ = 2·atan2(r, z) equals acos(1 − κr) for z > 0 and 2π − acos(1 − κr) for
        // z <= 0 (the chord makes half the subtended angle with the start tangent) but keeps full
        // precision for small and near-2π angles.
        const double kappa = 2.0 * r / (r2 + z * z);
        const double theta = 2.0 * std::atan2(r, z);
        out = {theta / kappa, kappa, std::atan2(y, x)};
        return IkFailure::None;
    }

    IkFailure inverseKinematics(const Robot &robot, const Eigen::Vector3d *endpoints, SectionShape *out,
                                std::size_t *failedSection, const SectionShape *previous, const IkOptions &options)
    {
        Frame frame = baseFrame(robot);
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            const Eigen::Vector3d local = frame.R.transpose() * (endpoints[i] - frame.p);
            const double phiIfStraight = previous ? previous[i].phi : 0.0;
            const IkFailure failure = solveSection(local, phiIfStraight, out[i], options);
            if (failure != IkFailure::None)
            {
                if (failedSection)
                    *failedSection = i;
                return failure;
            }
            frame.R = frame.R * sectionRotation(out[i]);
            frame.p = endpoints[i] + robot.section(i).dead_length * frame.R.col(2);
        }
        return IkFailure::None;
    }

    Shape inverseKinematics(const Robot &robot, const Points &endpoints, const IkOptions &options)
    {
        if (endpoints.size() != robot.size())
            throw InputError("inverse kinematics: " + std::to_string(endpoints.size()) + " end-points given for a " +
                             std::to_string(robot.size()) + "-section robot");
        Shape shape(robot.size());
        std::size_t failed = 0;
        const IkFailure failure = inverseKinematics(robot, endpoints.data(), shape.data(), &failed, nullptr, options);
        if (failure != IkFailure::None)
            throw IkError(failure, failed);
        return shape;
    }
}  // namespace crplan
