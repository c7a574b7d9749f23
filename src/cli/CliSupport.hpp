#pragma once
// Helpers shared by the CLI's subcommands: parsing row lists, section reports, output.
#include "crplan/core/JonesLimits.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace crplan::cli
{
    /// Parses "a b c; a b c; …" into rows of exactly three finite numbers; throws InputError
    /// naming `option` and the bad text.
    std::vector<Eigen::Vector3d> parseRows(const std::string &text, const std::string &option);

    /// --skp rows as a shape; InputError naming `option` and the row for s <= 0 or kappa < 0 (as path
    /// files refuse them).
    Shape toShape(const std::vector<Eigen::Vector3d> &rows, const std::string &option);

    /// Forward kinematics of `shape`; InputError naming `option` and the row whose end-point is not
    /// finite (s·kappa, or the arm's coordinates, beyond double's range).
    Points finiteEndpoints(const Robot &robot, const Shape &shape, const std::string &option);

    /// {"s","kappa","phi","endpoint","actuator_lengths","kappa_max","within_limits","limits"}
    /// per section.
    nlohmann::ordered_json sectionsJson(const Robot &robot, const Shape &shape, const Points &endpoints);

    /// The same as an aligned text table.
    std::string sectionsTable(const Robot &robot, const Shape &shape, const Points &endpoints);

    /// Prints `json` (pretty) or `text` on stdout in one write, so that a failure before this
    /// point leaves stdout empty; InputError when stdout cannot take it (io::writeStandardOutput).
    void emit(bool asJson, const nlohmann::ordered_json &json, const std::string &text);

    /// What emit() prints: `json` (pretty) or `text`; for io::OutputSet::commit, which prints it
    /// before the files appear, so that a failing stdout leaves no new file.
    std::string report(bool asJson, const nlohmann::ordered_json &json, const std::string &text);

    /// InputError naming `option` and `file` unless it names a viewer page (.html or .htm), checked
    /// before any work so that nothing is written for a wrong name.
    void checkViewerOutput(const std::string &file, const std::string &option);

    /// `--set key=value` items as planner parameters; InputError for an item without a key or a
    /// value, or a key given twice.
    std::map<std::string, std::string> parseSettings(const std::vector<std::string> &items);

}  // namespace crplan::cli
