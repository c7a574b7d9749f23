#pragma once
// Reading trajectory CSV files (docs/viewer.md "Trajectories"): a header row naming the columns, then
// one row per sample with at least t and, per section i, s{i}, kappa{i}, phi{i}; x{i}, y{i}, z{i},
// when given, are checked against forward kinematics. Other columns (actuator lengths, status) are
// not read.
#include "crplan/core/Kinematics.hpp"

#include <string>
#include <vector>

namespace crplan
{
    /// Every row's shape, in file order. Sections are numbered from 1, or from 0 when the header
    /// has s0. InputError naming the file, row and column when the file is unreadable, a needed
    /// column is missing, a value is not a finite number, s <= 0, kappa < 0, t decreases, there
    /// are no rows, a section's end-point is not finite (s·kappa overflows), or a row's end-points
    /// are not where forward kinematics of its shape puts them on this robot (another robot's).
    std::vector<Shape> readTrajectoryFile(const Robot &robot, const std::string &path);

    /// As readTrajectoryFile, from the file's `text`; errors begin with `name` (e.g. "--trajectory t.csv").
    std::vector<Shape> parseTrajectoryFile(const Robot &robot, const std::string &text, const std::string &name);
} // namespace crplan
