#include "crplan/planners/PrefixTreeEvaluator.hpp"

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
            Frame ikFrame; ///< section i+1's base as the IK chain reaches it (SPEC §3)
            /// The last body sample: where the next section's capsules start, and its body's base
            /// point (the sampler, fed the IK's bends, turns its frame exactly as ikFrame turns).
            Eigen::Vector3d lastSample{Eigen::Vector3d::Zero()};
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

        /// Walks subtrees depth first with one buffer per level: nothing is allocated per candidate.
        class TreeWalker
        {
        public:
            TreeWalker(const TreeInputs &in, std::vector<Candidate> &out)
                : in_(in)
                , out_(out)
                , robot_(in.field.robot())
                , levels_(in.sections + 1)
                , minima_((in.sections + 1) * in.minimaCount, kInfinity)
                , digits_(in.sections)
                , shape_(in.sections)
                , bends_(in.sections)
                , samples_(in.field.sampler().pointsPerSection() + 1)
            {
                levels_[0].ikFrame = {robot_.base().rotation(), robot_.base().translation()};
                levels_[0].lastSample = robot_.base().translation();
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
                    extend(0, share);
                    emit(share);
                    return;
                }
                if (first_.empty())
                    solveFirstSections();
                const std::size_t d = share / kFirstSectionBlocks, block = share % kFirstSectionBlocks;
                const std::size_t v = in_.variants;
                for (std::size_t d1 = block * v / kFirstSectionBlocks; d1 < (block + 1) * v / kFirstSectionBlocks; ++d1)
                {
                    const FirstSection &f = first_[d1];
                    levels_[1] = f.prefix;
                    std::copy(f.minima.begin(), f.minima.end(), minima(1));
                    shape_[0] = f.shape;
                    bends_[0] = f.bend;
                    digits_[0] = d1;
                    digits_[1] = d;
                    extend(1, d);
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
                for (std::size_t d = 0; d < in_.variants; ++d)
                {
                    digits_[i] = d;
                    extend(i, d);
                    descend(i + 1, index + d * place, place * in_.variants);
                }
            }

            double *minima(std::size_t level) { return minima_.data() + level * in_.minimaCount; }

            /// levels_[i + 1] from levels_[i] with section i at variant d, in the order and with the
            /// operations PotentialField::evaluate uses, so the sums are the same to the bit.
            void extend(std::size_t i, std::size_t d)
            {
                const Prefix &parent = levels_[i];
                Prefix &next = levels_[i + 1];
                next.attractive = parent.attractive + in_.attractive[i * in_.variants + d];
                next.valid = parent.valid;
                if (!next.valid)
                    return; // the subtree still needs its end-points and attractive terms
                const SectionParams &section = robot_.section(i);
                next.valid = solve(i, in_.endpoints[i * in_.variants + d]) == IkFailure::None;
                if (!next.valid)
                    return;
                next.limit = parent.limit + sectionLimitTerm(section, shape_[i], bends_[i], in_.field.settings().k);
                next.valid = std::isfinite(next.limit);
                if (!next.valid || !in_.sectionwise)
                    return;
                // The section's body: its samples, its capsules from the previous section's last sample.
                samples_[0] = parent.lastSample;
                in_.field.sampler().sampleSectionAt(shape_[i], bends_[i], section.dead_length,
                                                    {parent.ikFrame.R, parent.lastSample}, samples_.data() + 1);
                next.height = parent.height;
                if (in_.heights)
                    for (std::size_t j = 1; j < samples_.size(); ++j)
                        next.height += samples_[j].z();
                next.lastSample = samples_.back();
                std::copy_n(minima(i), in_.minimaCount, minima(i + 1));
                next.valid =
                    in_.field.obstacle().lowerMinima(samples_.data(), samples_.size(), section.radius, minima(i + 1));
            }

            /// Section i's IK; the last section's end frame is not needed.
            IkFailure solve(std::size_t i, const Eigen::Vector3d &endpoint)
            {
                const Frame &base = levels_[i].ikFrame;
                const double phi = in_.current[i].phi;
                if (i + 1 == in_.sections)
                    return solveSection(base.R.transpose() * (endpoint - base.p), phi, shape_[i], bends_[i], in_.ik);
                levels_[i + 1].ikFrame = base;
                return solveChainSection(endpoint, robot_.section(i).dead_length, phi, levels_[i + 1].ikFrame,
                                         shape_[i], bends_[i], in_.ik);
            }

            /// The state after section 1 at each of its variants.
            struct FirstSection
            {
                Prefix prefix;
                std::vector<double> minima;
                SectionShape shape;
                SectionBend bend;
            };

            void solveFirstSections()
            {
                for (std::size_t d = 0; d < in_.variants; ++d)
                {
                    extend(0, d);
                    first_.push_back({levels_[1], {minima(1), minima(1) + in_.minimaCount}, shape_[0], bends_[0]});
                }
            }

            void emit(std::size_t index)
            {
                const Prefix &leaf = levels_[in_.sections];
                Candidate &c = out_[index];
                for (std::size_t i = 0; i < in_.sections; ++i)
                {
                    c.xyz[i] = in_.endpoints[i * in_.variants + digits_[i]];
                    c.shape[i] = shape_[i];
                }
                c.attractive = attractiveFromSum(leaf.attractive, in_.field.settings().attractive);
                c.limit = c.obstacle = c.total = kInfinity;
                c.valid = false;
                if (!leaf.valid)
                    return;
                const double obstacle =
                    in_.sectionwise
                        ? in_.field.obstacle().fromMinima(minima(in_.sections), leaf.height,
                                                          in_.sections * in_.field.sampler().pointsPerSection())
                        : wholeBodyObstacle();
                if (!std::isfinite(obstacle))
                    return;
                c.limit = leaf.limit;
                c.obstacle = obstacle;
                c.valid = true;
            }

            /// For obstacle terms without a section-by-section form.
            double wholeBodyObstacle()
            {
                in_.field.sampler().sample(robot_, shape_.data(), backbone_, bends_.data());
                return in_.field.obstacle().evaluate(shape_.data(), backbone_);
            }

            const TreeInputs &in_;
            std::vector<Candidate> &out_;
            const Robot &robot_;
            std::vector<Prefix> levels_;
            std::vector<double> minima_; ///< per level, minimaCount each
            std::vector<std::size_t> digits_;
            Shape shape_;
            std::vector<SectionBend> bends_; ///< shape_'s, as the IK gave them
            Points samples_; ///< the previous last sample, then one section's samples
            Backbone backbone_;
            std::vector<FirstSection> first_;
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

    bool prefixTreeApplies(const EndpointLattice &lattice)
    {
        return lattice.variantsPerSection() > 0;
    }

    void evaluatePrefixTree(const PotentialField &field, const EndpointLattice &lattice, const Points &origin,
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
