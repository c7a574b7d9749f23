#pragma once
// Closed-form kinematics of constant-curvature sections (docs/kinematics.md §2-5, eq. 33-47).
#include "crplan/core/Error.hpp"
#include "crplan/core/Robot.hpp"

#include <Eigen/Core>
#include <vector>

namespace crplan
{
    /// One section's shape: arc length s, curvature kappa >= 0, bending-plane angle phi.
    struct SectionShape
    {
        double s{0.0};
        double kappa{0.0};
        double phi{0.0};

        double theta() const { return s * kappa; }  ///< subtended angle
    };

    using Shape = std::vector<SectionShape>;
    using Points = std::vector<Eigen::Vector3d>;

    /// A rigid frame: orientation R and origin p.
    struct Frame
    {
        Eigen::Matrix3d R{Eigen::Matrix3d::Identity()};
        Eigen::Vector3d p{Eigen::Vector3d::Zero()};

        Eigen::Vector3d apply(const Eigen::Vector3d &local) const { return p + R * local; }
    };

    /// Point at arc fraction t in [0, 1] of a section, in the section's base frame (eq. 33 with
    /// s replaced by t·s). Evaluated in half-angle form, accurate as κ → 0.
    Eigen::Vector3d sectionPoint(const SectionShape &shape, double t);

    /// End-point of a section in its base frame (eq. 33).
    inline Eigen::Vector3d sectionEndpoint(const SectionShape &shape) { return sectionPoint(shape, 1.0); }

    /// What a section's end transform (eq. 33, 37) takes besides s, in half-angle form: cos and
    /// sin of φ and of θ/2. The IK reads it off the end-point's geometry without trigonometry;
    /// sectionBend() computes it from a shape.
    struct SectionBend
    {
        double cosPhi{1.0};
        double sinPhi{0.0};
        double sinHalf{0.0}; ///< sin(θ/2)
        double cosHalf{1.0}; ///< cos(θ/2)
    };

    SectionBend sectionBend(const SectionShape &shape);

    /// Rotation from a section's base frame to its end frame: θ about k = (−sin φ, cos φ, 0) (eq. 37).
    Eigen::Matrix3d sectionRotation(const SectionShape &shape);
    Eigen::Matrix3d sectionRotation(const SectionBend &bend);

    /// Frames along the chain, per section: where it starts, where its arc ends, where its
    /// dead length ends (the next section's base).
    struct SectionFrames
    {
        Frame base;
        Frame arcEnd;
        Frame deadEnd;
    };

    /// Forward kinematics (docs/kinematics.md §2-3): world end-points of every section's arc (before its dead
    /// length). `out` must hold robot.size() points. The Shape form checks the count
    /// (InputError).
    void forwardKinematics(const Robot &robot, const SectionShape *shape, Eigen::Vector3d *out);
    Points forwardKinematics(const Robot &robot, const Shape &shape);

    /// Forward kinematics keeping every frame (world coordinates). InputError unless one shape
    /// per section is given.
    std::vector<SectionFrames> sectionFrames(const Robot &robot, const Shape &shape);

    /// Which closed form solves a section.
    enum class IkVariant
    {
        HalfAngle, ///< θ = 2·atan2(r, z), exact for small and near-2π angles (the default)
        Thesis     ///< the thesis' code (docs/kinematics.md §4, docs/planners.md §3): θ = acos(1 − κr) (2π − … for z ≤ 0), and
                   ///< on the axis when |x| < 1e−4 and |y| < 1e−4, then φ = 0, κ = 0, s = z
    };

    /// Options of the closed-form IK.
    struct IkOptions
    {
        /// A local end-point with sqrt(x²+y²) at most this (cm) is on the section's axis (κ = 0).
        /// HalfAngle only; the Thesis variant has its own test.
        double onAxisTolerance{1e-12};
        IkVariant variant{IkVariant::HalfAngle};
    };

    /// Closed-form IK of one section from its end-point in the section's base frame (eq. 38-47).
    /// On the +z axis: κ = 0, s = z and φ = `phiIfStraight` (keeping the previous φ is kinder to
    /// planners). At the origin or on the −z axis: returns the failure, `out` untouched.
    /// The solution has θ = s·κ in [0, 2π): an arc bent past a whole turn (the OctArm VI tip
    /// reaches ≈ 8.1 rad within its limits) ends where that arc minus the turn ends, with the
    /// same end frame, and solves to the shorter arc.
    IkFailure solveSection(const Eigen::Vector3d &local, double phiIfStraight, SectionShape &out,
                           const IkOptions &options = {});
    /// The same, also giving the solution's bend (for the half-angle variant read off the
    /// end-point; a straight section's bend is the identity whatever its φ).
    IkFailure solveSection(const Eigen::Vector3d &local, double phiIfStraight, SectionShape &out, SectionBend &bend,
                           const IkOptions &options = {});
    /// solveSection with bends for `count` local end-points side by side (a prefix's sibling
    /// sections): failures[l] is lane l's result, out[l] and bends[l] its solution (untouched on
    /// failure). The same solutions to the bit as one at a time (which is this with one lane);
    /// the half-angle variant's atan2 calls then run together in vector lanes (VectorMath.hpp).
    void solveSections(const Eigen::Vector3d *local, std::size_t count, double phiIfStraight, SectionShape *out,
                       SectionBend *bends, IkFailure *failures, const IkOptions &options = {});

    /// One step of the multi-section IK (docs/kinematics.md §4): solves the section whose base frame is `frame`
    /// and whose arc ends at the world point `endpoint`, then advances `frame` to the end of its
    /// dead length (the next section's base). On failure `out` and `frame` are untouched.
    IkFailure solveChainSection(const Eigen::Vector3d &endpoint, double deadLength, double phiIfStraight, Frame &frame,
                                SectionShape &out, const IkOptions &options = {});
    /// The same, also giving the solution's bend (see solveSection).
    IkFailure solveChainSection(const Eigen::Vector3d &endpoint, double deadLength, double phiIfStraight, Frame &frame,
                                SectionShape &out, SectionBend &bend, const IkOptions &options = {});

    /// Multi-section IK (docs/kinematics.md §4): world end-points → shapes, solving section by section in the
    /// frame left by the previous section's dead length. `previous` (optional, robot.size()
    /// entries) supplies φ for straight sections; `bends` (optional, robot.size() entries)
    /// receives each solution's bend. Returns the first failure and its section.
    IkFailure inverseKinematics(const Robot &robot, const Eigen::Vector3d *endpoints, SectionShape *out,
                                std::size_t *failedSection = nullptr, const SectionShape *previous = nullptr,
                                const IkOptions &options = {}, SectionBend *bends = nullptr);

    /// Throwing convenience form: IkError names the section and the reason; InputError unless
    /// one end-point per section is given.
    Shape inverseKinematics(const Robot &robot, const Points &endpoints, const IkOptions &options = {});
}  // namespace crplan
