#pragma once
// Helpers shared by the CLI's subcommands: parsing row lists, section reports, output.
#include "crplan/core/JonesLimits.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace crplan::cli
{
    /// Parses "a b c; a b c; …" into rows of exactly three finite numbers; throws InputError
    /// naming `option` and the bad text.
    std::vector<Eigen::Vector3d> parseRows(const std::string &text, const std::string &option);

    Shape toShape(const std::vector<Eigen::Vector3d> &rows);

    /// {"s","kappa","phi","endpoint","actuator_lengths","kappa_max","within_limits","limits"}
    /// per section.
    nlohmann::ordered_json sectionsJson(const Robot &robot, const Shape &shape, const Points &endpoints);

    /// The same as an aligned text table.
    std::string sectionsTable(const Robot &robot, const Shape &shape, const Points &endpoints);

    /// Prints `json` (pretty) or `text` on stdout in one write, so that a failure before this
    /// point leaves stdout empty.
    void emit(bool asJson, const nlohmann::ordered_json &json, const std::string &text);

    /// Writes `text` to `path` through a temporary file and a rename, so a failure never leaves
    /// half a file; throws InputError naming the path when it cannot be written.
    void writeAtomically(const std::string &path, const std::string &text);

    /// InputError naming `option` and `file` unless it names a viewer page (.html or .htm), checked
    /// before any work so that nothing is written for a wrong name.
    void checkViewerOutput(const std::string &file, const std::string &option);

    /// Every byte of the file at `path`; empty when it is missing or unreadable.
    std::string readWholeFile(const std::string &path);

    /// Creates the output directory `dir` (given as --out) if needed and proves it writable, so
    /// that long work never runs for nothing; InputError naming it otherwise.
    void prepareOutputDirectory(const std::string &dir);
}  // namespace crplan::cli
