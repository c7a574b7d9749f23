#include "crplan/planners/detail/PrefixTreeEvaluator.hpp"
#include "crplan/core/detail/SampleBatch.hpp"

#include <atomic>
#include <cmath>
#include <limits>

namespace crplan
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();
        constexpr std::size_t kFirstSectionBlocks = 3; ///< per share of the work (TreeWalker::walkShare)

        /// What the candidates starting with the same sections 1…i share: the state after them.
        struct Prefix
        {
            Frame ikFrame; ///< section i+1's base as the IK chain reaches it (docs/kinematics.md §4)
            /// The last body sample: where the next section's capsules start, and its body's base
            /// point (the sampler, fed the IK's bends, turns its frame exactly as ikFrame turns).
            Eigen::Vector3d lastSample{Eigen::Vector3d::Zero()};
            SectionShape shape{};                                ///< section i's, from the IK
            SectionBend bend{};                                  ///< its bend, as the IK gave it
            double attractive{0.0};                              ///< partial sum of eq. 49/50
            double limit{0.0};                                   ///< partial sum of eq. 55
            double height{0.0};                                  ///< partial sum of the samples' z (eq. 62)
            bool valid{true};
        };

        /// Per-call inputs shared (read-only) by every worker.
        struct TreeInputs
        {
            const PotentialField &field;
            const Shape &current;
            IkOptions ik;
            std::size_t sections{0}, variants{0};
            bool sectionwise{false};
            bool heights{false}; ///< whether the obstacle term needs the samples' height sum (OBS2)
            std::size_t minimaCount{0};
            std::vector<Eigen::Vector3d> endpoints{}; ///< [i·V + d]: section i's end-point at variant d
            std::vector<double> attractive{};         ///< [i·V + d]: its term of eq. 49/50
        };

        /// Walks subtrees depth first. Each level holds one section's V variants under the current
        /// prefix, solved side by side so that their bodies are sampled and measured in vector
        /// lanes (SampleBatch); nothing is allocated per candidate.
        class TreeWalker
        {
        public:
            TreeWalker(const TreeInputs &in, std::vector<Candidate> &out)
                : in_(in)
                , out_(out)
                , robot_(in.field.robot())
                , levels_(in.sections + 1, std::vector<Prefix>(in.variants))
                , minima_(in.sections + 1, std::vector<double>(in.variants * in.minimaCount, kInfinity))
                , digits_(in.sections)
                , bends_(in.sections)
                , batch_(in.field.sampler().pointsPerSection() + 1)
                , laneMinima_(SampleBatch::kMaxLanes * in.minimaCount)
            {
                levels_[0][0].ikFrame = {robot_.base().rotation(), robot_.base().translation()};
                levels_[0][0].lastSample = robot_.base().translation();
            }

            /// How many shares walkShare() takes.
            std::size_t shareCount() const
            {
                return in_.sections == 1 ? in_.variants : in_.variants * kFirstSectionBlocks;
            }

            /// The candidates of one share: section 2 at one variant and section 1 at a third of
            /// its variants (the one-section arm: one candidate). Section 2 is the major part, so
            /// that one share's candidates lie in runs of V/3 consecutive entries and two workers
            /// rarely write to the same cache line; each worker solves the V first sections once.
            void walkShare(std::size_t share)
            {
                if (in_.sections == 1)
                {
                    digits_[0] = share;
                    extendSiblings(0, share, 1);
                    emit(share);
                    return;
                }
                if (!firstSolved_)
                    extendSiblings(0, 0, in_.variants);
                firstSolved_ = true;
                const std::size_t d = share / kFirstSectionBlocks, block = share % kFirstSectionBlocks;
                const std::size_t v = in_.variants;
                for (std::size_t d1 = block * v / kFirstSectionBlocks; d1 < (block + 1) * v / kFirstSectionBlocks; ++d1)
                {
                    digits_[0] = d1;
                    digits_[1] = d;
                    extendSiblings(1, d, 1);
                    descend(2, d1 + d * in_.variants, in_.variants * in_.variants);
                }
            }

        private:
            void descend(std::size_t i, std::size_t index, std::size_t place)
            {
                if (i == in_.sections)
                {
                    emit(index);
                    return;
                }
                extendSiblings(i, 0, in_.variants);
                for (std::size_t d = 0; d < in_.variants; ++d)
                {
                    digits_[i] = d;
                    descend(i + 1, index + d * place, place * in_.variants);
                }
            }

            /// The prefix of sections 1…i chosen by digits_ (the base for i = 0), and its minima.
            const Prefix &prefix(std::size_t i) const { return levels_[i][i == 0 ? 0 : digits_[i - 1]]; }
            const double *prefixMinima(std::size_t i) const
            {
                return minima_[i].data() + (i == 0 ? 0 : digits_[i - 1]) * in_.minimaCount;
            }

            /// levels_[i + 1][d] for d in [first, first + count) from prefix(i) with section i at
            /// variant d, in the order and with the operations PotentialField::evaluate uses, so
            /// the sums are the same to the bit.
            void extendSiblings(std::size_t i, std::size_t first, std::size_t count)
            {
                for (std::size_t chunk = first; chunk < first + count; chunk += SampleBatch::kMaxLanes)
                    extendLanes(i, chunk, std::min(SampleBatch::kMaxLanes, first + count - chunk));
            }

            /// extendSiblings for at most SampleBatch::kMaxLanes variants.
            void extendLanes(std::size_t i, std::size_t first, std::size_t count)
            {
                const Prefix &parent = prefix(i);
                const SectionParams &section = robot_.section(i);
                if (parent.valid)
                    solveLanes(i, parent, first, count);
                std::size_t lanes = 0;
                for (std::size_t d = first; d < first + count; ++d)
                {
                    Prefix &next = levels_[i + 1][d];
                    next.attractive = parent.attractive + in_.attractive[i * in_.variants + d];
                    // An invalid subtree still needs its end-points and attractive terms.
                    next.valid = parent.valid && failures_[d - first] == IkFailure::None;
                    if (!next.valid)
                        continue;
                    next.limit =
                        parent.limit + sectionLimitTerm(section, next.shape, next.bend, in_.field.settings().k);
                    next.valid = std::isfinite(next.limit);
                    if (!next.valid || !in_.sectionwise)
                        continue;
                    laneVariant_[lanes] = d;
                    laneShapes_[lanes] = next.shape;
                    laneBends_[lanes] = next.bend;
                    ++lanes;
                }
                measureLanes(i, lanes);
            }

            /// Section i's IK from `parent` at variants [first, first + count) into levels_[i + 1]
            /// and failures_. The last section's are solved side by side (its end frame is not
            /// needed); the others one by one, each advancing its own frame.
            void solveLanes(std::size_t i, const Prefix &parent, std::size_t first, std::size_t count)
            {
                const double phi = in_.current[i].phi;
                const Frame &base = parent.ikFrame;
                Prefix *next = &levels_[i + 1][first];
                if (i + 1 < in_.sections)
                {
                    for (std::size_t k = 0; k < count; ++k)
                    {
                        next[k].ikFrame = base;
                        failures_[k] = solveChainSection(endpoint(i, first + k), robot_.section(i).deadLength, phi,
                                                         next[k].ikFrame, next[k].shape, next[k].bend, in_.ik);
                    }
                    return;
                }
                for (std::size_t k = 0; k < count; ++k)
                    local_[k] = base.R.transpose() * (endpoint(i, first + k) - base.p);
                solveSections(local_, count, phi, solvedShapes_, solvedBends_, failures_, in_.ik);
                for (std::size_t k = 0; k < count; ++k)
                    if (failures_[k] == IkFailure::None)
                    {
                        next[k].shape = solvedShapes_[k];
                        next[k].bend = solvedBends_[k];
                    }
            }

            const Eigen::Vector3d &endpoint(std::size_t i, std::size_t d) const
            {
                return in_.endpoints[i * in_.variants + d];
            }

            /// The bodies of section i in the lanes and their capsules' clearances (eq. 56/57).
            void measureLanes(std::size_t i, std::size_t lanes)
            {
                if (lanes == 0)
                    return;
                const Prefix &parent = prefix(i);
                const SectionParams &section = robot_.section(i);
                in_.field.sampler().sampleSections(laneShapes_, laneBends_, lanes, section.deadLength,
                                                   {parent.ikFrame.R, parent.lastSample}, batch_);
                const std::size_t m = in_.minimaCount;
                for (std::size_t l = 0; l < lanes; ++l)
                    std::copy_n(prefixMinima(i), m, laneMinima_.data() + l * m);
                in_.field.obstacle().lowerMinima(batch_, section.radius, laneMinima_.data(), laneClear_);
                const std::size_t last = batch_.points() - 1;
                for (std::size_t l = 0; l < lanes; ++l)
                {
                    Prefix &next = levels_[i + 1][laneVariant_[l]];
                    next.height = parent.height;
                    if (in_.heights)
                        for (std::size_t j = 1; j <= last; ++j)
                            next.height += batch_.z(j)[l];
                    next.lastSample = batch_.point(last, l);
                    std::copy_n(laneMinima_.data() + l * m, m, minima_[i + 1].data() + laneVariant_[l] * m);
                    next.valid = laneClear_[l];
                }
            }

            void emit(std::size_t index)
            {
                const std::size_t n = in_.sections;
                const Prefix &leaf = prefix(n);
                Candidate &c = out_[index];
                for (std::size_t i = 0; i < n; ++i)
                {
                    c.xyz[i] = endpoint(i, digits_[i]);
                    c.shape[i] = prefix(i + 1).shape;
                }
                c.attractive = attractiveFromSum(leaf.attractive, in_.field.settings().attractive);
                c.limit = c.obstacle = c.total = kInfinity;
                c.valid = false;
                if (!leaf.valid)
                    return;
                const double obstacle =
                    in_.sectionwise ? in_.field.obstacle().fromMinima(prefixMinima(n), leaf.height,
                                                                      n * in_.field.sampler().pointsPerSection(),
                                                                      c.shape.data())
                                    : wholeBodyObstacle(c.shape);
                if (!std::isfinite(obstacle))
                    return;
                c.limit = leaf.limit;
                c.obstacle = obstacle;
                c.valid = true;
            }

            /// For obstacle terms without a section-by-section form: `shape` is the candidate's.
            double wholeBodyObstacle(const Shape &shape)
            {
                for (std::size_t i = 0; i < in_.sections; ++i)
                    bends_[i] = prefix(i + 1).bend;
                in_.field.sampler().sample(robot_, shape.data(), backbone_, bends_.data());
                return in_.field.obstacle().evaluate(shape.data(), backbone_);
            }

            const TreeInputs &in_;
            std::vector<Candidate> &out_;
            const Robot &robot_;
            std::vector<std::vector<Prefix>> levels_;  ///< [i + 1][d]: section i at variant d ([0][0]: the base)
            std::vector<std::vector<double>> minima_;  ///< [i][d · minimaCount + o], as levels_
            std::vector<std::size_t> digits_;          ///< the variant chosen per section
            bool firstSolved_{false};                  ///< levels_[1] holds all of section 1's variants
            std::vector<SectionBend> bends_;           ///< wholeBodyObstacle's: the sections' bends
            Backbone backbone_;
            // The lanes being measured: their variants, shapes, bends, minima and contact flags.
            SampleBatch batch_;
            std::size_t laneVariant_[SampleBatch::kMaxLanes]{};
            SectionShape laneShapes_[SampleBatch::kMaxLanes]{};
            SectionBend laneBends_[SampleBatch::kMaxLanes]{};
            std::vector<double> laneMinima_;
            bool laneClear_[SampleBatch::kMaxLanes]{};
            // The lanes being solved: the last section's end-points in its base frame, the solutions.
            Eigen::Vector3d local_[SampleBatch::kMaxLanes];
            SectionShape solvedShapes_[SampleBatch::kMaxLanes]{};
            SectionBend solvedBends_[SampleBatch::kMaxLanes]{};
            IkFailure failures_[SampleBatch::kMaxLanes]{};
        };

        TreeInputs treeInputs(const PotentialField &field, const EndpointLattice &lattice, const Points &origin,
                              const std::vector<Eigen::Vector3i> &k, const Shape &currentShape)
        {
            TreeInputs in{field, currentShape, field.ikOptions(), origin.size(), lattice.variantsPerSection()};
            in.sectionwise = field.obstacle().sectionwise(field.sampler().samplesPerSection());
            in.heights = in.sectionwise && field.obstacle().usesHeights();
            in.minimaCount = in.sectionwise ? field.obstacle().minimaCount() : 0;
            for (std::size_t i = 0, place = 1; i < in.sections; ++i, place *= in.variants)
                for (std::size_t d = 0; d < in.variants; ++d)
                {
                    // The same expression as the per-candidate path, so the points are the same.
                    const Eigen::Vector3d p = lattice.point(origin[i], k[i] + lattice.offset(d * place, i));
                    in.endpoints.push_back(p);
                    in.attractive.push_back(attractiveTerm(p, field.goal()[i], field.settings().attractive));
                }
            return in;
        }
    } // namespace

    bool detail::prefixTreeApplies(const EndpointLattice &lattice)
    {
        return lattice.variantsPerSection() > 0;
    }

    void detail::evaluatePrefixTree(const PotentialField &field, const EndpointLattice &lattice, const Points &origin,
                            const std::vector<Eigen::Vector3i> &k, const Shape &currentShape, WorkerTeam &team,
                            std::vector<Candidate> &out)
    {
        const TreeInputs in = treeInputs(field, lattice, origin, k, currentShape);
        out.resize(lattice.size());
        for (Candidate &c : out)
        {
            c.xyz.resize(in.sections);
            c.shape.resize(in.sections);
        }
        std::atomic<std::size_t> nextShare{0};
        team.run(
            [&](unsigned)
            {
                TreeWalker walker(in, out);
                for (std::size_t share; (share = nextShare.fetch_add(1)) < walker.shareCount();)
                    walker.walkShare(share);
            });
    }
} // namespace crplan
