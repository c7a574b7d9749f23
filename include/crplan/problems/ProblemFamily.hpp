#pragma once
// The families of generated benchmark problems (docs/problems.md): each a generator with named
// numeric parameters, drawn by seed.
#include <map>
#include <string>
#include <vector>

namespace crplan
{
    /// One parameter of a family: its default and the closed range it must lie in.
    struct FamilyParameter
    {
        std::string name;
        double value{0.0}; ///< the default
        double min{0.0}, max{0.0};
        std::string description;
        bool integer{false}; ///< a count: whole numbers only
    };

    struct FamilyEntry
    {
        std::string name;
        std::string description;
        std::vector<FamilyParameter> parameters; ///< the family's own, then those every family has
    };

    /// Parameter name → value, every parameter of the family present.
    using FamilyParameters = std::map<std::string, double>;

    /// pipes, shelf, clutter, opening, scan.
    const std::vector<FamilyEntry> &familyCatalogue();

    /// The family called `name`; InputError listing the families otherwise.
    const FamilyEntry &familyEntry(const std::string &name);

    /// The family's defaults overridden by `given` (name → text, as `--param key=value` gives them):
    /// an unknown name, a value that is not a number, out of range or not whole where a count is
    /// expected throws InputError naming the parameter and the value.
    FamilyParameters resolveParameters(const FamilyEntry &family, const std::map<std::string, std::string> &given);
} // namespace crplan
