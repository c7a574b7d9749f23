#include "crplan/problems/ProblemManifest.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/ExactDecimal.hpp"
#include "crplan/io/YamlFields.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

namespace crplan
{
    namespace fs = std::filesystem;

    std::string ProblemManifest::scenePath(std::size_t i) const
    {
        return (fs::path(directory) / problems.at(i).scene).string();
    }

    namespace
    {
        std::string quoted(const std::string &text) { return nlohmann::json(text).dump(); }

        std::uint32_t readSeed(const yaml::Field &field)
        {
            const double value = field.toDouble();
            if (value < 0 || value > std::numeric_limits<std::uint32_t>::max() || value != double(std::uint32_t(value)))
                field.fail("expected a whole number from 0 to 4294967295");
            return std::uint32_t(value);
        }

        ProblemRecord readProblem(const yaml::Field &field, const fs::path &directory)
        {
            field.expectKeys({"name", "scene", "seed", "feasible", "planner", "iterations", "time_s"});
            ProblemRecord p;
            p.name = field.child("name").toString();
            p.scene = field.child("scene").toString();
            field.child("scene").toExistingFile(directory.string());
            p.seed = readSeed(field.child("seed"));
            p.feasibility.feasible = field.child("feasible").toBool();
            p.feasibility.planner = field.child("planner").toString();
            p.feasibility.iterations = unsigned(readSeed(field.child("iterations")));
            p.feasibility.seconds = field.child("time_s").toNonNegative();
            return p;
        }
    } // namespace

    std::string manifestText(const ProblemManifest &m)
    {
        std::ostringstream text;
        text << "# A problem set made by `crplan problems generate` (docs/problems.md).\n"
             << "family: " << m.family << "\nrobot: " << quoted(m.robot) << "\nrobot_file: " << quoted(m.robotFile)
             << "\nseed: " << m.seed << "\nparameters:\n";
        for (const auto &[name, value] : m.parameters)
            text << "  " << name << ": " << io::exactDecimal(value) << "\n";
        text << "problems:\n";
        for (const ProblemRecord &p : m.problems)
            text << "  - {name: " << quoted(p.name) << ", scene: " << quoted(p.scene) << ", seed: " << p.seed
                 << ", feasible: " << (p.feasibility.feasible ? "true" : "false")
                 << ", planner: " << quoted(p.feasibility.planner) << ", iterations: " << p.feasibility.iterations
                 << ", time_s: " << io::exactDecimal(p.feasibility.seconds) << "}\n";
        return text.str();
    }

    ProblemManifest loadProblemManifest(const std::string &path)
    {
        const fs::path file = fs::is_directory(path) ? fs::path(path) / manifestFileName : fs::path(path);
        const yaml::Field root = yaml::loadFile(file.string());
        root.expectKeys({"family", "robot", "robot_file", "seed", "parameters", "problems"});
        ProblemManifest m;
        m.directory = fs::absolute(file).parent_path().lexically_normal().string();
        m.family = root.child("family").toString();
        const FamilyEntry *family = nullptr;
        try
        {
            family = &familyEntry(m.family);
        }
        catch (const InputError &e)
        {
            root.child("family").fail(e.what());
        }
        m.robot = root.child("robot").toString();
        m.robotFile = root.child("robot_file").toString();
        m.seed = readSeed(root.child("seed"));
        const yaml::Field parameters = root.child("parameters");
        parameters.expectMap();
        std::map<std::string, std::string> given;
        for (const auto &entry : parameters.node)
            given[entry.first.as<std::string>()] = parameters.child(entry.first.as<std::string>()).toString();
        try
        {
            m.parameters = resolveParameters(*family, given);
        }
        catch (const InputError &e)
        {
            parameters.fail(e.what());
        }
        const yaml::Field problems = root.child("problems");
        problems.expectSequence();
        std::set<std::string> names;
        for (std::size_t i = 0; i < problems.size(); ++i)
        {
            m.problems.push_back(readProblem(problems.item(i), m.directory));
            if (!names.insert(m.problems.back().name).second)
                problems.item(i).child("name").fail("repeats an earlier problem's name");
        }
        if (m.problems.empty())
            problems.fail("expected at least one problem");
        return m;
    }
} // namespace crplan
