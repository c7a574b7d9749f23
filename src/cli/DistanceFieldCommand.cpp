// `crplan distance-field SCENE [--resolution R] [-o FILE] [--json]`: the distance fields the
// potentials read for a scene's octomaps and meshes (docs/potentials.md §4.4), built or read from
// the cache, with their resolution, bounds, cells, memory and build time.
#include "CliSupport.hpp"
#include "Commands.hpp"
#include "OptionRanges.hpp"

#include "crplan/io/OutputSet.hpp"
#include "crplan/io/OutputTarget.hpp"
#include "crplan/collision/DistanceField.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <filesystem>
#include <memory>
#include <sstream>

namespace crplan::cli
{
    namespace
    {
        struct DistanceFieldCommandOptions
        {
            std::string scene;
            double resolution{0.0};
            std::string output;
            bool noCache{false};
            bool json{false};
        };

        /// Where obstacle `name`'s field goes: `output` itself when it is the only one.
        std::string outputFor(const std::string &output, const std::string &name, std::size_t fields)
        {
            if (fields == 1)
                return output;
            const std::filesystem::path path(output);
            return (path.parent_path() / (path.stem().string() + "." + name + path.extension().string())).string();
        }

        nlohmann::ordered_json describeField(const Obstacle &obstacle, const DistanceFieldBuild &build,
                                             const std::string &output)
        {
            const auto vector = [](const Eigen::Vector3d &v) { return std::vector<double>{v.x(), v.y(), v.z()}; };
            const DistanceField &f = build.field;
            const Eigen::AlignedBox3d box = f.bounds();
            return {{"obstacle", obstacle.name},
                    {"type", toString(obstacle.type)},
                    {"resolution", f.resolution()},
                    {"error_bound", f.cellCount() ? f.errorBound() : 0.0},
                    {"bounds", {{"min", vector(box.min())}, {"max", vector(box.max())}}},
                    {"cells", {f.cells().x(), f.cells().y(), f.cells().z()}},
                    {"cell_count", f.cellCount()},
                    {"bytes", f.bytes()},
                    {"seconds", build.seconds},
                    {"from_cache", build.fromCache},
                    {"cache_file", build.cacheFile},
                    {"output", output}};
        }

        std::string describeFields(const nlohmann::ordered_json &s)
        {
            std::ostringstream out;
            for (const auto &f : s["fields"])
            {
                out << f["obstacle"].get<std::string>() << " (" << f["type"].get<std::string>()
                    << "): resolution " << f["resolution"] << ", error bound " << f["error_bound"] << ", "
                    << f["cells"].dump() << " = " << f["cell_count"] << " cells over " << f["bounds"]["min"].dump()
                    << " .. " << f["bounds"]["max"].dump() << ", " << f["bytes"] << " bytes, "
                    << (f["from_cache"].get<bool>() ? "read from the cache in " : "built in ") << f["seconds"]
                    << " s\n";
                if (!f["cache_file"].get<std::string>().empty())
                    out << "  cache: " << f["cache_file"].get<std::string>() << "\n";
                if (!f["output"].get<std::string>().empty())
                    out << "  written to " << f["output"].get<std::string>() << "\n";
            }
            if (s["fields"].empty())
                out << s["scene"].get<std::string>() << " has no octomap or mesh obstacle: no distance field\n";
            return out.str();
        }

        void run(const DistanceFieldCommandOptions &o)
        {
            const Scene scene = loadScene(o.scene);
            DistanceFieldOptions options;
            options.resolution = o.resolution;
            if (o.noCache)
                options.cacheDirectory.clear();
            std::size_t count = 0;
            for (const Obstacle &obstacle : scene.obstacles)
                count += hasDistanceField(obstacle.type);
            // Every field's file is checked before the first build, and all are written at the end.
            for (const Obstacle &obstacle : scene.obstacles)
                if (!o.output.empty() && hasDistanceField(obstacle.type))
                    io::checkOutputTarget(outputFor(o.output, obstacle.name, count), "-o");
            nlohmann::ordered_json result = {{"scene", o.scene}, {"fields", nlohmann::ordered_json::array()}};
            io::OutputSet files;
            for (const Obstacle &obstacle : scene.obstacles)
            {
                if (!hasDistanceField(obstacle.type))
                    continue;
                const DistanceFieldBuild build = buildDistanceField(obstacle, scene.robot, options);
                const std::string output = o.output.empty() ? "" : outputFor(o.output, obstacle.name, count);
                if (!output.empty())
                    build.field.writeTo(files.add(output, "-o").stream());
                result["fields"].push_back(describeField(obstacle, build, output));
            }
            files.commit(report(o.json, result, describeFields(result)));
        }
    } // namespace

    void addDistanceFieldCommand(CLI::App &app)
    {
        auto o = std::make_shared<DistanceFieldCommandOptions>();
        CLI::App *cmd = app.add_subcommand(
            "distance-field", "build the distance fields the potentials use for a scene's octomaps and meshes");
        cmd->add_option("scene", o->scene, "scene YAML file")->required()->check(CLI::ExistingFile);
        cmd->add_option("--resolution", o->resolution,
                        "cell edge in scene units (default: the octomap's voxel; meshes: reach / 128)")
            ->check(positive());
        cmd->add_option("-o,--out", o->output,
                        "write the field here (several fields: the obstacle's name before the extension)");
        cmd->add_flag("--no-cache", o->noCache, "build even when the cache holds the field, and do not store it");
        cmd->add_flag("--json", o->json, "print JSON");
        cmd->callback([o] { run(*o); });
    }
} // namespace crplan::cli
