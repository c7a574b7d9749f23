#include "crplan/problems/ProblemFamily.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/ExactDecimal.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace crplan
{
    namespace
    {
        /// What every family has: the scene's margin, the goal's tolerance, the certificate's slack
        /// and how many draws a problem may take.
        std::vector<FamilyParameter> common()
        {
            return {{"margin", 0.5, 0.0, 5.0, "the scenes' safety_margin (cm)"},
                    {"tolerance", 10.0, 0.1, 100.0, "the goal's tolerance (cm, sum over the end-points)"},
                    {"slack", 1.0, 0.0, 20.0, "start and goal keep this much clearance beyond the margin (cm)"},
                    {"attempts", 500, 1, 100000, "draws per problem before the generator gives up", true}};
        }

        FamilyEntry family(std::string name, std::string description, std::vector<FamilyParameter> own)
        {
            for (FamilyParameter &p : common())
                own.push_back(std::move(p));
            return {std::move(name), std::move(description), std::move(own)};
        }
    } // namespace

    const std::vector<FamilyEntry> &familyCatalogue()
    {
        static const std::vector<FamilyEntry> catalogue{
            family("pipes", "one to three cylinders across the way from start to goal, at random poses and radii",
                   {{"pipes_min", 1, 1, 10, "fewest cylinders", true},
                    {"pipes_max", 3, 1, 10, "most cylinders", true},
                    {"radius_min", 3.0, 0.5, 50.0, "smallest radius (cm)"},
                    {"radius_max", 9.0, 0.5, 50.0, "largest radius (cm)"}}),
            family("shelf", "a cabinet of box boards facing the arm, the goal's tip inside one compartment",
                   {{"rows", 3, 1, 6, "compartments stacked", true},
                    {"width", 60.0, 20.0, 200.0, "compartment width (cm)"},
                    {"height", 34.0, 15.0, 100.0, "compartment height (cm)"},
                    {"depth", 45.0, 15.0, 100.0, "cabinet depth (cm)"},
                    {"board", 2.0, 0.5, 10.0, "board thickness (cm)"}}),
            family("clutter", "random spheres, boxes and capsules around the arm",
                   {{"count", 12, 1, 200, "obstacles", true},
                    {"size_min", 4.0, 0.5, 50.0, "smallest obstacle size (cm, radius or half edge)"},
                    {"size_max", 12.0, 0.5, 50.0, "largest obstacle size (cm)"}}),
            family("opening", "a plate with a hole (box walls around a gap) that the tip must pass through",
                   {{"hole", 34.0, 10.0, 150.0, "the hole's edge (cm)"},
                    {"thickness", 3.0, 0.5, 30.0, "the plate's thickness (cm)"},
                    {"plate", 200.0, 50.0, 500.0, "the plate's edge (cm)"}}),
            family("scan", "crops of the bundled geb079 map and sensor-like maps ray-cast from a mesh scene",
                   {{"sensor_share", 0.5, 0.0, 1.0, "share of problems with a ray-cast map (the rest: geb079 crops)"},
                    {"crop", 1.1, 0.5, 3.0, "crop half-width, in the robot's reaches"},
                    {"resolution", 3.0, 1.0, 10.0, "ray-cast map's voxel edge (cm)"},
                    {"min_voxels", 200, 1, 1e6, "fewest occupied voxels a crop must keep", true}}),
        };
        return catalogue;
    }

    const FamilyEntry &familyEntry(const std::string &name)
    {
        std::string names;
        for (const FamilyEntry &f : familyCatalogue())
        {
            if (f.name == name)
                return f;
            names += (names.empty() ? "" : ", ") + f.name;
        }
        throw InputError("unknown problem family '" + name + "' (families: " + names + ")");
    }

    FamilyParameters resolveParameters(const FamilyEntry &family, const std::map<std::string, std::string> &given)
    {
        FamilyParameters values;
        for (const FamilyParameter &p : family.parameters)
            values[p.name] = p.value;
        for (const auto &entry : given)
        {
            const std::string &name = entry.first, &text = entry.second; // a lambda below names it: C++17 lambdas cannot capture bindings
            const auto spec = std::find_if(family.parameters.begin(), family.parameters.end(),
                                           [&](const FamilyParameter &p) { return p.name == name; });
            if (spec == family.parameters.end())
            {
                std::string names;
                for (const FamilyParameter &p : family.parameters)
                    names += (names.empty() ? "" : ", ") + p.name;
                throw InputError("--param " + name + ": family " + family.name + " has no such parameter (" + names + ")");
            }
            std::istringstream in(text);
            double value = 0.0;
            in >> value;
            if (text.empty() || !in.eof() || in.fail() || !std::isfinite(value))
                throw InputError("--param " + name + "=" + text + ": expected a number");
            if (value < spec->min || value > spec->max)
                throw InputError("--param " + name + "=" + text + ": must lie in [" + io::exactDecimal(spec->min) +
                                 ", " + io::exactDecimal(spec->max) + "]");
            if (spec->integer && value != std::floor(value))
                throw InputError("--param " + name + "=" + text + ": expected a whole number");
            values[name] = value;
        }
        const auto ordered = [&](const char *lo, const char *hi)
        {
            if (values.count(lo) != 0 && values.at(lo) > values.at(hi))
                throw InputError(std::string("--param ") + lo + " exceeds " + hi);
        };
        ordered("pipes_min", "pipes_max");
        ordered("radius_min", "radius_max");
        ordered("size_min", "size_max");
        return values;
    }
} // namespace crplan
