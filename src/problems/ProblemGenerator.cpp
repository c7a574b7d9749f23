#include "crplan/problems/ProblemGenerator.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/OutputDirectory.hpp"
#include "crplan/io/OutputSet.hpp"
#include "crplan/io/ScratchDirectory.hpp"
#include "crplan/problems/detail/ProblemDraw.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/scene/OctomapLoader.hpp"

#include <octomap/OcTree.h>

#include <array>
#include <fstream>
#include <random>
#include <cstdio>
#include <regex>
#include <set>

namespace crplan
{
    namespace fs = std::filesystem;

    std::string resolveRobotFile(const std::string &robot)
    {
        if (fs::is_regular_file(robot))
            return robot;
        const fs::path robots = fs::path(environmentsDir()) / "robots";
        if (std::regex_match(robot, std::regex("[A-Za-z0-9_-]+")) && fs::is_regular_file(robots / (robot + ".yaml")))
            return (robots / (robot + ".yaml")).string();
        std::set<std::string> names;
        for (const auto &entry : fs::directory_iterator(robots))
            if (entry.path().extension() == ".yaml")
                names.insert(entry.path().stem().string());
        std::string list;
        for (const std::string &name : names)
            list += (list.empty() ? "" : ", ") + name;
        throw InputError("--robot '" + robot + "': neither a robot file nor a bundled robot (" + list + ")");
    }

    namespace
    {
        /// Problem i's seed: the set's seed and i through std::seed_seq (specified bit for bit).
        std::uint32_t problemSeed(std::uint32_t seed, unsigned i)
        {
            std::seed_seq sequence{seed, std::uint32_t(i)};
            std::array<std::uint32_t, 1> out{};
            sequence.generate(out.begin(), out.end());
            return out[0] == 0 ? 1u : out[0];
        }

        /// Draws problem `name` until one is certified or the family's attempts are spent.
        void drawProblem(detail::ProblemDraw &draw, const std::string &family, const octomap::OcTree *geb079)
        {
            const auto attempts = unsigned(draw.parameter("attempts"));
            for (unsigned a = 0; a < attempts; ++a)
            {
                const bool drawn = family == "pipes"     ? detail::drawPipes(draw)
                                   : family == "shelf"   ? detail::drawShelf(draw)
                                   : family == "clutter" ? detail::drawClutter(draw)
                                   : family == "opening" ? detail::drawOpening(draw)
                                                         : detail::drawScan(draw, *geb079);
                if (drawn)
                    return;
            }
            throw InputError("family " + family + ": no certified problem for " + draw.name() + " in " +
                             std::to_string(attempts) +
                             " attempts (the parameters leave start and goal no room; try others, or more --param attempts=N)");
        }

        void writePlainFile(const fs::path &path, const std::string &text)
        {
            std::ofstream out(path, std::ios::binary);
            out << text;
            if (!out.flush())
                throw InputError("cannot write " + path.string());
        }
    } // namespace

    ProblemManifest generateProblemSet(const GenerationRequest &request, const fs::path &outDir)
    {
        const FamilyEntry &family = familyEntry(request.family);
        ProblemManifest manifest;
        manifest.family = family.name;
        manifest.parameters = resolveParameters(family, request.parameters);
        manifest.seed = request.seed;
        if (request.count < 1 || request.count > 10000)
            throw InputError("--count " + std::to_string(request.count) + ": expected 1 to 10000 problems");
        manifest.robotFile = request.robot;
        const Robot robot = loadRobot(resolveRobotFile(request.robot));
        manifest.robot = robot.name();
        const std::shared_ptr<const octomap::OcTree> geb079 =
            family.name == "scan" ? loadOctomap(bundledFile("maps/geb079.bt")) : nullptr;

        io::OutputDirectory out(outDir, "--out");
        out.create();
        const io::ScratchDirectory scratch(outDir);
        std::vector<std::string> written;
        for (unsigned i = 0; i < request.count; ++i)
        {
            char number[16];
            std::snprintf(number, sizeof number, "%03u", i);
            ProblemRecord record{family.name + "_" + number, family.name + "_" + number + ".yaml",
                                 problemSeed(request.seed, i), {}};
            detail::ProblemDraw draw(robot, manifest.parameters, record.seed, record.name, scratch.path());
            drawProblem(draw, family.name, geb079.get());
            writePlainFile(scratch.path() / record.scene, draw.sceneText());
            const Scene scene = loadScene((scratch.path() / record.scene).string());
            record.feasibility = tryFeasibility(scene, request.feasibility, record.seed);
            written.push_back(record.scene);
            for (const Obstacle &o : scene.obstacles)
                if (o.type == Obstacle::Type::Octomap)
                    written.push_back(fs::path(o.file).filename().string());
            manifest.problems.push_back(std::move(record));
        }
        writePlainFile(scratch.path() / manifestFileName, manifestText(manifest));
        written.push_back(manifestFileName);
        io::OutputSet files;
        for (const std::string &file : written)
            files.add(outDir / file, "--out").adopt(scratch.path() / file);
        files.commit();
        out.keep();
        manifest.directory = fs::absolute(outDir).lexically_normal().string();
        return manifest;
    }
} // namespace crplan
