// The prefix-tree neighbourhood evaluation against the straightforward per-candidate one: same
// candidates, validity, raw terms and choice, and the same greedy walks to the bit.
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/planners/GreedyWalk.hpp"
#include "crplan/planners/detail/PrefixTreeEvaluator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace crplan;

namespace
{
    using LatticePoint = std::vector<Eigen::Vector3i>;

    struct Variant
    {
        bool thesis; ///< thesis_compat: axis-distance obstacle term and the thesis' IK
        ObstacleVariant obstacle;
        AttractiveVariant attractive;
    };

    /// A scene with its obstacle term and field for one variant.
    struct FieldSetup
    {
        FieldSetup(const std::string &sceneFile, const Variant &v, const Points &goal, double safetyMargin = 0.0)
            : scene(withMargin(loadScene(bundledFile(sceneFile)), safetyMargin))
            , world(scene)
            , obstacle(v.thesis ? makeThesisPotential(world, v.obstacle) : makeClearancePotential(world, v.obstacle))
            , field(scene.robot, goal, *obstacle, settings(v))
        {
        }

        static Scene withMargin(Scene scene, double safetyMargin)
        {
            scene.safetyMargin = safetyMargin;
            return scene;
        }

        static PotentialSettings settings(const Variant &v)
        {
            PotentialSettings s;
            s.weights = {std::cos(M_PI / 16), 0.3, std::sin(M_PI / 16)};
            s.attractive = v.attractive;
            s.obstacle = v.obstacle;
            s.ik = v.thesis ? IkVariant::Thesis : IkVariant::HalfAngle;
            return s;
        }

        Scene scene;
        CollisionWorld world;
        std::unique_ptr<ObstaclePotential> obstacle;
        PotentialField field;
    };

    bool near(double a, double b)
    {
        if (std::isinf(a) || std::isinf(b))
            return a == b;
        return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(a));
    }

    /// Both evaluations of the neighbourhood of `k` around `origin`; counts its valid candidates.
    std::size_t expectAgreement(const PotentialField &field, const EndpointLattice &lattice, const Points &origin,
                                const LatticePoint &k, const Shape &current)
    {
        std::vector<Candidate> reference, tree;
        evaluateNeighbourhood(field, lattice, origin, k, current, 1, reference, NeighbourhoodEvaluation::PerCandidate);
        evaluateNeighbourhood(field, lattice, origin, k, current, 2, tree, NeighbourhoodEvaluation::PrefixTree);
        EXPECT_EQ(reference.size(), lattice.size());
        EXPECT_EQ(tree.size(), lattice.size());
        std::size_t valid = 0, mismatches = 0;
        for (std::size_t c = 0; c < reference.size() && c < tree.size(); ++c)
        {
            const Candidate &r = reference[c], &t = tree[c];
            bool same = r.valid == t.valid && r.xyz == t.xyz && near(r.attractive, t.attractive) &&
                        near(r.limit, t.limit) && near(r.obstacle, t.obstacle) && near(r.total, t.total);
            for (std::size_t i = 0; same && r.valid && i < r.shape.size(); ++i)
                same = near(r.shape[i].s, t.shape[i].s) && near(r.shape[i].kappa, t.shape[i].kappa) &&
                       near(r.shape[i].phi, t.shape[i].phi);
            if (!same && mismatches++ == 0)
                ADD_FAILURE() << "candidate " << c << ": valid " << r.valid << " / " << t.valid << ", attractive "
                              << r.attractive << " / " << t.attractive << ", limit " << r.limit << " / " << t.limit
                              << ", obstacle " << r.obstacle << " / " << t.obstacle;
            valid += r.valid;
        }
        EXPECT_EQ(mismatches, 0u);
        EXPECT_EQ(chooseCandidate(reference, lattice.currentIndex()), chooseCandidate(tree, lattice.currentIndex()));
        return valid;
    }

    /// Neighbourhoods at the scene's start (straight sections at their limits) and around its
    /// first waypoint (the tip near the pipe), the latter also a few lattice steps away.
    void expectAgreementAround(const FieldSetup &s, Neighbourhood neighbourhood)
    {
        const EndpointLattice lattice(s.scene.robot.size(), 1.0, neighbourhood);
        const SceneConfiguration &waypoint = s.scene.waypoints.front();
        const LatticePoint zero(3, Eigen::Vector3i::Zero());
        const LatticePoint away{{0, 1, -1}, {0, -2, 0}, {0, 1, 2}};
        const std::size_t candidates = 3 * lattice.size();
        std::size_t valid = expectAgreement(s.field, lattice, s.scene.start.xyz, zero, s.scene.start.shape);
        valid += expectAgreement(s.field, lattice, waypoint.xyz, zero, waypoint.shape);
        valid += expectAgreement(s.field, lattice, waypoint.xyz, away, waypoint.shape);
        // Both kinds occur, or the comparison would prove little.
        EXPECT_GT(valid, 0u);
        EXPECT_LT(valid, candidates);
    }

    const std::vector<Variant> allVariants = {
        {true, ObstacleVariant::Obs1, AttractiveVariant::Eq49},
        {true, ObstacleVariant::Obs2, AttractiveVariant::Eq50},
        {false, ObstacleVariant::Obs1, AttractiveVariant::Eq49},
        {false, ObstacleVariant::Obs2, AttractiveVariant::Eq50},
    };
} // namespace

TEST(PrefixTree, AppliesToProductNeighbourhoodsOnly)
{
    EXPECT_TRUE(detail::prefixTreeApplies(EndpointLattice(3, 1.0, Neighbourhood::Full)));
    EXPECT_TRUE(detail::prefixTreeApplies(EndpointLattice(3, 1.0, Neighbourhood::PlanarYZ)));
    EXPECT_FALSE(detail::prefixTreeApplies(EndpointLattice(3, 1.0, Neighbourhood::Axis)));
}

TEST(PrefixTree, AgreesWithPerCandidateEvaluationSpatial)
{
    for (const Variant &v : {allVariants[0], allVariants[3]})
    {
        const Points goal = loadScene(bundledFile("octarm6_pipe.yaml")).goal.xyz;
        expectAgreementAround(FieldSetup("octarm6_pipe.yaml", v, goal), Neighbourhood::Full);
    }
}

TEST(PrefixTree, AgreesWithPerCandidateEvaluationPlanarAndAxis)
{
    for (const Variant &v : allVariants)
    {
        const FieldSetup s("octarm6_pipe_planar.yaml", v, loadScene(bundledFile("octarm6_pipe_planar.yaml")).goal.xyz);
        expectAgreementAround(s, Neighbourhood::PlanarYZ);
        expectAgreementAround(s, Neighbourhood::Axis);
    }
}

TEST(PrefixTree, AgreesUnderASafetyMarginThatDiscardsCloseCandidates)
{
    // Around the waypoint the tip is near the pipe: a 2 cm margin discards candidates that touch
    // nothing, in both evaluations alike; those kept clear it (the capsule body in the default
    // term; the thesis' term adds the margin to its axis distance, docs/potentials.md §4.2).
    const std::string file = "octarm6_pipe_planar.yaml";
    const Scene plain = loadScene(bundledFile(file));
    const SceneConfiguration &waypoint = plain.waypoints.front();
    const EndpointLattice lattice(3, 1.0, Neighbourhood::PlanarYZ);
    const LatticePoint zero(3, Eigen::Vector3i::Zero());
    for (const Variant &v : allVariants)
    {
        const FieldSetup free(file, v, plain.goal.xyz), careful(file, v, plain.goal.xyz, 2.0);
        expectAgreementAround(careful, Neighbourhood::PlanarYZ);
        std::vector<Candidate> withoutMargin, withMargin;
        evaluateNeighbourhood(free.field, lattice, waypoint.xyz, zero, waypoint.shape, 1, withoutMargin,
                              NeighbourhoodEvaluation::PerCandidate);
        evaluateNeighbourhood(careful.field, lattice, waypoint.xyz, zero, waypoint.shape, 1, withMargin,
                              NeighbourhoodEvaluation::PrefixTree);
        std::size_t discarded = 0;
        for (std::size_t c = 0; c < withMargin.size(); ++c)
        {
            EXPECT_FALSE(withMargin[c].valid && !withoutMargin[c].valid) << "candidate " << c;
            discarded += withoutMargin[c].valid && !withMargin[c].valid;
            if (withMargin[c].valid && !v.thesis)
                EXPECT_GT(careful.world.clearance(withMargin[c].shape.data()), 2.0) << "candidate " << c;
        }
        EXPECT_GT(discarded, 0u);
    }
}

TEST(PrefixTree, AgreesWhereTheObstacleTermNeedsTheWholeBody)
{
    // An obstacle term without the section-by-section form is evaluated per whole body at the
    // tree's leaves (as for octomaps and meshes).
    class WholeBodyOnly final : public ObstaclePotential
    {
    public:
        explicit WholeBodyOnly(const ObstaclePotential &inner)
            : inner_(inner)
        {
        }
        double evaluate(const SectionShape *shape, const Backbone &backbone) const override
        {
            return inner_.evaluate(shape, backbone);
        }

    private:
        const ObstaclePotential &inner_;
    };
    const Variant v{false, ObstacleVariant::Obs2, AttractiveVariant::Eq49};
    const FieldSetup s("octarm6_pipe_planar.yaml", v, loadScene(bundledFile("octarm6_pipe_planar.yaml")).goal.xyz);
    const WholeBodyOnly wholeBody(*s.obstacle);
    ASSERT_FALSE(wholeBody.sectionwise(16));
    const PotentialField field(s.scene.robot, s.field.goal(), wholeBody, s.field.settings());
    const EndpointLattice lattice(3, 1.0, Neighbourhood::PlanarYZ);
    const SceneConfiguration &waypoint = s.scene.waypoints.front();
    const std::size_t valid =
        expectAgreement(field, lattice, waypoint.xyz, LatticePoint(3, Eigen::Vector3i::Zero()), waypoint.shape);
    EXPECT_GT(valid, 0u);
    EXPECT_LT(valid, lattice.size());
}

TEST(PrefixTree, GreedyWalksAreIdenticalToTheBit)
{
    for (const Variant &v : {allVariants[0], allVariants[2]})
        for (const char *file : {"octarm6_pipe_planar.yaml", "octarm6_pipe.yaml"})
        {
            const Scene scene = loadScene(bundledFile(file));
            const FieldSetup s(file, v, scene.waypoints.front().xyz);
            const bool planar = scene.motionMode == MotionMode::PlanarYZ;
            const EndpointLattice lattice(3, 1.0, planar ? Neighbourhood::PlanarYZ : Neighbourhood::Full);
            Candidate start{scene.start.xyz, scene.start.shape, true};
            GreedyOptions options;
            options.maxIterations = planar ? 30 : 6;
            options.threads = 2;
            options.evaluation = NeighbourhoodEvaluation::PerCandidate;
            const GreedyResult reference = greedyWalk(s.field, lattice, start, options);
            options.evaluation = NeighbourhoodEvaluation::PrefixTree;
            const GreedyResult tree = greedyWalk(s.field, lattice, start, options);
            EXPECT_EQ(reference.stop, tree.stop) << file;
            ASSERT_EQ(reference.path.size(), tree.path.size()) << file;
            EXPECT_GT(reference.path.size(), 3u) << file;
            for (std::size_t j = 0; j < reference.path.size(); ++j)
            {
                EXPECT_EQ(reference.path[j].xyz, tree.path[j].xyz) << file << " step " << j;
                EXPECT_EQ(reference.path[j].total, tree.path[j].total) << file << " step " << j;
                for (std::size_t i = 0; i < 3; ++i)
                {
                    EXPECT_EQ(reference.path[j].shape[i].s, tree.path[j].shape[i].s);
                    EXPECT_EQ(reference.path[j].shape[i].kappa, tree.path[j].shape[i].kappa);
                    EXPECT_EQ(reference.path[j].shape[i].phi, tree.path[j].shape[i].phi);
                }
            }
        }
}
