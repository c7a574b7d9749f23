#pragma once
// Evaluating a whole lattice neighbourhood (docs/planners.md) as a tree of shared section prefixes: the
// candidates of a full or planar neighbourhood are every combination of per-section variants, and
// IK (docs/kinematics.md §4), joint limits (eq. 55), body samples (docs/kinematics.md §2-3) and the obstacle minima (eq. 56/57)
// of sections 1…i depend on those sections' end-points only. So 27 + 27² + 27³ section solves
// replace 3·27³, a prefix that is invalid prunes its subtree, and each candidate only adds its last
// section. A prefix's sibling sections are solved, sampled and measured side by side, in vector
// lanes. Results equal PotentialField::evaluate on every candidate.
#include "crplan/potential/PotentialField.hpp"
#include "crplan/planners/WorkerTeam.hpp"

namespace crplan::detail
{
    /// Whether evaluatePrefixTree handles this lattice (full and planar neighbourhoods).
    bool prefixTreeApplies(const EndpointLattice &lattice);

    /// Raw terms of every candidate of the neighbourhood of the lattice point `k` (3 integers per
    /// section) around `origin`, into out[c] in the lattice's order, as PotentialField::evaluate
    /// with `currentShape` as `previous` gives them, to the bit; the team's workers share the
    /// subtrees. Not scored. Needs prefixTreeApplies(lattice).
    void evaluatePrefixTree(const PotentialField &field, const EndpointLattice &lattice, const Points &origin,
                            const std::vector<Eigen::Vector3i> &k, const Shape &currentShape, WorkerTeam &team,
                            std::vector<Candidate> &out);
} // namespace crplan::detail
