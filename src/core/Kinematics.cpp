#include "crplan/core/Kinematics.hpp"

#include "crplan/core/detail/VectorMath.hpp"

#include <algorithm>
#include <cmath>

namespace crplan
{
    namespace
    {
        // Half-angle form: 1 − cos θ = 2·sin²(θ/2) and sin θ = 2·sin(θ/2)·cos(θ/2) keep full
        // precision as θ → 0, and one sincos of φ and one of θ/2 serve both the end-point
        // (eq. 33) and the rotation (eq. 37).
        SectionBend bendOf(double theta, double phi)
        {
            // sin and cos of one argument compile to a single sincos call.
            return {std::cos(phi), std::sin(phi), std::sin(0.5 * theta), std::cos(0.5 * theta)};
        }

        /// eq. 33 for an arc of length `arc` subtending θ = 2·`half`. Written as arc·sin(θ/2)/(θ/2)
        /// rather than 1/κ so that it stays accurate for tiny (even subnormal) κ.
        Eigen::Vector3d arcPoint(const SectionBend &b, double arc, double half)
        {
            if (half == 0.0)
                return {0.0, 0.0, arc};
            const double chord = arc * b.sinHalf / half;  // distance from base to end-point
            const double radial = chord * b.sinHalf;      // (1 − cos θ)/κ
            return {radial * b.cosPhi, radial * b.sinPhi, chord * b.cosHalf};
        }

        /// Rodrigues' formula for θ about k = (−sin φ, cos φ, 0), expanded (eq. 37).
        Eigen::Matrix3d rotation(const SectionBend &b)
        {
            const double v = 2.0 * b.sinHalf * b.sinHalf;  // 1 − cos θ
            const double ct = 1.0 - v, st = 2.0 * b.sinHalf * b.cosHalf;
            const double c = b.cosPhi, s = b.sinPhi;
            Eigen::Matrix3d R;
            R << ct + v * s * s, -v * s * c, st * c,  //
                -v * s * c, ct + v * c * c, st * s,   //
                -st * c, -st * s, ct;
            return R;
        }

        /// Advances `frame` from a section's base to the end of its dead length (docs/kinematics.md §2-3); returns
        /// the arc's world end-point.
        Eigen::Vector3d advance(Frame &frame, const SectionShape &shape, double deadLength)
        {
            const double theta = shape.theta();
            const SectionBend bend = bendOf(theta, shape.phi);
            const Eigen::Vector3d end = frame.apply(arcPoint(bend, shape.s, 0.5 * theta));
            frame.R = frame.R * rotation(bend);
            frame.p = end + deadLength * frame.R.col(2);
            return end;
        }

        Frame baseFrame(const Robot &robot)
        {
            return {robot.base().rotation(), robot.base().translation()};
        }

        /// solveSection for `count` end-points side by side, also returning the bends of the
        /// solutions, read off the end-points' geometry instead of recomputed from (s, κ, φ): the
        /// chord from the base makes half the subtended angle with the start tangent, so
        /// sin(θ/2) = r/ρ and cos(θ/2) = z/ρ, with r = sqrt(x² + y²) and ρ the chord length.
        /// All the atan2 calls go to the vector ones together, which is where the time went.
        void solveHalfAngle(const Eigen::Vector3d *local, std::size_t count, double phiIfStraight, SectionShape *out,
                            SectionBend *bends, IkFailure *failures, const IkOptions &options)
        {
            constexpr std::size_t kChunk = 32;
            // Per bent end-point k: lane 2k holds (r, z) for θ/2, lane 2k + 1 holds (y, x) for φ.
            double ys[2 * kChunk], xs[2 * kChunk], angles[2 * kChunk];
            std::size_t bent[kChunk];
            for (std::size_t first = 0; first < count; first += kChunk)
            {
                std::size_t n = 0;
                for (std::size_t l = first; l < std::min(count, first + kChunk); ++l)
                {
                    const double x = local[l].x(), y = local[l].y(), z = local[l].z();
                    failures[l] = IkFailure::None;
                    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
                        failures[l] = IkFailure::NonFinite;
                    else if (const double r = std::sqrt(x * x + y * y); r <= options.onAxisTolerance)
                    {
                        // Singular cases of docs/kinematics.md §4: straight section, origin, or behind the base.
                        if (z > options.onAxisTolerance)
                        {
                            out[l] = {z, 0.0, phiIfStraight};
                            bends[l] = {};
                        }
                        else
                            failures[l] =
                                z < -options.onAxisTolerance ? IkFailure::OnNegativeAxis : IkFailure::AtOrigin;
                    }
                    else
                    {
                        ys[2 * n] = r;
                        xs[2 * n] = z;
                        ys[2 * n + 1] = y;
                        xs[2 * n + 1] = x;
                        bent[n++] = l;
                    }
                }
                // Whole blocks of four lanes; a lane's result does not depend on the others.
                for (std::size_t k = 2 * n; k % 4 != 0; ++k)
                {
                    ys[k] = ys[0];
                    xs[k] = xs[0];
                }
                for (std::size_t k = 0; k < 2 * n; k += 4)
                    atan2x4(ys + k, xs + k, angles + k);
                for (std::size_t k = 0; k < n; ++k)
                {
                    // eq. 38-47. θ = 2·atan2(r, z) equals acos(1 − κr) for z > 0 and 2π − acos(1 − κr)
                    // for z <= 0 but keeps full precision for small and near-2π angles.
                    // κ = 2r/ρ² and s = θ/κ, with two divisions instead of six (they are on the
                    // chain of dependent operations from one section to the next).
                    const std::size_t l = bent[k];
                    const double x = local[l].x(), y = local[l].y(), z = local[l].z();
                    const double r = ys[2 * k], r2 = x * x + y * y;
                    const double rho2 = r2 + z * z;
                    const double rho = std::sqrt(rho2);
                    const double invR = 1.0 / r, invRho = 1.0 / rho;
                    const double theta = 2.0 * angles[2 * k];
                    const double s = 0.5 * theta * rho2 * invR;
                    if (!std::isfinite(s))
                    {
                        failures[l] = IkFailure::NonFinite; // ρ² or s overflowed: the point is ~1e154 cm away
                        continue;
                    }
                    out[l] = {s, 2.0 * (r * invRho) * invRho, angles[2 * k + 1]};
                    bends[l] = {x * invR, y * invR, r * invRho, z * invRho};
                }
            }
        }

        /// The thesis' own solve (docs/kinematics.md §4 eq. 38-47 in acos form, §6 "IK on-axis test"); the bend
        /// is recomputed from the solution, as its forward kinematics did.
        IkFailure solveThesis(const Eigen::Vector3d &local, SectionShape &out, SectionBend &bend)
        {
            const double x = local.x(), y = local.y(), z = local.z();
            if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
                return IkFailure::NonFinite;
            if (std::abs(x) < 1e-4 && std::abs(y) < 1e-4)
            {
                // The thesis' full-circle placeholder for z = 0 (and z < 0) is rejected instead.
                if (z > 0.0)
                {
                    out = {z, 0.0, 0.0};
                    bend = {};
                    return IkFailure::None;
                }
                return z < 0.0 ? IkFailure::OnNegativeAxis : IkFailure::AtOrigin;
            }
            const double r = std::sqrt(x * x + y * y);
            const double kappa = 2.0 * r / (x * x + y * y + z * z);
            const double principal = std::acos(std::max(-1.0, 1.0 - kappa * r)); // rounding can pass −1
            const double theta = z > 0.0 ? principal : 2.0 * M_PI - principal;
            const double s = theta / kappa;
            if (!std::isfinite(s))
                return IkFailure::NonFinite;
            out = {s, kappa, std::atan2(y, x)};
            bend = bendOf(theta, out.phi);
            return IkFailure::None;
        }

        IkFailure solveLocal(const Eigen::Vector3d &local, double phiIfStraight, SectionShape &out, SectionBend &bend,
                             const IkOptions &options)
        {
            IkFailure failure;
            solveSections(&local, 1, phiIfStraight, &out, &bend, &failure, options);
            return failure;
        }
    }  // namespace

    Eigen::Vector3d sectionPoint(const SectionShape &shape, double t)
    {
        const double arc = t * shape.s;
        const double theta = arc * shape.kappa;
        return arcPoint(bendOf(theta, shape.phi), arc, 0.5 * theta);
    }

    SectionBend sectionBend(const SectionShape &shape)
    {
        return bendOf(shape.theta(), shape.phi);
    }

    Eigen::Matrix3d sectionRotation(const SectionShape &shape)
    {
        return rotation(sectionBend(shape));
    }

    Eigen::Matrix3d sectionRotation(const SectionBend &bend)
    {
        return rotation(bend);
    }

    void forwardKinematics(const Robot &robot, const SectionShape *shape, Eigen::Vector3d *out)
    {
        Frame frame = baseFrame(robot);
        for (std::size_t i = 0; i < robot.size(); ++i)
            out[i] = advance(frame, shape[i], robot.section(i).deadLength);
    }

    Points forwardKinematics(const Robot &robot, const Shape &shape)
    {
        robot.expectOnePerSection(shape.size(), "forward kinematics: section shapes");
        Points out(robot.size());
        forwardKinematics(robot, shape.data(), out.data());
        return out;
    }

    std::vector<SectionFrames> sectionFrames(const Robot &robot, const Shape &shape)
    {
        robot.expectOnePerSection(shape.size(), "section frames: section shapes");
        std::vector<SectionFrames> frames(robot.size());
        Frame frame = baseFrame(robot);
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            frames[i].base = frame;
            frames[i].arcEnd.p = advance(frame, shape[i], robot.section(i).deadLength);
            frames[i].arcEnd.R = frame.R;
            frames[i].deadEnd = frame;
        }
        return frames;
    }

    IkFailure solveSection(const Eigen::Vector3d &local, double phiIfStraight, SectionShape &out,
                           const IkOptions &options)
    {
        SectionBend unused;
        return solveSection(local, phiIfStraight, out, unused, options);
    }

    IkFailure solveSection(const Eigen::Vector3d &local, double phiIfStraight, SectionShape &out, SectionBend &bend,
                           const IkOptions &options)
    {
        return solveLocal(local, phiIfStraight, out, bend, options);
    }

    void solveSections(const Eigen::Vector3d *local, std::size_t count, double phiIfStraight, SectionShape *out,
                       SectionBend *bends, IkFailure *failures, const IkOptions &options)
    {
        if (options.variant == IkVariant::HalfAngle)
            return solveHalfAngle(local, count, phiIfStraight, out, bends, failures, options);
        for (std::size_t l = 0; l < count; ++l)
            failures[l] = solveThesis(local[l], out[l], bends[l]);
    }

    IkFailure solveChainSection(const Eigen::Vector3d &endpoint, double deadLength, double phiIfStraight, Frame &frame,
                                SectionShape &out, const IkOptions &options)
    {
        SectionBend unused;
        return solveChainSection(endpoint, deadLength, phiIfStraight, frame, out, unused, options);
    }

    IkFailure solveChainSection(const Eigen::Vector3d &endpoint, double deadLength, double phiIfStraight, Frame &frame,
                                SectionShape &out, SectionBend &bend, const IkOptions &options)
    {
        const Eigen::Vector3d local = frame.R.transpose() * (endpoint - frame.p);
        const IkFailure failure = solveLocal(local, phiIfStraight, out, bend, options);
        if (failure != IkFailure::None)
            return failure;
        frame.R = frame.R * rotation(bend);
        frame.p = endpoint + deadLength * frame.R.col(2);
        return IkFailure::None;
    }

    IkFailure inverseKinematics(const Robot &robot, const Eigen::Vector3d *endpoints, SectionShape *out,
                                std::size_t *failedSection, const SectionShape *previous, const IkOptions &options,
                                SectionBend *bends)
    {
        Frame frame = baseFrame(robot);
        SectionBend bend;
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            const double phiIfStraight = previous ? previous[i].phi : 0.0;
            const IkFailure failure = solveChainSection(endpoints[i], robot.section(i).deadLength, phiIfStraight,
                                                        frame, out[i], bends ? bends[i] : bend, options);
            if (failure != IkFailure::None)
            {
                if (failedSection)
                    *failedSection = i;
                return failure;
            }
        }
        return IkFailure::None;
    }

    Shape inverseKinematics(const Robot &robot, const Points &endpoints, const IkOptions &options)
    {
        robot.expectOnePerSection(endpoints.size(), "inverse kinematics: end-points");
        Shape shape(robot.size());
        std::size_t failed = 0;
        const IkFailure failure = inverseKinematics(robot, endpoints.data(), shape.data(), &failed, nullptr, options);
        if (failure != IkFailure::None)
            throw IkError(failure, failed);
        return shape;
    }
}  // namespace crplan
