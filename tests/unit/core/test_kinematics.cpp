// Forward and inverse kinematics (docs/kinematics.md §2-5, eq. 33-47): known values, round trips, singular cases
// and agreement with an independent chain of eq. 37 transforms.
#include "Randomized.hpp"
#include "Robots.hpp"

#include "crplan/core/JonesLimits.hpp"
#include "crplan/core/Kinematics.hpp"
#include "crplan/base/ShapeSampling.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <optional>

namespace crplan
{
    namespace
    {
        using test::octArm;
        using test::oneSection;

        /// φ1 − φ2 wrapped into [−π, π].
        double angleDifference(double a, double b)
        {
            return std::remainder(a - b, 2.0 * M_PI);
        }

        /// eq. 33 as written (with 1 − cos θ), independent of the library's half-angle form.
        Eigen::Vector3d textbookEndpoint(const SectionShape &q)
        {
            if (q.kappa == 0.0)
                return {0.0, 0.0, q.s};
            const double theta = q.s * q.kappa;
            const double radial = (1.0 - std::cos(theta)) / q.kappa;
            return {radial * std::cos(q.phi), radial * std::sin(q.phi), std::sin(theta) / q.kappa};
        }

        Eigen::AngleAxisd bendingRotation(const SectionShape &q)
        {
            return Eigen::AngleAxisd(q.theta(), Eigen::Vector3d(-std::sin(q.phi), std::cos(q.phi), 0.0));
        }

        /// Forward kinematics by chaining eq. 37 homogeneous transforms, one per section followed
        /// by a translation along the dead length.
        Points chainedTransforms(const Robot &robot, const Shape &shape)
        {
            Points out;
            Eigen::Isometry3d T = robot.base();
            for (std::size_t i = 0; i < robot.size(); ++i)
            {
                const Eigen::Vector3d local = textbookEndpoint(shape[i]);
                out.push_back(T * local);
                T = T * Eigen::Translation3d(local) * bendingRotation(shape[i]) *
                    Eigen::Translation3d(0.0, 0.0, robot.section(i).deadLength);
            }
            return out;
        }

        double maxDistance(const Points &a, const Points &b)
        {
            double worst = 0.0;
            for (std::size_t i = 0; i < a.size(); ++i)
                worst = std::max(worst, (a[i] - b[i]).norm());
            return worst;
        }

        /// Sections whose end-point comes back this close (cm) to their base are not compared:
        /// there the arc is ill-determined by the end-point (errors grow like 1/distance²).
        constexpr double illDeterminedWithin = 1.0;

        /// The shape IK should return for the end-point of `q`: the arc itself when θ < 2π, else
        /// the same circle with whole turns removed (the OctArm VI tip reaches θ ≈ 8 within its
        /// limits). Nothing when the end-point is ill-determined.
        std::optional<SectionShape> uniqueArc(const SectionShape &q)
        {
            if (sectionEndpoint(q).norm() < illDeterminedWithin)
                return std::nullopt;
            const double turns = std::floor(q.theta() / (2 * M_PI));
            return SectionShape{q.s - 2 * M_PI * turns / q.kappa, q.kappa, q.phi};
        }

        /// Largest errors of FK∘IK (end-points) and IK∘FK (shapes) over many configurations.
        struct RoundTripErrors
        {
            std::size_t configurations{0};
            std::size_t ikFailures{0};
            std::size_t sectionsCompared{0};
            std::size_t sectionsIllDetermined{0};
            double endpoint{0.0}; ///< |FK(IK(P)) − P|, cm
            double s{0.0};        ///< |Δs|, cm
            double kappa{0.0};    ///< |Δκ|, 1/cm
            /// |Δφ mod 2π|·θ: the bending-plane error scaled by how much the section bends, since
            /// φ is ill-determined as κ → 0 (and arbitrary at κ = 0).
            double phiTimesTheta{0.0};

            void add(const Robot &robot, const Shape &shape)
            {
                ++configurations;
                const Points points = forwardKinematics(robot, shape);
                Shape solved(robot.size());
                if (inverseKinematics(robot, points.data(), solved.data()) != IkFailure::None)
                {
                    ++ikFailures;
                    return;
                }
                endpoint = std::max(endpoint, maxDistance(forwardKinematics(robot, solved), points));
                for (std::size_t i = 0; i < robot.size(); ++i)
                {
                    const std::optional<SectionShape> expected = uniqueArc(shape[i]);
                    if (!expected)
                    {
                        ++sectionsIllDetermined;
                        continue;
                    }
                    ++sectionsCompared;
                    s = std::max(s, std::abs(solved[i].s - expected->s));
                    kappa = std::max(kappa, std::abs(solved[i].kappa - expected->kappa));
                    if (expected->kappa > 0.0)
                        phiTimesTheta = std::max(
                            phiTimesTheta, std::abs(angleDifference(solved[i].phi, expected->phi)) * expected->theta());
                }
            }
        };

        void expectAccurate(const RoundTripErrors &e)
        {
            EXPECT_EQ(e.ikFailures, 0u);
            EXPECT_GT(e.sectionsCompared, 100 * e.sectionsIllDetermined);
            std::cout << "[          ] " << e.configurations << " configurations: max |FK(IK(P)) - P| " << e.endpoint
                      << " cm, |ds| " << e.s << " cm, |dkappa| " << e.kappa << " /cm, |dphi|*theta " << e.phiTimesTheta
                      << " (" << e.sectionsIllDetermined << " sections ending within " << illDeterminedWithin
                      << " cm of their base not compared)\n";
            EXPECT_LE(e.endpoint, 1e-9);
            EXPECT_LE(e.s, 1e-9);
            EXPECT_LE(e.kappa, 1e-12);
            EXPECT_LE(e.phiTimesTheta, 1e-10);
        }
    } // namespace

    TEST(Kinematics, StartConfigurationOfSpec7)
    {
        // docs/experiment.md: straight sections of 30, 30, 35 cm with 6, 6, 4 cm dead lengths.
        const Robot robot = octArm();
        const Points start{{0, 0, 30}, {0, 0, 66}, {0, 0, 107}};
        const Points fk = forwardKinematics(robot, {{30, 0, 0}, {30, 0, 0}, {35, 0, 0}});
        for (std::size_t i = 0; i < 3; ++i)
            EXPECT_EQ(fk[i], start[i]) << "section " << i;

        const Shape ik = inverseKinematics(robot, start);
        const double expectedS[] = {30.0, 30.0, 35.0};
        for (std::size_t i = 0; i < 3; ++i)
        {
            EXPECT_EQ(ik[i].s, expectedS[i]);
            EXPECT_EQ(ik[i].kappa, 0.0);
        }
    }

    TEST(Kinematics, QuarterHalfAndThreeQuarterCirclesByHand)
    {
        // θ = π/2: end-point (cos φ, sin φ, 1)/κ, end tangent horizontal along the bending plane.
        // θ = π: (2 cos φ, 2 sin φ, 0)/κ. θ = 3π/2: (cos φ, sin φ, −1)/κ, tangent pointing back.
        const double kappa = 0.05, phi = 0.7, c = std::cos(phi), s = std::sin(phi);
        struct Case
        {
            double theta;
            Eigen::Vector3d endpoint;
            Eigen::Vector3d tangent;
        };
        const Case cases[] = {{M_PI / 2, Eigen::Vector3d(c, s, 1.0) / kappa, {c, s, 0.0}},
                              {M_PI, Eigen::Vector3d(2 * c, 2 * s, 0.0) / kappa, {0.0, 0.0, -1.0}},
                              {3 * M_PI / 2, Eigen::Vector3d(c, s, -1.0) / kappa, {-c, -s, 0.0}}};
        for (const Case &k : cases)
        {
            const SectionShape q{k.theta / kappa, kappa, phi};
            EXPECT_LE((sectionEndpoint(q) - k.endpoint).norm(), 1e-12) << "theta " << k.theta;
            EXPECT_LE((sectionRotation(q).col(2) - k.tangent).norm(), 1e-15) << "theta " << k.theta;

            SectionShape solved;
            ASSERT_EQ(solveSection(k.endpoint, 0.0, solved), IkFailure::None);
            EXPECT_NEAR(solved.s, q.s, 1e-12);
            EXPECT_NEAR(solved.kappa, kappa, 1e-15);
            EXPECT_NEAR(angleDifference(solved.phi, phi), 0.0, 1e-15);
        }
    }

    TEST(Kinematics, ArcPointsLieOnTheBendingCircle)
    {
        // The arc is a circle of radius 1/κ centred at (cos φ, sin φ, 0)/κ in the plane of φ.
        ompl::RNG rng(11);
        for (int n = 0; n < 1000; ++n)
        {
            const SectionShape q{rng.uniformReal(1, 60), rng.uniformReal(1e-3, 0.2), rng.uniformReal(-M_PI, M_PI)};
            const Eigen::Vector3d centre = Eigen::Vector3d(std::cos(q.phi), std::sin(q.phi), 0.0) / q.kappa;
            const double t = rng.uniform01();
            const Eigen::Vector3d p = sectionPoint(q, t);
            EXPECT_NEAR((p - centre).norm() * q.kappa, 1.0, 1e-12);
            EXPECT_NEAR(-std::sin(q.phi) * p.x() + std::cos(q.phi) * p.y(), 0.0, 1e-12);
            // Arc length t·s from the base: the subtended angle of p seen from the centre is t·θ.
            const double angle = std::atan2(p.z(), -(p - centre).dot(centre.normalized()));
            EXPECT_NEAR(std::remainder(angle - t * q.theta(), 2 * M_PI), 0.0, 1e-9);
        }
    }

    TEST(Kinematics, SectionRotationIsThetaAboutTheBendingAxis)
    {
        ompl::RNG rng(12);
        for (int n = 0; n < 10000; ++n)
        {
            const SectionShape q{rng.uniformReal(0, 60), rng.uniformReal(0, 0.2), rng.uniformReal(-4, 4)};
            const Eigen::Matrix3d expected = bendingRotation(q).toRotationMatrix();
            EXPECT_LE((sectionRotation(q) - expected).cwiseAbs().maxCoeff(), 1e-14) << q.s << " " << q.kappa;
        }
    }

    TEST(Kinematics, EndTangentIsTheArcsDerivative)
    {
        // sectionRotation's z column against a central difference of sectionPoint.
        ompl::RNG rng(13);
        const double h = 1e-6;
        for (int n = 0; n < 1000; ++n)
        {
            const SectionShape q{rng.uniformReal(1, 60), rng.uniformReal(0, 0.2), rng.uniformReal(-M_PI, M_PI)};
            const Eigen::Vector3d slope = (sectionPoint(q, 1 + h) - sectionPoint(q, 1 - h)) / (2 * h * q.s);
            EXPECT_LE((slope - sectionRotation(q).col(2)).norm(), 1e-8);
        }
    }

    TEST(Kinematics, ForwardKinematicsAgreesWithChainedTransforms)
    {
        ompl::RNG rng(14);
        for (int n = 0; n < 2000; ++n)
        {
            const Robot robot = test::randomRobot(rng);
            const Shape shape = sampleShape(robot, rng);
            const Points fk = forwardKinematics(robot, shape);
            EXPECT_LE(maxDistance(fk, chainedTransforms(robot, shape)), 1e-9);

            const auto frames = sectionFrames(robot, shape);
            for (std::size_t i = 0; i < robot.size(); ++i)
            {
                EXPECT_LE((frames[i].arcEnd.p - fk[i]).norm(), 1e-12);
                // The dead length is straight along the end tangent: same orientation at its end.
                EXPECT_TRUE(frames[i].deadEnd.R == frames[i].arcEnd.R);
                const Eigen::Vector3d dead = robot.section(i).deadLength * frames[i].arcEnd.R.col(2);
                EXPECT_LE((frames[i].deadEnd.p - frames[i].arcEnd.p - dead).norm(), 1e-12);
                EXPECT_LE((frames[i].arcEnd.R.transpose() * frames[i].arcEnd.R - Eigen::Matrix3d::Identity()).norm(),
                          1e-13);
            }
        }
    }

    TEST(Kinematics, RoundTripsOnOctArm)
    {
        const Robot robot = octArm();
        ompl::RNG rng(1);
        RoundTripErrors errors;
        for (std::size_t n = 0; n < test::trials(100000); ++n)
            errors.add(robot, sampleShape(robot, rng, n % 4 == 0 ? MotionMode::PlanarYZ : MotionMode::Spatial));
        expectAccurate(errors);
    }

    TEST(Kinematics, RoundTripsOnRandomRobots)
    {
        // 1-6 random sections on random base poses, 100 configurations each.
        ompl::RNG rng(2);
        RoundTripErrors errors;
        while (errors.configurations < test::trials(100000))
        {
            const Robot robot = test::randomRobot(rng);
            for (int n = 0; n < 100; ++n)
                errors.add(robot, sampleShape(robot, rng));
        }
        expectAccurate(errors);
    }

    TEST(Kinematics, ArcsBendingPastHalfCircleRoundTrip)
    {
        // π < θ < 2π puts the end-point at z < 0 (the acos branch 2π − acos(1 − κr) of eq. 47).
        ompl::RNG rng(15);
        for (int n = 0; n < 10000; ++n)
        {
            const double theta = rng.uniformReal(M_PI, 1.95 * M_PI), kappa = rng.uniformReal(0.01, 0.3);
            const SectionShape q{theta / kappa, kappa, rng.uniformReal(-M_PI, M_PI)};
            const Eigen::Vector3d end = sectionEndpoint(q);
            ASSERT_LE(end.z(), 1e-12);
            SectionShape solved;
            ASSERT_EQ(solveSection(end, 0.0, solved), IkFailure::None);
            EXPECT_NEAR(solved.theta(), theta, 1e-12);
            EXPECT_NEAR(solved.s, q.s, 1e-10 * q.s);
            EXPECT_NEAR(angleDifference(solved.phi, q.phi), 0.0, 1e-12);
            EXPECT_LE((sectionEndpoint(solved) - end).norm(), 1e-12);
        }
    }

    TEST(KinematicsInverse, ArcPastAWholeTurnSolvesToTheShorterArc)
    {
        // The OctArm VI tip may subtend more than 2π within its limits (up to ≈ 8.08 rad at
        // s = (2·l_min + l_max)/3); its end-point is that of the arc with the whole turn removed.
        const Robot robot = octArm();
        const JonesLimits tip(robot.section(2));
        const SectionShape q{40.0, 7.5 / 40.0, -M_PI / 2};
        ASSERT_TRUE(tip.contains(q));
        SectionShape solved;
        ASSERT_EQ(solveSection(sectionEndpoint(q), 0.0, solved), IkFailure::None);
        EXPECT_NEAR(solved.s, q.s - 2 * M_PI / q.kappa, 1e-10);
        EXPECT_NEAR(solved.kappa, q.kappa, 1e-14);
        EXPECT_NEAR(angleDifference(solved.phi, q.phi), 0.0, 1e-12);
        EXPECT_LE((sectionRotation(solved) - sectionRotation(q)).norm(), 1e-12);
    }

    TEST(KinematicsInverse, OnPositiveAxisIsStraightAndKeepsPhi)
    {
        for (const double r : {0.0, 1e-13})
        {
            SectionShape q;
            ASSERT_EQ(solveSection({r, 0.0, 25.0}, 1.3, q), IkFailure::None) << r;
            EXPECT_EQ(q.s, 25.0);
            EXPECT_EQ(q.kappa, 0.0);
            EXPECT_EQ(q.phi, 1.3);
        }
    }

    TEST(KinematicsInverse, StraightSectionsKeepThePreviousPhi)
    {
        const Robot robot = octArm();
        const Points start{{0, 0, 30}, {0, 0, 66}, {0, 0, 107}};
        const Shape previous{{31, 0.01, 0.1}, {32, 0.02, -2.0}, {40, 0.03, 3.0}};
        Shape solved(3);
        ASSERT_EQ(inverseKinematics(robot, start.data(), solved.data(), nullptr, previous.data()), IkFailure::None);
        for (std::size_t i = 0; i < 3; ++i)
        {
            EXPECT_EQ(solved[i].kappa, 0.0);
            EXPECT_EQ(solved[i].phi, previous[i].phi);
        }
    }

    TEST(KinematicsInverse, SingularAndNonFiniteEndpointsAreRejected)
    {
        const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
        struct Case
        {
            Eigen::Vector3d local;
            IkFailure failure;
        };
        const Case cases[] = {{{0, 0, 0}, IkFailure::AtOrigin},         {{1e-13, 0, 1e-13}, IkFailure::AtOrigin},
                              {{0, 0, -5}, IkFailure::OnNegativeAxis},  {{0, 1e-13, -1e-11}, IkFailure::OnNegativeAxis},
                              {{nan, 0, 30}, IkFailure::NonFinite},     {{0, nan, 30}, IkFailure::NonFinite},
                              {{0, 0, nan}, IkFailure::NonFinite},      {{inf, 0, 30}, IkFailure::NonFinite},
                              {{0, -inf, 30}, IkFailure::NonFinite},    {{0, 0, inf}, IkFailure::NonFinite},
                              {{1e200, 0, 1e200}, IkFailure::NonFinite}};
        for (const Case &k : cases)
        {
            const SectionShape untouched{1.0, 2.0, 3.0};
            SectionShape q = untouched;
            EXPECT_EQ(solveSection(k.local, 0.0, q), k.failure) << k.local.transpose();
            EXPECT_EQ(q.s, untouched.s);
            EXPECT_EQ(q.kappa, untouched.kappa);
            EXPECT_EQ(q.phi, untouched.phi);
        }
    }

    TEST(KinematicsInverse, NeverReturnsNonFiniteShapes)
    {
        // Every combination of coordinates across the double range, including the tolerance's
        // neighbourhood, subnormals and values whose squares overflow.
        const double values[] = {0.0, 4.9e-324, 1e-300, 1e-160, 1e-13, 1e-12, 1.5e-12, 1e-11,  1e-9,
                                 1.0, 30.0,     1e10,   1e150,  1e154, 1e160, 1e300,   1.7e308};
        std::vector<double> signedValues;
        for (const double v : values)
        {
            signedValues.push_back(v);
            signedValues.push_back(-v);
        }
        std::size_t solved = 0;
        for (const double x : signedValues)
            for (const double y : signedValues)
                for (const double z : signedValues)
                {
                    SectionShape q;
                    if (solveSection({x, y, z}, 0.5, q) != IkFailure::None)
                        continue;
                    ++solved;
                    ASSERT_TRUE(std::isfinite(q.s) && std::isfinite(q.kappa) && std::isfinite(q.phi))
                        << x << " " << y << " " << z;
                    EXPECT_GE(q.kappa, 0.0);
                    EXPECT_GT(q.s, 0.0);
                }
        EXPECT_GT(solved, signedValues.size() * signedValues.size());
    }

    TEST(KinematicsInverse, NearTheAxisStaysAccurate)
    {
        // r = 1e-9 is well above the on-axis tolerance: a very slightly bent section.
        ompl::RNG rng(16);
        for (int n = 0; n < 1000; ++n)
        {
            const double alpha = rng.uniformReal(-M_PI, M_PI), z = rng.uniformReal(1.0, 100.0), r = 1e-9;
            const Eigen::Vector3d local(r * std::cos(alpha), r * std::sin(alpha), z);
            SectionShape q;
            ASSERT_EQ(solveSection(local, 0.0, q), IkFailure::None);
            EXPECT_NEAR(q.kappa, 2 * r / (z * z), 1e-12 * q.kappa); // κ = 2r/(r² + z²), r² negligible
            EXPECT_NEAR(q.s, z, 1e-12 * z);
            EXPECT_NEAR(angleDifference(q.phi, alpha), 0.0, 1e-12);
            const Eigen::Vector3d back = sectionEndpoint(q);
            EXPECT_NEAR(back.z(), z, 1e-12 * z);
            EXPECT_LE((back.head<2>() - local.head<2>()).norm(), 1e-12 * r);
        }
    }

    TEST(KinematicsInverse, SideBySideSolvesEqualOneAtATime)
    {
        // solveSections (the prefix tree's siblings) gives solveSection's solutions, bends and
        // failures to the bit, for any number of end-points (past one chunk of 32 too), in both
        // variants, with singular and non-finite end-points among them.
        ompl::RNG rng(41);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const std::vector<Eigen::Vector3d> special = {{0, 0, 5}, {0, 0, 0}, {0, 0, -3}, {nan, 1, 2},
                                                      {1e-13, 0, 7}, {0, 1e-5, 9}, {3, -4, 0}, {2, 2, -20}};
        for (const IkVariant variant : {IkVariant::HalfAngle, IkVariant::Thesis})
        {
            IkOptions options;
            options.variant = variant;
            for (std::size_t count = 1; count <= 70; ++count)
            {
                std::vector<Eigen::Vector3d> local(count);
                for (Eigen::Vector3d &p : local)
                    p = rng.uniform01() < 0.15 ? special[std::size_t(rng.uniformInt(0, int(special.size()) - 1))]
                                               : Eigen::Vector3d(rng.uniformReal(-40, 40), rng.uniformReal(-40, 40),
                                                                 rng.uniformReal(-40, 60));
                const double phi = rng.uniformReal(-M_PI, M_PI);
                const SectionShape untouched{-1.0, -1.0, -1.0};
                std::vector<SectionShape> together(count, untouched);
                std::vector<SectionBend> togetherBends(count);
                std::vector<IkFailure> failures(count);
                solveSections(local.data(), count, phi, together.data(), togetherBends.data(), failures.data(),
                              options);
                for (std::size_t l = 0; l < count; ++l)
                {
                    SectionShape alone = untouched;
                    SectionBend bend;
                    ASSERT_EQ(failures[l], solveSection(local[l], phi, alone, bend, options)) << "lane " << l;
                    EXPECT_EQ(together[l].s, alone.s);
                    EXPECT_EQ(together[l].kappa, alone.kappa);
                    EXPECT_EQ(together[l].phi, alone.phi);
                    if (failures[l] != IkFailure::None)
                        continue;
                    EXPECT_EQ(togetherBends[l].cosPhi, bend.cosPhi);
                    EXPECT_EQ(togetherBends[l].sinPhi, bend.sinPhi);
                    EXPECT_EQ(togetherBends[l].sinHalf, bend.sinHalf);
                    EXPECT_EQ(togetherBends[l].cosHalf, bend.cosHalf);
                }
            }
        }
    }

    TEST(KinematicsInverse, ThrowingFormNamesTheSection)
    {
        const Robot robot = octArm();
        // Section 2's end-point coincides with the end of section 1's dead length.
        try
        {
            inverseKinematics(robot, Points{{0, 0, 30}, {0, 0, 36}, {0, 0, 100}});
            FAIL() << "expected IkError";
        }
        catch (const IkError &e)
        {
            EXPECT_EQ(e.failure(), IkFailure::AtOrigin);
            EXPECT_EQ(e.section(), 1u);
            EXPECT_NE(std::string(e.what()).find("section 2"), std::string::npos) << e.what();
        }
        // The non-throwing form reports the same section.
        const Points behind{{0, 0, 30}, {0, 0, 66}, {0, 0, 50}};
        Shape out(3);
        std::size_t failed = 99;
        EXPECT_EQ(inverseKinematics(robot, behind.data(), out.data(), &failed), IkFailure::OnNegativeAxis);
        EXPECT_EQ(failed, 2u);
        EXPECT_THROW(inverseKinematics(robot, behind), IkError);
    }

    TEST(Kinematics, WrongNumberOfSectionsIsInputError)
    {
        const Robot robot = octArm();
        EXPECT_THROW(forwardKinematics(robot, Shape{{30, 0, 0}, {30, 0, 0}}), InputError);
        EXPECT_THROW(sectionFrames(robot, Shape(4)), InputError);
        EXPECT_THROW(inverseKinematics(robot, Points{{0, 0, 30}}), InputError);
        try
        {
            forwardKinematics(oneSection(), Shape(2));
            FAIL() << "expected InputError";
        }
        catch (const InputError &e)
        {
            EXPECT_NE(std::string(e.what()).find("2 given for the 1-section robot"), std::string::npos) << e.what();
        }
    }
} // namespace crplan
